#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Authoring.Alignment;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Playback;
using MotionStyle.Core.Signal;

namespace MotionStyle.Authoring.Translation
{
    /// <summary>
    /// SF sets bound to one target's DOFs, once: the application model (<see cref="StyleApplication"/>: timing,
    /// looping, alignment), the sets' tabulated offset tables (<see cref="StyleTable"/>, the same tables the Unity job
    /// reads) and the target sampled per instant. <see cref="Pose"/> is the per-frame step every caller runs, offline at
    /// the analysis rate or at run time at any frame rate; it allocates nothing. Each set has two tables, the full one and
    /// the posture-only one (<see cref="StyleTable.TabulateForDirections"/>), which a <see cref="DirectionFollower"/>
    /// (<see cref="NewFollower"/>) cross-fades as the target's direction of travel changes frame by frame.
    /// </summary>
    public sealed class BoundStyle
    {
        readonly CubicSignals _target;
        readonly float[] _offsets;
        readonly TravelDirection[] _setTravel;
        readonly TravelDirection _targetTravel;
        readonly double[]? _forward, _left;

        BoundStyle(StyleApplication model, StyleMixer mixer, DofMatrix target, float[] shares, string[] unstyled,
            TravelDirection[] setTravel, TravelDirection targetTravel, double[]? forward, double[]? left)
        {
            _setTravel = setTravel;
            _targetTravel = targetTravel;
            _forward = forward;
            _left = left;
            Model = model;
            Mixer = mixer;
            Target = target;
            Shares = shares;
            UnstyledDofs = unstyled;
            _target = new CubicSignals(target.Signals);
            _offsets = new float[target.DofCount];
        }

        /// <summary>The timing model.</summary>
        public StyleApplication Model { get; }
        /// <summary>The sets' offset tables, one channel per target DOF.</summary>
        public StyleMixer Mixer { get; }
        /// <summary>The target at the sets' analysis rate.</summary>
        public DofMatrix Target { get; }
        /// <summary>The blend share of each set, as bound (the intensity multiplies them).</summary>
        public float[] Shares { get; }
        /// <summary>Target DOFs no set has features for (played unstyled).</summary>
        public string[] UnstyledDofs { get; }
        /// <summary>What was left out because the target travels another way than a set's source (<see cref="DirectionRule.Note"/>), one line each; empty when all transferred.</summary>
        public string[] DirectionNotes { get; private set; } = Array.Empty<string>();

        /// <summary>
        /// The target rig's legs over 90 cm in its own unit (<see cref="RigScale"/>), which the direction follower's
        /// standing threshold is scaled by: the target's velocities (<see cref="TravelVelocity"/>) are in its unit.
        /// </summary>
        public double TargetRigScale { get; set; } = 1;

