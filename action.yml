# GitHub Action: lint MaterialX documents and node libraries with mxlint and upload the findings to code
# scanning as SARIF. Uses an installed mxlint when there is one, else builds it from this action's sources.
# docs/ci-recipes.md shows a workflow; tests/cli/test_ci_recipes.sh runs the shell steps.
name: mxlint
description: Lint MaterialX documents and node libraries (mxkit) and upload the findings as SARIF
author: mxkit
branding:
  icon: check-circle
  color: blue

inputs:
  paths:
    description: Files and folders to lint, separated by spaces (folders are searched for *.mtlx)
    default: "."
  args:
    description: More mxlint arguments, e.g. "--select spec --baseline mxlint-baseline.json"
    default: ""
  mxlint:
    description: The mxlint to run; empty means mxlint on PATH, or else one built from this action's sources
    default: ""
  sarif-file:
    description: Where the SARIF report is written
    default: mxlint.sarif
  upload-sarif:
    description: Upload the SARIF report to code scanning (needs the security-events write permission)
    default: "true"
  category:
    description: The code-scanning category of the upload
    default: mxlint
  annotations:
    description: Also annotate the findings on the changed lines (a second run with --format github)
    default: "true"
  fail-on-error:
    description: Fail the step when mxlint reports error-level findings (exit code 1)
    default: "true"

outputs:
  sarif-file:
    description: The SARIF report
    value: ${{ inputs.sarif-file }}
  exit-code:
    description: "mxlint's exit code: 0 no error-level findings, 1 error-level findings, 2 could not run"
    value: ${{ steps.lint.outputs.exit-code }}

runs:
  using: composite
  steps:
    - id: locate
      name: Find or build mxlint
      shell: bash
      env:
        MXLINT_INPUT: ${{ inputs.mxlint }}
        MXKIT_SOURCE: ${{ github.action_path }}
        MXKIT_BUILD: ${{ runner.temp }}/mxkit-build
      run: |
        set -euo pipefail
        if [ -n "$MXLINT_INPUT" ]; then
          exe=$MXLINT_INPUT
        elif command -v mxlint >/dev/null 2>&1; then
          exe=$(command -v mxlint)
        else
          echo "::group::Building mxlint from $MXKIT_SOURCE"
          "$MXKIT_SOURCE/scripts/setup-deps"
          cmake -S "$MXKIT_SOURCE" -B "$MXKIT_BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release \
                -DMXKIT_BUILD_TESTS=OFF -DMXKIT_BUILD_BENCH=OFF
          cmake --build "$MXKIT_BUILD" --target mxlint
          exe=$MXKIT_BUILD/apps/mxlint
          echo "::endgroup::"
        fi
        "$exe" --version
        echo "mxlint=$exe" >>"$GITHUB_OUTPUT"

    - id: lint
      name: Lint
      shell: bash
      env:
        MXLINT: ${{ steps.locate.outputs.mxlint }}
        MXLINT_PATHS: ${{ inputs.paths }}
        MXLINT_ARGS: ${{ inputs.args }}
        SARIF_FILE: ${{ inputs.sarif-file }}
        ANNOTATIONS: ${{ inputs.annotations }}
      run: |
        # Exit code 1 (error-level findings) still uploads the report: the last step fails the job.
        set +e
        mkdir -p "$(dirname "$SARIF_FILE")"
        # Paths and arguments are split at spaces on purpose: they are lists.
        "$MXLINT" --format sarif -o "$SARIF_FILE" $MXLINT_ARGS $MXLINT_PATHS
        rc=$?
        echo "exit-code=$rc" >>"$GITHUB_OUTPUT"
        if [ "$rc" -ge 2 ]; then
          echo "::error title=mxlint::mxlint could not run (exit code $rc)"
          exit "$rc"
        fi
        if [ "$ANNOTATIONS" = true ]; then
          "$MXLINT" --format github $MXLINT_ARGS $MXLINT_PATHS || true
        fi

    - name: Upload SARIF
      if: always() && inputs.upload-sarif == 'true' && steps.lint.outputs.exit-code != '' && steps.lint.outputs.exit-code != '2'
      uses: github/codeql-action/upload-sarif@v3
      with:
        sarif_file: ${{ inputs.sarif-file }}
        category: ${{ inputs.category }}

    - name: Fail on error-level findings
      if: inputs.fail-on-error == 'true' && steps.lint.outputs.exit-code == '1'
      shell: bash
      run: |
        echo "::error title=mxlint::mxlint reported error-level findings (see the annotations or code scanning)"
        exit 1
