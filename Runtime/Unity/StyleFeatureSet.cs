using System;
using System.Collections.Generic;
using MotionStyle.Core.Features;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Playback;
using MotionStyle.Core.Serialization;
using MotionStyle.Internal;
using UnityEngine;

namespace MotionStyle
{
    /// <summary>
    /// An SF set (the secondary features of one stylistic clip: temporal ratio, per-DOF movement and posture, the
    /// reference neutral's alignment data, its foot contacts) as a Unity asset. Converts losslessly to and from
    /// Core's <see cref="SecondaryFeatureSet"/> and the <c>.sfset.json</c> file; a <see cref="StylePlayer"/> plays it.
    /// </summary>
    /// <remarks>
    /// DOF bindings are by name: humanoid sets name Unity muscles ("Left Upper Leg Front-Back", muscle units),
    /// generic sets name bones' rotation-vector components ("Hips/Spine.rx", degrees, see <see cref="DofNames"/>).
    /// Features are stored frame-major (<c>[frame * dofs + dof]</c>) on the stylistic clip's normalised time, and
    /// phase-major for the cycle form; every number is a double, so nothing is rounded on the way in or out.
    /// </remarks>
    public sealed class StyleFeatureSet : ScriptableObject
    {
        /// <summary>Layout version of the asset this code writes; older assets are migrated when loaded.</summary>
        public const int CurrentVersion = 1;

        [SerializeField, Tooltip("Asset layout version, for migrations (this package writes 1).")]
        int m_Version = CurrentVersion;
        [SerializeField, Tooltip("Version of the .sfset.json format the features were read from.")]
        int m_FormatVersion = SecondaryFeatureSet.CurrentVersion;
        [SerializeField, Tooltip("Analysis rate the features are sampled at, Hz (60 by convention).")]
        double m_FrameRate = 60;
        [SerializeField, Tooltip("Frames of the stylistic clip at the analysis rate.")]
        int m_FrameCount;
        [SerializeField, Tooltip("Temporal feature: style duration over neutral duration (above 1 is slower). Ratio, above 0.")]
        double m_Temporal = 1;
        [SerializeField, Tooltip("Duration ratio of the whole clips (Eq. 14), above 0.")]
        double m_TemporalLength = 1;
        [SerializeField, Tooltip("Whether the gait-cycle period ratio was measured.")]
        bool m_HasTemporalCycle;
        [SerializeField, Tooltip("Gait-cycle period ratio, style over neutral, above 0.")]
        double m_TemporalCycle;
        [SerializeField, Tooltip("Whether the walking-speed ratio was measured (gaits).")]
        bool m_HasSpeedRatio;
        [SerializeField, Tooltip("Walking-speed ratio, style over neutral (gaits: the ground speed the player covers), above 0.")]
        double m_SpeedRatio;
        [SerializeField, Tooltip("Which ratio the temporal feature is: \"cycle\" or \"length\".")]
        string m_TemporalSource = SetModeWords.Temporal.Word(TemporalRatio.Length);
        [SerializeField, Tooltip("DOF bindings: humanoid muscle names, or generic 'bone/path.rx|ry|rz' rotation-vector components in degrees.")]
        string[] m_DofNames = Array.Empty<string>();
        [SerializeField, Tooltip("Per-DOF weight u of the similarity (Eq. 3), 0 or more.")]
        double[] m_DofWeights = Array.Empty<double>();
        [SerializeField, Tooltip("Per-DOF cue rate omega, Hz.")]
        double[] m_DofOmegas = Array.Empty<double>();
        [SerializeField, Tooltip("Movement feature (Eq. 10), [frame * dofs + dof], in DOF units.")]
        double[] m_Movement = Array.Empty<double>();
        [SerializeField, Tooltip("Smoothed posture feature (Eq. 13), [frame * dofs + dof], in DOF units.")]
        double[] m_Posture = Array.Empty<double>();
        [SerializeField, Tooltip("Average posture (Eq. 11) per DOF, in DOF units.")]
        double[] m_PostureAverage = Array.Empty<double>();
        [SerializeField, Tooltip("Features folded onto gait phase (cyclic actions).")]
        SerializedCycle m_Cycle = new SerializedCycle();
        [SerializeField, Tooltip("Movement the cycle form does not explain (gaits), played on the output's own time.")]
        SerializedResidual m_Residual = new SerializedResidual();
        [SerializeField, Tooltip("The reference neutral: score, warp, signals and foot contacts.")]
        SerializedNeutral m_Neutral = new SerializedNeutral();
        [SerializeField, Tooltip("The skeleton and DOF encoding the features belong to.")]
        SerializedSkeleton m_Skeleton = new SerializedSkeleton();
        [SerializeField, Tooltip("Extraction settings and J(omega) curves.")]
        SerializedExtraction m_Extraction = new SerializedExtraction();
        [SerializeField, Tooltip("Which way the stylistic clip travels relative to its facing: \"forward\" (or empty, assets made before the field), \"backward\", \"left\", \"right\", \"inPlace\".")]
        string m_Travel = "";

