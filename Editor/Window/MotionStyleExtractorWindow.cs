using System;
using System.Collections.Generic;
using MotionStyle.Authoring.AssetWriting;
using MotionStyle.Authoring.Options;
using MotionStyle.Authoring.Reports;
using MotionStyle.Core.Features;
using UnityEditor;
using UnityEngine;
using Content = MotionStyle.Editor.MotionStyleContent;
using Object = UnityEngine.Object;
using MotionStyle.Core.Dofs;

namespace MotionStyle.Editor
{
    /// <summary>
    /// Window > Animation > Motion Style Extractor: pick stylistic clips and a neutral library, see what the method finds
    /// (chosen neutral, every candidate's score, J(omega), temporal ratio, movement and posture of a DOF), and write
    /// SF set assets, one per clip or a whole folder; bake a styled clip. The window's state is serialized (and undoable)
    /// through its own SerializedObject; the work is done by <see cref="ClipExtraction"/>, <see cref="BatchConverter"/>
    /// and <see cref="StyledClipBaker"/>.
    /// </summary>
    public sealed partial class MotionStyleExtractorWindow : EditorWindow
    {
        enum Action { None, Analyze, Extract, ConvertFolder, Bake }

        // Inputs
        [SerializeField] List<AnimationClip> m_StyleClips = new List<AnimationClip>();
        [SerializeField] List<AnimationClip> m_NeutralClips = new List<AnimationClip>();
        [SerializeField] DefaultAsset m_NeutralFolder = null;
        // Options
        [SerializeField] RigType m_Rig = RigType.Auto;
        [SerializeField] GenericReference m_GenericReference = GenericReference.Neutral;
        [SerializeField] float[] m_Weights = Array.Empty<float>();
        [SerializeField] bool m_IncludeRootHeight = true;
        [SerializeField, Range(10, 1000)] float m_AnalysisRate = 60;
        [SerializeField] OmegaMode m_OmegaMode = OmegaMode.PerDof;
        [SerializeField] float m_OmegaMin = 0.5f;
        [SerializeField] float m_OmegaMax = 15f;
        [SerializeField] float m_OmegaStep = 0.25f;
        [SerializeField] AlignmentMode m_Alignment = AlignmentMode.Auto;
        [SerializeField] bool m_CotwAuto = true;
        [SerializeField] int m_CotwSegment = 30;
        [SerializeField] int m_CotwSlack = 6;
        [SerializeField] string m_OutputFolder = "Assets/Motion Styles";
        // Every extraction option of the one surface (ExtractionChoices.All, the CLI's), as words; empty keeps the default.
        [SerializeField] bool m_Advanced;
        [SerializeField] string[] m_AdvancedWords = Array.Empty<string>();
        // Analysis view
        [SerializeField] int m_AnalyzedClip = 0;
        [SerializeField] int m_PreviewDof = 0;
        // Bake
        [SerializeField] StyleFeatureSet m_BakeSet = null;
        [SerializeField] AnimationClip m_BakeTarget = null;
        [SerializeField, Range(0, 3)] float m_BakeWeight = 1;
        [SerializeField] bool m_FootCorrection = true;
        [SerializeField] string m_BakeFolder = "Assets/Motion Styles/Baked";
        // Batch
        [SerializeField] DefaultAsset m_BatchStyleFolder = null;
        [SerializeField] bool m_Recursive = true;
        [SerializeField] bool m_Overwrite = false;
        [SerializeField] Vector2 m_Scroll;

        SerializedObject m_Serialized;
        SerializedProperty m_StyleClipsProperty, m_NeutralClipsProperty, m_NeutralFolderProperty, m_RigProperty, m_GenericReferenceProperty,
            m_WeightsProperty, m_IncludeRootHeightProperty, m_AnalysisRateProperty, m_OmegaModeProperty, m_OmegaMinProperty, m_OmegaMaxProperty,
            m_OmegaStepProperty, m_AlignmentProperty, m_CotwAutoProperty, m_CotwSegmentProperty, m_CotwSlackProperty, m_OutputFolderProperty,
            m_AnalyzedClipProperty, m_PreviewDofProperty, m_BakeSetProperty, m_BakeTargetProperty, m_BakeWeightProperty, m_FootCorrectionProperty,
            m_BakeFolderProperty, m_BatchStyleFolderProperty, m_RecursiveProperty, m_OverwriteProperty;

