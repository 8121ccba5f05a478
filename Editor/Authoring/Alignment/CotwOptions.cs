using System;
using System.Collections.Generic;

namespace MotionStyle.Authoring.Alignment
{
    /// <summary>How far CoTW's sample boundaries may move from their nominal positions.</summary>
    public enum CotwSlackMode
    {
        /// <summary>
        /// Default. Every interior boundary stays within slack of its nominal position (and every segment changes its
        /// length by at most slack): the whole warp never leaves the uniform map by more than slack frames. Stricter than
        /// Nielsen's COW; cheap, and enough where the two takes keep a steady relative pace.
        /// </summary>
        PerBoundary,
        /// <summary>
        /// Nielsen's COW: each segment changes its length by at most slack, and these shifts add up, so boundary i may
        /// lie up to min(i, N - i) x slack from nominal (N segments; the ends fixed). Follows timing that drifts
        /// further than one slack (a slower stretch mid-take); costs more, as boundaries have more candidate positions.
        /// </summary>
        Cumulative,
    }

    /// <summary>Which inner-loop implementation CoTW uses.</summary>
    public enum CotwKernelPath
    {
        /// <summary>SIMD where the runtime accelerates System.Numerics vectors (.NET), unrolled scalar code otherwise.</summary>
        Auto,
        /// <summary>Always the unrolled scalar code that Unity's Mono and IL2CPP run: reproduces their results on .NET.</summary>
        Scalar,
    }

    /// <summary>
    /// CoTW settings, in frames at the signals' rate. A value left null is searched over the grid of the conventions,
    /// given at 30 Hz and scaled by frameRate / 30 (rounded half away from zero):
    /// reference segment length {10, 15, 20, 30} frames at 30 Hz (about 0.33-1 s; {20, 30, 40, 60} at 60 Hz) times slack
    /// {1, 2, 3, 4, 5} frames at 30 Hz ({2, 4, 6, 8, 10} at 60 Hz). Configurations whose segments are shorter than
    /// slack + 4 frames are skipped; the one with the highest <see cref="CotwResult.Score"/> wins (ties: the shorter
    /// segment, then the smaller slack).
    /// </summary>
    public sealed class CotwOptions
    {
        /// <summary>Grid of reference segment lengths, frames at 30 Hz.</summary>
        public static IReadOnlyList<int> GridSegmentLengthsAt30Hz { get; } = new[] { 10, 15, 20, 30 };

        /// <summary>Grid of slacks, frames at 30 Hz.</summary>
        public static IReadOnlyList<int> GridSlacksAt30Hz { get; } = new[] { 1, 2, 3, 4, 5 };

        /// <summary>
        /// Nominal reference segment length, frames (the segment count is round((m_ref - 1) / length), at least 1);
        /// null searches the grid.
        /// </summary>
        public int? SegmentLengthFrames { get; set; }

        /// <summary>
        /// Slack, frames: how much each sample segment may change its nominal length, and (see <see cref="SlackMode"/>)
        /// how far each interior sample boundary may move from its nominal position; null searches the grid.
        /// </summary>
        public int? SlackFrames { get; set; }

        /// <summary>Whether boundary shifts are bounded per boundary (default) or add up across segments (Nielsen's COW).</summary>
        public CotwSlackMode SlackMode { get; set; } = CotwSlackMode.PerBoundary;

        /// <summary>The inner loop's implementation (results agree to rounding).</summary>
        public CotwKernelPath Kernel { get; set; } = CotwKernelPath.Auto;

        /// <summary>Segment lengths to try at <paramref name="frameRate"/> Hz, ascending.</summary>
        internal int[] SegmentLengths(double frameRate)
        {
            if (SegmentLengthFrames.HasValue)
            {
                if (SegmentLengthFrames.Value < 1)
                    throw new ArgumentOutOfRangeException(nameof(SegmentLengthFrames), SegmentLengthFrames.Value, "Segment length must be at least 1 frame.");
                return new[] { SegmentLengthFrames.Value };
            }
            return Scale(GridSegmentLengthsAt30Hz, frameRate);
        }

        /// <summary>Slacks to try at <paramref name="frameRate"/> Hz, ascending.</summary>
        internal int[] Slacks(double frameRate)
        {
            if (SlackFrames.HasValue)
            {
                if (SlackFrames.Value < 0)
                    throw new ArgumentOutOfRangeException(nameof(SlackFrames), SlackFrames.Value, "Slack cannot be negative.");
                return new[] { SlackFrames.Value };
            }
            return Scale(GridSlacksAt30Hz, frameRate);
        }

        internal bool IsFixed => SegmentLengthFrames.HasValue && SlackFrames.HasValue;

        static int[] Scale(IReadOnlyList<int> at30Hz, double frameRate)
        {
            var result = new int[at30Hz.Count];
            for (int i = 0; i < result.Length; i++)
                result[i] = Math.Max(1, (int)Math.Round(at30Hz[i] * frameRate / 30, MidpointRounding.AwayFromZero));
            return result;
        }
    }
}
