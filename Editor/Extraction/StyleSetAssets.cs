using System;
using System.IO;
using MotionStyle.Authoring.AssetWriting;
using MotionStyle.Authoring.Files;
using MotionStyle.Core.Features;
using MotionStyle.Core.Serialization;
using UnityEditor;
using UnityEngine;
using Object = UnityEngine.Object;

namespace MotionStyle.Editor
{
    /// <summary>Writes SF sets as <see cref="StyleFeatureSet"/> assets and creates output folders.</summary>
    public static class StyleSetAssets
    {
        /// <summary>True when an asset or file exists at the project path (the uniqueness predicate of <see cref="AssetNaming"/>).</summary>
        public static bool ExistsInProject(string assetPath) =>
            File.Exists(assetPath) || Directory.Exists(assetPath) || AssetDatabase.LoadMainAssetAtPath(assetPath) != null;

        /// <summary>Creates <paramref name="folder"/> (a path under Assets/) and its missing parents; returns it normalized.</summary>
        /// <exception cref="ArgumentException">The folder is not under Assets/.</exception>
        public static string EnsureFolder(string folder)
        {
            string f = AssetNaming.NormalizeFolder(folder);
            if (!AssetNaming.IsUnderAssets(f)) throw new ArgumentException($"'{folder}' is not under Assets/; assets can only be written there.", nameof(folder));
            if (AssetDatabase.IsValidFolder(f)) return f;
            string[] parts = f.Split('/');
            string current = parts[0];
            for (int i = 1; i < parts.Length; i++)
            {
                string next = current + "/" + parts[i];
                if (!AssetDatabase.IsValidFolder(next)) AssetDatabase.CreateFolder(current, parts[i]);
                current = next;
            }
            return f;
        }

        /// <summary>
        /// Writes <paramref name="set"/> at <paramref name="assetPath"/>. An existing <see cref="StyleFeatureSet"/> there is
        /// updated in place (its GUID, and every reference to it, survive); otherwise a new asset is created. With
        /// <paramref name="registerUndo"/> a change to an existing asset can be undone. A new asset is created through the
        /// AssetDatabase alone (undone by deleting it): <c>Undo.RegisterCreatedObjectUndo</c> is for scene objects, and
        /// undoing it destroys the object while its .asset file stays on disk. The asset holds what the CLI's compact
        /// <c>.sfset</c> holds (a gait set's cycle form without per-frame data, float32 matrices: ~70 KB instead of ~1.2 MB
        /// for a 13.8 s walk) unless <paramref name="keepSignals"/>.
        /// </summary>
        /// <exception cref="ArgumentException">The set's arrays are ragged, or another kind of asset is at the path.</exception>
        /// <exception cref="JsonException">A field is out of its physical range (<see cref="SfSetValidation"/>, as importing the file would say).</exception>
        public static StyleFeatureSet Write(SecondaryFeatureSet set, string assetPath, bool registerUndo, bool keepSignals = false)
        {
            if (set == null) throw new ArgumentNullException(nameof(set));
            // Through the compact file's text: the asset is then exactly what importing that file gives, fields added to the
            // format later included.
            if (!keepSignals) set = SfSetJson.Read(SfSetWriter.Write(set, SfSetWriteOptions.Compact), assetPath);
            Object existing = AssetDatabase.LoadMainAssetAtPath(assetPath);
            if (existing is StyleFeatureSet asset)
            {
                if (registerUndo) Undo.RecordObject(asset, MotionStyleContent.UndoExtract);
                asset.CopyFrom(set);
                EditorUtility.SetDirty(asset);
                return asset;
            }
            if (existing != null)
                throw new ArgumentException($"'{assetPath}' holds a {existing.GetType().Name}, not a Style Feature Set; it is left alone.", nameof(assetPath));
            StyleFeatureSet created = StyleFeatureSet.Create(set);
            AssetDatabase.CreateAsset(created, assetPath);
            return created;
        }
    }
}
