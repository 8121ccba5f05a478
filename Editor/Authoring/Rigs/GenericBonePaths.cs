#nullable enable
using System;

namespace MotionStyle.Authoring.Rigs
{
    /// <summary>
    /// Transform paths of generic rigs as AnimationClip curves name them: relative to the animated root, '/'-separated,
    /// "" for the root object itself ("Hips", "Hips/Spine/Chest"). Generic DOFs are named "path.rx|ry|rz" (rotation vector
    /// components, radians) and "path.height" (the motion root's local height); the root object's own path reads "(root)".
    /// </summary>
    public static class GenericBonePaths
    {
        /// <summary>How the root object's empty path is written in DOF names.</summary>
        public const string RootLabel = "(root)";

        /// <summary>The bone's own name: the last path segment ("Hips/Spine" -&gt; "Spine"); "" for the root.</summary>
        /// <exception cref="ArgumentNullException"><paramref name="path"/> is null.</exception>
        public static string LeafName(string path) => MotionStyle.Core.Playback.DofNames.LeafName(path);

        /// <summary>The parent's path ("Hips/Spine" -&gt; "Hips", "Hips" -&gt; ""), or null for the root ("").</summary>
        public static string? ParentPath(string path)
        {
            if (path == null) throw new ArgumentNullException(nameof(path));
            if (path.Length == 0) return null;
            int slash = path.LastIndexOf('/');
            return slash < 0 ? "" : path.Substring(0, slash);
        }

        /// <summary>Depth below the root: 0 for "", 1 for "Hips", 2 for "Hips/Spine".</summary>
        public static int Depth(string path)
        {
            if (path == null) throw new ArgumentNullException(nameof(path));
            if (path.Length == 0) return 0;
            int depth = 1;
            foreach (char c in path) if (c == '/') depth++;
            return depth;
        }

        /// <summary>True when <paramref name="ancestor"/> is a proper ancestor of <paramref name="path"/> ("" is everyone's).</summary>
        public static bool IsAncestorOf(string ancestor, string path)
        {
            if (ancestor == null) throw new ArgumentNullException(nameof(ancestor));
            if (path == null) throw new ArgumentNullException(nameof(path));
            if (ancestor.Length == 0) return path.Length > 0;
            return path.Length > ancestor.Length && path[ancestor.Length] == '/' && path.StartsWith(ancestor, StringComparison.Ordinal);
        }

        /// <summary>A path with '\' turned into '/', and leading, trailing and repeated separators removed.</summary>
        public static string Normalize(string path)
        {
            if (path == null) throw new ArgumentNullException(nameof(path));
            string[] parts = path.Replace('\\', '/').Split(new[] { '/' }, StringSplitOptions.RemoveEmptyEntries);
            return string.Join("/", parts);
        }

        /// <summary>The DOF name of rotation-vector component <paramref name="component"/> (0 x, 1 y, 2 z) of a bone.</summary>
        /// <exception cref="ArgumentOutOfRangeException"><paramref name="component"/> is not 0, 1 or 2.</exception>
        public static string RotationDofName(string path, int component)
        {
            if (path == null) throw new ArgumentNullException(nameof(path));
            if (component < 0 || component > 2) throw new ArgumentOutOfRangeException(nameof(component), component, "Component must be 0 (x), 1 (y) or 2 (z).");
            return Label(path) + ".r" + "xyz"[component];
        }

        /// <summary>The DOF name of a bone's local height.</summary>
        public static string HeightDofName(string path) => Label(path ?? throw new ArgumentNullException(nameof(path))) + ".height";

        /// <summary>
        /// Splits a generic DOF name back into the bone path and its part: component 0..2 for "rx|ry|rz", -1 for "height".
        /// False for names of another form (e.g. humanoid muscles).
        /// </summary>
        public static bool TryParseDofName(string name, out string path, out int component)
        {
            path = "";
            component = -1;
            if (string.IsNullOrEmpty(name)) return false;
            int dot = name.LastIndexOf('.');
            if (dot <= 0) return false;
            string part = name.Substring(dot + 1);
            string label = name.Substring(0, dot);
            switch (part)
            {
                case "rx": component = 0; break;
                case "ry": component = 1; break;
                case "rz": component = 2; break;
                case "height": component = -1; break;
                default: return false;
            }
            path = label == RootLabel ? "" : label;
            return true;
        }

        static string Label(string path) => path.Length == 0 ? RootLabel : path;
    }
}
