#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;

namespace MotionStyle.Authoring.Rigs
{
    /// <summary>
    /// Generic-rig DOFs: each bone's local rotation as a rotation vector (log map, in degrees like every rotation DOF of
    /// the package, see <c>Playback.DofNames</c>) relative to a reference rotation, <c>q = reference * exp(v)</c>, so
    /// offsets add without gimbal trouble; quaternion signs are made continuous first, so the vectors do not jump. The
    /// reference is the neutral's rotation (shared by every clip of an analysis, which keeps posture offsets comparable,
    /// and stored in the SF set's skeleton for playback) or, without one, each clip's first frame.
    /// </summary>
    public static class GenericDofEncoding
    {
        const double RadToDeg = 180 / Math.PI;
        const double DegToRad = Math.PI / 180;

        /// <summary>Each bone's first-frame rotation: the references a neutral gives the other clips.</summary>
        public static Dictionary<string, Quat> FirstFrameRotations(BoneRotationSet clip)
        {
            if (clip == null) throw new ArgumentNullException(nameof(clip));
            var refs = new Dictionary<string, Quat>(StringComparer.Ordinal);
            if (clip.FrameCount == 0) return refs;
            for (int b = 0; b < clip.BonePaths.Length; b++) refs[clip.BonePaths[b]] = clip.Rotations[b][0].Normalized();
            return refs;
        }

        /// <summary>
        /// The DOF matrix of <paramref name="clip"/>: three DOFs per bone ("path.rx|ry|rz"), then "path.height" when the
        /// clip has a root height, weighted by each bone's body part. Bones missing from <paramref name="references"/>
        /// (or all of them, when it is null) are measured from their own first frame.
        /// </summary>
        public static DofMatrix Encode(BoneRotationSet clip, IReadOnlyDictionary<string, Quat>? references, BodyPartWeights weights)
        {
            if (clip == null) throw new ArgumentNullException(nameof(clip));
            if (weights == null) throw new ArgumentNullException(nameof(weights));
            int bones = clip.BonePaths.Length, frames = clip.FrameCount;
            bool height = clip.RootHeight != null;
            int dofs = 3 * bones + (height ? 1 : 0);
            var names = new string[dofs];
            var w = new double[dofs];
            var signals = new double[dofs][];
            for (int b = 0; b < bones; b++)
            {
                string path = clip.BonePaths[b];
                Quat reference = references != null && references.TryGetValue(path, out Quat r) ? r.Normalized()
                               : frames > 0 ? clip.Rotations[b][0].Normalized() : Quat.Identity;
                double[][] v = ToRotationVectors(clip.Rotations[b], reference);
                double weight = weights[BodyParts.OfBone(path)];
                for (int c = 0; c < 3; c++)
                {
                    names[3 * b + c] = GenericBonePaths.RotationDofName(path, c);
                    w[3 * b + c] = weight;
                    signals[3 * b + c] = v[c];
                }
            }
            if (height)
            {
                names[dofs - 1] = GenericBonePaths.HeightDofName(clip.RootHeightPath!);
                w[dofs - 1] = weights[BodyPart.Root];
                signals[dofs - 1] = (double[])clip.RootHeight!.Clone();
            }
            return new DofMatrix(names, w, clip.FrameRate, signals);
        }

        /// <summary>
        /// Rotation vectors (degrees) of <c>reference^-1 * q</c> per frame, <c>[component][frame]</c>, with quaternion signs made
        /// continuous (the first frame takes the shorter rotation) so that no component jumps by 2 pi.
        /// </summary>
        public static double[][] ToRotationVectors(Quat[] rotations, Quat reference)
        {
            if (rotations == null) throw new ArgumentNullException(nameof(rotations));
            int n = rotations.Length;
            var v = new[] { new double[n], new double[n], new double[n] };
            Quat inverse = reference.Normalized().Conjugate();
            Quat previous = Quat.Identity;
            for (int f = 0; f < n; f++)
            {
                if (!rotations[f].IsFinite) throw new ArgumentException($"Rotation at frame {f} is not finite.", nameof(rotations));
                Quat d = (inverse * rotations[f].Normalized()).Normalized();
                if (f == 0 ? d.W < 0 : Quat.Dot(d, previous) < 0) d = d.Negated();
                previous = d;
                Vec3 log = d.LogContinuous();
                v[0][f] = log.X * RadToDeg; v[1][f] = log.Y * RadToDeg; v[2][f] = log.Z * RadToDeg;
            }
            return v;
        }

        /// <summary>The rotation <c>reference * exp(v)</c> of a rotation vector (degrees).</summary>
        public static Quat FromRotationVector(double xDegrees, double yDegrees, double zDegrees, Quat reference) =>
            (reference.Normalized() * Quat.Exp(new Vec3(xDegrees * DegToRad, yDegrees * DegToRad, zDegrees * DegToRad))).Normalized();

