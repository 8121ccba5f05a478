// Compile-only stand-in: Unity's exact public signatures, no behaviour.
using System;

namespace UnityEngine.Playables
{
    public partial interface IPlayable
    {
        PlayableHandle GetHandle();
    }

    public partial interface IPlayableOutput
    {
        PlayableOutputHandle GetHandle();
    }

    public partial struct PlayableHandle
    {
    }

    public partial struct PlayableOutputHandle
    {
    }

    public enum DirectorUpdateMode
    {
        DSPClock = 0,
        GameTime = 1,
        UnscaledGameTime = 2,
        Manual = 3,
    }

    public partial struct PlayableGraph
    {
        public static PlayableGraph Create(string name) => throw null;
        public void Destroy() => throw null;
        public bool IsValid() => throw null;
        public void Play() => throw null;
        public void Evaluate(float deltaTime) => throw null;
        public void SetTimeUpdateMode(DirectorUpdateMode value) => throw null;
        public bool Connect<U, V>(U source, int sourceOutputPort, V destination, int destinationInputPort)
            where U : struct, IPlayable
            where V : struct, IPlayable => throw null;
    }

    public static partial class PlayableExtensions
    {
        public static bool IsValid<U>(this U playable) where U : struct, IPlayable => throw null;
        public static void SetSpeed<U>(this U playable, double value) where U : struct, IPlayable => throw null;
        public static double GetSpeed<U>(this U playable) where U : struct, IPlayable => throw null;
        public static double GetTime<U>(this U playable) where U : struct, IPlayable => throw null;
        public static void SetTime<U>(this U playable, double value) where U : struct, IPlayable => throw null;
        public static void SetInputWeight<U>(this U playable, int inputIndex, float weight) where U : struct, IPlayable => throw null;
    }

    public static partial class PlayableOutputExtensions
    {
        public static void SetSourcePlayable<U, V>(this U output, V value)
            where U : struct, IPlayableOutput
            where V : struct, IPlayable => throw null;
    }
}
