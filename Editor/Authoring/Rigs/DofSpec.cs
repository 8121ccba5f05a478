using MotionStyle.Core.Dofs;
namespace MotionStyle.Authoring.Rigs
{
    /// <summary>One DOF of a humanoid clip: its name in the DOF matrix and SF set, the clip curve it is read from, its body part and weight.</summary>
    public sealed class DofSpec
    {
        /// <summary>Creates a spec.</summary>
        public DofSpec(string name, string attribute, BodyPart part, double weight)
        {
            Name = name; Attribute = attribute; Part = part; Weight = weight;
        }

        /// <summary>DOF name: the muscle name as <c>HumanTrait.MuscleName</c> gives it ("Left Index 1 Stretched"), or "RootT.y".</summary>
        public string Name { get; }
        /// <summary>The clip's curve attribute, bound to the Animator at path "" ("LeftHand.Index.1 Stretched").</summary>
        public string Attribute { get; }
        /// <summary>Body part.</summary>
        public BodyPart Part { get; }
        /// <summary>DOF weight u.</summary>
        public double Weight { get; }

        /// <inheritdoc/>
        public override string ToString() => Name;
    }
}
