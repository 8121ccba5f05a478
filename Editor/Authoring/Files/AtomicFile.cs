#nullable enable
using System;
using System.IO;
using System.Text;

namespace MotionStyle.Authoring.Files
{
    /// <summary>Writes files so that a reader never sees a half-written one: a temporary file beside the target, then a rename.</summary>
    public static class AtomicFile
    {
        // Temporary files are named "<target>.<8 hex digits>.tmp"; IsTemporaryOf recognises exactly that name.
        const int TempTagLength = 8;
        const string TempSuffix = ".tmp";

        /// <summary>
        /// True when <paramref name="fileName"/> is a temporary file this class names ("walk.bvh.1a2b3c4d.tmp"), with the name of
        /// the file it was to replace. A process killed between writing and renaming leaves one behind; a later run that owns the
        /// target may delete it.
        /// </summary>
        public static bool IsTemporaryOf(string fileName, out string targetFileName)
        {
            targetFileName = "";
            int tag = fileName.Length - TempSuffix.Length - TempTagLength;
            if (tag < 2 || !fileName.EndsWith(TempSuffix, StringComparison.Ordinal) || fileName[tag - 1] != '.') return false;
            for (int i = tag; i < tag + TempTagLength; i++)
            {
                char c = fileName[i];
                if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
            }
            targetFileName = fileName.Substring(0, tag - 1);
            return true;
        }

        /// <summary>Writes <paramref name="text"/> (UTF-8, no BOM) to <paramref name="path"/> atomically, creating its folder.</summary>
        public static void WriteAllText(string path, string text) =>
            WriteAllBytes(path, new UTF8Encoding(false).GetBytes(text));

        /// <summary>Writes <paramref name="bytes"/> to <paramref name="path"/> atomically, creating its folder.</summary>
        public static void WriteAllBytes(string path, byte[] bytes)
        {
            if (string.IsNullOrEmpty(path)) throw new ArgumentException("A path is required.", nameof(path));
            string full = Path.GetFullPath(path);
            string? folder = Path.GetDirectoryName(full);
            if (!string.IsNullOrEmpty(folder)) Directory.CreateDirectory(folder);
            string temp = full + "." + Guid.NewGuid().ToString("N").Substring(0, TempTagLength) + TempSuffix;
            try
            {
                using (var stream = new FileStream(temp, FileMode.CreateNew, FileAccess.Write))
                {
                    stream.Write(bytes, 0, bytes.Length);
                    stream.Flush(true);
                }
                if (File.Exists(full)) File.Replace(temp, full, null);
                else File.Move(temp, full);
            }
            finally
            {
                if (File.Exists(temp)) File.Delete(temp);
            }
        }
    }
}
