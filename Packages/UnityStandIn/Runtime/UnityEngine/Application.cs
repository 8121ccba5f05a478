namespace UnityEngine
{
    // StylePlayer builds its graph in Play mode only.
    public partial class Application
    {
        internal Application() { }
        public static bool isPlaying => throw null;
    }
}
