#nullable enable
using System;
using System.Collections.Generic;
using System.Diagnostics;
using MotionStyle.Authoring.Alignment;
using MotionStyle.Authoring.Numerics;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;

namespace MotionStyle.Authoring.Extraction
{
    /// <summary>
    /// Etemad and Arya's extraction, step by step: choose the neutral by G after CoTW (Eq. 3, <see cref="NeutralSelection"/>),
    /// find omega (Eq. 9) by J or J_seq (<see cref="OmegaSearch"/>), movement Y - Y_approx (Eq. 10, <see cref="MovementFeature"/>),
    /// posture per segment (Eq. 12) smoothed (Eq. 13) and averaged (Eq. 11, <see cref="PostureFeature"/>), temporal ratio
    /// (Eq. 14, in seconds) and the cycle-based ratio (<see cref="TemporalFeature"/>; which one is the set's Temporal:
    /// <see cref="ExtractionOptions.Temporal"/>), and for gaits the cycle form (<see cref="CycleFolding"/>).
    /// </summary>
    public static class FeatureExtractor
    {
        /// <summary>Extracts the SF set of <paramref name="style"/> against a library of <paramref name="neutrals"/> (BVH clips).</summary>
        /// <exception cref="ArgumentException">No neutrals, or mismatched skeletons.</exception>
        /// <exception cref="MotionDataException">A clip is too short, the style is constant, or phase alignment was asked of a clip that is not a gait (the message names the clip).</exception>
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
            string? unitWarning = BringToNeutralsUnit(ref style, neutrals);
            var watch = Stopwatch.StartNew();
            var stages = new ExtractionStages();
            var all = new List<MotionClip>(neutrals.Count + 1) { style };
            all.AddRange(neutrals);
            foreach (MotionClip clip in all)
            {
                CheckDuration(clip.Name, clip.DurationSeconds, clip.FrameCount, clip.FrameRate);
                CheckLength(clip.Name, clip.DurationSeconds, options.AnalysisFrameRate);
            }
            // Each clip's joint rotations are read twice, for the layout's reference (their mean) and for the encoding
            // relative to it: the style's are computed once here, the neutrals' once per library.
            JointRotations? styleRotations = null;
            DofLayout layout = DofLayout.Create(all, options.RotationMode,
                (c, l) => c == 0 ? styleRotations = new JointRotations(style, l) : library.Rotations(c - 1, l));
            stages.Mark("dof layout");
            bool logMap = layout.Mode == RotationMode.LogMap;
            var clips = new ExtractionClip[neutrals.Count];
            for (int i = 0; i < clips.Length; i++)
                clips[i] = FromBvh(neutrals[i], library.Gait(i), layout, options, logMap ? library.Rotations(i, layout) : null);
            // The style's world positions serve its gait phase and its direction of travel.
            GaitPhase? styleGait = GaitAnalysis.TryPhase(style, out Vec3[]? styleWorld);
            ExtractionClip styleClip = FromBvh(style, styleGait, layout, options, styleRotations);
            stages.Mark("encode");
            ExtractionResult result = Run(styleClip, clips, options, SkeletonDescriptions.Describe(layout), watch, stages);
            // The style clip's direction of travel, so translation knows what of it transfers to a target going another way.
            result.Set.Source.Travel = TravelDirections.Classify(style, styleWorld, out _, out _);
            result.Stages.Mark("travel direction");
            if (unitWarning != null) result.Warnings = new[] { unitWarning };
            return result;
        }

