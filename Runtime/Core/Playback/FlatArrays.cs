using System;

namespace MotionStyle.Core.Playback
{
    /// <summary>
    /// Row-major flattening of jagged arrays, for storage that holds only flat arrays (Unity serialises no jagged
    /// arrays). Exact: values are copied, never converted.
    /// </summary>
    internal static class FlatArrays
    {
        /// <summary>The rows one after another; every row must have <paramref name="columns"/> values.</summary>
        /// <exception cref="ArgumentException">A row is null or has another length (the message names it).</exception>
        public static T[] Flatten<T>(T[][] rows, int columns)
        {
            if (rows == null) throw new ArgumentNullException(nameof(rows));
            if (columns < 0) throw new ArgumentOutOfRangeException(nameof(columns), columns, "Columns must be non-negative.");
            var flat = new T[rows.Length * columns];
            for (int r = 0; r < rows.Length; r++)
            {
                if (rows[r] == null || rows[r].Length != columns)
                    throw new ArgumentException($"Row {r} has {rows[r]?.Length.ToString() ?? "no"} values, expected {columns}.", nameof(rows));
                Array.Copy(rows[r], 0, flat, r * columns, columns);
            }
            return flat;
        }

        /// <summary><paramref name="rows"/> rows of <paramref name="columns"/> values from <paramref name="flat"/>.</summary>
        /// <exception cref="ArgumentException">The flat array's length is not rows x columns.</exception>
        public static T[][] Unflatten<T>(T[] flat, int rows, int columns)
        {
            if (flat == null) throw new ArgumentNullException(nameof(flat));
            if (rows < 0 || columns < 0 || flat.Length != rows * columns)
                throw new ArgumentException($"Expected {rows} x {columns} values, got {flat.Length}.", nameof(flat));
            var result = new T[rows][];
            for (int r = 0; r < rows; r++)
            {
                result[r] = new T[columns];
                Array.Copy(flat, r * columns, result[r], 0, columns);
            }
            return result;
        }

        /// <summary>Rows of any lengths, one after another, with each row's length in <paramref name="lengths"/>.</summary>
        public static T[] FlattenRagged<T>(T[][] rows, out int[] lengths)
        {
            if (rows == null) throw new ArgumentNullException(nameof(rows));
            lengths = new int[rows.Length];
            int total = 0;
            for (int r = 0; r < rows.Length; r++)
            {
                if (rows[r] == null) throw new ArgumentException($"Row {r} is null.", nameof(rows));
                lengths[r] = rows[r].Length;
                total += lengths[r];
            }
            var flat = new T[total];
            int at = 0;
            for (int r = 0; r < rows.Length; r++)
            {
                Array.Copy(rows[r], 0, flat, at, rows[r].Length);
                at += rows[r].Length;
            }
            return flat;
        }

        /// <summary>The inverse of <see cref="FlattenRagged{T}"/>.</summary>
        /// <exception cref="ArgumentException">The lengths are negative or do not add up to the flat array's length.</exception>
        public static T[][] UnflattenRagged<T>(T[] flat, int[] lengths)
        {
            if (flat == null) throw new ArgumentNullException(nameof(flat));
            if (lengths == null) throw new ArgumentNullException(nameof(lengths));
            long total = 0;
            foreach (int n in lengths)
            {
                if (n < 0) throw new ArgumentException($"Row lengths must be non-negative, got {n}.", nameof(lengths));
                total += n;
            }
            if (total != flat.Length) throw new ArgumentException($"Row lengths add up to {total}, the flat array has {flat.Length} values.", nameof(lengths));
            var result = new T[lengths.Length][];
            int at = 0;
            for (int r = 0; r < lengths.Length; r++)
            {
                result[r] = new T[lengths[r]];
                Array.Copy(flat, at, result[r], 0, lengths[r]);
                at += lengths[r];
            }
            return result;
        }
    }
}
