namespace UnityEngine
{
    // The legacy Input Manager, used by the Runtime Mood Switching sample when the Input System package is absent.
    public partial class Input
    {
        internal Input() { }
        public static bool GetKeyDown(KeyCode key) => throw null;
    }

    // Unity's values (Runtime/Export/Input/KeyCode.cs): the sample computes Alpha1 + n, so the digits stay contiguous.
    public enum KeyCode
    {
        None = 0,
        Space = 32,
        Minus = 45,
        Alpha0 = 48,
        Alpha1 = 49,
        Alpha2 = 50,
        Alpha3 = 51,
        Alpha4 = 52,
        Alpha5 = 53,
        Alpha6 = 54,
        Alpha7 = 55,
        Alpha8 = 56,
        Alpha9 = 57,
        Equals = 61,
        KeypadMinus = 269,
        KeypadPlus = 270,
    }
}
