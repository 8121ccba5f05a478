#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Authoring.Alignment;
using MotionStyle.Core.Features;
using MotionStyle.Core.Signal;

namespace MotionStyle.Authoring.Translation
{
    /// <summary>
    /// Binds a non-cyclic SF set to a neutral clip it was not extracted from, once, at bind time: the clip is
    /// aligned to the set's reference neutral by CoTW (the same composition the translator and the bake use), and the result is
    /// kept as "which target frame belongs to each style frame", which is what playback reads (the player's neutral
    /// binding stores this map as it is: inverting it would turn a held stretch into a ramp, see
    /// <c>StyleApplication.ForTimelineOfClip</c>).
    /// </summary>
    public static class ClipAlignment
    {
        /// <summary>
        /// For every frame of the set's style clip, the target frame aligned to it: style frame y -&gt; the set's neutral
        /// frame <c>WarpPath[y]</c> -&gt; the target frame CoTW aligns to that neutral frame. The one composition of
        /// "target -&gt; neutral -&gt; style frame" every caller uses (translation, bake, playback binding).
        /// </summary>
        /// <param name="set">The SF set (its neutral signals and warp).</param>
        /// <param name="targetSignals">The target, DOF-major <c>[dof][frame]</c> in the set's DOF order at the set's rate; a null row is a DOF the target lacks (left out of the alignment).</param>
        /// <param name="options">CoTW settings; null for the defaults.</param>
        /// <exception cref="ArgumentException">The set holds no neutral signals or no warp path of its frames, the DOF counts differ, or no DOF is shared.</exception>
        public static double[] TargetFramesOfStyleFrames(SecondaryFeatureSet set, double[]?[] targetSignals, CotwOptions? options = null)
        {
            if (set == null) throw new ArgumentNullException(nameof(set));
            if (targetSignals == null) throw new ArgumentNullException(nameof(targetSignals));
            if (set.Neutral.Signals.Length < 2)
                throw new ArgumentException("The SF set holds no neutral signals to align the target to (CoTW path).", nameof(set));
            if (targetSignals.Length != set.DofCount)
                throw new ArgumentException($"The target has {targetSignals.Length} DOFs, the SF set {set.DofCount}.", nameof(targetSignals));
            // A made-up linear warp would apply the style out of step with its neutral (skate 3.85 cm/frame instead of 2.20).
            if (set.Neutral.WarpPath.Length != set.Source.FrameCount)
                throw new ArgumentException($"'{set.Source.StyleClip}' has a warp path of {set.Neutral.WarpPath.Length} of its {set.Source.FrameCount} frames, which the CoTW path needs: re-extract it with --keep-signals, or apply it by phase.", nameof(set));
            var reference = new List<double[]>();
            var sample = new List<double[]>();
            var weights = new List<double>();
            for (int d = 0; d < set.DofCount; d++)
            {
                double[]? signal = targetSignals[d];
                if (signal == null) continue;
                var column = new double[set.Neutral.Signals.Length];
                for (int f = 0; f < column.Length; f++) column[f] = set.Neutral.Signals[f][d];
                reference.Add(column);
                sample.Add(signal);
                weights.Add(set.Dofs[d].Weight);
            }
            if (sample.Count == 0) throw new ArgumentException("The target shares no DOF with the SF set.", nameof(targetSignals));
            CotwResult warp = Cotw.Align(reference.ToArray(), sample.ToArray(), weights.ToArray(), set.Source.FrameRate, options ?? new CotwOptions());
            double[] targetFrameOfNeutralFrame = warp.SampleFrameOfReferenceFrame;
            var result = new double[Math.Max(1, set.Source.FrameCount)];
            for (int y = 0; y < result.Length; y++)
            {
                result[y] = LinearInterpolation.At(targetFrameOfNeutralFrame, set.Neutral.WarpPath[y]);
            }
            return result;
        }
    }
}
