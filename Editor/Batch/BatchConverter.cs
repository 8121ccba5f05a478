using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using MotionStyle.Authoring.AssetWriting;
using MotionStyle.Authoring.Files;
using MotionStyle.Authoring.Options;
using MotionStyle.Authoring.Reports;
using UnityEditor;
using UnityEngine;
using Debug = UnityEngine.Debug;

namespace MotionStyle.Editor
{
    /// <summary>What to convert.</summary>
    public sealed class BatchRequest
    {
        /// <summary>Stylistic clips. When empty, <see cref="StyleFolder"/> is searched.</summary>
        public List<AnimationClip> StyleClips { get; } = new List<AnimationClip>();
        /// <summary>Neutral clips, in addition to those of <see cref="NeutralFolder"/>.</summary>
        public List<AnimationClip> NeutralClips { get; } = new List<AnimationClip>();
        /// <summary>Folder of stylistic clips (project path), or null.</summary>
        public string StyleFolder { get; set; }
        /// <summary>Folder of neutral clips (project path), or null.</summary>
        public string NeutralFolder { get; set; }
        /// <summary>Folder under Assets/ the assets are written to.</summary>
        public string OutputFolder { get; set; } = "Assets/Motion Styles";
        /// <summary>Search subfolders too.</summary>
        public bool Recursive { get; set; }
        /// <summary>Update same-named assets in place instead of writing "Name 1.sfset.asset".</summary>
        public bool Overwrite { get; set; }
        /// <summary>Register the created assets with Undo (interactive runs).</summary>
        public bool RegisterUndo { get; set; }
        /// <summary>Extraction settings.</summary>
        public ExtractorSettings Settings { get; set; } = new ExtractorSettings();
    }

    /// <summary>
    /// Batch conversion: stylistic clips (a folder) + a neutral library -> one SF set asset per clip, with a summary. The
    /// whole run is one <c>AssetDatabase.StartAssetEditing/StopAssetEditing</c> batch, closed in <c>finally</c> so an
    /// error never leaves the database locked. A clip that fails is reported and skipped; the others are still written.
    /// Headless: <c>Unity -batchmode -quit -projectPath &lt;project&gt; -executeMethod
    /// MotionStyle.Editor.BatchConverter.RunFromCommandLine -styleFolder &lt;folder&gt; -neutralFolder &lt;folder&gt;
    /// -outputFolder &lt;folder&gt;</c> (see <see cref="BatchArguments"/>; exit code 0 when every clip converted).
    /// </summary>
    public static class BatchConverter
    {
        /// <summary>
        /// Converts the request's clips. <paramref name="progress"/> (may be null) gets a message and a fraction and
        /// returns true to cancel; clips after a cancel are not tried and <see cref="BatchSummary.Cancelled"/> is set.
        /// </summary>
        /// <exception cref="ArgumentException">A folder does not exist, or the output folder is not under Assets/.</exception>
        public static BatchSummary Convert(BatchRequest request, Func<string, float, bool> progress = null)
        {
            if (request == null) throw new ArgumentNullException(nameof(request));
            request.Settings.Validate();
            var summary = new BatchSummary();
            List<AnimationClip> styles = new List<AnimationClip>(request.StyleClips);
            if (styles.Count == 0 && !string.IsNullOrEmpty(request.StyleFolder)) styles = ClipAssets.InFolder(request.StyleFolder, request.Recursive);
            var neutrals = new List<AnimationClip>(request.NeutralClips);
            if (!string.IsNullOrEmpty(request.NeutralFolder))
                foreach (AnimationClip c in ClipAssets.InFolder(request.NeutralFolder, request.Recursive))
                    if (!neutrals.Contains(c)) neutrals.Add(c);
            neutrals.RemoveAll(styles.Contains); // a clip is never its own neutral
            string output = StyleSetAssets.EnsureFolder(request.OutputFolder);

            SampledNeutrals library;
            try
            {
                library = SampledNeutrals.Sample(neutrals, request.Settings, summary.GeneralErrors,
                    progress == null ? null : new Func<string, float, bool>((m, f) => progress(m, 0.2f * f)));
            }
            catch (OperationCanceledException)
            {
                summary.Cancelled = true;
                return summary;
            }
            if (neutrals.Count == 0) summary.GeneralErrors.Add("The neutral library is empty.");

            var reservations = new AssetPathReservations(StyleSetAssets.ExistsInProject);
            AssetDatabase.StartAssetEditing();
            try
            {
                for (int i = 0; i < styles.Count; i++)
                {
                    AnimationClip style = styles[i];
                    if (progress != null && progress($"Extracting {style.name} ({i + 1}/{styles.Count})", 0.2f + 0.8f * i / styles.Count))
                    {
                        summary.Cancelled = true;
                        break;
                    }
                    summary.Add(ConvertOne(style, library, output, request, reservations));
                }
            }
            finally
            {
                AssetDatabase.StopAssetEditing();
            }
            AssetDatabase.SaveAssets();
            return summary;
        }

