#nullable enable
using System;

namespace MotionStyle.Core.Playback
{
    /// <summary>
    /// The application model a player builds for the sets bound to its neutral clip (the Unity StylePlayer on each
    /// bind): one non-gait set plays the timeline path from the neutral binding's measured alignment (or a uniform stretch without one),
    /// anything else the gait path over the clip's phase, as <c>apply --runtime</c> binds them.
    /// </summary>
    internal static class PlayerModel
    {
        /// <summary>Fewest gait cycles in one play of a clip with no bound phase (a typo of 0 would stop the clock).</summary>
        public const double MinCyclesPerPlay = 0.01;

        /// <summary>Builds the model.</summary>
        /// <param name="timeline">The binding plays one set on the timeline path.</param>
        /// <param name="cadence">Cycle ratio per set (empty: the neutral alone).</param>
        /// <param name="speed">Walking-speed ratio per set (null entries: not measured).</param>
        /// <param name="alignment">Timeline path: the clip's frame for each of the set's frames, or null (uniform).</param>
        /// <param name="timelineFrames">Timeline path: the set's frame count.</param>
        /// <param name="timelineRate">Timeline path: the set's analysis rate, Hz.</param>
        /// <param name="clipSeconds">The neutral clip's length, seconds.</param>
        /// <param name="phaseCycles">Gait path: the bound phase samples over one play, or null (assumed from the two below).</param>
        /// <param name="phaseAtStart">Gait phase at the clip's start when no phase is bound, cycles.</param>
        /// <param name="cyclesPerPlay">Gait cycles in one play when no phase is bound.</param>
        public static StyleApplication Build(bool timeline, double[] cadence, double?[] speed, double[]? alignment, int timelineFrames, double timelineRate,
            double clipSeconds, double[]? phaseCycles, double phaseAtStart, double cyclesPerPlay)
        {
            double length = Math.Max(1e-6, clipSeconds);
            if (timeline)
                return StyleApplication.ForTimelineOfClip(cadence[0], alignment, Math.Max(2, timelineFrames),
                    Math.Max(2, (int)Math.Round(length * timelineRate) + 1), timelineRate);
            // The clip playable loops the authored clip itself, so the model wraps it (GaitLoop.Loop); its "frames" are the
            // phase samples over one play.
            double[] phase = phaseCycles ?? new[] { phaseAtStart, phaseAtStart + Math.Max(MinCyclesPerPlay, cyclesPerPlay) };
            bool neutral = cadence.Length == 0;
            return StyleApplication.ForGait(neutral ? new[] { 1.0 } : cadence, neutral ? new double?[] { null } : speed,
                GaitLoop.Loop(phase), (phase.Length - 1) / length);
        }

        /// <summary>
        /// The set's frame at each of the clip's frames, from the measured alignment (the clip's frame for each of the set's
        /// frames), for the clip-time tables of several timeline sets (which play on the clip's own time, not the model's
        /// timeline): the one inverse, <see cref="Signal.LinearInterpolation.FrameOf"/>, at clip frames
        /// 0..round(last)+1-1 (CoTW aligns the ends, so the last style frame lands on the clip's last frame). Null stays null.
        /// </summary>
        public static double[]? StyleFramesOfClipFrames(double[]? clipFrameOfStyleFrame)
        {
            if (clipFrameOfStyleFrame == null || clipFrameOfStyleFrame.Length == 0) return null;
            int frames = Math.Max(2, (int)Math.Round(clipFrameOfStyleFrame[clipFrameOfStyleFrame.Length - 1]) + 1);
            var result = new double[frames];
            for (int k = 0; k < frames; k++) result[k] = Signal.LinearInterpolation.FrameOf(clipFrameOfStyleFrame, k);
            return result;
        }
    }
}
