#nullable enable
using System;
using System.Collections.Generic;

namespace MotionStyle.Core.Playback
{
    /// <summary>
    /// How SF set DOF names bind to a rig at playback. Humanoid DOFs are named by Unity's muscle names
    /// ("Left Upper Leg Front-Back") and bind one to one. Rotation DOFs are "joint.rx", "joint.ry", "joint.rz": the
    /// three components of the joint's log-map rotation vector (degrees), the joint named by its bone name or its
    /// path below the animated root ("Hips/Spine").
    /// </summary>
    internal static class DofNames
    {
        /// <summary>A humanoid set's root-height DOF: the body centre of mass height curve "RootT.y" (normalised humanoid
        /// units). Played as the body position's height at run time.</summary>
        public const string HumanoidRootHeight = "RootT.y";

        /// <summary>A bone's own name: the last segment of its transform path ("Hips/Spine" -&gt; "Spine"); "" for the root.</summary>
        /// <exception cref="ArgumentNullException"><paramref name="path"/> is null.</exception>
        public static string LeafName(string path)
        {
            if (path == null) throw new ArgumentNullException(nameof(path));
            int slash = path.LastIndexOf('/');
            return slash < 0 ? path : path.Substring(slash + 1);
        }

        /// <summary>Suffixes of the three rotation-vector components, in axis order.</summary>
        public static readonly string[] RotationSuffixes = { ".rx", ".ry", ".rz" };

        /// <summary>
        /// Splits a rotation-vector DOF name into its joint and axis (0..2); false for any other name (Euler
        /// channels, heights, muscles).
        /// </summary>
        public static bool TryParseRotation(string name, out string joint, out int axis)
        {
            joint = "";
            axis = -1;
            if (string.IsNullOrEmpty(name) || name.Length < 4) return false;
            for (int a = 0; a < RotationSuffixes.Length; a++)
                if (name.EndsWith(RotationSuffixes[a], StringComparison.Ordinal))
                {
                    joint = name.Substring(0, name.Length - RotationSuffixes[a].Length);
                    axis = a;
                    return joint.Length > 0;
                }
            return false;
        }

        /// <summary>
        /// The union of several sets' DOF names, in order of first appearance, keeping only the names
        /// <paramref name="bindable"/> accepts (all when null). Bind time only.
        /// </summary>
        public static string[] Union(IReadOnlyList<string[]> names, Predicate<string>? bindable = null)
        {
            if (names == null) throw new ArgumentNullException(nameof(names));
            var seen = new HashSet<string>(StringComparer.Ordinal);
            var result = new List<string>();
            foreach (string[] set in names)
            {
                if (set == null) continue;
                foreach (string n in set)
                    if (n != null && (bindable == null || bindable(n)) && seen.Add(n)) result.Add(n);
            }
            return result.ToArray();
        }

        /// <summary>For each of <paramref name="from"/>, its index in <paramref name="to"/> (exact, ordinal), or -1.</summary>
        public static int[] Map(string[] from, string[] to)
        {
            if (from == null) throw new ArgumentNullException(nameof(from));
            if (to == null) throw new ArgumentNullException(nameof(to));
            var index = new Dictionary<string, int>(to.Length, StringComparer.Ordinal);
            for (int i = 0; i < to.Length; i++)
                if (to[i] != null && !index.ContainsKey(to[i])) index.Add(to[i], i);
            var map = new int[from.Length];
            for (int i = 0; i < from.Length; i++)
                map[i] = from[i] != null && index.TryGetValue(from[i], out int j) ? j : -1;
            return map;
        }
    }
}
