using System.Runtime.CompilerServices;
using MotionStyle.Core.Mathematics;
using UnityEngine;

namespace MotionStyle.Internal
{
    /// <summary>Component-wise conversions between Unity's float vectors and Core's doubles (w, x, y, z for quaternions).</summary>
    /// <remarks>
    /// The job converts every leg joint and foot goal each frame. Each conversion is over the 20 bytes of IL Mono's JIT
    /// inlines unasked, so without the attribute each one is a call with a struct copied in and out.
    /// </remarks>
    static class UnityConversions
    {
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static Vec3 ToCore(Vector3 v) => new Vec3(v.x, v.y, v.z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static Vector3 ToUnity(Vec3 v) => new Vector3((float)v.X, (float)v.Y, (float)v.Z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static Quat ToCore(Quaternion q) => new Quat(q.w, q.x, q.y, q.z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static Quaternion ToUnity(Quat q) => new Quaternion((float)q.X, (float)q.Y, (float)q.Z, (float)q.W);
    }
}
