using MotionStyle.Authoring.Options;
using MotionStyle.Authoring.Reports;
using MotionStyle.Editor;
using UnityEditor;
using UnityEngine;
using MotionStyle.Core.Dofs;

namespace MotionStyle.Samples.BatchConversion
{
    /// <summary>
    /// Sample: converting a folder of stylistic clips from a menu, and a project-specific entry point for build
    /// pipelines that always converts the same folders (no arguments to get wrong).
    /// </summary>
    public static class StyleBatchConversion
    {
        const string StyleFolder = "Assets/Mocap/Styled";
        const string NeutralFolder = "Assets/Mocap/Neutral";
        const string OutputFolder = "Assets/Motion Styles";

        /// <summary>Converts the sample folders interactively, with a cancellable progress bar.</summary>
        [MenuItem("Tools/Motion Style/Convert Mocap Folders")]
        public static void ConvertFromMenu()
        {
            try
            {
                BatchSummary summary = BatchConverter.Convert(Request(),
                    (message, fraction) => EditorUtility.DisplayCancelableProgressBar("Motion Style", message, fraction));
                Debug.Log(summary.ToMarkdown());
            }
            finally
            {
                EditorUtility.ClearProgressBar();
            }
        }

        /// <summary>
        /// For CI: <c>Unity -batchmode -quit -projectPath . -executeMethod MotionStyle.Samples.BatchConversion.StyleBatchConversion.ConvertForBuild</c>.
        /// Exits with 0 when every clip converted, 1 otherwise.
        /// </summary>
        public static void ConvertForBuild()
        {
            BatchSummary summary = BatchConverter.Convert(Request());
            Debug.Log(summary.ToText());
            EditorApplication.Exit(summary.ExitCode);
        }

        static BatchRequest Request() => new BatchRequest
        {
            StyleFolder = StyleFolder,
            NeutralFolder = NeutralFolder,
            OutputFolder = OutputFolder,
            Recursive = true,
            Settings = new ExtractorSettings { Weights = BodyPartWeights.Gait() },
        };
    }
}
