#nullable enable
using System;
using System.Collections.Generic;
using System.Globalization;
using System.Text;
using MotionStyle.Authoring.Alignment;
using MotionStyle.Authoring.AssetWriting;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;

namespace MotionStyle.Authoring.Options
{
    /// <summary>
    /// The headless batch conversion's command line, e.g.
    /// <c>Unity -batchmode -quit -projectPath P -executeMethod MotionStyle.Editor.BatchConverter.RunFromCommandLine
    /// -styleFolder Assets/Mocap/Styled -neutralFolder Assets/Mocap/Neutral -outputFolder Assets/Styles</c>.
    /// Only this tool's own options are read; every other argument (Unity's, another tool's, their values, the executable
    /// path) is skipped, so no table of Unity's flags has to follow Unity's releases. An unknown option within a typo of
    /// one of ours is an error, so a misspelt option never silently falls back to a default. Options are case-insensitive.
    /// </summary>
    public sealed class BatchArguments
    {
        /// <summary>Folder of stylistic clips (project path under Assets/ or Packages/).</summary>
        public string StyleFolder { get; private set; } = "";
        /// <summary>Folder of neutral clips: the library.</summary>
        public string NeutralFolder { get; private set; } = "";
        /// <summary>Folder the SF set assets are written to (under Assets/; created when missing).</summary>
        public string OutputFolder { get; private set; } = "";
        /// <summary>Replace existing assets of the same name instead of writing "Name 1.sfset.asset".</summary>
        public bool Overwrite { get; private set; }
        /// <summary>Also take clips from subfolders.</summary>
        public bool Recursive { get; private set; }
        /// <summary>File the JSON summary is written to (relative to the project folder, or absolute); null for none.</summary>
        public string? SummaryPath { get; private set; }
        /// <summary>The extraction settings the options give.</summary>
        public ExtractorSettings Settings { get; private set; } = new ExtractorSettings();

        enum Arity { Flag, Value }

        sealed class Option
        {
            public Option(string name, Arity arity, string help) { Name = name; Arity = arity; Help = help; }
            public string Name { get; }
            public Arity Arity { get; }
            public string Help { get; }
        }

        // The folders and switches of the batch itself, then every extraction option of the one surface (ExtractionChoices,
        // the CLI's fourteen, by their batch names).
        static readonly Option[] Options = BuildOptions();

        static Option[] BuildOptions()
        {
            var options = new List<Option>
            {
                new Option("-styleFolder", Arity.Value, "folder of stylistic clips (required)"),
                new Option("-neutralFolder", Arity.Value, "folder of neutral clips, the library (required)"),
                new Option("-outputFolder", Arity.Value, "folder under Assets/ for the SF set assets (required)"),
                new Option("-recursive", Arity.Flag, "also take clips from subfolders"),
                new Option("-overwrite", Arity.Flag, "replace assets of the same name instead of adding ' 1', ' 2' ..."),
                new Option("-summary", Arity.Value, "write the JSON summary to this file"),
                new Option("-rig", Arity.Value, Words(OptionChoices.Words<RigType>()) + " (default auto)"),
                new Option("-weights", Arity.Value, "gait | uniform DOF weight preset (default gait)"),
            };
            foreach (ExtractionOption o in ExtractionChoices.All)
                options.Add(new Option(o.BatchName, o.IsFlag ? Arity.Flag : Arity.Value, o.Help));
            options.Add(new Option("-allowUnknownArgs", Arity.Flag, "skip arguments this tool does not know instead of failing"));
            return options.ToArray();
        }

        /// <summary>The options with one line of help each.</summary>
        public static string Usage
        {
            get
            {
                var sb = new StringBuilder("Motion Style batch conversion options:\n");
                foreach (Option o in Options)
                    sb.Append("  ").Append((o.Name + (o.Arity == Arity.Value ? " <value>" : "")).PadRight(28)).Append(o.Help).Append('\n');
                return sb.ToString();
            }
        }

