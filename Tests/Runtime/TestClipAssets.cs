using System;
using UnityEngine;
using UnityEngine.TestTools;
#if UNITY_EDITOR
using UnityEditor;
#endif

namespace MotionStyle.Tests
{
    /// <summary>
    /// The PlayMode tests' clips, built in the Editor before the run and loaded from a Resources folder, so the tests
    /// also run in a player: <c>AnimationClip.SetCurve</c> is editor-only for non-legacy clips, and a player has no
    /// AssetDatabase. Built rather than shipped so the package puts no Resources folder into users' builds; the Test
    /// Framework calls <see cref="Setup"/> before entering Play Mode or building the test player, and
    /// <see cref="Cleanup"/> after (test classes opt in with [PrebuildSetup]/[PostBuildCleanup] naming this type).
    /// </summary>
    public sealed class TestClipAssets : IPrebuildSetup, IPostBuildCleanup
    {
        /// <summary>Stands still for <see cref="StylePlayerTestRig.ClipSeconds"/>: constant Hips position (0, 0.9, 0) m.</summary>
        public const string Standing = "Standing";

        /// <summary>Another clip (3 s, constant Hips height 0.9 m), for bindings measured from the wrong clip.</summary>
        public const string Other = "Other";

        /// <summary>Walks forward: Hips at 0.9 m height moving along +z at <see cref="WalkMetresPerSecond"/> for
        /// <see cref="WalkSeconds"/> (root motion with a generic avatar rooted at "Hips").</summary>
        public const string WalkForward = "WalkForward";
        /// <summary>Walks backward: as <see cref="WalkForward"/> with the hips moving along -z.</summary>
        public const string WalkBackward = "WalkBackward";
        /// <summary>A humanoid walk: the body (RootT) moving along +z at <see cref="WalkMetresPerSecond"/> human-scale units a
        /// second for <see cref="WalkSeconds"/>, body height 1, no muscle curves (the humanoid rig's rest pose).</summary>
        public const string HumanWalk = "HumanWalk";
        /// <summary>Length of <see cref="WalkForward"/>, seconds.</summary>
        public const float WalkSeconds = 10f;
        /// <summary>Ground speed of <see cref="WalkForward"/>, metres per second.</summary>
        public const float WalkMetresPerSecond = 1f;

        const string ResourcesPath = "MotionStyleTestClips";
        const string RootFolder = "Assets/MotionStyleTestClips";

        /// <summary>A clip made by <see cref="Setup"/>; throws when the run did not call it.</summary>
        public static AnimationClip Load(string name)
        {
            var clip = Resources.Load<AnimationClip>(ResourcesPath + "/" + name);
            if (clip == null)
                throw new InvalidOperationException($"Test clip '{name}' not found in Resources/{ResourcesPath}: the test class needs [PrebuildSetup(typeof(TestClipAssets))].");
            return clip;
        }

        /// <inheritdoc/>
        public void Setup()
        {
#if UNITY_EDITOR
            if (AssetDatabase.IsValidFolder(RootFolder)) AssetDatabase.DeleteAsset(RootFolder);
            AssetDatabase.CreateFolder("Assets", "MotionStyleTestClips");
            AssetDatabase.CreateFolder(RootFolder, "Resources");
            AssetDatabase.CreateFolder(RootFolder + "/Resources", ResourcesPath);
            string folder = RootFolder + "/Resources/" + ResourcesPath;
            Save(HipsClip(Standing, StylePlayerTestRig.ClipSeconds, true), folder);
            Save(HipsClip(Other, 3f, false), folder);
            Save(WalkClip(WalkForward, 1f), folder);
            Save(WalkClip(WalkBackward, -1f), folder);
            Save(HumanWalkClip(), folder);
            AssetDatabase.SaveAssets();
#endif
        }

        /// <inheritdoc/>
        public void Cleanup()
        {
#if UNITY_EDITOR
            if (AssetDatabase.IsValidFolder(RootFolder)) AssetDatabase.DeleteAsset(RootFolder);
#endif
        }

#if UNITY_EDITOR
        static void Save(AnimationClip clip, string folder) => AssetDatabase.CreateAsset(clip, folder + "/" + clip.name + ".anim");

        static AnimationClip WalkClip(string name, float sign)
        {
            var clip = new AnimationClip { name = name };
            clip.SetCurve("Hips", typeof(Transform), "localPosition.x", AnimationCurve.Constant(0f, WalkSeconds, 0f));
            clip.SetCurve("Hips", typeof(Transform), "localPosition.y", AnimationCurve.Constant(0f, WalkSeconds, 0.9f));
            clip.SetCurve("Hips", typeof(Transform), "localPosition.z", AnimationCurve.Linear(0f, 0f, WalkSeconds, sign * WalkMetresPerSecond * WalkSeconds));
            return clip;
        }

        // Humanoid motion curves are the Animator's RootT/RootQ (what a humanoid clip's bindings are named).
        static AnimationClip HumanWalkClip()
        {
            var clip = new AnimationClip { name = HumanWalk };
            clip.SetCurve("", typeof(Animator), "RootT.x", AnimationCurve.Constant(0f, WalkSeconds, 0f));
            clip.SetCurve("", typeof(Animator), "RootT.y", AnimationCurve.Constant(0f, WalkSeconds, 1f));
            clip.SetCurve("", typeof(Animator), "RootT.z", AnimationCurve.Linear(0f, 0f, WalkSeconds, WalkMetresPerSecond * WalkSeconds));
            clip.SetCurve("", typeof(Animator), "RootQ.x", AnimationCurve.Constant(0f, WalkSeconds, 0f));
            clip.SetCurve("", typeof(Animator), "RootQ.y", AnimationCurve.Constant(0f, WalkSeconds, 0f));
            clip.SetCurve("", typeof(Animator), "RootQ.z", AnimationCurve.Constant(0f, WalkSeconds, 0f));
            clip.SetCurve("", typeof(Animator), "RootQ.w", AnimationCurve.Constant(0f, WalkSeconds, 1f));
            return clip;
        }

        // Animates the pelvis (constant) so the clip has a binding; the legs stay in their rest pose.
        static AnimationClip HipsClip(string name, float seconds, bool allAxes)
        {
            var clip = new AnimationClip { name = name };
            clip.SetCurve("Hips", typeof(Transform), "localPosition.y", AnimationCurve.Constant(0f, seconds, 0.9f));
            if (allAxes)
            {
                clip.SetCurve("Hips", typeof(Transform), "localPosition.x", AnimationCurve.Constant(0f, seconds, 0f));
                clip.SetCurve("Hips", typeof(Transform), "localPosition.z", AnimationCurve.Constant(0f, seconds, 0f));
            }
            return clip;
        }
#endif
    }
}