        /// <summary>
        /// A style written in another length unit than its neutrals (same skeleton, every bone the same factor longer,
        /// <see cref="ClipUnits"/>) is scaled to theirs, and the returned warning says so: the set's position features are
        /// then in the neutrals' unit, as the targets it will style. Neutrals in different units among themselves are refused.
        /// </summary>
        /// <exception cref="MotionDataException">Two neutrals are in different units (names both and the factor).</exception>
        static string? BringToNeutralsUnit(ref MotionClip style, IReadOnlyList<MotionClip> neutrals)
        {
            for (int i = 1; i < neutrals.Count; i++)
                if (ClipUnits.MismatchFactor(neutrals[0].Skeleton, neutrals[i].Skeleton) is double between)
                    throw new MotionDataException(neutrals[i].Name, $"has the skeleton of neutral '{neutrals[0].Name}' with every bone {ClipUnits.Words(between)} times as long: "
                        + "the neutrals are in different length units; convert them to one.");
            if (!(ClipUnits.MismatchFactor(style.Skeleton, neutrals[0].Skeleton) is double factor)) return null;
            string name = style.Name;
            style = ClipUnits.Scaled(style, factor);
            return $"'{name}' is in another length unit than its neutrals ('{neutrals[0].Name}' has the same skeleton with every bone {ClipUnits.Words(factor)} times as long): "
                + $"the style was scaled by {ClipUnits.Words(factor)} to the neutrals' unit.";
        }

        /// <summary>A BVH clip encoded by <paramref name="layout"/> at the analysis rate, its gait phase and walking speed.</summary>
        static ExtractionClip FromBvh(MotionClip clip, GaitPhase? gait, DofLayout layout, ExtractionOptions options, JointRotations? rotations)
        {
            EncodedMotion encoded = DofEncoder.Encode(clip, layout, options.WeightOfJoint, rotations);
            DofMatrix dofs = AtAnalysisRate(encoded.Dofs, options);
            double speed = WalkingSpeed.MeanCmPerSecond(encoded.Root, clip.FrameRate, gait?.PeriodSeconds ?? SpeedWindowSeconds);
            return new ExtractionClip(clip.Name, dofs, ClipPhase.From(gait, clip.FrameRate, dofs), clip.DurationSeconds, speed, RigScale.Of(clip.Skeleton));
        }

        /// <summary>
        /// Extracts from DOF matrices (e.g. sampled Unity clips) with the same DOF names. Gait phases, where known, are given
        /// per frame of each matrix (at its own rate); without them the CoTW path is used and no cycle form is made.
        /// Ground speeds, where measured (mean horizontal root speed in cm/s, e.g. from root motion), give the set its
        /// speed ratio, which sets how fast a translated gait covers ground. The style's body path and facing
        /// (<paramref name="styleTravel"/>, e.g. Unity's humanoid body position and rotation) give the set its direction of
        /// travel, measured as the BVH path measures it; without them the set says forward, and a warning says it was not measured.
        /// </summary>
        public static ExtractionResult Extract(DofMatrix style, IReadOnlyList<DofMatrix> neutrals, ExtractionOptions? options, string styleName,
            IReadOnlyList<string> neutralNames, GaitPhase? stylePhase = null, IReadOnlyList<GaitPhase?>? neutralPhases = null,
            double? styleSpeedCmPerSecond = null, IReadOnlyList<double>? neutralSpeedsCmPerSecond = null, TravelSamples? styleTravel = null)
        {
            if (neutralSpeedsCmPerSecond != null && neutrals != null && neutralSpeedsCmPerSecond.Count != neutrals.Count)
                throw new ArgumentException($"{neutralSpeedsCmPerSecond.Count} neutral speeds for {neutrals.Count} neutrals.", nameof(neutralSpeedsCmPerSecond));
            options ??= new ExtractionOptions();
            options.Validate();
            if (style == null) throw new ArgumentNullException(nameof(style));
            if (neutrals == null || neutrals.Count == 0) throw new ArgumentException("At least one neutral is needed.", nameof(neutrals));
            if (neutralNames == null || neutralNames.Count != neutrals.Count) throw new ArgumentException("One name per neutral is needed.", nameof(neutralNames));
            var watch = Stopwatch.StartNew();
            var stages = new ExtractionStages();
            foreach (DofMatrix d in neutrals)
            {
                if (d.DofCount != style.DofCount) throw new ArgumentException($"DOF counts differ ({d.DofCount} vs {style.DofCount}).", nameof(neutrals));
                for (int k = 0; k < d.DofCount; k++)
                    if (d.Names[k] != style.Names[k]) throw new ArgumentException($"DOF {k} is '{d.Names[k]}' in a neutral and '{style.Names[k]}' in the style.", nameof(neutrals));
            }
            CheckDuration(styleName, style.DurationSeconds, style.FrameCount, style.FrameRate);
            CheckLength(styleName, style.DurationSeconds, options.AnalysisFrameRate);
            for (int i = 0; i < neutrals.Count; i++)
            {
                CheckDuration(neutralNames[i], neutrals[i].DurationSeconds, neutrals[i].FrameCount, neutrals[i].FrameRate);
                CheckLength(neutralNames[i], neutrals[i].DurationSeconds, options.AnalysisFrameRate);
            }
            // Speeds count only in pairs: without the neutrals' the style's says nothing.
            bool speeds = styleSpeedCmPerSecond.HasValue && neutralSpeedsCmPerSecond != null;
            var clips = new ExtractionClip[neutrals.Count];
            for (int i = 0; i < clips.Length; i++)
                clips[i] = FromMatrix(neutrals[i], neutralNames[i], neutralPhases != null && i < neutralPhases.Count ? neutralPhases[i] : null,
                    speeds ? neutralSpeedsCmPerSecond![i] : (double?)null, options);
            ExtractionClip styleClip = FromMatrix(style, styleName, stylePhase, speeds ? styleSpeedCmPerSecond : null, options);
            stages.Mark("encode");
            ExtractionResult result = Run(styleClip, clips, options, new SkeletonDescription(), watch, stages);
            // The style's direction of travel, as the BVH overload measures it (a backward walk's set must say so, or its
            // full cycle form lands on forward targets).
            if (styleTravel != null)
                result.Set.Source.Travel = styleTravel.Classify(out _);
            else
                result.Warnings = new[] { $"'{styleName}': no body path was given, so the set's direction of travel was not measured (forward assumed)." };
            result.Stages.Mark("travel direction");
            return result;
        }

