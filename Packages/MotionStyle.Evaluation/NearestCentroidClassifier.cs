using System;
using System.Collections.Generic;

namespace MotionStyle.Evaluation
{
    /// <summary>
    /// A nearest-centroid classifier over standardised features: each feature is z-scored with the training samples'
    /// mean and standard deviation (a feature that does not vary gets deviation 1), each label's centroid is the mean of
    /// its samples, and a sample takes the label of the nearest centroid (Euclidean; ties go to the label first in
    /// ordinal order). A NaN feature (e.g. no gait period) counts as the training mean.
    /// </summary>
    public sealed class NearestCentroidClassifier
    {
        readonly double[] _mean, _scale;
        readonly double[][] _centroids;

        NearestCentroidClassifier(string[] labels, double[] mean, double[] scale, double[][] centroids)
        {
            Labels = labels; _mean = mean; _scale = scale; _centroids = centroids;
        }

        /// <summary>The labels, sorted ordinally.</summary>
        public string[] Labels { get; }
        /// <summary>Features per sample.</summary>
        public int FeatureCount => _mean.Length;

        /// <summary>Trains on labelled samples.</summary>
        /// <exception cref="ArgumentException">No samples, counts disagree, or samples have different lengths.</exception>
        public static NearestCentroidClassifier Train(IReadOnlyList<string> labels, IReadOnlyList<double[]> samples)
        {
            if (labels == null) throw new ArgumentNullException(nameof(labels));
            if (samples == null) throw new ArgumentNullException(nameof(samples));
            if (samples.Count == 0 || labels.Count != samples.Count)
                throw new ArgumentException($"Need one label per sample and at least one sample ({labels.Count} labels, {samples.Count} samples).", nameof(samples));
            int k = samples[0].Length;
            foreach (double[] s in samples)
                if (s == null || s.Length != k) throw new ArgumentException($"Every sample needs {k} features.", nameof(samples));
            var mean = new double[k];
            var scale = new double[k];
            for (int i = 0; i < k; i++)
            {
                double sum = 0; int n = 0;
                foreach (double[] s in samples) if (!double.IsNaN(s[i])) { sum += s[i]; n++; }
                mean[i] = n > 0 ? sum / n : 0;
                double ss = 0;
                foreach (double[] s in samples) if (!double.IsNaN(s[i])) ss += (s[i] - mean[i]) * (s[i] - mean[i]);
                double sd = n > 1 ? Math.Sqrt(ss / (n - 1)) : 0;
                scale[i] = sd > 1e-12 ? sd : 1;
            }
            var names = new SortedSet<string>(labels, StringComparer.Ordinal);
            var sorted = new string[names.Count];
            names.CopyTo(sorted);
            var centroids = new double[sorted.Length][];
            for (int c = 0; c < sorted.Length; c++)
            {
                var sum = new double[k];
                int count = 0;
                for (int s = 0; s < samples.Count; s++)
                {
                    if (labels[s] != sorted[c]) continue;
                    double[] z = Standardise(samples[s], mean, scale);
                    for (int i = 0; i < k; i++) sum[i] += z[i];
                    count++;
                }
                for (int i = 0; i < k; i++) sum[i] /= count;
                centroids[c] = sum;
            }
            return new NearestCentroidClassifier(sorted, mean, scale, centroids);
        }

        /// <summary>The label of the centroid nearest <paramref name="sample"/>.</summary>
        /// <exception cref="ArgumentException">The sample has another feature count.</exception>
        public string Predict(double[] sample) => Labels[Nearest(sample, out _)];

        /// <summary>Distance from <paramref name="sample"/> to every centroid, in <see cref="Labels"/> order (standardised units).</summary>
        public double[] Distances(double[] sample)
        {
            if (sample == null || sample.Length != FeatureCount)
                throw new ArgumentException($"Expected {FeatureCount} features, got {sample?.Length ?? 0}.", nameof(sample));
            double[] z = Standardise(sample, _mean, _scale);
            var d = new double[_centroids.Length];
            for (int c = 0; c < d.Length; c++)
            {
                double s = 0;
                for (int i = 0; i < z.Length; i++) s += (z[i] - _centroids[c][i]) * (z[i] - _centroids[c][i]);
                d[c] = Math.Sqrt(s);
            }
            return d;
        }

        int Nearest(double[] sample, out double distance)
        {
            double[] d = Distances(sample);
            int best = 0;
            for (int c = 1; c < d.Length; c++) if (d[c] < d[best]) best = c;
            distance = d[best];
            return best;
        }

        static double[] Standardise(double[] x, double[] mean, double[] scale)
        {
            var z = new double[x.Length];
            for (int i = 0; i < x.Length; i++) z[i] = double.IsNaN(x[i]) ? 0 : (x[i] - mean[i]) / scale[i];
            return z;
        }
    }

    /// <summary>Counts of (true label, predicted label) pairs.</summary>
    public sealed class ConfusionMatrix
    {
        /// <summary>An empty matrix over <paramref name="labels"/> (rows: true label, columns: predicted).</summary>
        public ConfusionMatrix(IReadOnlyList<string> labels)
        {
            if (labels == null) throw new ArgumentNullException(nameof(labels));
            Labels = new List<string>(labels).ToArray();
            Counts = new int[Labels.Length][];
            for (int i = 0; i < Counts.Length; i++) Counts[i] = new int[Labels.Length];
        }

        /// <summary>Row and column labels.</summary>
        public string[] Labels { get; }
        /// <summary><c>Counts[true][predicted]</c>.</summary>
        public int[][] Counts { get; }

        /// <summary>Counts one sample.</summary>
        /// <exception cref="ArgumentException">A label is not in <see cref="Labels"/>.</exception>
        public void Add(string truth, string predicted)
        {
            int t = Array.IndexOf(Labels, truth), p = Array.IndexOf(Labels, predicted);
            if (t < 0) throw new ArgumentException($"Label '{truth}' is not one of the matrix's.", nameof(truth));
            if (p < 0) throw new ArgumentException($"Label '{predicted}' is not one of the matrix's.", nameof(predicted));
            Counts[t][p]++;
        }

        /// <summary>Samples counted.</summary>
        public int Total
        {
            get
            {
                int n = 0;
                foreach (int[] row in Counts) foreach (int c in row) n += c;
                return n;
            }
        }

        /// <summary>Share of samples on the diagonal, 0..1 (0 when empty).</summary>
        public double Accuracy
        {
            get
            {
                int total = Total, hit = 0;
                for (int i = 0; i < Labels.Length; i++) hit += Counts[i][i];
                return total > 0 ? (double)hit / total : 0;
            }
        }

        /// <summary>Share of the samples of <paramref name="truth"/> predicted as such (NaN when there are none).</summary>
        public double Recall(string truth)
        {
            int t = Array.IndexOf(Labels, truth);
            if (t < 0) return double.NaN;
            int n = 0;
            foreach (int c in Counts[t]) n += c;
            return n > 0 ? (double)Counts[t][t] / n : double.NaN;
        }
    }
}
