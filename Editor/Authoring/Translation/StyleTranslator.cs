#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Core.Alignment;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Playback;

namespace MotionStyle.Core.Translation
{
    /// <summary>
    /// Style translation on BVH clips: binds SF sets to a neutral of the same skeleton (<see cref="BoundStyle"/>,
    /// the one application model), plays the model frame by frame, and corrects the feet.
    /// </summary>
    /// <remarks>
    /// Gaits: the target's steps play at the style's cadence (cycle ratio) and its path is covered at the style's speed
    /// (speed ratio), its cycles looped with seam blends as long as that takes; the set's cycle form is added at the
    /// target's own gait phase, so the style's leg motion stays in step with the target's feet (uniform stretching of
    /// whole-clip features puts them out of phase: contact frames fell from ~50 % to under 5 % on the shared clips).
    /// Other actions align the target to the set's neutral by CoTW, once. <see cref="Apply(IReadOnlyList{WeightedFeatureSet}, MotionClip, TranslationOptions)"/>
    /// steps the model at the analysis rate; <see cref="ApplyRuntime"/> steps it as a game does, at any frame rate with
    /// variable time steps, through <see cref="StylePlayback"/>, the code the Unity player runs each frame.
    /// </remarks>
    public static class StyleTranslator
    {
        /// <summary>Applies <paramref name="set"/> to <paramref name="target"/>.</summary>
        /// <exception cref="ArgumentException">The target's skeleton does not match the set's (the message says how).</exception>
        public static TranslationResult Apply(SecondaryFeatureSet set, MotionClip target, TranslationOptions? options = null) =>
            Apply(new[] { new WeightedFeatureSet(set, 1) }, target, options);

        /// <summary>
        /// Applies a blend of sets (moods mixed by weight, Eq. 1 with several secondary themes): posture and movement are
        /// summed by weight, cadence and walking speed combine geometrically (prod T_i^w_i, see <see cref="StyleTiming"/>).
        /// <see cref="TranslationOptions.Weight"/> scales the whole blend. Several sets need cycle forms (gaits) and the same DOFs.
        /// </summary>
        /// <exception cref="ArgumentException">No sets, negative weights, sets with other DOFs, or several sets without cycle forms.</exception>
        public static TranslationResult Apply(IReadOnlyList<WeightedFeatureSet> sets, MotionClip target, TranslationOptions? options = null)
        {
            Prepared p = Prepare(sets, target, options);
            var shares = new ArrayBuffer<float>(p.Style.Shares);
            StyleRates rates = p.Style.Model.Rates(shares, p.Options.Weight);
            double rate = p.Style.Target.FrameRate;
            int m = Math.Max(2, (int)Math.Round(p.Style.Model.DurationSeconds(rates) * rate) + 1);
            var recorder = new Recorder(p, m);
            var clock = new StyleClock();
            for (int i = 0; i < m; i++)
            {
                if (i > 0) p.Style.Model.Advance(ref clock, 1.0 / rate, rates);
                p.Style.Model.Sample(clock, rates, out StyleFrame frame);
                recorder.Record(i, frame, p.Style.Shares, (float)p.Options.Weight);
            }
            return Finish(p, recorder.ToClip(rate), recorder.PoseFrames, rate, rates, p.Options.OutputFrameRate ?? target.FrameRate);
        }

