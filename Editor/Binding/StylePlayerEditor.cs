using System;
using System.Collections.Generic;
using UnityEditor;
using UnityEngine;

namespace MotionStyle.Editor
{
    /// <summary>
    /// Inspector of <see cref="StylePlayer"/>: the default fields, a note when the neutral binding does not fit the
    /// neutral clip, and "Bake Neutral Binding", which measures the clip for the player's sets and assigns the asset.
    /// </summary>
    [CustomEditor(typeof(StylePlayer))]
    public sealed class StylePlayerEditor : UnityEditor.Editor
    {
        static readonly GUIContent BakeButton = new GUIContent("Bake Neutral Binding",
            "Measure the neutral clip once (gait phase, foot contacts, CoTW alignment of the non-cyclic sets listed) into a " +
            "Style Neutral Binding asset next to the clip, and assign it. Re-baking updates the assigned asset in place (undoable).");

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
                    EditorGUILayout.HelpBox($"The neutral binding was baked for '{binding.ClipName}', not '{clip.name}', and is ignored: bake it again.", MessageType.Warning);
            }
            using (new EditorGUI.DisabledScope(clip == null || targets.Length != 1))
                if (GUILayout.Button(BakeButton))
                {
                    // The bake (CoTW, asset writes, a dialog on failure) runs once this GUI pass is over: modal work inside
                    // the layout pass breaks the Inspector's layout groups. The set list is read now, as shown.
                    List<StyleFeatureSet> sets = ListedSets();
                    EditorApplication.delayCall += () => Bake(player, clip, binding, sets);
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

        static void Bake(StylePlayer player, AnimationClip clip, StyleNeutralBinding assigned, List<StyleFeatureSet> sets)
        {
            if (player == null || clip == null) return; // gone before the deferred bake ran
            var notes = new List<string>();
            try
            {
                StyleNeutralBinding existing = assigned != null && (assigned.Clip == clip || assigned.Clip == null) ? assigned : NeutralBindingBaker.FindExisting(clip);
                StyleNeutralBinding baked = NeutralBindingBaker.BakeToAsset(clip, sets, existing, null, notes);
                using (var so = new SerializedObject(player))
                {
                    so.FindProperty("m_NeutralBinding").objectReferenceValue = baked;
                    so.ApplyModifiedProperties();
                }
                AssetDatabase.SaveAssets();
                Debug.Log(NeutralBindingBaker.Summary(baked, notes));
            }
            catch (Exception e) when (e is ArgumentException || e is InvalidOperationException)
            {
                EditorUtility.DisplayDialog("Motion Style", $"Could not bake a binding for '{clip.name}': {e.Message}", "OK");
            }
        }
    }
}
