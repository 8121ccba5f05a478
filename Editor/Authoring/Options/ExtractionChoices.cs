#nullable enable
using System;
using System.Collections.Generic;
using System.Globalization;
using MotionStyle.Authoring.Alignment;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using MotionStyle.Core.Serialization;

namespace MotionStyle.Authoring.Options
{
    /// <summary>One extraction option as every front door names it: the CLI (<c>--cue-fit</c>), the Unity batch (<c>-cueFit</c>) and the window.</summary>
    public sealed class ExtractionOption
    {
        internal ExtractionOption(string key, string batchName, string help, bool isFlag = false)
        {
            Key = key; BatchName = batchName; Help = help; IsFlag = isFlag;
        }

        /// <summary>The option's key and CLI name without the dashes ("cue-fit").</summary>
        public string Key { get; }
        /// <summary>The CLI's name ("--cue-fit").</summary>
        public string CliName => "--" + Key;
        /// <summary>The Unity batch's name ("-cueFit").</summary>
        public string BatchName { get; }
        /// <summary>One line of help, with the default.</summary>
        public string Help { get; }
        /// <summary>A switch (present or not: "true"/"false" as a word) rather than a value.</summary>
        public bool IsFlag { get; }
    }

    /// <summary>
    /// The one option surface of extraction: the 15 options of <c>extract</c> and <c>batch</c>, as words keyed by
    /// <see cref="ExtractionOption.Key"/>, and the one parser that turns them into Core's <see cref="ExtractionOptions"/>.
    /// The CLI fills it from its command line, the Unity batch from <c>-executeMethod</c>'s, the extractor window from
    /// its fields and its advanced foldout; an unset option keeps <see cref="ExtractionOptions"/>' default, so no front
    /// door has defaults of its own.
    /// </summary>
    public sealed class ExtractionChoices
    {
        /// <summary>Every option, in the CLI's order.</summary>
        public static readonly IReadOnlyList<ExtractionOption> All = new[]
        {
            new ExtractionOption("dof-mode", "-dofMode", "Rotation DOFs: logMap (default) or euler (the paper's joint angles)."),
            new ExtractionOption("omega-mode", "-omegaMode", "perDof (argmax J per DOF, default) or sequence (argmax J_seq)."),
            new ExtractionOption("cue-fit", "-cueFit", "leastSquares (default) or interpolating (the paper)."),
            new ExtractionOption("alignment", "-alignment", "auto (phase for gaits, default), phase or cotw."),
            new ExtractionOption("fps", "-analysisRate", "Analysis rate, Hz (default 60)."),
            new ExtractionOption("omega-grid", "-omegaGrid", "min:step:max in Hz (default 0.5:0.25:15)."),
            new ExtractionOption("omega-tolerance", "-omegaTolerance", "Where omega stops on J(omega): 0 the first maximum (default), above 0 the lowest omega whose J is within this of the maximum (the paper's 'as soon as')."),
            new ExtractionOption("cotw-segment", "-cotwSegment", "CoTW segment length, frames at the analysis rate (default: searched)."),
            new ExtractionOption("cotw-slack", "-cotwSlack", "CoTW slack, frames (default: searched)."),
            new ExtractionOption("cotw-slack-mode", "-cotwSlackMode", "boundary (each boundary within slack of nominal, default) or cumulative (Nielsen's COW: shifts add up, boundary i within min(i, N-i) x slack)."),
            new ExtractionOption("neutral-search", "-neutralSearch", "screened (default: one CoTW configuration per candidate, the grid for the winner) or exhaustive (the grid for every candidate)."),
            new ExtractionOption("temporal", "-temporal", "The set's temporal feature: cycle (gait-cycle period ratio where both clips are gaits, default) or length (the paper's Eq. 14, take durations). The speed ratio is kept either way."),
            new ExtractionOption("residual", "-residual", "Gaits: the movement the cycle form does not explain, played on the output's own time: highpass (only above the fold's harmonics, default), all, or off."),
            new ExtractionOption("weight", "-weight", "JOINT=W overrides of the gait weights (comma-separated; the CLI's --weight repeats). Joints of BVH rigs; Unity humanoid muscles take the body-part weights."),
            new ExtractionOption("keep-signals", "-keepSignals", "Also write the per-frame movement, posture, warp path, neutral signals and J(omega) curves of gait sets; by default a gait set holds its cycle form only.", isFlag: true),
        };

