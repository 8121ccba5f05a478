#nullable enable
using System.Collections.Generic;
using MotionStyle.Core.Serialization;

namespace MotionStyle.Authoring.Files
{
    /// <summary>
    /// Builds <see cref="JsonValue"/> documents in code for <see cref="JsonWriter"/>: factories, and <c>Set</c>/<c>Add</c>
    /// as extension methods (<c>JsonBuild.NewObject().Set("fps", 60)</c>). Offline only: Core's DOM is read-only to
    /// players, who read sets (<see cref="SfSetJson"/>) but never write them.
    /// </summary>
    /// <remarks>
    /// A node built in code takes its place (its JSON path) from the first container it is added to; adding the same node
    /// to a second container is allowed (it is written twice) but its path stays the first one. An array built from
    /// doubles is stored packed, as the reader stores one.
    /// </remarks>
    public static class JsonBuild
    {
        /// <summary>A new <c>null</c> value (a fresh node each time, so it can take its own place in a tree).</summary>
        public static JsonValue Null => JsonValue.Null;

        /// <summary>A <c>true</c> or <c>false</c> value.</summary>
        public static JsonValue From(bool value) => JsonValue.From(value);

        /// <summary>A number. Throws <see cref="System.ArgumentException"/> for NaN or infinity: JSON cannot represent them.</summary>
        public static JsonValue From(double value) => JsonValue.From(value);

        /// <summary>A string value (not null).</summary>
        public static JsonValue From(string value) => JsonValue.From(value);

        /// <summary>An array holding <paramref name="items"/> in order.</summary>
        public static JsonValue Array(IEnumerable<JsonValue> items) => JsonValue.Array(items);

        /// <summary>An array of numbers. Throws <see cref="System.ArgumentException"/> if any is NaN or infinite.</summary>
        public static JsonValue Array(IReadOnlyList<double> numbers) => JsonValue.Array(numbers);

        /// <summary>
        /// An array of numbers that <see cref="JsonWriter"/> writes at float32 precision (the shortest text that reads back
        /// to the same <c>float</c>): for data the player bakes to floats anyway, at half the characters of doubles.
        /// </summary>
        public static JsonValue SingleArray(IReadOnlyList<double> numbers) => JsonValue.SingleArray(numbers);

        /// <summary>A new, empty array; fill it with <see cref="Add(JsonValue, JsonValue)"/>.</summary>
        public static JsonValue NewArray() => JsonValue.NewArray();

        /// <summary>A new, empty object; fill it with <see cref="Set(JsonValue, string, JsonValue)"/>.</summary>
        public static JsonValue NewObject() => JsonValue.NewObject();

        /// <summary>Appends <paramref name="item"/> to array <paramref name="array"/> and returns the array (for chaining).</summary>
        /// <exception cref="JsonException"><paramref name="array"/> is not an array.</exception>
        /// <exception cref="System.ArgumentException">The item contains the array.</exception>
        public static JsonValue Add(this JsonValue array, JsonValue item) => array.Add(item);

        /// <summary>Appends a number. Throws <see cref="System.ArgumentException"/> for NaN or infinity.</summary>
        public static JsonValue Add(this JsonValue array, double item) => array.Add(item);

        /// <summary>Appends a string.</summary>
        public static JsonValue Add(this JsonValue array, string item) => array.Add(item);

        /// <summary>
        /// Sets member <paramref name="key"/> of object <paramref name="obj"/> and returns the object (for chaining). A new
        /// key goes last; an existing key keeps its position and gets the new value.
        /// </summary>
        /// <exception cref="JsonException"><paramref name="obj"/> is not an object.</exception>
        public static JsonValue Set(this JsonValue obj, string key, JsonValue value) => obj.Set(key, value);

        /// <summary>Sets a number member. Throws <see cref="System.ArgumentException"/> for NaN or infinity.</summary>
        public static JsonValue Set(this JsonValue obj, string key, double value) => obj.Set(key, value);

        /// <summary>Sets an integer member.</summary>
        public static JsonValue Set(this JsonValue obj, string key, int value) => obj.Set(key, value);

        /// <summary>Sets a string member (not null).</summary>
        public static JsonValue Set(this JsonValue obj, string key, string value) => obj.Set(key, value);

        /// <summary>Sets a bool member.</summary>
        public static JsonValue Set(this JsonValue obj, string key, bool value) => obj.Set(key, value);

        /// <summary>Sets a member to an array of numbers. Throws <see cref="System.ArgumentException"/> if any is NaN or infinite.</summary>
        public static JsonValue Set(this JsonValue obj, string key, double[] values) => obj.Set(key, values);

        /// <summary>Sets a member to an array of rows, each an array of numbers (the inverse of <see cref="JsonValue.AsDoubleMatrix"/>).</summary>
        public static JsonValue Set(this JsonValue obj, string key, double[][] rows) => obj.Set(key, rows);

        /// <summary>Sets a member to an array of rows of numbers, written at float32 precision when <paramref name="single"/> (see <see cref="SingleArray"/>).</summary>
        public static JsonValue Set(this JsonValue obj, string key, double[][] rows, bool single) => obj.Set(key, rows, single);
    }
}
