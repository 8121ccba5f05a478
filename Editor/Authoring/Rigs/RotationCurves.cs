#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Core.Mathematics;

namespace MotionStyle.Authoring.Rigs
{
    /// <summary>How a bone's rotation is keyed in a clip.</summary>
    public enum RotationFamily
    {
        /// <summary>Quaternion curves "m_LocalRotation.x|y|z|w".</summary>
        Quaternion,
        /// <summary>Euler curves in degrees: "localEulerAnglesRaw.x|y|z" (or "localEulerAngles", "localEulerAnglesBaked").</summary>
        Euler,
    }

    /// <summary>A Transform curve of a clip, by path and property name (an <c>EditorCurveBinding</c> without the Unity types).</summary>
    public readonly struct TransformCurve
    {
        /// <summary>Creates a curve name.</summary>
        public TransformCurve(string path, string property) { Path = path ?? ""; Property = property ?? ""; }
        /// <summary>Transform path relative to the animated root.</summary>
        public string Path { get; }
        /// <summary>Property name, e.g. "m_LocalRotation.x".</summary>
        public string Property { get; }
    }

    /// <summary>One bone's rotation curves: the property name of each component (x, y, z[, w]).</summary>
    public sealed class BoneRotationCurves
    {
        internal BoneRotationCurves(string path, RotationFamily family, string?[] properties)
        {
            Path = path; Family = family; Properties = properties;
        }

        /// <summary>Transform path.</summary>
        public string Path { get; }
        /// <summary>Quaternion or Euler.</summary>
        public RotationFamily Family { get; }
        /// <summary>Property name per component (x, y, z, then w for quaternions); null where the clip lacks it.</summary>
        public string?[] Properties { get; }
        /// <summary>True when every component has a curve.</summary>
        public bool IsComplete => Array.IndexOf(Properties, null) < 0;
    }

    /// <summary>Reads the rotation and height curves of generic (Transform-animated) clips.</summary>
    public static class RotationCurves
    {
        /// <summary>
        /// Recognises a rotation property: "m_LocalRotation.x|y|z|w" (also written "localRotation.*") as quaternion
        /// components 0..3, "localEulerAnglesRaw.*", "localEulerAngles.*" and "localEulerAnglesBaked.*" as Euler components 0..2.
        /// </summary>
        public static bool TryParseProperty(string property, out RotationFamily family, out int component)
        {
            family = RotationFamily.Quaternion;
            component = -1;
            if (string.IsNullOrEmpty(property)) return false;
            int dot = property.LastIndexOf('.');
            if (dot <= 0 || dot != property.Length - 2) return false;
            string head = property.Substring(0, dot);
            char c = property[property.Length - 1];
            switch (head)
            {
                case "m_LocalRotation":
                case "localRotation":
                    family = RotationFamily.Quaternion;
                    component = c == 'x' ? 0 : c == 'y' ? 1 : c == 'z' ? 2 : c == 'w' ? 3 : -1;
                    return component >= 0;
                case "localEulerAnglesRaw":
                case "localEulerAngles":
                case "localEulerAnglesBaked":
                case "m_LocalEulerAngles":
                    family = RotationFamily.Euler;
                    component = c == 'x' ? 0 : c == 'y' ? 1 : c == 'z' ? 2 : -1;
                    return component >= 0;
                default:
                    return false;
            }
        }

        /// <summary>True for a local height curve: "m_LocalPosition.y" (or "localPosition.y").</summary>
        public static bool IsLocalHeight(string property) => property == "m_LocalPosition.y" || property == "localPosition.y";

        /// <summary>
        /// Groups rotation curves by bone, parents first (by depth, then path, ordinal). A bone keyed both ways keeps its
        /// quaternion curves. Curves of other properties are ignored.
        /// </summary>
        public static BoneRotationCurves[] Group(IEnumerable<TransformCurve> curves)
        {
            if (curves == null) throw new ArgumentNullException(nameof(curves));
            var quats = new Dictionary<string, string?[]>(StringComparer.Ordinal);
            var eulers = new Dictionary<string, string?[]>(StringComparer.Ordinal);
            foreach (TransformCurve curve in curves)
            {
                if (!TryParseProperty(curve.Property, out RotationFamily family, out int component)) continue;
                var table = family == RotationFamily.Quaternion ? quats : eulers;
                if (!table.TryGetValue(curve.Path, out string?[]? props))
                    table[curve.Path] = props = new string?[family == RotationFamily.Quaternion ? 4 : 3];
                props[component] ??= curve.Property;
            }
            var groups = new List<BoneRotationCurves>();
            foreach (var kv in quats) groups.Add(new BoneRotationCurves(kv.Key, RotationFamily.Quaternion, kv.Value));
            foreach (var kv in eulers)
                if (!quats.ContainsKey(kv.Key)) groups.Add(new BoneRotationCurves(kv.Key, RotationFamily.Euler, kv.Value));
            groups.Sort((a, b) =>
            {
                int d = GenericBonePaths.Depth(a.Path).CompareTo(GenericBonePaths.Depth(b.Path));
                return d != 0 ? d : string.CompareOrdinal(a.Path, b.Path);
            });
            return groups.ToArray();
        }

        /// <summary>The shallowest bone with a local height curve (ties: ordinal path order), or null: the generic root height's source.</summary>
        public static string? RootHeightPath(IEnumerable<TransformCurve> curves)
        {
            if (curves == null) throw new ArgumentNullException(nameof(curves));
            string? best = null;
            foreach (TransformCurve curve in curves)
            {
                if (!IsLocalHeight(curve.Property)) continue;
                if (best == null) { best = curve.Path; continue; }
                int d = GenericBonePaths.Depth(curve.Path).CompareTo(GenericBonePaths.Depth(best));
                if (d < 0 || d == 0 && string.CompareOrdinal(curve.Path, best) < 0) best = curve.Path;
            }
            return best;
        }

        /// <summary>
        /// Unity's Euler convention (<c>Quaternion.Euler</c>, <c>Transform.localEulerAngles</c>): rotate z degrees about
        /// z, then x about x, then y about y, all about the parent's axes, i.e. q = q_y * q_x * q_z.
        /// </summary>
        public static Quat EulerToQuat(double xDegrees, double yDegrees, double zDegrees)
        {
            const double toRad = Math.PI / 180;
            Quat qx = Quat.FromAxisAngle(Vec3.UnitX, xDegrees * toRad);
            Quat qy = Quat.FromAxisAngle(Vec3.Up, yDegrees * toRad);
            Quat qz = Quat.FromAxisAngle(Vec3.UnitZ, zDegrees * toRad);
            return qy * qx * qz;
        }
    }
}
