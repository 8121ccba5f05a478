#nullable enable
using System;

namespace MotionStyle.Authoring.Extraction
{
    /// <summary>
    /// A clip that was read correctly but cannot be used as asked: too short to analyse, constant, not a gait where a
    /// gait is needed. The message names the clip and what is wrong with it. Distinct from
    /// <see cref="Core.Motion.MotionFormatException"/> (a file that cannot be read) and from <see cref="ArgumentException"/>
    /// (a caller's mistake: nulls, mismatched arrays, absurd settings), so a batch can report the clip and go on.
    /// </summary>
    public sealed class MotionDataException : Exception
    {
        /// <summary>Creates the exception for <paramref name="clip"/>; <paramref name="problem"/> completes the sentence "Clip 'name' ...".</summary>
        public MotionDataException(string clip, string problem, Exception? inner = null)
            : base($"Clip '{clip}' {problem}", inner)
        {
            Clip = clip;
            Problem = problem;
        }

        /// <summary>The clip's name.</summary>
        public string Clip { get; }
        /// <summary>What is wrong with it, without the name.</summary>
        public string Problem { get; }
    }
}