        // Not serialized: results of the last action.
        ClipExtractionResult m_Analysis;
        readonly List<ValidationMessage> m_Messages = new List<ValidationMessage>();
        BatchSummary m_LastBatch;
        string m_Status;
        MessageType m_StatusType;
        Action m_Pending;
        int m_CurvesDof = -1;
        PreviewCurve m_J, m_JSeq, m_Y, m_Approx, m_Neutral, m_Movement, m_Posture;

        /// <summary>Opens the window.</summary>
        [MenuItem(Content.MenuPath)]
        public static void Open()
        {
            var window = GetWindow<MotionStyleExtractorWindow>(Content.WindowTitle);
            window.minSize = new Vector2(380, 420);
            window.Show();
        }

        void OnEnable()
        {
            if (m_Weights == null || m_Weights.Length != BodyPartWeights.PartCount) m_Weights = ToFloats(BodyPartWeights.Gait().ToArray());
            m_Serialized = new SerializedObject(this);
            m_StyleClipsProperty = m_Serialized.FindProperty(nameof(m_StyleClips));
            m_NeutralClipsProperty = m_Serialized.FindProperty(nameof(m_NeutralClips));
            m_NeutralFolderProperty = m_Serialized.FindProperty(nameof(m_NeutralFolder));
            m_RigProperty = m_Serialized.FindProperty(nameof(m_Rig));
            m_GenericReferenceProperty = m_Serialized.FindProperty(nameof(m_GenericReference));
            m_WeightsProperty = m_Serialized.FindProperty(nameof(m_Weights));
            m_IncludeRootHeightProperty = m_Serialized.FindProperty(nameof(m_IncludeRootHeight));
            m_AnalysisRateProperty = m_Serialized.FindProperty(nameof(m_AnalysisRate));
            m_OmegaModeProperty = m_Serialized.FindProperty(nameof(m_OmegaMode));
            m_OmegaMinProperty = m_Serialized.FindProperty(nameof(m_OmegaMin));
            m_OmegaMaxProperty = m_Serialized.FindProperty(nameof(m_OmegaMax));
            m_OmegaStepProperty = m_Serialized.FindProperty(nameof(m_OmegaStep));
            m_AlignmentProperty = m_Serialized.FindProperty(nameof(m_Alignment));
            m_CotwAutoProperty = m_Serialized.FindProperty(nameof(m_CotwAuto));
            m_CotwSegmentProperty = m_Serialized.FindProperty(nameof(m_CotwSegment));
            m_CotwSlackProperty = m_Serialized.FindProperty(nameof(m_CotwSlack));
            m_OutputFolderProperty = m_Serialized.FindProperty(nameof(m_OutputFolder));
            m_AnalyzedClipProperty = m_Serialized.FindProperty(nameof(m_AnalyzedClip));
            m_PreviewDofProperty = m_Serialized.FindProperty(nameof(m_PreviewDof));
            m_BakeSetProperty = m_Serialized.FindProperty(nameof(m_BakeSet));
            m_BakeTargetProperty = m_Serialized.FindProperty(nameof(m_BakeTarget));
            m_BakeWeightProperty = m_Serialized.FindProperty(nameof(m_BakeWeight));
            m_FootCorrectionProperty = m_Serialized.FindProperty(nameof(m_FootCorrection));
            m_BakeFolderProperty = m_Serialized.FindProperty(nameof(m_BakeFolder));
            m_BatchStyleFolderProperty = m_Serialized.FindProperty(nameof(m_BatchStyleFolder));
            m_RecursiveProperty = m_Serialized.FindProperty(nameof(m_Recursive));
            m_OverwriteProperty = m_Serialized.FindProperty(nameof(m_Overwrite));
            titleContent = new GUIContent(Content.WindowTitle);
        }

