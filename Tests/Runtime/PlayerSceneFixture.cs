using NUnit.Framework;
using UnityEngine;
using Object = UnityEngine.Object;

namespace MotionStyle.Tests
{
    /// <summary>
    /// PlayMode fixtures that build one character (<see cref="m_Root"/>) and one set (<see cref="m_Set"/>) per test, at a
    /// fixed frame time: both are destroyed after each test (NUnit runs a derived fixture's TearDown before this one).
    /// </summary>
    public abstract class PlayerSceneFixture : FixedFrameTimeFixture
    {
        /// <summary>The test's character, or null.</summary>
        protected GameObject m_Root;
        /// <summary>The test's feature set, or null.</summary>
        protected StyleFeatureSet m_Set;

        [TearDown]
        public void DestroySceneObjects()
        {
            if (m_Root != null) Object.Destroy(m_Root);
            if (m_Set != null) Object.Destroy(m_Set);
        }
    }
}
