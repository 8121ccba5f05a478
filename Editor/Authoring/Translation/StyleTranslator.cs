#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Authoring.Alignment;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Feet;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Playback;
using MotionStyle.Core.Signal;

namespace MotionStyle.Authoring.Translation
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
        /// <exception cref="ArgumentException">No sets, negative weights, sets with other DOFs, several sets without cycle forms, or several sets with CoTW alignment (asked for, or under Auto a set extracted by CoTW: blends run by phase only, so ask for <see cref="AlignmentMode.Phase"/>).</exception>
        public static TranslationResult Apply(IReadOnlyList<WeightedFeatureSet> sets, MotionClip target, TranslationOptions? options = null)
        {
            Prepared p = Prepare(sets, target, options);
            double outRate = p.Options.OutputFrameRate ?? target.FrameRate;
            // The analysis rate, unless the set's is far above the output's (a 1000 Hz set): the cost follows the output.
            double rate = OutputLimits.StepRate(p.Style.Target.FrameRate, outRate);
            // The same per-frame step as the runtime (StylePlayback), with even steps; the output's length checked before anything is recorded.
            LegRig? legs = LegDetection.TryDetect(target.Skeleton);
            bool plant = legs != null && p.Options.FootCorrection && p.Options.Weight > 0;
            var play = new Playback(p);
            OutputLimits.Frames(p.Style.Model, p.Style.Shares, p.Options.Weight, outRate, target.Name);
            int m = Math.Max(2, (int)Math.Round(p.Style.Model.DurationSeconds(play.Rates) * rate) + 1);
            var recorder = new PlayRecorder(p.Style, p.Root, p.Layout, target, keepNeutral: plant);
            for (int i = 0; i < m; i++)
            {
                if (i > 0) play.Step(1.0 / rate);
                recorder.Record(play.Frame, play.Slots, (float)p.Options.Weight);
            }
            MotionClip styled = AtRate(recorder.Styled(rate), outRate, target);
            MotionClip? planted = null;
            // The target's contacts on the output frames (the skate figures, Finish).
            FootContacts? mapped = legs != null
                ? MapContacts(FootContactDetector.Detect(target, legs), recorder.PoseFrames, rate, target.FrameRate / p.Style.Target.FrameRate, styled.FrameCount, outRate)
                : null;
            if (plant)
            {
                // The runtime's plant (RuntimeFootPlant, FootLock), stepped over the output frames with the inputs the player
                // gives it: the neutral under the same root, its tabulated contact weights at the pose shown, the IK's weight.
                int frames = styled.FrameCount;
                double[] recorded = recorder.PoseFrames, at = new double[frames], seconds = new double[frames], ik = new double[frames];
                double influence = 0;
                foreach (float share in p.Style.Shares) influence += Math.Abs(share);
                for (int k = 0; k < frames; k++)
                {
                    at[k] = Math.Min(k * rate / outRate, recorded.Length - 1);
                    seconds[k] = k / outRate;
                    ik[k] = Math.Min(1.0, influence * p.Options.Weight);
                }
                // With the paper's root skate removal, frame by frame as the player's root motion takes it (a run's stride
                // can slide further in a stance than a lock holds).
                planted = styled.WithName(styled.Name);
                RuntimeFootPlant.Apply(planted, AtRate(recorder.Neutral(rate), outRate, target), legs!, ContactWeights(p, legs!, Uniform(recorded, at)), ik, seconds,
                    p.Options.RemoveRootSkate);
            }
            return Finish(p, styled, recorder.PoseFrames, rate, play.Rates, outRate, planted, play, mapped);
        }

        static MotionClip AtRate(MotionClip clip, double rate, MotionClip target) =>
            Math.Abs(clip.FrameRate - rate) > 1e-9 ? ClipResampling.Resample(clip, rate).WithName(target.Name + "_styled") : clip;

        // The playback's state, stepped as the player steps it (StylePlayback): the sets' weights held at their shares,
        // the direction followed from the velocity of the frame just shown, and what the direction did (the notes of
        // every direction met, and when it changed).
        sealed class Playback
        {
            readonly Prepared _p;
            readonly DirectionFollower _direction;
            StyleClock _clock;
            public readonly WeightFader Fader;
            public readonly float[] Weights, Slots;
            public readonly List<string> Notes;
            public readonly List<double> ChangeSeconds = new List<double>();
            public readonly List<TravelDirection> Changes = new List<TravelDirection>();
            public StyleRates Rates;
            public StyleFrame Frame;

            public Playback(Prepared p)
            {
                _p = p;
                int n = p.Style.Model.SetCount;
                Fader = new WeightFader(n);
                for (int i = 0; i < n; i++) Fader.SetTarget(i, p.Style.Shares[i]);
                Fader.Begin(0);
                Weights = new float[n];
                Slots = new float[DirectionFollower.SlotCount(n)];
                _direction = p.Style.NewFollower();
                Notes = new List<string>(p.Style.DirectionNotes);
                Step(0);
            }

            public double Seconds => _clock.Seconds;

            public void Step(double dt)
            {
                double forward = 0, left = 0;
                if (dt > 0) _p.Style.TravelVelocity(Frame, Rates, out forward, out left);
                TravelDirection before = _direction.Direction;
                StylePlayback.Step(_p.Style.Model, Fader, _direction, forward, left, ref _clock, dt, _p.Options.Weight,
                    new ArrayBuffer<float>(Weights), new ArrayBuffer<float>(Slots), out Rates, out Frame);
                if (_direction.Direction == before) return;
                _p.Style.AddDirectionNotes(_direction.Direction, Notes);
                ChangeSeconds.Add(_clock.Seconds);
                Changes.Add(_direction.Direction);
            }
        }

        /// <summary>
        /// Applies the blend as the runtime player does: the model stepped frame by frame by <see cref="StylePlayback"/>
        /// at <paramref name="frameRate"/> with time steps jittered by up to <paramref name="dtJitter"/> of a frame
        /// (uniform, seeded), the weights held by a <see cref="WeightFader"/> at the sets' shares, until the style has
        /// covered the target. With foot correction the feet are planted frame by frame as the player's job does
        /// (<see cref="FootLock"/> and two-bone IK at the played instants, no look-ahead), the plant <c>Apply</c> steps over
        /// its output frames too. The played frames are resampled linearly onto a uniform grid at <paramref name="frameRate"/>, as a
        /// capture of the game would be.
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
            MotionClip.CheckFrameRate(fps, nameof(frameRate));
            if (!(dtJitter >= 0 && dtJitter <= 0.9)) throw new ArgumentOutOfRangeException(nameof(dtJitter), dtJitter, "The time-step jitter must be in [0, 0.9].");
            Prepared p = Prepare(sets, target!, options);
            var random = new Random(seed);
            double nominal = 1.0 / fps;
            var times = new List<double>();
            var ikWeights = new List<double>();
            LegRig? legs = LegDetection.TryDetect(target!.Skeleton);
            bool plant = legs != null && p.Options.FootCorrection && p.Options.Weight > 0;
            var recorder = new PlayRecorder(p.Style, p.Root, p.Layout, target, keepNeutral: plant);
            var play = new Playback(p);
            OutputLimits.Frames(p.Style.Model, p.Style.Shares, p.Options.Weight, fps, target.Name);
            float[] weights = play.Weights;
            double end = p.Style.Model.DurationSeconds(play.Rates);
            for (int k = 0; ; k++)
            {
                recorder.Record(play.Frame, play.Slots, (float)p.Options.Weight);
                times.Add(play.Seconds);
                // The player's IK fades with the style's influence (StylePlayer.Step), so intensity 0 leaves the neutral alone.
                double influence = 0;
                for (int i = 0; i < weights.Length; i++) influence += Math.Abs(weights[i]);
                ikWeights.Add(Math.Min(1.0, influence * p.Options.Weight));
                if (play.Seconds >= end - 1e-9) break;
                double dt = nominal * (1 + dtJitter * (2 * random.NextDouble() - 1));
                if (play.Seconds + dt > end) dt = end - play.Seconds; // the last frame lands where the path ends
                beforeStep?.Invoke(play.Seconds, play.Fader);
                // The direction follows the velocity of the frame just played: the job reads the stream's root motion one frame behind.
                play.Step(dt);
            }
            int frames = Math.Max(2, (int)Math.Round(end * fps) + 1);
            double[] captured = CapturePositions(times, fps, frames);
            double[] poseFrames = Uniform(recorder.PoseFrames, captured);
            MotionClip played = recorder.Styled(fps);
            MotionClip? planted = null;
            if (plant)
            {
                // The job's foot plant, frame by frame at the played (jittered) instants, then captured on the uniform grid.
                MotionClip feet = played.WithName(played.Name);
                RuntimeFootPlant.Apply(feet, recorder.Neutral(fps), legs!, ContactWeights(p, legs!, recorder.PoseFrames), ikWeights.ToArray(), times.ToArray(),
                    p.Options.RemoveRootSkate);
                planted = ResampleByTime(p, feet, captured, fps);
            }
            return Finish(p, ResampleByTime(p, played, captured, fps), poseFrames, fps, play.Rates, fps, planted, play);
        }

        // The neutral's contact weights (ContactTable, as the player binds them) at each played pose frame.
        static double[][] ContactWeights(Prepared p, LegRig legs, double[] poseFrames)
        {
            FootContacts contacts = FootContactDetector.Detect(p.Target, legs);
            float[] table = ContactTable.FromContacts(contacts, RuntimeContactBlendSeconds, false, out StyleSlot slot);
            var buffer = new ArrayBuffer<float>(table);
            double toTarget = p.Target.FrameRate / p.Style.Target.FrameRate, last = Math.Max(1, p.Target.FrameCount - 1);
            var result = new double[poseFrames.Length][];
            for (int k = 0; k < result.Length; k++)
            {
                double u = poseFrames[k] * toTarget / last;
                result[k] = new double[] { TableSampling.Sample(slot, buffer, ContactTable.Channels, 0, u), TableSampling.Sample(slot, buffer, ContactTable.Channels, 1, u) };
            }
            return result;
        }

        /// <summary>Ease time of the runtime's contact weights, seconds: the player's.</summary>
        const double RuntimeContactBlendSeconds = ContactTable.DefaultBlendSeconds;

        // A clip played at increasing (jittered) times, captured on frames k / fps: DOFs and root resampled linearly.
        static MotionClip ResampleByTime(Prepared p, MotionClip played, double[] captured, double fps)
        {
            EncodedMotion e = DofEncoder.Encode(played, p.Layout);
            var signals = new double[e.Dofs.DofCount][];
            for (int c = 0; c < signals.Length; c++) signals[c] = Uniform(e.Dofs.Signals[c], captured);
            var root = new RootTrack(Uniform(e.Root.X, captured), Uniform(e.Root.Z, captured), Uniform(e.Root.HeadingDegrees, captured));
            var dofs = new DofMatrix(e.Dofs.Names, e.Dofs.Weights, fps, signals);
            return DofEncoder.Decode(dofs, root, p.Layout, p.Target, p.Target.Name + "_styled");
        }

        sealed class Prepared
        {
            public MotionClip Target = null!;
            public TranslationOptions Options = null!;
            public DofLayout Layout = null!;
            public EncodedMotion Encoded = null!;
            public BoundStyle Style = null!;
            public RootPath Root = null!;
            public TravelDirection Travel;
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
            foreach (WeightedFeatureSet w in sets) if (w.Set != null) RefuseOtherUnit(w.Set, target);
            EncodedMotion encoded = DofEncoder.Encode(target, layout);
            // One forward kinematics of the target serves its gait phase, its direction and its per-frame velocities.
            Vec3[]? world = null;
            GaitPhase? phase = options.Alignment == AlignmentMode.Cotw ? null : GaitAnalysis.TryPhase(target, out world);
            if (world == null && LegDetection.TryDetect(target.Skeleton) != null) world = ForwardKinematics.WorldPositions(target);
            // Measured once per target: the application model keys what of each set transfers to it (DirectionRule).
            TravelDirection travel = TravelDirections.Classify(target, world, out _, out _);
            // And frame by frame: the direction the played frames travel, which the application follows (DirectionFollower).
            TravelDirections.TryHeadingVelocities(target, world, out double[] forward, out double[] left);
            BoundStyle style = BoundStyle.Bind(sets, encoded.Dofs, phase?.Phase, options.Alignment, options.GaitDuration, options.MovementScale, travel,
                forward.Length > 0 ? forward : null, left.Length > 0 ? left : null);
            style.TargetRigScale = RigScale.Of(target.Skeleton);
            // The path is split over one gait cycle (gaits); other actions keep the track whole.
            double cycleFrames = style.Model.UsesPhase && phase != null ? phase.PeriodSeconds * target.FrameRate : 1;
            return new Prepared { Target = target, Options = options, Layout = layout, Encoded = encoded, Style = style, Root = new RootPath(encoded.Root, cycleFrames), Travel = travel };
        }

        // A set's position features (root height, path) are in its clips' length unit: added to a target in another unit they
        // put the hips at a hundredth of their height or 94 m up. Refused rather than rescaled: the set's tables are derived
        // data, and re-extracting against neutrals in the target's unit gives the set that unit exactly.
        static void RefuseOtherUnit(SecondaryFeatureSet set, MotionClip target)
        {
            double[][] offsets = set.Skeleton.Offsets;
            if (offsets.Length != target.Skeleton.JointCount) return;
            var recorded = new Vec3[offsets.Length];
            var own = new Vec3[offsets.Length];
            for (int j = 0; j < offsets.Length; j++)
            {
                if (offsets[j] == null || offsets[j].Length != 3) return;
                recorded[j] = new Vec3(offsets[j][0], offsets[j][1], offsets[j][2]);
                own[j] = target.Skeleton.Joints[j].Offset;
            }
            if (ClipUnits.MismatchFactor(recorded, own) is double factor)
                throw new MotionDataException(target.Name, $"is in another length unit than the SF set of '{set.Source.StyleClip}': every bone is {ClipUnits.Words(factor)} times "
                    + "as long as the set's skeleton, so its position features would be off by that factor. Re-extract the set against neutrals in this clip's unit, or convert the clip.");
        }

        // Where each output frame k / fps falls among the instants the player stepped to (increasing times): a fractional
        // index into the recorded samples, held at the ends. Core's inverse interpolation, once for every signal.
        static double[] CapturePositions(List<double> times, double fps, int frames)
        {
            double[] stepped = times.ToArray();
            var positions = new double[frames];
            for (int k = 0; k < frames; k++) positions[k] = LinearInterpolation.FrameOf(stepped, k / fps);
            return positions;
        }

        // Values recorded at the stepped instants, linearly interpolated at the captured positions.
        static double[] Uniform(double[] values, double[] captured)
        {
            var result = new double[captured.Length];
            LinearInterpolation.AtFrames(values, captured, result);
            return result;
        }

        // contactsOnOutput: the target's contacts already mapped onto the output frames (Apply has them), else found here.
        static TranslationResult Finish(Prepared p, MotionClip styled, double[] poseFrames, double poseFramesRate, StyleRates rates, double outRate, MotionClip? planted,
            Playback play, FootContacts? contactsOnOutput = null)
        {
            MotionClip target = p.Target;
            if (Math.Abs(styled.FrameRate - outRate) > 1e-9) styled = ClipResampling.Resample(styled, outRate).WithName(target.Name + "_styled");
            FootContacts? contacts = null;
            SkateReport? before = null, after = null;
            LegRig? legs = LegDetection.TryDetect(target.Skeleton);
            double analysis = p.Style.Target.FrameRate;
            if (legs != null)
            {
                contacts = contactsOnOutput
                    ?? MapContacts(FootContactDetector.Detect(target, legs), poseFrames, poseFramesRate, target.FrameRate / analysis, styled.FrameCount, outRate);
                before = SkateMetric.Measure(styled, legs, contacts);
                if (planted != null)
                {
                    styled = planted;
                    after = SkateMetric.Measure(styled, legs, contacts);
                }
            }
            bool phase = p.Style.Model.UsesPhase;
            return new TranslationResult(styled, phase ? AlignmentMode.Phase : AlignmentMode.Cotw, 1 / rates.SpeedRatio, rates.PeriodRatio, contacts, before, after)
            {
                Travel = p.Travel,
                Warnings = play.Notes.ToArray(),
                DirectionChangeSeconds = play.ChangeSeconds.ToArray(),
                DirectionChanges = play.Changes.ToArray(),
            };
        }

        // Contacts on the result's frames: each output frame takes the target contact of the pose frame it shows.
        static FootContacts MapContacts(FootContacts source, double[] poseFrames, double poseFramesRate, double toTarget, int frames, double outRate)
        {
            var left = new bool[frames];
            var right = new bool[frames];
            for (int k = 0; k < frames; k++)
            {
                double i = Math.Min(k * poseFramesRate / outRate, poseFrames.Length - 1);
                double targetFrame = LinearInterpolation.At(poseFrames, i) * toTarget;
                int nearest = Math.Max(0, Math.Min(source.FrameCount - 1, (int)Math.Round(targetFrame)));
                left[k] = source.Left.InContact[nearest];
                right[k] = source.Right.InContact[nearest];
            }
            return new FootContacts(new FootContactTrack(left), new FootContactTrack(right), outRate, source.AnkleFloorCm, source.ToeFloorCm);
        }
    }
}
