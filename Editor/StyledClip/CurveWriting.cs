using System;
using MotionStyle.Authoring.AssetWriting;
using UnityEngine;

namespace MotionStyle.Editor
{
    /// <summary>AnimationCurves from uniform samples, and retiming of existing curves.</summary>
    static class CurveWriting
    {
        /// <summary>A curve through <paramref name="values"/> at i / <paramref name="frameRate"/> seconds, with central-difference tangents.</summary>
        public static AnimationCurve FromSamples(double[] values, double frameRate)
        {
            double[] slopes = CurveKeys.Slopes(values, frameRate);
            var keys = new Keyframe[values.Length];
            for (int i = 0; i < keys.Length; i++)
                keys[i] = new Keyframe((float)(i / frameRate), (float)values[i], (float)slopes[i], (float)slopes[i]);
            return new AnimationCurve(keys);
        }

        /// <summary>
        /// <paramref name="curve"/> played along a new timeline: output sample i (at i / rate seconds) takes the source's
        /// value at <paramref name="sourceSeconds"/>[i].
        /// </summary>
        public static AnimationCurve Retimed(AnimationCurve curve, double[] sourceSeconds, double frameRate)
        {
            if (curve == null) throw new ArgumentNullException(nameof(curve));
            var values = new double[sourceSeconds.Length];
            for (int i = 0; i < values.Length; i++) values[i] = curve.Evaluate((float)sourceSeconds[i]);
            return FromSamples(values, frameRate);
        }
    }
}
