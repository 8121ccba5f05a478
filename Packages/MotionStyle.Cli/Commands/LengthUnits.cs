using System.Globalization;
using MotionStyle.Core.Kinematics;

namespace MotionStyle.Cli.Commands;

/// <summary>
/// What the tool calls a clip's length unit when it prints lengths and speeds (skate, travel), which are in the file's
/// own unit: "cm" where the legs are a human's in centimetres (45-135 cm: a child's to a giant's), otherwise "units",
/// said with the legs' length in them so the reader can tell metres (about 0.9) from inches (about 35).
/// </summary>
public static class LengthUnits
{
    /// <summary>"cm" or "units" for a rig of <paramref name="legs"/> (null: legs not found, "units").</summary>
    public static string Word(LegRig? legs) => legs != null && legs.Scale >= 0.5 && legs.Scale <= 1.5 ? "cm" : "units";

    /// <summary>The leg length in the file's unit where the unit is not cm ("legs 0.91 units"), else null.</summary>
    public static string? Note(LegRig? legs) =>
        legs == null || Word(legs) == "cm" ? null : string.Format(CultureInfo.InvariantCulture, "legs {0:G3} units long", legs.MeanLengthCm);
}
