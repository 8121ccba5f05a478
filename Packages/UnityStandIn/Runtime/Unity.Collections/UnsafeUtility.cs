// Compile-only stand-in: Unity's exact public signatures, no behaviour.
namespace Unity.Collections.LowLevel.Unsafe
{
    public static unsafe class UnsafeUtility
    {
        public static ref T ArrayElementAsRef<T>(void* ptr, int index) where T : struct => throw null;
    }
}
