#nullable enable
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Motion;

namespace MotionStyle.Authoring.Extraction
{
    /// <summary>
    /// One clip as the extraction analyses it (the style or a neutral): its DOFs at the analysis rate and what was
    /// measured on it beforehand, whichever form (BVH clip or DOF matrix) it came in.
    /// </summary>
    internal sealed class ExtractionClip
    {
        public ExtractionClip(string name, DofMatrix dofs, ClipPhase? phase, double durationSeconds, double? speedCmPerSecond, double rigScale = 1)
        {
            Name = name; Dofs = dofs; Phase = phase; DurationSeconds = durationSeconds; SpeedCmPerSecond = speedCmPerSecond; RigScale = rigScale;
        }

        /// <summary>The clip's name, as the set records it.</summary>
        public string Name { get; }
        /// <summary>The DOFs at the analysis rate.</summary>
        public DofMatrix Dofs { get; }
        /// <summary>The gait phase at the frames of <see cref="Dofs"/>; null when the clip is not a gait (or it is not known).</summary>
        public ClipPhase? Phase { get; }
        /// <summary>The take's duration at its own rate, seconds (Eq. 14's m).</summary>
        public double DurationSeconds { get; }
        /// <summary>Mean horizontal root speed, the clip's length unit per second (cm/s for BVH in cm and Unity root motion); null where it was not measured.</summary>
        public double? SpeedCmPerSecond { get; }
        /// <summary>The clip's legs over 90 cm in its own unit (Core's <c>RigScale</c>); 1 where the legs are not known (DOF matrices).</summary>
        public double RigScale { get; }

        /// <summary>The same clip with <paramref name="weights"/> as its DOF weights.</summary>
        public ExtractionClip WithWeights(double[] weights) =>
            new ExtractionClip(Name, new DofMatrix(Dofs.Names, weights, Dofs.FrameRate, Dofs.Signals), Phase, DurationSeconds, SpeedCmPerSecond, RigScale);
    }

    /// <summary>A gait phase sampled at the frames of the analysis-rate matrix.</summary>
    internal sealed class ClipPhase
    {
        ClipPhase(double[] phase, double period, double cycles) { Phase = phase; PeriodSeconds = period; Cycles = cycles; }

        /// <summary>Phase in cycles (unwrapped) at each analysis frame.</summary>
        public double[] Phase { get; }
        /// <summary>Mean gait-cycle period, seconds.</summary>
        public double PeriodSeconds { get; }
        /// <summary>Gait cycles in the take.</summary>
        public double Cycles { get; }

        /// <summary><paramref name="phase"/> (per frame at <paramref name="clipRate"/>) at the frames of <paramref name="atRate"/>; null for null.</summary>
        public static ClipPhase? From(GaitPhase? phase, double clipRate, DofMatrix atRate)
        {
            if (phase == null) return null;
            var frames = new double[atRate.FrameCount];
            for (int i = 0; i < frames.Length; i++) frames[i] = i * clipRate / atRate.FrameRate;
            return new ClipPhase(Resampling.AtFrames(phase.Phase, frames), phase.PeriodSeconds, phase.Cycles);
        }
    }
}
