using System;

namespace MotionStyle.Authoring
{
    /// <summary>
    /// Names of a humanoid AnimationClip's float curves. Body muscles carry their <c>HumanTrait.MuscleName</c>
    /// ("Left Upper Leg Front-Back", "Left Shoulder Down-Up", "Left Arm Down-Up"); finger muscles do not: the muscle
    /// "Left Index 1 Stretched" is the clip attribute "LeftHand.Index.1 Stretched" and "Left Index Spread" is
    /// "LeftHand.Index.Spread". Root motion and IK goals are "RootT.x", "RootQ.w", "LeftFootT.y" ...
    /// </summary>
    public static class HumanoidCurveNames
    {
        /// <summary>The root's height curve (body centre of mass height, in the humanoid's normalised units).</summary>
        public const string RootHeight = MotionStyle.Core.Playback.DofNames.HumanoidRootHeight;
        /// <summary>Left foot IK goal height.</summary>
        public const string LeftFootHeight = "LeftFootT.y";
        /// <summary>Right foot IK goal height.</summary>
        public const string RightFootHeight = "RightFootT.y";

        static readonly string[] Fingers = { "Thumb", "Index", "Middle", "Ring", "Little" };

        /// <summary>
        /// The clip attribute of a muscle name: finger muscles rewritten ("Left Index 1 Stretched" -&gt;
        /// "LeftHand.Index.1 Stretched", "Right Thumb Spread" -&gt; "RightHand.Thumb.Spread"), every other name unchanged.
        /// </summary>
        /// <exception cref="ArgumentNullException"><paramref name="muscleName"/> is null.</exception>
        public static string ClipAttributeOf(string muscleName)
        {
            if (muscleName == null) throw new ArgumentNullException(nameof(muscleName));
            string side;
            string rest;
            if (muscleName.StartsWith("Left ", StringComparison.Ordinal)) { side = "Left"; rest = muscleName.Substring(5); }
            else if (muscleName.StartsWith("Right ", StringComparison.Ordinal)) { side = "Right"; rest = muscleName.Substring(6); }
            else return muscleName;
            foreach (string finger in Fingers)
            {
                if (!rest.StartsWith(finger + " ", StringComparison.Ordinal)) continue;
                string motion = rest.Substring(finger.Length + 1); // "1 Stretched" or "Spread"
                return side + "Hand." + finger + "." + motion;
            }
            return muscleName;
        }

        /// <summary>
        /// The muscle name (<c>HumanTrait.MuscleName</c> form) of a clip attribute; the inverse of
        /// <see cref="ClipAttributeOf"/>. Also accepts "LeftHand.Index Spread", which some exporters write. Names that are
        /// not finger attributes come back unchanged.
        /// </summary>
        /// <exception cref="ArgumentNullException"><paramref name="clipAttribute"/> is null.</exception>
        public static string MuscleNameOf(string clipAttribute)
        {
            if (clipAttribute == null) throw new ArgumentNullException(nameof(clipAttribute));
            string side;
            string rest;
            if (clipAttribute.StartsWith("LeftHand.", StringComparison.Ordinal)) { side = "Left"; rest = clipAttribute.Substring(9); }
            else if (clipAttribute.StartsWith("RightHand.", StringComparison.Ordinal)) { side = "Right"; rest = clipAttribute.Substring(10); }
            else return clipAttribute;
            foreach (string finger in Fingers)
            {
                if (!rest.StartsWith(finger, StringComparison.Ordinal) || rest.Length <= finger.Length) continue;
                char sep = rest[finger.Length];
                if (sep != '.' && sep != ' ') continue;
                return side + " " + finger + " " + rest.Substring(finger.Length + 1);
            }
            return clipAttribute;
        }

        /// <summary>
        /// True for root-motion and IK-goal curves ("RootT.x", "RootQ.w", "MotionT.z", "LeftFootT.y", "RightHandQ.x"):
        /// curves a humanoid clip carries besides its muscles. <see cref="RootHeight"/> is one of them.
        /// </summary>
        public static bool IsRootOrGoalCurve(string attribute)
        {
            if (attribute == null) return false;
            int dot = attribute.LastIndexOf('.');
            if (dot < 2 || dot != attribute.Length - 2) return false;
            char component = attribute[attribute.Length - 1];
            if (component != 'x' && component != 'y' && component != 'z' && component != 'w') return false;
            string head = attribute.Substring(0, dot);
            char kind = head[head.Length - 1];
            if (kind != 'T' && kind != 'Q') return false;
            if (kind == 'T' && component == 'w') return false;
            switch (head.Substring(0, head.Length - 1))
            {
                case "Root":
                case "Motion":
                case "LeftFoot":
                case "RightFoot":
                case "LeftHand":
                case "RightHand":
                    return true;
                default:
                    return false;
            }
        }
    }
}
