#nullable enable
using MotionStyle.Authoring.Feet;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Motion;

namespace MotionStyle.Authoring.Translation
{
    /// <summary>A translated clip and what happened on the way.</summary>
    public sealed class TranslationResult
    {
        internal TranslationResult(MotionClip clip, AlignmentMode alignment, double timeScale, double periodRatio, FootContacts? contacts, SkateReport? before, SkateReport? after)
        {
            Clip = clip; Alignment = alignment; TimeScale = timeScale; PeriodRatio = periodRatio; Contacts = contacts; SkateBefore = before; SkateAfter = after;
        }

        /// <summary>The styled clip.</summary>
        public MotionClip Clip { get; }
        /// <summary>How the features were mapped: <see cref="AlignmentMode.Phase"/> or <see cref="AlignmentMode.Cotw"/>.</summary>
        public AlignmentMode Alignment { get; }
        /// <summary>Duration of the result over the target's: for gaits (1 / speed ratio)^w, otherwise temporal^w.</summary>
        public double TimeScale { get; }
        /// <summary>Gait-cycle period of the result over the target's: temporal^w.</summary>
        public double PeriodRatio { get; }
        /// <summary>Foot contacts on the result's timeline (from the target neutral), or null without legs.</summary>
        public FootContacts? Contacts { get; }
        /// <summary>Skate of the result before foot correction.</summary>
        public SkateReport? SkateBefore { get; }
        /// <summary>Skate after foot correction (null when correction was off).</summary>
        public SkateReport? SkateAfter { get; }
        /// <summary>Which way the target travels relative to its facing.</summary>
        public TravelDirection Travel { get; internal set; }
        /// <summary>What of the style was left out and why (e.g. "target walks backward; style from a forward walk: posture only (60 %)"); empty when all of it applied.</summary>
        public string[] Warnings { get; internal set; } = System.Array.Empty<string>();
        /// <summary>
        /// Output times, seconds, at which the direction the played frames travel changed (the application followed it:
        /// <c>DirectionFollower</c>), each with the new direction in <see cref="DirectionChanges"/>; empty when it never changed.
        /// </summary>
        public double[] DirectionChangeSeconds { get; internal set; } = System.Array.Empty<double>();
        /// <summary>The direction taken at each of <see cref="DirectionChangeSeconds"/>.</summary>
        public TravelDirection[] DirectionChanges { get; internal set; } = System.Array.Empty<TravelDirection>();
    }
}