        /// <summary>Asset layout version (see <see cref="CurrentVersion"/>).</summary>
        public int Version => m_Version;
        /// <summary>The temporal feature: style duration over neutral duration (above 1 is slower).</summary>
        public double Temporal => m_Temporal;
        /// <summary>Analysis rate of the features, Hz.</summary>
        public double FrameRate => m_FrameRate;
        /// <summary>Frames of the stylistic clip at <see cref="FrameRate"/>.</summary>
        public int FrameCount => m_FrameCount;
        /// <summary>Number of DOFs.</summary>
        public int DofCount => m_DofNames.Length;
        /// <summary>Whether the set holds a cycle form (played keyed by gait phase).</summary>
        public bool IsCyclic => m_Cycle.Present;
        /// <summary>Name of the reference neutral clip the set was extracted against.</summary>
        public string NeutralName => m_Neutral.Name;
        /// <summary>Whether the reference neutral's foot contacts are stored.</summary>
        public bool HasNeutralContacts => m_Neutral.HasContacts;

        /// <summary>Name of DOF <paramref name="index"/> (a muscle name or "bone.rx").</summary>
        public string GetDofName(int index) => m_DofNames[index];

        /// <summary>Copies the DOF names into <paramref name="names"/> (cleared first).</summary>
        public void GetDofNames(List<string> names)
        {
            if (names == null) throw new ArgumentNullException(nameof(names));
            names.Clear();
            names.AddRange(m_DofNames);
        }

        /// <summary>A new asset holding <paramref name="set"/>.</summary>
        /// <exception cref="ArgumentException">The set's arrays are ragged (the message names the row).</exception>
        public static StyleFeatureSet Create(SecondaryFeatureSet set)
        {
            if (set == null) throw new ArgumentNullException(nameof(set));
            var asset = CreateInstance<StyleFeatureSet>();
            asset.CopyFrom(set);
            return asset;
        }

        /// <summary>A new asset from the text of a <c>.sfset.json</c> file; <paramref name="sourceName"/> names it in errors.</summary>
        /// <exception cref="JsonException">The text is not a valid SF set (a <see cref="FormatException"/>; the message gives the JSON path).</exception>
        public static StyleFeatureSet FromJson(string json, string sourceName) => Create(SfSetJson.Read(json, sourceName));

        /// <summary>Replaces the asset's features with <paramref name="set"/>'s (stored foot contacts are kept).</summary>
        /// <exception cref="ArgumentException">The set's arrays are ragged (the message names the row).</exception>
        public void CopyFrom(SecondaryFeatureSet set)
        {
            if (set == null) throw new ArgumentNullException(nameof(set));
            int dofs = set.DofCount;
            m_Version = CurrentVersion;
            m_FormatVersion = set.Version;
            m_FrameRate = set.Source.FrameRate;
            m_FrameCount = set.Source.FrameCount;
            m_Temporal = set.Temporal.Ratio;
            m_TemporalLength = set.Temporal.LengthRatio;
            m_HasTemporalCycle = set.Temporal.CycleRatio.HasValue;
            m_TemporalCycle = set.Temporal.CycleRatio ?? 0;
            m_TemporalSource = SetModeWords.Temporal.Word(set.Temporal.RatioSource);
            m_Travel = TravelDirections.Name(set.Source.Travel);
            m_HasSpeedRatio = set.Temporal.SpeedRatio.HasValue;
            m_SpeedRatio = set.Temporal.SpeedRatio ?? 0;
            m_DofNames = new string[dofs];
            m_DofWeights = new double[dofs];
            m_DofOmegas = new double[dofs];
            for (int d = 0; d < dofs; d++)
            {
                m_DofNames[d] = set.Dofs[d].Name;
                m_DofWeights[d] = set.Dofs[d].Weight;
                m_DofOmegas[d] = set.Dofs[d].Omega;
            }
            m_Movement = FlatArrays.Flatten(set.Timeline.Movement, dofs);
            m_Posture = FlatArrays.Flatten(set.Timeline.Posture, dofs);
            m_PostureAverage = (double[])set.Timeline.PostureAverage.Clone();
            m_Cycle.From(set.Cycle, dofs);
            m_Residual.From(set.Residual);
            m_Neutral.From(set);
            m_Skeleton.From(set.Skeleton);
            m_Extraction.From(set);
        }