        /// <summary>
        /// The SF set skeleton of a generic rig: the bones (transform paths, parents first; each bone's parent is its
        /// nearest listed ancestor) with the reference rotations their DOFs are measured from, so playback applies the
        /// offsets the way they were measured. Bones missing from <paramref name="references"/> get the identity.
        /// </summary>
        /// <exception cref="ArgumentException">A bone is listed before one of its ancestors, or twice.</exception>
        public static SkeletonDescription Describe(IReadOnlyList<string> bonePaths, IReadOnlyDictionary<string, Quat>? references, string? motionRoot)
        {
            if (bonePaths == null) throw new ArgumentNullException(nameof(bonePaths));
            int n = bonePaths.Count;
            var joints = new string[n];
            var parents = new int[n];
            var channels = new string[n][];
            var reference = new double[n][];
            var index = new Dictionary<string, int>(StringComparer.Ordinal);
            for (int j = 0; j < n; j++)
            {
                string path = bonePaths[j] ?? throw new ArgumentException($"Bone {j} is null.", nameof(bonePaths));
                if (index.ContainsKey(path)) throw new ArgumentException($"Bone '{path}' is listed twice.", nameof(bonePaths));
                joints[j] = path;
                parents[j] = -1;
                for (string? a = GenericBonePaths.ParentPath(path); a != null; a = GenericBonePaths.ParentPath(a))
                    if (index.TryGetValue(a, out int p)) { parents[j] = p; break; }
                for (int k = 0; k < j; k++)
                    if (GenericBonePaths.IsAncestorOf(path, joints[k]))
                        throw new ArgumentException($"Bone '{joints[k]}' is listed before its ancestor '{path}'; list parents first.", nameof(bonePaths));
                index[path] = j;
                channels[j] = Array.Empty<string>();
                Quat q = references != null && references.TryGetValue(path, out Quat r) ? r.Normalized() : Quat.Identity;
                reference[j] = new[] { q.W, q.X, q.Y, q.Z };
            }
            return new SkeletonDescription
            {
                Joints = joints,
                Parents = parents,
                Channels = channels,
                Offsets = Array.Empty<double[]>(),
                RotationMode = RotationMode.LogMap,
                MotionRoot = motionRoot ?? (n > 0 ? joints[0] : ""),
                Reference = reference,
            };
        }

        /// <summary>The reference rotations an SF set skeleton stores, by joint (bone path).</summary>
        public static Dictionary<string, Quat> ReferencesOf(SkeletonDescription skeleton)
        {
            if (skeleton == null) throw new ArgumentNullException(nameof(skeleton));
            var refs = new Dictionary<string, Quat>(StringComparer.Ordinal);
            for (int j = 0; j < skeleton.Joints.Length && j < skeleton.Reference.Length; j++)
            {
                double[] r = skeleton.Reference[j];
                if (r != null && r.Length == 4) refs[skeleton.Joints[j]] = new Quat(r[0], r[1], r[2], r[3]);
            }
            return refs;
        }

        /// <summary>
        /// Rotations back from a matrix of generic DOFs (the inverse of <see cref="Encode"/>) for every bone that has all
        /// three components; bones missing from <paramref name="references"/> use the identity. Height DOFs are returned
        /// through <paramref name="heights"/> by bone path.
        /// </summary>
        public static Dictionary<string, Quat[]> Decode(DofMatrix dofs, IReadOnlyDictionary<string, Quat>? references, out Dictionary<string, double[]> heights)
        {
            if (dofs == null) throw new ArgumentNullException(nameof(dofs));
            var components = new Dictionary<string, int[]>(StringComparer.Ordinal);
            var order = new List<string>();
            heights = new Dictionary<string, double[]>(StringComparer.Ordinal);
            for (int d = 0; d < dofs.DofCount; d++)
            {
                if (!GenericBonePaths.TryParseDofName(dofs.Names[d], out string path, out int component)) continue;
                if (component < 0) { heights[path] = (double[])dofs.Signals[d].Clone(); continue; }
                if (!components.TryGetValue(path, out int[]? idx))
                {
                    components[path] = idx = new[] { -1, -1, -1 };
                    order.Add(path);
                }
                idx[component] = d;
            }
            var result = new Dictionary<string, Quat[]>(StringComparer.Ordinal);
            foreach (string path in order)
            {
                int[] idx = components[path];
                if (idx[0] < 0 || idx[1] < 0 || idx[2] < 0) continue;
                Quat reference = references != null && references.TryGetValue(path, out Quat r) ? r : Quat.Identity;
                var q = new Quat[dofs.FrameCount];
                for (int f = 0; f < q.Length; f++)
                    q[f] = FromRotationVector(dofs.Signals[idx[0]][f], dofs.Signals[idx[1]][f], dofs.Signals[idx[2]][f], reference);
                result[path] = q;
            }
            return result;
        }
    }
}