        void OnGUI()
        {
            m_Serialized.Update();
            m_Scroll = EditorGUILayout.BeginScrollView(m_Scroll);
            DrawStyleClips();
            DrawNeutralLibrary();
            DrawOptions();
            DrawActions();
            DrawAnalysis();
            DrawBake();
            DrawBatch();
            EditorGUILayout.EndScrollView();
            m_Serialized.ApplyModifiedProperties();

            // Long work runs after the settings are applied, outside the layout pass.
            Action pending = m_Pending;
            m_Pending = Action.None;
            if (pending != Action.None) Run(pending);
        }

        // ------------------------------------------------------------------ drawing

        void DrawStyleClips()
        {
            EditorGUILayout.LabelField(Content.StyleClipsHeader, EditorStyles.boldLabel);
            DropArea(m_StyleClipsProperty);
            ClipListButtons(m_StyleClipsProperty);
            EditorGUILayout.PropertyField(m_StyleClipsProperty, Content.StyleClips, true);
            if (m_StyleClips.Count == 0) EditorGUILayout.HelpBox(Content.NoStyleClips, MessageType.Info);
        }

        void DrawNeutralLibrary()
        {
            EditorGUILayout.Space();
            EditorGUILayout.LabelField(Content.NeutralHeader, EditorStyles.boldLabel);
            EditorGUILayout.ObjectField(m_NeutralFolderProperty, typeof(DefaultAsset), Content.NeutralFolder);
            if (m_NeutralFolder != null && !IsFolder(m_NeutralFolder)) EditorGUILayout.HelpBox(Content.NotAFolder, MessageType.Warning);
            DropArea(m_NeutralClipsProperty);
            ClipListButtons(m_NeutralClipsProperty);
            EditorGUILayout.PropertyField(m_NeutralClipsProperty, Content.NeutralClips, true);
        }

        // All 15 extraction options by their CLI names (tooltips: the CLI's help); a word given here overrides the fields above.
        void DrawAdvanced()
        {
            m_Advanced = EditorGUILayout.Foldout(m_Advanced, new GUIContent("Advanced: every extraction option (as the CLI names them)"), true);
            if (!m_Advanced) return;
            if (m_AdvancedWords.Length != ExtractionChoices.All.Count) Array.Resize(ref m_AdvancedWords, ExtractionChoices.All.Count);
            EditorGUI.indentLevel++;
            for (int i = 0; i < m_AdvancedWords.Length; i++)
            {
                ExtractionOption o = ExtractionChoices.All[i];
                m_AdvancedWords[i] = EditorGUILayout.TextField(new GUIContent(o.CliName, o.Help), m_AdvancedWords[i] ?? "");
            }
            EditorGUI.indentLevel--;
        }

        void DrawOptions()
        {
            EditorGUILayout.Space();
            EditorGUILayout.LabelField(Content.OptionsHeader, EditorStyles.boldLabel);
            EditorGUILayout.PropertyField(m_RigProperty, Content.Rig);
            EditorGUILayout.PropertyField(m_GenericReferenceProperty, Content.GenericReference);
            EditorGUILayout.PropertyField(m_IncludeRootHeightProperty, Content.IncludeRootHeight);
            EditorGUILayout.PropertyField(m_AnalysisRateProperty, Content.AnalysisRate);
            EditorGUILayout.PropertyField(m_OmegaModeProperty, Content.OmegaMode);
            EditorGUILayout.PropertyField(m_OmegaMinProperty, Content.OmegaMin);
            EditorGUILayout.PropertyField(m_OmegaMaxProperty, Content.OmegaMax);
            EditorGUILayout.PropertyField(m_OmegaStepProperty, Content.OmegaStep);
            EditorGUILayout.PropertyField(m_AlignmentProperty, Content.Alignment);
            EditorGUILayout.PropertyField(m_CotwAutoProperty, Content.CotwAuto);
            using (new EditorGUI.DisabledScope(m_CotwAutoProperty.boolValue))
            {
                EditorGUILayout.PropertyField(m_CotwSegmentProperty, Content.CotwSegment);
                EditorGUILayout.PropertyField(m_CotwSlackProperty, Content.CotwSlack);
            }
            DrawAdvanced();
            EditorGUILayout.PropertyField(m_OutputFolderProperty, Content.OutputFolder);
            if (!AssetNaming.IsUnderAssets(m_OutputFolderProperty.stringValue)) EditorGUILayout.HelpBox(Content.OutputNotUnderAssets, MessageType.Warning);

            EditorGUILayout.Space();
            EditorGUILayout.LabelField(Content.WeightsHeader, EditorStyles.boldLabel);
            EditorGUILayout.BeginHorizontal();
            if (GUILayout.Button(Content.GaitPreset)) SetWeights(BodyPartWeights.Gait());
            if (GUILayout.Button(Content.UniformPreset)) SetWeights(BodyPartWeights.Uniform());
            EditorGUILayout.EndHorizontal();
            if (m_WeightsProperty.arraySize != BodyPartWeights.PartCount) SetWeights(BodyPartWeights.Gait());
            GUIContent[] labels = Content.PartLabels;
            for (int i = 0; i < BodyPartWeights.PartCount; i++)
            {
                SerializedProperty w = m_WeightsProperty.GetArrayElementAtIndex(i);
                EditorGUILayout.PropertyField(w, labels[i]);
                if (!(w.floatValue >= 0)) w.floatValue = 0; // clamp: weights are never negative
                if (w.floatValue > BodyPartWeights.MaxWeight) w.floatValue = (float)BodyPartWeights.MaxWeight;
            }
        }

