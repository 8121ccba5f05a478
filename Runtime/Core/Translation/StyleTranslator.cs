#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Core.Alignment;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Signal;

namespace MotionStyle.Core.Translation
{
    /// <summary>
    /// Style translation: adds an SF set's posture and movement to a neutral clip of the same skeleton, times the
    /// result by the temporal feature, and corrects the feet.
    /// </summary>
    /// <remarks>
    /// Cyclic actions use the phase path by default: the target is retimed uniformly by temporal^w and the set's cycle
    /// form is added at the target's own gait phase, so the style's leg motion stays in step with the target's feet
    /// (uniform stretching of whole-clip features puts them out of phase: contact frames fell from ~50 % to under 5 %
    /// on the shared clips). Other actions align the target to the set's neutral by CoTW, once.
    /// </remarks>
    public static class StyleTranslator
    {
        /// <summary>Applies <paramref name="set"/> to <paramref name="target"/>.</summary>
        /// <exception cref="ArgumentException">The target's skeleton does not match the set's (the message says how).</exception>
        public static TranslationResult Apply(SecondaryFeatureSet set, MotionClip target, TranslationOptions? options = null) =>
            Apply(new[] { new WeightedFeatureSet(set, 1) }, target, options);

        /// <summary>
        /// Applies a blend of sets (moods mixed by weight, Eq. 1 with several secondary themes): posture and movement are
        /// summed by weight, cadence and walking speed combine geometrically (prod T_i^w_i). <see cref="TranslationOptions.Weight"/>
        /// scales the whole blend. Several sets need cycle forms (gaits) and the same DOFs.
        /// </summary>
        /// <exception cref="ArgumentException">No sets, negative weights, sets with other DOFs, or several sets without cycle forms.</exception>
        public static TranslationResult Apply(IReadOnlyList<WeightedFeatureSet> sets, MotionClip target, TranslationOptions? options = null)
        {
            options ??= new TranslationOptions();
            options.Validate();
            if (sets == null || sets.Count == 0) throw new ArgumentException("At least one SF set is needed.", nameof(sets));
            SecondaryFeatureSet set = sets[0].Set ?? throw new ArgumentNullException(nameof(sets));
            foreach (WeightedFeatureSet ws in sets)
            {
                if (ws.Set == null) throw new ArgumentNullException(nameof(sets));
                if (!(ws.Weight >= 0) || ws.Weight > 10) throw new ArgumentOutOfRangeException(nameof(sets), ws.Weight, $"Weight of '{ws.Set.StyleClip}' must be in [0, 10].");
                if (ws.Set.DofCount != set.DofCount) throw new ArgumentException($"'{ws.Set.StyleClip}' has {ws.Set.DofCount} DOFs, '{set.StyleClip}' {set.DofCount}: blended sets need the same DOFs.", nameof(sets));
                for (int d = 0; d < set.DofCount; d++)
                    if (ws.Set.Dofs[d].Name != set.Dofs[d].Name) throw new ArgumentException($"DOF {d} is '{ws.Set.Dofs[d].Name}' in '{ws.Set.StyleClip}' but '{set.Dofs[d].Name}' in '{set.StyleClip}'.", nameof(sets));
                if (sets.Count > 1 && ws.Set.Cycle == null) throw new ArgumentException($"'{ws.Set.StyleClip}' has no cycle form: only gait sets blend.", nameof(sets));
            }
            if (target == null) throw new ArgumentNullException(nameof(target));
            if (target.FrameCount < 2) throw new ArgumentException($"Target '{target.Name}' has {target.FrameCount} frame(s); at least 2 are needed.", nameof(target));
            DofLayout layout = SkeletonDescriptions.LayoutFor(set, target.Skeleton);
            EncodedMotion encoded = DofEncoder.Encode(target, layout);
            double rate = set.FrameRate, targetRate = target.FrameRate;
            DofMatrix t = Math.Abs(encoded.Dofs.FrameRate - rate) < 1e-9 ? encoded.Dofs : encoded.Dofs.Resample(rate);
            int mT = t.FrameCount, dofs = t.DofCount;
            double w = options.Weight;

            GaitPhase? targetPhase = GaitAnalysis.TryPhase(target);
            bool usePhase = options.Alignment == AlignmentMode.Phase || sets.Count > 1 || (options.Alignment == AlignmentMode.Auto && set.Settings.Alignment != "cotw" && set.Cycle != null && targetPhase != null);
            if (usePhase && (set.Cycle == null || targetPhase == null))
                throw new ArgumentException(set.Cycle == null ? "The SF set has no cycle form (its source was not a gait)." : $"Target '{target.Name}' is not a gait: phase alignment is impossible.", nameof(options));

            // Cadence from the temporal feature; for gaits with a known speed ratio, duration from the walking speed.
            double logCadence = 0, logDuration = 0;
            bool speedKnown = true;
            foreach (WeightedFeatureSet ws in sets)
            {
                logCadence += ws.Weight * Math.Log(ws.Set.Temporal);
                if (ws.Set.SpeedRatio.HasValue) logDuration -= ws.Weight * Math.Log(ws.Set.SpeedRatio.Value);
                else speedKnown = false;
            }
            double cadence = Math.Exp(w * logCadence);
            double scale = usePhase && speedKnown && options.GaitDuration == GaitDuration.Speed ? Math.Exp(w * logDuration) : cadence;
            int m = Math.Max(2, (int)Math.Round((mT - 1) * scale) + 1);
            var tau = new double[m]; // target frame (analysis rate) of each output frame's pose
            double[] pathFrames;
            RootTrack? root = null;
            var output = new double[dofs][];
            for (int d = 0; d < dofs; d++) output[d] = new double[m];

            if (usePhase)
            {
                double[] targetPhaseAtRate = Resampling.AtFrames(targetPhase!.Phase, Scale(Resampling.UniformFrames(mT, mT), targetRate / rate));
                GaitRetiming plan = GaitRetiming.Plan(targetPhaseAtRate, m, cadence);
                pathFrames = plan.PathFrame;
                double toTarget = targetRate / rate;
                root = RootRetiming.Compose(encoded.Root, targetPhase.PeriodSeconds * targetRate, Scale(plan.PathFrame, toTarget),
                    Scale(plan.FrameA, toTarget), Scale(plan.FrameB, toTarget), plan.BlendB);
                for (int i = 0; i < m; i++) tau[i] = plan.BlendB[i] < 0.5 ? plan.FrameA[i] : plan.FrameB[i];
                for (int d = 0; d < dofs; d++)
                {
                    double[] valueA = Resampling.AtFrames(t.Signals[d], plan.FrameA);
                    double[] valueB = Resampling.AtFrames(t.Signals[d], plan.FrameB);
                    for (int i = 0; i < m; i++)
                    {
                        double phase = plan.PhaseCycles[i];
                        double value = valueA[i] + plan.BlendB[i] * (valueB[i] - valueA[i]);
                        double offset = 0;
                        foreach (WeightedFeatureSet ws in sets)
                            offset += ws.Weight * (CycleFolding.Sample(ws.Set.Cycle!.Posture, d, phase) + options.MovementScale * CycleFolding.Sample(ws.Set.Cycle.Movement, d, phase));
                        output[d][i] = value + w * offset;
                    }
                }
            }
            else
            {
                double[] targetFrameOfNeutralFrame = AlignToNeutral(set, t);
                var styleFrames = new double[m];
                for (int i = 0; i < m; i++)
                {
                    double y = m > 1 ? i * (set.FrameCount - 1) / (double)(m - 1) : 0;
                    styleFrames[i] = y;
                    double g = LinearInterpolation.At(set.WarpPath, y);
                    tau[i] = LinearInterpolation.At(targetFrameOfNeutralFrame, g);
                }
                pathFrames = tau;
                for (int d = 0; d < dofs; d++)
                {
                    double[] value = Resampling.AtFrames(t.Signals[d], tau);
                    for (int i = 0; i < m; i++)
                        output[d][i] = value[i] + w * (FrameMajorAt(set.Posture, d, styleFrames[i]) + options.MovementScale * FrameMajorAt(set.Movement, d, styleFrames[i]));
                }
            }

            root ??= encoded.Root.Sample(Scale(pathFrames, targetRate / rate));
            MotionClip styled = DofEncoder.Decode(t.WithSignals(output), root, layout, target, target.Name + "_styled");
            double outRate = options.OutputFrameRate ?? targetRate;
            if (Math.Abs(outRate - rate) > 1e-9) styled = ClipResampling.Resample(styled, outRate).WithName(target.Name + "_styled");

            FootContacts? contacts = null;
            SkateReport? before = null, after = null;
            LegRig? legs = TryLegs(target.Skeleton);
            if (legs != null)
            {
                FootContacts targetContacts = FootContactDetector.Detect(target, legs);
                contacts = MapContacts(targetContacts, tau, rate, targetRate, styled.FrameCount, outRate);
                before = SkateMetric.Measure(styled, legs, contacts);
                if (options.FootCorrection && w > 0)
                {
                    styled = FootPlantCorrection.Apply(styled, legs, contacts, new CorrectionOptions());
                    after = SkateMetric.Measure(styled, legs, contacts);
                }
            }
            return new TranslationResult(styled, usePhase ? "phase" : "cotw", scale, cadence, contacts, before, after);
        }

