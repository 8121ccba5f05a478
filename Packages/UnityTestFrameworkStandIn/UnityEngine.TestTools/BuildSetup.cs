// Compile-only stand-in for the Unity Test Framework's pre-build setup and post-build cleanup hooks, no behaviour.
using System;

namespace UnityEngine.TestTools
{
    /// <summary>Runs in the Editor before the test run (before entering Play Mode or building the test player).</summary>
    public interface IPrebuildSetup
    {
        void Setup();
    }

    /// <summary>Runs in the Editor after the player build, or after the run in the Editor.</summary>
    public interface IPostBuildCleanup
    {
        void Cleanup();
    }

    /// <summary>Names the <see cref="IPrebuildSetup"/> a test class or method needs.</summary>
    [AttributeUsage(AttributeTargets.Class | AttributeTargets.Method, AllowMultiple = true)]
    public class PrebuildSetupAttribute : Attribute
    {
        public PrebuildSetupAttribute(Type setupType) { }
        public PrebuildSetupAttribute(string targetClassName) { }
    }

    /// <summary>Names the <see cref="IPostBuildCleanup"/> a test class or method needs.</summary>
    [AttributeUsage(AttributeTargets.Class | AttributeTargets.Method, AllowMultiple = true)]
    public class PostBuildCleanupAttribute : Attribute
    {
        public PostBuildCleanupAttribute(Type cleanupType) { }
        public PostBuildCleanupAttribute(string className) { }
    }
}
