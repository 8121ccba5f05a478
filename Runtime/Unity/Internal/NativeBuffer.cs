using MotionStyle.Core.Playback;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;

namespace MotionStyle.Internal
{
    /// <summary>
    /// Core's <see cref="IBuffer{T}"/> over a native array, so the Core playback math runs unchanged inside the
    /// animation job (Unity 2021.3 has no span over native memory). A copy refers to the same memory.
    /// </summary>
    readonly struct NativeBuffer<T> : IBuffer<T> where T : struct
    {
        readonly NativeArray<T> m_Array;

        public NativeBuffer(NativeArray<T> array) { m_Array = array; }

        public int Length => m_Array.Length;

        public T this[int index]
        {
            get => m_Array[index];
            set
            {
                NativeArray<T> array = m_Array; // the copy shares the buffer; writing through it is what we want
                array[index] = value;
            }
        }
    }

    /// <summary>
    /// The job's float arrays as Core's <see cref="PinnedFloats"/>, which the blend reads a checked row at a time by
    /// pointer: on Mono (the editor, Mono players) each <see cref="NativeArray{T}"/> element access pays the editor's
    /// safety check and an indexer call, 300 a frame for two sets of 60 channels. The address is taken with the job
    /// system's own check (read or write access, once per frame) and used only within the job's
    /// <c>ProcessAnimation</c>, while the arrays are alive (a native array's memory does not move).
    /// </summary>
    static class NativeFloats
    {
        public static unsafe PinnedFloats ForReading(NativeArray<float> array) =>
            new PinnedFloats((float*)array.GetUnsafeReadOnlyPtr(), array.Length);

        public static unsafe PinnedFloats ForWriting(NativeArray<float> array) =>
            new PinnedFloats((float*)array.GetUnsafePtr(), array.Length);
    }
}
