// Compile-only stand-in (Editor half): Unity's public signatures, no behaviour.
using UnityEngine;

namespace UnityEditor
{
    public partial class EditorUtility
    {
        public static bool DisplayDialog(string title, string message, string ok, string cancel) => throw null;
        public static bool DisplayDialog(string title, string message, string ok) => throw null;
        public static int DisplayDialogComplex(string title, string message, string ok, string cancel, string alt) => throw null;
        public static string OpenFolderPanel(string title, string folder, string defaultName) => throw null;
        public static string SaveFolderPanel(string title, string folder, string defaultName) => throw null;
        public static string SaveFilePanel(string title, string directory, string defaultName, string extension) => throw null;
        public static string SaveFilePanelInProject(string title, string defaultName, string extension, string message) => throw null;
        public static void SetDirty(Object target) => throw null;
        public static void DisplayProgressBar(string title, string info, float progress) => throw null;
        public static bool DisplayCancelableProgressBar(string title, string info, float progress) => throw null;
        public static void ClearProgressBar() => throw null;
        public static void FocusProjectWindow() => throw null;
    }

    public sealed partial class EditorApplication
    {
        public static void Exit(int returnValue) => throw null;
        public static bool isCompiling => throw null;
        public delegate void CallbackFunction();
        public static CallbackFunction delayCall;
    }
}