        /// <summary>Replaces the asset's features with those of a <c>.sfset.json</c> text.</summary>
        /// <exception cref="JsonException">The text is not a valid SF set.</exception>
        public void LoadJson(string json, string sourceName) => CopyFrom(SfSetJson.Read(json, sourceName));

        /// <summary>The features as Core's type (a fresh copy; changing it leaves the asset alone).</summary>
        /// <exception cref="InvalidOperationException">The asset is inconsistent (<see cref="IsValid"/> says how).</exception>
        public SecondaryFeatureSet ToFeatureSet()
        {
            if (!IsValid(out string message)) throw new InvalidOperationException($"Style feature set '{name}' is invalid: {message}.");
            int dofs = DofCount;
            var dofFeatures = new DofFeature[dofs];
            for (int d = 0; d < dofs; d++) dofFeatures[d] = new DofFeature(m_DofNames[d], m_DofWeights[d], m_DofOmegas[d]);
            var set = new SecondaryFeatureSet(m_FormatVersion)
            {
                Source =
                {
                    FrameRate = m_FrameRate,
                    FrameCount = m_FrameCount,
                    Travel = TravelDirections.TryParse(m_Travel, out TravelDirection travel) ? travel : TravelDirection.Forward,
                },
                Temporal =
                {
                    Ratio = m_Temporal,
                    LengthRatio = m_TemporalLength,
                    CycleRatio = m_HasTemporalCycle ? m_TemporalCycle : (double?)null,
                    RatioSource = SetModeWords.Temporal.ParseOr(m_TemporalSource, TemporalRatio.Length),
                    SpeedRatio = m_HasSpeedRatio ? m_SpeedRatio : (double?)null,
                },
                Dofs = dofFeatures,
                Timeline =
                {
                    Movement = FlatArrays.Unflatten(m_Movement, dofs == 0 ? 0 : m_Movement.Length / dofs, dofs),
                    Posture = FlatArrays.Unflatten(m_Posture, dofs == 0 ? 0 : m_Posture.Length / dofs, dofs),
                    PostureAverage = (double[])m_PostureAverage.Clone(),
                },
                Cycle = m_Cycle.ToCore(dofs),
                Residual = m_Residual.ToCore(),
                Skeleton = m_Skeleton.ToCore(),
            };
            m_Neutral.To(set);
            m_Extraction.To(set);
            return set;
        }

        /// <summary>The <c>.sfset.json</c> text of the features.</summary>
        /// <exception cref="InvalidOperationException">The asset is inconsistent.</exception>
        public string ToJson() => SfSetJson.Write(ToFeatureSet());

        /// <summary>Stores the reference neutral's foot contacts (per neutral frame at <see cref="FrameRate"/>); null clears them.</summary>
        public void SetNeutralContacts(FootContacts contacts)
        {
            if (contacts != null && Math.Abs(contacts.FrameRate - m_FrameRate) > 1e-9 * m_FrameRate)
                throw new ArgumentException($"Contacts are at {contacts.FrameRate} Hz; the set's analysis rate is {m_FrameRate} Hz.", nameof(contacts));
            m_Neutral.SetContacts(contacts);
        }

        /// <summary>The reference neutral's foot contacts, or null when none are stored.</summary>
        public FootContacts GetNeutralContacts() => m_Neutral.Contacts(m_FrameRate);

        /// <summary>True when the set came from BVH and its rotations are in BVH's right-handed frame (mirrored when bound to a generic rig).</summary>
        public bool IsBvhFrame => m_Skeleton.IsBvhFrame;

