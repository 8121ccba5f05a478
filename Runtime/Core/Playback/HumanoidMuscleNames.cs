using System;

namespace MotionStyle.Core.Playback
{
    /// <summary>
    /// Humanoid muscle names in their two spellings, the one mapping the editor (clip curves) and the runtime (muscle
    /// handles) share: body muscles read the same everywhere ("Left Upper Leg Front-Back"), finger muscles are
    /// "Left Index 1 Stretched" as <c>HumanTrait.MuscleName</c> and <c>MuscleHandle.name</c> give them and
    /// "LeftHand.Index.1 Stretched" as clip curve attributes.
    /// </summary>
    internal static class HumanoidMuscleNames
    {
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

    }
}
