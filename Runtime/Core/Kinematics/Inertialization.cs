using System;
using MotionStyle.Core.Mathematics;

namespace MotionStyle.Core.Kinematics
{
    /// <summary>
    /// Inertialization's decay of an offset (Bollo's inertialization as Holden writes it in orangeduck's Motion-Matching,
    /// <c>spring.h</c>: <c>decay_spring_damper_exact</c>): after a switch of target the output keeps its position and
    /// velocity, and the difference decays toward zero by a critically damped spring. The closed form is exact for any
    /// time step, so a 30 fps and a 60 fps player, or jittered steps, follow the same curve. Allocation-free.
    /// </summary>
    internal static class Inertialization
    {
        /// <summary>Decay rate of a critically damped spring whose offset halves (from rest) in about <paramref name="halflife"/> s.</summary>
        public static double Rate(double halflife) => 2 * Ln2 / halflife;

        const double Ln2 = 0.69314718055994531;

        /// <summary>
        /// Advances an offset <paramref name="x"/> with velocity <paramref name="v"/>, and a turn <paramref name="a"/> with
        /// rate <paramref name="w"/>, by <paramref name="dt"/> seconds at decay rate <paramref name="y"/> (one exponential for both).
        /// </summary>
        public static void Decay(ref Vec3 x, ref Vec3 v, ref double a, ref double w, double y, double dt)
        {
            double e = Math.Exp(-y * dt), k = y * dt;
            double jx = v.X + x.X * y, jy = v.Y + x.Y * y, jz = v.Z + x.Z * y, ja = w + a * y;
            x = new Vec3(e * (x.X + jx * dt), e * (x.Y + jy * dt), e * (x.Z + jz * dt));
            v = new Vec3(e * (v.X - jx * k), e * (v.Y - jy * k), e * (v.Z - jz * k));
            a = e * (a + ja * dt);
            w = e * (w - ja * k);
        }
    }
}
