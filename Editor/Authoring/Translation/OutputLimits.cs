#nullable enable
using System;
using System.Globalization;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Core.Playback;

namespace MotionStyle.Authoring.Translation
{
    /// <summary>
    /// The longest result a translation (<c>apply</c>, <c>apply --runtime</c>, the editor's bake) writes, checked from
    /// the blend's rates before anything is played or allocated. Relative: the blend's cadence and speed must lie within
    /// the ratios' own range, 1/20..20 (<see cref="StyleTiming.MinRatio"/>), so the result lasts at most
    /// <see cref="MaxLengthRatio"/> times the target (each ratio is validated to that range, but ratio^weight is not:
    /// 0.25 at weight 5 is 1/1024). Absolute: at most <see cref="MaxFrames"/> frames at the output rate.
    /// </summary>
    public static class OutputLimits
    {
        /// <summary>Longest result over the target's duration: the slowest speed ratio honoured, 20.</summary>
        public const double MaxLengthRatio = StyleTiming.MaxRatio;

        /// <summary>Most frames a result may have (69 minutes at 60 Hz; far below the BVH reader's limit, so every result reads back).</summary>
        public const int MaxFrames = 250_000;

        /// <summary>Most model steps per output frame: sets analysed at a higher rate are stepped at the output rate, so the cost follows the output.</summary>
        public const double MaxStepsPerOutputFrame = 4;

        /// <summary>
        /// The rate the model is stepped at: the analysis rate (the translation's own timeline) unless it exceeds
        /// <see cref="MaxStepsPerOutputFrame"/> steps per output frame, then the output rate itself.
        /// </summary>
        public static double StepRate(double analysisRate, double outputRate) =>
            analysisRate <= MaxStepsPerOutputFrame * outputRate ? analysisRate : outputRate;

        /// <summary>
        /// Frames the result has at <paramref name="rate"/> (at least 2), or a
        /// <see cref="MotionDataException"/> naming <paramref name="clip"/> when the blend's rates are outside their
        /// range or the result would exceed <see cref="MaxFrames"/>.
        /// </summary>
        internal static int Frames(StyleApplication model, float[] shares, double weight, double rate, string clip)
        {
            var w = new double[shares.Length];
            for (int i = 0; i < w.Length; i++) w[i] = shares[i];
            if (!model.RatesInRange(w, weight, out double cadence, out double speed))
                throw new MotionDataException(clip,
                    $"would last {Ratio(1 / speed)} times its duration (cadence x{Ratio(cadence)}) at weight {weight.ToString("0.###", CultureInfo.InvariantCulture)}: " +
                    $"a blend's speed and cadence must be within 1/{MaxLengthRatio}..{MaxLengthRatio} of the target's (lower the weight).");
            double seconds = model.DurationSeconds(model.Rates(w, weight));
            double frames = Math.Round(seconds * rate) + 1;
            if (!(frames <= MaxFrames))
                throw new MotionDataException(clip,
                    $"would be styled into {frames.ToString("0", CultureInfo.InvariantCulture)} frames ({seconds.ToString("0.#", CultureInfo.InvariantCulture)} s at {rate.ToString("0.###", CultureInfo.InvariantCulture)} Hz): at most {MaxFrames} are written.");
            return Math.Max(2, (int)frames);
        }

        static string Ratio(double x) => x >= 1e6 || x <= 1e-6 ? x.ToString("0.###e0", CultureInfo.InvariantCulture) : x.ToString("0.###", CultureInfo.InvariantCulture);
    }
}
