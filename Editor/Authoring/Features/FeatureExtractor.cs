#nullable enable
using System;
using System.Collections.Generic;
using System.Diagnostics;
using MotionStyle.Core.Alignment;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Signal;

namespace MotionStyle.Core.Features
{
    /// <summary>
    /// Etemad and Arya's extraction: choose the neutral by G after CoTW (Eq. 3), find omega (Eq. 9) by J or J_seq,
    /// movement Y - Y_approx (Eq. 10), posture per segment (Eq. 12) smoothed (Eq. 13) and averaged (Eq. 11),
    /// temporal ratio (Eq. 14, in seconds) and the cycle-based ratio (which one is the set's Temporal: <see cref="ExtractionOptions.Temporal"/>),
    /// and for gaits the cycle form.
    /// </summary>
    public static class FeatureExtractor
    {
        /// <summary>Extracts the SF set of <paramref name="style"/> against a library of <paramref name="neutrals"/> (BVH clips).</summary>
        /// <exception cref="ArgumentException">No neutrals, mismatched skeletons, or a clip too short or constant (the message names it).</exception>
        public static ExtractionResult Extract(MotionClip style, IReadOnlyList<MotionClip> neutrals, ExtractionOptions? options = null)
        {
            options ??= new ExtractionOptions();
            options.Validate();
            if (style == null) throw new ArgumentNullException(nameof(style));
            if (neutrals == null || neutrals.Count == 0) throw new ArgumentException("At least one neutral clip is needed.", nameof(neutrals));
            return Extract(style, new NeutralLibrary(neutrals), options);
        }

        /// <summary>
        /// Extracts against a <see cref="NeutralLibrary"/> prepared once, so a batch does not redo per clip what depends on
        /// the neutrals alone; the result is the same as with the clips themselves.
        /// </summary>
        public static ExtractionResult Extract(MotionClip style, NeutralLibrary library, ExtractionOptions? options = null)
        {
            options ??= new ExtractionOptions();
            options.Validate();
            if (style == null) throw new ArgumentNullException(nameof(style));
            if (library == null) throw new ArgumentNullException(nameof(library));
            IReadOnlyList<MotionClip> neutrals = library.Clips;
            var watch = Stopwatch.StartNew();
            var all = new List<MotionClip>(neutrals.Count + 1) { style };
            all.AddRange(neutrals);
            foreach (MotionClip clip in all)
                if (clip.DurationSeconds < 0.25)
                    throw new ArgumentException($"Clip '{clip.Name}' is {clip.FrameCount} frames ({clip.DurationSeconds:0.###} s): too short to analyse (at least 0.25 s).", nameof(neutrals));
            DofLayout layout = DofLayout.Create(all, options.RotationMode);
            EncodedMotion styleEncoded = DofEncoder.Encode(style, layout, options.WeightOfJoint);
            DofMatrix y = AtAnalysisRate(styleEncoded.Dofs, options);
            GaitPhase? styleGait = GaitAnalysis.TryPhase(style);
            var n = new DofMatrix[neutrals.Count];
            var neutralPhases = new PhaseInfo?[neutrals.Count];
            var durations = new double[neutrals.Count];
            var speeds = new double[neutrals.Count];
            for (int i = 0; i < n.Length; i++)
            {
                EncodedMotion encoded = DofEncoder.Encode(neutrals[i], layout, options.WeightOfJoint);
                n[i] = AtAnalysisRate(encoded.Dofs, options);
                GaitPhase? gait = library.Gait(i);
                neutralPhases[i] = PhaseInfo.From(gait, neutrals[i].FrameRate, n[i]);
                durations[i] = neutrals[i].DurationSeconds;
                speeds[i] = WalkingSpeed.MeanCmPerSecond(encoded.Root, neutrals[i].FrameRate, gait?.PeriodSeconds ?? SpeedWindowSeconds);
            }
            double styleSpeed = WalkingSpeed.MeanCmPerSecond(styleEncoded.Root, style.FrameRate, styleGait?.PeriodSeconds ?? SpeedWindowSeconds);
            return Run(y, n, options, style.Name, Names(neutrals), PhaseInfo.From(styleGait, style.FrameRate, y), neutralPhases,
                style.DurationSeconds, durations, SkeletonDescriptions.Describe(layout), watch, styleSpeed, speeds);
        }

