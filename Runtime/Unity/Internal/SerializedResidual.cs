using System;
using MotionStyle.Core.Features;
using MotionStyle.Core.Playback;
using UnityEngine;

namespace MotionStyle.Internal
{
    /// <summary>
    /// Core's <see cref="MovementResidual"/> (the movement the cycle form does not explain) as Unity serialises it: the
    /// kept DOFs' indices and a frame-major flat array of doubles, so the conversion back is exact.
    /// </summary>
    [Serializable]
    sealed class SerializedResidual
    {
        [SerializeField, Tooltip("Whether the set keeps movement beyond its cycle form (played on the output's own time).")]
        bool m_Present;
        [SerializeField, Tooltip("Indices of the DOFs kept, increasing.")]
        int[] m_Dofs = Array.Empty<int>();
        [SerializeField, Tooltip("Frames stored, at the set's analysis rate.")]
        int m_Frames;
        [SerializeField, Tooltip("The residual, [frame * kept + k], in DOF units.")]
        double[] m_Values = Array.Empty<double>();

        public void From(MovementResidual residual)
        {
            m_Present = residual != null;
            if (residual == null)
            {
                m_Dofs = Array.Empty<int>();
                m_Frames = 0;
                m_Values = Array.Empty<double>();
                return;
            }
            m_Dofs = (int[])residual.Dofs.Clone();
            m_Frames = residual.FrameCount;
            m_Values = FlatArrays.Flatten(residual.Values, residual.Dofs.Length);
        }

        public MovementResidual ToCore() => m_Present
            ? new MovementResidual { Dofs = (int[])m_Dofs.Clone(), Values = FlatArrays.Unflatten(m_Values, m_Frames, m_Dofs.Length) }
            : null;

        /// <summary>Null when consistent with <paramref name="dofs"/> DOFs, else what is wrong.</summary>
        public string Check(int dofs, bool cyclic)
        {
            if (!m_Present) return null;
            if (!cyclic) return "the set keeps a movement residual but has no cycle form to play it beside";
            for (int k = 0; k < m_Dofs.Length; k++)
                if (m_Dofs[k] < 0 || m_Dofs[k] >= dofs || (k > 0 && m_Dofs[k] <= m_Dofs[k - 1]))
                    return $"movement residual DOF index {m_Dofs[k]} (entry {k}) must lie in 0..{dofs - 1} and increase";
            if (m_Frames < 2) return $"the movement residual has {m_Frames} frame(s); at least 2 are needed";
            if (m_Values.Length != m_Frames * m_Dofs.Length)
                return $"the movement residual holds {m_Values.Length} values, {m_Frames} frames x {m_Dofs.Length} DOFs need {m_Frames * m_Dofs.Length}";
            int bad = AssetChecks.FirstNonFinite(m_Values);
            if (bad >= 0) return $"movement residual value {bad} (frame {bad / Math.Max(1, m_Dofs.Length)}) is not finite";
            return null;
        }
    }
}