        readonly Dictionary<string, string> _words = new Dictionary<string, string>(StringComparer.Ordinal);

        /// <summary>The option of <paramref name="key"/> (a key or a CLI or batch name, any case); null when there is none.</summary>
        public static ExtractionOption? Find(string key)
        {
            if (key == null) throw new ArgumentNullException(nameof(key));
            foreach (ExtractionOption o in All)
                if (string.Equals(o.Key, key, StringComparison.OrdinalIgnoreCase) || string.Equals(o.CliName, key, StringComparison.OrdinalIgnoreCase)
                    || string.Equals(o.BatchName, key, StringComparison.OrdinalIgnoreCase)) return o;
            return null;
        }

        /// <summary>The word given for <paramref name="key"/>; null (or empty, to clear it) keeps the default.</summary>
        /// <exception cref="ArgumentException">No option has that key.</exception>
        public string? this[string key]
        {
            get => _words.TryGetValue(Known(key).Key, out string? w) ? w : null;
            set
            {
                string k = Known(key).Key;
                if (string.IsNullOrWhiteSpace(value)) _words.Remove(k); else _words[k] = value!.Trim();
            }
        }

        /// <summary>The options given a word, in <see cref="All"/>'s order.</summary>
        public IEnumerable<ExtractionOption> Given()
        {
            foreach (ExtractionOption o in All) if (_words.ContainsKey(o.Key)) yield return o;
        }

        /// <summary>Whether the set is written with its per-frame signals (<c>keep-signals</c>).</summary>
        public bool KeepSignals => Flag("keep-signals");

        /// <summary>An independent copy.</summary>
        public ExtractionChoices Clone()
        {
            var copy = new ExtractionChoices();
            foreach (KeyValuePair<string, string> kv in _words) copy._words[kv.Key] = kv.Value;
            return copy;
        }

