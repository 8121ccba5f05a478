using System;
using System.Runtime.CompilerServices;
using BenchmarkDotNet.Attributes;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Playback;

namespace MotionStyle.Benchmarks
{
    /// <summary>
    /// The per-frame work of one styled character, as the Unity style job and StylePlayer do it: advance a cross-fade
    /// between two SF sets, blend their cadence and speed, advance the application model's clock and sample its phase,
    /// sample and blend the two sets' tabulated cycle forms (60 DOFs, 64 phase samples each; each set also has its
    /// posture-only table, weight 0 while the body walks forward), apply the offsets, and plant both feet. How the offsets
    /// and the feet are applied depends on the rig, as in the job:
    /// <list type="bullet">
    /// <item><see cref="HumanoidFrame"/>: a humanoid (StyleJob.ProcessHuman): 60 muscles, each foot locked on its styled
    /// foot goal, the goals handed to Unity's own IK (native, not measured here).</item>
    /// <item><see cref="CharacterFrameGenericRig"/>: a generic rig (ProcessGeneric): 20 bones' log-map rotations, the
    /// lock, and Core's analytic two-bone IK per planted leg.</item>
    /// <item><see cref="CharacterFrame"/>: the 60-DOF pose add with Core's two-leg IK, the frame the Mono budget was first
    /// stated for (issue 22); no rig runs exactly this (a humanoid's IK is Unity's, a generic rig adds rotations).</item>
    /// </list>
    /// Budget on Mono (Unity's runtime): a character frame under 1 microsecond, a generic rig's under 3, no allocation;
    /// CoreCLR no slower. <c>Packages/scripts/playback-bench.sh</c> runs them on both runtimes; the README gives both.
    /// </summary>
    [MemoryDiagnoser]
    public class PlaybackFrameBenchmarks
    {
        const int Dofs = 60, Samples = 64, Bones = Dofs / 3;
        const double Dt = 1.0 / 60;

        StyleMixer _mixer = null!;
        WeightFader _fader = null!;
        DirectionFollower _direction = null!;
        StyleApplication _model = null!;
        StyleClock _clock;
        float[] _weights = null!, _slots = null!, _blendWeights = null!, _offsets = null!, _contacts = null!;
        double[] _pose = null!, _styled = null!;
        Quat[] _reference = null!, _local = null!, _styledLocal = null!;
        StyleSlot _contactSlot;
        LegPose[] _legs = null!;
        Vec3[] _neutralAnkle = null!;
        FootLockState[] _feet = null!;
        RootSkateState _rootSkate;
        FootPlantSettings _settings;
        double _playTime;
        // The humanoid frame's own state: muscles in and out, foot goals, lock states.
        float[] _muscles = null!, _muscleOut = null!, _humanGoal = null!;
        HumanStreamLeg[] _humanLegs = null!;
        Quat[] _humanGoalRotation = null!;
        FootLockState[] _humanFeet = null!;
        RootSkateState _humanRootSkate;

