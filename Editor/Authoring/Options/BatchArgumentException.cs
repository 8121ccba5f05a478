#nullable enable
using System;

namespace MotionStyle.Authoring.Options
{
    /// <summary>A command-line argument of the batch entry point is missing, unknown or malformed; the message says which and how to fix it.</summary>
    public sealed class BatchArgumentException : ArgumentException
    {
        /// <summary>Creates the exception.</summary>
        public BatchArgumentException(string message, string? argument = null) : base(message) { Argument = argument; }

        /// <summary>The offending argument ("-styleFolder"), or null when the problem is not one argument.</summary>
        public string? Argument { get; }
    }
}
