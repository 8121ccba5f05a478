using System;
using MotionStyle.Authoring.Alignment;
using MotionStyle.Authoring.Options;
using MotionStyle.Authoring.Translation;
using MotionStyle.Core.Dofs;
using MotionStyle.Core.Features;
using NUnit.Framework;

namespace MotionStyle.Core.Tests.Options
{
    /// <summary>
    /// One parser for the choice options of the CLI and the Unity batch: the same words give the same settings in any
    /// case, a set's modes use the words its file holds, and a wrong word gets the same message from both.
    /// </summary>
    public class OptionChoicesTests
    {
        static readonly string[] Required = { "-styleFolder", "Assets/S", "-neutralFolder", "Assets/N", "-outputFolder", "Assets/Out" };

        static BatchArguments Batch(params string[] extra)
        {
            var all = new string[Required.Length + extra.Length];
            Required.CopyTo(all, 0);
            extra.CopyTo(all, Required.Length);
            return BatchArguments.Parse(all);
        }

        [TestCase("perdof", OmegaMode.PerDof)]
        [TestCase("perDof", OmegaMode.PerDof)]
        [TestCase("SEQUENCE", OmegaMode.Sequence)]
        public void TheCliAndTheBatch_ReadAWordAsTheSameOmegaMode(string word, OmegaMode expected)
        {
            Assert.AreEqual(expected, OptionChoices.Parse<OmegaMode>(word, "--omega-mode"));
            Assert.AreEqual(expected, Batch("-omegaMode", word).Settings.OmegaMode);
        }

        [Test]
        public void EveryChoiceOption_HasAWordForEveryValue()
        {
            void Check<T>() where T : struct, Enum
            {
                foreach (T value in Enum.GetValues(typeof(T)))
                    Assert.AreEqual(value, OptionChoices.Parse<T>(OptionChoices.Word(value).ToUpperInvariant(), "--x"), $"{typeof(T).Name}.{value}");
            }
            Check<RotationMode>(); Check<OmegaMode>(); Check<CueFit>(); Check<NeutralSearch>(); Check<AlignmentMode>();
            Check<TemporalRatio>(); Check<CotwSlackMode>(); Check<GaitDuration>(); Check<RigType>();
            CollectionAssert.AreEqual(new[] { "perDof", "sequence" }, OptionChoices.Words<OmegaMode>(), "a set's modes use its file's words");
            CollectionAssert.AreEqual(new[] { "boundary", "cumulative" }, OptionChoices.Words<CotwSlackMode>());
        }

        [Test]
        public void AWrongWord_GetsOneMessage_FromTheCliParserAndTheBatch()
        {
            var cli = Assert.Throws<ArgumentException>(() => OptionChoices.Parse<AlignmentMode>("warp", "-alignment"));
            var batch = Assert.Throws<BatchArgumentException>(() => Batch("-alignment", "warp"));
            Assert.AreEqual("-alignment 'warp' is not one of: auto, phase, cotw.", cli!.Message);
            Assert.AreEqual(cli.Message, batch!.Message);
            Assert.AreEqual("-alignment", batch.Argument);
        }

        [Test]
        public void ACommandsOwnChoice_UsesTheSameParserAndMessage()
        {
            Assert.AreEqual(2, OptionChoices.Parse("OFF", "--residual", ("highpass", 0), ("all", 1), ("off", 2)));
            var e = Assert.Throws<ArgumentException>(() => OptionChoices.Parse("none", "--residual", ("highpass", 0), ("off", 2)));
            Assert.AreEqual("--residual 'none' is not one of: highpass, off.", e!.Message);
        }

        [Test]
        public void ATypeWithoutWords_IsAProgrammingError()
        {
            Assert.Throws<ArgumentException>(() => OptionChoices.Parse<DayOfWeek>("monday", "--day"));
        }
    }
}
