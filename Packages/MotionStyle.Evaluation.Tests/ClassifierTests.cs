using System;
using System.Collections.Generic;
using MotionStyle.Evaluation;
using NUnit.Framework;

using MotionStyle.Core.Tests;

namespace MotionStyle.Evaluation.Tests
{
    public class ClassifierTests
    {
        // Three clusters in two features of very different scales: feature 0 in units, feature 1 in thousands.
        static readonly (string label, double x, double y)[] Centres = { ("a", 0, 0), ("b", 3, 0), ("c", 0, 3000) };

        static void Clusters(int perLabel, int seed, double noise, List<string> labels, List<double[]> samples)
        {
            var random = new Random(seed);
            foreach (var (label, x, y) in Centres)
                for (int i = 0; i < perLabel; i++)
                {
                    labels.Add(label);
                    samples.Add(new[] { x + noise * Gaussian(random), y + 1000 * noise * Gaussian(random) });
                }
        }

        static double Gaussian(Random r) => Math.Sqrt(-2 * Math.Log(1 - r.NextDouble())) * Math.Cos(2 * Math.PI * r.NextDouble());

        [Test]
        public void SeparatedClusters_AreAllRecognised()
        {
            var labels = new List<string>();
            var samples = new List<double[]>();
            Clusters(20, 1, 0.3, labels, samples);
            NearestCentroidClassifier c = NearestCentroidClassifier.Train(labels, samples);
            CollectionAssert.AreEqual(new[] { "a", "b", "c" }, c.Labels);
            var testLabels = new List<string>();
            var test = new List<double[]>();
            Clusters(50, 2, 0.3, testLabels, test);
            var m = new ConfusionMatrix(c.Labels);
            for (int i = 0; i < test.Count; i++) m.Add(testLabels[i], c.Predict(test[i]));
            Assert.AreEqual(150, m.Total);
            Assert.AreEqual(1.0, m.Accuracy, 1e-12);
            Assert.AreEqual(50, m.Counts[1][1]);
        }

        [Test]
        public void Standardisation_KeepsALargeScaleFeatureFromDrowningTheOthers()
        {
            // Without z-scores, a 1-unit step in feature 0 would be invisible next to feature 1's thousands.
            var labels = new List<string> { "a", "a", "b", "b" };
            var samples = new List<double[]> { new[] { 0.0, 1000 }, new[] { 0.0, -1000 }, new[] { 1.0, 1000 }, new[] { 1.0, -1000 } };
            NearestCentroidClassifier c = NearestCentroidClassifier.Train(labels, samples);
            Assert.AreEqual("a", c.Predict(new[] { 0.1, 900 }));
            Assert.AreEqual("b", c.Predict(new[] { 0.9, -900 }));
        }

        [Test]
        public void ExactDistances_AreInStandardisedUnits()
        {
            // Feature 0: samples 0, 2 (mean 1, sd sqrt(2)); feature 1 constant (scale 1).
            var c = NearestCentroidClassifier.Train(new[] { "lo", "hi" }, new[] { new[] { 0.0, 5 }, new[] { 2.0, 5 } });
            double[] d = c.Distances(new[] { 1.0, 6 });
            Assert.AreEqual(Math.Sqrt(0.5 + 1), d[0], 1e-12, "labels sort ordinally: hi, lo");
            Assert.AreEqual(d[0], d[1], 1e-12);
            Assert.AreEqual("hi", c.Predict(new[] { 1.0, 6 }), "a tie goes to the ordinally first label");
        }

        [Test]
        public void NaNFeature_CountsAsTheTrainingMean()
        {
            var c = NearestCentroidClassifier.Train(new[] { "a", "b" }, new[] { new[] { 0.0, 0 }, new[] { 10.0, 0 } });
            Assert.AreEqual("b", c.Predict(new[] { 9.0, double.NaN }));
        }

        [Test]
        public void MismatchedInput_IsRejected()
        {
            Assert.Throws<ArgumentException>(() => NearestCentroidClassifier.Train(new[] { "a" }, new[] { new[] { 1.0 }, new[] { 2.0 } }));
            var c = NearestCentroidClassifier.Train(new[] { "a" }, new[] { new[] { 1.0, 2 } });
            Assert.Throws<ArgumentException>(() => c.Predict(new[] { 1.0 }));
            Assert.Throws<ArgumentException>(() => new ConfusionMatrix(new[] { "a" }).Add("a", "z"));
        }
    }
}
