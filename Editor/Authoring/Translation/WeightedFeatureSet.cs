using MotionStyle.Core.Features;

namespace MotionStyle.Authoring.Translation
{
    /// <summary>An SF set and its weight in a blend.</summary>
    public readonly struct WeightedFeatureSet
    {
        /// <summary>Pairs a set with a weight (0 = absent, 1 = full).</summary>
        public WeightedFeatureSet(SecondaryFeatureSet set, double weight) { Set = set; Weight = weight; }

        /// <summary>The set.</summary>
        public SecondaryFeatureSet Set { get; }
        /// <summary>Its weight.</summary>
        public double Weight { get; }
    }
}