        /// <summary>
        /// Parses a whole command line as <c>Environment.GetCommandLineArgs()</c> gives it (the first element is the
        /// executable when it does not start with '-').
        /// </summary>
        /// <exception cref="BatchArgumentException">A required option is missing, an option is unknown, repeated or lacks its value, or a value is malformed.</exception>
        public static BatchArguments Parse(IReadOnlyList<string> commandLine)
        {
            if (commandLine == null) throw new ArgumentNullException(nameof(commandLine));
            var values = new Dictionary<string, string?>(StringComparer.Ordinal);
            var unknown = new List<string>();
            bool allowUnknown = false;
            foreach (string a in commandLine)
                if (string.Equals(a, "-allowUnknownArgs", StringComparison.OrdinalIgnoreCase)) allowUnknown = true;

            int i = commandLine.Count > 0 && !IsOption(commandLine[0]) ? 1 : 0;
            for (; i < commandLine.Count; i++)
            {
                string arg = commandLine[i] ?? "";
                Option? option = Find(arg);
                if (option != null)
                {
                    if (values.ContainsKey(option.Name))
                        throw new BatchArgumentException($"{option.Name} is given twice.", option.Name);
                    if (option.Arity == Arity.Flag) { values[option.Name] = null; continue; }
                    if (i + 1 >= commandLine.Count || IsOption(commandLine[i + 1]) || string.IsNullOrWhiteSpace(commandLine[i + 1]))
                        throw new BatchArgumentException($"{option.Name} needs a value: {option.Help}.", option.Name);
                    values[option.Name] = commandLine[++i];
                    continue;
                }
                // Everything else belongs to Unity or another tool (Unity's own list grows with each release): skipped,
                // values included, unless it is an option within a typo of one of ours, which must not fall back to a default.
                if (!IsOption(arg) || Nearest(arg) == null) continue;
                if (allowUnknown) continue;
                unknown.Add(arg);
            }
            if (unknown.Count > 0)
            {
                string first = unknown[0];
                string? near = Nearest(first);
                string what = $"Unknown argument '{first}'";
                throw new BatchArgumentException(
                    what + (near != null ? $"; did you mean {near}?" : ".") +
                    (unknown.Count > 1 ? $" Also not understood: {string.Join(" ", unknown.GetRange(1, unknown.Count - 1))}." : "") +
                    " Pass -allowUnknownArgs to skip arguments meant for something else.\n" + Usage, first);
            }

            var result = new BatchArguments
            {
                StyleFolder = Folder(values, "-styleFolder"),
                NeutralFolder = Folder(values, "-neutralFolder"),
                OutputFolder = Folder(values, "-outputFolder"),
                Overwrite = values.ContainsKey("-overwrite"),
                Recursive = values.ContainsKey("-recursive"),
                SummaryPath = values.TryGetValue("-summary", out string? summary) ? summary : null,
            };
            if (!AssetNaming.IsUnderAssets(result.OutputFolder))
                throw new BatchArgumentException($"-outputFolder must be 'Assets' or a folder under it, got '{result.OutputFolder}'.", "-outputFolder");
            result.Settings = ParseSettings(values);
            return result;
        }