        [GlobalSetup]
        public void Setup()
        {
            var random = new Random(20240605);
            // Slots as the player lays them out: both sets' full tables, then their posture-only ones.
            _mixer = new StyleMixer(new[] { RandomTable(random), RandomTable(random), RandomTable(random), RandomTable(random) });
            _direction = new DirectionFollower(new[] { TravelDirection.Forward, TravelDirection.Forward }, TravelDirection.Forward);
            _slots = new float[DirectionFollower.SlotCount(2)];
            _fader = new WeightFader(2);
            _fader.SetTarget(0, 1);
            _fader.Begin(0);
            _fader.SetTarget(0, 0);
            _fader.SetTarget(1, 1);
            _fader.Begin(1e9); // always mid-fade: the costly case
            // A 2 s walk loop of about 2 cycles, phase sampled at 5 evenly spaced times; two sets with cycle and speed ratios.
            _model = StyleApplication.ForGait(new[] { 1.2, 0.85 }, new double?[] { 0.7, 1.1 },
                GaitLoop.Loop(new[] { 0.0, 0.48, 1.02, 1.5, 1.97 }), frameRate: 4 / 2.0);
            _weights = new[] { 0.6f, 0.4f }; // both sets live: a weight of 0 would skip its table
            _blendWeights = new[] { 0.6f, 0.4f, 0f, 0f };
            _offsets = new float[Dofs];
            _pose = new double[Dofs];
            _styled = new double[Dofs];
            for (int d = 0; d < Dofs; d++) _pose[d] = random.NextDouble() * 40 - 20;
            _reference = new Quat[Bones];
            _local = new Quat[Bones];
            _styledLocal = new Quat[Bones];
            for (int b = 0; b < Bones; b++)
            {
                _reference[b] = Quat.FromAxisAngle(new Vec3(random.NextDouble(), 1, random.NextDouble()).Normalized(), random.NextDouble());
                _local[b] = Quat.FromAxisAngle(new Vec3(1, random.NextDouble(), random.NextDouble()).Normalized(), random.NextDouble());
            }
            _contacts = ContactTable.FromGaitPhase(64, ContactTable.DefaultStanceFraction, ContactTable.DefaultBlendCycles, out _contactSlot);
            _legs = new[] { Leg(-10), Leg(10) };
            _neutralAnkle = new[] { _legs[0].AnklePosition, _legs[1].AnklePosition };
            _feet = new FootLockState[2];
            _settings = FootPlantSettings.Default;
            _muscles = new float[Dofs];
            for (int d = 0; d < Dofs; d++) _muscles[d] = (float)(random.NextDouble() * 2 - 1);
            _muscleOut = new float[Dofs];
            _humanGoal = new float[14];
            // The goal sits at the ankle bone (its bottom-of-foot offset is Unity's business); the right foot toes out a little.
            _humanLegs = new HumanStreamLeg[2];
            for (int leg = 0; leg < 2; leg++)
                _humanLegs[leg] = new HumanStreamLeg { Goal = _legs[leg].AnklePosition, Hip = _legs[leg].HipPosition, Knee = _legs[leg].KneePosition, Ankle = _legs[leg].AnklePosition, Toe = _legs[leg].ToePosition };
            _humanGoalRotation = new[] { Quat.FromAxisAngle(Vec3.Up, -0.05), Quat.FromAxisAngle(Vec3.Up, 0.1) };
            _humanFeet = new FootLockState[2];
        }

        static StyleTable RandomTable(Random random)
        {
            var posture = new double[Samples][];
            var movement = new double[Samples][];
            for (int k = 0; k < Samples; k++)
            {
                posture[k] = new double[Dofs];
                movement[k] = new double[Dofs];
                for (int d = 0; d < Dofs; d++)
                {
                    posture[k][d] = 5 * Math.Sin(2 * Math.PI * k / Samples + d);
                    movement[k][d] = random.NextDouble() - 0.5;
                }
            }
            var map = new int[Dofs];
            for (int d = 0; d < Dofs; d++) map[d] = d;
            return StyleTable.FromPhaseMajor(posture, movement, map, Dofs);
        }

        // A bent leg, cm: hip 90 cm up, knee forward, ankle 10 cm up, toe ahead.
        static LegPose Leg(double x) => new LegPose
        {
            HipPosition = new Vec3(x, 90, 0),
            KneePosition = new Vec3(x, 50, 8),
            AnklePosition = new Vec3(x, 10, 0),
            ToePosition = new Vec3(x, 2, 15),
            HipRotation = Quat.FromAxisAngle(Vec3.UnitX, 0.2),
            KneeRotation = Quat.FromAxisAngle(Vec3.UnitX, -0.2),
            AnkleRotation = Quat.Identity,
        };

        /// <summary>Main-thread part (fade, speed, phase) plus the job's blend, pose add and two-leg foot correction.</summary>
        [Benchmark]
        public double CharacterFrame()
        {
            double phase = MainThread(out double clipTime);
            _mixer.Evaluate(phase, clipTime, _slots, 1f, _offsets);
            for (int d = 0; d < Dofs; d++) _styled[d] = _pose[d] + _offsets[d];
            return _styled[7] + PlantFeet(phase);
        }