        /// <summary>
        /// Binds <paramref name="sets"/> to <paramref name="target"/> (any rate; DOFs matched by name).
        /// </summary>
        /// <param name="sets">The sets and their blend shares; several need cycle forms and the same DOFs.</param>
        /// <param name="target">The neutral's DOFs.</param>
        /// <param name="targetPhase">The target's gait phase per frame at its own rate, cycles; null when it is not a gait.</param>
        /// <param name="alignment">Auto takes the gait path when every set has a cycle form (and was not extracted by CoTW) and the target's phase is known. Several sets blend only by phase: CoTW, or under Auto a set extracted by CoTW, is refused.</param>
        /// <param name="gaitDuration">Whether gaits cover ground at the sets' speed ratio or stretch with their cadence.</param>
        /// <param name="movementScale">Factor on the movement feature.</param>
        /// <param name="targetTravel">Which way the target travels relative to its facing, as a whole (gait path: what of each set transfers at first, <see cref="DirectionRule"/>).</param>
        /// <param name="targetForwardCmPerSecond">The target's root velocity towards its facing per frame of its own rate, cm/s (<see cref="TravelDirections.TryHeadingVelocities(MotionClip, out double[], out double[])"/>); null: not known, the direction stays <paramref name="targetTravel"/>.</param>
        /// <param name="targetLeftCmPerSecond">The same towards the body's left.</param>
        /// <exception cref="ArgumentException">No sets, a share outside [0, 10], mismatched DOFs, no shared DOF, a path whose data is missing, or several sets with CoTW alignment (asked for, or the sets' own under Auto).</exception>
        public static BoundStyle Bind(IReadOnlyList<WeightedFeatureSet> sets, DofMatrix target, double[]? targetPhase,
            AlignmentMode alignment, GaitDuration gaitDuration, double movementScale, TravelDirection targetTravel = TravelDirection.Forward,
            double[]? targetForwardCmPerSecond = null, double[]? targetLeftCmPerSecond = null)
        {
            if (sets == null || sets.Count == 0) throw new ArgumentException("At least one SF set is needed.", nameof(sets));
            if (target == null) throw new ArgumentNullException(nameof(target));
            if (target.FrameCount < 2) throw new ArgumentException($"The target has {target.FrameCount} frame(s); at least 2 are needed.", nameof(target));
            SecondaryFeatureSet first = sets[0].Set ?? throw new ArgumentNullException(nameof(sets));
            if (!(first.Source.FrameRate > 0)) throw new ArgumentException("The SF set has no frame rate.", nameof(sets));
            foreach (WeightedFeatureSet ws in sets)
            {
                if (ws.Set == null) throw new ArgumentNullException(nameof(sets));
                if (!(ws.Weight >= 0) || ws.Weight > 10) throw new ArgumentOutOfRangeException(nameof(sets), ws.Weight, $"Weight of '{ws.Set.Source.StyleClip}' must be in [0, 10].");
                if (ws.Set.DofCount != first.DofCount) throw new ArgumentException($"'{ws.Set.Source.StyleClip}' has {ws.Set.DofCount} DOFs, '{first.Source.StyleClip}' {first.DofCount}: blended sets need the same DOFs.", nameof(sets));
                for (int d = 0; d < first.DofCount; d++)
                    if (ws.Set.Dofs[d].Name != first.Dofs[d].Name) throw new ArgumentException($"DOF {d} is '{ws.Set.Dofs[d].Name}' in '{ws.Set.Source.StyleClip}' but '{first.Dofs[d].Name}' in '{first.Source.StyleClip}'.", nameof(sets));
            }

            double rate = first.Source.FrameRate;
            DofMatrix t = Math.Abs(target.FrameRate - rate) < 1e-9 ? target : target.Resample(rate);
            var setNames = new string[first.DofCount];
            for (int d = 0; d < setNames.Length; d++) setNames[d] = first.Dofs[d].Name;
            int[] channelOfDof = DofNames.Map(setNames, t.Names);
            int[] dofOfChannel = DofNames.Map(t.Names, setNames);
            var unstyled = new List<string>();
            for (int c = 0; c < dofOfChannel.Length; c++) if (dofOfChannel[c] < 0) unstyled.Add(t.Names[c]);
            if (unstyled.Count == t.DofCount)
                throw new ArgumentException("The target shares no DOF with the SF set: is it of the same rig (humanoid or the same skeleton)?", nameof(target));

            bool allCyclic = true;
            foreach (WeightedFeatureSet ws in sets) allCyclic &= ws.Set.Cycle != null && ws.Set.Cycle.Samples > 0;
            bool usePhase = alignment == AlignmentMode.Phase || sets.Count > 1
                || (alignment == AlignmentMode.Auto && allCyclic && targetPhase != null && StyleTable.PlaysByPhase(first));
            if (sets.Count > 1 && alignment == AlignmentMode.Cotw)
                throw new ArgumentException("Several sets blend only on the gait path (by phase); CoTW alignment takes one set.", nameof(alignment));
            if (sets.Count > 1 && alignment == AlignmentMode.Auto)
                foreach (WeightedFeatureSet ws in sets)
                    // Auto keeps a set's own CoTW choice for one set; blending cannot, and must say so rather than switch.
                    if (ws.Set.Cycle != null && ws.Set.Cycle.Samples > 0 && !StyleTable.PlaysByPhase(ws.Set))
                        throw new ArgumentException(
                            $"'{ws.Set.Source.StyleClip}' was extracted with CoTW alignment, which applies one set at a time; several sets blend only by gait phase. " +
                            "Apply it alone, or ask for phase alignment to blend its cycle form.", nameof(sets));
            if (usePhase && (!allCyclic || targetPhase == null))
                throw new ArgumentException(!allCyclic ? "The SF set has no cycle form (its source was not a gait)." : "The target is not a gait (its phase is unknown): phase alignment is impossible.", nameof(alignment));

            // Slots [full_0 .. full_n-1, postureOnly_0 .. postureOnly_n-1] (DirectionFollower's layout).
            int n = sets.Count;
            var tables = new StyleTable[DirectionFollower.SlotCount(n)];
            var notes = new List<string>();
            // The movement the cycle form does not explain plays on the output's own time, on the gait path only (the
            // timeline path's tables already hold the whole per-frame movement), and with the full table only.
            var residuals = new ResidualTable?[tables.Length];
            var setTravel = new TravelDirection[n];
            var shares = new float[sets.Count];
            StyleApplication model;
            if (usePhase)
            {
                var cadence = new double[sets.Count];
                var speed = new double?[sets.Count];
                for (int i = 0; i < sets.Count; i++)
                {
                    SecondaryFeatureSet s = sets[i].Set;
                    cadence[i] = s.Temporal.Ratio;
                    speed[i] = gaitDuration == GaitDuration.Speed ? s.Temporal.SpeedRatio : null;
                    StyleTable.TabulateForDirections(s, channelOfDof, t.DofCount, false, null, movementScale, out tables[i], out tables[n + i]);
                    residuals[i] = ResidualTable.Tabulate(s, channelOfDof, movementScale, s.Source.Travel);
                    setTravel[i] = s.Source.Travel;
                    string? note = DirectionRule.Note(s.Source.Travel, targetTravel);
                    if (note != null && !notes.Contains(note)) notes.Add(note);
                    shares[i] = (float)sets[i].Weight;
                }
                model = StyleApplication.ForGait(cadence, speed, GaitLoop.Open(PhaseAtRate(targetPhase!, target.FrameRate, rate, t.FrameCount)), rate);
            }
            else
            {
                if (first.Timeline.Movement.Length == 0 || first.Neutral.Signals.Length < 2)
                    throw new ArgumentException($"'{first.Source.StyleClip}' is a compact gait set (cycle form only), which applies by gait phase: re-extract it with --keep-signals to apply it by CoTW.", nameof(alignment));
                var signals = new double[]?[first.DofCount];
                for (int d = 0; d < signals.Length; d++) signals[d] = channelOfDof[d] >= 0 ? t.Signals[channelOfDof[d]] : null;
                double[] map = ClipAlignment.TargetFramesOfStyleFrames(first, signals);
                model = StyleApplication.ForTimeline(first.Temporal.Ratio, map, t.FrameCount, rate);
                // No direction rule off the gait path: both slots hold the one table, laid out once.
                tables[0] = tables[1] = StyleTable.FromTimeline(first.Timeline.Posture, first.Timeline.Movement, channelOfDof, t.DofCount, false, null, movementScale);
                shares[0] = (float)sets[0].Weight;
                setTravel[0] = targetTravel;
            }
            double[]? forward = AtRate(targetForwardCmPerSecond, target.FrameRate, rate, t.FrameCount);
            double[]? left = AtRate(targetLeftCmPerSecond, target.FrameRate, rate, t.FrameCount);
            return new BoundStyle(model, new StyleMixer(tables, residuals), t, shares, unstyled.ToArray(), setTravel, targetTravel, forward, left)
            {
                DirectionNotes = notes.ToArray(),
            };
        }

