using System;
using System.Collections.Generic;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Playback;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Translation
{
    /// <summary>
    /// The timeline (CoTW) path in time, as the Unity player plays it and as the CLI does: the target times the player
    /// sets its clip to each frame (<see cref="StyleFrame.TargetSeconds"/> of the model it builds from a measured binding,
    /// <see cref="StyleApplication.ForTimelineOfClip"/>, stepped by <see cref="StylePlayback"/> at a game's jittered rate)
    /// against the offline timeline of the model's definition: the style's timeline stretched by the temporal ratio,
    /// mapped to target frames through the set's warp and a CoTW of the target onto the set's neutral.
    /// </summary>
    public class TimelinePlaybackTests
    {
        // The style is neutral take 001 played 1.25 times slower (a non-gait-timed action: its timeline, not the
        // target's cadence, sets the time), with a shoulder raised, extracted by CoTW against takes 001 and 002.
        const double Slowdown = 1.25;
        // A game's frame: 60 fps, each step jittered by up to 30 % (as `apply --runtime --dt-jitter 0.3`).
        const double Fps = 60, Jitter = 0.3;
        // The player's model is built from the measured binding (the style frame of each clip frame), the inverse of the
        // offline map, turned back by linear inversion: piecewise-linear both ways, they agree where the map's knots
        // meet whole frames and differ between by a share of the map's bend over one frame (0.79 ms, 0.05 of a frame,
        // measured here). A tenth of an analysis frame holds it: the map itself is a CoTW on a one-frame grid.
        static double MaxBindingErrorSeconds(double rate) => 0.1 / rate;
        // The runtime path's own model (BoundStyle, the exact map) is the same function: only rounding separates them.
        const double SameModelSeconds = 1e-9;

        static MotionClip Clip(string name) => BvhReader.ReadFile(TestData.SampleClip($"dataset-2_walk_{name}.bvh"));

        static SecondaryFeatureSet SlowStyle(MotionClip neutral, MotionClip other)
        {
            var values = (double[])neutral.Values.Clone();
            int c = 0;
            while (neutral.Skeleton.ChannelName(c) != "UpperArm_L.Zrotation") c++;
            for (int f = 0; f < neutral.FrameCount; f++) values[f * neutral.ChannelCount + c] += 10;
            var slow = new MotionClip("slow_offset", neutral.Skeleton, neutral.FrameRate / Slowdown, neutral.FrameCount, values);
            var options = new ExtractionOptions { Alignment = AlignmentMode.Cotw, Temporal = TemporalRatio.Length };
            return FeatureExtractor.Extract(slow, new[] { neutral, other }, options).Set;
        }

        [Test]
        public void PlayerClipTimes_FollowTheOfflineTimeline_AndEndWithoutWrapping()
        {
            MotionClip neutral = Clip("normal_001"), target = Clip("normal_002");
            SecondaryFeatureSet set = SlowStyle(neutral, target);
            Assert.IsFalse(StyleTable.PlaysByPhase(set), "a CoTW set plays on the timeline");
            Assert.AreEqual(Slowdown, set.Temporal.Ratio, 0.02, "the temporal ratio (Eq. 14, durations)");

            // What `apply --runtime` binds (BoundStyle, CoTW) and what the editor measures for the player: the same map.
            EncodedMotion encoded = DofEncoder.Encode(target, SkeletonDescriptions.LayoutFor(set, target.Skeleton));
            BoundStyle bound = BoundStyle.Bind(new[] { new WeightedFeatureSet(set, 1) }, encoded.Dofs, null, AlignmentMode.Cotw, GaitDuration.Speed, 1);
            double[][] signals = SetOrder(set, bound.Target);
            double[] offlineMap = ClipAlignment.TargetFramesOfStyleFrames(set, signals);
            double[] measured = (double[])offlineMap.Clone();
            int clipFrames = bound.Target.FrameCount;
            Assert.AreEqual(clipFrames - 1, offlineMap[offlineMap.Length - 1], 0.5, "CoTW aligns the ends (PlayerModel.StyleFramesOfClipFrames relies on it)");
            double rate = set.Source.FrameRate;
            StyleApplication player = StyleApplication.ForTimelineOfClip(set.Temporal.Ratio, measured, set.Source.FrameCount, clipFrames, rate);

            // The offline timeline, from the model's definition: output time s covers the style's timeline, stretched to
            // `temporal` times the target's duration; the target frame is the map at that point of the style's timeline.
            double targetSeconds = (clipFrames - 1) / rate, duration = set.Temporal.Ratio * targetSeconds;
            double Offline(double s) => MotionStyle.Core.Signal.LinearInterpolation.At(offlineMap, Math.Min(1, s / duration) * (offlineMap.Length - 1)) / rate;

            List<(double Seconds, double Player, double Runtime)> played = Play(player, bound.Model, duration + 0.5);
            double worst = 0, worstRuntime = 0, worstBefore = 0;
            foreach ((double s, double p, double r) in played)
            {
                worst = Math.Max(worst, Math.Abs(p - Offline(s)));
                worstRuntime = Math.Max(worstRuntime, Math.Abs(r - Offline(s)));
                // What the player did before, while the style plays: the clip's own time retimed by the cadence (it then
                // wrapped to the clip's start instead of ending).
                if (s < duration) worstBefore = Math.Max(worstBefore, Math.Abs(Math.Min(s / set.Temporal.Ratio, targetSeconds) - Offline(s)));
            }
            TestContext.WriteLine($"temporal {set.Temporal.Ratio:F4}; {played.Count} frames over {duration:F3} s (+0.5 s held); " +
                                  $"player vs offline worst {worst * 1000:F4} ms, runtime model {worstRuntime * 1e3:G3} ms, clip time / cadence (before) {worstBefore * 1000:F1} ms");
            Assert.Less(worst, MaxBindingErrorSeconds(rate), "the player's clip times follow the offline timeline");
            Assert.Less(worstRuntime, SameModelSeconds, "apply --runtime's model gives the same times");
            // The timeline is not uniform (CoTW bends it), so the old retiming was off by more than the error allowed here.
            Assert.Greater(worstBefore, 10 * MaxBindingErrorSeconds(rate), "the retimed clip time differs from the model's");
            // The end: the last target frame, held (an open timeline ends; it does not wrap to the clip's start).
            (double lastSeconds, double lastPlayer, _) = played[played.Count - 1];
            Assert.Greater(lastSeconds, duration);
            Assert.AreEqual(targetSeconds, lastPlayer, 1e-9, "held on the target's last frame");
        }

        [Test]
        public void ForTimelineOfClip_PlaysTheMeasuredAlignment_OrStretchesUniformly()
        {
            // A measured alignment (clip frame per style frame) slowing halfway: clip frame = style frame over the first 50
            // style frames, then half a clip frame per style frame (style frames 0..150 over clip frames 0..100). Rate
            // 50 Hz; temporal 1.5 (the style's 3 s over the clip's 2 s).
            var measured = new double[151];
            for (int y = 0; y < measured.Length; y++) measured[y] = y <= 50 ? y : 50 + (y - 50) / 2.0;
            StyleApplication model = StyleApplication.ForTimelineOfClip(1.5, measured, 151, 101, 50);
            StyleRates rates = model.Rates(new[] { 1.0 }, 1);
            Assert.AreEqual(101, model.TargetFrames);
            Assert.AreEqual(3.0, model.DurationSeconds(rates), 1e-12, "2 s of clip stretched by 1.5");
            // Output 1 s is a third of the way through the style's timeline: style frame 50, clip frame 50, 1.0 s of clip.
            // Output 2.5 s: style frame 125, clip frame 50 + 75 / 2 = 87.5, 1.75 s.
            Assert.AreEqual(1.0, TargetSecondsAt(model, rates, 1.0), 1e-9);
            Assert.AreEqual(1.75, TargetSecondsAt(model, rates, 2.5), 1e-9);
            Assert.AreEqual(2.0, TargetSecondsAt(model, rates, 4.0), 1e-9, "held at the end");
            // No alignment bound: the style stretched uniformly over the clip (output 2.5 s of 3 s is 5/6 of the clip's 2 s).
            StyleApplication uniform = StyleApplication.ForTimelineOfClip(1.5, null, 151, 101, 50);
            Assert.AreEqual(2.0 * 2.5 / 3.0, TargetSecondsAt(uniform, rates, 2.5), 1e-9);
        }

        [Test]
        public void ThePlayersTimeline_KeepsAHeldStretchOfTheMap()
        {
            // f = [0,1,1,1,2]: style frames 1..3 hold clip frame 1 (the style moves while the neutral waits). The player's
            // path (ForTimelineOfClip on the measured map) must show clip frame 1 for all three, as apply's ForTimeline does;
            // the old binding stored the inverse and inverted it back, which gave [0, 1, 1.33, 1.67, 2].
            double[] f = { 0, 1, 1, 1, 2 };
            const double rate = 10, temporal = 2; // the clip's 0.2 s stretched to 0.4 s: one style frame per 0.1 s
            StyleApplication player = StyleApplication.ForTimelineOfClip(temporal, f, f.Length, 3, rate);
            StyleApplication offline = StyleApplication.ForTimeline(temporal, f, 3, rate);
            StyleRates rates = player.Rates(new[] { 1.0 }, 1);
            for (int y = 0; y < f.Length; y++)
            {
                double seconds = y * 0.1;
                Assert.AreEqual(f[y] / rate, TargetSecondsAt(player, rates, seconds), 1e-12, $"style frame {y}");
                Assert.AreEqual(TargetSecondsAt(offline, rates, seconds), TargetSecondsAt(player, rates, seconds), 0, $"style frame {y}: as apply");
            }
        }

        [Test]
        public void ClipTimeTables_ReadTheOneInverse()
        {
            // Several timeline sets play on the clip's time: the set's frame per clip frame is FrameOf of the measured map
            // (a held stretch at clip frame 1 maps to its last style frame, 3).
            var styleFrames = PlayerModel.StyleFramesOfClipFrames(new double[] { 0, 1, 1, 1, 2 });
            CollectionAssert.AreEqual(new[] { 0.0, 3.0, 4.0 }, styleFrames);
            Assert.IsNull(PlayerModel.StyleFramesOfClipFrames(null));
        }

        static double TargetSecondsAt(StyleApplication model, in StyleRates rates, double seconds)
        {
            StyleClock clock = default;
            model.Advance(ref clock, seconds, rates);
            model.Sample(clock, rates, out StyleFrame frame);
            return frame.TargetSeconds;
        }

        // The model stepped as the player's Update steps it (StylePlayback.Step, weight 1 held), jittered steps, until `seconds`.
        static List<(double, double, double)> Play(StyleApplication player, StyleApplication runtime, double seconds)
        {
            var random = new Random(11);
            var faderP = new WeightFader(1); faderP.SetTarget(0, 1); faderP.Begin(0);
            var faderR = new WeightFader(1); faderR.SetTarget(0, 1); faderR.Begin(0);
            var weights = new float[1];
            StyleClock clockP = default, clockR = default;
            var result = new List<(double, double, double)>();
            double dt = 0;
            while (clockP.Seconds < seconds)
            {
                StylePlayback.Step(player, faderP, ref clockP, dt, 1, new ArrayBuffer<float>(weights), out _, out StyleFrame p);
                StylePlayback.Step(runtime, faderR, ref clockR, dt, 1, new ArrayBuffer<float>(weights), out _, out StyleFrame r);
                result.Add((p.Seconds, p.TargetSeconds, r.TargetSeconds));
                dt = (1 + Jitter * (2 * random.NextDouble() - 1)) / Fps;
            }
            return result;
        }

        // The target's signals in the set's DOF order (what measuring the neutral clip hands CoTW).
        static double[][] SetOrder(SecondaryFeatureSet set, DofMatrix target)
        {
            var signals = new double[set.DofCount][];
            for (int d = 0; d < signals.Length; d++)
            {
                int k = Array.IndexOf(target.Names, set.Dofs[d].Name);
                signals[d] = k >= 0 ? target.Signals[k] : new double[target.FrameCount];
            }
            return signals;
        }
    }
}
