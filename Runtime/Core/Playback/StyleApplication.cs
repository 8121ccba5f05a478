#nullable enable
using System;
using System.Runtime.CompilerServices;

namespace MotionStyle.Core.Playback
{
    /// <summary>
    /// The one model of applying SF sets to a target neutral, in time: which target frames each instant of the result
    /// shows, at what gait phase, how far along the target's path the root is, and how long the result lasts. The
    /// offline translator (<c>StyleTranslator</c>), the editor's styled-clip bake (<c>DofTranslator</c>) and the runtime player all
    /// advance it with <see cref="Advance"/> and read it with <see cref="Sample"/>; the per-frame offsets come from
    /// <see cref="StyleTable"/>s read at <see cref="StyleFrame.Pose"/>'s phase (gaits) or at
    /// <see cref="StyleFrame.Progress"/> (other actions), blended by <see cref="StyleBlend"/>.
    /// </summary>
    /// <remarks>
    /// Gaits: the target's steps play at the style's cadence (the pose clock advances at 1 / cycle ratio) while the root
    /// covers the target's path at the style's speed (speed ratio), the target's cycles looped by <see cref="GaitLoop"/>
    /// as long as that takes: an elderly walk (cycle ratio 0.95, speed ratio 0.66) steps slightly quicker with shorter
    /// strides and takes 1.5 times longer over the same path. Other actions: the style's own timeline, stretched by the
    /// temporal ratio, mapped to target frames through the set's warp and a CoTW of the target onto the set's neutral
    /// (computed once, at bind time). Built once; <see cref="Advance"/> and <see cref="Sample"/> do not allocate.
    /// <para>Extension points: a per-frame additive term on the output's own time (movement the cycle fold cannot
    /// explain) reads <see cref="StyleFrame.Seconds"/> and is added next to the offsets in <c>BoundStyle.Pose</c> and
    /// the job's blend; a direction-of-travel key belongs in <see cref="StyleFrame"/>, set by <see cref="Sample"/> from
    /// the clock, and selects which tables <see cref="StyleBlend"/> reads.</para>
    /// <para>Direction of travel: what of a gait set plays on a target travelling another way than the set's source
    /// (backward against forward: posture only) is <see cref="DirectionRule"/>'s, applied once when the tables are tabulated
    /// (<see cref="StyleTable.FromCycle"/>); the gait phase itself needs no key, being defined by the feet (0 = left
    /// mid-swing) whichever way the body travels.</para>
    /// </remarks>
    public sealed class StyleApplication
    {
        // Strides within this of the target's need no extra laps (the pose clock ends within 1e-9 of the target's end).
        const double LoopTolerance = 1e-9;
        readonly double[] _logCadence, _logSpeed;
        readonly GaitLoop? _loop;
        readonly double[]? _targetFrameOfStyleFrame;

        StyleApplication(double[] logCadence, double[] logSpeed, GaitLoop? loop, double[]? targetFrameOfStyleFrame, int targetFrames, double frameRate)
        {
            _logCadence = logCadence;
            _logSpeed = logSpeed;
            _loop = loop;
            _targetFrameOfStyleFrame = targetFrameOfStyleFrame;
            TargetFrames = targetFrames;
            FrameRate = frameRate;
        }

        /// <summary>True for the gait path (phase-keyed), false for the timeline (CoTW) path.</summary>
        public bool UsesPhase => _loop != null;
        /// <summary>Frames of the target at <see cref="FrameRate"/>.</summary>
        public int TargetFrames { get; }
        /// <summary>The analysis rate the target frames count at, Hz.</summary>
        public double FrameRate { get; }
        /// <summary>Number of sets.</summary>
        public int SetCount => _logCadence.Length;
        /// <summary>The gait loop (gait path only).</summary>
        public GaitLoop? Loop => _loop;

