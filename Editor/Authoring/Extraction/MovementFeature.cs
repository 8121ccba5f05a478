using System;

namespace MotionStyle.Authoring.Extraction
{
    /// <summary>The movement feature, Eq. 10: what the cue spline at omega leaves out of the style.</summary>
    public static class MovementFeature
    {
        /// <summary>Eq. 10: Y - Y_approx, frame by frame, for one DOF.</summary>
        /// <exception cref="ArgumentException">The two signals differ in length.</exception>
        public static double[] Of(double[] style, double[] approx)
        {
            if (style == null) throw new ArgumentNullException(nameof(style));
            if (approx == null) throw new ArgumentNullException(nameof(approx));
            if (approx.Length != style.Length)
                throw new ArgumentException($"Y_approx has {approx.Length} frames, Y {style.Length}.", nameof(approx));
            var movement = new double[style.Length];
            for (int f = 0; f < movement.Length; f++) movement[f] = style[f] - approx[f];
            return movement;
        }
    }
}
