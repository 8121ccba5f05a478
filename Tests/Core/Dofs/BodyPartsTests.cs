using NUnit.Framework;
using MotionStyle.Core.Dofs;

namespace MotionStyle.Core.Tests.Dofs
{
    public class BodyPartsTests
    {
        // Muscle names as HumanTrait.MuscleName lists them (Unity 2021.3), and finger curves as clips name them.
        [TestCase("Spine Front-Back", BodyPart.Torso)]
        [TestCase("UpperChest Twist Left-Right", BodyPart.Torso)]
        [TestCase("Neck Nod Down-Up", BodyPart.Neck)]
        [TestCase("Head Turn Left-Right", BodyPart.Head)]
        [TestCase("Left Eye In-Out", BodyPart.Face)]
        [TestCase("Jaw Close", BodyPart.Face)]
        [TestCase("Left Upper Leg Front-Back", BodyPart.UpperLeg)]
        [TestCase("Right Upper Leg Twist In-Out", BodyPart.UpperLeg)]
        [TestCase("Left Lower Leg Stretch", BodyPart.LowerLeg)]
        [TestCase("Left Foot Up-Down", BodyPart.Foot)]
        [TestCase("Right Toes Up-Down", BodyPart.Toes)]
        [TestCase("Left Shoulder Down-Up", BodyPart.Shoulder)]
        [TestCase("Left Arm Down-Up", BodyPart.UpperArm)]
        [TestCase("Right Arm Twist In-Out", BodyPart.UpperArm)]
        [TestCase("Left Forearm Stretch", BodyPart.Forearm)]
        [TestCase("Right Hand In-Out", BodyPart.Hand)]
        [TestCase("Left Index 1 Stretched", BodyPart.Fingers)]
        [TestCase("Right Thumb Spread", BodyPart.Fingers)]
        [TestCase("LeftHand.Index.1 Stretched", BodyPart.Fingers)]
        [TestCase("RightHand.Little.Spread", BodyPart.Fingers)]
        [TestCase("RootT.y", BodyPart.Root)]
        [TestCase("Tail Wag", BodyPart.Other)]
        public void HumanoidMuscle_MapsToBodyPart(string muscle, BodyPart expected)
        {
            Assert.AreEqual(expected, BodyParts.OfHumanoidMuscle(muscle));
        }

        // Mixamo, Bandai/CMU-style and Blender-style names, bare and as transform paths.
        [TestCase("mixamorig:LeftUpLeg", BodyPart.UpperLeg)]
        [TestCase("mixamorig:LeftLeg", BodyPart.LowerLeg)]
        [TestCase("mixamorig:LeftFoot", BodyPart.Foot)]
        [TestCase("mixamorig:LeftToeBase", BodyPart.Toes)]
        [TestCase("mixamorig:LeftShoulder", BodyPart.Shoulder)]
        [TestCase("mixamorig:LeftArm", BodyPart.UpperArm)]
        [TestCase("mixamorig:LeftForeArm", BodyPart.Forearm)]
        [TestCase("mixamorig:LeftHand", BodyPart.Hand)]
        [TestCase("mixamorig:LeftHandIndex1", BodyPart.Fingers)]
        [TestCase("mixamorig:Hips", BodyPart.Torso)]
        [TestCase("Hips/Spine/Spine1/Neck/Head", BodyPart.Head)]
        [TestCase("Hips/UpperLeg_L/LowerLeg_L", BodyPart.LowerLeg)]
        [TestCase("LHipJoint", BodyPart.UpperLeg)]
        [TestCase("thigh.L", BodyPart.UpperLeg)]
        [TestCase("shin.R", BodyPart.LowerLeg)]
        [TestCase("upper_arm.L", BodyPart.UpperArm)]
        [TestCase("Armature", BodyPart.Other)]
        [TestCase("Sword", BodyPart.Other)]
        public void Bone_MapsToBodyPart(string bone, BodyPart expected)
        {
            Assert.AreEqual(expected, BodyParts.OfBone(bone));
        }
    }
}
