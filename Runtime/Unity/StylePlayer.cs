using System;
using System.Collections.Generic;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Playback;
using MotionStyle.Internal;
using UnityEngine;
using UnityEngine.Animations;
using UnityEngine.Experimental.Animations;
using UnityEngine.Playables;

namespace MotionStyle
{
    /// <summary>
    /// Plays a neutral clip with one or more SF sets added: a PlayableGraph (clip -&gt; style job -&gt; the
    /// Animator) built in <c>OnEnable</c> and destroyed, with every native array, in <c>OnDisable</c>. The job adds
    /// posture and movement at the clip's gait phase (cyclic sets) or on the style's timeline, times each set's weight and
    /// the <see cref="Intensity"/>; timing is Core's one application model (gaits: the clip steps at the style's cadence,
    /// root motion is scaled to its ground speed; one non-gait set: the clip is set each frame to the target time the
    /// model maps the style's timeline to, and ends with it); the root height is played; the feet are planted from the neutral's
    /// contacts. Switching moods (<see cref="SetStyle"/>) only changes weights inside
    /// the job: no graph rewire, no <c>Animator.Rebind</c>, so other animation jobs keep their state.
    /// </summary>
    [AddComponentMenu("Motion Style/Style Player")]
    [DisallowMultipleComponent]
    [RequireComponent(typeof(Animator))]
    public sealed partial class StylePlayer : MonoBehaviour
    {
        /// <summary>Largest <see cref="Intensity"/>.</summary>
        public const float MaxIntensity = 2f;
        internal const ushort OutputSortingOrder = 900; // explicit, as Animation Rigging's 1000: after a controller (the style replaces its pose), before rigs

        [SerializeField, Tooltip("The neutral clip the style is added to (a walk loop for cyclic sets).")]
        AnimationClip m_NeutralClip;
        [SerializeField, Tooltip("SF sets and the weights they start with (0..1 each; all 0 plays the neutral).")]
        List<StyleLayer> m_Styles = new List<StyleLayer>();
        [SerializeField, Range(0f, MaxIntensity), Tooltip("Style intensity: 0 neutral, 1 as extracted, above 1 exaggerates. 0..2.")]
        float m_Intensity = 1f;
        [SerializeField, Tooltip("Apply the temporal feature: play the clip at the styles' speed (root motion follows).")]
        bool m_ApplyTemporal = true;
        [SerializeField, Range(0f, 1f), Tooltip("Foot-plant IK weight, 0..1 (0 off).")]
        float m_FootIkWeight = 1f;
        [SerializeField, Min(0.01f), Tooltip("Gait cycles in one play of the neutral clip, used when no phase was bound (1 for a one-cycle walk loop).")]
        float m_CyclesPerPlay = 1f;
        [SerializeField, Range(0f, 1f), Tooltip("Gait phase at the clip's start, cycles (0 = left mid-swing), used when no phase was bound.")]
        float m_PhaseAtStart = 0f;
        [SerializeField, Tooltip("Generic rigs: left leg joints for foot planting (humanoids use IK goals).")]
        LegBones m_LeftLeg = new LegBones();
        [SerializeField, Tooltip("Generic rigs: right leg joints for foot planting.")]
        LegBones m_RightLeg = new LegBones();
        [SerializeField, Tooltip("Optional: the neutral clip's phase, contacts and CoTW alignments, measured in the editor (Assets > Motion Style > Measure Neutral Clip) and applied on enable.")]
        StyleNeutralBinding m_NeutralBinding;
        [SerializeField, HideInInspector]
        SerializedBinding m_Binding = new SerializedBinding();

        readonly List<StyleFeatureSet> m_Sets = new List<StyleFeatureSet>();
        readonly WeightFader m_Fader = new WeightFader();
        StyleJobBinder m_Binder;
        PlayableGraph m_Graph;
        AnimationClipPlayable m_ClipPlayable;
        AnimationScriptPlayable m_ScriptPlayable;
        Animator m_Animator;
        StyleApplication m_Model;
        DirectionFollower m_Direction;
        int m_WarnedDirections; // one bit per TravelDirection whose note was logged
        StyleClock m_Clock;
        StyleRates m_Rates = StyleRates.Neutral;
        Vector3 m_LastPosition;
        bool m_WarnedAboutMovement;
        bool m_WarnedAboutNeutralBinding;
        bool m_WarnedAboutLegs;

