using System;

namespace UnityEngine
{
    public partial class Motion : Object
    {
        protected Motion() { }
        public bool isLooping => throw null;
        public Vector3 averageSpeed => throw null;
    }

    public sealed partial class AnimationClip : Motion
    {
        public AnimationClip() { }
        public float length => throw null;
        public void SetCurve(string relativePath, Type type, string propertyName, AnimationCurve curve) => throw null;
    }

    // Declared in full by the editor half; the runtime tests build constant curves.
    public partial class AnimationCurve
    {
        public static AnimationCurve Constant(float timeStart, float timeEnd, float value) => throw null;
    }

    public partial class Avatar : Object
    {
        internal Avatar() { }
        public bool isValid => throw null;
        public bool isHuman => throw null;
    }

    public partial class AvatarBuilder
    {
        internal AvatarBuilder() { }
        public static Avatar BuildGenericAvatar(GameObject go, string rootMotionTransformName) => throw null;
    }

    public enum AvatarIKGoal
    {
        LeftFoot = 0,
        RightFoot = 1,
        LeftHand = 2,
        RightHand = 3,
    }

    public partial class Animator : Behaviour
    {
        internal Animator() { }
        public bool isHuman => throw null;
        public bool applyRootMotion { get => throw null; set => throw null; }
        public Avatar avatar { get => throw null; set => throw null; }
        public Transform GetBoneTransform(HumanBodyBones humanBoneId) => throw null;
        public bool hasTransformHierarchy => throw null;
        public Vector3 deltaPosition => throw null;
        public Quaternion deltaRotation => throw null;
        public void ApplyBuiltinRootMotion() => throw null;
    }

    public enum HumanBodyBones
    {
        LeftUpperLeg = 1,
        RightUpperLeg = 2,
        LeftLowerLeg = 3,
        RightLowerLeg = 4,
        LeftFoot = 5,
        RightFoot = 6,
        LeftToes = 19,
        RightToes = 20,
    }
}
