using System;
using MotionStyle.Authoring.Numerics;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Playback;
using MotionStyle.Core.Signal;

namespace MotionStyle.Authoring.Translation
{
    /// <summary>
    /// A target's root track split once into its path and its per-step part, so a result whose pose and path play at
    /// different rates can sample both: the walking direction and path (the track averaged over one gait cycle)
    /// follow the path clock, while the per-step sway and pelvis yaw (the rest) follow the pose frames, so they stay in
    /// step with the legs. Sampling one instant is allocation-free.
    /// </summary>
    /// <remarks>Measured on dataset-2 masculine (speed x1.29 at the neutral's cadence): sampling the raw heading on the
    /// path's timing put the +-6 degree pelvis yaw out of step with the legs and doubled the body-frame error (7.7 to
    /// 14.5 cm); splitting it this way removes that. With pose and path on the same frames (blend 0) the sample is the
    /// track itself, linearly interpolated.</remarks>
    public sealed class RootPath
    {
        readonly double[][] _smooth = new double[3][], _rest = new double[3][];

        /// <summary>Splits <paramref name="track"/> with a centred moving average over <paramref name="cycleFrames"/> frames (one gait cycle; 1 keeps the path whole).</summary>
        public RootPath(RootTrack track, double cycleFrames)
        {
            if (track == null) throw new ArgumentNullException(nameof(track));
            int window = Math.Max(1, (int)Math.Round(double.IsNaN(cycleFrames) ? 1 : cycleFrames));
            double[][] channels = { track.X, track.Z, track.HeadingDegrees };
            for (int c = 0; c < 3; c++)
            {
                _smooth[c] = MovingAverage.Shrinking(channels[c], window);
                _rest[c] = new double[channels[c].Length];
                for (int i = 0; i < _rest[c].Length; i++) _rest[c][i] = channels[c][i] - _smooth[c][i];
            }
        }

        /// <summary>Frames of the track.</summary>
        public int FrameCount => _smooth[0].Length;

        /// <summary>
        /// The root at one instant, in the track's frames: the path at <paramref name="pathFrame"/>, the per-step part at
        /// the pose frames of <paramref name="pose"/>, scaled by <paramref name="poseToTrack"/>.
        /// </summary>
        /// <param name="pathFrame">Track frame of the path.</param>
        /// <param name="pose">The pose frames (analysis rate) and their blend.</param>
        /// <param name="poseToTrack">Track frames per pose frame (the track's rate over the analysis rate).</param>
        /// <param name="x">Root x, cm.</param>
        /// <param name="z">Root z, cm.</param>
        /// <param name="headingDegrees">Root heading, degrees.</param>
        public void Sample(double pathFrame, in PoseSample pose, double poseToTrack, out double x, out double z, out double headingDegrees)
        {
            double a = pose.FrameA * poseToTrack, b = pose.FrameB * poseToTrack;
            x = Channel(0, pathFrame, a, b, pose.BlendB);
            z = Channel(1, pathFrame, a, b, pose.BlendB);
            headingDegrees = Channel(2, pathFrame, a, b, pose.BlendB);
        }

        double Channel(int c, double pathFrame, double a, double b, double blendB)
        {
            double restA = LinearInterpolation.At(_rest[c], a);
            double restB = blendB > 0 ? LinearInterpolation.At(_rest[c], b) : restA;
            return LinearInterpolation.At(_smooth[c], pathFrame) + restA + blendB * (restB - restA);
        }
    }
}