        static ExtractionClip FromMatrix(DofMatrix clip, string name, GaitPhase? gait, double? speed, ExtractionOptions options)
        {
            DofMatrix dofs = AtAnalysisRate(clip, options);
            return new ExtractionClip(name, dofs, ClipPhase.From(gait, clip.FrameRate, dofs), clip.DurationSeconds, speed);
        }

        static ExtractionResult Run(ExtractionClip styleClip, ExtractionClip[] neutralClips, ExtractionOptions options, SkeletonDescription skeleton, Stopwatch watch, ExtractionStages stages)
        {
            DofMatrix y = styleClip.Dofs;
            double weightSum = 0;
            foreach (double w in y.Weights) weightSum += w;
            if (weightSum <= 0)
                throw new MotionDataException(styleClip.Name, "is constant: no DOF moves, so it has no style to extract.");
            // Similarity and warping share one weight set (the paper sets them equal): the style's.
            var candidates = new ExtractionClip[neutralClips.Length];
            var n = new DofMatrix[candidates.Length];
            for (int i = 0; i < n.Length; i++) { candidates[i] = neutralClips[i].WithWeights(y.Weights); n[i] = candidates[i].Dofs; }

            // Neutral selection by Eq. 3's G after the alignment the features use: gait phase where the style and every
            // candidate are gaits (and CoTW is not asked for), CoTW otherwise (Eqs. 2-3). Chosen by G after CoTW, a
            // gait's neutral was picked by an alignment the features never use, one that fails on takes of different
            // cycle counts (CoTW's bounded slack cannot map 13 elderly cycles onto 8).
            ClipPhase? stylePhase = styleClip.Phase;
            bool phaseLibrary = options.Alignment != AlignmentMode.Cotw && stylePhase != null && Array.TrueForAll(candidates, c => c.Phase != null);
            int bestIndex;
            double[] g;
            CotwResult? bestWarp = null;
            bool screened = false;
            double[] warpPath = Array.Empty<double>();
            double[][] warped = Array.Empty<double[]>();
            if (phaseLibrary)
            {
                g = new double[candidates.Length];
                bestIndex = 0;
                for (int i = 0; i < candidates.Length; i++)
                {
                    double[] path = PhaseAlignment.NeutralFramesForPhases(stylePhase!.Phase, candidates[i].Phase!.Phase);
                    double[][] aligned = AtFrames(n[i], path);
                    g[i] = Similarity.Weighted(y.Signals, aligned, y.Weights);
                    if (i == 0 || g[i] > g[bestIndex]) { bestIndex = i; warpPath = path; warped = aligned; }
                }
            }
            else
            {
                NeutralSelectionResult selection = NeutralSelection.Select(y, n, options.Cotw, options.NeutralSearch);
                g = new double[candidates.Length];
                for (int i = 0; i < g.Length; i++) g[i] = selection.Scores[i];
                bestIndex = selection.BestIndex;
                bestWarp = selection.Best;
                screened = selection.Screened;
            }
            stages.Mark("neutral selection");
            var scores = new NeutralScore[n.Length];
            for (int i = 0; i < n.Length; i++) scores[i] = new NeutralScore(candidates[i].Name, g[i]);
            ExtractionClip chosen = candidates[bestIndex];
            DofMatrix neutral = chosen.Dofs;
            ClipPhase? neutralPhase = chosen.Phase;

            // Temporal: Eq. 14 in seconds, and the ratio of gait-cycle periods.
            TemporalFeature temporal = TemporalFeature.Measure(options.Temporal, styleClip.DurationSeconds, chosen.DurationSeconds,
                stylePhase?.PeriodSeconds, neutralPhase?.PeriodSeconds);

            bool usePhase = phaseLibrary || options.Alignment == AlignmentMode.Phase || (options.Alignment == AlignmentMode.Auto && stylePhase != null && neutralPhase != null);
            if (usePhase && (stylePhase == null || neutralPhase == null))
                throw new MotionDataException(stylePhase == null ? styleClip.Name : chosen.Name,
                    "shows no alternating steps: phase alignment (Alignment = Phase) needs gaits; Auto or CoTW aligns any action.");

            if (usePhase && !phaseLibrary)
            {
                warpPath = PhaseAlignment.NeutralFramesForPhases(stylePhase!.Phase, neutralPhase!.Phase);
                warped = AtFrames(neutral, warpPath);
            }
            else if (!usePhase)
            {
                warpPath = bestWarp!.SampleFrameOfReferenceFrame;
                warped = bestWarp.Warped;
            }

            stages.Mark("alignment");
            OmegaSearch.Result omega = OmegaSearch.Run(y, warped, options);
            stages.Mark("omega search");
            int dofs = y.DofCount, m = y.FrameCount;
            var movement = new double[dofs][];
            var postureSegments = new double[dofs][];
            var posture = new double[dofs][];
            var postureAverage = new double[dofs];
            var dofFeatures = new DofFeature[dofs];
            for (int d = 0; d < dofs; d++)
            {
                double[] approx = omega.Approximation[d];
                movement[d] = MovementFeature.Of(y.Signals[d], approx);
                postureSegments[d] = PostureFeature.Segments(approx, warped[d], omega.CueFrames[d]);
                posture[d] = SmoothingSpline.Smooth(postureSegments[d], options.PostureSmoothing);
                postureAverage[d] = PostureFeature.Average(approx, warped[d]);
                dofFeatures[d] = new DofFeature(y.Names[d], y.Weights[d], omega.OmegaHz[d]);
            }

            stages.Mark("movement and posture");
            var set = new SecondaryFeatureSet
            {
                Source = { StyleClip = styleClip.Name, NeutralClips = Names(candidates), FrameRate = y.FrameRate, FrameCount = m },
                Temporal =
                {
                    LengthRatio = temporal.LengthRatio,
                    CycleRatio = temporal.CycleRatio,
                    Ratio = temporal.Value,
                    RatioSource = temporal.UsesCycleRatio ? TemporalRatio.Cycle : TemporalRatio.Length,
                    SpeedRatio = WalkingSpeed.Ratio(styleClip.SpeedCmPerSecond, chosen.SpeedCmPerSecond, styleClip.RigScale, chosen.RigScale),
                },
                Dofs = dofFeatures,
                Timeline = { Movement = Transpose(movement), Posture = Transpose(posture), PostureAverage = postureAverage },
                Neutral = { Name = chosen.Name, Similarity = scores, WarpPath = warpPath, FrameCount = neutral.FrameCount, Signals = Transpose(neutral.Signals) },
                Skeleton = skeleton,
                Omega = omega.Curves,
                Settings =
                {
                    OmegaMode = options.OmegaMode,
                    OmegaTolerance = options.OmegaTolerance,
                    CueFit = options.CueFit,
                    // A library chosen by phase ran no CoTW (0, 0) and scored every candidate in full.
                    CotwSegmentFrames = bestWarp?.SegmentLengthFrames ?? 0,
                    CotwSlackFrames = bestWarp?.SlackFrames ?? 0,
                    NeutralSearch = screened ? NeutralSearch.Screened : NeutralSearch.Exhaustive,
                    PostureSmoothing = options.PostureSmoothing,
                    Alignment = usePhase ? AlignmentMode.Phase : AlignmentMode.Cotw,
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
            stages.Mark("cycle form");
            if (set.Cycle != null && options.MovementResidual)
                set.Residual = ResidualExtraction.Extract(movement, set.Cycle.Movement, stylePhase!.Phase, y.FrameRate,
                    options.ResidualCutoffHarmonics / stylePhase.PeriodSeconds, options.ResidualThreshold, y.Names, styleClip.RigScale);
            stages.Mark("residual");
            watch.Stop();
            return new ExtractionResult(set, y, y.WithSignals(omega.Approximation), y.WithSignals(warped), postureSegments, watch.Elapsed.TotalMilliseconds, set.Settings.Alignment, stages);
        }

        /// <summary>Shortest clip the extraction analyses, seconds.</summary>
        public const double MinimumSeconds = 0.25;

        /// <summary>Throws, naming the clip, when a clip of <paramref name="durationSeconds"/> is too short to analyse.</summary>
        /// <exception cref="MotionDataException">The clip lasts less than <see cref="MinimumSeconds"/>.</exception>
        public static void CheckDuration(string clip, double durationSeconds, int frames, double frameRate)
        {
            if (durationSeconds < MinimumSeconds)
                throw new MotionDataException(clip, FormattableString.Invariant(
                    $"lasts {durationSeconds:0.###} s ({frames} frames at {frameRate} Hz): too short to analyse (at least {MinimumSeconds} s)."));
        }

        /// <summary>
        /// Most frames a clip may have at the analysis rate: 36,000, ten minutes at 60 Hz. Extraction holds about ten
        /// copies of a clip's DOFs at once and peaks near 9 KB per analysis frame (a 64-DOF walk: 556 MB at 60,000 frames),
        /// so this bound keeps one extraction under about 350 MB; longer takes are refused before anything is encoded.
        /// </summary>
        public const int MaxAnalysisFrames = 36_000;

        /// <summary>Throws, naming the clip, when it would have more than <see cref="MaxAnalysisFrames"/> frames at <paramref name="analysisRate"/>.</summary>
        /// <exception cref="MotionDataException">The clip is too long to extract.</exception>
        public static void CheckLength(string clip, double durationSeconds, double analysisRate)
        {
            double frames = Math.Round(durationSeconds * analysisRate) + 1;
            if (frames > MaxAnalysisFrames)
                throw new MotionDataException(clip, FormattableString.Invariant(
                    $"lasts {durationSeconds:0.#} s, {frames:0} frames at the {analysisRate:0.###} Hz analysis rate: extraction takes at most {MaxAnalysisFrames} ({MaxAnalysisFrames / analysisRate:0} s); cut it into takes."));
        }

        /// <summary>Averaging window for the walking speed of a take that is not a gait, seconds.</summary>
        const double SpeedWindowSeconds = 1.0;
        static DofMatrix AtAnalysisRate(DofMatrix dofs, ExtractionOptions options) =>
            Math.Abs(dofs.FrameRate - options.AnalysisFrameRate) < 1e-9 ? dofs : dofs.Resample(options.AnalysisFrameRate);

        /// <summary>Every DOF of <paramref name="clip"/> at the fractional frames <paramref name="frames"/>.</summary>
        static double[][] AtFrames(DofMatrix clip, double[] frames)
        {
            var signals = new double[clip.DofCount][];
            for (int d = 0; d < signals.Length; d++) signals[d] = Resampling.AtFrames(clip.Signals[d], frames);
            return signals;
        }

        static string[] Names(ExtractionClip[] clips)
        {
            var names = new string[clips.Length];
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
    }
}
