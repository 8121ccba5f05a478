using System;
using System.Runtime.InteropServices;

namespace MotionStyle.Core.Tests
{
    /// <summary>Which runtime the tests run on, for references only one runtime provides.</summary>
    public static class TestRuntime
    {
        /// <summary>
        /// CoreCLR 3.0 or later: its "R" is the shortest round-trip text, its double.Parse correctly rounded and its
        /// Math.Sin/Cos glibc's (Mono's are the x87 fsin/fcos, off near multiples of pi), so they serve as references.
        /// </summary>
        public static bool IsCoreClr
        {
            get
            {
                string d = RuntimeInformation.FrameworkDescription;
                return d.StartsWith(".NET ", StringComparison.Ordinal) && !d.StartsWith(".NET Framework", StringComparison.Ordinal)
                    && !d.StartsWith(".NET Core 2", StringComparison.Ordinal) && !d.StartsWith(".NET Native", StringComparison.Ordinal);
            }
        }
    }
}