        /// <summary>
        /// Extracts from DOF matrices (e.g. sampled Unity clips) with the same DOF names. Gait phases, where known, are given
        /// per frame of each matrix (at its own rate); without them the CoTW path is used and no cycle form is made.
        /// Ground speeds, where measured (mean horizontal root speed in cm/s, e.g. from root motion), give the set its
        /// speed ratio, which sets how fast a translated gait covers ground.
        /// </summary>
        public static ExtractionResult Extract(DofMatrix style, IReadOnlyList<DofMatrix> neutrals, ExtractionOptions? options, string styleName,
            IReadOnlyList<string> neutralNames, GaitPhase? stylePhase = null, IReadOnlyList<GaitPhase?>? neutralPhases = null,
            double? styleSpeedCmPerSecond = null, IReadOnlyList<double>? neutralSpeedsCmPerSecond = null)
        {
            if (neutralSpeedsCmPerSecond != null && neutrals != null && neutralSpeedsCmPerSecond.Count != neutrals.Count)
                throw new ArgumentException($"{neutralSpeedsCmPerSecond.Count} neutral speeds for {neutrals.Count} neutrals.", nameof(neutralSpeedsCmPerSecond));
            options ??= new ExtractionOptions();
            options.Validate();
            if (style == null) throw new ArgumentNullException(nameof(style));
            if (neutrals == null || neutrals.Count == 0) throw new ArgumentException("At least one neutral is needed.", nameof(neutrals));
            if (neutralNames == null || neutralNames.Count != neutrals.Count) throw new ArgumentException("One name per neutral is needed.", nameof(neutralNames));
            var watch = Stopwatch.StartNew();
            foreach (DofMatrix d in neutrals)
            {
                if (d.DofCount != style.DofCount) throw new ArgumentException($"DOF counts differ ({d.DofCount} vs {style.DofCount}).", nameof(neutrals));
                for (int k = 0; k < d.DofCount; k++)
                    if (d.Names[k] != style.Names[k]) throw new ArgumentException($"DOF {k} is '{d.Names[k]}' in a neutral and '{style.Names[k]}' in the style.", nameof(neutrals));
            }
            foreach (DofMatrix d in Concat(style, neutrals))
                if (d.DurationSeconds < 0.25) throw new ArgumentException($"A clip lasts {d.DurationSeconds:0.###} s: too short to analyse (at least 0.25 s).", nameof(neutrals));
            DofMatrix y = AtAnalysisRate(style, options);
            var n = new DofMatrix[neutrals.Count];
            var phases = new PhaseInfo?[neutrals.Count];
            var durations = new double[neutrals.Count];
            for (int i = 0; i < n.Length; i++)
            {
                n[i] = AtAnalysisRate(neutrals[i], options);
                phases[i] = PhaseInfo.From(neutralPhases != null && i < neutralPhases.Count ? neutralPhases[i] : null, neutrals[i].FrameRate, n[i]);
                durations[i] = neutrals[i].DurationSeconds;
            }
            var names = new string[neutralNames.Count];
            for (int i = 0; i < names.Length; i++) names[i] = neutralNames[i];
            double[]? speeds = null;
            if (styleSpeedCmPerSecond.HasValue && neutralSpeedsCmPerSecond != null)
            {
                speeds = new double[neutralSpeedsCmPerSecond.Count];
                for (int i = 0; i < speeds.Length; i++) speeds[i] = neutralSpeedsCmPerSecond[i];
            }
            return Run(y, n, options, styleName, names, PhaseInfo.From(stylePhase, style.FrameRate, y), phases, style.DurationSeconds, durations,
                new SkeletonDescription(), watch, speeds != null ? styleSpeedCmPerSecond!.Value : 0, speeds);
        }