        /// <summary>Raised once when a cross-fade has reached its target weights.</summary>
        public event Action<StylePlayer> FadeCompleted;

        /// <summary>The neutral clip. Changing it while enabled rebuilds the graph.</summary>
        public AnimationClip NeutralClip
        {
            get => m_NeutralClip;
            set
            {
                if (m_NeutralClip == value) return;
                m_NeutralClip = value;
                if (isActiveAndEnabled && Application.isPlaying) { OnDisable(); OnEnable(); } // no graph outside Play mode
            }
        }

        /// <summary>
        /// The measured binding of the neutral clip (phase, contacts, alignments), applied when the player is enabled or
        /// when this is set while enabled; what it holds replaces what was bound before. Null leaves the binding alone.
        /// </summary>
        public StyleNeutralBinding NeutralBinding
        {
            get => m_NeutralBinding;
            set
            {
                if (m_NeutralBinding == value) return;
                m_NeutralBinding = value;
                m_WarnedAboutNeutralBinding = false;
                if (ApplyNeutralBinding()) Rebind();
            }
        }

        /// <summary>Style intensity, clamped to 0..<see cref="MaxIntensity"/>: 0 is the neutral, 1 the sets as extracted.</summary>
        public float Intensity
        {
            get => m_Intensity;
            set => m_Intensity = Mathf.Clamp(value, 0f, MaxIntensity);
        }

        /// <summary>Foot-plant IK weight, clamped to 0..1.</summary>
        public float FootIkWeight
        {
            get => m_FootIkWeight;
            set => m_FootIkWeight = Mathf.Clamp01(value);
        }

        /// <summary>Whether the temporal feature drives the clip's speed.</summary>
        public bool ApplyTemporal
        {
            get => m_ApplyTemporal;
            set => m_ApplyTemporal = value;
        }

        /// <summary>True while the graph exists (enabled with a neutral clip).</summary>
        public bool IsPlaying => m_Graph.IsValid();
        /// <summary>True while a cross-fade is under way.</summary>
        public bool IsFading => m_Fader.IsFading;
        /// <summary>
        /// The style's current ground speed over the neutral's (the blended speed ratio: 1 neutral, elderly about 0.66).
        /// Root motion is scaled to it; a character moved by script rather than root motion should scale its speed by
        /// this, or its feet slide.
        /// </summary>
        public float SpeedFactor => (float)m_Rates.SpeedRatio;
        /// <summary>
        /// The direction the character travels now, followed frame by frame from the root motion (forward, backward,
        /// left, right; standing keeps the last): a set from a forward walk plays whole while it walks forward and only
        /// its posture while it walks backward (DirectionRule), cross-faded in the job without a rebind.
        /// </summary>
        public TravelDirection Travel => m_Direction?.Direction ?? m_Binding.Travel;
        /// <summary>The neutral's current gait phase, cycles (0 = left mid-swing).</summary>
        public double Phase => m_Binder != null ? m_Binder.Job.Phase : 0;
        /// <summary>Number of sets in the blend.</summary>
        public int StyleCount => m_Sets.Count;
        /// <summary>DOFs of the sets that drive nothing on this rig (bound when the graph was built).</summary>
        public int UnboundDofCount => m_Binder?.UnboundDofs ?? 0;
        /// <summary>Where the foot contacts come from: the bound neutral, the set's reference neutral, the gait phase, or none.</summary>
        public FootContactSource ContactSource => m_Binder?.ContactSource ?? FootContactSource.None;

        internal AnimationPlayableOutput Output { get; private set; } // the graph's output (tests check source and order)
        internal bool PlantsFromGoals => m_Binder?.Legs == LegSource.HumanGoals; // an optimized humanoid's feet (tests)
        internal AnimationClip PlayingClip => m_ClipPlayable.IsValid() ? m_ClipPlayable.GetAnimationClip() : null; // the clip the graph plays (tests)
        /// <summary>Set <paramref name="index"/> of the blend.</summary>
        public StyleFeatureSet GetStyle(int index) => m_Sets[index];

        /// <summary>The current weight of <paramref name="set"/> (0 when it is not in the blend).</summary>
        public float GetWeight(StyleFeatureSet set)
        {
            int i = m_Sets.IndexOf(set);
            return i >= 0 ? (float)m_Fader[i] : 0f;
        }

