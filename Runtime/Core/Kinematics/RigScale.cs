#nullable enable
using System;
using MotionStyle.Core.Motion;

namespace MotionStyle.Core.Kinematics
{
    /// <summary>
    /// The one rule that keeps units from deciding anything: every distance and speed threshold of the package is given
    /// for a leg (hip to knee to ankle) of <see cref="ReferenceLegLengthCm"/> cm and multiplied by the rig's
    /// <see cref="Of(LegRig)"/>, so a clip in metres, inches or centimetres, a child or a giant, meets the same rule
    /// (gait phase, contacts, travel direction, walking speed, the foot plant's floor).
    /// </summary>
    internal static class RigScale
    {
        /// <summary>The leg length, cm, every threshold is given for (an adult's thigh plus shin).</summary>
        public const double ReferenceLegLengthCm = 90;

        /// <summary>Centimetres per Unity world unit (a metre): the humanoid's normalised units and the player's root velocity are in these.</summary>
        public const double CentimetresPerUnityUnit = 100;

        /// <summary>
        /// A rig's leg length over the reference, in whatever units <paramref name="legLength"/> is given; 1 when it is not
        /// a positive finite length (thresholds then hold as given, as for a rig without legs).
        /// </summary>
        public static double ForLegLength(double legLength) =>
            legLength > 0 && !double.IsInfinity(legLength) ? legLength / ReferenceLegLengthCm : 1;

        /// <summary>The scale of <paramref name="legs"/> (their mean length); 1 for null.</summary>
        public static double Of(LegRig? legs) => legs == null ? 1 : ForLegLength(legs.MeanLengthCm);

        /// <summary>The scale of <paramref name="skeleton"/>'s legs where they are found (<see cref="LegDetection.TryDetect"/>); 1 otherwise.</summary>
        public static double Of(Skeleton skeleton) => Of(LegDetection.TryDetect(skeleton ?? throw new ArgumentNullException(nameof(skeleton))));
    }
}
