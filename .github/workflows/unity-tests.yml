# Runs the package's Unity Test Framework tests (Tests/Editor and Tests/Runtime) in real Unity editors with
# game-ci's unity-test-runner in package mode. It needs a Unity licence: add the repository secrets UNITY_LICENSE
# (the .ulf file's contents), UNITY_EMAIL and UNITY_PASSWORD (Settings > Secrets and variables > Actions; see
# game.ci's "activation" guide). Without them the test job is skipped, not failed, so forks stay green.
# The .NET build (stand-in compile of Runtime/Unity, Editor and these tests, plus the Core tests) runs in the main CI.
# The package is checked out into package/ and a minimal Unity project is written beside it (unity-project/) that
# references it by a file: path and lists it in "testables": game-ci's packageMode would create its temporary
# project inside the package root, where Unity scans its Library/ and ProjectSettings/ as package content.
name: Unity tests

on:
  push:
    branches: [main]
  pull_request:
  workflow_dispatch:

concurrency:
  group: unity-tests-${{ github.ref }}
  cancel-in-progress: true

jobs:
  licence:
    name: Unity licence available?
    runs-on: ubuntu-latest
    outputs:
      available: ${{ steps.check.outputs.available }}
    steps:
      - id: check
        env:
          UNITY_LICENSE: ${{ secrets.UNITY_LICENSE }}
        # Secrets cannot be read in a job's `if:`; an output can.
        run: |
          if [ -n "$UNITY_LICENSE" ]; then echo "available=true" >> "$GITHUB_OUTPUT"; else echo "available=false" >> "$GITHUB_OUTPUT"; fi

  test:
    name: ${{ matrix.testMode }} on Unity ${{ matrix.unityVersion }}
    needs: licence
    if: needs.licence.outputs.available == 'true'
    runs-on: ubuntu-latest
    timeout-minutes: 45
    strategy:
      fail-fast: false
      matrix:
        # The supported versions (package.json "unity": "2021.3"): the three LTS lines the stand-in is checked against.
        unityVersion: [2021.3.45f1, 2022.3.55f1, 6000.0.32f1]
        testMode: [EditMode, PlayMode]
    env:
      PROJECT: unity-project
    steps:
      - uses: actions/checkout@v4
        with:
          lfs: true
          path: package
      - name: Write a minimal test project outside the package
        run: |
          mkdir -p "$PROJECT/Assets" "$PROJECT/Packages" "$PROJECT/ProjectSettings"
          printf 'm_EditorVersion: %s\n' "${{ matrix.unityVersion }}" > "$PROJECT/ProjectSettings/ProjectVersion.txt"
          # file: paths are relative to the Packages/ folder. No scoped registry: the package vendors its Editor-only
          # MathNet (Editor/Authoring/Plugins), so the manifest is what a user's "Add package from git URL" writes.
          cat > "$PROJECT/Packages/manifest.json" <<'JSON'
          {
            "dependencies": {
              "com.motionstyle.features": "file:../../package",
              "com.unity.test-framework": "1.1.33"
            },
            "testables": ["com.motionstyle.features"]
          }
          JSON
      - uses: actions/cache@v4
        with:
          path: ${{ env.PROJECT }}/Library
          key: Library-${{ matrix.unityVersion }}-${{ matrix.testMode }}-${{ hashFiles('package/package.json') }}
          restore-keys: Library-${{ matrix.unityVersion }}-
      - uses: game-ci/unity-test-runner@v4
        id: tests
        env:
          UNITY_LICENSE: ${{ secrets.UNITY_LICENSE }}
          UNITY_EMAIL: ${{ secrets.UNITY_EMAIL }}
          UNITY_PASSWORD: ${{ secrets.UNITY_PASSWORD }}
        with:
          projectPath: ${{ env.PROJECT }}
          unityVersion: ${{ matrix.unityVersion }}
          testMode: ${{ matrix.testMode }}
          artifactsPath: artifacts-${{ matrix.unityVersion }}-${{ matrix.testMode }}
          githubToken: ${{ secrets.GITHUB_TOKEN }}
          checkName: Unity ${{ matrix.unityVersion }} ${{ matrix.testMode }} results
      - name: Unity wrote nothing into the package (every path already had its .meta)
        run: |
          changes="$(git -C package status --porcelain --untracked-files=all)"
          if [ -n "$changes" ]; then echo "Unity created or changed files in the package:"; echo "$changes"; exit 1; fi
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: Unity ${{ matrix.unityVersion }} ${{ matrix.testMode }} results
          path: ${{ steps.tests.outputs.artifactsPath }}
