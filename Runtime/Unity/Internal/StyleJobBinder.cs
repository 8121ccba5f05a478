using System;
using System.Collections.Generic;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Playback;
using Unity.Collections;
using UnityEngine;
using UnityEngine.Animations;

namespace MotionStyle.Internal
{
    /// <summary>
    /// Creates the style job's data from the sets, the rig and the cached binding, and disposes it: every native
    /// array the job holds is allocated here (persistent) and freed in <see cref="Dispose"/>. Runs on the main thread
    /// at bind time only (enable, or a change of the list of sets), never per frame.
    /// </summary>
    sealed class StyleJobBinder : IDisposable
    {
        NativeArray<StyleSlot> m_Slots;
        NativeArray<ResidualSlot> m_ResidualSlots;
        NativeArray<float> m_ResidualValues;
        NativeArray<int> m_ResidualChannels;
        NativeArray<float> m_Tables, m_Weights, m_SetWeights, m_Offsets, m_Contacts;
        NativeArray<Vector3> m_TravelVelocity;
        NativeArray<MuscleHandle> m_Muscles;
        NativeArray<TransformStreamHandle> m_Bones, m_Legs;
        NativeArray<int> m_BoneChannels;
        NativeArray<Quaternion> m_BoneReferences;
        NativeArray<FootLockState> m_Feet;
        NativeArray<RootSkateState> m_RootSkate; // the root's skate correction, kept with the feet's plants
        string m_FeetClip; // the neutral clip the feet's plants were stepped on
        // One BindStreamTransform per transform per enable: the Animator keeps every stream binding until it is
        // rebound, so binding again on each rebuild would pile them up.
        readonly Dictionary<Transform, TransformStreamHandle> m_StreamHandles = new Dictionary<Transform, TransformStreamHandle>();

        /// <summary>The job data (scalars are updated by the player each frame).</summary>
        public StyleJob Job;
        /// <summary>Cycle ratio (temporal feature) per set, in list order.</summary>
        public double[] Cadence = Array.Empty<double>();
        /// <summary>Walking-speed ratio per set (null: not measured, the ground speed follows the cadence).</summary>
        public double?[] Speed = Array.Empty<double?>();
        /// <summary>
        /// The weight per table slot, shared with the job: each set's full table, then each set's posture-only table
        /// (<see cref="DirectionFollower"/>'s layout, <see cref="DirectionFollower.SlotCount"/> slots).
        /// </summary>
        public NativeArray<float> Weights => m_Weights;
        /// <summary>The current blend weight per set (what the timing reads; split into <see cref="Weights"/>).</summary>
        public NativeArray<float> SetWeights => m_SetWeights;
        /// <summary>The direction each set was extracted travelling, in list order.</summary>
        public TravelDirection[] SetTravel { get; private set; } = Array.Empty<TravelDirection>();
        /// <summary>The root's velocity the job read from the stream last evaluation (element 0), m/s in the avatar's frame.</summary>
        public NativeArray<Vector3> TravelVelocity => m_TravelVelocity;
        /// <summary>The root's skate correction (element 0): the job measures it, the player's root motion takes it.</summary>
        public NativeArray<RootSkateState> RootSkate => m_RootSkate;
        /// <summary>
        /// Whether the binding plays the model's timeline path: one set, not played by gait phase (a non-gait set, or one
        /// extracted by CoTW), its table on the style's own timeline (uniform over its frames, open) as the CLI tabulates it.
        /// </summary>
        public bool Timeline { get; private set; }
        /// <summary>Timeline path: the set's frame count and analysis rate, Hz.</summary>
        public int TimelineFrames { get; private set; }
        /// <summary>Timeline path: the set's analysis rate, Hz.</summary>
        public double TimelineRate { get; private set; }
        /// <summary>DOFs of the sets that drive nothing on this rig.</summary>
        public int UnboundDofs { get; private set; }
        /// <summary>What the direction rule left out of the bound sets (<c>DirectionRule.Note</c>), one line each.</summary>
        public string[] DirectionNotes { get; private set; } = Array.Empty<string>();
        /// <summary>Channels (DOFs driven) of the current binding.</summary>
        public int Channels => Job.Channels;
        /// <summary>Where the foot contacts came from, for the inspector and warnings.</summary>
        public FootContactSource ContactSource { get; private set; } = FootContactSource.None;
        /// <summary>Where the foot plant reads the legs from (Core's FootPlantRig).</summary>
        public LegSource Legs { get; private set; }
        /// <summary>What to say once about the legs (an optimized humanoid planted from its goals), or null.</summary>
        public string LegNote { get; private set; }
        /// <summary>Transforms bound to the Animator's stream since this binder was created (each once).</summary>
        public int StreamBindings => m_StreamHandles.Count;

