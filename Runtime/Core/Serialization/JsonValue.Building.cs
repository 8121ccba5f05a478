#nullable enable
using System;
using System.Collections.Generic;
using System.Globalization;

namespace MotionStyle.Core.Serialization
{
    // Building documents in code: factories, Add and Set (the writer's side of JsonValue; reading is in JsonValue.cs).
    // Internal: players only read; the offline writers build through MotionStyle.Authoring.Files.JsonBuild.
    public sealed partial class JsonValue
    {
        // ---------------------------------------------------------------- factories

        /// <summary>A new <c>null</c> value (a fresh node each time, so it can take its own place in a tree).</summary>
        internal static JsonValue Null => new JsonValue(JsonKind.Null, 0, null);

        /// <summary>A <c>true</c> or <c>false</c> value.</summary>
        internal static JsonValue From(bool value) => new JsonValue(JsonKind.Bool, value ? 1 : 0, null);

        /// <summary>A number. Throws <see cref="ArgumentException"/> for NaN or infinity: JSON cannot represent them.</summary>
        internal static JsonValue From(double value)
        {
            if (!IsFinite(value))
                throw new ArgumentException($"{value.ToString(CultureInfo.InvariantCulture)} cannot be written: JSON has no NaN or Infinity.", nameof(value));
            return new JsonValue(JsonKind.Number, value, null);
        }

        /// <summary>A string value (not null).</summary>
        internal static JsonValue From(string value)
        {
            if (value == null) throw new ArgumentNullException(nameof(value));
            return new JsonValue(JsonKind.String, 0, value);
        }

        /// <summary>An array holding <paramref name="items"/> in order.</summary>
        internal static JsonValue Array(IEnumerable<JsonValue> items)
        {
            if (items == null) throw new ArgumentNullException(nameof(items));
            var array = NewArray();
            foreach (var item in items) array.Add(item);
            return array;
        }

        /// <summary>An array of numbers. Throws <see cref="ArgumentException"/> if any is NaN or infinite.</summary>
        internal static JsonValue Array(IReadOnlyList<double> numbers) => Numbers(numbers, false);

        /// <summary>
        /// An array of numbers that <c>JsonWriter</c> writes at float32 precision (the shortest text that reads back
        /// to the same <c>float</c>): for data the player bakes to floats anyway, at half the characters of doubles.
        /// </summary>
        internal static JsonValue SingleArray(IReadOnlyList<double> numbers) => Numbers(numbers, true);

        static JsonValue Numbers(IReadOnlyList<double> numbers, bool single)
        {
            if (numbers == null) throw new ArgumentNullException(nameof(numbers));
            var values = new double[numbers.Count];
            for (int i = 0; i < values.Length; i++)
            {
                double v = numbers[i];
                if (!IsFinite(v))
                    throw new ArgumentException($"numbers[{i}] is {v.ToString(CultureInfo.InvariantCulture)}: JSON has no NaN or Infinity.", nameof(numbers));
                values[i] = v;
            }
            return new JsonValue(JsonKind.Array, 0, new NumberArray(values, null) { Single = single });
        }

        /// <summary>A new, empty array; fill it with <see cref="Add(JsonValue)"/>.</summary>
        internal static JsonValue NewArray() => new JsonValue(JsonKind.Array, 0, new List<JsonValue>());

        /// <summary>A new, empty object; fill it with <see cref="Set(string, JsonValue)"/>.</summary>
        internal static JsonValue NewObject() => new JsonValue(JsonKind.Object, 0, new Members());

        internal static JsonValue Parsed(JsonKind kind, double number, object? payload,
            JsonValue? parent, string? key, int index, string source, int line, int column) =>
            new JsonValue(kind, number, payload)
            {
                _parent = parent, _key = key, _index = index, _source = source, _line = line, _column = column,
            };

        internal static object NewObjectPayload() => new Members();

        /// <summary>Gives a parsed array its items: a <c>List&lt;JsonValue&gt;</c> or a <see cref="NumberArray"/>.</summary>
        internal void SetArrayPayload(object payload) => _payload = payload;

        // ---------------------------------------------------------------- building

        /// <summary>Appends <paramref name="item"/> to this array and returns this array (for chaining).</summary>
        internal JsonValue Add(JsonValue item)
        {
            if (item == null) throw new ArgumentNullException(nameof(item));
            var list = ArrayList("add an item");
            Adopt(item, null, list.Count);
            list.Add(item);
            return this;
        }

        /// <summary>Appends a number to this array. Throws <see cref="ArgumentException"/> for NaN or infinity.</summary>
        internal JsonValue Add(double item) => Add(From(item));

        /// <summary>Appends a string to this array.</summary>
        internal JsonValue Add(string item) => Add(From(item));

        /// <summary>
        /// Sets member <paramref name="key"/> of this object and returns this object (for chaining). A new key goes
        /// last; an existing key keeps its position and gets the new value.
        /// </summary>
        internal JsonValue Set(string key, JsonValue value)
        {
            if (key == null) throw new ArgumentNullException(nameof(key));
            if (value == null) throw new ArgumentNullException(nameof(value));
            var members = ObjectMembers("set a member");
            Adopt(value, key, -1);
            members.Set(key, value);
            return this;
        }

        /// <summary>Sets a number member. Throws <see cref="ArgumentException"/> for NaN or infinity.</summary>
        internal JsonValue Set(string key, double value) => Set(key, From(value));

        /// <summary>Sets an integer member.</summary>
        internal JsonValue Set(string key, int value) => Set(key, From(value));

        /// <summary>Sets a string member (not null).</summary>
        internal JsonValue Set(string key, string value) => Set(key, From(value));

        /// <summary>Sets a bool member.</summary>
        internal JsonValue Set(string key, bool value) => Set(key, From(value));

        /// <summary>Sets a member to an array of numbers. Throws <see cref="ArgumentException"/> if any is NaN or infinite.</summary>
        internal JsonValue Set(string key, double[] values) => Set(key, Array(values));

        /// <summary>Sets a member to an array of rows, each an array of numbers (the inverse of <see cref="AsDoubleMatrix"/>).</summary>
        internal JsonValue Set(string key, double[][] rows) => Set(key, rows, false);

        /// <summary>Sets a member to an array of rows of numbers, written at float32 precision when <paramref name="single"/> (see <see cref="SingleArray"/>).</summary>
        internal JsonValue Set(string key, double[][] rows, bool single)
        {
            if (rows == null) throw new ArgumentNullException(nameof(rows));
            var matrix = NewArray();
            for (int r = 0; r < rows.Length; r++)
                matrix.Add(Numbers(rows[r] ?? throw new ArgumentException($"rows[{r}] is null.", nameof(rows)), single));
            return Set(key, matrix);
        }

        void Adopt(JsonValue child, string? key, int index)
        {
            for (var a = this; a != null; a = a._parent)
                if (ReferenceEquals(a, child))
                    throw new ArgumentException("A JSON value cannot contain itself.", nameof(child));
            if (child._parent != null) return;
            child._parent = this;
            child._key = key;
            child._index = index;
        }
    }
}