        static BatchEntry ConvertOne(AnimationClip style, SampledNeutrals library, string output, BatchRequest request, AssetPathReservations reservations)
        {
            var entry = new BatchEntry { Clip = style.name, Source = AssetDatabase.GetAssetPath(style) };
            var watch = Stopwatch.StartNew();
            try
            {
                ClipExtractionResult r = ClipExtraction.Extract(style, library);
                entry.Neutral = r.Set.Neutral.Name;
                foreach (var s in r.Set.Neutral.Similarity)
                    if (s.Neutral == r.Set.Neutral.Name) entry.Score = s.Score;
                entry.Temporal = r.Set.Temporal.Ratio;
                entry.TemporalSource = r.Set.Temporal.RatioSource;
                entry.Notes.AddRange(r.Notes);
                string path = request.Overwrite ? reservations.ReserveStyleSetOverwriting(output, style.name) : reservations.ReserveStyleSet(output, style.name);
                StyleSetAssets.Write(r.Set, path, request.RegisterUndo, request.Settings.Choices.KeepSignals);
                entry.Output = path;
            }
            catch (Exception e) when (e is ArgumentException || e is Authoring.Extraction.MotionDataException || e is InvalidOperationException || e is FormatException || e is ArithmeticException)
            {
                // A broken clip (no curves, too short, constant, another rig ...) is reported and skipped.
                entry.Error = e.Message;
            }
            entry.ElapsedMs = watch.Elapsed.TotalMilliseconds;
            return entry;
        }

        /// <summary>
        /// The <c>-executeMethod</c> entry point: reads the options from the command line, converts, logs the summary,
        /// writes the JSON summary when asked, and exits Unity with <see cref="BatchSummary.ExitCode"/>
        /// (2 for bad arguments, 1 when a clip failed, 0 when all converted).
        /// </summary>
        public static void RunFromCommandLine()
        {
            int code;
            try
            {
                code = Run(Environment.GetCommandLineArgs());
            }
            catch (Exception e)
            {
                Debug.LogError("Motion Style batch conversion failed: " + e);
                code = BatchSummary.ExitFailures;
            }
            EditorApplication.Exit(code);
        }

        /// <summary>Everything <see cref="RunFromCommandLine"/> does except exiting; returns the exit code.</summary>
        public static int Run(IReadOnlyList<string> commandLine)
        {
            BatchArguments args;
            try
            {
                args = BatchArguments.Parse(commandLine);
            }
            catch (BatchArgumentException e)
            {
                Debug.LogError("Motion Style batch conversion: " + e.Message);
                return BatchSummary.ExitUsage;
            }
            foreach (string folder in new[] { args.StyleFolder, args.NeutralFolder })
                if (!AssetDatabase.IsValidFolder(folder))
                {
                    Debug.LogError($"Motion Style batch conversion: '{folder}' is not a folder of the project.");
                    return BatchSummary.ExitUsage;
                }
            var request = new BatchRequest
            {
                StyleFolder = args.StyleFolder,
                NeutralFolder = args.NeutralFolder,
                OutputFolder = args.OutputFolder,
                Recursive = args.Recursive,
                Overwrite = args.Overwrite,
                Settings = args.Settings,
            };
            BatchSummary summary = Convert(request);
            Debug.Log(summary.ToText());
            foreach (BatchEntry e in summary.Entries)
                if (!e.Succeeded) Debug.LogError($"Motion Style: '{e.Source}' failed: {e.Error}");
            foreach (string g in summary.GeneralErrors) Debug.LogError("Motion Style: " + g);
            if (args.SummaryPath != null)
            {
                string path = Path.GetFullPath(args.SummaryPath);
                string dir = Path.GetDirectoryName(path);
                if (!string.IsNullOrEmpty(dir)) Directory.CreateDirectory(dir);
                AtomicFile.WriteAllText(path, summary.ToJson());
                if (path.EndsWith(".json", StringComparison.OrdinalIgnoreCase))
                    AtomicFile.WriteAllText(path.Substring(0, path.Length - 5) + ".md", summary.ToMarkdown());
            }
            return summary.ExitCode;
        }
    }
}