        /// <summary>
        /// (Re)builds every array for <paramref name="sets"/> on <paramref name="animator"/>. The feet's lock state
        /// survives a rebuild, so switching the list mid-stance does not unplant a foot. Allocate new, swap, dispose
        /// old: if anything throws, the previous arrays (which the playable's job data still holds) are kept, alive.
        /// </summary>
        public void Build(Animator animator, IReadOnlyList<StyleFeatureSet> sets, SerializedBinding binding, bool looped,
            LegBones left, LegBones right, string clipName)
        {
            StyleJob previous = Job;
            (double[] cadence, double?[] speed, int unbound, FootContactSource source) kept = (Cadence, Speed, UnboundDofs, ContactSource);
            (bool timeline, int frames, double rate) keptTimeline = (Timeline, TimelineFrames, TimelineRate);
            TravelDirection[] keptTravel = SetTravel;
            DetachBinding();
            try
            {
                BuildArrays(animator, sets, binding, looped, left, right, clipName);
            }
            catch
            {
                DisposeBinding();
                AttachBinding(previous);
                (Cadence, Speed, UnboundDofs, ContactSource) = kept;
                (Timeline, TimelineFrames, TimelineRate) = keptTimeline;
                SetTravel = keptTravel;
                throw;
            }
            DisposeArraysOf(previous);
        }

        void BuildArrays(Animator animator, IReadOnlyList<StyleFeatureSet> sets, SerializedBinding binding, bool looped,
            LegBones left, LegBones right, string clipName)
        {
            bool humanoid = animator.isHuman;
            RigChannels rig = RigChannels.Build(animator, sets, humanoid);
            UnboundDofs = rig.UnboundDofs;
            int channels = rig.Names.Length;

            // Slots [full_0 .. full_n-1, postureOnly_0 .. postureOnly_n-1]: the job cross-fades them as the body's direction changes.
            int n = sets.Count;
            var tables = new StyleTable[DirectionFollower.SlotCount(n)];
            var notes = new List<string>();
            var residuals = new ResidualTable[tables.Length];
            Cadence = new double[n];
            Speed = new double?[n];
            var setTravel = new TravelDirection[n];
            bool anyCyclic = false;
            Timeline = false;
            var contactOffers = new (string, bool, double)[n];
            for (int i = 0; i < sets.Count; i++)
            {
                SecondaryFeatureSet core = PlayerTables.InRigFrame(sets[i].ToFeatureSet(), humanoid);
                var names = new string[core.DofCount];
                for (int d = 0; d < names.Length; d++) names[d] = core.Dofs[d].Name;
                int[] channelOfDof = DofNames.Map(names, rig.Names);
                // Core's PlayerTables decides the path and tabulates the set (the direction rule included); copied as they are.
                bool timeline = PlayerTables.PlaysTimeline(n, core);
                if (timeline) (Timeline, TimelineFrames, TimelineRate) = (true, core.Source.FrameCount, core.Source.FrameRate);
                PlayerSetTables tabulated = PlayerTables.Of(core, timeline, channelOfDof, channels, looped, binding.AlignmentOf(sets[i]), binding.Travel);
                (tables[i], tables[n + i], residuals[i]) = (tabulated.Full, tabulated.PostureOnly, tabulated.Residual);
                if (tabulated.DirectionNote != null && !notes.Contains(tabulated.DirectionNote)) notes.Add(tabulated.DirectionNote);
                setTravel[i] = core.Source.Travel;
                Cadence[i] = core.Temporal.Ratio;
                Speed[i] = core.Temporal.SpeedRatio;
                anyCyclic |= tabulated.PlaysByPhase;
                contactOffers[i] = (sets[i].NeutralName, sets[i].HasNeutralContacts, sets[i].FrameRate);
            }

            DirectionNotes = notes.ToArray();
            SetTravel = setTravel;
            // Core's StyleMixer lays the tables and residuals out: the managed twin of these native arrays.
            StyleMixer mixer = n > 0 ? new StyleMixer(tables, residuals) : null;
            StyleSlot[] slots = mixer?.Slots ?? Array.Empty<StyleSlot>();
            float[] flat = mixer?.Tables ?? Array.Empty<float>();

            // Every array exists (at least one element) even when unused: Unity refuses to run a job holding an
            // unconstructed container. Counts passed alongside say how much of each is real.
            m_Slots = Persistent(slots);
            m_Tables = Persistent(flat);
            m_ResidualSlots = Persistent(mixer?.ResidualSlots ?? Array.Empty<ResidualSlot>());
            m_ResidualValues = Persistent(mixer?.ResidualValues ?? Array.Empty<float>());
            m_ResidualChannels = Persistent(mixer?.ResidualChannels ?? Array.Empty<int>());
            m_Weights = Persistent(new float[tables.Length]);
            m_SetWeights = Persistent(new float[n]);
            m_TravelVelocity = Persistent(new Vector3[1]);
            m_Offsets = Persistent(new float[channels]);
            m_Muscles = Persistent(rig.Muscles);
            var boneHandles = new TransformStreamHandle[rig.Bones.Length];
            for (int b = 0; b < boneHandles.Length; b++) boneHandles[b] = BindOnce(animator, rig.Bones[b]);
            m_Bones = Persistent(boneHandles);
            m_BoneChannels = Persistent(rig.BoneChannels);
            m_BoneReferences = Persistent(rig.BoneReferences);
            if (!m_RootSkate.IsCreated) m_RootSkate = Persistent(new RootSkateState[1]);
            if (!m_Feet.IsCreated) m_Feet = Persistent(new FootLockState[2]);
            else if (clipName != m_FeetClip)
            {
                m_RootSkate[0] = default; // RootSkateCorrection.Reset
                // Another neutral clip: its feet stand elsewhere, so the plants (locks, residuals, floors) start afresh.
                // A change of sets on the same clip keeps them, so a planted foot does not pop.
                for (int foot = 0; foot < m_Feet.Length; foot++)
                {
                    FootLockState state = m_Feet[foot];
                    FootLock.Reset(ref state);
                    m_Feet[foot] = state;
                }
            }
            m_FeetClip = clipName;

            // Core's FootContactChoice decides where the contacts come from and builds their table; copied as it is.
            int reference = FootContactChoice.ReferenceSet(contactOffers, clipName);
            ContactSource = FootContactChoice.Choose(binding.Contacts(), reference >= 0 ? sets[reference].GetNeutralContacts() : null,
                anyCyclic, looped, out float[] contactTable, out StyleSlot contactSlot);
            m_Contacts = Persistent(contactTable ?? new float[ContactTable.Channels]);
            bool hasContacts = ContactSource != FootContactSource.None;
            bool legs = humanoid ? BuildHumanLegs(animator) : BuildLegs(animator, left, right);
            if (!m_Legs.IsCreated) m_Legs = Persistent(new TransformStreamHandle[2 * StyleJob.JointsPerLeg]);
            Legs = FootPlantRig.Choose(humanoid, legs, hasContacts, out string legNote);
            LegNote = legNote;
            Job = new StyleJob
            {
                Slots = m_Slots,
                Tables = m_Tables,
                Weights = m_Weights,
                SetWeights = m_SetWeights,
                TravelVelocity = m_TravelVelocity,
                Offsets = m_Offsets,
                Channels = channels,
                ResidualSlots = m_ResidualSlots,
                ResidualValues = m_ResidualValues,
                ResidualChannels = m_ResidualChannels,
                Humanoid = humanoid,
                Muscles = m_Muscles,
                Bones = m_Bones,
                BoneCount = rig.Bones.Length,
                BoneChannels = m_BoneChannels,
                BoneReferences = m_BoneReferences,
                FootIk = Legs != LegSource.None,
                HumanLegsFromGoals = Legs == LegSource.HumanGoals,
                ContactSlot = contactSlot,
                Contacts = m_Contacts,
                Feet = m_Feet,
                RootSkate = m_RootSkate,
                Legs = m_Legs,
                PlantSettings = FootPlantSettings.Default,
                HeightChannel = rig.HeightChannel,
                HeightBone = rig.HeightBone != null ? BindOnce(animator, rig.HeightBone) : default, // once per enable, as every bone
                RootMotionScale = 1f,
            };
        }

