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
}