        /// <summary>
        /// Applies the blend as the runtime player does: the model stepped frame by frame by <see cref="StylePlayback"/>
        /// at <paramref name="frameRate"/> with time steps jittered by up to <paramref name="dtJitter"/> of a frame
        /// (uniform, seeded), the weights held by a <see cref="WeightFader"/> at the sets' shares, until the style has
        /// covered the target. The recorded frames are resampled linearly onto a uniform grid at
        /// <paramref name="frameRate"/>, as a capture of the game would be.
        /// </summary>
        /// <param name="sets">The sets and shares.</param>
        /// <param name="target">The neutral.</param>
        /// <param name="options">As for <see cref="Apply(IReadOnlyList{WeightedFeatureSet}, MotionClip, TranslationOptions)"/>; the output rate is <paramref name="frameRate"/>.</param>
        /// <param name="frameRate">Frames per second the game runs at; null is the target's rate.</param>
        /// <param name="dtJitter">Relative jitter of each time step, 0..0.9 (0.3: steps between 0.7 and 1.3 frames).</param>
        /// <param name="seed">Seed of the jitter.</param>
        /// <param name="beforeStep">Called before each step with the output time (s) and the fader, to start fades as gameplay would (a mood switch); null for none.</param>
        /// <exception cref="ArgumentOutOfRangeException">The rate or jitter is out of range.</exception>
        public static TranslationResult ApplyRuntime(IReadOnlyList<WeightedFeatureSet> sets, MotionClip target, TranslationOptions? options = null,
            double? frameRate = null, double dtJitter = 0, int seed = 1, Action<double, WeightFader>? beforeStep = null)
        {
            double fps = frameRate ?? target?.FrameRate ?? 0;
            if (!(fps > 0 && fps <= 1000)) throw new ArgumentOutOfRangeException(nameof(frameRate), fps, "The frame rate must be in (0, 1000] Hz.");
            if (!(dtJitter >= 0 && dtJitter <= 0.9)) throw new ArgumentOutOfRangeException(nameof(dtJitter), dtJitter, "The time-step jitter must be in [0, 0.9].");
            Prepared p = Prepare(sets, target!, options);
            StyleApplication model = p.Style.Model;
            var fader = new WeightFader(model.SetCount);
            for (int i = 0; i < model.SetCount; i++) fader.SetTarget(i, p.Style.Shares[i]);
            fader.Begin(0);
            var weights = new float[model.SetCount];
            var buffer = new ArrayBuffer<float>(weights);
            var clock = new StyleClock();
            var random = new Random(seed);
            double nominal = 1.0 / fps;
            var times = new List<double>();
            var recorder = new Recorder(p, 16);
            StylePlayback.Step(model, fader, ref clock, 0, p.Options.Weight, buffer, out StyleRates rates, out StyleFrame frame);
            double end = model.DurationSeconds(rates);
            for (int k = 0; ; k++)
            {
                recorder.Record(k, frame, weights, (float)p.Options.Weight);
                times.Add(clock.Seconds);
                if (clock.Seconds >= end - 1e-9) break;
                double dt = nominal * (1 + dtJitter * (2 * random.NextDouble() - 1));
                if (clock.Seconds + dt > end) dt = end - clock.Seconds; // the last frame lands where the path ends
                beforeStep?.Invoke(clock.Seconds, fader);
                StylePlayback.Step(model, fader, ref clock, dt, p.Options.Weight, buffer, out rates, out frame);
            }
            int frames = Math.Max(2, (int)Math.Round(end * fps) + 1);
            MotionClip clip = recorder.ToUniformClip(times, fps, frames);
            double[] poseFrames = Uniform(times, recorder.PoseFrames, fps, frames);
            return Finish(p, clip, poseFrames, fps, rates, fps);
        }

        sealed class Prepared
        {
            public MotionClip Target = null!;
            public TranslationOptions Options = null!;
            public DofLayout Layout = null!;
            public EncodedMotion Encoded = null!;
            public BoundStyle Style = null!;
            public RootPath Root = null!;
        }

        static Prepared Prepare(IReadOnlyList<WeightedFeatureSet> sets, MotionClip target, TranslationOptions? options)
        {
            options ??= new TranslationOptions();
            options.Validate();
            if (sets == null || sets.Count == 0) throw new ArgumentException("At least one SF set is needed.", nameof(sets));
            SecondaryFeatureSet set = sets[0].Set ?? throw new ArgumentNullException(nameof(sets));
            if (target == null) throw new ArgumentNullException(nameof(target));
            if (target.FrameCount < 2) throw new ArgumentException($"Target '{target.Name}' has {target.FrameCount} frame(s); at least 2 are needed.", nameof(target));
            DofLayout layout = SkeletonDescriptions.LayoutFor(set, target.Skeleton);
            EncodedMotion encoded = DofEncoder.Encode(target, layout);
            GaitPhase? phase = options.Alignment == AlignmentMode.Cotw ? null : GaitAnalysis.TryPhase(target);
            BoundStyle style = BoundStyle.Bind(sets, encoded.Dofs, phase?.Phase, options.Alignment, options.GaitDuration, options.MovementScale);
            // The path is split over one gait cycle (gaits); other actions keep the track whole.
            double cycleFrames = style.Model.UsesPhase && phase != null ? phase.PeriodSeconds * target.FrameRate : 1;
            return new Prepared { Target = target, Options = options, Layout = layout, Encoded = encoded, Style = style, Root = new RootPath(encoded.Root, cycleFrames) };
        }

        // Collects the styled DOFs and root per recorded frame.
        sealed class Recorder
        {
            readonly Prepared _p;
            readonly double[] _pose;
            readonly List<double[]> _dofs = new List<double[]>();
            readonly List<double> _x = new List<double>(), _z = new List<double>(), _heading = new List<double>(), _poseFrames = new List<double>();

            public Recorder(Prepared p, int capacity)
            {
                _p = p;
                _pose = new double[p.Style.Target.DofCount];
                _dofs.Capacity = capacity;
            }

            public double[] PoseFrames => _poseFrames.ToArray();

            public void Record(int index, in StyleFrame frame, float[] weights, float intensity)
            {
                _p.Style.Pose(frame, weights, intensity, _pose);
                _dofs.Add((double[])_pose.Clone());
                double toTarget = _p.Target.FrameRate / _p.Style.Target.FrameRate;
                _p.Root.Sample(frame.PathFrame * toTarget, frame.Pose, toTarget, out double x, out double z, out double heading);
                _x.Add(x); _z.Add(z); _heading.Add(heading);
                _poseFrames.Add(frame.Pose.BlendB < 0.5 ? frame.Pose.FrameA : frame.Pose.FrameB);
            }

