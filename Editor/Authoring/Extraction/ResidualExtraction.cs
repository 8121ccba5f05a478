#nullable enable
using System;
using System.Collections.Generic;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Playback;

namespace MotionStyle.Authoring.Extraction
{
    /// <summary>
    /// The movement the cycle form does not explain (<see cref="MovementResidual"/>): per frame, the movement (Eq. 10)
    /// minus the folded cycle movement at the frame's gait phase, optionally kept only above a multiple of the gait
    /// frequency, and only for DOFs whose residual RMS exceeds a threshold, rounded to <see cref="MovementResidual.Resolution"/>.
    /// The legs, the pelvis and the root height are left to the cycle form (<see cref="PlaysOnOutputTime"/>).
    /// </summary>
    /// <remarks>
    /// Why a high-pass: below the fold's highest harmonic the residual is mostly cycle-to-cycle variation of the gait
    /// itself (one step a little longer than the next). Played on the output's own clock it is out of step with the
    /// target's legs, so it adds error to a walk instead of style; above the fold's harmonics lies what the fold cannot
    /// hold at all (tremor, shiver, twitch).
    /// </remarks>
    public static class ResidualExtraction
    {
        /// <summary>
        /// The residual of <paramref name="movement"/> (DOF-major, one value per frame) against <paramref name="cycleMovement"/>
        /// (phase-major) at <paramref name="phaseCycles"/> per frame; null when no DOF's residual RMS exceeds
        /// <paramref name="thresholdRms"/>.
        /// </summary>
        /// <param name="movement">Movement per DOF and frame at <paramref name="frameRate"/>.</param>
        /// <param name="cycleMovement">The folded movement, <c>[sample][dof]</c>.</param>
        /// <param name="phaseCycles">The gait phase of each frame, cycles.</param>
        /// <param name="frameRate">Analysis rate, Hz.</param>
        /// <param name="cutoffHz">Components below this frequency are left out (zero-phase high-pass); 0 keeps everything.</param>
        /// <param name="thresholdRms">
        /// DOFs whose residual RMS is at or below this are not kept: degrees for rotation DOFs, and the same gate in each
        /// DOF's own unit for the others (<see cref="GateOf"/>; with no names, as given for every DOF).
        /// </param>
        /// <param name="dofNames">The DOFs' names, to leave out those that must stay in step with the feet (null keeps all).</param>
        /// <param name="rigScale">The clip's legs over 90 cm in its own length unit (Core's <c>RigScale</c>), for position DOFs.</param>
        public static MovementResidual? Extract(double[][] movement, double[][] cycleMovement, double[] phaseCycles, double frameRate,
            double cutoffHz, double thresholdRms, IReadOnlyList<string>? dofNames = null, double rigScale = 1)
        {
            if (movement == null) throw new ArgumentNullException(nameof(movement));
            if (cycleMovement == null) throw new ArgumentNullException(nameof(cycleMovement));
            if (phaseCycles == null) throw new ArgumentNullException(nameof(phaseCycles));
            int frames = phaseCycles.Length;
            if (frames < 2 || cycleMovement.Length == 0 || !(frameRate > 0)) return null;
            // Nothing lies above the Nyquist limit: a cutoff there keeps no residual.
            if (cutoffHz >= LowPass.MaxCutoffFraction * frameRate) return null;
            var dofs = new List<int>();
            var columns = new List<double[]>();
            var residual = new double[frames];
            for (int d = 0; d < movement.Length; d++)
            {
                if (movement[d].Length != frames) throw new ArgumentException($"Movement of DOF {d} has {movement[d].Length} frames, the phase {frames}.", nameof(movement));
                if (dofNames != null && d < dofNames.Count && !PlaysOnOutputTime(dofNames[d])) continue;
                for (int f = 0; f < frames; f++) residual[f] = movement[d][f] - CycleFolding.Sample(cycleMovement, d, phaseCycles[f]);
                double[] kept = cutoffHz > 0 ? HighPass(residual, cutoffHz, frameRate) : (double[])residual.Clone();
                double sum = 0;
                foreach (double v in kept) sum += v * v;
                double gate = dofNames != null && d < dofNames.Count ? GateOf(dofNames[d], thresholdRms, rigScale) : thresholdRms;
                if (!(Math.Sqrt(sum / frames) > gate)) continue;
                for (int f = 0; f < frames; f++) kept[f] = MovementResidual.Round(kept[f]);
                dofs.Add(d);
                columns.Add(kept);
            }
            if (dofs.Count == 0) return null;
            var values = new double[frames][];
            for (int f = 0; f < frames; f++)
            {
                values[f] = new double[dofs.Count];
                for (int k = 0; k < dofs.Count; k++) values[f][k] = columns[k][f];
            }
            return new MovementResidual { Dofs = dofs.ToArray(), Values = values };
        }

        /// <summary>
        /// Degrees of joint rotation one humanoid muscle unit stands for: a muscle's -1..1 spans its range, and Unity's
        /// default ranges run from 80 degrees (spine front-back, -40..40) to 160 (forearm stretch, -80..80), so one unit
        /// is 40-80 degrees; the middle, 60.
        /// </summary>
        public const double DegreesPerMuscleUnit = 60;

