#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Playback;

namespace MotionStyle.Authoring.Translation
{
    /// <summary>Settings of <see cref="DofTranslator.Apply"/>.</summary>
    public sealed class DofTranslationOptions
    {
        /// <summary>Style weight w of Eq. 1: 0 gives the neutral back, 1 the style as extracted, above 1 exaggerates.</summary>
        public double Weight { get; set; } = 1;
        /// <summary>Scale of the movement feature relative to posture.</summary>
        public double MovementScale { get; set; } = 1;
        /// <summary>Auto: the phase path when the set has a cycle form and the target's gait phase is known; else CoTW.</summary>
        public AlignmentMode Alignment { get; set; } = AlignmentMode.Auto;
        /// <summary>What sets a gait result's duration: the set's walking speed (speed ratio; the cadence when the set has none) or the cadence alone.</summary>
        public GaitDuration GaitDuration { get; set; } = GaitDuration.Speed;
        /// <summary>Which way the target travels relative to its facing (what of the set transfers: <see cref="DirectionRule"/>).</summary>
        public TravelDirection TargetTravel { get; set; } = TravelDirection.Forward;

        /// <summary>Throws <see cref="ArgumentOutOfRangeException"/> naming the first absurd setting.</summary>
        public void Validate()
        {
            TranslationOptions.CheckWeight(Weight);
            TranslationOptions.CheckMovementScale(MovementScale);
        }
    }

    /// <summary>A styled DOF matrix and the retiming that produced it.</summary>
    public sealed class DofTranslationResult
    {
        internal DofTranslationResult(DofMatrix output, double[] targetFrames, double[] pathFrames, double timeScale, double periodRatio, AlignmentMode alignment, string[] unstyled)
        {
            Output = output; TargetFrames = targetFrames; PathFrames = pathFrames; TimeScale = timeScale; PeriodRatio = periodRatio; Alignment = alignment; UnstyledDofs = unstyled;
        }

        /// <summary>The styled DOFs at the set's frame rate: the target's DOFs, names and weights, retimed, with the features added.</summary>
        public DofMatrix Output { get; }
        /// <summary>For every output frame, the target's fractional frame at the set's rate whose pose it plays (retime pose-like curves by it, e.g. IK goals).</summary>
        public double[] TargetFrames { get; }
        /// <summary>For every output frame, the target's fractional frame at the set's rate whose place on the path it takes (retime root motion by it).</summary>
        public double[] PathFrames { get; }
        /// <summary>Output duration over the target's: gaits 1 / speed ratio^w (the cadence's when the set has none), others temporal^w.</summary>
        public double TimeScale { get; }
        /// <summary>Gait-cycle period of the output over the target's: temporal^w.</summary>
        public double PeriodRatio { get; }
        /// <summary>How the features were mapped: <see cref="AlignmentMode.Phase"/> or <see cref="AlignmentMode.Cotw"/>.</summary>
        public AlignmentMode Alignment { get; }
        /// <summary>Target DOFs the set has no features for (carried over unchanged, retimed).</summary>
        public string[] UnstyledDofs { get; }
        /// <summary>What the direction rule left out (<see cref="DirectionRule.Note"/>); empty when all of the set applied.</summary>
        public string[] Warnings { get; internal set; } = Array.Empty<string>();
    }

    /// <summary>
    /// Style translation on DOF matrices (sampled Unity clips, e.g. humanoid muscles, which <c>StyleTranslator</c> cannot
    /// take: it needs a skeleton), through the same application model (<see cref="BoundStyle"/>): gaits step at the
    /// style's cadence and last as the style's speed needs, the target's cycles looped with seam blends; other actions
    /// follow the style's timeline through a CoTW of the target onto the set's neutral. No foot correction: that needs
    /// a skeleton (the editor keeps the neutral's IK goals instead).
    /// </summary>
    public static class DofTranslator
    {
        /// <summary>Applies <paramref name="set"/> to <paramref name="target"/>.</summary>
        /// <param name="set">The SF set.</param>
        /// <param name="target">The neutral to style, any rate; DOFs matched to the set's by name.</param>
        /// <param name="targetPhase">The target's gait phase per frame at its own rate, or null when unknown (not a gait).</param>
        /// <param name="options">Weight and alignment; null for defaults.</param>
        /// <exception cref="ArgumentException">No DOF of the set is in the target, the target has fewer than 2 frames, or the chosen path lacks its data.</exception>
        public static DofTranslationResult Apply(SecondaryFeatureSet set, DofMatrix target, GaitPhase? targetPhase = null, DofTranslationOptions? options = null)
        {
            options ??= new DofTranslationOptions();
            options.Validate();
            if (set == null) throw new ArgumentNullException(nameof(set));
            if (target == null) throw new ArgumentNullException(nameof(target));
            BoundStyle style = BoundStyle.Bind(new[] { new WeightedFeatureSet(set, 1) }, target, targetPhase?.Phase, options.Alignment, options.GaitDuration, options.MovementScale, options.TargetTravel);
            StyleApplication model = style.Model;
            double rate = style.Target.FrameRate;
            float intensity = (float)options.Weight;
            // The weights held at the sets' shares (a fade of 0 s), stepped as the player and the CLI step them (StylePlayback).
            var fader = new WeightFader(style.Shares.Length);
            for (int i = 0; i < style.Shares.Length; i++) fader.SetTarget(i, style.Shares[i]);
            fader.Begin(0);
            var weights = new float[style.Shares.Length];
            fader.CopyTo(new ArrayBuffer<float>(weights));
            StyleRates rates = model.Rates(new ArrayBuffer<float>(weights), intensity);
            OutputLimits.Frames(model, style.Shares, intensity, rate, "target of " + set.Source.StyleClip);
            int m = Math.Max(2, (int)Math.Round(model.DurationSeconds(rates) * rate) + 1);
            int dofs = style.Target.DofCount;
            var output = new double[dofs][];
            for (int d = 0; d < dofs; d++) output[d] = new double[m];
            var pose = new double[dofs];
            var poseFrames = new double[m];
            var pathFrames = new double[m];
            var clock = new StyleClock();
            // A sampled clip's DOFs carry no root velocity: the direction stays the target's (the translation's one direction).
            var slots = new float[DirectionFollower.SlotCount(style.Shares.Length)];
            style.NewFollower().Split(new ArrayBuffer<float>(style.Shares), new ArrayBuffer<float>(slots));
            for (int i = 0; i < m; i++)
            {
                StylePlayback.Step(model, fader, ref clock, i > 0 ? 1.0 / rate : 0, intensity, new ArrayBuffer<float>(weights), out rates, out StyleFrame frame);
                style.Pose(frame, slots, intensity, pose);
                for (int d = 0; d < dofs; d++) output[d][i] = pose[d];
                poseFrames[i] = frame.Pose.BlendB < 0.5 ? frame.Pose.FrameA : frame.Pose.FrameB;
                pathFrames[i] = frame.PathFrame;
            }
            var styled = new DofMatrix((string[])style.Target.Names.Clone(), (double[])style.Target.Weights.Clone(), rate, output);
            return new DofTranslationResult(styled, poseFrames, pathFrames, 1 / rates.SpeedRatio, rates.PeriodRatio, model.UsesPhase ? AlignmentMode.Phase : AlignmentMode.Cotw, style.UnstyledDofs)
            {
                Warnings = style.DirectionNotes,
            };
        }
    }
}
