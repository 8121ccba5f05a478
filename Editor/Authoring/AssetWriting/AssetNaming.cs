#nullable enable
using System;
using System.Collections.Generic;
using System.Text;

namespace MotionStyle.Authoring.AssetWriting
{
    /// <summary>
    /// Project-relative asset paths ('/'-separated, from "Assets/") for what the editor writes: SF set assets named after
    /// their stylistic clip ("Sad Walk.sfset.asset") and baked clips. <c>AssetDatabase.CreateAsset</c> overwrites silently,
    /// so names are made unique against a predicate ("Sad Walk 1.sfset.asset", "Sad Walk 2.sfset.asset" ...).
    /// </summary>
    public static class AssetNaming
    {
        /// <summary>Extension of SF set assets.</summary>
        public const string StyleSetExtension = ".sfset.asset";
        /// <summary>Extension of SF set JSON files.</summary>
        public const string StyleSetJsonExtension = ".sfset.json";

        /// <summary>The SF set file the CLI writes and Unity imports (JSON text); <see cref="StyleSetJsonExtension"/> files are still read.</summary>
        public const string StyleSetFileExtension = MotionStyle.Core.Serialization.SfSetJson.FileExtension;
        /// <summary>Extension of animation clips.</summary>
        public const string ClipExtension = ".anim";
        /// <summary>Highest suffix tried before giving up.</summary>
        public const int MaxSuffix = 9999;

        const string Invalid = "/\\:*?\"<>|";

        /// <summary>
        /// A file-name-safe version of <paramref name="name"/>: characters invalid in file names on any platform and
        /// control characters become '_', surrounding spaces and dots go; an empty result is "Unnamed".
        /// </summary>
        public static string SanitizeFileName(string? name)
        {
            var sb = new StringBuilder((name ?? "").Length);
            foreach (char c in name ?? "")
                sb.Append(c < 32 || Invalid.IndexOf(c) >= 0 ? '_' : c);
            string s = sb.ToString().Trim(' ', '.', '\t');
            return s.Length == 0 ? "Unnamed" : s;
        }

        /// <summary>
        /// A folder path in the AssetDatabase's form: '/'-separated, no trailing separator ("Assets\\Styles\\" -&gt; "Assets/Styles").
        /// </summary>
        /// <exception cref="ArgumentException">Empty, absolute, or containing "..".</exception>
        public static string NormalizeFolder(string folder)
        {
            if (string.IsNullOrWhiteSpace(folder)) throw new ArgumentException("The folder is empty.", nameof(folder));
            string f = folder.Trim().Replace('\\', '/');
            if (f.StartsWith("/", StringComparison.Ordinal) || f.Length > 1 && f[1] == ':')
                throw new ArgumentException($"'{folder}' is absolute; give a project path such as 'Assets/Styles'.", nameof(folder));
            string[] parts = f.Split(new[] { '/' }, StringSplitOptions.RemoveEmptyEntries);
            foreach (string p in parts)
                if (p == "..") throw new ArgumentException($"'{folder}' leaves the project ('..').", nameof(folder));
            return string.Join("/", parts);
        }

        /// <summary>True for "Assets" and paths under it (where assets can be written).</summary>
        public static bool IsUnderAssets(string path)
        {
            if (path == null) return false;
            string p = path.Replace('\\', '/');
            return p == "Assets" || p.StartsWith("Assets/", StringComparison.Ordinal);
        }

        /// <summary>
        /// The first free path among "folder/base ext", "folder/base 1 ext", "folder/base 2 ext" ... where
        /// <paramref name="isTaken"/> says which are taken (compare case-insensitively: asset paths are on most file systems).
        /// </summary>
        /// <exception cref="InvalidOperationException">Every suffix up to <see cref="MaxSuffix"/> is taken.</exception>
        public static string UniquePath(string folder, string baseName, string extension, Func<string, bool> isTaken)
        {
            if (isTaken == null) throw new ArgumentNullException(nameof(isTaken));
            if (extension == null) throw new ArgumentNullException(nameof(extension));
            string dir = NormalizeFolder(folder);
            string name = SanitizeFileName(baseName);
            for (int i = 0; i <= MaxSuffix; i++)
            {
                string candidate = dir + "/" + (i == 0 ? name : name + " " + i) + extension;
                if (!isTaken(candidate)) return candidate;
            }
            throw new InvalidOperationException($"Every name from '{name}{extension}' to '{name} {MaxSuffix}{extension}' is taken in '{dir}'.");
        }

