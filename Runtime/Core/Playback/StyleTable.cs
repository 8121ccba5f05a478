#nullable enable
using System;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;

namespace MotionStyle.Core.Playback
{
    /// <summary>
    /// One SF set tabulated for playback on a bound neutral: posture plus movement per target channel, sample-major
    /// (<see cref="StyleSlot"/>), in floats, indexed by gait phase (cyclic sets) or by the neutral clip's normalised
    /// time (everything else). Offsets only: timing is the application model's (<see cref="StyleApplication"/>). Built once
    /// when a set is bound, never per frame.
    /// </summary>
    public sealed class StyleTable
    {
        StyleTable(float[] values, int samples, int channels, bool periodic, TableCoordinate coordinate)
        {
            Values = values;
            Samples = samples;
            Channels = channels;
            Periodic = periodic;
            Coordinate = coordinate;
        }

        /// <summary>Sample-major offsets, <see cref="Samples"/> x <see cref="Channels"/>; units of the DOFs (degrees, cm, or muscle units).</summary>
        public float[] Values { get; }
        /// <summary>Number of samples.</summary>
        public int Samples { get; }
        /// <summary>Values per sample: the target's channel count.</summary>
        public int Channels { get; }
        /// <summary>Whether the table wraps (see <see cref="StyleSlot.Periodic"/>).</summary>
        public bool Periodic { get; }
        /// <summary>What indexes the table.</summary>
        public TableCoordinate Coordinate { get; }

        /// <summary>The slot describing this table when it is stored from <paramref name="start"/> in a flat array.</summary>
        public StyleSlot SlotAt(int start) => new StyleSlot(start, Samples, Periodic, Coordinate);

        /// <summary>
        /// Tabulates <paramref name="set"/>: its cycle form keyed by gait phase when it has one and its alignment is
        /// phase, otherwise its frame-major features on the neutral clip's normalised time.
        /// </summary>
        /// <param name="set">The SF set.</param>
        /// <param name="channelOfDof">For each DOF of the set, the target channel it drives, or -1 to drop it.</param>
        /// <param name="channels">The target's channel count.</param>
        /// <param name="looped">Whether the neutral clip loops (open timelines are then seam-blended, see <see cref="SeamBlend"/>).</param>
        /// <param name="styleFrameAtClipSample">
        /// Timeline sets only: the set's frame for each of a number of evenly spaced samples of the neutral clip's
        /// normalised time (from <c>ClipAlignment</c>, measured into the neutral binding in the editor); null stretches the set uniformly over the clip.
        /// </param>
        /// <param name="movementScale">Factor on the movement feature (1 as extracted).</param>
        /// <param name="targetTravel">Which way the neutral clip travels (cycle forms only, see <see cref="DirectionRule"/>).</param>
        /// <exception cref="ArgumentException">The mapping does not match the set, or the set holds no features.</exception>
        public static StyleTable Tabulate(SecondaryFeatureSet set, int[] channelOfDof, int channels, bool looped,
            double[]? styleFrameAtClipSample = null, double movementScale = 1, TravelDirection targetTravel = TravelDirection.Forward)
        {
            if (set == null) throw new ArgumentNullException(nameof(set));
            bool phase = PlaysByPhase(set);
            if (phase)
                return FromCycle(set, targetTravel, channelOfDof, channels, movementScale);
            return FromTimeline(set.Timeline.Posture, set.Timeline.Movement, channelOfDof, channels, looped, styleFrameAtClipSample, movementScale);
        }

        /// <summary>
        /// The periodic gait-phase table of <paramref name="set"/>'s cycle form on a target travelling
        /// <paramref name="targetTravel"/>: what transfers from the set's own direction, by <see cref="DirectionRule"/>.
        /// </summary>
        /// <exception cref="ArgumentException">The set has no cycle form, or the mapping does not match.</exception>
        public static StyleTable FromCycle(SecondaryFeatureSet set, TravelDirection targetTravel, int[] channelOfDof, int channels, double movementScale = 1)
        {
            if (set == null) throw new ArgumentNullException(nameof(set));
            if (set.Cycle == null || set.Cycle.Samples == 0) throw new ArgumentException("The SF set has no cycle form.", nameof(set));
            double[][] offsets = DirectionRule.Offsets(set, targetTravel, movementScale);
            var zero = new double[offsets.Length][];
            for (int k = 0; k < zero.Length; k++) zero[k] = new double[channelOfDof.Length];
            return FromPhaseMajor(offsets, zero, channelOfDof, channels);
        }

        /// <summary>
        /// The two tables a playback that follows the direction of travel (<see cref="DirectionFollower"/>) cross-fades
        /// between for <paramref name="set"/>: <paramref name="full"/>, as <see cref="Tabulate"/> makes it for a target
        /// travelling the set's own way, and <paramref name="postureOnly"/>, for one travelling the opposite way
        /// (<see cref="DirectionRule"/>). A set that does not play by phase (timeline sets) has no direction rule: both are
        /// the same table object, which <see cref="StyleMixer"/> lays out once.
        /// </summary>
        /// <exception cref="ArgumentException">As <see cref="Tabulate"/>.</exception>
        public static void TabulateForDirections(SecondaryFeatureSet set, int[] channelOfDof, int channels, bool looped,
            double[]? styleFrameAtClipSample, double movementScale, out StyleTable full, out StyleTable postureOnly)
        {
            if (set == null) throw new ArgumentNullException(nameof(set));
            full = Tabulate(set, channelOfDof, channels, looped, styleFrameAtClipSample, movementScale, set.Source.Travel);
            TravelDirection opposite = DirectionRule.OppositeOf(set.Source.Travel);
            postureOnly = PlaysByPhase(set) && DirectionRule.For(set.Source.Travel, opposite) == DirectionTransfer.PostureOnly
                ? FromCycle(set, opposite, channelOfDof, channels, movementScale)
                : full;
        }

