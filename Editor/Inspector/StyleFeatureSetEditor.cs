using System;
using System.Collections.Generic;
using System.IO;
using MotionStyle.Authoring.AssetWriting;
using MotionStyle.Authoring.Files;
using MotionStyle.Authoring.Reports;
using MotionStyle.Core.Features;
using UnityEditor;
using UnityEngine;
using Content = MotionStyle.Editor.MotionStyleContent;

namespace MotionStyle.Editor
{
    /// <summary>
    /// Inspector of <see cref="StyleFeatureSet"/>: a summary (source, neutral and score, temporal ratio, DOFs, omega
    /// range, cycle form), validation messages, a small preview of one DOF's posture and movement, the stored scalars,
    /// and export to <c>.sfset</c>. The features are read through Core's type, converted once per change.
    /// </summary>
    [CustomEditor(typeof(StyleFeatureSet))]
    public sealed class StyleFeatureSetEditor : UnityEditor.Editor
    {
        SerializedProperty m_FrameRate, m_FrameCount, m_Temporal, m_TemporalSource;
        SecondaryFeatureSet m_Set;
        string m_InvalidMessage;
        readonly List<string> m_Summary = new List<string>();
        readonly List<ValidationMessage> m_Messages = new List<ValidationMessage>();
        int m_Dof;
        int m_CurvesDof = -1;
        PreviewCurve m_Posture, m_Movement;

        void OnEnable()
        {
            m_FrameRate = serializedObject.FindProperty("m_FrameRate");
            m_FrameCount = serializedObject.FindProperty("m_FrameCount");
            m_Temporal = serializedObject.FindProperty("m_Temporal");
            m_TemporalSource = serializedObject.FindProperty("m_TemporalSource");
            Refresh();
        }

        /// <inheritdoc/>
        public override void OnInspectorGUI()
        {
            if (serializedObject.UpdateIfRequiredOrScript()) Refresh();

            EditorGUILayout.LabelField(Content.InspectorSummary, EditorStyles.boldLabel);
            if (m_Set == null)
            {
                EditorGUILayout.HelpBox(m_InvalidMessage, MessageType.Error);
                return;
            }
            foreach (string line in m_Summary) EditorGUILayout.LabelField(line, EditorStyles.wordWrappedLabel);
            foreach (ValidationMessage m in m_Messages)
                EditorGUILayout.HelpBox(m.Text, m.Severity == Severity.Error ? MessageType.Error : m.Severity == Severity.Warning ? MessageType.Warning : MessageType.Info);

            if (m_Set.DofCount > 0 && m_Set.Source.FrameCount > 1)
            {
                EditorGUILayout.Space();
                EditorGUILayout.LabelField(Content.InspectorPreview, EditorStyles.boldLabel);
                var names = new string[m_Set.DofCount];
                for (int d = 0; d < names.Length; d++) names[d] = m_Set.Dofs[d].Name;
                m_Dof = EditorGUILayout.Popup(Content.PreviewDof, Math.Max(0, Math.Min(m_Dof, names.Length - 1)), names);
                if (m_Dof != m_CurvesDof) BuildCurves();
                EditorGUILayout.CurveField(Content.PostureCurve, m_Posture.Curve, Content.FeatureColor, m_Posture.Range(), GUILayout.Height(40));
                EditorGUILayout.CurveField(Content.MovementCurve, m_Movement.Curve, Content.FeatureColor, m_Movement.Range(), GUILayout.Height(40));
            }

            EditorGUILayout.Space();
            EditorGUILayout.LabelField(Content.StoredValues, EditorStyles.boldLabel);
            using (new EditorGUI.DisabledScope(true))
            {
                // The features are extraction results: shown, not edited (re-extract to change them).
                foreach (SerializedProperty p in new[] { m_Temporal, m_TemporalSource, m_FrameRate, m_FrameCount })
                    if (p != null) EditorGUILayout.PropertyField(p);
            }
            // The file panel is modal: opened inside the layout pass it breaks the Inspector's layout groups
            // ("EndLayoutGroup: BeginLayoutGroup must be called first"), so it opens once this GUI pass is over.
            if (GUILayout.Button(Content.ExportJson))
            {
                var asset = (StyleFeatureSet)target;
                EditorApplication.delayCall += () => Export(asset);
            }
        }

        void Refresh()
        {
            var asset = (StyleFeatureSet)target;
            m_Summary.Clear();
            m_Messages.Clear();
            m_CurvesDof = -1;
            if (asset == null || !asset.IsValid(out m_InvalidMessage))
            {
                m_Set = null;
                if (asset == null) m_InvalidMessage = "No asset.";
                return;
            }
            m_Set = asset.ToFeatureSet();
            m_Summary.AddRange(SfSetReport.Summarize(m_Set));
            m_Messages.AddRange(SfSetReport.Validate(m_Set));
        }

        void BuildCurves()
        {
            m_CurvesDof = m_Dof;
            double dt = 1 / m_Set.Source.FrameRate;
            // A compact gait set holds only its cycle form: preview one cycle over phase 0..1 instead of the clip's frames.
            bool cycleOnly = m_Set.Timeline.Movement.Length == 0 && m_Set.Cycle != null && m_Set.Cycle.Samples > 0;
            double[][] posture = cycleOnly ? m_Set.Cycle.Posture : m_Set.Timeline.Posture, movement = cycleOnly ? m_Set.Cycle.Movement : m_Set.Timeline.Movement;
            if (cycleOnly) dt = 1.0 / m_Set.Cycle.Samples;
            m_Posture = PreviewCurve.Uniform(CurvePreview.Column(posture, m_Dof), 0, dt);
            m_Movement = PreviewCurve.Uniform(CurvePreview.Column(movement, m_Dof), 0, dt);
        }

        static void Export(StyleFeatureSet asset)
        {
            if (asset == null) return; // deleted before the panel opened
            string path = EditorUtility.SaveFilePanel(Content.ExportJson.text, "", AssetNaming.SanitizeFileName(AssetNaming.StyleNameOf(asset.name)) + AssetNaming.StyleSetFileExtension, "sfset");
            if (string.IsNullOrEmpty(path)) return;
            try
            {
                File.WriteAllText(path, SfSetWriter.Write(asset.ToFeatureSet()));
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException || e is InvalidOperationException)
            {
                EditorUtility.DisplayDialog(Content.ProgressTitle, e.Message, "OK");
            }
        }
    }
}
