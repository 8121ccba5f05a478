using System;
using System.IO;
using MotionStyle.Authoring.AssetWriting;
using UnityEditor.AssetImporters;

namespace MotionStyle.Editor
{
    /// <summary>
    /// Imports <c>.sfset</c> files (the CLI's output, JSON text) as read-only <see cref="StyleFeatureSet"/> assets, so
    /// command-line results drop straight into a project. A malformed file is an import error naming the JSON path of the
    /// problem. One extension without a period: Unity matches importers on the last extension only before 6000.3, so a
    /// "sfset.json" importer would never be picked on 2021.3-6000.2 (the file would import as a TextAsset).
    /// </summary>
    [ScriptedImporter(1, "sfset")]
    public sealed class SfSetImporter : ScriptedImporter
    {
        /// <inheritdoc/>
        public override void OnImportAsset(AssetImportContext ctx)
        {
            string text;
            try
            {
                text = File.ReadAllText(ctx.assetPath);
            }
            catch (IOException e)
            {
                ctx.LogImportError($"Could not read '{ctx.assetPath}': {e.Message}");
                return;
            }
            try
            {
                StyleFeatureSet asset = StyleFeatureSet.FromJson(text, ctx.assetPath);
                asset.name = AssetNaming.StyleNameOf(ctx.assetPath);
                ctx.AddObjectToAsset("sfset", asset);
                ctx.SetMainObject(asset);
            }
            catch (Exception e) when (e is FormatException || e is ArgumentException)
            {
                // JsonException is a FormatException; ragged arrays are ArgumentExceptions. Both name where the problem is.
                ctx.LogImportError(e.Message);
            }
        }
    }
}
