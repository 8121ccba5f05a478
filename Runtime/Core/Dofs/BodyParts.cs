using System;
using MotionStyle.Core.Playback;

namespace MotionStyle.Core.Dofs
{
    /// <summary>
    /// Maps humanoid muscle names (either <c>HumanTrait.MuscleName</c>'s "Left Index 1 Stretched" or a clip's
    /// "LeftHand.Index.1 Stretched") and generic-rig bone names ("mixamorig:LeftUpLeg", "Hips/Spine/Neck") to body parts.
    /// Matching is by name only, case-insensitive; a name that says nothing maps to <see cref="BodyPart.Other"/>.
    /// </summary>
    public static class BodyParts
    {
        /// <summary>Body part of a humanoid muscle, or of "RootT.y" (<see cref="BodyPart.Root"/>).</summary>
        /// <exception cref="ArgumentNullException"><paramref name="muscle"/> is null.</exception>
        public static BodyPart OfHumanoidMuscle(string muscle)
        {
            if (muscle == null) throw new ArgumentNullException(nameof(muscle));
            if (muscle == DofNames.HumanoidRootHeight) return BodyPart.Root;
            string m = HumanoidMuscleNames.MuscleNameOf(muscle);
            // Strip the side: muscles are "Left Upper Leg Front-Back", "Right Eye In-Out", "Jaw Close", "Spine Twist Left-Right".
            string body = m.StartsWith("Left ", StringComparison.Ordinal) ? m.Substring(5)
                        : m.StartsWith("Right ", StringComparison.Ordinal) ? m.Substring(6) : m;
            if (StartsWithAny(body, "Thumb ", "Index ", "Middle ", "Ring ", "Little ")) return BodyPart.Fingers;
            if (StartsWithAny(body, "Upper Leg ")) return BodyPart.UpperLeg;
            if (StartsWithAny(body, "Lower Leg ")) return BodyPart.LowerLeg;
            if (StartsWithAny(body, "Foot ")) return BodyPart.Foot;
            if (StartsWithAny(body, "Toes ")) return BodyPart.Toes;
            if (StartsWithAny(body, "Shoulder ")) return BodyPart.Shoulder;
            if (StartsWithAny(body, "Arm ")) return BodyPart.UpperArm;
            if (StartsWithAny(body, "Forearm ")) return BodyPart.Forearm;
            if (StartsWithAny(body, "Hand ")) return BodyPart.Hand;
            if (StartsWithAny(body, "Spine ", "Chest ", "UpperChest ")) return BodyPart.Torso;
            if (StartsWithAny(body, "Neck ")) return BodyPart.Neck;
            if (StartsWithAny(body, "Head ")) return BodyPart.Head;
            if (StartsWithAny(body, "Eye ", "Jaw ")) return BodyPart.Face;
            return BodyPart.Other;
        }

        /// <summary>
        /// Body part of an SF set's DOF, whatever rig it came from: a rotation or channel DOF ("UpperLeg_L.rx",
        /// "Hips.Xposition") by its joint (<see cref="OfBone"/>), a humanoid muscle ("Left Upper Leg Front-Back", "RootT.y")
        /// by <see cref="OfHumanoidMuscle"/>. Muscle names hold spaces, joint channels never do (BVH joint names cannot).
        /// </summary>
        /// <exception cref="ArgumentNullException"><paramref name="dof"/> is null.</exception>
        public static BodyPart OfDof(string dof)
        {
            if (dof == null) throw new ArgumentNullException(nameof(dof));
            if (dof == DofNames.HumanoidRootHeight || dof.IndexOf(' ') >= 0) return OfHumanoidMuscle(dof);
            if (DofNames.TryParseRotation(dof, out string joint, out _)) return OfBone(joint);
            int dot = dof.LastIndexOf('.');
            return OfBone(dot > 0 ? dof.Substring(0, dot) : dof);
        }

        /// <summary>Whether <paramref name="part"/> is of the legs: upper leg, lower leg, foot or toes.</summary>
        public static bool IsLeg(BodyPart part) =>
            part == BodyPart.UpperLeg || part == BodyPart.LowerLeg || part == BodyPart.Foot || part == BodyPart.Toes;

