using System.Runtime.CompilerServices;

// Here rather than in the .csproj so that Unity, which compiles this folder from its asmdef, sees the same grants.
// MotionStyle.Authoring (Editor-only) shares the contact detector's run helpers and the foot trajectories.
[assembly: InternalsVisibleTo("MotionStyle.Authoring")]
// The player's asset layer keeps the set's modes as the words .sfset files use (SetModeWords).
[assembly: InternalsVisibleTo("MotionStyle.Runtime")]
[assembly: InternalsVisibleTo("MotionStyle.Core.Tests")]
// The .NET benchmarks drive the per-frame playback over managed buffers (ArrayBuffer), as the tests do.
[assembly: InternalsVisibleTo("MotionStyle.Benchmarks")]
