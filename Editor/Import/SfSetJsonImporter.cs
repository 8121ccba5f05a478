using System;
using System.IO;
using MotionStyle.Authoring;
using UnityEditor.AssetImporters;

namespace MotionStyle.Editor
{
    /// <summary>
    /// Imports <c>.sfset.json</c> files (the CLI's output) as read-only <see cref="StyleFeatureSet"/> assets, so command-line
    /// results drop straight into a project. A malformed file is an import error naming the JSON path of the problem.
    /// </summary>
    [ScriptedImporter(1, "sfset.json")]
    public sealed class SfSetJsonImporter : ScriptedImporter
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
