#nullable enable
namespace MotionStyle.Core.Serialization
{
    /// <summary>
    /// Shapes text that goes into error messages: an offending token is quoted only up to a fixed length (a 1 MB channel
    /// name must not become a 1 MB message), and a message stays on one line.
    /// </summary>
    public static class ErrorText
    {
        /// <summary>Characters of an offending token quoted in a message; the rest is replaced by "...".</summary>
        public const int MaxTokenLength = 40;
        /// <summary>Longest message the command-line tool prints for one error, characters.</summary>
        public const int MaxMessageLength = 500;

        /// <summary><paramref name="token"/> cut to <see cref="MaxTokenLength"/> characters, control characters shown as '?'.</summary>
        public static string Cut(string? token)
        {
            if (token == null) return "";
            bool cut = token.Length > MaxTokenLength;
            string head = cut ? token.Substring(0, MaxTokenLength) : token;
            char[]? chars = null;
            for (int i = 0; i < head.Length; i++)
                if (char.IsControl(head[i])) (chars ??= head.ToCharArray())[i] = '?';
            if (chars != null) head = new string(chars);
            return cut ? head + "..." : head;
        }

        /// <summary>
        /// <paramref name="message"/> on one line (line breaks become spaces) and at most <see cref="MaxMessageLength"/>
        /// characters: the start, which names the file and place, is kept.
        /// </summary>
        public static string OneLine(string? message)
        {
            if (string.IsNullOrEmpty(message)) return "";
            var chars = message!.ToCharArray();
            for (int i = 0; i < chars.Length; i++)
                if (char.IsControl(chars[i])) chars[i] = ' ';
            string line = new string(chars).Trim();
            return line.Length > MaxMessageLength ? line.Substring(0, MaxMessageLength - 3) + "..." : line;
        }
    }
}
