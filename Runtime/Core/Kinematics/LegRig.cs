#nullable enable
using System;
using MotionStyle.Core.Motion;

namespace MotionStyle.Core.Kinematics
{
    /// <summary>A biped's two legs. Index 0 is the left leg, 1 the right, in every per-foot array of this namespace.</summary>
    public sealed class LegRig
    {
        readonly LegJoints[] _legs;

        /// <summary>Creates a rig from two legs.</summary>
        public LegRig(LegJoints left, LegJoints right)
        {
            _legs = new[] { left, right };
        }

        /// <summary>Index of the left leg in per-foot arrays.</summary>
        public const int LeftIndex = 0;
        /// <summary>Index of the right leg in per-foot arrays.</summary>
        public const int RightIndex = 1;
        /// <summary>Number of legs (always 2).</summary>
        public int Count => _legs.Length;

        /// <summary>The left leg.</summary>
        public LegJoints Left => _legs[LeftIndex];
        /// <summary>The right leg.</summary>
        public LegJoints Right => _legs[RightIndex];
        /// <summary>Leg <paramref name="index"/>: 0 left, 1 right.</summary>
        public LegJoints this[int index] => _legs[index];

        /// <summary>Mean of the two legs' lengths (thigh plus shin), cm.</summary>
        public double MeanLengthCm => 0.5 * (_legs[0].LengthCm + _legs[1].LengthCm);

        /// <summary>
        /// <see cref="MeanLengthCm"/> over the 90 cm leg every distance and speed threshold is given for, in the clip's own
        /// unit: about 1 for an adult in cm, 0.01 in metres, 0.39 in inches (the one rule, Core's <c>RigScale</c>).
        /// </summary>
        public double Scale => RigScale.Of(this);

        /// <summary>
        /// A rig from explicit joint names (exact, case-sensitive, as the skeleton spells them). Toe names may be
        /// null when the rig has no toes.
        /// </summary>
        /// <exception cref="LegJointNotFoundException">A named joint is not in the skeleton.</exception>
        /// <exception cref="ArgumentException">The named joints do not form hip - knee - ankle - toe chains.</exception>
        public static LegRig FromNames(Skeleton skeleton,
            string leftHip, string leftKnee, string leftAnkle, string? leftToe,
            string rightHip, string rightKnee, string rightAnkle, string? rightToe)
        {
            if (skeleton == null) throw new ArgumentNullException(nameof(skeleton));
            return new LegRig(
                LegJoints.FromIndices(skeleton, Find(skeleton, leftHip, "left hip"), Find(skeleton, leftKnee, "left knee"),
                    Find(skeleton, leftAnkle, "left ankle"), leftToe == null ? -1 : Find(skeleton, leftToe, "left toe")),
                LegJoints.FromIndices(skeleton, Find(skeleton, rightHip, "right hip"), Find(skeleton, rightKnee, "right knee"),
                    Find(skeleton, rightAnkle, "right ankle"), rightToe == null ? -1 : Find(skeleton, rightToe, "right toe")));
        }

        static int Find(Skeleton skeleton, string name, string role)
        {
            if (name == null) throw new ArgumentNullException(role);
            int index = skeleton.IndexOf(name);
            if (index < 0) throw new LegJointNotFoundException(role, new[] { name });
            return index;
        }
    }
}
