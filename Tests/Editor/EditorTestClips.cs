using System;
using System.IO;
using MotionStyle.Authoring.Rigs;
using UnityEditor;
using UnityEngine;

namespace MotionStyle.Tests
{
    /// <summary>Generated clips and a scratch folder for the editor's EditMode tests.</summary>
    static class EditorTestClips
    {
        public const string Root = "Assets/MotionStyleEditorTests";

        /// <summary>Creates the scratch folder (deleting a leftover one first) and returns it.</summary>
        public static string CreateScratchFolder()
        {
            DeleteScratchFolder();
            AssetDatabase.CreateFolder("Assets", Path.GetFileName(Root));
            return Root;
        }

        public static void DeleteScratchFolder()
        {
            if (AssetDatabase.IsValidFolder(Root)) AssetDatabase.DeleteAsset(Root);
        }

        public static string Folder(string name)
        {
            string path = Root + "/" + name;
            if (!AssetDatabase.IsValidFolder(path)) AssetDatabase.CreateFolder(Root, name);
            return path;
        }

        /// <summary>
        /// A humanoid walk-like clip: thighs and arms swing with <paramref name="periodSeconds"/>, the spine leans by
        /// <paramref name="lean"/> (muscle units), keyed at 30 Hz for <paramref name="seconds"/>.
        /// </summary>
        public static AnimationClip HumanoidWalk(string name, double seconds, double periodSeconds, double lean)
        {
            var clip = new AnimationClip { name = name, frameRate = 30 };
            int frames = (int)Math.Round(seconds * 30) + 1;
            Set(clip, "Left Upper Leg Front-Back", frames, t => 0.6 * Math.Sin(2 * Math.PI * t / periodSeconds));
            Set(clip, "Right Upper Leg Front-Back", frames, t => -0.6 * Math.Sin(2 * Math.PI * t / periodSeconds));
            Set(clip, "Left Arm Front-Back", frames, t => -0.3 * Math.Sin(2 * Math.PI * t / periodSeconds));
            Set(clip, "Right Arm Front-Back", frames, t => 0.3 * Math.Sin(2 * Math.PI * t / periodSeconds));
            Set(clip, "Left Lower Leg Stretch", frames, t => 0.4 + 0.3 * Math.Cos(2 * Math.PI * t / periodSeconds));
            Set(clip, "Spine Front-Back", frames, t => lean + 0.05 * Math.Sin(4 * Math.PI * t / periodSeconds));
            Set(clip, HumanoidCurveNames.RootHeight, frames, t => 1.0 + 0.02 * Math.Cos(4 * Math.PI * t / periodSeconds));
            return clip;
        }

        /// <summary>A clip with no muscle curves at all (only a Transform curve): not readable as a humanoid.</summary>
        public static AnimationClip Broken(string name)
        {
            var clip = new AnimationClip { name = name, frameRate = 30 };
            AnimationUtility.SetEditorCurve(clip, EditorCurveBinding.FloatCurve("Prop", typeof(Transform), "m_LocalPosition.x"), AnimationCurve.Linear(0, 0, 1, 1));
            return clip;
        }

        public static AnimationClip Save(AnimationClip clip, string folder)
        {
            AssetDatabase.CreateAsset(clip, folder + "/" + clip.name + ".anim");
            return clip;
        }

        static void Set(AnimationClip clip, string attribute, int frames, Func<double, double> value)
        {
            var keys = new Keyframe[frames];
            for (int i = 0; i < frames; i++) keys[i] = new Keyframe(i / 30f, (float)value(i / 30.0));
            AnimationUtility.SetEditorCurve(clip, EditorCurveBinding.FloatCurve("", typeof(Animator), attribute), new AnimationCurve(keys));
        }
    }
}
