using System;
using System.IO;
using System.Text.RegularExpressions;
using MotionStyle.Authoring.Extraction;
using MotionStyle.Core.Motion;
using MotionStyle.Core.Serialization;

namespace MotionStyle.Cli.Commands;

/// <summary>One place that turns expected failures into a one-line message and an exit code.</summary>
public static class CliErrors
{
    /// <summary>Exit code for bad input or usage.</summary>
    public const int InputError = 2;

    /// <summary>Runs <paramref name="body"/>; expected failures print "error: ..." to stderr and return <see cref="InputError"/>.</summary>
    public static int Run(Func<int> body)
    {
        try
        {
            return body();
        }
        catch (Exception e) when (IsExpected(e))
        {
            Console.Error.WriteLine("error: " + OneLine(e));
            return InputError;
        }
        catch (OutOfMemoryException)
        {
            // The documented bounds (apply's output, extraction's clip length) keep valid input far below this; a heap
            // limit smaller than they need ends here, in one line, not in a stack trace.
            Console.Error.WriteLine("error: out of memory: the input needs more than this process may allocate (see README, valid input at its limits)");
            return InputError;
        }
    }

    /// <summary>
    /// Runs <paramref name="body"/>; an expected failure is raised again with <paramref name="place"/> (the files involved)
    /// in front, for steps such as binding a set to a clip whose errors know the JSON path but not the file.
    /// </summary>
    public static T Naming<T>(string place, Func<T> body)
    {
        try
        {
            return body();
        }
        catch (Exception e) when (IsExpected(e) && e is not CliInputException)
        {
            string message = OneLine(e);
            throw new CliInputException(message.StartsWith(place, StringComparison.Ordinal) ? message : place + ": " + message, e);
        }
    }

    /// <summary>
    /// The message on one line of at most <see cref="ErrorText.MaxMessageLength"/> characters, without .NET's
    /// " (Parameter 'x')" suffix, which reads as ours to a user ("Actual value was 20." becomes "(got 20)").
    /// </summary>
    public static string OneLine(Exception e) => OneLine(e.Message);

    /// <summary><see cref="OneLine(Exception)"/> of a message.</summary>
    public static string OneLine(string message) =>
        ErrorText.OneLine(ParameterSuffix.Replace(message, m => m.Groups[1].Success ? $" (got {m.Groups[1].Value.Trim()})" : ""));

    // " (Parameter 'name')", optionally followed by the line "Actual value was X." (ArgumentOutOfRangeException).
    static readonly Regex ParameterSuffix = new Regex(@"\s*\(Parameter '[^']*'\)(?:\s*Actual value was (.*?)\.?\s*$)?", RegexOptions.Singleline | RegexOptions.CultureInvariant);

    /// <summary>Failures that come from the input rather than from a bug.</summary>
    public static bool IsExpected(Exception e) =>
        e is MotionFormatException || e is MotionDataException || e is FormatException || e is ArgumentException || e is IOException || e is UnauthorizedAccessException
        || e is InvalidOperationException || e is CliInputException;
}

/// <summary>An input error whose message already names the files and place (see <see cref="CliErrors.Naming{T}"/>).</summary>
public sealed class CliInputException : Exception
{
    /// <summary>Creates the exception.</summary>
    public CliInputException(string message, Exception inner) : base(message, inner) { }
}