        /// <summary>The weight <paramref name="set"/> is fading to (0 when it is not in the blend).</summary>
        public float GetTargetWeight(StyleFeatureSet set)
        {
            int i = m_Sets.IndexOf(set);
            return i >= 0 ? (float)m_Fader.Target(i) : 0f;
        }

        /// <summary>
        /// Cross-fades to <paramref name="set"/> alone (weight 1, every other set 0) over
        /// <paramref name="fadeSeconds"/>; null fades to the neutral. A set not yet in the blend is added (tabulated once).
        /// </summary>
        /// <exception cref="ArgumentException">The set is invalid (the message says how).</exception>
        public void SetStyle(StyleFeatureSet set, float fadeSeconds)
        {
            int index = set != null ? Add(set) : -1;
            for (int i = 0; i < m_Fader.Count; i++) m_Fader.SetTarget(i, i == index ? 1 : 0);
            m_Fader.Begin(fadeSeconds);
        }

        /// <summary>
        /// Cross-fades <paramref name="set"/>'s weight to <paramref name="weight"/> (clamped 0..1) over
        /// <paramref name="fadeSeconds"/>, other sets fading on toward their own targets. Weights are not normalised:
        /// 0.5 and 0.5 is the mean of two sets, 0.5 alone half a set.
        /// </summary>
        /// <exception cref="ArgumentException">The set is invalid.</exception>
        public void SetWeight(StyleFeatureSet set, float weight, float fadeSeconds)
        {
            if (set == null) throw new ArgumentNullException(nameof(set));
            int index = Add(set);
            m_Fader.SetTarget(index, Mathf.Clamp01(weight));
            m_Fader.Begin(fadeSeconds);
        }

        /// <summary>Generic rigs: the joints of leg <paramref name="leg"/> (0 left, 1 right) for foot planting; toes may be null.</summary>
        public void SetLeg(int leg, Transform upper, Transform lower, Transform foot, Transform toes)
        {
            if (leg != LegRig.LeftIndex && leg != LegRig.RightIndex) throw new ArgumentOutOfRangeException(nameof(leg), leg, "0 is the left leg, 1 the right.");
            (leg == LegRig.LeftIndex ? m_LeftLeg : m_RightLeg).Set(upper, lower, foot, toes);
            Rebind();
        }

        void OnEnable()
        {
            m_Animator = GetComponent<Animator>();
            m_PlayingSetup = CurrentSetup();
            if (m_NeutralClip == null || m_Animator == null)
            {
                Debug.LogWarning("StylePlayer needs an Animator and a neutral clip; nothing plays.", this);
                return;
            }
            StartAuthoredList(); // the serialized Styles list, or the blend kept over a disable/enable (StylePlayer.Inspector.cs)

            // The neutral binding goes in before the job data is built, so enabling builds the arrays once.
            ApplyNeutralBinding();
            m_Binder = new StyleJobBinder();
            m_Clock = default; // a new graph starts the clip at 0
            m_Direction = null; // and the direction at the binding's
            Bind();
            m_Graph = PlayableGraph.Create(name + ".StylePlayer");
            m_Graph.SetTimeUpdateMode(DirectorUpdateMode.GameTime);
            m_ClipPlayable = AnimationClipPlayable.Create(m_Graph, m_NeutralClip);
            // The job plants the feet itself (as the animation-jobs samples do for their own IK).
            m_ClipPlayable.SetApplyFootIK(false);
            m_ScriptPlayable = AnimationScriptPlayable.Create(m_Graph, m_Binder.Job, 1);
            m_Graph.Connect(m_ClipPlayable, 0, m_ScriptPlayable, 0);
            m_ScriptPlayable.SetInputWeight(0, 1f);
            AnimationPlayableOutput output = Output = AnimationPlayableOutput.Create(m_Graph, "Style", m_Animator);
            output.SetSourcePlayable(m_ScriptPlayable);
            output.SetAnimationStreamSource(AnimationStreamSource.DefaultValues);
            output.SetSortingOrder(OutputSortingOrder);
            m_LastPosition = transform.position;
            Step(0f);
            m_Graph.Play();
        }

        void OnDisable()
        {
            if (m_Graph.IsValid()) m_Graph.Destroy();
            // After the graph: the job may no longer read the arrays.
            m_Binder?.Dispose();
            m_Binder = null;
        }

