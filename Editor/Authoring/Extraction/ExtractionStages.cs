#nullable enable
using System.Collections.Generic;
using System.Diagnostics;

namespace MotionStyle.Authoring.Extraction
{
    /// <summary>
    /// Where one extraction's time went, milliseconds per stage in the order they ran (a batch's timings.json lists them
    /// per clip): what a user who finds a batch slow looks at first, and what a change to one stage is measured by.
    /// </summary>
    public sealed class ExtractionStages
    {
        readonly List<KeyValuePair<string, double>> _stages = new List<KeyValuePair<string, double>>();
        long _start = Stopwatch.GetTimestamp();

        /// <summary>Stage names and their milliseconds, in the order they ran.</summary>
        public IReadOnlyList<KeyValuePair<string, double>> Milliseconds => _stages;

        /// <summary>Ends the stage running since the last mark (or since construction) as <paramref name="stage"/>.</summary>
        internal void Mark(string stage)
        {
            long now = Stopwatch.GetTimestamp();
            _stages.Add(new KeyValuePair<string, double>(stage, (now - _start) * 1000.0 / Stopwatch.Frequency));
            _start = now;
        }
    }
}