        /// <summary>A direction follower for these sets, starting at the target's whole-clip direction.</summary>
        public DirectionFollower NewFollower() => new DirectionFollower(_setTravel, _targetTravel, DirectionFollower.DefaultFadeSeconds, TargetRigScale);

        /// <summary>
        /// The root's horizontal velocity in the body's heading frame at <paramref name="frame"/>, cm/s of output time: the
        /// target's own at the pose shown, times the style's ground speed (what the Unity job reads from the stream's
        /// root motion). Zero when the target's velocities were not given.
        /// </summary>
        public void TravelVelocity(in StyleFrame frame, in StyleRates rates, out double forwardCmPerSecond, out double leftCmPerSecond)
        {
            forwardCmPerSecond = leftCmPerSecond = 0;
            if (_forward == null || _left == null) return;
            PoseSample p = frame.Pose;
            forwardCmPerSecond = rates.SpeedRatio * Blend(_forward, p);
            leftCmPerSecond = rates.SpeedRatio * Blend(_left, p);
        }

        /// <summary>The notes (<see cref="DirectionRule.Note"/>) for a target travelling <paramref name="direction"/>, added to <paramref name="notes"/> once each.</summary>
        public void AddDirectionNotes(TravelDirection direction, List<string> notes)
        {
            if (notes == null) throw new ArgumentNullException(nameof(notes));
            if (!Model.UsesPhase) return;
            foreach (TravelDirection s in _setTravel)
            {
                string? note = DirectionRule.Note(s, direction);
                if (note != null && !notes.Contains(note)) notes.Add(note);
            }
        }