        /// <summary>
        /// One frame of main-thread work: advance the fade, write the weights, set the clip's speed, and hand the
        /// job this frame's phase. Allocation-free.
        /// </summary>
        internal void Step(float deltaSeconds)
        {
            if (!m_Graph.IsValid() || m_Binder == null) return;
            bool wasFading = m_Fader.IsFading;
            // The one application model (Core): fade, rates, clock and phase, exactly as `motionstyle apply --runtime` steps it.
            // The direction follows the root velocity the job read last evaluation: metres per second in the avatar's frame
            // (+Z facing, +X right), in centimetres per second towards the facing and the left for Core.
            Vector3 velocity = m_Binder.TravelVelocity[0];
            TravelDirection before = m_Direction.Direction;
            StylePlayback.Step(m_Model, m_Fader, m_Direction, RigScale.CentimetresPerUnityUnit * velocity.z, -RigScale.CentimetresPerUnityUnit * velocity.x, ref m_Clock, deltaSeconds,
                m_ApplyTemporal ? m_Intensity : 0f, new NativeBuffer<float>(m_Binder.SetWeights), new NativeBuffer<float>(m_Binder.Weights),
                out m_Rates, out StyleFrame frame);
            if (m_Direction.Direction != before) WarnAboutDirection(m_Direction.Direction);
            double clipTime = m_Model.TargetFrames > 1 ? frame.Pose.FrameA / (m_Model.TargetFrames - 1) : 0;
            if (m_Model.UsesPhase)
            {
                // Gaits: the clip's pose clock runs at the style's cadence; the graph advances it by dt x speed, as the model's clock.
                m_ClipPlayable.SetSpeed(1 / m_Rates.PeriodRatio);
            }
            else
            {
                // Other actions: the clip shows the target time the model maps this instant to (the style's timeline through
                // the set's warp and the bound CoTW), the value `apply --runtime` poses (StyleFrame.TargetSeconds); speed 0
                // so the graph does not move it. Root motion: one SetTime per frame streams the clip's root motion between
                // the previous and the new time (see PlayClipAt).
                PlayClipAt(frame.TargetSeconds, deltaSeconds);
            }

            StyleJob job = m_Binder.Job;
            job.Phase = frame.Pose.PhaseCycles;
            // Timeline tables are on the style's own timeline (the model's progress) on the timeline path, on the clip's time otherwise.
            job.ClipTime = m_Model.UsesPhase ? clipTime : frame.Progress;
            job.ContactTime = clipTime;
            job.Seconds = frame.Seconds; // the movement residual's clock: the output's own time
            job.RootMotionScale = (float)m_Rates.RootMotionScale;
            job.ScaleStreamVelocity = m_RootMotion == RootMotionPath.StreamVelocity; // else OnAnimatorMove scales the delta
            job.Intensity = m_Intensity;
            // The IK corrects what the style changes: it fades in and out with the style's influence, so a weight
            // of 0 leaves the neutral pose exactly as the clip has it (the soft IK limit would otherwise nudge it).
            double influence = 0;
            for (int i = 0; i < m_Fader.Count; i++) influence += Math.Abs(m_Fader[i]);
            job.FootIkWeight = m_FootIkWeight * (float)Math.Min(1.0, influence * m_Intensity);
            job.DeltaSeconds = deltaSeconds;
            m_Binder.Job = job;
            m_ScriptPlayable.SetJobData(job);

            WarnIfMovedWithoutRootMotion(deltaSeconds);
            if (wasFading && !m_Fader.IsFading) FadeCompleted?.Invoke(this);
        }

        int Add(StyleFeatureSet set)
        {
            int index = m_Sets.IndexOf(set);
            if (index >= 0) return index;
            Usable(set, false);
            m_Sets.Add(set);
            m_Fader.Resize(m_Sets.Count);
            try { Rebind(); } // a bind that throws keeps the job on its old arrays: the list must match them again
            catch { m_Sets.RemoveAt(m_Sets.Count - 1); m_Fader.Resize(m_Sets.Count); throw; }
            return m_Sets.Count - 1;
        }

        bool Usable(StyleFeatureSet set, bool warnOnly)
        {
            if (set.IsValid(out string message)) return true;
            if (!warnOnly) throw new ArgumentException($"Style feature set '{set.name}' is invalid: {message}.", nameof(set));
            Debug.LogWarning($"StylePlayer skips '{set.name}': {message}.", this);
            return false;
        }

