using System;

namespace MotionStyle.Authoring.Alignment
{
    /// <summary>
    /// One segment count laid over both clips: reference boundaries round(i (m_ref - 1) / N) and nominal sample
    /// boundaries round(i (m_sample - 1) / N), i.e. each clip's own segment length.
    /// </summary>
    internal sealed class CotwSegmentation
    {
        public CotwSegmentation(int referenceFrames, int sampleFrames, int segmentCount, CotwSlackMode mode = CotwSlackMode.PerBoundary)
        {
            SegmentCount = segmentCount;
            Mode = mode;
            Reference = Boundaries(referenceFrames, segmentCount);
            Nominal = Boundaries(sampleFrames, segmentCount);
            MinReferenceLength = MinLength(Reference);
            MinNominalLength = MinLength(Nominal);
        }

        public int SegmentCount { get; }
        public CotwSlackMode Mode { get; }
        public int[] Reference { get; }
        public int[] Nominal { get; }
        public int MinReferenceLength { get; }
        public int MinNominalLength { get; }

        /// <summary>The conventions' feasibility rule: no segment (reference or nominal sample) shorter than slack + 4 frames.</summary>
        public bool Allows(int slack) => SegmentCount == 1 || (MinReferenceLength >= slack + 4 && MinNominalLength >= slack + 4);

        public int NominalLength(int segment) => Nominal[segment + 1] - Nominal[segment];

        /// <summary>
        /// How far sample boundary <paramref name="boundary"/> may lie from nominal: slack, or with cumulative slack the
        /// sum of the length changes reachable from the nearer fixed end, min(i, N - i) x slack. The ends: 0.
        /// </summary>
        public int Window(int boundary, int slack)
        {
            if (boundary <= 0 || boundary >= SegmentCount) return 0;
            return Mode == CotwSlackMode.PerBoundary ? slack : Math.Min(boundary, SegmentCount - boundary) * slack;
        }

        /// <summary>The largest <see cref="Window"/> over the interior boundaries.</summary>
        public int MaxWindow(int slack)
        {
            int w = 0;
            for (int i = 1; i < SegmentCount; i++) w = Math.Max(w, Window(i, slack));
            return w;
        }

        /// <summary>round((m_ref - 1) / length), at least 1.</summary>
        public static int CountFor(int referenceFrames, int segmentLength) =>
            Math.Max(1, (int)Math.Round((referenceFrames - 1) / (double)segmentLength, MidpointRounding.AwayFromZero));

        static int[] Boundaries(int frames, int count)
        {
            var b = new int[count + 1];
            for (int i = 0; i <= count; i++)
                b[i] = (int)Math.Round(i * (double)(frames - 1) / count, MidpointRounding.AwayFromZero);
            b[count] = frames - 1;
            return b;
        }

        static int MinLength(int[] b)
        {
            int min = int.MaxValue;
            for (int i = 1; i < b.Length; i++) min = Math.Min(min, b[i] - b[i - 1]);
            return min;
        }
    }
}
