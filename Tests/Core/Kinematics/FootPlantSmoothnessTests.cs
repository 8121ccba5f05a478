using System;
using System.Collections.Generic;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Kinematics
{
    public class FootPlantSmoothnessTests
    {
        const double RadToDeg = 180 / Math.PI;
        // Allowance over the input's own largest frame-to-frame change. Measured with the one plant (FootLock stepped over
        // the clip, releases inertialised): knee steps within 0.01 degree of the input's, thigh steps up to +0.51
        // (feminine_001: a released foot's offset still decaying in early swing); before (offset held, weight faded) within 0.1.
        const double PopAllowanceDegrees = 0.6;
        // How far IK may bend a real walk's knee away from its animation to hold the feet. Measured up to 3.0 deg; since a
        // lock begins where the contact weight crossed FootLock.LockWeight between the frames (the foot held back by the part
        // of its landing step after that instant, so a styled foot still sliding when the contact begins does not step into
        // the lock: issue 21), up to 6.1 (feminine_001, active_001; the others 1.6-4.0), with no knee step added.
        const double MaxKneeEditDegrees = 7;

        static IEnumerable<string> Clips() => KinematicsTestData.ShippedClips;

        [TestCaseSource(nameof(Clips))]
        public void Apply_RealWalk_AddsNoPops_AndEditsKneesLittle(string file)
        {
            MotionClip clip = KinematicsTestData.Clip(file);
            LegRig legs = LegDetection.Detect(clip.Skeleton);
            MotionClip corrected = FootPlantCorrection.Apply(clip, legs, FootContactDetector.Detect(clip, legs));
            LegMotion before = LegMotion.Of(clip, legs), after = LegMotion.Of(corrected, legs);
            double edit = LegMotion.MaxKneeDifference(clip, corrected, legs);
            TestContext.WriteLine($"{file}: largest knee step {before.MaxKneeStep:F2} -> {after.MaxKneeStep:F2} deg/frame, " +
                $"thigh step {before.MaxHipStep:F2} -> {after.MaxHipStep:F2} deg/frame; knee edited by up to {edit:F2} deg");
            Assert.That(after.MaxKneeStep, Is.LessThanOrEqualTo(before.MaxKneeStep + PopAllowanceDegrees));
            Assert.That(after.MaxHipStep, Is.LessThanOrEqualTo(before.MaxHipStep + PopAllowanceDegrees));
            Assert.That(edit, Is.LessThan(MaxKneeEditDegrees));
        }

        /// <summary>Largest frame-to-frame changes of the knee's interior angle and the thigh's world rotation.</summary>
        sealed class LegMotion
        {
            public double MaxKneeStep, MaxHipStep;

            public static LegMotion Of(MotionClip clip, LegRig legs)
            {
                var result = new LegMotion();
                var p = new Vec3[clip.Skeleton.JointCount];
                var q = new Quat[clip.Skeleton.JointCount];
                var previousKnee = new double[2];
                var previousHip = new Quat[2];
                for (int f = 0; f < clip.FrameCount; f++)
                {
                    ForwardKinematics.World(clip.Skeleton, clip.Frame(f), p, q);
                    for (int leg = 0; leg < 2; leg++)
                    {
                        double knee = KneeAngle(p, legs[leg]);
                        if (f > 0)
                        {
                            result.MaxKneeStep = Math.Max(result.MaxKneeStep, Math.Abs(knee - previousKnee[leg]));
                            result.MaxHipStep = Math.Max(result.MaxHipStep, Quat.AngleBetween(previousHip[leg], q[legs[leg].Hip]) * RadToDeg);
                        }
                        previousKnee[leg] = knee;
                        previousHip[leg] = q[legs[leg].Hip];
                    }
                }
                return result;
            }

            public static double MaxKneeDifference(MotionClip a, MotionClip b, LegRig legs)
            {
                var pa = new Vec3[a.Skeleton.JointCount]; var qa = new Quat[a.Skeleton.JointCount];
                var pb = new Vec3[b.Skeleton.JointCount]; var qb = new Quat[b.Skeleton.JointCount];
                double worst = 0;
                for (int f = 0; f < a.FrameCount; f++)
                {
                    ForwardKinematics.World(a.Skeleton, a.Frame(f), pa, qa);
                    ForwardKinematics.World(b.Skeleton, b.Frame(f), pb, qb);
                    for (int leg = 0; leg < 2; leg++) worst = Math.Max(worst, Math.Abs(KneeAngle(pa, legs[leg]) - KneeAngle(pb, legs[leg])));
                }
                return worst;
            }

            static double KneeAngle(Vec3[] p, LegJoints leg)
            {
                double cos = Vec3.Dot((p[leg.Hip] - p[leg.Knee]).Normalized(), (p[leg.Ankle] - p[leg.Knee]).Normalized());
                return Math.Acos(Math.Max(-1, Math.Min(1, cos))) * RadToDeg;
            }
        }
    }
}
