// Compile-only stand-in: Unity's exact public signatures, no behaviour.
using UnityEngine.Playables;

namespace UnityEngine.Animations
{
    public partial interface IAnimationJob
    {
        void ProcessAnimation(AnimationStream stream);
        void ProcessRootMotion(AnimationStream stream);
    }

    public partial interface IAnimationJobPlayable : IPlayable
    {
        T GetJobData<T>() where T : struct, IAnimationJob;
        void SetJobData<T>(T jobData) where T : struct, IAnimationJob;
    }

    public partial struct AnimationStream
    {
        public bool isValid => throw null;
        public Vector3 velocity { get => throw null; set => throw null; }
        public AnimationHumanStream AsHuman() => throw null;
    }

    public partial struct AnimationHumanStream
    {
        public float humanScale => throw null;
        public float GetMuscle(MuscleHandle muscle) => throw null;
        public void SetMuscle(MuscleHandle muscle, float value) => throw null;
        public Vector3 GetGoalPositionFromPose(AvatarIKGoal index) => throw null;
        public Quaternion GetGoalRotationFromPose(AvatarIKGoal index) => throw null;
        public void SetGoalPosition(AvatarIKGoal index, Vector3 pos) => throw null;
        public void SetGoalRotation(AvatarIKGoal index, Quaternion rot) => throw null;
        public void SetGoalWeightPosition(AvatarIKGoal index, float value) => throw null;
        public void SetGoalWeightRotation(AvatarIKGoal index, float value) => throw null;
        public void SolveIK() => throw null;
        public Vector3 bodyLocalPosition { get => throw null; set => throw null; }
    }

    public partial struct MuscleHandle
    {
        public string name => throw null;
        public static int muscleHandleCount => throw null;
        public static void GetMuscleHandles(MuscleHandle[] muscleHandles) => throw null;
    }

    public partial struct TransformStreamHandle
    {
        public Vector3 GetPosition(AnimationStream stream) => throw null;
        public void SetRotation(AnimationStream stream, Quaternion rotation) => throw null;
        public Quaternion GetLocalRotation(AnimationStream stream) => throw null;
        public void SetLocalRotation(AnimationStream stream, Quaternion rotation) => throw null;
        public void GetGlobalTR(AnimationStream stream, out Vector3 position, out Quaternion rotation) => throw null;
        public Vector3 GetLocalPosition(AnimationStream stream) => throw null;
        public void SetLocalPosition(AnimationStream stream, Vector3 position) => throw null;
    }

    public static partial class AnimatorJobExtensions
    {
        public static TransformStreamHandle BindStreamTransform(this Animator animator, Transform transform) => throw null;
    }

    public partial struct AnimationScriptPlayable : IAnimationJobPlayable
    {
        public static AnimationScriptPlayable Create<T>(PlayableGraph graph, T jobData, int inputCount = 0) where T : struct, IAnimationJob => throw null;
        public PlayableHandle GetHandle() => throw null;
        public T GetJobData<T>() where T : struct, IAnimationJob => throw null;
        public void SetJobData<T>(T jobData) where T : struct, IAnimationJob => throw null;
    }

    public partial struct AnimationClipPlayable : IPlayable
    {
        public static AnimationClipPlayable Create(PlayableGraph graph, AnimationClip clip) => throw null;
        public PlayableHandle GetHandle() => throw null;
        public void SetApplyFootIK(bool value) => throw null;
        public AnimationClip GetAnimationClip() => throw null;
    }

    public partial struct AnimationPlayableOutput : IPlayableOutput
    {
        public static AnimationPlayableOutput Create(PlayableGraph graph, string name, Animator target) => throw null;
        public PlayableOutputHandle GetHandle() => throw null;
    }
}

namespace UnityEngine.Experimental.Animations
{
    public enum AnimationStreamSource
    {
        DefaultValues,
        PreviousInputs,
    }

    public static partial class AnimationPlayableOutputExtensions
    {
        public static AnimationStreamSource GetAnimationStreamSource(this UnityEngine.Animations.AnimationPlayableOutput output) => throw null;
        public static void SetAnimationStreamSource(this UnityEngine.Animations.AnimationPlayableOutput output, AnimationStreamSource streamSource) => throw null;
        public static ushort GetSortingOrder(this UnityEngine.Animations.AnimationPlayableOutput output) => throw null;
        public static void SetSortingOrder(this UnityEngine.Animations.AnimationPlayableOutput output, ushort sortingOrder) => throw null;
    }
}
