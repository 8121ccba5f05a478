namespace MotionStyle.Authoring.Alignment
{
    /// <summary>The outcome of aligning a sample (the neutral) onto a reference (the input) by CoTW.</summary>
    public sealed class CotwResult
    {
        internal CotwResult(double[][] warped, double[] sampleFrameOfReferenceFrame, int[] referenceBoundaries, int[] sampleBoundaries,
            double score, int segmentLengthFrames, int slackFrames)
        {
            Warped = warped;
            SampleFrameOfReferenceFrame = sampleFrameOfReferenceFrame;
            ReferenceBoundaries = referenceBoundaries;
            SampleBoundaries = sampleBoundaries;
            Score = score;
            SegmentLengthFrames = segmentLengthFrames;
            SlackFrames = slackFrames;
        }

        /// <summary>Every DOF of the sample (weight 0 ones too) warped onto the reference's frames: <c>Warped[dof][referenceFrame]</c>.</summary>
        public double[][] Warped { get; }

        /// <summary>
        /// The warp path: for each reference frame, the fractional sample frame it shows. Non-decreasing, starts at 0
        /// and ends at m_sample - 1; linear within each segment.
        /// </summary>
        public double[] SampleFrameOfReferenceFrame { get; }

        /// <summary>Segment boundaries on the reference, frames (SegmentCount + 1 values, from 0 to m_ref - 1).</summary>
        public int[] ReferenceBoundaries { get; }

        /// <summary>The chosen segment boundaries on the sample, frames (from 0 to m_sample - 1).</summary>
        public int[] SampleBoundaries { get; }

        /// <summary>Weighted similarity G (Eq. 3, weights normalised) of the reference and <see cref="Warped"/> over the whole length, in [-1, 1].</summary>
        public double Score { get; }

        /// <summary>Number of segments.</summary>
        public int SegmentCount => ReferenceBoundaries.Length - 1;

        /// <summary>
        /// The nominal reference segment length used, frames (as requested or from the grid; m_ref - 1 when the clip
        /// is a single segment, a uniform warp).
        /// </summary>
        public int SegmentLengthFrames { get; }

        /// <summary>The slack used, frames (0 for a single segment).</summary>
        public int SlackFrames { get; }
    }
}
