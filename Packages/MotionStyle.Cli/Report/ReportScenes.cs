using System;
using System.Collections.Generic;
using System.Globalization;
using System.Text;
using MotionStyle.Evaluation;
using MotionStyle.Core.Kinematics;
using MotionStyle.Core.Mathematics;
using MotionStyle.Core.Motion;

namespace MotionStyle.Cli.Report;

/// <summary>One clip shown in the report's player; <paramref name="Contacts"/> null: detected on the clip.</summary>
public sealed record PlayerClip(string Label, MotionClip Clip, FootContacts? Contacts);

/// <summary>Clips played side by side.</summary>
public sealed record PlayerScene(string Title, IReadOnlyList<PlayerClip> Clips);

/// <summary>Turns scenes into the JSON the report's player reads: joint positions per frame, bones, contacts.</summary>
public static class ReportScenes
{
    /// <summary>
    /// The scenes as JSON text. Each clip's positions are in cm, turned so it walks along +X (its hips' start-to-end
    /// direction), with the hips' horizontal path removed (it walks in place) and the floor at 0; rounded to 0.1 cm.
    /// </summary>
    public static string ToJson(IReadOnlyList<PlayerScene> scenes)
    {
        var sb = new StringBuilder();
        sb.Append("{\"scenes\":[");
        for (int s = 0; s < scenes.Count; s++)
        {
            if (s > 0) sb.Append(',');
            sb.Append("{\"title\":").Append(Quote(scenes[s].Title)).Append(",\"clips\":[");
            for (int c = 0; c < scenes[s].Clips.Count; c++)
            {
                if (c > 0) sb.Append(',');
                AppendClip(sb, scenes[s].Clips[c]);
            }
            sb.Append("]}");
        }
        sb.Append("]}");
        return sb.ToString();
    }

    static void AppendClip(StringBuilder sb, PlayerClip pc)
    {
        MotionClip clip = pc.Clip;
        Skeleton skeleton = clip.Skeleton;
        LegRig legs = LegDetection.Detect(skeleton);
        BodyFrame body = BodyFrame.For(skeleton, legs);
        FootContacts contacts = pc.Contacts ?? FootContactDetector.Detect(clip, legs);
        Vec3[] world = ForwardKinematics.WorldPositions(clip);
        int frames = clip.FrameCount, joints = skeleton.JointCount;
        int hips = body.Hips;

        // Walking direction: start to end of the hips' horizontal path (X when it stands still).
        Vec3 start = world[hips], end = world[(frames - 1) * joints + hips];
        Vec3 dir = new Vec3(end.X - start.X, 0, end.Z - start.Z);
        dir = dir.Length > 1 ? dir.Normalized() : Vec3.UnitX;
        double angle = Math.Atan2(dir.Z, dir.X); // the turn about Y taking dir onto +X (x' = x cos + z sin)
        Quat turn = Quat.FromAxisAngle(Vec3.Up, angle);
        var feet = new List<double>();
        for (int f = 0; f < frames; f++)
            for (int leg = 0; leg < 2; leg++)
            {
                feet.Add(world[f * joints + legs[leg].Ankle].Y);
                if (legs[leg].HasToe) feet.Add(world[f * joints + legs[leg].Toe].Y);
            }
        feet.Sort();
        // The foot joints sit above the sole: put the floor a little below their lowest level.
        double floor = feet[(int)(0.02 * (feet.Count - 1))] - 2;

        var inBody = new bool[joints];
        foreach (int j in body.Joints) inBody[j] = true;
        sb.Append("{\"label\":").Append(Quote(pc.Label)).Append(",\"name\":").Append(Quote(clip.Name));
        sb.Append(",\"fps\":").Append(clip.FrameRate.ToString("R", CultureInfo.InvariantCulture)).Append(",\"frames\":").Append(frames).Append(",\"joints\":").Append(joints);
        sb.Append(",\"names\":[");
        for (int j = 0; j < joints; j++) { if (j > 0) sb.Append(','); sb.Append(Quote(skeleton.Joints[j].Name)); }
        sb.Append("],\"bones\":[");
        bool first = true;
        for (int j = 0; j < joints; j++)
        {
            int p = skeleton.Joints[j].Parent;
            if (p < 0 || !inBody[j] || !inBody[p]) continue;
            if (!first) sb.Append(',');
            first = false;
            sb.Append('[').Append(j).Append(',').Append(p).Append(',').Append(Side(skeleton.Joints[j].Name)).Append(']');
        }
        sb.Append("],\"visible\":[");
        first = true;
        foreach (int j in body.Joints) { if (!first) sb.Append(','); first = false; sb.Append(j); }
        sb.Append("],\"feet\":[[").Append(legs.Left.Ankle).Append(',').Append(legs.Left.HasToe ? legs.Left.Toe : legs.Left.Ankle)
          .Append("],[").Append(legs.Right.Ankle).Append(',').Append(legs.Right.HasToe ? legs.Right.Toe : legs.Right.Ankle).Append("]]");
        sb.Append(",\"contacts\":[").Append(Quote(Flags(contacts.Left.InContact, frames))).Append(',').Append(Quote(Flags(contacts.Right.InContact, frames))).Append(']');
        sb.Append(",\"positions\":[");
        for (int f = 0; f < frames; f++)
        {
            Vec3 h = world[f * joints + hips];
            for (int j = 0; j < joints; j++)
            {
                Vec3 w = world[f * joints + j];
                Vec3 p = turn.Rotate(new Vec3(w.X - h.X, 0, w.Z - h.Z));
                if (f > 0 || j > 0) sb.Append(',');
                sb.Append(N1(p.X)).Append(',').Append(N1(w.Y - floor)).Append(',').Append(N1(p.Z));
            }
        }
        sb.Append("]}");
    }

    /// <summary>0 centre, 1 left, 2 right, from the joint's name.</summary>
    static int Side(string name)
    {
        string n = name.ToLowerInvariant();
        if (n.EndsWith("_l", StringComparison.Ordinal) || n.EndsWith(".l", StringComparison.Ordinal) || n.Contains("left", StringComparison.Ordinal)) return 1;
        if (n.EndsWith("_r", StringComparison.Ordinal) || n.EndsWith(".r", StringComparison.Ordinal) || n.Contains("right", StringComparison.Ordinal)) return 2;
        return 0;
    }

    static string Flags(bool[] on, int frames)
    {
        var c = new char[frames];
        for (int f = 0; f < frames; f++) c[f] = f < on.Length && on[f] ? '1' : '0';
        return new string(c);
    }

    static string N1(double v)
    {
        double r = Math.Round(v, 1);
        return (r == 0 ? 0 : r).ToString("0.#", CultureInfo.InvariantCulture);
    }

    /// <summary>A JSON string literal that is also safe inside an HTML script element.</summary>
    public static string Quote(string s)
    {
        var sb = new StringBuilder("\"");
        foreach (char ch in s)
        {
            switch (ch)
            {
                case '"': sb.Append("\\\""); break;
                case '\\': sb.Append("\\\\"); break;
                case '<': sb.Append("\\u003c"); break;
                case '>': sb.Append("\\u003e"); break;
                case '&': sb.Append("\\u0026"); break;
                default:
                    if (ch < ' ') sb.Append("\\u").Append(((int)ch).ToString("x4", CultureInfo.InvariantCulture));
                    else sb.Append(ch);
                    break;
            }
        }
        return sb.Append('"').ToString();
    }
}