        static double Blend(double[] values, PoseSample p)
        {
            double a = LinearInterpolation.At(values, p.FrameA);
            return p.BlendB > 0 ? a + p.BlendB * (LinearInterpolation.At(values, p.FrameB) - a) : a;
        }

        static double[]? AtRate(double[]? values, double rate, double analysisRate, int frames)
        {
            if (values == null || values.Length == 0) return null;
            var result = new double[frames];
            for (int i = 0; i < frames; i++) result[i] = LinearInterpolation.At(values, i * rate / analysisRate);
            return result;
        }

        /// <summary>
        /// The styled DOFs at <paramref name="frame"/>: the target at the frame's pose frames (blended across a loop
        /// seam) plus the sets' offsets at its phase or timeline position and their movement residuals at its output time, each set weighted by
        /// <paramref name="weights"/> times <paramref name="intensity"/>. Writes <see cref="DofMatrix.DofCount"/> values of
        /// <see cref="Target"/> to <paramref name="output"/>. The weights are per slot, <see cref="DirectionFollower.SlotCount"/>
        /// of them (<see cref="DirectionFollower.Split{TSets, TSlots}"/>).
        /// </summary>
        public void Pose(in StyleFrame frame, float[] weights, float intensity, double[] output)
        {
            Mixer.Evaluate(frame.Pose.PhaseCycles, frame.Progress, frame.Seconds, weights, intensity, _offsets);
            PoseSample p = frame.Pose;
            for (int d = 0; d < _offsets.Length; d++)
            {
                double a = _target.At(d, p.FrameA);
                double value = p.BlendB > 0 ? a + p.BlendB * (_target.At(d, p.FrameB) - a) : a;
                output[d] = value + _offsets[d];
            }
        }

        // The target's phase at each analysis-rate frame.
        static double[] PhaseAtRate(double[] phase, double targetRate, double rate, int frames)
        {
            var result = new double[frames];
            var spline = new CubicSignals(new[] { phase });
            for (int i = 0; i < frames; i++) result[i] = spline.At(0, i * targetRate / rate);
            return result;
        }
    }
}
