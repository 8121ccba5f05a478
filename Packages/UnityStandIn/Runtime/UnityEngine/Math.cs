namespace UnityEngine
{
    public partial struct Vector3
    {
        public float x;
        public float y;
        public float z;
        public Vector3(float x, float y, float z) => throw null;
        public static Vector3 zero => throw null;
        public float sqrMagnitude => throw null;
        public static float Distance(Vector3 a, Vector3 b) => throw null;
        public static Vector3 operator +(Vector3 a, Vector3 b) => throw null;
        public static Vector3 operator -(Vector3 a, Vector3 b) => throw null;
        public static Vector3 operator *(Vector3 a, float d) => throw null;
    }

    public partial struct Quaternion
    {
        public float x;
        public float y;
        public float z;
        public float w;
        public Quaternion(float x, float y, float z, float w) => throw null;
        public static Quaternion identity => throw null;
        public static Quaternion Euler(float x, float y, float z) => throw null;
        public static Quaternion operator *(Quaternion lhs, Quaternion rhs) => throw null;
        public static float Angle(Quaternion a, Quaternion b) => throw null;
    }

    public partial struct Mathf
    {
        public static float Clamp(float value, float min, float max) => throw null;
        public static float Clamp01(float value) => throw null;
        public static float Max(float a, float b) => throw null;
        public static int RoundToInt(float f) => throw null;
    }

    public partial class Time
    {
        internal Time() { }
        public static float time => throw null;
        public static float deltaTime => throw null;
        public static float captureDeltaTime { get => throw null; set => throw null; }
    }

    public partial class Debug
    {
        internal Debug() { }
        public static void Log(object message) => throw null;
        public static void Log(object message, Object context) => throw null;
        public static void LogError(object message) => throw null;
        public static void LogError(object message, Object context) => throw null;
        public static void LogWarning(object message) => throw null;
        public static void LogWarning(object message, Object context) => throw null;
    }
}