        /// <summary>
        /// The residual's RMS gate for DOF <paramref name="dofName"/>, given as <paramref name="degrees"/> of rotation: as
        /// given for rotation DOFs ("Joint.rx", "Joint.Zrotation"); the same number of centimetres of a 90 cm leg for
        /// positions ("Root.height", "Joint.Xposition", "RootT.y"), times <paramref name="rigScale"/>; and for humanoid
        /// muscles (any other name) the muscle units of that rotation (<see cref="DegreesPerMuscleUnit"/>). One gate in
        /// degrees once read as 0.1 muscle units, 6 degrees, and switched the residual off for humanoid clips.
        /// </summary>
        public static double GateOf(string dofName, double degrees, double rigScale = 1)
        {
            if (dofName == null) throw new ArgumentNullException(nameof(dofName));
            if (DofNames.TryParseRotation(dofName, out _, out _) || dofName.EndsWith("rotation", StringComparison.Ordinal)) return degrees;
            if (dofName.EndsWith(".height", StringComparison.Ordinal) || dofName.EndsWith("position", StringComparison.Ordinal)
                || dofName == DofNames.HumanoidRootHeight) return degrees * rigScale;
            return degrees / DegreesPerMuscleUnit;
        }

        /// <summary>
        /// False for what carries the feet: the legs (hip joint to toes), the pelvis and the root height. Their motion must
        /// stay in step with the target's foot contacts, which a term on the output's own clock is not. Measured with them
        /// kept: on the shipped elderly walk the legs held 16 of the 18 DOFs the residual kept (heel-strike and toe-off
        /// transients, not style) and the corrected stance toe slid 1.38 cm/s against real mocap's 1.2; over the
        /// dataset-2 corpus the pelvis alone raised the uncorrected foot skate from 0.87 to 0.96 cm/frame.
        /// </summary>
        public static bool PlaysOnOutputTime(string dofName)
        {
            if (dofName == null) throw new ArgumentNullException(nameof(dofName));
            BodyPart part = BodyParts.OfHumanoidMuscle(dofName);
            if (part == BodyPart.Other)
            {
                int dot = dofName.LastIndexOf('.');
                if (dot > 0 && dofName.Substring(dot + 1) == "height") return false;
                string bone = dot > 0 ? dofName.Substring(0, dot) : dofName;
                string leaf = DofNames.LeafName(bone).ToLowerInvariant();
                // The pelvis is classed with the torso for weights, but the legs hang from it.
                if (leaf.EndsWith("hips", StringComparison.Ordinal) || leaf.EndsWith("pelvis", StringComparison.Ordinal)) return false;
                part = BodyParts.OfBone(bone);
            }
            return part != BodyPart.Root && part != BodyPart.UpperLeg && part != BodyPart.LowerLeg && part != BodyPart.Foot && part != BodyPart.Toes;
        }

        /// <summary><paramref name="x"/> minus its zero-phase low-pass at <paramref name="cutoffHz"/>.</summary>
        internal static double[] HighPass(double[] x, double cutoffHz, double frameRate)
        {
            double[] low = LowPass.ZeroPhase(x, cutoffHz, frameRate);
            var result = new double[x.Length];
            for (int i = 0; i < x.Length; i++) result[i] = x[i] - low[i];
            return result;
        }

        /// <summary>
        /// A second-order Butterworth low-pass run forward and backward (zero phase, fourth-order roll-off), the signal
        /// extended at both ends by its odd reflection so the ends do not ring.
        /// </summary>
        internal static class LowPass
        {
            /// <summary>Cutoffs at or above this fraction of the rate are refused (the bilinear transform folds near Nyquist).</summary>
            public const double MaxCutoffFraction = 0.45;

            public static double[] ZeroPhase(double[] x, double cutoffHz, double frameRate)
            {
                int n = x.Length;
                if (n < 2) return (double[])x.Clone();
                // About three time constants of padding settle the filter's start-up transient.
                int pad = Math.Min(n - 1, (int)Math.Ceiling(3 * frameRate / cutoffHz));
                var y = new double[n + 2 * pad];
                for (int i = 0; i < pad; i++)
                {
                    y[pad - 1 - i] = 2 * x[0] - x[i + 1];
                    y[pad + n + i] = 2 * x[n - 1] - x[n - 2 - i];
                }
                Array.Copy(x, 0, y, pad, n);
                double k = Math.Tan(Math.PI * cutoffHz / frameRate), norm = 1 / (1 + Math.Sqrt(2) * k + k * k);
                double b0 = k * k * norm, b1 = 2 * b0, a1 = 2 * (k * k - 1) * norm, a2 = (1 - Math.Sqrt(2) * k + k * k) * norm;
                Run(y, b0, b1, a1, a2, forward: true);
                Run(y, b0, b1, a1, a2, forward: false);
                var result = new double[n];
                Array.Copy(y, pad, result, 0, n);
                return result;
            }

            // In place; the state starts at rest on the first value (unit DC gain), so a constant passes unchanged.
            static void Run(double[] y, double b0, double b1, double a1, double a2, bool forward)
            {
                int n = y.Length, start = forward ? 0 : n - 1, step = forward ? 1 : -1;
                double x1 = y[start], x2 = y[start], y1 = y[start], y2 = y[start];
                for (int i = start; i >= 0 && i < n; i += step)
                {
                    double x0 = y[i];
                    double out0 = b0 * x0 + b1 * x1 + b0 * x2 - a1 * y1 - a2 * y2;
                    x2 = x1; x1 = x0; y2 = y1; y1 = out0;
                    y[i] = out0;
                }
            }
        }
    }
}