        /// <summary>
        /// The reference rotation (w, x, y, z) generic rotation DOFs of <paramref name="joint"/> are measured from;
        /// identity and false when the skeleton does not list the joint.
        /// </summary>
        public bool TryGetReferenceRotation(string joint, out double w, out double x, out double y, out double z) =>
            m_Skeleton.TryGetReference(joint, out w, out x, out y, out z);

        /// <summary>
        /// Checks the asset's structure: version, rates, ratios, DOF bindings, array sizes and finite values.
        /// </summary>
        /// <param name="message">Empty when valid; otherwise the first problem found, naming the field.</param>
        /// <returns>True when the set can be converted and played.</returns>
        public bool IsValid(out string message)
        {
            message = Check() ?? "";
            return message.Length == 0;
        }

        string Check()
        {
            if (m_Version < 1) return $"asset version {m_Version} is not valid";
            if (m_Version > CurrentVersion) return $"asset version {m_Version} is newer than this package reads (1..{CurrentVersion}); update Motion Style";
            if (!(m_FrameRate > 0) || double.IsInfinity(m_FrameRate)) return $"the analysis rate is {m_FrameRate} Hz; it must be positive";
            if (!(m_Temporal > 0) || double.IsInfinity(m_Temporal)) return $"the temporal ratio is {m_Temporal}; it must be positive";
            if (m_HasSpeedRatio && (!(m_SpeedRatio > 0) || double.IsInfinity(m_SpeedRatio))) return $"the speed ratio is {m_SpeedRatio}; it must be positive";
            int dofs = m_DofNames.Length;
            if (dofs == 0) return "the set has no DOFs";
            if (m_DofWeights.Length != dofs || m_DofOmegas.Length != dofs)
                return $"{dofs} DOF names, {m_DofWeights.Length} weights and {m_DofOmegas.Length} omegas; they must match";
            var seen = new HashSet<string>(StringComparer.Ordinal);
            for (int d = 0; d < dofs; d++)
            {
                if (string.IsNullOrEmpty(m_DofNames[d])) return $"DOF {d} has no name";
                if (!seen.Add(m_DofNames[d])) return $"DOF name '{m_DofNames[d]}' appears twice";
                if (!(m_DofWeights[d] >= 0) || double.IsInfinity(m_DofWeights[d])) return $"DOF '{m_DofNames[d]}' has weight {m_DofWeights[d]}; weights are finite and 0 or more";
            }
            // A compact gait set (from a version-2 file) holds no per-frame features: its cycle form is what plays.
            bool compact = m_Cycle.Present && m_Movement.Length == 0 && m_Posture.Length == 0;
            if (!compact && m_Movement.Length != m_FrameCount * dofs) return $"movement holds {m_Movement.Length} values, {m_FrameCount} frames x {dofs} DOFs need {m_FrameCount * dofs}";
            if (!compact && m_Posture.Length != m_FrameCount * dofs) return $"posture holds {m_Posture.Length} values, {m_FrameCount} frames x {dofs} DOFs need {m_FrameCount * dofs}";
            if (m_PostureAverage.Length != dofs) return $"the posture average holds {m_PostureAverage.Length} values for {dofs} DOFs";
            if (m_FrameCount < 2 && !m_Cycle.Present) return $"the set has {m_FrameCount} frame(s) and no cycle form; nothing to play";
            int bad = AssetChecks.FirstNonFinite(m_Movement);
            if (bad >= 0) return $"movement value at frame {bad / dofs}, DOF '{m_DofNames[bad % dofs]}' is not finite";
            bad = AssetChecks.FirstNonFinite(m_Posture);
            if (bad >= 0) return $"posture value at frame {bad / dofs}, DOF '{m_DofNames[bad % dofs]}' is not finite";
            return m_Cycle.Check(dofs) ?? m_Residual.Check(dofs, m_Cycle.Present) ?? m_Neutral.Check(dofs, m_FrameCount) ?? m_Skeleton.Check() ?? m_Extraction.Check();
        }

        void OnEnable()
        {
            // Migration point: an older layout would be upgraded here, field by field, then stamped current.
            if (m_Version < CurrentVersion && m_Version >= 1) m_Version = CurrentVersion;
        }
    }
}
