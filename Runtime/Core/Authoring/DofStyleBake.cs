#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Core.Alignment;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;

namespace MotionStyle.Core.Authoring
{
    /// <summary>Settings of <see cref="DofStyleBake.Apply"/>.</summary>
    public sealed class DofBakeOptions
    {
        /// <summary>Style weight w of Eq. 1: 0 gives the neutral back, 1 the style as extracted, above 1 exaggerates.</summary>
        public double Weight { get; set; } = 1;
        /// <summary>Scale of the movement feature relative to posture.</summary>
        public double MovementScale { get; set; } = 1;
        /// <summary>Auto: the phase path when the set has a cycle form and the target's gait phase is known; else CoTW.</summary>
        public AlignmentMode Alignment { get; set; } = AlignmentMode.Auto;

        /// <summary>Throws <see cref="ArgumentOutOfRangeException"/> naming the first absurd setting.</summary>
        public void Validate()
        {
            if (double.IsNaN(Weight) || Weight < 0 || Weight > 10)
                throw new ArgumentOutOfRangeException(nameof(Weight), Weight, "The style weight must be in [0, 10].");
            if (double.IsNaN(MovementScale) || MovementScale < 0 || MovementScale > 10)
                throw new ArgumentOutOfRangeException(nameof(MovementScale), MovementScale, "The movement scale must be in [0, 10].");
        }
    }

    /// <summary>A styled DOF matrix and the retiming that produced it.</summary>
    public sealed class DofBakeResult
    {
        internal DofBakeResult(DofMatrix output, double[] targetFrames, double timeScale, string alignment, string[] unstyled)
        {
            Output = output; TargetFrames = targetFrames; TimeScale = timeScale; Alignment = alignment; UnstyledDofs = unstyled;
        }

        /// <summary>The styled DOFs at the set's frame rate: the target's DOFs, names and weights, retimed, with the features added.</summary>
        public DofMatrix Output { get; }
        /// <summary>For every output frame, the target's fractional frame at the set's rate it plays (use it to retime curves that are not DOFs, e.g. root motion).</summary>
        public double[] TargetFrames { get; }
        /// <summary>Output duration over the target's (temporal^w).</summary>
        public double TimeScale { get; }
        /// <summary>"phase" or "cotw".</summary>
        public string Alignment { get; }
        /// <summary>Target DOFs the set has no features for (carried over unchanged, retimed).</summary>
        public string[] UnstyledDofs { get; }
    }

