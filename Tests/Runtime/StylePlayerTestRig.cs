using System;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using UnityEngine;
using Object = UnityEngine.Object;

namespace MotionStyle.Tests
{
    /// <summary>
    /// A small generic biped built in code: pelvis, two legs of hip - knee - ankle - toe with the knees slightly bent,
    /// a neutral clip that stands still for <see cref="ClipSeconds"/> (<see cref="TestClipAssets.Standing"/>, built in
    /// the Editor before the run), and a cyclic "sway" SF set
    /// that rocks the pelvis by <see cref="SwayDegrees"/> about X once a second. Standing still, the neutral's feet
    /// are planted throughout, so any foot motion comes from the style and is what the foot IK must remove.
    /// </summary>
    sealed class StylePlayerTestRig : IDisposable
    {
        public const float ClipSeconds = 10f;
        public const double SwayDegrees = 8;
        public const double FrameRate = 60;

        public readonly GameObject Root;
        public readonly Transform Hips;
        public readonly Transform[] Left = new Transform[4];
        public readonly Transform[] Right = new Transform[4];
        public readonly AnimationClip Clip;
        public readonly StyleFeatureSet Sway;
        public readonly StyleFeatureSet Lean;
        public readonly StylePlayer Player;

        public StylePlayerTestRig(float swayWeight)
        {
            Root = new GameObject("StyleRig");
            Root.SetActive(false); // configure everything before OnEnable builds the graph
            Hips = Bone("Hips", Root.transform, new Vector3(0f, 0.9f, 0f));
            BuildLeg(Left, "Left", -0.1f);
            BuildLeg(Right, "Right", 0.1f);

            Animator animator = Root.AddComponent<Animator>();
            animator.avatar = AvatarBuilder.BuildGenericAvatar(Root, "");
            animator.applyRootMotion = false;
            Clip = TestClipAssets.Load(TestClipAssets.Standing);
            Sway = StyleFeatureSet.Create(CyclicSet("Hips.rx", SwayDegrees, 1.0, 1.25));
            Sway.name = "Sway";
            Lean = StyleFeatureSet.Create(CyclicSet("Hips.rz", 5, 0.0, 0.8));
            Lean.name = "Lean";

            Player = Root.AddComponent<StylePlayer>();
            Player.NeutralClip = Clip;
            Player.SetWeight(Sway, swayWeight, 0f);
            Player.BindNeutralPhase(new double[] { 0, ClipSeconds }); // one gait cycle a second
            Player.BindNeutralContacts(BothFeetDown());
            Player.SetLeg(LegRig.LeftIndex, Left[0], Left[1], Left[2], Left[3]);
            Player.SetLeg(LegRig.RightIndex, Right[0], Right[1], Right[2], Right[3]);
        }

        public void Enable() => Root.SetActive(true);

        static Transform Bone(string name, Transform parent, Vector3 localPosition)
        {
            var t = new GameObject(name).transform;
            t.SetParent(parent, false);
            t.localPosition = localPosition;
            return t;
        }

        void BuildLeg(Transform[] leg, string side, float x)
        {
            leg[0] = Bone(side + "UpLeg", Hips, new Vector3(x, -0.05f, 0f));
            leg[1] = Bone(side + "Leg", leg[0], new Vector3(0f, -0.4f, 0.08f));   // knee forward: a bent leg, clear of the IK's soft limit
            leg[2] = Bone(side + "Foot", leg[1], new Vector3(0f, -0.4f, -0.08f));
            leg[3] = Bone(side + "ToeBase", leg[2], new Vector3(0f, -0.05f, 0.12f));
        }

        static FootContacts BothFeetDown()
        {
            int frames = (int)(ClipSeconds * FrameRate) + 1;
            var down = new bool[frames];
            for (int f = 0; f < frames; f++) down[f] = true;
            return new FootContacts(new FootContactTrack(down), new FootContactTrack((bool[])down.Clone()), FrameRate, 0, 0);
        }

        /// <summary>A one-DOF cyclic set: posture = offset + amplitude sin(2 pi phase), degrees; temporal ratio <paramref name="temporal"/>.</summary>
        public static SecondaryFeatureSet CyclicSet(string dof, double amplitude, double offset, double temporal)
        {
            const int samples = 64, frames = 120;
            var posture = new double[samples][];
            var movement = new double[samples][];
            for (int k = 0; k < samples; k++)
            {
                posture[k] = new[] { offset + amplitude * Math.Sin(2 * Math.PI * k / samples) };
                movement[k] = new[] { 0.0 };
            }
            var flat = new double[frames][];
            for (int f = 0; f < frames; f++) flat[f] = new[] { 0.0 };
            return new SecondaryFeatureSet
            {
                Source = { FrameRate = FrameRate, FrameCount = frames },
                Temporal = { Ratio = temporal, RatioSource = TemporalRatio.Cycle },
                Dofs = new[] { new DofFeature(dof, 1, 4) },
                Timeline = { Movement = flat, Posture = (double[][])flat.Clone(), PostureAverage = new[] { offset } },
                Cycle = new CycleForm { Posture = posture, Movement = movement, StylePeriodSeconds = temporal, NeutralPeriodSeconds = 1, Cycles = 2 },
            };
        }

        public void Dispose()
        {
            Object.Destroy(Root); // Clip is an asset (TestClipAssets): destroying it is not allowed
            Object.Destroy(Sway);
            Object.Destroy(Lean);
        }
    }
}
