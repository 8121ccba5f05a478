#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Core.Motion;

namespace MotionStyle.Core.Kinematics
{
    /// <summary>
    /// Finds a biped's legs by joint name. Recognised schemes (case-insensitive, any namespace such as
    /// "mixamorig:" and any prefix such as "Character1_"):
    /// Bandai Namco (UpperLeg_L, LowerLeg_L, Foot_L, Toes_L); Mixamo and CMU BVH (LeftUpLeg, LeftLeg, LeftFoot,
    /// LeftToeBase); CMU ASF (lfemur, ltibia, lfoot, ltoes; lhipjoint is the pelvis offset, not the thigh);
    /// Unity humanoid (LeftUpperLeg, LeftLowerLeg, LeftFoot, LeftToes); and Blender-style "thigh.L", "shin.L", "foot.L", "toe.L".
    /// </summary>
    public static class LegDetection
    {
        // Part names per role, most specific first: the first part that matches wins, so "upleg" beats "hip"
        // where a rig has both a LeftHip offset joint and a LeftUpLeg thigh.
        static readonly string[] HipParts = { "upperleg", "upleg", "femur", "thigh", "hip" };
        static readonly string[] KneeParts = { "lowerleg", "leg", "tibia", "shin", "calf", "knee" };
        static readonly string[] AnkleParts = { "foot", "ankle" };
        static readonly string[] ToeParts = { "toebase", "toes", "toe" };

        /// <summary>
        /// Detects both legs. Hip, knee and ankle are required; a toe is optional (its index is -1 when absent).
        /// </summary>
        /// <exception cref="LegJointNotFoundException">A hip, knee or ankle is missing; the message names it.</exception>
        /// <exception cref="ArgumentException">The joints found do not form hip - knee - ankle - toe chains.</exception>
        public static LegRig Detect(Skeleton skeleton)
        {
            if (skeleton == null) throw new ArgumentNullException(nameof(skeleton));
            return new LegRig(DetectLeg(skeleton, left: true), DetectLeg(skeleton, left: false));
        }

        /// <summary>
        /// Both legs, as <see cref="Detect"/>, or null when a hip, knee or ankle cannot be found (a rig without legs, or
        /// one whose names follow no convention <see cref="Detect"/> knows).
        /// </summary>
        /// <exception cref="ArgumentException">The joints found do not form hip - knee - ankle - toe chains.</exception>
        public static LegRig? TryDetect(Skeleton skeleton)
        {
            try { return Detect(skeleton); }
            catch (LegJointNotFoundException) { return null; }
        }

        static LegJoints DetectLeg(Skeleton skeleton, bool left)
        {
            string side = left ? "left" : "right";
            int hip = FindRequired(skeleton, HipParts, left, side + " hip");
            int knee = FindRequired(skeleton, KneeParts, left, side + " knee");
            int ankle = FindRequired(skeleton, AnkleParts, left, side + " ankle");
            int toe = Find(skeleton, ToeParts, left);
            return LegJoints.FromIndices(skeleton, hip, knee, ankle, toe);
        }

        static int FindRequired(Skeleton skeleton, string[] parts, bool left, string role)
        {
            int index = Find(skeleton, parts, left);
            if (index < 0) throw new LegJointNotFoundException(role, ExampleNames(parts, left));
            return index;
        }

        static int Find(Skeleton skeleton, string[] parts, bool left)
        {
            foreach (string part in parts)
            {
                List<string> candidates = Candidates(part, left);
                // Exact names beat prefixed ones, so "LeftFoot" is preferred over "Mesh_LeftFoot".
                for (int pass = 0; pass < 2; pass++)
                    foreach (string candidate in candidates)
                        for (int j = 0; j < skeleton.JointCount; j++)
                            if (Matches(StripNamespace(skeleton.Joints[j].Name), candidate, exact: pass == 0))
                                return j;
            }
            return -1;
        }

        // Side spellings: "LeftFoot", "Left_Foot", "Foot_Left", "Foot_L", "L_Foot", "foot.L", and CMU's bare "lfoot".
        static List<string> Candidates(string part, bool left)
        {
            string full = left ? "left" : "right", s = left ? "l" : "r";
            return new List<string>
            {
                full + part, full + "_" + part, part + "_" + full, part + "_" + s, s + "_" + part, part + "." + s, s + part,
            };
        }

        static bool Matches(string name, string candidate, bool exact)
        {
            if (name.Length < candidate.Length) return false;
            if (exact) return string.Equals(name, candidate, StringComparison.OrdinalIgnoreCase);
            if (!name.EndsWith(candidate, StringComparison.OrdinalIgnoreCase)) return false;
            if (name.Length == candidate.Length) return true;
            // A prefix must end at a separator, unless the candidate starts with a whole side word: "mixamorigLeftLeg"
            // is a left leg, but "ballfoot" is not a left foot ("l" + "foot").
            char before = name[name.Length - candidate.Length - 1];
            bool wholeSideWord = candidate.StartsWith("left", StringComparison.Ordinal) || candidate.StartsWith("right", StringComparison.Ordinal);
            return wholeSideWord || !char.IsLetterOrDigit(before);
        }

        // Namespaces ("mixamorig:", Maya's "|" paths) are stripped; other prefixes are handled by suffix matching.
        static string StripNamespace(string name)
        {
            int cut = Math.Max(name.LastIndexOf(':'), name.LastIndexOf('|'));
            return cut >= 0 ? name.Substring(cut + 1) : name;
        }

        static IReadOnlyList<string> ExampleNames(string[] parts, bool left)
        {
            var names = new List<string>();
            foreach (string part in parts)
                foreach (string candidate in Candidates(part, left))
                    names.Add(candidate);
            return names;
        }
    }
}
