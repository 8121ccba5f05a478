using System;
using System.Collections.Generic;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Motion;

namespace MotionStyle.Authoring.Sampling
{
    /// <summary>
    /// A stylistic clip and its neutral library as DOF matrices with the same DOFs in the same order, ready for
    /// <c>FeatureExtractor.Extract(DofMatrix, ...)</c>: DOFs some clip lacks are dropped, and DOFs constant in the stylistic
    /// clip get weight 0 (the conventions: constant DOFs take no part in similarity or warping).
    /// </summary>
    public sealed class ExtractionInputs
    {
        ExtractionInputs(DofMatrix style, DofMatrix[] neutrals, string[] dropped, string[] constant)
        {
            Style = style; Neutrals = neutrals; DroppedDofs = dropped; ConstantDofs = constant;
        }

        /// <summary>Range below which a DOF counts as constant, in its units (degrees, muscle units or height units).</summary>
        public const double ConstantRange = DofLayout.ConstantRange; // one threshold for what counts as constant

        /// <summary>Shortest clip the extraction analyses, seconds (<see cref="FeatureExtractor.MinimumSeconds"/>).</summary>
        public const double MinimumSeconds = FeatureExtractor.MinimumSeconds;

        /// <summary>Throws, naming the clip, when <paramref name="clip"/> is too short to analyse.</summary>
        /// <exception cref="MotionDataException">The clip lasts less than <see cref="MinimumSeconds"/>.</exception>
        public static void CheckDuration(DofMatrix clip, string name)
        {
            if (clip == null) throw new ArgumentNullException(nameof(clip));
            FeatureExtractor.CheckDuration(name, clip.DurationSeconds, clip.FrameCount, clip.FrameRate);
        }

        /// <summary>The stylistic clip, restricted to the common DOFs, with constant DOFs at weight 0.</summary>
        public DofMatrix Style { get; }
        /// <summary>The neutrals, same DOFs and weights as <see cref="Style"/>.</summary>
        public DofMatrix[] Neutrals { get; }
        /// <summary>DOFs of the stylistic clip that some neutral lacks (left out).</summary>
        public string[] DroppedDofs { get; }
        /// <summary>DOFs constant in the stylistic clip (weight set to 0).</summary>
        public string[] ConstantDofs { get; }

        /// <summary>Aligns <paramref name="neutrals"/> to the DOFs of <paramref name="style"/>.</summary>
        /// <exception cref="ArgumentException">No neutrals, or no DOF is shared by every clip.</exception>
        public static ExtractionInputs Prepare(DofMatrix style, IReadOnlyList<DofMatrix> neutrals)
        {
            if (style == null) throw new ArgumentNullException(nameof(style));
            if (neutrals == null || neutrals.Count == 0) throw new ArgumentException("At least one neutral is needed.", nameof(neutrals));
            var keep = new List<int>();
            var dropped = new List<string>();
            for (int d = 0; d < style.DofCount; d++)
            {
                bool everywhere = true;
                foreach (DofMatrix n in neutrals)
                    if ((n ?? throw new ArgumentException("A neutral is null.", nameof(neutrals))).IndexOf(style.Names[d]) < 0) { everywhere = false; break; }
                if (everywhere) keep.Add(d); else dropped.Add(style.Names[d]);
            }
            if (keep.Count == 0)
                throw new ArgumentException("The stylistic clip and the neutrals share no DOF: are they of the same rig (humanoid or the same generic skeleton)?", nameof(neutrals));

            var names = new string[keep.Count];
            var weights = new double[keep.Count];
            var signals = new double[keep.Count][];
            var constant = new List<string>();
            for (int i = 0; i < keep.Count; i++)
            {
                int d = keep[i];
                names[i] = style.Names[d];
                signals[i] = style.Signals[d];
                bool flat = IsConstant(style.Signals[d]);
                if (flat) constant.Add(names[i]);
                weights[i] = flat ? 0 : style.Weights[d];
            }
            var y = new DofMatrix(names, weights, style.FrameRate, signals);
            var n2 = new DofMatrix[neutrals.Count];
            for (int k = 0; k < n2.Length; k++)
            {
                var s = new double[names.Length][];
                for (int i = 0; i < names.Length; i++) s[i] = neutrals[k].Signals[neutrals[k].IndexOf(names[i])];
                n2[k] = new DofMatrix(names, weights, neutrals[k].FrameRate, s);
            }
            return new ExtractionInputs(y, n2, dropped.ToArray(), constant.ToArray());
        }

        static bool IsConstant(double[] s)
        {
            if (s.Length == 0) return true;
            double min = s[0], max = s[0];
            foreach (double v in s) { if (v < min) min = v; if (v > max) max = v; }
            return max - min < ConstantRange;
        }
    }
}