            public MotionClip ToClip(double rate) => Decode(_dofs, _x.ToArray(), _z.ToArray(), _heading.ToArray(), rate);

            public MotionClip ToUniformClip(List<double> times, double fps, int frames)
            {
                var dofs = new List<double[]>(frames);
                int d = _pose.Length;
                var columns = new double[d][];
                for (int c = 0; c < d; c++)
                {
                    var column = new double[_dofs.Count];
                    for (int k = 0; k < column.Length; k++) column[k] = _dofs[k][c];
                    columns[c] = Uniform(times, column, fps, frames);
                }
                for (int k = 0; k < frames; k++)
                {
                    var row = new double[d];
                    for (int c = 0; c < d; c++) row[c] = columns[c][k];
                    dofs.Add(row);
                }
                return Decode(dofs, Uniform(times, _x.ToArray(), fps, frames), Uniform(times, _z.ToArray(), fps, frames), Uniform(times, _heading.ToArray(), fps, frames), fps);
            }

            MotionClip Decode(List<double[]> rows, double[] x, double[] z, double[] heading, double rate)
            {
                int d = _pose.Length, m = rows.Count;
                var signals = new double[d][];
                for (int c = 0; c < d; c++)
                {
                    signals[c] = new double[m];
                    for (int k = 0; k < m; k++) signals[c][k] = rows[k][c];
                }
                DofMatrix t = _p.Style.Target;
                var dofs = new DofMatrix(t.Names, t.Weights, rate, signals);
                return DofEncoder.Decode(dofs, new RootTrack(x, z, heading), _p.Layout, _p.Target, _p.Target.Name + "_styled");
            }
        }

        // Linear resampling of values recorded at increasing times onto frames k / fps.
        static double[] Uniform(List<double> times, double[] values, double fps, int frames)
        {
            var result = new double[frames];
            int j = 0;
            for (int k = 0; k < frames; k++)
            {
                double t = k / fps;
                while (j < times.Count - 2 && times[j + 1] < t) j++;
                if (times.Count == 1 || t <= times[0]) { result[k] = values[0]; continue; }
                double span = times[j + 1] - times[j];
                double u = span > 0 ? (t - times[j]) / span : 0;
                u = u < 0 ? 0 : u > 1 ? 1 : u;
                result[k] = values[j] + u * (values[j + 1] - values[j]);
            }
            return result;
        }

        static TranslationResult Finish(Prepared p, MotionClip styled, double[] poseFrames, double poseFramesRate, StyleRates rates, double outRate)
        {
            MotionClip target = p.Target;
            if (Math.Abs(styled.FrameRate - outRate) > 1e-9) styled = ClipResampling.Resample(styled, outRate).WithName(target.Name + "_styled");
            FootContacts? contacts = null;
            SkateReport? before = null, after = null;
            LegRig? legs = TryLegs(target.Skeleton);
            double analysis = p.Style.Target.FrameRate;
            if (legs != null)
            {
                FootContacts targetContacts = FootContactDetector.Detect(target, legs);
                contacts = MapContacts(targetContacts, poseFrames, poseFramesRate, target.FrameRate / analysis, styled.FrameCount, outRate);
                before = SkateMetric.Measure(styled, legs, contacts);
                if (p.Options.FootCorrection && p.Options.Weight > 0)
                {
                    styled = FootPlantCorrection.Apply(styled, legs, contacts, new CorrectionOptions());
                    after = SkateMetric.Measure(styled, legs, contacts);
                }
            }
            bool phase = p.Style.Model.UsesPhase;
            return new TranslationResult(styled, phase ? "phase" : "cotw", 1 / rates.SpeedRatio, rates.CadenceScale, contacts, before, after);
        }

        // Contacts on the result's frames: each output frame takes the target contact of the pose frame it shows.
        static FootContacts MapContacts(FootContacts source, double[] poseFrames, double poseFramesRate, double toTarget, int frames, double outRate)
        {
            var left = new bool[frames];
            var right = new bool[frames];
            for (int k = 0; k < frames; k++)
            {
                double i = Math.Min(k * poseFramesRate / outRate, poseFrames.Length - 1);
                double targetFrame = Signal.LinearInterpolation.At(poseFrames, i) * toTarget;
                int nearest = Math.Max(0, Math.Min(source.FrameCount - 1, (int)Math.Round(targetFrame)));
                left[k] = source.Left.InContact[nearest];
                right[k] = source.Right.InContact[nearest];
            }
            return new FootContacts(new FootContactTrack(left), new FootContactTrack(right), outRate, source.AnkleFloorCm, source.ToeFloorCm);
        }

        static LegRig? TryLegs(Skeleton skeleton)
        {
            try { return LegDetection.Detect(skeleton); }
            catch (LegJointNotFoundException) { return null; }
        }
    }
}