        static double[] AlignToNeutral(SecondaryFeatureSet set, DofMatrix target)
        {
            if (set.NeutralSignals.Length < 2)
                throw new ArgumentException("The SF set holds no neutral signals to align the target to (CoTW path).", nameof(set));
            double[][] neutral = FeatureExtractor.Transpose(set.NeutralSignals);
            var weights = new double[set.Dofs.Length];
            for (int d = 0; d < weights.Length; d++) weights[d] = set.Dofs[d].Weight;
            CotwResult warp = Cotw.Align(neutral, target.Signals, weights, set.FrameRate, new CotwOptions());
            return warp.SampleFrameOfReferenceFrame;
        }

        static FootContacts MapContacts(FootContacts source, double[] tau, double analysisRate, double targetRate, int frames, double outRate)
        {
            var left = new bool[frames];
            var right = new bool[frames];
            for (int k = 0; k < frames; k++)
            {
                double i = Math.Min(k * analysisRate / outRate, tau.Length - 1);
                double targetFrame = LinearInterpolation.At(tau, i) * targetRate / analysisRate;
                int nearest = Math.Max(0, Math.Min(source.FrameCount - 1, (int)Math.Round(targetFrame)));
                left[k] = source.Left.InContact[nearest];
                right[k] = source.Right.InContact[nearest];
            }
            return new FootContacts(new FootContactTrack(left), new FootContactTrack(right), outRate, source.AnkleFloorCm, source.ToeFloorCm);
        }

        static LegRig? TryLegs(Skeleton skeleton)
        {
            try { return LegDetection.Detect(skeleton); }
            catch (ArgumentException) { return null; }
        }

        static double[] Scale(double[] frames, double factor)
        {
            var r = new double[frames.Length];
            for (int i = 0; i < r.Length; i++) r[i] = frames[i] * factor;
            return r;
        }


        static double FrameMajorAt(double[][] frames, int dof, double at)
        {
            if (frames.Length == 1 || at <= 0) return frames[0][dof];
            if (at >= frames.Length - 1) return frames[frames.Length - 1][dof];
            int k = (int)at;
            return frames[k][dof] + (frames[k + 1][dof] - frames[k][dof]) * (at - k);
        }
    }
}
