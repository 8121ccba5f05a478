using System;
using System.Collections.Generic;
using UnityEditor;
using UnityEngine;

namespace MotionStyle.Editor
{
    /// <summary>
    /// Inspector of <see cref="StylePlayer"/>: the default fields, a note when the neutral binding does not fit the
    /// neutral clip, and "Measure Neutral Clip", which measures the clip for the player's sets and assigns the asset.
    /// </summary>
    [CustomEditor(typeof(StylePlayer))]
    public sealed class StylePlayerEditor : UnityEditor.Editor
    {
        static readonly GUIContent MeasureButton = new GUIContent("Measure Neutral Clip",
            "Measure the neutral clip once (gait phase, foot contacts, CoTW alignment of the non-cyclic sets listed) into a " +
            "Style Neutral Binding asset next to the clip, and assign it. Measuring again updates the assigned asset in place (undoable).");

        /// <inheritdoc/>
        public override void OnInspectorGUI()
        {
            DrawDefaultInspector();
            var player = (StylePlayer)target;
            AnimationClip clip = player.NeutralClip;
            StyleNeutralBinding binding = player.NeutralBinding;
            if (binding != null)
            {
                if (!binding.IsValid(out string message)) EditorGUILayout.HelpBox($"The neutral binding is ignored: {message}.", MessageType.Warning);
                else if (clip != null && !binding.IsFor(clip))
                    EditorGUILayout.HelpBox($"The neutral binding was measured from '{binding.ClipName}', not '{clip.name}', and is ignored: measure this clip.", MessageType.Warning);
            }
            using (new EditorGUI.DisabledScope(clip == null || targets.Length != 1))
                if (GUILayout.Button(MeasureButton))
                {
                    // The measurement (CoTW, asset writes, a dialog on failure) runs once this GUI pass is over: modal work inside
                    // the layout pass breaks the Inspector's layout groups. The set list is read now, as shown.
                    List<StyleFeatureSet> sets = ListedSets();
                    EditorApplication.delayCall += () => Measure(player, clip, binding, sets);
                }
        }

        List<StyleFeatureSet> ListedSets()
        {
            var sets = new List<StyleFeatureSet>();
            SerializedProperty styles = serializedObject.FindProperty("m_Styles");
            for (int i = 0; styles != null && i < styles.arraySize; i++)
                if (styles.GetArrayElementAtIndex(i).FindPropertyRelative("m_Set").objectReferenceValue is StyleFeatureSet set) sets.Add(set);
            return sets;
        }

        static void Measure(StylePlayer player, AnimationClip clip, StyleNeutralBinding assigned, List<StyleFeatureSet> sets)
        {
            if (player == null || clip == null) return; // gone before the deferred measurement ran
            var notes = new List<string>();
            try
            {
                StyleNeutralBinding existing = assigned != null && (assigned.Clip == clip || assigned.Clip == null) ? assigned : NeutralBindingMeasurement.FindExisting(clip);
                StyleNeutralBinding measured = NeutralBindingMeasurement.MeasureToAsset(clip, sets, existing, null, notes);
                using (var so = new SerializedObject(player))
                {
                    so.FindProperty("m_NeutralBinding").objectReferenceValue = measured;
                    so.ApplyModifiedProperties();
                }
                AssetDatabase.SaveAssets();
                Debug.Log(NeutralBindingMeasurement.Summary(measured, notes));
            }
            catch (Exception e) when (e is ArgumentException || e is InvalidOperationException)
            {
                EditorUtility.DisplayDialog("Motion Style", $"Could not measure a binding from '{clip.name}': {e.Message}", "OK");
            }
        }
    }
}