        bool BuildLegs(Animator animator, LegBones left, LegBones right)
        {
            if (left == null || right == null || !left.IsComplete || !right.IsComplete) return false;
            var handles = new TransformStreamHandle[2 * StyleJob.JointsPerLeg];
            LegBones[] legs = { left, right };
            for (int leg = 0; leg < 2; leg++)
            {
                int at = leg * StyleJob.JointsPerLeg;
                handles[at] = BindOnce(animator, legs[leg].Upper);
                handles[at + 1] = BindOnce(animator, legs[leg].Lower);
                handles[at + 2] = BindOnce(animator, legs[leg].Foot);
                handles[at + 3] = BindOnce(animator, legs[leg].Toes);
            }
            m_Legs = Persistent(handles);
            return true;
        }

        // The humanoid's leg bones, for the neutral toe and leg length the foot plant reads (StyleJob's HumanFoot); a
        // missing toe bone (optional in an avatar) falls back to the foot, which then pins only the ankle.
        bool BuildHumanLegs(Animator animator)
        {
            HumanBodyBones[] bones =
            {
                HumanBodyBones.LeftUpperLeg, HumanBodyBones.LeftLowerLeg, HumanBodyBones.LeftFoot, HumanBodyBones.LeftToes,
                HumanBodyBones.RightUpperLeg, HumanBodyBones.RightLowerLeg, HumanBodyBones.RightFoot, HumanBodyBones.RightToes,
            };
            var handles = new TransformStreamHandle[bones.Length];
            for (int i = 0; i < bones.Length; i++)
            {
                Transform bone = animator.GetBoneTransform(bones[i]);
                if (bone == null && i % StyleJob.JointsPerLeg == 3) bone = animator.GetBoneTransform(bones[i - 1]);
                if (bone == null) return false;
                handles[i] = BindOnce(animator, bone);
            }
            m_Legs = Persistent(handles);
            return true;
        }