        static ExtractorSettings ParseSettings(Dictionary<string, string?> values)
        {
            var s = new ExtractorSettings();
            if (values.TryGetValue("-rig", out string? rig))
                s.Rig = Choice(() => OptionChoices.Parse<RigType>(rig, "-rig"), "-rig");
            if (values.TryGetValue("-weights", out string? weights))
                s.Weights = Choice(() => OptionChoices.Parse(weights, "-weights", ("gait", true), ("uniform", false)), "-weights") ? BodyPartWeights.Gait() : BodyPartWeights.Uniform();
            bool hasSegment = values.ContainsKey("-cotwSegment"), hasSlack = values.ContainsKey("-cotwSlack");
            if (hasSegment != hasSlack)
                throw new BatchArgumentException("Give -cotwSegment and -cotwSlack together, or neither (both are then searched).", hasSegment ? "-cotwSlack" : "-cotwSegment");
            // Each extraction option through the one parser on its own first, so an error names the option it is about.
            foreach (ExtractionOption o in ExtractionChoices.All)
            {
                if (!values.TryGetValue(o.BatchName, out string? word)) continue;
                var alone = new ExtractionChoices();
                alone[o.Key] = o.IsFlag ? "true" : word;
                try { alone.ToOptions(x => x.BatchName); }
                catch (ArgumentException e) { throw new BatchArgumentException(FirstLine(e.Message), o.BatchName); }
                s.Choices[o.Key] = alone[o.Key];
            }
            try { s.Validate(); }
            catch (ArgumentException e) when (!(e is ArgumentOutOfRangeException))
            {
                // The one parser's message starts with the option it is about ("-omegaGrid: ...").
                string message = FirstLine(e.Message);
                int colon = message.IndexOf(':');
                throw new BatchArgumentException(message, colon > 0 ? message.Substring(0, colon) : "-analysisRate");
            }
            catch (ArgumentOutOfRangeException e)
            {
                string arg = e.ParamName switch
                {
                    nameof(ExtractorSettings.CotwSegmentFrames) => "-cotwSegment",
                    nameof(ExtractorSettings.CotwSlackFrames) => "-cotwSlack",
                    "AnalysisFrameRate" => "-analysisRate",
                    _ => "-analysisRate",
                };
                throw new BatchArgumentException($"{arg}: {FirstLine(e.Message)}", arg);
            }
            return s;
        }

        static string Folder(Dictionary<string, string?> values, string name)
        {
            if (!values.TryGetValue(name, out string? v))
                throw new BatchArgumentException($"Missing {name} <folder>: {Find(name)!.Help}.\n{Usage}", name);
            try { return AssetNaming.NormalizeFolder(v!); }
            catch (ArgumentException e) { throw new BatchArgumentException($"{name}: {FirstLine(e.Message)}", name); }
        }

        // The choice's word parsed by the one option parser (the CLI's too), its error carrying the argument.
        static T Choice<T>(Func<T> parse, string name)
        {
            try { return parse(); }
            catch (ArgumentException e) { throw new BatchArgumentException(e.Message, name); }
        }

        static Option? Find(string arg)
        {
            foreach (Option o in Options)
                if (string.Equals(o.Name, arg, StringComparison.OrdinalIgnoreCase)) return o;
            return null;
        }

        // The option of ours that arg is a typo of: within one edit per four characters of its name (at least one), so
        // "-outputFoler" is caught while Unity's "-quit" or "-nographics" are not ours to judge.
        static string? Nearest(string arg)
        {
            string? best = null;
            int bestDistance = int.MaxValue;
            foreach (Option o in Options)
            {
                int d = Distance(arg.ToLowerInvariant(), o.Name.ToLowerInvariant());
                if (d <= Math.Max(1, o.Name.Length / 4) && d < bestDistance) { bestDistance = d; best = o.Name; }
            }
            return best;
        }

        // Levenshtein distance, for "did you mean".
        static int Distance(string a, string b)
        {
            var row = new int[b.Length + 1];
            for (int j = 0; j <= b.Length; j++) row[j] = j;
            for (int i = 1; i <= a.Length; i++)
            {
                int diagonal = row[0];
                row[0] = i;
                for (int j = 1; j <= b.Length; j++)
                {
                    int above = row[j];
                    row[j] = Math.Min(Math.Min(row[j] + 1, row[j - 1] + 1), diagonal + (a[i - 1] == b[j - 1] ? 0 : 1));
                    diagonal = above;
                }
            }
            return row[b.Length];
        }

        static string Words(string[] words) => string.Join(" | ", words);

        static bool IsOption(string? s) => s != null && s.Length > 1 && s[0] == '-' && !char.IsDigit(s[1]) && s[1] != '.';

        static string FirstLine(string message)
        {
            int nl = message.IndexOf('\n');
            string s = nl < 0 ? message : message.Substring(0, nl);
            int paren = s.IndexOf(" (Parameter '", StringComparison.Ordinal);
            return (paren < 0 ? s : s.Substring(0, paren)).Trim();
        }
    }
}
