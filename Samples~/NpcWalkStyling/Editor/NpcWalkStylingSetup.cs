using System;
using System.IO;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Motion;
using UnityEditor;
using UnityEngine;
using Object = UnityEngine.Object;

namespace MotionStyle.Samples.NpcWalkStyling
{
    /// <summary>
    /// Sample: puts the sample's neutral walk (imported from <c>Clips/dataset-2_walk_normal_003.bvh</c> by the package's
    /// BVH importer) into the open scene with a <see cref="StylePlayer"/> blending the two sample SF sets, elderly and
    /// feminine, half and half. No scene asset: run the menu item in any scene, then press Play.
    /// </summary>
    public static class NpcWalkStylingSetup
    {
        /// <summary>The menu item.</summary>
        public const string MenuPath = "Tools/Motion Style/Samples/Set Up NPC Walk Styling";

        const string NeutralName = "dataset-2_walk_normal_003";
        const string ElderlyFile = "walk_elderly.sfset";
        const string FeminineFile = "walk_feminine.sfset";
        const float BlendWeight = 0.5f;
        const float Intensity = 1f;
        const string UndoName = "Set Up NPC Walk Styling";

        /// <summary>Instantiates the neutral walk, adds and configures the Style Player, and selects it.</summary>
        [MenuItem(MenuPath)]
        public static void SetUp()
        {
            try
            {
                GameObject npc = Create();
                Selection.activeObject = npc;
                Debug.Log($"Motion Style sample: '{npc.name}' walks {NeutralName} styled 50% elderly + 50% feminine. " +
                          "Press Play; change the weights under Styles or the Intensity in the Style Player's inspector.");
            }
            catch (Exception e) when (e is FileNotFoundException || e is ArgumentException || e is FormatException)
            {
                EditorUtility.DisplayDialog("Motion Style sample", e.Message, "OK");
            }
        }

        static GameObject Create()
        {
            string bvhPath = FindNeutralBvh();
            // The sample's root: Clips/ holds the .bvh files, Styles/ the .sfset files.
            string sampleFolder = Path.GetDirectoryName(Path.GetDirectoryName(bvhPath)).Replace('\\', '/');
            var prefab = AssetDatabase.LoadMainAssetAtPath(bvhPath) as GameObject;
            AnimationClip clip = ClipAt(bvhPath);
            if (prefab == null || clip == null)
                throw new FileNotFoundException($"'{bvhPath}' did not import as a prefab and a clip; is the Motion Style package's BVH importer installed? Reimport the file.");
            StyleFeatureSet elderly = StyleAt(sampleFolder + "/Styles/" + ElderlyFile);
            StyleFeatureSet feminine = StyleAt(sampleFolder + "/Styles/" + FeminineFile);

            var npc = (GameObject)PrefabUtility.InstantiatePrefab(prefab);
            npc.name = "NPC Walk (elderly + feminine)";
            StylePlayer player = npc.GetComponent<StylePlayer>();
            if (player == null) player = npc.AddComponent<StylePlayer>();

            // Serialized fields, not the runtime API: outside Play mode the player has no graph, and NeutralClip's
            // setter would build one. The Styles list is where the player starts when it is enabled in Play mode.
            using (var serialized = new SerializedObject(player))
            {
                serialized.FindProperty("m_NeutralClip").objectReferenceValue = clip;
                SerializedProperty styles = serialized.FindProperty("m_Styles");
                styles.ClearArray();
                AddStyle(styles, elderly, BlendWeight);
                AddStyle(styles, feminine, BlendWeight);
                serialized.FindProperty("m_Intensity").floatValue = Intensity;
                serialized.ApplyModifiedProperties();
            }
            BindNeutral(player, npc.transform, Path.GetFullPath(bvhPath));
            Undo.RegisterCreatedObjectUndo(npc, UndoName);
            return npc;
        }

        // A generic rig has no humanoid foot goals for the editor's neutral-clip measurement to read, so the sample measures
        // the neutral's gait phase and foot contacts from the BVH itself (Core, through forward kinematics) and binds
        // the legs for foot planting. Frames of the BVH are the clip's keys, so per-frame data lines up.
        static void BindNeutral(StylePlayer player, Transform root, string bvhFile)
        {
            MotionClip motion = BvhReader.ReadFile(bvhFile);
            LegRig legs = LegDetection.Detect(motion.Skeleton);
            GaitPhase phase = GaitAnalysis.Phase(motion, legs);
            if (phase != null) player.BindNeutralPhase(phase.Phase);
            else Debug.LogWarning($"Motion Style sample: no gait phase found in '{bvhFile}'; the player assumes one cycle per play.", player);
            player.BindNeutralContacts(FootContactDetector.Detect(motion, legs));
            for (int leg = 0; leg < legs.Count; leg++)
            {
                LegJoints j = legs[leg];
                player.SetLeg(leg, JointTransform(root, motion, j.Hip), JointTransform(root, motion, j.Knee),
                    JointTransform(root, motion, j.Ankle), j.HasToe ? JointTransform(root, motion, j.Toe) : null);
            }
        }

        static Transform JointTransform(Transform root, MotionClip motion, int joint)
        {
            string name = motion.Skeleton.Joints[joint].Name;
            Transform found = FindDeep(root, name);
            if (found == null) throw new ArgumentException($"The prefab has no joint '{name}'.");
            return found;
        }

        static Transform FindDeep(Transform parent, string name)
        {
            if (parent.name == name) return parent;
            for (int i = 0; i < parent.childCount; i++)
            {
                Transform found = FindDeep(parent.GetChild(i), name);
                if (found != null) return found;
            }
            return null;
        }

        static void AddStyle(SerializedProperty styles, StyleFeatureSet set, float weight)
        {
            int index = styles.arraySize;
            styles.InsertArrayElementAtIndex(index);
            SerializedProperty layer = styles.GetArrayElementAtIndex(index);
            layer.FindPropertyRelative("m_Set").objectReferenceValue = set;
            layer.FindPropertyRelative("m_Weight").floatValue = weight;
        }

        static string FindNeutralBvh()
        {
            foreach (string guid in AssetDatabase.FindAssets(NeutralName))
            {
                string path = AssetDatabase.GUIDToAssetPath(guid);
                if (path.EndsWith("/" + NeutralName + ".bvh", StringComparison.OrdinalIgnoreCase)) return path;
            }
            throw new FileNotFoundException($"No {NeutralName}.bvh in the project: import the NPC Walk Styling sample (Package Manager > Motion Style > Samples).");
        }

        static AnimationClip ClipAt(string path)
        {
            foreach (Object asset in AssetDatabase.LoadAllAssetsAtPath(path))
                if (asset is AnimationClip clip) return clip;
            return null;
        }

        static StyleFeatureSet StyleAt(string path)
        {
            var set = AssetDatabase.LoadAssetAtPath<StyleFeatureSet>(path);
            if (set == null) throw new FileNotFoundException($"No Style Feature Set at '{path}': the .sfset files import as StyleFeatureSet assets through the package's importer (SfSetImporter).");
            return set;
        }
    }
}
