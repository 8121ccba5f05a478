# Example GitHub Actions workflow (copy to .github/workflows/ of the repository that holds your clips): a matrix of
# N jobs, each running shard K/N of the batch, then one job merging them. Each shard uploads its folder as an
# artifact; the merge job downloads them all and writes the summary one unsharded run would write, byte for byte.
name: motionstyle-batch
on: workflow_dispatch
jobs:
  shard:
    runs-on: ubuntu-latest
    strategy:
      fail-fast: false
      matrix:
        shard: [1, 2, 3, 4, 5, 6, 7, 8]   # N = 8: keep --shard's N equal to the matrix length
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-dotnet@v4
        with: { dotnet-version: "10.0.x" }
      # The tool from a local pack of this package (or from your feed): ReadyToRun on linux-x64.
      - run: |
          dotnet pack path/to/motionstyle/Packages/MotionStyle.Cli -c Release -o feed
          dotnet tool install --tool-path tools motionstyle --add-source feed --version 0.1.0
      - run: tools/motionstyle batch --styles clips/styles --neutrals clips/neutrals -o out/shard-${{ matrix.shard }} --shard ${{ matrix.shard }}/8
      - uses: actions/upload-artifact@v4
        with: { name: "shard-${{ matrix.shard }}", path: "out/shard-${{ matrix.shard }}" }
  merge:
    needs: shard
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-dotnet@v4
        with: { dotnet-version: "10.0.x" }
      - run: |
          dotnet pack path/to/motionstyle/Packages/MotionStyle.Cli -c Release -o feed
          dotnet tool install --tool-path tools motionstyle --add-source feed --version 0.1.0
      - uses: actions/download-artifact@v4
        with: { path: out, pattern: "shard-*" }
      - run: tools/motionstyle batch-merge out/shard-* -o out/all
      - uses: actions/upload-artifact@v4
        with: { name: styles, path: out/all }
