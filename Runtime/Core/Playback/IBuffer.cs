using System;
using System.Runtime.CompilerServices;

namespace MotionStyle.Core.Playback
{
    /// <summary>
    /// Indexed storage the per-frame playback math reads and writes, so the same code runs over managed arrays in
    /// .NET and over Unity's <c>NativeArray&lt;T&gt;</c> inside an animation job (where no managed array may live
    /// and Unity 2021.3 has no span over native memory). Implement it on a struct: generic code constrained to a
    /// struct is specialised per type, so calls are direct and nothing is boxed.
    /// </summary>
    /// <typeparam name="T">Element type.</typeparam>
    public interface IBuffer<T> where T : struct
    {
        /// <summary>Number of elements.</summary>
        int Length { get; }
        /// <summary>Element <paramref name="index"/>, 0-based.</summary>
        T this[int index] { get; set; }
    }

    /// <summary>An <see cref="IBuffer{T}"/> over a managed array (the .NET side and tests).</summary>
    /// <typeparam name="T">Element type.</typeparam>
    internal readonly struct ArrayBuffer<T> : IBuffer<T> where T : struct
    {
        readonly T[] _items;

        /// <summary>Wraps <paramref name="items"/> (not copied).</summary>
        public ArrayBuffer(T[] items) { _items = items; }

        /// <inheritdoc />
        public int Length => _items.Length;

        /// <inheritdoc />
        public T this[int index]
        {
            get => _items[index];
            set => _items[index] = value;
        }
    }

    /// <summary>
    /// Floats at an address that does not move while the struct is in use (a managed array pinned by a
    /// <c>fixed</c> statement, or a native array's memory), with their count: what the per-frame blend reads its tables
    /// through. On Mono's JIT (Unity's editor and Mono players) a pointer row costs a third of an <see cref="IBuffer{T}"/>
    /// element access (no array reload, bounds check or spilled return value per element; and in the editor no native
    /// array safety check per element), so the blend checks each row once (<see cref="Row"/>) and reads it by pointer.
    /// Element access is bounds-checked as an array's is. Never keep one beyond the pin or the native array's life.
    /// </summary>
    internal readonly unsafe struct PinnedFloats : IBuffer<float>
    {
        readonly float* _address;
        readonly int _length;

        /// <summary>Wraps <paramref name="length"/> floats at <paramref name="address"/> (null only when the length is 0).</summary>
        /// <exception cref="ArgumentOutOfRangeException">A negative length, or a null address with a positive one.</exception>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public PinnedFloats(float* address, int length)
        {
            if (length < 0 || (address == null && length > 0)) ThrowNoStorage(length);
            _address = address;
            _length = length;
        }

        /// <inheritdoc />
        public int Length => _length;

        /// <inheritdoc />
        public float this[int index]
        {
            [MethodImpl(MethodImplOptions.AggressiveInlining)]
            get
            {
                if ((uint)index >= (uint)_length) ThrowOutside(index, 1, _length);
                return _address[index];
            }
            [MethodImpl(MethodImplOptions.AggressiveInlining)]
            set
            {
                if ((uint)index >= (uint)_length) ThrowOutside(index, 1, _length);
                _address[index] = value;
            }
        }

        /// <summary>The address of elements [<paramref name="start"/>, <paramref name="start"/> + <paramref name="count"/>), checked to lie inside.</summary>
        /// <exception cref="IndexOutOfRangeException">The range is not inside.</exception>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public float* Row(int start, int count)
        {
            if (start < 0 || count < 0 || start > _length - count) ThrowOutside(start, count, _length);
            return _address + start;
        }

        // Out of line: a throw in the constructor or the accessors would keep Mono's JIT from inlining them.
        [MethodImpl(MethodImplOptions.NoInlining)]
        static void ThrowNoStorage(int length) =>
            throw new ArgumentOutOfRangeException(nameof(length), length, "Pinned floats need an address and a length of at least 0.");

        // Out of line: a throw in the accessors would keep Mono's JIT from inlining them.
        [MethodImpl(MethodImplOptions.NoInlining)]
        static void ThrowOutside(int start, int count, int length) =>
            throw new IndexOutOfRangeException($"Elements {start}..{(long)start + count - 1} are outside the buffer of {length}.");
    }
}
