#nullable enable
using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Serialization;

namespace MotionStyle.Core.Motion
{
    /// <summary>
    /// Reads BVH files: any channel order per joint, End Sites, any frame count. Every structural problem
    /// throws <see cref="MotionFormatException"/> naming the file and line. Memory is bounded by the file, not by its
    /// header: a frame count the text cannot hold is refused before anything is allocated, and the frame buffer grows
    /// as frames are read.
    /// </summary>
    /// <remarks>The parser is hand-written over spans (no Split, no per-value strings) because reading the
    /// corpus is on the batch path; it reads about as fast as the disk delivers (see README).</remarks>
    public static class BvhReader
    {
        /// <summary>Limits that keep hostile or broken files from exhausting memory or the stack.</summary>
        public const int MaxJoints = 4096, MaxDepth = 256, MaxFrames = 10_000_000;
        /// <summary>Frame times outside this range (seconds) are rejected: the one frame-rate range, <see cref="MotionClip.MinFrameRate"/>..<see cref="MotionClip.MaxFrameRate"/> Hz.</summary>
        public const double MinFrameTime = 1 / MotionClip.MaxFrameRate, MaxFrameTime = 1 / MotionClip.MinFrameRate;
        /// <summary>
        /// Largest magnitude of a channel value or an offset: 1e20 (1e14 km in millimetres, or 3e17 turns in degrees).
        /// No motion has more, and below it every sum, product and interpolation of values stays finite (1e20 to the
        /// fifteenth power is still a double), where from about 3e307 resampling wrote Infinity and NaN. Far enough above
        /// any real value that the number parser's edge cases (2^53, 20-digit integers) still read.
        /// </summary>
        public const double MaxMagnitude = 1e20;
        /// <summary>Frames the buffer holds before it first grows: small clips never resize.</summary>
        const int InitialFrameCapacity = 1024;

        /// <summary>Reads a BVH file from disk; the clip is named after the file.</summary>
        public static MotionClip ReadFile(string path)
        {
            if (Directory.Exists(path))
                throw new MotionFormatException(path, 0, "is a folder, not a BVH file");
            string text;
            try { text = ReadText(path); }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                throw new MotionFormatException(path, 0, "cannot read the file: " + e.Message, e);
            }
            return Parse(text, path, Path.GetFileNameWithoutExtension(path));
        }

        /// <summary>
        /// The file's text as <see cref="File.ReadAllText(string)"/> gives it (UTF-8, byte order marks detected), decoded
        /// from its bytes in one piece: ReadAllText's reader builds the text in chunks and copies it once more (on a
        /// 0.5 MB clip about 1 MB of a batch clip's garbage).
        /// </summary>
        static string ReadText(string path)
        {
            byte[] bytes = File.ReadAllBytes(path);
            bool utf8Bom = bytes.Length >= 3 && bytes[0] == 0xEF && bytes[1] == 0xBB && bytes[2] == 0xBF;
            bool otherBom = bytes.Length >= 2 && ((bytes[0] == 0xFE && bytes[1] == 0xFF) || (bytes[0] == 0xFF && bytes[1] == 0xFE));
            if (otherBom || (bytes.Length >= 4 && bytes[0] == 0 && bytes[1] == 0 && bytes[2] == 0xFE && bytes[3] == 0xFF))
                using (var reader = new StreamReader(new MemoryStream(bytes), System.Text.Encoding.UTF8, true))
                    return reader.ReadToEnd();
            return utf8Bom ? System.Text.Encoding.UTF8.GetString(bytes, 3, bytes.Length - 3) : System.Text.Encoding.UTF8.GetString(bytes);
        }

