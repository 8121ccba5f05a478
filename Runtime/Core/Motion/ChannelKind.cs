namespace MotionStyle.Core.Motion
{
    /// <summary>One BVH channel: a translation (centimetres) or a rotation (degrees) about a local axis.</summary>
    public enum ChannelKind
    {
        /// <summary>Translation along X, cm.</summary>
        Xposition,
        /// <summary>Translation along Y (up), cm.</summary>
        Yposition,
        /// <summary>Translation along Z, cm.</summary>
        Zposition,
        /// <summary>Rotation about X, degrees.</summary>
        Xrotation,
        /// <summary>Rotation about Y, degrees.</summary>
        Yrotation,
        /// <summary>Rotation about Z, degrees.</summary>
        Zrotation,
    }

    /// <summary>Helpers over <see cref="ChannelKind"/>.</summary>
    internal static class ChannelKinds
    {
        /// <summary>True for rotation channels.</summary>
        public static bool IsRotation(this ChannelKind kind) => kind >= ChannelKind.Xrotation;

        /// <summary>Axis index of the channel: 0 = X, 1 = Y, 2 = Z.</summary>
        public static int Axis(this ChannelKind kind) => (int)kind % 3;
    }
}
