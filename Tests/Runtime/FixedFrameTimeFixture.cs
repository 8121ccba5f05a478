using NUnit.Framework;
using UnityEngine;

namespace MotionStyle.Tests
{
    /// <summary>
    /// PlayMode fixtures that step the player at a fixed frame time: <see cref="Time.captureDeltaTime"/> is
    /// <see cref="FrameSeconds"/> during each test (fades and paths then take a whole number of frames) and restored after.
    /// NUnit runs this SetUp before a derived fixture's and this TearDown after its.
    /// </summary>
    public abstract class FixedFrameTimeFixture
    {
        /// <summary>The frame time every test of the fixture runs at, s.</summary>
        protected const float FrameSeconds = 1f / 60f;

        float m_SavedCaptureDeltaTime;

        [SetUp]
        public void FixFrameTime()
        {
            m_SavedCaptureDeltaTime = Time.captureDeltaTime;
            Time.captureDeltaTime = FrameSeconds;
        }

        [TearDown]
        public void RestoreFrameTime() => Time.captureDeltaTime = m_SavedCaptureDeltaTime;
    }
}