        static ExtractionResult Run(DofMatrix y, DofMatrix[] neutrals, ExtractionOptions options, string styleName, string[] neutralNames,
            PhaseInfo? stylePhase, PhaseInfo?[] neutralPhases, double styleSeconds, double[] neutralSeconds, SkeletonDescription skeleton, Stopwatch watch,
            double styleSpeed = 0, double[]? neutralSpeeds = null)
        {
            double weightSum = 0;
            foreach (double w in y.Weights) weightSum += w;
            if (weightSum <= 0)
                throw new ArgumentException($"Clip '{styleName}' is constant: no DOF moves, so it has no style to extract.", nameof(y));
            // Similarity and warping share one weight set (the paper sets them equal): the style's.
            var n = new DofMatrix[neutrals.Length];
            for (int i = 0; i < n.Length; i++) n[i] = new DofMatrix(neutrals[i].Names, y.Weights, neutrals[i].FrameRate, neutrals[i].Signals);

            // Neutral selection by G after CoTW (Eqs. 2-3).
            var scores = new NeutralScore[n.Length];
            bool searched = options.Cotw.SegmentLengthFrames == null || options.Cotw.SlackFrames == null;
            bool screen = searched && options.NeutralSearch == NeutralSearch.Screened && n.Length > 1;
            CotwOptions selection = screen ? ScreeningCotw(y.FrameRate, options.Cotw) : options.Cotw;
            CotwResult? bestWarp = null;
            int best = 0;
            for (int i = 0; i < n.Length; i++)
            {
                CotwResult warp = AlignOrUniform(y, n[i], selection, options.Cotw);
                scores[i] = new NeutralScore { Neutral = neutralNames[i], Score = warp.Score };
                if (bestWarp == null || warp.Score > bestWarp.Score) { bestWarp = warp; best = i; }
            }
            if (screen)
            {
                // The winner's alignment is refined over the whole grid; its score can only rise.
                CotwResult refined = Cotw.Align(y.Signals, n[best].Signals, y.Weights, y.FrameRate, options.Cotw);
                if (refined.Score >= bestWarp!.Score) bestWarp = refined;
                scores[best].Score = bestWarp.Score;
            }
            DofMatrix neutral = n[best];
            PhaseInfo? neutralPhase = neutralPhases[best];

            // Temporal: Eq. 14 in seconds, and the ratio of gait-cycle periods.
            double temporalLength = styleSeconds / neutralSeconds[best];
            double? temporalCycle = stylePhase != null && neutralPhase != null ? stylePhase.PeriodSeconds / neutralPhase.PeriodSeconds : (double?)null;
            bool useCycleRatio = options.Temporal == TemporalRatio.Cycle && temporalCycle.HasValue;

            bool usePhase = options.Alignment == AlignmentMode.Phase || (options.Alignment == AlignmentMode.Auto && stylePhase != null && neutralPhase != null);
            if (usePhase && (stylePhase == null || neutralPhase == null))
                throw new ArgumentException($"Phase alignment needs gaits, but '{(stylePhase == null ? styleName : neutralNames[best])}' shows no alternating steps.", nameof(options));

            double[] warpPath;
            double[][] warped;
            if (usePhase)
            {
                warpPath = PhaseAlignment.NeutralFramesForPhases(stylePhase!.Phase, neutralPhase!.Phase);
                warped = new double[neutral.DofCount][];
                for (int d = 0; d < warped.Length; d++) warped[d] = Resampling.AtFrames(neutral.Signals[d], warpPath);
            }
            else
            {
                warpPath = bestWarp!.SampleFrameOfReferenceFrame;
                warped = bestWarp.Warped;
            }

            OmegaSearch.Result omega = OmegaSearch.Run(y, warped, options);
            int dofs = y.DofCount, m = y.FrameCount;
            var movement = new double[dofs][];
            var postureSegments = new double[dofs][];
            var posture = new double[dofs][];
            var postureAverage = new double[dofs];
            var dofFeatures = new DofFeature[dofs];
            for (int d = 0; d < dofs; d++)
            {
                double[] approx = omega.Approximation[d];
                movement[d] = new double[m];
                for (int f = 0; f < m; f++) movement[d][f] = y.Signals[d][f] - approx[f];
                postureSegments[d] = PostureFeature.Segments(approx, warped[d], omega.CueFrames[d]);
                posture[d] = SmoothingSpline.Smooth(postureSegments[d], options.PostureSmoothing);
                postureAverage[d] = PostureFeature.Average(approx, warped[d]);
                dofFeatures[d] = new DofFeature { Name = y.Names[d], Weight = y.Weights[d], Omega = omega.OmegaHz[d] };
            }

            var set = new SecondaryFeatureSet
            {
                FrameRate = y.FrameRate,
                FrameCount = m,
                TemporalLength = temporalLength,
                TemporalCycle = temporalCycle,
                Temporal = useCycleRatio ? temporalCycle!.Value : temporalLength,
                TemporalSource = useCycleRatio ? "cycle" : "length",
                SpeedRatio = neutralSpeeds != null && neutralSpeeds[best] > MinTravelCmPerSecond && styleSpeed > MinTravelCmPerSecond ? styleSpeed / neutralSpeeds[best] : (double?)null,
                Dofs = dofFeatures,
                Movement = Transpose(movement),
                Posture = Transpose(posture),
                PostureAverage = postureAverage,
                Neutral = neutralNames[best],
                Similarity = scores,
                WarpPath = warpPath,
                NeutralFrameCount = neutral.FrameCount,
                NeutralSignals = Transpose(neutral.Signals),
                StyleClip = styleName,
                NeutralClips = neutralNames,
                Skeleton = skeleton,
                Omega = omega.Curves,
                Settings = new ExtractionSettings
                {
                    OmegaMode = options.OmegaMode == OmegaMode.PerDof ? "perDof" : "sequence",
                    CueFit = options.CueFit == CueFit.LeastSquares ? "leastSquares" : "interpolating",
                    CotwSegmentFrames = bestWarp!.SegmentLengthFrames,
                    CotwSlackFrames = bestWarp.SlackFrames,
                    NeutralSearch = screen ? "screened" : "exhaustive",
                    PostureSmoothing = options.PostureSmoothing,
                    Alignment = usePhase ? "phase" : "cotw",
                },
            };
            if (stylePhase != null)
                set.Cycle = new CycleForm
                {
                    Movement = CycleFolding.Fold(movement, stylePhase.Phase, options.CycleHarmonics),
                    Posture = CycleFolding.Fold(posture, stylePhase.Phase, options.CycleHarmonics),
                    StylePeriodSeconds = stylePhase.PeriodSeconds,
                    NeutralPeriodSeconds = neutralPhase?.PeriodSeconds ?? 0,
                    Cycles = stylePhase.Cycles,
                };
            if (set.Cycle != null && options.MovementResidual)
                set.Residual = ResidualExtraction.Extract(movement, set.Cycle.Movement, stylePhase!.Phase, y.FrameRate,
                    options.ResidualCutoffHarmonics / stylePhase.PeriodSeconds, options.ResidualThreshold, y.Names);
            watch.Stop();
            return new ExtractionResult(set, y, y.WithSignals(omega.Approximation), y.WithSignals(warped), postureSegments, watch.Elapsed.TotalMilliseconds, set.Settings.Alignment);
        }

