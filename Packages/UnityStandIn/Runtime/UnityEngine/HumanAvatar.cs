namespace UnityEngine
{
    // What a PlayMode test needs to build a humanoid Avatar in code (AvatarBuilder.BuildHumanAvatar) and optimize it.
    public partial struct HumanDescription
    {
        public HumanBone[] human;
        public SkeletonBone[] skeleton;
    }

    public partial struct HumanBone
    {
        public HumanLimit limit;
        public string boneName { get => throw null; set => throw null; }
        public string humanName { get => throw null; set => throw null; }
    }

    public partial struct HumanLimit
    {
        public bool useDefaultValues { get => throw null; set => throw null; }
    }

    public partial struct SkeletonBone
    {
        public string name;
        public Vector3 position;
        public Quaternion rotation;
        public Vector3 scale;
    }

    public partial class AvatarBuilder
    {
        public static Avatar BuildHumanAvatar(GameObject go, HumanDescription humanDescription) => throw null;
    }

    public partial class AnimatorUtility
    {
        public static void OptimizeTransformHierarchy(GameObject go, string[] exposedTransforms) => throw null;
    }

    public partial class Transform
    {
        public Vector3 localScale { get => throw null; set => throw null; }
    }
}
