using System.Runtime.CompilerServices;

// Here rather than in the .csproj so that Unity, which compiles this folder from its asmdef, sees the same grant (as
// Runtime/Core/AssemblyInfo.cs): the Core tests check the neutral library's kept joint rotations.
[assembly: InternalsVisibleTo("MotionStyle.Core.Tests")]
// The CLI tests write the shipped clips in other length units with the one scaler (ClipUnits).
[assembly: InternalsVisibleTo("MotionStyle.Cli.Tests")]
// The CLI (assembly motionstyle) builds its --json with the same optional-value helpers as the batch summary (JsonValues).
[assembly: InternalsVisibleTo("motionstyle")]
