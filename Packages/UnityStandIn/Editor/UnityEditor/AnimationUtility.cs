// Compile-only stand-in (Editor half): Unity's public signatures, no behaviour.
using System;
using UnityEngine;

namespace UnityEditor
{
    public partial class AnimationUtility
    {
        public static EditorCurveBinding[] GetCurveBindings(AnimationClip clip) => throw null;
        public static AnimationCurve GetEditorCurve(AnimationClip clip, EditorCurveBinding binding) => throw null;
        public static void SetEditorCurve(AnimationClip clip, EditorCurveBinding binding, AnimationCurve curve) => throw null;
        public static void SetEditorCurves(AnimationClip clip, EditorCurveBinding[] bindings, AnimationCurve[] curves) => throw null;
        public static AnimationClipSettings GetAnimationClipSettings(AnimationClip clip) => throw null;
        public static void SetAnimationClipSettings(AnimationClip clip, AnimationClipSettings srcClipInfo) => throw null;
    }

    public partial struct EditorCurveBinding : IEquatable<EditorCurveBinding>
    {
        public string path;
        public string propertyName;
        public Type type { get => throw null; set => throw null; }
        public bool isPPtrCurve => throw null;
        public static EditorCurveBinding FloatCurve(string inPath, Type inType, string inPropertyName) => throw null;
        public static bool operator ==(EditorCurveBinding lhs, EditorCurveBinding rhs) => throw null;
        public static bool operator !=(EditorCurveBinding lhs, EditorCurveBinding rhs) => throw null;
        public override int GetHashCode() => throw null;
        public override bool Equals(object other) => throw null;
        public bool Equals(EditorCurveBinding other) => throw null;
    }

    public partial class AnimationClipSettings
    {
        public float startTime;
        public float stopTime;
        public bool loopTime;
        public bool loopBlend;
        public bool keepOriginalOrientation;
        public bool keepOriginalPositionY;
        public bool keepOriginalPositionXZ;
        public bool heightFromFeet;
        public bool mirror;
        public float cycleOffset;
    }
}
