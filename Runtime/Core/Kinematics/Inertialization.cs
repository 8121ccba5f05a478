using System;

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
        /// Advances a horizontal offset (<paramref name="x"/>, <paramref name="z"/>) with velocity (<paramref name="vx"/>,
        /// <paramref name="vz"/>), and a turn <paramref name="a"/> with rate <paramref name="w"/>, by <paramref name="dt"/>
        /// seconds at decay rate <paramref name="y"/> (one exponential for all). In scalars: Mono's JIT (Unity's) builds
        /// and copies a temporary for each Vec3 assignment.
        /// </summary>
        public static void Decay(ref double x, ref double z, ref double vx, ref double vz, ref double a, ref double w, double y, double dt)
        {
            double e = Math.Exp(-y * dt), k = y * dt;
            double jx = vx + x * y, jz = vz + z * y, ja = w + a * y;
            x = e * (x + jx * dt);
            z = e * (z + jz * dt);
            vx = e * (vx - jx * k);
            vz = e * (vz - jz * k);
            a = e * (a + ja * dt);
            w = e * (w - ja * k);
        }
    }
}
