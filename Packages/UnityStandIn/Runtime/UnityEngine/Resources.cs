namespace UnityEngine
{
    // PlayMode tests load the clips their pre-build setup saved under a Resources folder (players have no AssetDatabase).
    public sealed partial class Resources
    {
        internal Resources() { }
        public static T Load<T>(string path) where T : Object => throw null;
    }
}
