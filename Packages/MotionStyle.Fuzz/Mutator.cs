using System;
using System.Collections.Generic;
using System.Text;

namespace MotionStyle.Fuzz;

/// <summary>
/// Seeded mutations of reader input: byte-level edits that break the grammar, and edits of one number to a hostile value
/// (zero, negative, denormal, huge, past int) that keep the grammar and attack the ranges and the allocations.
/// </summary>
public sealed class Mutator
{
    static readonly string[] HostileNumbers =
    {
        "0", "-1", "-0", "1e-6", "5e-324", "1e-300", "1e300", "-1e6", "1e9", "2147483647", "2147483648", "4294967296",
        "1000000", "10000000", "999999999", "0.5", "1e308", "-1e308", "3", "6", "7", "65536",
        // The limits of valid input (issue 25): near DBL_MAX, at the value bound and past it, rates at and past 1..1000 Hz.
        "3e307", "1.7976931348623157e308", "1e20", "2e20", "0.001", "0.0001", "1000", "0.05", "20", "10",
    };
    static readonly string[] Fragments = { "{", "}", "[", "]", ",", ":", "\"", "\n", " ", "-", ".", "e", "1e9", "null", "true", "[]", "{}", "\"x\"", "NaN", "\0", "\uFFFF" };

    readonly Random _random;

    public Mutator(int seed) => _random = new Random(seed);

    public Random Random => _random;

    /// <summary>One to three edits of <paramref name="text"/>; numeric edits two times in three.</summary>
    public string Mutate(string text)
    {
        var sb = new StringBuilder(text);
        int edits = 1 + _random.Next(3);
        for (int e = 0; e < edits && sb.Length > 0; e++)
        {
            if (_random.Next(3) != 0 && ReplaceNumber(sb)) continue;
            int at = _random.Next(sb.Length);
            switch (_random.Next(6))
            {
                case 0: sb.Remove(at, Math.Min(sb.Length - at, 1 + _random.Next(40))); break;
                case 1: sb.Insert(at, Fragments[_random.Next(Fragments.Length)]); break;
                case 2: sb[at] = (char)_random.Next(1, 128); break;
                case 3: sb.Length = at; break;
                case 4: sb.Insert(at, new string((char)_random.Next(33, 127), 1 + _random.Next(5000))); break;
                default: Duplicate(sb, at); break;
            }
        }
        return sb.ToString();
    }

    /// <summary>Replaces a number near a random place (or a Frames/CHANNELS count) with a hostile one.</summary>
    bool ReplaceNumber(StringBuilder sb)
    {
        int start = FindNumber(sb, _random.Next(sb.Length));
        if (start < 0) return false;
        int end = start;
        while (end < sb.Length && (char.IsDigit(sb[end]) || sb[end] == '.' || sb[end] == 'e' || sb[end] == 'E' || sb[end] == '-' || sb[end] == '+')) end++;
        sb.Remove(start, end - start);
        sb.Insert(start, HostileNumbers[_random.Next(HostileNumbers.Length)]);
        return true;
    }

    static int FindNumber(StringBuilder sb, int from)
    {
        for (int i = from; i < sb.Length; i++)
            if (char.IsDigit(sb[i]) || (sb[i] == '-' && i + 1 < sb.Length && char.IsDigit(sb[i + 1])))
            {
                while (i > 0 && (char.IsDigit(sb[i - 1]) || sb[i - 1] == '.' || sb[i - 1] == '-')) i--;
                return i;
            }
        return -1;
    }

    void Duplicate(StringBuilder sb, int at)
    {
        int length = Math.Min(sb.Length - at, 1 + _random.Next(2000));
        string piece = sb.ToString(at, length);
        sb.Insert(at, piece);
    }

    /// <summary>Headers with hostile frame claims around a few real frames: the attack on allocation.</summary>
    public string HostileBvhHeader()
    {
        int joints = 1 + _random.Next(12);
        var sb = new StringBuilder("HIERARCHY\nROOT J0\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n");
        for (int j = 1; j < joints; j++) sb.Append("JOINT J").Append(j).Append("\n{\nOFFSET 0 1 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n");
        for (int j = 0; j < joints; j++) sb.Append("}\n");
        long[] claims = { 1_000_000, 3_000_000, 9_999_999, 10_000_000, 100_000_000, 1_000_000_000, 2_147_483_647 };
        sb.Append("MOTION\nFrames: ").Append(claims[_random.Next(claims.Length)]).Append("\nFrame Time: 0.0333333\n");
        int rows = _random.Next(4);
        for (int r = 0; r < rows; r++) sb.Append(string.Join(" ", new List<string>(Repeat("0", 6 * joints)))).Append('\n');
        return sb.ToString();
    }

    static IEnumerable<string> Repeat(string s, int n) { for (int i = 0; i < n; i++) yield return s; }
}