        /// <summary>
        /// The gait path: sets with cycle ratios <paramref name="cadenceRatios"/> and speed ratios
        /// <paramref name="speedRatios"/> (null entries: no speed ratio, the ground speed then follows the cadence) on a
        /// target looped by <paramref name="loop"/>.
        /// </summary>
        /// <exception cref="ArgumentException">The ratio lists differ in length or are empty, or the rate is not positive.</exception>
        public static StyleApplication ForGait(double[] cadenceRatios, double?[] speedRatios, GaitLoop loop, double frameRate)
        {
            if (loop == null) throw new ArgumentNullException(nameof(loop));
            CheckRatios(cadenceRatios, frameRate);
            if (speedRatios == null) throw new ArgumentNullException(nameof(speedRatios));
            if (speedRatios.Length != cadenceRatios.Length)
                throw new ArgumentException($"{speedRatios.Length} speed ratios for {cadenceRatios.Length} cycle ratios.", nameof(speedRatios));
            var logC = new double[cadenceRatios.Length];
            var logS = new double[cadenceRatios.Length];
            for (int i = 0; i < logC.Length; i++)
            {
                logC[i] = StyleTiming.LogRatio(cadenceRatios[i]);
                logS[i] = speedRatios[i].HasValue ? StyleTiming.LogRatio(speedRatios[i]!.Value) : -logC[i];
            }
            return new StyleApplication(logC, logS, loop, null, loop.FrameCount, frameRate);
        }

        /// <summary>
        /// The timeline (CoTW) path for one set of temporal ratio <paramref name="temporal"/>:
        /// <paramref name="targetFrameOfStyleFrame"/> is the target frame aligned to each of the style's frames
        /// (<c>ClipAlignment.TargetFramesOfStyleFrames</c>, offline, Editor-only); the target has <paramref name="targetFrames"/> frames.
        /// </summary>
        /// <exception cref="ArgumentException">Fewer than 2 target frames, an empty map, or a rate that is not positive.</exception>
        public static StyleApplication ForTimeline(double temporal, double[] targetFrameOfStyleFrame, int targetFrames, double frameRate)
        {
            if (targetFrameOfStyleFrame == null) throw new ArgumentNullException(nameof(targetFrameOfStyleFrame));
            if (targetFrameOfStyleFrame.Length == 0) throw new ArgumentException("The style-to-target frame map is empty.", nameof(targetFrameOfStyleFrame));
            if (targetFrames < 2) throw new ArgumentException($"The target has {targetFrames} frame(s); at least 2 are needed.", nameof(targetFrames));
            CheckRatios(new[] { temporal }, frameRate);
            double log = StyleTiming.LogRatio(temporal);
            return new StyleApplication(new[] { log }, new[] { -log }, null, (double[])targetFrameOfStyleFrame.Clone(), targetFrames, frameRate);
        }

        /// <summary>
        /// The timeline path as a player binds it, from what a player build holds: <paramref name="clipFrameOfStyleFrame"/>
        /// is the clip's (fractional) frame at <paramref name="frameRate"/> for each of the set's frames (the measured neutral
        /// binding, <c>ClipAlignment.TargetFramesOfStyleFrames</c>: the very map <see cref="ForTimeline"/> takes, so the
        /// player plays what <c>apply</c> plays, held stretches included); the clip has <paramref name="clipFrames"/> frames.
        /// Null (no alignment bound) stretches the set's <paramref name="styleFrames"/> frames uniformly over the clip.
        /// </summary>
        /// <remarks>
        /// The binding carries the forward map, not its inverse: a held stretch of the map (several style frames on one
        /// clip frame) is a jump in the inverse, which a per-clip-frame sampling turns into a ramp, so inverting it back
        /// could not round-trip ([0,1,1,1,2] came back as [0,1,1.33,1.67,2]).
        /// </remarks>
        /// <exception cref="ArgumentException">Fewer than 2 clip or style frames, or a rate that is not positive.</exception>
        public static StyleApplication ForTimelineOfClip(double temporal, double[]? clipFrameOfStyleFrame, int styleFrames, int clipFrames, double frameRate)
        {
            if (clipFrameOfStyleFrame != null) return ForTimeline(temporal, clipFrameOfStyleFrame, clipFrames, frameRate);
            if (styleFrames < 2) throw new ArgumentException($"The set has {styleFrames} frame(s); at least 2 are needed.", nameof(styleFrames));
            var map = new double[styleFrames];
            for (int y = 0; y < styleFrames; y++) map[y] = y * (clipFrames - 1) / (double)(styleFrames - 1);
            return ForTimeline(temporal, map, clipFrames, frameRate);
        }