        /// <summary>
        /// Core's options for these words (unset ones at <see cref="ExtractionOptions"/>' defaults), validated. Errors name
        /// the option by <paramref name="name"/> (the CLI's names by default; the batch passes its own).
        /// </summary>
        /// <exception cref="ArgumentException">A word is not one of its option's, or a value is out of range; the message names the option.</exception>
        public ExtractionOptions ToOptions(Func<ExtractionOption, string>? name = null)
        {
            name ??= o => o.CliName;
            string N(string key) => name(Known(key));
            var o = new ExtractionOptions();
            if (this["fps"] is string fps) o.AnalysisFrameRate = Rate(fps, N("fps"));
            if (this["omega-tolerance"] is string tolerance)
                o.OmegaTolerance = TryNumber(tolerance, out double t) ? t : throw new ArgumentException($"{N("omega-tolerance")} needs a number, got '{tolerance}'.");
            if (this["dof-mode"] is string dof) o.RotationMode = OptionChoices.Parse<RotationMode>(dof, N("dof-mode"));
            if (this["omega-mode"] is string omega) o.OmegaMode = OptionChoices.Parse<OmegaMode>(omega, N("omega-mode"));
            if (this["cue-fit"] is string cue) o.CueFit = OptionChoices.Parse<CueFit>(cue, N("cue-fit"));
            if (this["alignment"] is string alignment) o.Alignment = OptionChoices.Parse<AlignmentMode>(alignment, N("alignment"));
            if (this["neutral-search"] is string search) o.NeutralSearch = OptionChoices.Parse<NeutralSearch>(search, N("neutral-search"));
            if (this["temporal"] is string temporal) o.Temporal = OptionChoices.Parse<TemporalRatio>(temporal, N("temporal"));
            o.Cotw = new CotwOptions
            {
                SegmentLengthFrames = this["cotw-segment"] is string segment ? Integer(segment, N("cotw-segment")) : (int?)null,
                SlackFrames = this["cotw-slack"] is string slack ? Integer(slack, N("cotw-slack")) : (int?)null,
                SlackMode = this["cotw-slack-mode"] is string mode ? OptionChoices.Parse<CotwSlackMode>(mode, N("cotw-slack-mode")) : CotwSlackMode.PerBoundary,
            };
            if (this["residual"] is string residual)
                switch (OptionChoices.Parse(residual, N("residual"), ("highpass", 0), ("all", 1), ("off", 2)))
                {
                    case 1: o.ResidualCutoffHarmonics = 0; break;
                    case 2: o.MovementResidual = false; break;
                }
            if (this["omega-grid"] is string grid)
            {
                string[] p = grid.Split(':');
                if (p.Length != 3 || !TryNumber(p[0], out double lo) || !TryNumber(p[1], out double step) || !TryNumber(p[2], out double hi))
                    throw new ArgumentException($"{N("omega-grid")} '{grid}' is not min:step:max in Hz.");
                o.OmegaMinHz = lo; o.OmegaStepHz = step; o.OmegaMaxHz = hi;
            }
            if (this["weight"] is string weights)
            {
                var map = new Dictionary<string, double>(StringComparer.OrdinalIgnoreCase);
                foreach (string raw in weights.Split(','))
                {
                    string kv = raw.Trim();
                    if (kv.Length == 0) continue;
                    int eq = kv.IndexOf('=');
                    if (eq <= 0 || !TryNumber(kv.Substring(eq + 1), out double w) || w < 0)
                        throw new ArgumentException($"{N("weight")} '{kv}' is not JOINT=W with W a finite number >= 0.");
                    map[kv.Substring(0, eq)] = w;
                }
                if (map.Count > 0) o.WeightOfJoint = joint => map.TryGetValue(joint, out double w) ? w : GaitWeights.ForJoint(joint);
            }
            try { o.Validate(); }
            catch (ArgumentOutOfRangeException e)
            {
                string option = e.ParamName switch
                {
                    nameof(ExtractionOptions.AnalysisFrameRate) => N("fps"),
                    nameof(ExtractionOptions.OmegaMinHz) or nameof(ExtractionOptions.OmegaMaxHz) or nameof(ExtractionOptions.OmegaStepHz) => N("omega-grid"),
                    "SegmentLengthFrames" => N("cotw-segment"),
                    "SlackFrames" => N("cotw-slack"),
                    _ => e.ParamName ?? "extraction option",
                };
                string message = e.Message;
                int cut = message.IndexOf(" (Parameter '", StringComparison.Ordinal);
                if (cut < 0) cut = message.IndexOf('\n');
                if (cut >= 0) message = message.Substring(0, cut);
                throw new ArgumentException($"{option}: {message.Trim()}" + (e.ActualValue != null ? $" (got {Convert.ToString(e.ActualValue, CultureInfo.InvariantCulture)})" : ""), e);
            }
            return o;
        }

        bool Flag(string key) => this[key] is string w && !string.Equals(w, "false", StringComparison.OrdinalIgnoreCase);

        static ExtractionOption Known(string key) =>
            Find(key) ?? throw new ArgumentException($"'{key}' is not an extraction option.", nameof(key));

        static bool TryNumber(string s, out double value) =>
            NumberText.TryParse(s.Trim().AsSpan(), out value) && !double.IsInfinity(value); // not double.Parse: Mono's is 1 ulp off at times

        static double Rate(string s, string option) =>
            TryNumber(s, out double v) ? v : throw new ArgumentException($"{option} needs a rate in Hz (e.g. 60), got '{s}'.");

        static int Integer(string s, string option) =>
            int.TryParse(s, NumberStyles.Integer, CultureInfo.InvariantCulture, out int v) ? v : throw new ArgumentException($"{option} needs a whole number of frames, got '{s}'.");
    }
}
