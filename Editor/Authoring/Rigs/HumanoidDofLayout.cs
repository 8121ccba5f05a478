using System;
using System.Collections.Generic;
using MotionStyle.Core.Dofs;

namespace MotionStyle.Authoring.Rigs
{
    /// <summary>
    /// The DOFs of a humanoid clip: one per muscle, in <c>HumanTrait.MuscleName</c> order, named by its muscle name (how
    /// the runtime binds humanoid DOFs) and read from its clip attribute (which differs for fingers), then the root height. The muscle list comes from Unity at run time (<c>HumanTrait.MuscleName</c>, whose length is
    /// <c>HumanTrait.MuscleCount</c>); nothing here assumes its length.
    /// </summary>
    public static class HumanoidDofLayout
    {
        /// <summary>DOF specs for <paramref name="muscleNames"/> (HumanTrait form), weighted by body part.</summary>
        /// <exception cref="ArgumentException">The list is empty, or holds a null or repeated name.</exception>
        public static DofSpec[] Create(IReadOnlyList<string> muscleNames, BodyPartWeights weights, bool includeRootHeight = true)
        {
            if (muscleNames == null) throw new ArgumentNullException(nameof(muscleNames));
            if (weights == null) throw new ArgumentNullException(nameof(weights));
            if (muscleNames.Count == 0) throw new ArgumentException("No muscle names: is this a humanoid?", nameof(muscleNames));
            var specs = new List<DofSpec>(muscleNames.Count + 1);
            var seen = new HashSet<string>(StringComparer.Ordinal);
            for (int i = 0; i < muscleNames.Count; i++)
            {
                string muscle = muscleNames[i] ?? throw new ArgumentException($"Muscle name {i} is null.", nameof(muscleNames));
                string attribute = HumanoidCurveNames.ClipAttributeOf(muscle);
                if (!seen.Add(muscle)) throw new ArgumentException($"Muscle '{muscle}' is listed twice.", nameof(muscleNames));
                BodyPart part = BodyParts.OfHumanoidMuscle(muscle);
                specs.Add(new DofSpec(muscle, attribute, part, weights[part]));
            }
            if (includeRootHeight)
                specs.Add(new DofSpec(HumanoidCurveNames.RootHeight, HumanoidCurveNames.RootHeight, BodyPart.Root, weights[BodyPart.Root]));
            return specs.ToArray();
        }

        /// <summary>
        /// DOF specs for the DOF names an SF set holds (muscle names, "RootT.y"; clip-attribute spellings of finger muscles
        /// are accepted too), e.g. to sample a neutral for baking.
        /// </summary>
        public static DofSpec[] FromDofNames(IReadOnlyList<string> dofNames, BodyPartWeights weights)
        {
            if (dofNames == null) throw new ArgumentNullException(nameof(dofNames));
            if (weights == null) throw new ArgumentNullException(nameof(weights));
            var specs = new DofSpec[dofNames.Count];
            for (int i = 0; i < specs.Length; i++)
            {
                string name = dofNames[i] ?? throw new ArgumentException($"DOF name {i} is null.", nameof(dofNames));
                BodyPart part = BodyParts.OfHumanoidMuscle(name);
                string attribute = HumanoidCurveNames.ClipAttributeOf(HumanoidCurveNames.MuscleNameOf(name));
                specs[i] = new DofSpec(name, attribute, part, weights[part]);
            }
            return specs;
        }
    }
}