        /// <summary>
        /// Body part of a generic-rig bone from its name or transform path (the last path segment counts; a namespace
        /// prefix such as "mixamorig:" is ignored). Conventions of the common rigs: Mixamo ("LeftUpLeg", "LeftLeg",
        /// "LeftArm", "LeftForeArm"), Bandai/CMU ("LeftUpperLeg", "LeftLowerArm", "LHipJoint"), Biovision ("LeftHip", "LeftCollar"), Blender ("thigh.L", "shin.L").
        /// This is the one name classifier: BVH joints reach it through <c>GaitWeights.ForJoint</c>.
        /// </summary>
        /// <exception cref="ArgumentNullException"><paramref name="bone"/> is null.</exception>
        public static BodyPart OfBone(string bone)
        {
            if (bone == null) throw new ArgumentNullException(nameof(bone));
            string n = DofNames.LeafName(bone).ToLowerInvariant();
            int colon = n.LastIndexOf(':');
            if (colon >= 0) n = n.Substring(colon + 1);
            if (Has(n, "toe")) return BodyPart.Toes;
            if (Has(n, "thumb") || Has(n, "index") || Has(n, "middle") || Has(n, "ring") || Has(n, "pinky") || Has(n, "little") || Has(n, "finger"))
                return BodyPart.Fingers;
            if (Has(n, "eye") || Has(n, "jaw")) return BodyPart.Face;
            if (Has(n, "head")) return BodyPart.Head;
            if (Has(n, "neck")) return BodyPart.Neck;
            if (Has(n, "hand") || Has(n, "wrist")) return BodyPart.Hand;
            if (Has(n, "forearm") || Has(n, "lowerarm") || Has(n, "elbow")) return BodyPart.Forearm;
            if (Has(n, "shoulder") || Has(n, "clavicle") || Has(n, "collar")) return BodyPart.Shoulder;
            if (Has(n, "upperarm") || Has(n, "humerus") || IsWord(n, "arm")) return BodyPart.UpperArm;
            if (Has(n, "upleg") || Has(n, "upperleg") || Has(n, "thigh") || Has(n, "femur") || Has(n, "hipjoint") || IsSidedHip(n)) return BodyPart.UpperLeg;
            if (Has(n, "lowerleg") || Has(n, "shin") || Has(n, "calf") || Has(n, "knee") || Has(n, "tibia") || IsWord(n, "leg")) return BodyPart.LowerLeg;
            if (Has(n, "foot") || Has(n, "ankle")) return BodyPart.Foot;
            if (Has(n, "hip") || Has(n, "pelvis") || Has(n, "spine") || Has(n, "chest") || Has(n, "torso") || Has(n, "waist") || Has(n, "abdomen"))
                return BodyPart.Torso;
            return BodyPart.Other;
        }

        // A hip with a side ("LeftHip", "Hip_L", "lhip", "hip.R": the thigh in Biovision-style BVH, as LegDetection reads
        // it), unlike the pelvis ("Hips", "Hip").
        static bool IsSidedHip(string n) => Has(n, "hip") && !Has(n, "hips") && n != "hip";

        // "arm" and "leg" as the body of the name: "LeftArm", "arm.L", "R_Leg", but not "Armature" or "Legacy".
        static bool IsWord(string n, string word)
        {
            int i = n.IndexOf(word, StringComparison.Ordinal);
            while (i >= 0)
            {
                int end = i + word.Length;
                bool endOk = end == n.Length || !char.IsLetter(n[end]) || n[end] == 'l' && end + 1 == n.Length || n[end] == 'r' && end + 1 == n.Length;
                if (endOk) return true;
                i = n.IndexOf(word, i + 1, StringComparison.Ordinal);
            }
            return false;
        }

        static bool Has(string s, string part) => s.IndexOf(part, StringComparison.Ordinal) >= 0;

        static bool StartsWithAny(string s, params string[] prefixes)
        {
            foreach (string p in prefixes)
                if (s.StartsWith(p, StringComparison.Ordinal)) return true;
            return false;
        }
    }
}