        /// <summary>Parses BVH text. <paramref name="sourceName"/> appears in error messages.</summary>
        public static MotionClip Parse(string text, string sourceName, string? clipName = null)
        {
            if (text == null) throw new ArgumentNullException(nameof(text));
            text = WithLineFeeds(text);
            var lexer = new Lexer(text, sourceName);
            lexer.Expect("HIERARCHY");
            var joints = new List<Joint>();
            var names = new HashSet<string>(StringComparer.Ordinal);
            string rootKeyword = lexer.Next();
            if (rootKeyword != "ROOT")
                throw lexer.Error($"expected ROOT, found '{ErrorText.Cut(rootKeyword)}'");
            ParseJoint(lexer, joints, names, -1, 1);
            string token = lexer.Next();
            while (token == "ROOT")
            {
                ParseJoint(lexer, joints, names, -1, 1);
                token = lexer.Next();
            }
            if (token != "MOTION")
                throw lexer.Error($"expected MOTION or ROOT after the hierarchy, found '{ErrorText.Cut(token)}'");

            CheckOffsets(lexer, joints);
            Skeleton skeleton;
            try { skeleton = new Skeleton(joints); }
            catch (ArgumentException e) { throw lexer.Error(e.Message); }

            lexer.Expect("Frames:");
            int frameLine = lexer.Line;
            string framesToken = lexer.Next();
            if (!int.TryParse(framesToken, NumberStyles.Integer, CultureInfo.InvariantCulture, out int frames) || frames < 0)
                throw lexer.Error($"Frames must be a non-negative integer, found '{ErrorText.Cut(framesToken)}'");
            if (frames == 0)
                throw new MotionFormatException(sourceName, frameLine, "the clip has zero frames");
            if (frames > MaxFrames)
                throw new MotionFormatException(sourceName, frameLine, $"{frames} frames exceeds the limit of {MaxFrames}");
            lexer.Expect("Frame");
            lexer.Expect("Time:");
            double frameTime = lexer.NextNumber("Frame Time");
            int timeLine = lexer.Line;
            if (!(frameTime > 0))
                throw lexer.Error($"Frame Time {frameTime.ToString(CultureInfo.InvariantCulture)} s is outside {MinFrameTime}..{MaxFrameTime} s ({MotionClip.MinFrameRate}..{MotionClip.MaxFrameRate} Hz)");

            int channels = skeleton.ChannelCount;
            long total = (long)frames * channels;
            if (total > 512L * 1024 * 1024)
                throw lexer.Error($"{frames} frames x {channels} channels is too large to load");
            double[] values = lexer.ReadFrames(frames, channels, frameLine);
            // Rates are stored as 1 / frame time, rounded to a whole Hz when within rounding of one
            // (0.0333333 s means 30 Hz, not 30.0000003 Hz).
            double rate = 1.0 / frameTime;
            double rounded = Math.Round(rate);
            if (Math.Abs(rate - rounded) < 1e-4 * rounded) rate = rounded;
            // The range on the rate as stored (after rounding), so what the writer writes for 1000 Hz reads back.
            if (!(rate >= MotionClip.MinFrameRate && rate <= MotionClip.MaxFrameRate))
                throw new MotionFormatException(sourceName, timeLine, $"Frame Time {frameTime.ToString(CultureInfo.InvariantCulture)} s is {rate.ToString("0.###", CultureInfo.InvariantCulture)} Hz, outside {MotionClip.MinFrameRate}..{MotionClip.MaxFrameRate} Hz");
            return new MotionClip(clipName ?? sourceName, skeleton, rate, frames, values);
        }

        // After the numbers are parsed (whichever parser read them): a value no motion can have is refused where it is read.
        static void CheckOffsets(Lexer lexer, List<Joint> joints)
        {
            foreach (Joint j in joints)
            {
                Vec3 o = j.Offset, e = j.EndSite ?? default;
                if (!(Math.Abs(o.X) <= MaxMagnitude && Math.Abs(o.Y) <= MaxMagnitude && Math.Abs(o.Z) <= MaxMagnitude))
                    throw lexer.Error($"joint '{ErrorText.Cut(j.Name)}': OFFSET {o.X.ToString("R", CultureInfo.InvariantCulture)} {o.Y.ToString("R", CultureInfo.InvariantCulture)} {o.Z.ToString("R", CultureInfo.InvariantCulture)} is outside +-1e20");
                if (!(Math.Abs(e.X) <= MaxMagnitude && Math.Abs(e.Y) <= MaxMagnitude && Math.Abs(e.Z) <= MaxMagnitude))
                    throw lexer.Error($"joint '{ErrorText.Cut(j.Name)}': End Site offset is outside +-1e20");
            }
        }

        static void ParseJoint(Lexer lexer, List<Joint> joints, HashSet<string> names, int parent, int depth)
        {
            if (depth > MaxDepth) throw lexer.Error($"hierarchy deeper than {MaxDepth} levels");
            if (joints.Count >= MaxJoints) throw lexer.Error($"more than {MaxJoints} joints");
            string name = lexer.RestOfLine();
            if (name.Length == 0) throw lexer.Error("joint without a name");
            bool braceOnNameLine = name.EndsWith("{", StringComparison.Ordinal);
            if (braceOnNameLine) name = name.Substring(0, name.Length - 1).TrimEnd();
            if (name.Length == 0) throw lexer.Error("joint without a name");
            if (name.IndexOfAny(UnwritableNameChars) >= 0)
                throw lexer.Error($"joint name '{ErrorText.Cut(name)}' contains a brace or a control character, which BVH files cannot hold (the written file would not read back)");
            if (!names.Add(name)) throw lexer.Error($"duplicate joint name '{ErrorText.Cut(name)}'");
            if (!braceOnNameLine) lexer.Expect("{");
            lexer.Expect("OFFSET");
            Vec3 offset = new Vec3(lexer.NextNumber("OFFSET x"), lexer.NextNumber("OFFSET y"), lexer.NextNumber("OFFSET z"));
            ChannelKind[] channels = Array.Empty<ChannelKind>();
            int index = joints.Count;
            string token = lexer.Next();
            if (token == "CHANNELS")
            {
                string countToken = lexer.Next();
                if (!int.TryParse(countToken, NumberStyles.Integer, CultureInfo.InvariantCulture, out int count) || count < 0 || count > 6)
                    throw lexer.Error($"CHANNELS count must be 0..6, found '{ErrorText.Cut(countToken)}'");
                channels = new ChannelKind[count];
                for (int c = 0; c < count; c++)
                {
                    string channelToken = lexer.Next();
                    if (!TryParseChannel(channelToken, out channels[c]))
                        throw lexer.Error($"unknown channel '{ErrorText.Cut(channelToken)}' for joint '{ErrorText.Cut(name)}' (declared {count} channels)");
                    for (int p = 0; p < c; p++)
                        if (channels[p] == channels[c])
                            throw lexer.Error($"joint '{ErrorText.Cut(name)}' lists channel {channels[c]} twice");
                }
                token = lexer.Next();
            }
            joints.Add(new Joint(name, parent, offset, channels));
            Vec3? endSite = null;
            while (token != "}")
            {
                if (token == "JOINT")
                    ParseJoint(lexer, joints, names, index, depth + 1);
                else if (token == "End")
                {
                    lexer.Expect("Site");
                    // Some exporters name the end site ("End Site Head_end"); Blender's importer ignores the name, as here.
                    if (!lexer.RestOfLine().EndsWith("{", StringComparison.Ordinal)) lexer.Expect("{");
                    if (endSite.HasValue)
                        throw lexer.Error($"joint '{ErrorText.Cut(name)}' has a second End Site: a joint holds one end offset (make the second a JOINT without channels)");
                    lexer.Expect("OFFSET");
                    endSite = new Vec3(lexer.NextNumber("End Site x"), lexer.NextNumber("End Site y"), lexer.NextNumber("End Site z"));
                    lexer.Expect("}");
                }
                else if (token.Length == 0)
                    throw lexer.Error($"file ends inside joint '{ErrorText.Cut(name)}'");
                else
                    throw lexer.Error($"unexpected '{ErrorText.Cut(token)}' inside joint '{ErrorText.Cut(name)}'");
                token = lexer.Next();
            }
            if (endSite.HasValue)
                joints[index] = new Joint(name, parent, offset, channels, endSite);
        }

        /// <summary>
        /// <paramref name="text"/> with its line breaks as '\n': classic Mac exporters end lines with a lone '\r', which
        /// Blender's importer and three.js read; without this the whole file was one line ("file ends after 0 frames").
        /// Text with '\n' line ends (or '\r\n', whose '\r' the tokenizer skips as white space) comes back as it is.
        /// </summary>
        static string WithLineFeeds(string text)
        {
            int cr = text.IndexOf('\r');
            if (cr < 0 || (cr + 1 < text.Length && text[cr + 1] == '\n')) return text;
            return text.Replace("\r\n", "\n").Replace('\r', '\n');
        }

        /// <summary>
        /// Characters a joint name may not hold: the writer puts the name on the line before the joint's '{' and
        /// the reader strips a trailing '{', so a brace in a name cannot round-trip; control characters would break
        /// the line. Spaces inside a name do round-trip (the name is the rest of the line).
        /// </summary>
        public static readonly char[] UnwritableNameChars = BuildUnwritable();

        static char[] BuildUnwritable()
        {
            var chars = new List<char> { '{', '}' };
            for (char c = '\0'; c < ' '; c++) if (c != '\t') chars.Add(c);
            chars.Add('\u007f');
            return chars.ToArray();
        }

        static bool TryParseChannel(string token, out ChannelKind kind)
        {
            switch (token.ToLowerInvariant())
            {
                case "xposition": kind = ChannelKind.Xposition; return true;
                case "yposition": kind = ChannelKind.Yposition; return true;
                case "zposition": kind = ChannelKind.Zposition; return true;
                case "xrotation": kind = ChannelKind.Xrotation; return true;
                case "yrotation": kind = ChannelKind.Yrotation; return true;
                case "zrotation": kind = ChannelKind.Zrotation; return true;
                default: kind = default; return false;
            }
        }

        /// <summary>Whitespace tokenizer that tracks 1-based line numbers.</summary>
        sealed class Lexer
        {
            readonly string _text;
            readonly string _source;
            int _pos;

            public Lexer(string text, string source) { _text = text; _source = source; Line = 1; }

            public int Line { get; private set; }

            public MotionFormatException Error(string problem) => new MotionFormatException(_source, Line, problem);

            void SkipWhitespace()
            {
                while (_pos < _text.Length)
                {
                    char c = _text[_pos];
                    if (c == '\n') { Line++; _pos++; }
                    else if (char.IsWhiteSpace(c)) _pos++;
                    else break;
                }
            }

            /// <summary>Next token, or "" at the end of the text.</summary>
            public string Next()
            {
                SkipWhitespace();
                int start = _pos;
                while (_pos < _text.Length && !char.IsWhiteSpace(_text[_pos])) _pos++;
                return _text.Substring(start, _pos - start);
            }

            public void Expect(string keyword)
            {
                string token = Next();
                if (!string.Equals(token, keyword, StringComparison.Ordinal))
                    throw Error(token.Length == 0 ? $"file ends where '{keyword}' was expected" : $"expected '{keyword}', found '{ErrorText.Cut(token)}'");
            }

            /// <summary>The rest of the current line, trimmed (joint names may contain spaces).</summary>
            public string RestOfLine()
            {
                while (_pos < _text.Length && (_text[_pos] == ' ' || _text[_pos] == '\t')) _pos++;
                int start = _pos;
                while (_pos < _text.Length && _text[_pos] != '\n' && _text[_pos] != '\r') _pos++;
                return _text.Substring(start, _pos - start).Trim();
            }

            public double NextNumber(string what)
            {
                SkipWhitespace();
                int start = _pos;
                while (_pos < _text.Length && !char.IsWhiteSpace(_text[_pos])) _pos++;
                return ParseNumber(_text.AsSpan(start, _pos - start), what, Line);
            }

            double ParseNumber(ReadOnlySpan<char> token, string what, int line)
            {
                if (token.Length == 0)
                    throw new MotionFormatException(_source, line, $"file ends where {what} was expected");
                if (TryParsePlainDecimal(token, out double plain)) return plain;
                if (!double.TryParse(token, NumberStyles.Float, CultureInfo.InvariantCulture, out double value))
                    throw new MotionFormatException(_source, line, $"{what}: '{ErrorText.Cut(token.ToString())}' is not a number");
                if (double.IsNaN(value) || double.IsInfinity(value))
                    throw new MotionFormatException(_source, line, $"{what}: '{ErrorText.Cut(token.ToString())}' is not finite");
                return value;
            }

            // 10^0 .. 10^22: every one exactly a double.
            static readonly double[] PowersOfTen =
            {
                1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
            };

            /// <summary>
            /// The numbers BVH exporters write ("-12.345678": a sign, digits, a point, digits), parsed without the general
            /// parser, which cost a 64-DOF batch clip more than any stage of its extraction but two. Exact: the digits as an
            /// integer of at most 2^53 and 10^(fraction digits) up to 10^22 are both doubles, so their one IEEE division is
            /// the correctly rounded value double.Parse returns (Clinger's fast path). Anything else (exponents, more
            /// digits) is left to double.Parse.
            /// </summary>
            static bool TryParsePlainDecimal(ReadOnlySpan<char> token, out double value)
            {
                value = 0;
                int i = 0, digits = 0, fraction = -1;
                bool negative = token[0] == '-';
                if (negative) i = 1;
                ulong mantissa = 0;
                for (; i < token.Length; i++)
                {
                    char c = token[i];
                    if (c >= '0' && c <= '9')
                    {
                        if (++digits > 19) return false;
                        mantissa = mantissa * 10 + (ulong)(c - '0');
                        if (fraction >= 0) fraction++;
                    }
                    else if (c == '.' && fraction < 0) fraction = 0;
                    else return false;
                }
                if (digits == 0 || mantissa > 1UL << 53 || fraction > 22) return false;
                double v = fraction > 0 ? mantissa / PowersOfTen[fraction] : mantissa;
                value = negative ? -v : v;
                return true;
            }

            /// <summary>
            /// Reads frame lines: each must hold exactly <paramref name="channels"/> numbers. The buffer grows by doubling
            /// as frames are actually read, never past what the rest of the text can hold (every value needs a character
            /// and a separator), so a header claiming more frames than the file has costs only what the file holds.
            /// </summary>
            // One frame's values, once parsed: none past MaxMagnitude (the frame and channel named).
            void CheckMagnitudes(double[] values, int offset, int channels, int frame)
            {
                for (int c = 0; c < channels; c++)
                {
                    double v = values[offset + c];
                    if (!(Math.Abs(v) <= MaxMagnitude))
                        throw Error($"frame {frame}, channel {c}: {v.ToString("R", CultureInfo.InvariantCulture)} is outside +-1e20, which no motion reaches");
                }
            }

            public double[] ReadFrames(int frames, int channels, int frameLine)
            {
                // Move past the end of the Frame Time line.
                while (_pos < _text.Length && _text[_pos] != '\n') _pos++;
                long holdable = channels == 0 ? frames : (_text.Length - _pos) / (2L * channels);
                int limit = (int)Math.Min(frames, holdable);
                int capacity = Math.Min(limit, InitialFrameCapacity);
                var values = new double[(long)capacity * channels];
                int frame = 0;
                while (frame < frames)
                {
                    if (_pos >= _text.Length)
                        throw Error($"file ends after {frame} of {frames} frames (truncated)"
                            + (frames > holdable ? $"; the text after the Frames line (line {frameLine}) can hold at most {holdable}" : ""));
                    _pos++; // the '\n'
                    Line++;
                    int lineStart = _pos;
                    while (_pos < _text.Length && _text[_pos] != '\n') _pos++;
                    ReadOnlySpan<char> line = _text.AsSpan(lineStart, _pos - lineStart);
                    if (line.Trim().Length == 0) continue;
                    if (frame == capacity)
                    {
                        capacity = (int)Math.Min(limit, 2L * capacity);
                        Array.Resize(ref values, capacity * channels);
                    }
                    // Past what the text can hold only a short line can remain: count its values, store none.
                    bool store = frame < capacity;
                    int count = 0, offset = frame * channels;
                    int i = 0;
                    while (true)
                    {
                        while (i < line.Length && char.IsWhiteSpace(line[i])) i++;
                        if (i >= line.Length) break;
                        int s = i;
                        while (i < line.Length && !char.IsWhiteSpace(line[i])) i++;
                        if (store && count < channels)
                        {
                            ReadOnlySpan<char> token = line.Slice(s, i - s);
                            // The message names the frame and channel; formatting it only for a bad value, not for each
                            // one, halves the time a batch spends reading a clip.
                            values[offset + count] = TryParsePlainDecimal(token, out double plain) ? plain : ParseNumber(token, $"frame {frame}, channel {count}", Line);
                        }
                        count++;
                    }
                    if (count != channels || !store)
                        throw Error($"frame {frame} has {count} values, expected {channels}");
                    CheckMagnitudes(values, offset, channels, frame);
                    frame++;
                }
                // Anything after the last frame must be blank.
                while (_pos < _text.Length)
                {
                    char c = _text[_pos];
                    if (c == '\n') Line++;
                    else if (!char.IsWhiteSpace(c))
                        throw Error($"data after the {frames} frames the header declares");
                    _pos++;
                }
                return values;
            }

        }
    }
}