        void DrawActions()
        {
            EditorGUILayout.Space();
            bool hasInputs = m_StyleClips.Count > 0 && HasNeutrals();
            if (m_StyleClips.Count > 1)
            {
                var names = new string[m_StyleClips.Count];
                for (int i = 0; i < names.Length; i++) names[i] = m_StyleClips[i] != null ? m_StyleClips[i].name : "(missing)";
                m_AnalyzedClipProperty.intValue = EditorGUILayout.Popup(Content.AnalyzedClip, Clamp(m_AnalyzedClipProperty.intValue, names.Length), names);
            }
            if (m_StyleClips.Count > 0 && !HasNeutrals()) EditorGUILayout.HelpBox(Content.NoNeutrals, MessageType.Info);
            EditorGUILayout.BeginHorizontal();
            using (new EditorGUI.DisabledScope(!hasInputs))
            {
                if (GUILayout.Button(Content.Analyze)) m_Pending = Action.Analyze;
                if (GUILayout.Button(Content.Extract)) m_Pending = Action.Extract;
            }
            EditorGUILayout.EndHorizontal();
            if (!string.IsNullOrEmpty(m_Status)) EditorGUILayout.HelpBox(m_Status, m_StatusType);
        }

        void DrawAnalysis()
        {
            EditorGUILayout.Space();
            EditorGUILayout.LabelField(Content.AnalysisHeader, EditorStyles.boldLabel);
            if (m_Analysis == null)
            {
                EditorGUILayout.HelpBox(Content.NothingAnalyzed, MessageType.None);
                return;
            }
            SecondaryFeatureSet set = m_Analysis.Set;
            EditorGUILayout.LabelField(Content.ChosenNeutral, new GUIContent(set.Neutral.Name));
            EditorGUILayout.LabelField(Content.Temporal, new GUIContent(string.Format("{0:0.000} ({1})", set.Temporal.Ratio, OptionChoices.Word(set.Temporal.RatioSource))));
            EditorGUILayout.LabelField(Content.Elapsed, new GUIContent(string.Format("{0:0} ms ({1} alignment)", m_Analysis.ElapsedMs, OptionChoices.Word(set.Settings.Alignment))));
            EditorGUILayout.LabelField(Content.Candidates, EditorStyles.miniLabel);
            EditorGUI.indentLevel++;
            foreach (NeutralScore s in SfSetReport.RankedCandidates(set))
                EditorGUILayout.LabelField(new GUIContent(s.Neutral), new GUIContent(s.Score.ToString("0.000") + (s.Neutral == set.Neutral.Name ? "  (chosen)" : "")));
            EditorGUI.indentLevel--;
            foreach (ValidationMessage m in m_Messages) EditorGUILayout.HelpBox(m.Text, ToMessageType(m.Severity));

            string[] dofs = m_Analysis.Result.Style.Names;
            if (dofs.Length == 0) return;
            int dof = Clamp(m_PreviewDofProperty.intValue, dofs.Length);
            dof = EditorGUILayout.Popup(Content.PreviewDof, dof, dofs);
            m_PreviewDofProperty.intValue = dof;
            if (dof != m_CurvesDof) BuildCurves(dof);

            if (m_J != null)
            {
                Curve(Content.JCurve, m_J, Content.JColor, m_J.Range(-1, 1));
                Curve(Content.JSeqCurve, m_JSeq, Content.JColor, m_JSeq.Range(-1, 1));
            }
            else EditorGUILayout.HelpBox(Content.CurvesUnavailable, MessageType.None);
            double min = Math.Min(m_Y.MinY, Math.Min(m_Approx.MinY, m_Neutral.MinY));
            double max = Math.Max(m_Y.MaxY, Math.Max(m_Approx.MaxY, m_Neutral.MaxY));
            Curve(Content.StyleCurve, m_Y, Content.StyleColor, m_Y.Range(min, max));
            Curve(Content.ApproxCurve, m_Approx, Content.ApproxColor, m_Approx.Range(min, max));
            Curve(Content.NeutralCurve, m_Neutral, Content.NeutralColor, m_Neutral.Range(min, max));
            Curve(Content.MovementCurve, m_Movement, Content.FeatureColor, m_Movement.Range());
            Curve(Content.PostureCurve, m_Posture, Content.FeatureColor, m_Posture.Range());
        }