        TransformStreamHandle BindOnce(Animator animator, Transform transform)
        {
            if (!m_StreamHandles.TryGetValue(transform, out TransformStreamHandle handle))
                m_StreamHandles.Add(transform, handle = animator.BindStreamTransform(transform));
            return handle;
        }

        static NativeArray<T> Persistent<T>(T[] items) where T : struct
        {
            var array = new NativeArray<T>(Math.Max(1, items.Length), Allocator.Persistent);
            for (int i = 0; i < items.Length; i++) array[i] = items[i];
            return array;
        }

        /// <summary>Frees every native array, the feet's state included. Safe to call twice.</summary>
        public void Dispose()
        {
            DisposeBinding();
            if (m_Feet.IsCreated) m_Feet.Dispose();
            if (m_RootSkate.IsCreated) m_RootSkate.Dispose();
            m_StreamHandles.Clear();
            Job = default;
        }

        // The swap of Build: the current arrays live on in `previous` (the job data) while new ones are made. The
        // feet's state is not swapped: it carries over.
        void DetachBinding() => AttachBinding(new StyleJob { Feet = m_Feet, RootSkate = m_RootSkate });

        void AttachBinding(StyleJob job)
        {
            m_Slots = job.Slots; m_Tables = job.Tables;
            m_ResidualSlots = job.ResidualSlots; m_ResidualValues = job.ResidualValues; m_ResidualChannels = job.ResidualChannels; m_Weights = job.Weights; m_SetWeights = job.SetWeights; m_TravelVelocity = job.TravelVelocity; m_Offsets = job.Offsets; m_Contacts = job.Contacts;
            m_Muscles = job.Muscles; m_Bones = job.Bones; m_Legs = job.Legs; m_BoneChannels = job.BoneChannels; m_BoneReferences = job.BoneReferences;
            Job = job;
        }

        static void DisposeArraysOf(StyleJob job)
        {
            if (job.Slots.IsCreated) job.Slots.Dispose();
            if (job.ResidualSlots.IsCreated) job.ResidualSlots.Dispose();
            if (job.ResidualValues.IsCreated) job.ResidualValues.Dispose();
            if (job.ResidualChannels.IsCreated) job.ResidualChannels.Dispose();
            if (job.Tables.IsCreated) job.Tables.Dispose();
            if (job.Weights.IsCreated) job.Weights.Dispose();
            if (job.SetWeights.IsCreated) job.SetWeights.Dispose();
            if (job.TravelVelocity.IsCreated) job.TravelVelocity.Dispose();
            if (job.Offsets.IsCreated) job.Offsets.Dispose();
            if (job.Contacts.IsCreated) job.Contacts.Dispose();
            if (job.Muscles.IsCreated) job.Muscles.Dispose();
            if (job.Bones.IsCreated) job.Bones.Dispose();
            if (job.Legs.IsCreated) job.Legs.Dispose();
            if (job.BoneChannels.IsCreated) job.BoneChannels.Dispose();
            if (job.BoneReferences.IsCreated) job.BoneReferences.Dispose();
        }

        void DisposeBinding()
        {
            if (m_Slots.IsCreated) m_Slots.Dispose();
            if (m_ResidualSlots.IsCreated) m_ResidualSlots.Dispose();
            if (m_ResidualValues.IsCreated) m_ResidualValues.Dispose();
            if (m_ResidualChannels.IsCreated) m_ResidualChannels.Dispose();
            if (m_Tables.IsCreated) m_Tables.Dispose();
            if (m_Weights.IsCreated) m_Weights.Dispose();
            if (m_SetWeights.IsCreated) m_SetWeights.Dispose();
            if (m_TravelVelocity.IsCreated) m_TravelVelocity.Dispose();
            if (m_Offsets.IsCreated) m_Offsets.Dispose();
            if (m_Contacts.IsCreated) m_Contacts.Dispose();
            if (m_Muscles.IsCreated) m_Muscles.Dispose();
            if (m_Bones.IsCreated) m_Bones.Dispose();
            if (m_Legs.IsCreated) m_Legs.Dispose();
            if (m_BoneChannels.IsCreated) m_BoneChannels.Dispose();
            if (m_BoneReferences.IsCreated) m_BoneReferences.Dispose();
        }
    }
}
