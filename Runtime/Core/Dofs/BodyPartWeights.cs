using System;

namespace MotionStyle.Core.Dofs
{
    /// <summary>
    /// A DOF weight (Eq. 3's u) per <see cref="BodyPart"/>: what sampled clips get as <c>DofMatrix.Weights</c>.
    /// Start from <see cref="Gait"/> (the paper's preset) or <see cref="Uniform"/> and edit single parts.
    /// </summary>
    public sealed class BodyPartWeights
    {
        /// <summary>Number of body parts (the length of <see cref="ToArray"/>).</summary>
        public const int PartCount = (int)BodyPart.Other + 1;

        /// <summary>Largest weight accepted.</summary>
        public const double MaxWeight = 100;

        readonly double[] _weights;

        BodyPartWeights(double[] weights) { _weights = weights; }

        /// <summary>The paper's gait weights: thighs and shoulders 2, hands and feet 1, toes and fingers 0, others 1.</summary>
        /// <remarks>"Shoulders" covers the clavicle (<see cref="BodyPart.Shoulder"/>) and the shoulder joint, which moves the
        /// upper arm (<see cref="BodyPart.UpperArm"/>), as <c>GaitWeights</c> does for BVH joints.</remarks>
        public static BodyPartWeights Gait()
        {
            var w = Uniform();
            w[BodyPart.UpperLeg] = 2;
            w[BodyPart.Shoulder] = 2;
            w[BodyPart.UpperArm] = 2;
            w[BodyPart.Hand] = 1;
            w[BodyPart.Foot] = 1;
            w[BodyPart.Toes] = 0;
            w[BodyPart.Fingers] = 0;
            return w;
        }

        /// <summary>Weight 1 for every part.</summary>
        public static BodyPartWeights Uniform()
        {
            var w = new double[PartCount];
            for (int i = 0; i < w.Length; i++) w[i] = 1;
            return new BodyPartWeights(w);
        }

        /// <summary>Weights from an array indexed by <see cref="BodyPart"/> (e.g. a serialized <c>float[]</c> converted).</summary>
        /// <exception cref="ArgumentException">The length is not <see cref="PartCount"/>, or a weight is negative, above <see cref="MaxWeight"/> or not finite.</exception>
        public static BodyPartWeights FromArray(double[] weights)
        {
            if (weights == null) throw new ArgumentNullException(nameof(weights));
            if (weights.Length != PartCount)
                throw new ArgumentException($"Expected {PartCount} body-part weights, got {weights.Length}.", nameof(weights));
            var w = new BodyPartWeights(new double[PartCount]);
            for (int i = 0; i < PartCount; i++) w[(BodyPart)i] = weights[i];
            return w;
        }

        /// <summary>The weight of <paramref name="part"/>.</summary>
        /// <exception cref="ArgumentOutOfRangeException">Setting a weight that is negative, above <see cref="MaxWeight"/> or not finite, or an undefined part.</exception>
        public double this[BodyPart part]
        {
            get => _weights[Index(part)];
            set
            {
                if (!(value >= 0 && value <= MaxWeight))
                    throw new ArgumentOutOfRangeException(nameof(value), value, $"The weight of {part} must be in [0, {MaxWeight}].");
                _weights[Index(part)] = value;
            }
        }

        /// <summary>A copy indexed by <see cref="BodyPart"/>.</summary>
        public double[] ToArray() => (double[])_weights.Clone();

        /// <summary>An independent copy.</summary>
        public BodyPartWeights Clone() => new BodyPartWeights(ToArray());

        /// <summary>True when every part has the same weight as in <paramref name="other"/>.</summary>
        public bool SameAs(BodyPartWeights other)
        {
            if (other == null) return false;
            for (int i = 0; i < PartCount; i++)
                if (_weights[i] != other._weights[i]) return false;
            return true;
        }

        static int Index(BodyPart part)
        {
            int i = (int)part;
            if (i < 0 || i >= PartCount) throw new ArgumentOutOfRangeException(nameof(part), part, "Unknown body part.");
            return i;
        }
    }
}
