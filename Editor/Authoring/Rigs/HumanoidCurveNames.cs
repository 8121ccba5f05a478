using System;
using MotionStyle.Core.Playback;

namespace MotionStyle.Authoring.Rigs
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

        /// <summary>
        /// The clip attribute of a muscle name: finger muscles rewritten ("Left Index 1 Stretched" -&gt;
        /// "LeftHand.Index.1 Stretched"), every other name unchanged. The mapping lives in the player core
        /// (<see cref="HumanoidMuscleNames"/>) because the runtime binds muscle handles through it too.
        /// </summary>
        /// <exception cref="ArgumentNullException"><paramref name="muscleName"/> is null.</exception>
        public static string ClipAttributeOf(string muscleName) => HumanoidMuscleNames.ClipAttributeOf(muscleName);

        /// <summary>The muscle name (<c>HumanTrait.MuscleName</c> form) of a clip attribute; see <see cref="HumanoidMuscleNames.MuscleNameOf"/>.</summary>
        /// <exception cref="ArgumentNullException"><paramref name="clipAttribute"/> is null.</exception>
        public static string MuscleNameOf(string clipAttribute) => HumanoidMuscleNames.MuscleNameOf(clipAttribute);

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