        /// <summary>As <see cref="CharacterFrame"/>, applying the offsets as a generic rig does: 20 bones' log-map rotations.</summary>
        [Benchmark]
        public double CharacterFrameGenericRig()
        {
            double phase = MainThread(out double clipTime);
            _mixer.Evaluate(phase, clipTime, _slots, 1f, _offsets);
            for (int b = 0; b < Bones; b++)
                _styledLocal[b] = RotationOffset.Apply(_reference[b], _local[b], new Vec3(_offsets[3 * b], _offsets[3 * b + 1], _offsets[3 * b + 2]));
            return _styledLocal[3].W + PlantFeet(phase);
        }

        /// <summary>
        /// A humanoid's frame as StylePlayer and the style job run it (StyleJob.ProcessHuman): the main thread's step,
        /// the blend, each foot read before the muscles change (Core's HumanoidFoot.Neutral, as the job's HumanFoot
        /// calls it), the offsets added to 60 muscles, and per foot the lock on the styled foot goal
        /// (HumanoidFoot.Plant, as the job's PlantHumanFoot calls it), then the root's skate. A humanoid's legs are
        /// solved by Unity's own IK (AnimationHumanStream.SolveIK), native code this harness cannot run: the frame stops
        /// where the goals are set. Unity's stream accessors are native calls and not in it either; their values enter
        /// as Unity's floats widened to doubles (UnityConversions.ToCore) and leave narrowed back (ToUnity).
        /// </summary>
        [Benchmark]
        public double HumanoidFrame()
        {
            double phase = MainThread(out double clipTime);
            _mixer.Evaluate(phase, clipTime, _slots, 1f, _offsets);
            HumanoidFoot left = NeutralFoot(0), right = NeutralFoot(1);
            for (int c = 0; c < Dofs; c++)
            {
                float offset = _offsets[c];
                if (offset == 0f) continue; // the job also skips the height channel, which this table has not
                _muscleOut[c] = _muscles[c] + offset; // human.SetMuscle(muscle, human.GetMuscle(muscle) + offset)
            }
            // The style moves the foot goal a little around the neutral's: what the lock takes out.
            double drift = 1.5 * Math.Sin(2 * Math.PI * phase);
            double sum = _muscleOut[7] + PlantHumanFoot(0, left, phase, drift) + PlantHumanFoot(1, right, phase, drift);
            RootSkateCorrection.Measure(ref _humanRootSkate, _humanFeet[0], _humanFeet[1], 1);
            return sum + RootSkateCorrection.Take(ref _humanRootSkate, Dt).Z;
        }

        // HumanFoot.Neutral: the foot goal's place, the toe and the leg's bones, as Unity's floats.
        HumanoidFoot NeutralFoot(int leg)
        {
            ref HumanStreamLeg bones = ref _humanLegs[leg]; // read in place, as the job reads its handles
            return HumanoidFoot.Neutral(Widen(bones.Goal), _humanGoalRotation[leg], Widen(bones.Toe), Widen(bones.Hip), Widen(bones.Knee), Widen(bones.Ankle));
        }

        // StyleJob.PlantHumanFoot: the styled goal (the neutral's moved by the style), the plant, and the goal written back.
        double PlantHumanFoot(int leg, in HumanoidFoot neutral, double phase, double drift)
        {
            ref HumanStreamLeg bones = ref _humanLegs[leg];
            Vec3 styled = Widen(new Vec3(bones.Goal.X + drift, bones.Goal.Y + 0.5, bones.Goal.Z));
            double contact = TableSampling.Sample(_contactSlot, new ArrayBuffer<float>(_contacts), ContactTable.Channels, leg, phase);
            FootPlantGoal plant = HumanoidFoot.Plant(ref _humanFeet[leg], _humanFeet[1 - leg], contact, neutral, styled, _humanGoalRotation[leg],
                Dt, 1, out Quat goalRotation);
            float weight = (float)plant.ContactWeight;
            _humanGoal[7 * leg] = (float)plant.AnkleTarget.X;
            _humanGoal[7 * leg + 1] = (float)plant.AnkleTarget.Y;
            _humanGoal[7 * leg + 2] = (float)plant.AnkleTarget.Z;
            _humanGoal[7 * leg + 3] = (float)goalRotation.X;
            _humanGoal[7 * leg + 4] = (float)goalRotation.Y;
            _humanGoal[7 * leg + 5] = (float)goalRotation.Z;
            _humanGoal[7 * leg + 6] = (float)goalRotation.W;
            return weight + _humanGoal[7 * leg + 6];
        }