    /// <summary>
    /// Style translation on DOF matrices (sampled Unity clips, e.g. humanoid muscles, which <c>StyleTranslator</c> cannot
    /// take: it needs a skeleton). The same two paths: for gaits, the target is retimed by temporal^w and the set's cycle
    /// form added at the target's own gait phase; otherwise the target is aligned to the set's neutral by CoTW, once, and
    /// the features are added along the set's warp. No foot correction: that needs a skeleton (the editor keeps the
    /// neutral's IK goals instead).
    /// </summary>
    public static class DofStyleBake
    {
        /// <summary>Applies <paramref name="set"/> to <paramref name="target"/>.</summary>
        /// <param name="set">The SF set.</param>
        /// <param name="target">The neutral to style, any rate; DOFs matched to the set's by name.</param>
        /// <param name="targetPhase">The target's gait phase per frame at its own rate, or null when unknown (not a gait).</param>
        /// <param name="options">Weight and alignment; null for defaults.</param>
        /// <exception cref="ArgumentException">No DOF of the set is in the target, the target has fewer than 2 frames, or the chosen path lacks its data.</exception>
        public static DofBakeResult Apply(SecondaryFeatureSet set, DofMatrix target, GaitPhase? targetPhase = null, DofBakeOptions? options = null)
        {
            options ??= new DofBakeOptions();
            options.Validate();
            if (set == null) throw new ArgumentNullException(nameof(set));
            if (target == null) throw new ArgumentNullException(nameof(target));
            if (target.FrameCount < 2) throw new ArgumentException($"The target has {target.FrameCount} frame(s); at least 2 are needed.", nameof(target));
            if (!(set.FrameRate > 0)) throw new ArgumentException("The SF set has no frame rate.", nameof(set));

            var setIndex = new Dictionary<string, int>(StringComparer.Ordinal);
            for (int d = 0; d < set.DofCount; d++) setIndex[set.Dofs[d].Name] = d;
            var featureOf = new int[target.DofCount];
            var unstyled = new List<string>();
            int matched = 0;
            for (int d = 0; d < target.DofCount; d++)
            {
                featureOf[d] = setIndex.TryGetValue(target.Names[d], out int k) ? k : -1;
                if (featureOf[d] < 0) unstyled.Add(target.Names[d]); else matched++;
            }
            if (matched == 0)
                throw new ArgumentException("The target shares no DOF with the SF set: is it of the same rig (humanoid or the same generic skeleton)?", nameof(target));

            double rate = set.FrameRate;
            DofMatrix t = Math.Abs(target.FrameRate - rate) < 1e-9 ? target : target.Resample(rate);
            int mT = t.FrameCount;
            double w = options.Weight;
            bool usePhase = options.Alignment == AlignmentMode.Phase || (options.Alignment == AlignmentMode.Auto && set.Cycle != null && targetPhase != null);
            if (usePhase && (set.Cycle == null || targetPhase == null))
                throw new ArgumentException(set.Cycle == null ? "The SF set has no cycle form (its source was not a gait)." : "The target's gait phase is unknown: phase alignment is impossible.", nameof(options));

            double scale = Math.Pow(set.Temporal, w);
            int m = Math.Max(2, (int)Math.Round((mT - 1) * scale) + 1);
            var tau = new double[m];
            var output = new double[t.DofCount][];
            if (usePhase)
            {
                for (int i = 0; i < m; i++) tau[i] = Math.Min(i / scale, mT - 1);
                var atTargetRate = new double[m];
                for (int i = 0; i < m; i++) atTargetRate[i] = tau[i] * target.FrameRate / rate;
                double[] phase = Resampling.AtFrames(targetPhase!.Phase, atTargetRate);
                for (int d = 0; d < t.DofCount; d++)
                {
                    double[] value = Resampling.AtFrames(t.Signals[d], tau);
                    int k = featureOf[d];
                    if (k >= 0)
                        for (int i = 0; i < m; i++)
                            value[i] += w * (CycleFolding.Sample(set.Cycle!.Posture, k, phase[i]) + options.MovementScale * CycleFolding.Sample(set.Cycle.Movement, k, phase[i]));
                    output[d] = value;
                }
            }
            else
            {
                double[] targetFrameOfNeutralFrame = AlignToNeutral(set, t, featureOf);
                var styleFrames = new double[m];
                for (int i = 0; i < m; i++)
                {
                    styleFrames[i] = set.FrameCount > 1 ? i * (set.FrameCount - 1) / (double)(m - 1) : 0;
                    double g = Interpolate(set.WarpPath, styleFrames[i]);
                    tau[i] = Interpolate(targetFrameOfNeutralFrame, g);
                }
                for (int d = 0; d < t.DofCount; d++)
                {
                    double[] value = Resampling.AtFrames(t.Signals[d], tau);
                    int k = featureOf[d];
                    if (k >= 0)
                        for (int i = 0; i < m; i++)
                            value[i] += w * (FrameMajorAt(set.Posture, k, styleFrames[i]) + options.MovementScale * FrameMajorAt(set.Movement, k, styleFrames[i]));
                    output[d] = value;
                }
            }
            var styled = new DofMatrix((string[])t.Names.Clone(), (double[])t.Weights.Clone(), rate, output);
            return new DofBakeResult(styled, tau, scale, usePhase ? "phase" : "cotw", unstyled.ToArray());
        }

        // Target frame (at the set's rate) of every frame of the set's neutral, by CoTW over the shared DOFs.
        static double[] AlignToNeutral(SecondaryFeatureSet set, DofMatrix target, int[] featureOf)
        {
            if (set.NeutralSignals.Length < 2)
                throw new ArgumentException("The SF set holds no neutral signals to align the target to (CoTW path).", nameof(set));
            var reference = new List<double[]>();
            var sample = new List<double[]>();
            var weights = new List<double>();
            for (int d = 0; d < target.DofCount; d++)
            {
                int k = featureOf[d];
                if (k < 0) continue;
                var column = new double[set.NeutralSignals.Length];
                for (int f = 0; f < column.Length; f++) column[f] = set.NeutralSignals[f][k];
                reference.Add(column);
                sample.Add(target.Signals[d]);
                weights.Add(set.Dofs[k].Weight);
            }
            CotwResult warp = Cotw.Align(reference.ToArray(), sample.ToArray(), weights.ToArray(), set.FrameRate, new CotwOptions());
            return warp.SampleFrameOfReferenceFrame;
        }

        static double Interpolate(double[] values, double at)
        {
            if (values.Length == 0) return at;
            if (values.Length == 1 || at <= 0) return values[0];
            if (at >= values.Length - 1) return values[values.Length - 1];
            int k = (int)at;
            return values[k] + (values[k + 1] - values[k]) * (at - k);
        }

        static double FrameMajorAt(double[][] frames, int dof, double at)
        {
            if (frames.Length == 0) return 0;
            if (frames.Length == 1 || at <= 0) return frames[0][dof];
            if (at >= frames.Length - 1) return frames[frames.Length - 1][dof];
            int k = (int)at;
            return frames[k][dof] + (frames[k + 1][dof] - frames[k][dof]) * (at - k);
        }
    }
}
