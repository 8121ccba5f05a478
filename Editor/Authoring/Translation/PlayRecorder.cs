using System.Collections.Generic;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Playback;

namespace MotionStyle.Authoring.Translation
{
    /// <summary>
    /// Records what a bound style shows frame by frame (styled DOFs, the same instant's neutral DOFs, the root, the pose
    /// frame) and decodes it into clips. Used by the offline loop and the runtime path alike.
    /// </summary>
    sealed class PlayRecorder
    {
        readonly BoundStyle _style;
        readonly RootPath _root;
        readonly DofLayout _layout;
        readonly MotionClip _template;
        readonly double[] _pose, _neutral;
        readonly List<double[]> _styled = new List<double[]>(), _neutralRows = new List<double[]>();
        readonly List<double> _x = new List<double>(), _z = new List<double>(), _heading = new List<double>(), _poseFrames = new List<double>();

        public PlayRecorder(BoundStyle style, RootPath root, DofLayout layout, MotionClip template, bool keepNeutral)
        {
            _style = style;
            _root = root;
            _layout = layout;
            _template = template;
            _pose = new double[style.Target.DofCount];
            _neutral = keepNeutral ? new double[style.Target.DofCount] : null!;
        }

        /// <summary>Frames recorded.</summary>
        public int Count => _styled.Count;
        /// <summary>The target frame (analysis rate) each recorded frame poses, the nearer lap across a seam.</summary>
        public double[] PoseFrames => _poseFrames.ToArray();

        public void Record(in StyleFrame frame, float[] weights, float intensity)
        {
            _style.Pose(frame, weights, intensity, _pose);
            _styled.Add((double[])_pose.Clone());
            if (_neutral != null)
            {
                _style.Pose(frame, weights, 0f, _neutral); // intensity 0: the clip's own pose at this instant
                _neutralRows.Add((double[])_neutral.Clone());
            }
            double toTarget = _template.FrameRate / _style.Target.FrameRate;
            _root.Sample(frame.PathFrame * toTarget, frame.Pose, toTarget, out double x, out double z, out double heading);
            _x.Add(x); _z.Add(z); _heading.Add(heading);
            _poseFrames.Add(frame.Pose.BlendB < 0.5 ? frame.Pose.FrameA : frame.Pose.FrameB);
        }

        /// <summary>The styled frames as a clip at <paramref name="rate"/> (one clip frame per recorded frame).</summary>
        public MotionClip Styled(double rate) => Decode(_styled, rate);

        /// <summary>The neutral frames under the same root (recorded with keepNeutral).</summary>
        public MotionClip Neutral(double rate) => Decode(_neutralRows, rate);

        MotionClip Decode(List<double[]> rows, double rate)
        {
            int d = _pose.Length, m = rows.Count;
            var signals = new double[d][];
            for (int c = 0; c < d; c++)
            {
                signals[c] = new double[m];
                for (int k = 0; k < m; k++) signals[c][k] = rows[k][c];
            }
            DofMatrix t = _style.Target;
            var dofs = new DofMatrix(t.Names, t.Weights, rate, signals);
            return DofEncoder.Decode(dofs, new RootTrack(_x.ToArray(), _z.ToArray(), _heading.ToArray()), _layout, _template, _template.Name + "_styled");
        }
    }
}