        // A stream value as the job reads it: Unity's float, widened to Core's double (UnityConversions.ToCore, inlined as there).
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static Vec3 Widen(Vec3 v) => new Vec3((float)v.X, (float)v.Y, (float)v.Z);

        // What the humanoid job reads of one leg: the foot goal's position and the hip, knee, ankle and toe bones.
        struct HumanStreamLeg
        {
            public Vec3 Goal, Hip, Knee, Ankle, Toe;
        }

        /// <summary>Only the sample-and-blend of two sets into 60 offsets.</summary>
        [Benchmark]
        public float BlendTwoSets()
        {
            _playTime += Dt;
            _mixer.Evaluate(_playTime * 0.93, 0, _blendWeights, 1f, _offsets);
            return _offsets[11];
        }

        /// <summary>Only the two-leg foot correction (contact lookup, lock, IK).</summary>
        [Benchmark]
        public double FootCorrectionTwoLegs()
        {
            _playTime += Dt;
            return PlantFeet(_playTime * 0.93);
        }

        // StylePlayer's update: the fade, the rates, the clock, the model's sample and the direction (StylePlayback.Step),
        // walking forward at 120 cm/s with some sway.
        double MainThread(out double clipTime)
        {
            StylePlayback.Step(_model, _fader, _direction, 120, 3, ref _clock, Dt, 1.0, new ArrayBuffer<float>(_weights), new ArrayBuffer<float>(_slots),
                out StyleRates rates, out StyleFrame frame);
            clipTime = frame.Pose.FrameA / (_model.TargetFrames - 1);
            return frame.Pose.PhaseCycles + 1e-9 * rates.RootMotionScale;
        }

        double PlantFeet(double phase)
        {
            double sum = 0;
            var buffer = new ArrayBuffer<float>(_contacts);
            // The style moves the ankle a little around the neutral's: what the lock and the IK take out.
            var drift = new Vec3(1.5 * Math.Sin(2 * Math.PI * phase), 0.5, 0);
            for (int leg = 0; leg < 2; leg++)
            {
                LegPose pose = _legs[leg];
                pose.AnklePosition += drift;
                pose.ToePosition += drift;
                double contact = TableSampling.Sample(_contactSlot, buffer, ContactTable.Channels, leg, phase);
                // StyleJob.PlantGenericLeg: the leg's length from its bones (HumanFoot.LengthOf), the lock, and the solve
                // only for a planted or releasing foot.
                double upper = Vec3.Distance(pose.HipPosition, pose.KneePosition), lower = Vec3.Distance(pose.KneePosition, pose.AnklePosition);
                FootPlantGoal goal = FootLock.Step(ref _feet[leg], _feet[1 - leg], contact, _neutralAnkle[leg], _legs[leg].ToePosition, pose.AnklePosition, pose.ToePosition, upper + lower, Dt, 1, out double yaw);
                if (!(goal.ContactWeight > 0))
                {
                    sum += pose.KneePosition.Z;
                    continue;
                }
                if (yaw != 0) pose.AnkleRotation = Quat.TurnedAboutVertical(yaw, pose.AnkleRotation); // as the job (HumanFoot.Turned)
                FootPlantSolver.Solve(pose, goal, _settings, upper, lower, out LegCorrection corrected); // the job hands the lengths it measured
                sum += corrected.KneePosition.Z;
            }
            // The root's skate correction: the job measures it after the plant, the root motion (OnAnimatorMove) takes it.
            RootSkateCorrection.Measure(ref _rootSkate, _feet[0], _feet[1], 1);
            sum += RootSkateCorrection.Take(ref _rootSkate, Dt).Z;
            return sum;
        }
    }
}