        // Copies the neutral binding asset into the cached one (no CoTW: the alignments were computed in the editor). False
        // when there is nothing to apply: no asset, an invalid one, or one measured from another clip (warned once).
        bool ApplyNeutralBinding()
        {
            StyleNeutralBinding asset = m_NeutralBinding;
            if (asset == null || m_NeutralClip == null) return false;
            string problem = null;
            if (!asset.IsValid(out string message)) problem = $"StylePlayer ignores neutral binding '{asset.name}': {message}.";
            else if (!asset.IsFor(m_NeutralClip))
                problem = $"StylePlayer ignores neutral binding '{asset.name}': it was measured from clip '{asset.ClipName}' ({asset.ClipLength:0.###} s), " +
                          $"not '{m_NeutralClip.name}' ({m_NeutralClip.length:0.###} s); measure this clip.";
            if (problem != null)
            {
                if (!m_WarnedAboutNeutralBinding) Debug.LogWarning(problem, this);
                m_WarnedAboutNeutralBinding = true;
                return false;
            }
            if (asset.HasPhase) m_Binding.SetPhase(asset.GetPhaseCycles());
            if (asset.HasContacts) m_Binding.SetContacts(asset.GetContacts());
            m_Binding.Travel = asset.Travel;
            for (int i = 0; i < asset.AlignmentCount; i++)
            {
                StyleFeatureSet set = asset.GetAlignedSet(i);
                if (asset.TryGetAlignment(set, out double[] frames)) m_Binding.SetAlignment(set, frames);
            }
            if (asset.NeedsRemeasure && !m_WarnedAboutNeutralBinding)
            {
                Debug.LogWarning($"StylePlayer: the neutral binding '{asset.name}' was measured by an older version; it plays as before, measure the clip again for the exact alignment.", this);
                m_WarnedAboutNeutralBinding = true;
            }
            return true;
        }

        // Rebuilds the job's data in place (a change of sets, legs or binding): the graph and the Animator are
        // left alone; the new arrays reach the job through SetJobData before the next evaluation.
        void Rebind()
        {
            if (!m_Graph.IsValid() || m_Binder == null) return;
            Bind();
            m_ScriptPlayable.SetJobData(m_Binder.Job);
            Step(0f);
        }

        void Bind()
        {
            bool looped = m_NeutralClip.isLooping;
            m_Binder.Build(m_Animator, m_Sets, m_Binding, looped, m_LeftLeg, m_RightLeg, m_NeutralClip.name);
            BuildModel();
            if (m_Sets.Count > 0 && m_Binder.Channels == 0)
                Debug.LogWarning(m_Animator.isHuman
                    ? "StylePlayer: none of the sets' DOFs is a humanoid muscle; were they extracted from a generic rig?"
                    : "StylePlayer: none of the sets' DOFs names a bone under this Animator (generic rigs bind 'bone.rx' names); is the avatar humanoid?", this);
            else if (m_Binder.UnboundDofs > 0)
                Debug.LogWarning($"StylePlayer: {m_Binder.UnboundDofs} DOF(s) of the sets drive nothing on this rig and are ignored.", this);
            // The direction carries over a rebind (the character keeps walking the way it was); a new graph starts at the binding's.
            m_Direction = new DirectionFollower(m_Binder.SetTravel, m_Direction?.Direction ?? m_Binding.Travel);
            foreach (string note in m_Binder.DirectionNotes) Debug.LogWarning($"StylePlayer: {note}.", this);
            if (m_Binder.LegNote != null && !m_WarnedAboutLegs) Debug.LogWarning($"StylePlayer: {m_Binder.LegNote}.", this);
            m_WarnedAboutLegs |= m_Binder.LegNote != null; // once per player: an optimized rig stays so
        }

        // Speed mismatch between root motion and legs is the commonest cause of foot sliding: warn once.
        void WarnIfMovedWithoutRootMotion(float deltaSeconds)
        {
            Vector3 position = transform.position;
            if (!m_WarnedAboutMovement && !m_Animator.applyRootMotion && deltaSeconds > 0 && Math.Abs(m_Rates.SpeedRatio - 1) > 0.01
                && (position - m_LastPosition).sqrMagnitude > 1e-8f)
            {
                m_WarnedAboutMovement = true;
                Debug.LogWarning("StylePlayer: the character moves without root motion while the style changes the walk's speed; " +
                                 "scale the movement by SpeedFactor or enable Apply Root Motion, or the feet will slide.", this);
            }
            m_LastPosition = position;
        }
    }
}
