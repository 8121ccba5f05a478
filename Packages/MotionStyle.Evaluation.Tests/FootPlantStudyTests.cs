using System.Collections.Generic;
using NUnit.Framework;

namespace MotionStyle.Evaluation.Tests
{
    /// <summary>The foot plant on held-out walks (<see cref="FootPlantStudy"/>): smooth plants, one plant offline and at run time.</summary>
    public class FootPlantStudyTests
    {
        [Test]
        public void HeldOutWalks_PrintTheFootPlantTable()
        {
            var rows = new List<FootPlantStudy.Row>();
            foreach (var (pair, sets, target) in FootPlantStudy.HeldOutPairs())
                foreach (double fps in new[] { 30.0, 60.0 })
                    rows.Add(FootPlantStudy.Measure(pair, sets, target, fps));
            TestContext.WriteLine(FootPlantStudy.Table(rows));
        }
    }
}