        /// <summary>Averaging window for the walking speed of a take that is not a gait, seconds.</summary>
        const double SpeedWindowSeconds = 1.0;
        /// <summary>Below this root speed (cm/s) a take counts as in place and gets no speed ratio.</summary>
        const double MinTravelCmPerSecond = 5.0;

        /// <summary>The fixed CoTW configuration neutral candidates are screened with: 20 frames at 30 Hz (0.67 s) and slack 3, scaled to the rate.</summary>
        internal static CotwOptions ScreeningCotw(double frameRate, CotwOptions searched)
        {
            double scale = frameRate / 30.0;
            return new CotwOptions
            {
                SegmentLengthFrames = Math.Max(8, (int)Math.Round(20 * scale)), SlackFrames = Math.Max(1, (int)Math.Round(3 * scale)),
                SlackMode = searched.SlackMode, Kernel = searched.Kernel,
            };
        }

        static CotwResult AlignOrUniform(DofMatrix y, DofMatrix neutral, CotwOptions options, CotwOptions fallback)
        {
            try { return Cotw.Align(y.Signals, neutral.Signals, y.Weights, y.FrameRate, options); }
            catch (ArgumentException) when (!ReferenceEquals(options, fallback))
            {
                // The screening configuration does not fit a very short clip: search the grid instead.
                return Cotw.Align(y.Signals, neutral.Signals, y.Weights, y.FrameRate, fallback);
            }
        }

        static DofMatrix AtAnalysisRate(DofMatrix dofs, ExtractionOptions options) =>
            Math.Abs(dofs.FrameRate - options.AnalysisFrameRate) < 1e-9 ? dofs : dofs.Resample(options.AnalysisFrameRate);

        static IEnumerable<DofMatrix> Concat(DofMatrix first, IReadOnlyList<DofMatrix> rest)
        {
            yield return first;
            foreach (DofMatrix d in rest) yield return d;
        }

        static string[] Names(IReadOnlyList<MotionClip> clips)
        {
            var names = new string[clips.Count];
            for (int i = 0; i < names.Length; i++) names[i] = clips[i].Name;
            return names;
        }

        internal static double[][] Transpose(double[][] rows)
        {
            int r = rows.Length, c = r > 0 ? rows[0].Length : 0;
            var t = new double[c][];
            for (int j = 0; j < c; j++)
            {
                t[j] = new double[r];
                for (int i = 0; i < r; i++) t[j][i] = rows[i][j];
            }
            return t;
        }

        /// <summary>A gait phase sampled at the frames of the analysis-rate matrix.</summary>
        sealed class PhaseInfo
        {
            PhaseInfo(double[] phase, double period, double cycles) { Phase = phase; PeriodSeconds = period; Cycles = cycles; }
            public double[] Phase { get; }
            public double PeriodSeconds { get; }
            public double Cycles { get; }

            public static PhaseInfo? From(GaitPhase? phase, double clipRate, DofMatrix atRate)
            {
                if (phase == null) return null;
                var frames = new double[atRate.FrameCount];
                for (int i = 0; i < frames.Length; i++) frames[i] = i * clipRate / atRate.FrameRate;
                return new PhaseInfo(Resampling.AtFrames(phase.Phase, frames), phase.PeriodSeconds, phase.Cycles);
            }
        }
    }
}
