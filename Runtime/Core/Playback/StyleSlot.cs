namespace MotionStyle.Core.Playback
{
    /// <summary>What a playback table is indexed by.</summary>
    public enum TableCoordinate
    {
        /// <summary>Gait phase in cycles (0 = left mid-swing); the table is periodic with period 1.</summary>
        GaitPhase = 0,
        /// <summary>The neutral clip's normalised time, 0..1 within one play of the clip.</summary>
        ClipTime = 1,
    }

    /// <summary>
    /// Where one playback table lies in a flat float array shared by several tables, and how it is sampled. Tables are
    /// sample-major: the value of channel <c>c</c> at sample <c>k</c> is at <c>Start + k * channels + c</c>.
    /// Only ints, so it is blittable and fits in a native array.
    /// </summary>
    public struct StyleSlot
    {
        /// <summary>Index of the table's first value in the flat array.</summary>
        public int Start;
        /// <summary>Number of samples (at least 1).</summary>
        public int Samples;
        /// <summary>
        /// 1 when the table wraps: sample k is at coordinate k / <see cref="Samples"/> and the last interpolates
        /// back to the first. 0 when it does not: sample k is at k / (<see cref="Samples"/> - 1), clamped at both ends.
        /// </summary>
        public int Periodic;
        /// <summary>Which coordinate indexes the table.</summary>
        public TableCoordinate Coordinate;

        /// <summary>Creates a slot.</summary>
        public StyleSlot(int start, int samples, bool periodic, TableCoordinate coordinate)
        {
            Start = start;
            Samples = samples;
            Periodic = periodic ? 1 : 0;
            Coordinate = coordinate;
        }
    }
}