        void DrawBake()
        {
            EditorGUILayout.Space();
            EditorGUILayout.LabelField(Content.BakeHeader, EditorStyles.boldLabel);
            EditorGUILayout.ObjectField(m_BakeSetProperty, typeof(StyleFeatureSet), Content.BakeSet);
            EditorGUILayout.ObjectField(m_BakeTargetProperty, typeof(AnimationClip), Content.BakeTarget);
            EditorGUILayout.Slider(m_BakeWeightProperty, 0, 3, Content.BakeWeight);
            EditorGUILayout.PropertyField(m_FootCorrectionProperty, Content.FootCorrection);
            EditorGUILayout.PropertyField(m_BakeFolderProperty, Content.BakeFolder);
            bool hasSet = m_BakeSetProperty.objectReferenceValue != null || m_Analysis != null;
            using (new EditorGUI.DisabledScope(!hasSet || m_BakeTargetProperty.objectReferenceValue == null || !AssetNaming.IsUnderAssets(m_BakeFolderProperty.stringValue)))
                if (GUILayout.Button(Content.Bake)) m_Pending = Action.Bake;
        }

        void DrawBatch()
        {
            EditorGUILayout.Space();
            EditorGUILayout.LabelField(Content.BatchHeader, EditorStyles.boldLabel);
            EditorGUILayout.ObjectField(m_BatchStyleFolderProperty, typeof(DefaultAsset), Content.BatchStyleFolder);
            EditorGUILayout.PropertyField(m_RecursiveProperty, Content.Recursive);
            EditorGUILayout.PropertyField(m_OverwriteProperty, Content.Overwrite);
            bool ok = m_BatchStyleFolder != null && IsFolder(m_BatchStyleFolder) && HasNeutrals();
            using (new EditorGUI.DisabledScope(!ok))
                if (GUILayout.Button(Content.Convert)) m_Pending = Action.ConvertFolder;
            if (m_LastBatch == null) return;
            EditorGUILayout.HelpBox(m_LastBatch.Headline(), m_LastBatch.ExitCode == BatchSummary.ExitSuccess ? MessageType.Info : MessageType.Warning);
            foreach (BatchEntry e in m_LastBatch.Entries)
                EditorGUILayout.LabelField(new GUIContent(e.Clip, e.Source),
                    new GUIContent(e.Succeeded ? string.Format("{0} (G {1:0.000}), temporal {2:0.000}, {3:0} ms", e.Neutral, e.Score, e.Temporal, e.ElapsedMs) : "FAILED: " + e.Error,
                        e.Succeeded ? e.Output : e.Error));
            foreach (string g in m_LastBatch.GeneralErrors) EditorGUILayout.HelpBox(g, MessageType.Warning);
            if (GUILayout.Button(Content.CopySummary)) EditorGUIUtility.systemCopyBuffer = m_LastBatch.ToMarkdown();
        }
    }
}