        /// <summary>Unique path of the SF set asset extracted from the clip named <paramref name="styleClipName"/>.</summary>
        public static string StyleSetPath(string folder, string styleClipName, Func<string, bool> isTaken) =>
            UniquePath(folder, styleClipName, StyleSetExtension, isTaken);

        /// <summary>Unique path of a baked clip: "&lt;neutral&gt; (&lt;style&gt;).anim".</summary>
        public static string BakedClipPath(string folder, string neutralClipName, string styleName, Func<string, bool> isTaken) =>
            UniquePath(folder, SanitizeFileName(neutralClipName) + " (" + SanitizeFileName(styleName) + ")", ClipExtension, isTaken);

        /// <summary>
        /// The style name of an SF set file or asset: its file name without ".sfset.asset", ".sfset.json", ".asset" or
        /// ".sfset" ("Assets/Styles/Sad Walk.sfset.asset" -&gt; "Sad Walk"; an asset named "Sad Walk.sfset" -&gt; "Sad Walk").
        /// </summary>
        public static string StyleNameOf(string path)
        {
            if (path == null) throw new ArgumentNullException(nameof(path));
            string p = path.Replace('\\', '/');
            string file = p.Substring(p.LastIndexOf('/') + 1);
            foreach (string ext in new[] { StyleSetExtension, StyleSetJsonExtension, ".asset", ".json", ".sfset" })
                if (file.EndsWith(ext, StringComparison.OrdinalIgnoreCase)) return file.Substring(0, file.Length - ext.Length);
            return file;
        }
    }

    /// <summary>
    /// Hands out unique asset paths for a run that writes several assets: a path is taken when the project has it
    /// (the predicate) or when this run already handed it out (so two clips named "Walk" in one batch become "Walk" and
    /// "Walk 1", even inside <c>AssetDatabase.StartAssetEditing</c>, where new assets are not visible yet).
    /// </summary>
    public sealed class AssetPathReservations
    {
        readonly Func<string, bool> _existsInProject;
        readonly HashSet<string> _reserved = new HashSet<string>(StringComparer.OrdinalIgnoreCase);

        /// <summary>Creates reservations over a project-existence predicate.</summary>
        public AssetPathReservations(Func<string, bool> existsInProject)
        {
            _existsInProject = existsInProject ?? throw new ArgumentNullException(nameof(existsInProject));
        }

        /// <summary>Paths handed out so far.</summary>
        public int Count => _reserved.Count;

        /// <summary>True when <paramref name="path"/> is in the project or reserved.</summary>
        public bool IsTaken(string path) => _reserved.Contains(path) || _existsInProject(path);

        /// <summary>Reserves and returns a unique SF set path for <paramref name="styleClipName"/>.</summary>
        public string ReserveStyleSet(string folder, string styleClipName) => Reserve(AssetNaming.StyleSetPath(folder, styleClipName, IsTaken));

        /// <summary>Reserves and returns a unique baked-clip path.</summary>
        public string ReserveBakedClip(string folder, string neutralClipName, string styleName) =>
            Reserve(AssetNaming.BakedClipPath(folder, neutralClipName, styleName, IsTaken));

        /// <summary>
        /// Reserves the plain path "folder/name.sfset.asset" whether or not it exists (overwrite mode); a second clip of
        /// the same name in this run still gets a suffix.
        /// </summary>
        public string ReserveStyleSetOverwriting(string folder, string styleClipName) =>
            Reserve(AssetNaming.StyleSetPath(folder, styleClipName, p => _reserved.Contains(p)));

        string Reserve(string path)
        {
            _reserved.Add(path);
            return path;
        }
    }
}