        /// <summary>
        /// A periodic gait-phase table from a cycle form (phase-major <c>[sample][dof]</c>, sample k at phase k / samples).
        /// </summary>
        /// <exception cref="ArgumentException">Shapes differ or the mapping does not match.</exception>
        public static StyleTable FromPhaseMajor(double[][] posture, double[][] movement, int[] channelOfDof, int channels,
            double movementScale = 1)
        {
            int samples = CheckShapes(posture, movement, channelOfDof, channels);
            var values = new float[samples * channels];
            for (int k = 0; k < samples; k++)
                for (int d = 0; d < channelOfDof.Length; d++)
                {
                    int c = channelOfDof[d];
                    if (c < 0) continue;
                    values[k * channels + c] += (float)(posture[k][d] + movementScale * movement[k][d]);
                }
            return new StyleTable(values, samples, channels, true, TableCoordinate.GaitPhase);
        }

        /// <summary>
        /// A clip-time table from frame-major features (<c>[frame][dof]</c>). With
        /// <paramref name="styleFrameAtClipSample"/> the table has one sample per entry (clip time k / (n - 1));
        /// without it the features are stretched uniformly, one sample per feature frame. A looped clip gets a
        /// periodic, seam-blended table.
        /// </summary>
        /// <exception cref="ArgumentException">Shapes differ or the mapping does not match.</exception>
        public static StyleTable FromTimeline(double[][] posture, double[][] movement, int[] channelOfDof, int channels, bool looped,
            double[]? styleFrameAtClipSample, double movementScale = 1)
        {
            int frames = CheckShapes(posture, movement, channelOfDof, channels);
            int samples = styleFrameAtClipSample?.Length ?? frames;
            if (samples < 2) samples = 2;
            var values = new float[samples * channels];
            for (int k = 0; k < samples; k++)
            {
                double y = styleFrameAtClipSample != null && k < styleFrameAtClipSample.Length
                    ? styleFrameAtClipSample[k]
                    : k * (frames - 1) / (double)(samples - 1);
                if (!(y > 0)) y = 0;
                if (y > frames - 1) y = frames - 1;
                int f0 = (int)y;
                int f1 = f0 + 1 < frames ? f0 + 1 : f0;
                double t = y - f0;
                for (int d = 0; d < channelOfDof.Length; d++)
                {
                    int c = channelOfDof[d];
                    if (c < 0) continue;
                    double a = posture[f0][d] + movementScale * movement[f0][d];
                    double b = posture[f1][d] + movementScale * movement[f1][d];
                    values[k * channels + c] += (float)(a + (b - a) * t);
                }
            }
            if (!looped) return new StyleTable(values, samples, channels, false, TableCoordinate.ClipTime);
            int window = (int)Math.Ceiling(SeamBlend.DefaultWindowFraction * samples);
            float[] periodic = SeamBlend.MakePeriodic(values, samples, channels, window);
            return new StyleTable(periodic, samples - 1, channels, true, TableCoordinate.ClipTime);
        }

        /// <summary>
        /// Whether <paramref name="set"/> applies by gait phase: it has a cycle form and was not extracted by CoTW (a set
        /// extracted by CoTW keeps that choice). The one rule for the player's table, the editor's binding and translation.
        /// </summary>
        public static bool PlaysByPhase(SecondaryFeatureSet set) =>
            set.Cycle != null && set.Cycle.Samples > 0 && set.Settings?.Alignment != AlignmentMode.Cotw;

        static int CheckShapes(double[][] posture, double[][] movement, int[] channelOfDof, int channels)
        {
            if (posture == null) throw new ArgumentNullException(nameof(posture));
            if (movement == null) throw new ArgumentNullException(nameof(movement));
            if (channelOfDof == null) throw new ArgumentNullException(nameof(channelOfDof));
            if (channels < 0) throw new ArgumentException($"Channel count must be non-negative, got {channels}.", nameof(channels));
            if (posture.Length == 0) throw new ArgumentException("The SF set holds no feature samples.", nameof(posture));
            if (movement.Length != posture.Length)
                throw new ArgumentException($"Movement has {movement.Length} samples, posture {posture.Length}.", nameof(movement));
            for (int k = 0; k < posture.Length; k++)
                if (posture[k].Length != channelOfDof.Length || movement[k].Length != channelOfDof.Length)
                    throw new ArgumentException($"Sample {k} has {posture[k].Length} posture and {movement[k].Length} movement values; the mapping has {channelOfDof.Length} DOFs.", nameof(channelOfDof));
            foreach (int c in channelOfDof)
                if (c >= channels) throw new ArgumentException($"Channel {c} is out of range for {channels} channels.", nameof(channelOfDof));
            return posture.Length;
        }
    }
}
