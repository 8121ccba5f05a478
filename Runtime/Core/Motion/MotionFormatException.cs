#nullable enable
using System;

namespace MotionStyle.Core.Motion
{
    /// <summary>Malformed or unusable motion input. The message names the file, the line or frame, and what was wrong.</summary>
    public sealed class MotionFormatException : FormatException
    {
        /// <summary>Creates the exception.</summary>
        public MotionFormatException(string file, int line, string problem, Exception? inner = null)
            : base(Format(file, line, problem), inner)
        {
            File = file;
            Line = line;
            Problem = problem;
        }

        /// <summary>The file (or source name) that was being read.</summary>
        public string File { get; }
        /// <summary>1-based line number, or 0 when the problem is not tied to a line.</summary>
        public int Line { get; }
        /// <summary>What was wrong, without the location.</summary>
        public string Problem { get; }

        static string Format(string file, int line, string problem) =>
            line > 0 ? $"{file}:{line}: {problem}" : $"{file}: {problem}";
    }
}
