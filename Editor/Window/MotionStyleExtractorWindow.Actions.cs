using System;
using System.Collections.Generic;
using MotionStyle.Authoring.Extraction;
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
    // The window's actions (analyze, extract, convert, bake) and helpers; drawing is in MotionStyleExtractorWindow.cs.
    public sealed partial class MotionStyleExtractorWindow
    {
        // ------------------------------------------------------------------ actions

        void Run(Action action)
        {
            try
            {
                switch (action)
                {
                    case Action.Analyze: Analyze(); break;
                    case Action.Extract: Convert(useFolder: false); break;
                    case Action.ConvertFolder: Convert(useFolder: true); break;
                    case Action.Bake: Bake(); break;
                }
            }
            catch (OperationCanceledException)
            {
                SetStatus(Content.Cancelled, MessageType.Info);
            }
            catch (Exception e) when (e is ArgumentException || e is MotionDataException || e is InvalidOperationException || e is FormatException)
            {
                SetStatus(e.Message, MessageType.Error);
            }
            finally
            {
                EditorUtility.ClearProgressBar();
                Repaint();
            }
        }

        void Analyze()
        {
            AnimationClip clip = m_StyleClips[Clamp(m_AnalyzedClip, m_StyleClips.Count)];
            if (clip == null) throw new ArgumentException("The analyzed clip slot is empty.");
            var errors = new List<string>();
            SampledNeutrals library = SampledNeutrals.Sample(NeutralClips(), Settings(), errors, Progress);
            Progress("Extracting " + clip.name, 0.9f);
            m_Analysis = ClipExtraction.Extract(clip, library);
            m_Messages.Clear();
            foreach (string e in errors) m_Messages.Add(new ValidationMessage(Severity.Warning, e));
            foreach (string n in m_Analysis.Notes) m_Messages.Add(new ValidationMessage(Severity.Info, n));
            m_Messages.AddRange(SfSetReport.Validate(m_Analysis.Set));
            m_CurvesDof = -1;
            SetStatus($"Analyzed '{clip.name}': neutral '{m_Analysis.Set.Neutral.Name}', temporal {m_Analysis.Set.Temporal.Ratio:0.000}.", MessageType.Info);
        }

        void Convert(bool useFolder)
        {
            var request = new BatchRequest
            {
                NeutralFolder = m_NeutralFolder != null && IsFolder(m_NeutralFolder) ? AssetDatabase.GetAssetPath(m_NeutralFolder) : null,
                OutputFolder = m_OutputFolder,
                Recursive = m_Recursive,
                Overwrite = useFolder && m_Overwrite,
                RegisterUndo = true,
                Settings = Settings(),
            };
            foreach (AnimationClip c in m_NeutralClips) if (c != null) request.NeutralClips.Add(c);
            if (useFolder) request.StyleFolder = AssetDatabase.GetAssetPath(m_BatchStyleFolder);
            else foreach (AnimationClip c in m_StyleClips) if (c != null) request.StyleClips.Add(c);
            if (request.Overwrite && !EditorUtility.DisplayDialog(Content.ProgressTitle,
                    "Assets of the same name in '" + m_OutputFolder + "' will be updated in place. Continue?", "Overwrite", "Cancel"))
                return;

            Undo.IncrementCurrentGroup();
            int group = Undo.GetCurrentGroup();
            Undo.SetCurrentGroupName(Content.UndoExtract);
            m_LastBatch = BatchConverter.Convert(request, Progress);
            Undo.CollapseUndoOperations(group);
            SetStatus(m_LastBatch.Headline(), m_LastBatch.ExitCode == BatchSummary.ExitSuccess ? MessageType.Info : MessageType.Warning);
            var written = new List<Object>();
            foreach (BatchEntry e in m_LastBatch.Entries)
                if (e.Output != null) written.Add(AssetDatabase.LoadMainAssetAtPath(e.Output));
            if (written.Count > 0) Selection.objects = written.ToArray();
        }

        void Bake()
        {
            SecondaryFeatureSet set;
            string styleName;
            var bakeSet = (StyleFeatureSet)m_BakeSetProperty.objectReferenceValue;
            if (bakeSet != null) { set = bakeSet.ToFeatureSet(); styleName = bakeSet.name; }
            else { set = m_Analysis.Set; styleName = m_Analysis.Set.Source.StyleClip; }
            var report = new StyledClipReport();
            var settings = new StyledClipSettings { Weight = m_BakeWeight, FootCorrection = m_FootCorrection, Weights = Weights() };
            Progress("Baking " + m_BakeTarget.name, 0.5f);
            AnimationClip clip = StyledClipBaker.BakeToAsset(set, styleName, m_BakeTarget, settings, m_BakeFolder, report);
            EditorGUIUtility.PingObject(clip);
            SetStatus($"Baked '{AssetDatabase.GetAssetPath(clip)}' ({OptionChoices.Word(report.Alignment)}, x{report.TimeScale:0.00} duration). " + string.Join(" ", report.Notes), MessageType.Info);
        }

        // ------------------------------------------------------------------ helpers

        static bool Progress(string message, float fraction) => EditorUtility.DisplayCancelableProgressBar(Content.ProgressTitle, message, fraction);

        ExtractorSettings Settings()
        {
            ExtractorSettings settings = FieldSettings();
            for (int i = 0; i < m_AdvancedWords.Length && i < ExtractionChoices.All.Count; i++)
                if (!string.IsNullOrWhiteSpace(m_AdvancedWords[i])) settings.Choices[ExtractionChoices.All[i].Key] = m_AdvancedWords[i];
            return settings;
        }

        ExtractorSettings FieldSettings() => new ExtractorSettings
        {
            Rig = m_Rig,
            GenericReference = m_GenericReference,
            Weights = Weights(),
            IncludeRootHeight = m_IncludeRootHeight,
            AnalysisRateHz = m_AnalysisRate,
            OmegaMode = m_OmegaMode,
            OmegaMinHz = m_OmegaMin,
            OmegaMaxHz = m_OmegaMax,
            OmegaStepHz = m_OmegaStep,
            Alignment = m_Alignment,
            CotwSegmentFrames = m_CotwAuto ? (int?)null : m_CotwSegment,
            CotwSlackFrames = m_CotwAuto ? (int?)null : m_CotwSlack,
        };

        BodyPartWeights Weights()
        {
            var w = new double[BodyPartWeights.PartCount];
            for (int i = 0; i < w.Length && i < m_Weights.Length; i++) w[i] = m_Weights[i];
            return BodyPartWeights.FromArray(w);
        }

        List<AnimationClip> NeutralClips()
        {
            var clips = new List<AnimationClip>();
            foreach (AnimationClip c in m_NeutralClips) if (c != null && !clips.Contains(c)) clips.Add(c);
            if (m_NeutralFolder != null && IsFolder(m_NeutralFolder))
                foreach (AnimationClip c in ClipAssets.InFolder(AssetDatabase.GetAssetPath(m_NeutralFolder), true))
                    if (!clips.Contains(c)) clips.Add(c);
            clips.RemoveAll(m_StyleClips.Contains);
            return clips;
        }

        bool HasNeutrals() => m_NeutralClips.Exists(c => c != null) || m_NeutralFolder != null && IsFolder(m_NeutralFolder);

        static bool IsFolder(Object asset) => asset != null && AssetDatabase.IsValidFolder(AssetDatabase.GetAssetPath(asset));

        void SetWeights(BodyPartWeights weights)
        {
            double[] w = weights.ToArray();
            m_WeightsProperty.arraySize = w.Length;
            for (int i = 0; i < w.Length; i++) m_WeightsProperty.GetArrayElementAtIndex(i).floatValue = (float)w[i];
        }

        void DropArea(SerializedProperty list)
        {
            Rect area = GUILayoutUtility.GetRect(0, 32, GUILayout.ExpandWidth(true));
            GUI.Box(area, Content.DropArea);
            Event e = Event.current;
            if ((e.type != EventType.DragUpdated && e.type != EventType.DragPerform) || !area.Contains(e.mousePosition)) return;
            DragAndDrop.visualMode = DragAndDropVisualMode.Copy;
            if (e.type == EventType.DragPerform)
            {
                DragAndDrop.AcceptDrag();
                AddClips(list, ClipAssets.FromObjects(DragAndDrop.objectReferences));
            }
            e.Use();
        }

        void ClipListButtons(SerializedProperty list)
        {
            EditorGUILayout.BeginHorizontal();
            if (GUILayout.Button(Content.AddSelection)) AddClips(list, ClipAssets.FromObjects(Selection.objects));
            if (GUILayout.Button(Content.Clear, GUILayout.Width(60))) list.ClearArray();
            EditorGUILayout.EndHorizontal();
        }

        static void AddClips(SerializedProperty list, List<AnimationClip> clips)
        {
            foreach (AnimationClip clip in clips)
            {
                bool present = false;
                for (int i = 0; i < list.arraySize && !present; i++) present = list.GetArrayElementAtIndex(i).objectReferenceValue == clip;
                if (present) continue;
                int at = list.arraySize;
                list.InsertArrayElementAtIndex(at);
                list.GetArrayElementAtIndex(at).objectReferenceValue = clip;
            }
        }

        void BuildCurves(int dof)
        {
            m_CurvesDof = dof;
            ExtractionResult r = m_Analysis.Result;
            SecondaryFeatureSet set = r.Set;
            double dt = 1 / set.Source.FrameRate;
            m_Y = PreviewCurve.Uniform(r.Style.Signals[dof], 0, dt);
            m_Approx = PreviewCurve.Uniform(r.Approximation.Signals[dof], 0, dt);
            m_Neutral = PreviewCurve.Uniform(r.WarpedNeutral.Signals[dof], 0, dt);
            m_Movement = PreviewCurve.Uniform(CurvePreview.Column(set.Timeline.Movement, dof), 0, dt);
            m_Posture = PreviewCurve.Uniform(CurvePreview.Column(set.Timeline.Posture, dof), 0, dt);
            OmegaCurves omega = set.Omega;
            if (omega != null && omega.OmegaHz.Length > 1 && dof < omega.J.Length)
            {
                m_J = PreviewCurve.Points(omega.OmegaHz, omega.J[dof]);
                m_JSeq = PreviewCurve.Points(omega.OmegaHz, omega.JSeq);
            }
            else m_J = m_JSeq = null;
        }

        static void Curve(GUIContent label, PreviewCurve curve, Color color, Rect range) =>
            EditorGUILayout.CurveField(label, curve.Curve, color, range, GUILayout.Height(48));

        void SetStatus(string message, MessageType type)
        {
            m_Status = message;
            m_StatusType = type;
        }

        static int Clamp(int index, int count) => Math.Max(0, Math.Min(index, count - 1));

        static MessageType ToMessageType(Severity s) => s == Severity.Error ? MessageType.Error : s == Severity.Warning ? MessageType.Warning : MessageType.Info;

        static float[] ToFloats(double[] d)
        {
            var f = new float[d.Length];
            for (int i = 0; i < f.Length; i++) f[i] = (float)d[i];
            return f;
        }
    }
}
