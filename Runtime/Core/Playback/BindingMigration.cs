using System;

namespace MotionStyle.Core.Playback
{
    /// <summary>
    /// Reads what older neutral bindings stored. Version 1 stored each set's alignment as the inverse map (the set's
    /// fractional frame for each clip frame); version 2 stores the forward map the timeline path takes (the clip's frame
    /// for each set frame). A version-1 binding is turned forward by the one inverse,
    /// <see cref="Signal.LinearInterpolation.FrameOf"/>, exactly as the version-1 player turned it at bind time, so an
    /// asset measured before plays as it did; measuring the clip again gives the exact map (held stretches included).
    /// </summary>
    internal static class BindingMigration
    {
        /// <summary>The forward map (clip frame of each of the set's <paramref name="setFrames"/> frames) of a version-1 alignment.</summary>
        /// <exception cref="ArgumentException">Fewer than 2 set frames, or an empty map.</exception>
        public static double[] ClipFramesOfVersion1(double[] styleFrameOfClipFrame, int setFrames)
        {
            if (styleFrameOfClipFrame == null) throw new ArgumentNullException(nameof(styleFrameOfClipFrame));
            if (styleFrameOfClipFrame.Length == 0) throw new ArgumentException("The version-1 alignment is empty.", nameof(styleFrameOfClipFrame));
            if (setFrames < 2) throw new ArgumentException($"The set has {setFrames} frame(s); at least 2 are needed.", nameof(setFrames));
            var result = new double[setFrames];
            for (int y = 0; y < setFrames; y++) result[y] = Signal.LinearInterpolation.FrameOf(styleFrameOfClipFrame, y);
            return result;
        }
    }
}
