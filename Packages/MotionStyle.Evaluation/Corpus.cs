#nullable enable
using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Text.RegularExpressions;

namespace MotionStyle.Evaluation
{
    /// <summary>One take of a corpus, from its file name <c>{prefix}_{content}_{style}_{take}.bvh</c>.</summary>
    public sealed class CorpusTake
    {
        /// <summary>Creates a take.</summary>
        public CorpusTake(string path, string name, string content, string style, int take)
        {
            Path = path; Name = name; Content = content; Style = style; Take = take;
        }

        /// <summary>The file.</summary>
        public string Path { get; }
        /// <summary>File name without extension, e.g. "dataset-2_walk_active_001".</summary>
        public string Name { get; }
        /// <summary>The action, e.g. "walk".</summary>
        public string Content { get; }
        /// <summary>The style, e.g. "active"; <see cref="Corpus.NeutralStyle"/> for neutral takes.</summary>
        public string Style { get; }
        /// <summary>The take number.</summary>
        public int Take { get; }
        /// <summary>True for a neutral take.</summary>
        public bool IsNeutral => string.Equals(Style, Corpus.NeutralStyle, StringComparison.OrdinalIgnoreCase);

        /// <inheritdoc />
        public override string ToString() => Name;
    }

    /// <summary>
    /// A folder of takes laid out like the Bandai Namco datasets: <c>{prefix}_{content}_{style}_{take}.bvh</c>, where
    /// the prefix may itself hold underscores-free words joined by '-' ("dataset-2"), the take is a number and the style
    /// <c>normal</c> is the neutral. Files that do not match are listed in <see cref="Ignored"/>.
    /// </summary>
    public sealed class Corpus
    {
        /// <summary>The neutral style's name.</summary>
        public const string NeutralStyle = "normal";

        static readonly Regex Pattern = new Regex(@"^(?<prefix>.+)_(?<content>[^_]+)_(?<style>[^_]+)_(?<take>\d+)$", RegexOptions.CultureInvariant);

        Corpus(string folder, List<CorpusTake> takes, List<string> ignored)
        {
            Folder = folder; Takes = takes; Ignored = ignored;
        }

        /// <summary>The folder scanned (or "" for a corpus built from names).</summary>
        public string Folder { get; }
        /// <summary>Every take, sorted by content, style, take number.</summary>
        public IReadOnlyList<CorpusTake> Takes { get; }
        /// <summary>BVH files whose names do not follow the pattern.</summary>
        public IReadOnlyList<string> Ignored { get; }

        /// <summary>Scans <paramref name="folder"/> for <c>*.bvh</c> files (not recursive).</summary>
        /// <exception cref="DirectoryNotFoundException">The folder does not exist.</exception>
        public static Corpus Scan(string folder)
        {
            if (!Directory.Exists(folder)) throw new DirectoryNotFoundException($"Corpus folder '{folder}' does not exist.");
            var files = new List<string>(Directory.GetFiles(folder, "*.bvh"));
            files.Sort(StringComparer.Ordinal);
            return FromPaths(files, folder);
        }

        /// <summary>A corpus from file paths (the names carry content, style and take).</summary>
        public static Corpus FromPaths(IEnumerable<string> paths, string folder = "")
        {
            var takes = new List<CorpusTake>();
            var ignored = new List<string>();
            foreach (string path in paths)
            {
                CorpusTake? take = TryParse(path);
                if (take == null) ignored.Add(path);
                else takes.Add(take);
            }
            takes.Sort((a, b) =>
            {
                int c = string.CompareOrdinal(a.Content, b.Content);
                if (c == 0) c = string.CompareOrdinal(a.Style, b.Style);
                if (c == 0) c = a.Take.CompareTo(b.Take);
                return c != 0 ? c : string.CompareOrdinal(a.Name, b.Name);
            });
            return new Corpus(folder, takes, ignored);
        }

        /// <summary>The take a path names, or null when the name does not follow the pattern.</summary>
        public static CorpusTake? TryParse(string path)
        {
            string name = System.IO.Path.GetFileNameWithoutExtension(path);
            Match m = Pattern.Match(name);
            if (!m.Success) return null;
            if (!int.TryParse(m.Groups["take"].Value, NumberStyles.None, CultureInfo.InvariantCulture, out int take)) return null;
            return new CorpusTake(path, name, m.Groups["content"].Value.ToLowerInvariant(), m.Groups["style"].Value.ToLowerInvariant(), take);
        }

        /// <summary>The contents present, sorted.</summary>
        public IReadOnlyList<string> Contents()
        {
            var set = new SortedSet<string>(StringComparer.Ordinal);
            foreach (CorpusTake t in Takes) set.Add(t.Content);
            return new List<string>(set);
        }

        /// <summary>The non-neutral styles of <paramref name="content"/> (or of every content when null), sorted.</summary>
        public IReadOnlyList<string> Styles(string? content = null)
        {
            var set = new SortedSet<string>(StringComparer.Ordinal);
            foreach (CorpusTake t in Takes)
                if (!t.IsNeutral && (content == null || t.Content == content)) set.Add(t.Style);
            return new List<string>(set);
        }

        /// <summary>Takes of one content and style, by take number.</summary>
        public IReadOnlyList<CorpusTake> TakesOf(string content, string style)
        {
            var list = new List<CorpusTake>();
            foreach (CorpusTake t in Takes)
                if (t.Content == content && t.Style == style) list.Add(t);
            return list;
        }

        /// <summary>The neutral takes of <paramref name="content"/>, by take number.</summary>
        public IReadOnlyList<CorpusTake> Neutrals(string content) => TakesOf(content, NeutralStyle);
    }
}
