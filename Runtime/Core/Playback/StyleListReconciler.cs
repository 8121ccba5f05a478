#nullable enable
using System;
using System.Collections.Generic;

namespace MotionStyle.Core.Playback
{
    /// <summary>
    /// Carries edits of a player's authored style list (the Unity Inspector's <i>Styles</i>, edited in Play mode) into the
    /// blend that plays, as <c>SetWeight</c> would: a set whose authored weight changed fades to it, a set added to the
    /// list joins and fades in, a set taken off the list fades to 0 and leaves the blend once silent. Only what the edit
    /// changed is applied, so a mood set by code (<c>SetStyle</c>) survives an unrelated edit (of another field, or of
    /// another set's weight). The authored list may hold nulls, duplicates (the first counts) and weights out of 0..1
    /// (clamped), as a serialized list does mid-edit.
    /// </summary>
    /// <typeparam name="TSet">The set type, compared by reference.</typeparam>
    internal sealed class StyleListReconciler<TSet> where TSet : class
    {
        /// <summary>The fade an Inspector edit starts, seconds: quick, but no pop.</summary>
        public const double EditFadeSeconds = 0.25;
        // A weight this close to 0 has faded out (the fade lands exactly on its target; this only absorbs rounding).
        const double SilentWeight = 1e-9;

        readonly List<TSet> _authored = new List<TSet>();
        readonly List<double> _authoredWeights = new List<double>();
        readonly List<TSet> _leaving = new List<TSet>();

        /// <summary>Sets taken off the authored list that still play, fading out.</summary>
        public int LeavingCount => _leaving.Count;

        /// <summary>
        /// Records <paramref name="sets"/> and <paramref name="weights"/> as what the blend already reflects (a player
        /// re-enabled with its blend kept), so the next <see cref="Apply"/> applies only what changes after this.
        /// </summary>
        public void Reset(IReadOnlyList<TSet?> sets, IReadOnlyList<double> weights)
        {
            Normalise(sets, weights, null, null, _authored, _authoredWeights);
            _leaving.Clear();
        }

        /// <summary>
        /// Applies the change from the last authored list to this one: changed and new entries set their targets (new sets
        /// are appended to <paramref name="playing"/> and the fader), entries gone fade to 0; one fade of
        /// <paramref name="fadeSeconds"/> then starts for every weight, as <c>SetWeight</c> does. A set not yet playing joins
        /// only if <paramref name="usable"/> accepts it (it is asked again at the next edit).
        /// </summary>
        /// <returns>How many sets were appended to the end of <paramref name="playing"/> (the binding must be rebuilt when above 0).</returns>
        public int Apply(IReadOnlyList<TSet?> sets, IReadOnlyList<double> weights, List<TSet> playing, WeightFader fader,
            Func<TSet, bool> usable, double fadeSeconds)
        {
            if (playing == null) throw new ArgumentNullException(nameof(playing));
            if (fader == null) throw new ArgumentNullException(nameof(fader));
            if (fader.Count != playing.Count) throw new ArgumentException($"The fader holds {fader.Count} weights for {playing.Count} sets.", nameof(fader));
            var authored = new List<TSet>();
            var authoredWeights = new List<double>();
            Normalise(sets, weights, playing, usable, authored, authoredWeights);

            int added = 0;
            bool retargeted = false;
            for (int i = 0; i < authored.Count; i++)
            {
                TSet set = authored[i];
                double weight = authoredWeights[i];
                _leaving.Remove(set);
                int index = playing.IndexOf(set);
                if (index < 0)
                {
                    playing.Add(set);
                    fader.Resize(playing.Count);
                    index = playing.Count - 1;
                    added++;
                }
                else
                {
                    int before = _authored.IndexOf(set);
                    if (before >= 0 && _authoredWeights[before] == weight) continue; // not edited: code's target stands
                }
                fader.SetTarget(index, weight);
                retargeted = true;
            }
            foreach (TSet set in _authored)
            {
                if (authored.Contains(set)) continue;
                int index = playing.IndexOf(set);
                if (index < 0) continue;
                fader.SetTarget(index, 0);
                if (!_leaving.Contains(set)) _leaving.Add(set);
                retargeted = true;
            }
            if (retargeted) fader.Begin(fadeSeconds);
            _authored.Clear(); _authored.AddRange(authored);
            _authoredWeights.Clear(); _authoredWeights.AddRange(authoredWeights);
            return added;
        }

        /// <summary>
        /// Removes from <paramref name="playing"/> and the fader each set taken off the authored list that has faded out
        /// (weight and target 0). A leaving set given a weight again by code stays and is no longer leaving.
        /// </summary>
        /// <returns>True when a set was removed (the binding must be rebuilt).</returns>
        public bool RemoveSilent(List<TSet> playing, WeightFader fader)
        {
            if (playing == null) throw new ArgumentNullException(nameof(playing));
            if (fader == null) throw new ArgumentNullException(nameof(fader));
            bool removed = false;
            for (int l = _leaving.Count - 1; l >= 0; l--)
            {
                int index = playing.IndexOf(_leaving[l]);
                if (index < 0 || fader.Target(index) != 0) { _leaving.RemoveAt(l); continue; }
                if (Math.Abs(fader[index]) > SilentWeight) continue;
                playing.RemoveAt(index);
                fader.RemoveAt(index);
                _leaving.RemoveAt(l);
                removed = true;
            }
            return removed;
        }

        /// <summary>Forgets that the last <paramref name="count"/> sets of <paramref name="playing"/> joined (their bind failed): they are dropped again.</summary>
        public static void Undo(List<TSet> playing, WeightFader fader, int count)
        {
            if (count <= 0) return;
            playing.RemoveRange(playing.Count - count, count);
            fader.Resize(playing.Count);
        }

        static void Normalise(IReadOnlyList<TSet?> sets, IReadOnlyList<double> weights, List<TSet>? playing, Func<TSet, bool>? usable,
            List<TSet> into, List<double> intoWeights)
        {
            if (sets == null) throw new ArgumentNullException(nameof(sets));
            if (weights == null) throw new ArgumentNullException(nameof(weights));
            if (weights.Count != sets.Count) throw new ArgumentException($"{weights.Count} weights for {sets.Count} sets.", nameof(weights));
            into.Clear();
            intoWeights.Clear();
            for (int i = 0; i < sets.Count; i++)
            {
                TSet? set = sets[i];
                if (set == null || into.Contains(set)) continue;
                if (usable != null && playing != null && !playing.Contains(set) && !usable(set)) continue;
                double w = weights[i];
                into.Add(set);
                intoWeights.Add(double.IsNaN(w) ? 0 : w < 0 ? 0 : w > 1 ? 1 : w);
            }
        }
    }
}