        /// <summary>The rates of the first <see cref="SetCount"/> weights at <paramref name="intensity"/> (see <see cref="StyleTiming"/>).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)] // a call fewer per frame on Mono
        public StyleRates Rates<TFloats>(TFloats weights, double intensity) where TFloats : struct, IBuffer<float> =>
            StyleTiming.Blend(weights, _logCadence, _logSpeed, SetCount, intensity);

        /// <summary>The rates for weights held as doubles.</summary>
        public StyleRates Rates(double[] weights, double intensity) => StyleTiming.Blend(weights, _logCadence, _logSpeed, intensity);

        /// <summary>
        /// True when the blend's cadence and speed at these weights are within the ratios' range before any clamp
        /// (<see cref="StyleTiming.IsInRange"/>): offline application refuses what a player would play at the bound.
        /// </summary>
        internal bool RatesInRange(double[] weights, double intensity, out double cadence, out double speed) =>
            StyleTiming.IsInRange(weights, _logCadence, _logSpeed, intensity, out cadence, out speed);

        /// <summary>
        /// How long the result takes to cover the target at constant <paramref name="rates"/>, seconds: the target's path
        /// at the style's speed (gaits), or the style's stretched timeline (other actions).
        /// </summary>
        public double DurationSeconds(in StyleRates rates) => (TargetFrames - 1) / FrameRate / rates.SpeedRatio;

        /// <summary>Advances <paramref name="clock"/> by <paramref name="deltaSeconds"/> (negative or non-finite steps count as 0) at <paramref name="rates"/>.</summary>
        public void Advance(ref StyleClock clock, double deltaSeconds, in StyleRates rates)
        {
            double dt = deltaSeconds > 0 && !double.IsInfinity(deltaSeconds) ? deltaSeconds : 0;
            clock.Seconds += dt;
            clock.PoseFrame += dt * FrameRate / rates.PeriodRatio;
            clock.PathFrame += dt * FrameRate * rates.SpeedRatio;
            clock.Progress = clock.PathFrame / (TargetFrames - 1);
        }

        /// <summary>
        /// What the result shows at <paramref name="clock"/> under <paramref name="rates"/>: a gait target's cycles loop when
        /// the style's strides are shorter than the target's (root-motion scale below 1: more steps over the same path).
        /// </summary>
        public void Sample(in StyleClock clock, in StyleRates rates, out StyleFrame frame)
        {
            int last = TargetFrames - 1;
            double progress = clock.Progress < 0 ? 0 : clock.Progress > 1 ? 1 : clock.Progress;
            // Every field is written on each path (no zeroing of the whole frame first: on Mono that is a memset).
            frame.Seconds = clock.Seconds;
            frame.Progress = progress;
            if (_loop != null)
            {
                _loop.Locate(clock.PoseFrame, rates.RootMotionScale < 1 - LoopTolerance, out frame.Pose);
                frame.PathFrame = clock.PathFrame < 0 ? 0 : clock.PathFrame > last ? last : clock.PathFrame;
                frame.TargetSeconds = frame.Pose.FrameA / FrameRate;
                return;
            }
            double[] map = _targetFrameOfStyleFrame!;
            double y = progress * (map.Length - 1);
            double tau = Signal.LinearInterpolation.At(map, y);
            frame.Pose.FrameA = frame.Pose.FrameB = tau;
            frame.Pose.BlendB = 0;
            frame.Pose.PhaseCycles = 0;
            frame.PathFrame = tau;
            frame.TargetSeconds = tau / FrameRate;
        }

        static void CheckRatios(double[] ratios, double frameRate)
        {
            if (ratios == null) throw new ArgumentNullException(nameof(ratios));
            if (ratios.Length == 0) throw new ArgumentException("At least one SF set is needed.", nameof(ratios));
            if (!(frameRate > 0) || double.IsInfinity(frameRate)) throw new ArgumentException($"The frame rate must be positive, got {frameRate}.", nameof(frameRate));
        }
    }
}
