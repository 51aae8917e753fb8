# GitLab CI template: lint MaterialX documents and node libraries with mxlint; the findings become a Code
# Quality report (merge-request widget, pipeline tab). Include this file, then set the variables of the
# `mxlint` job or extend `.mxlint`; docs/ci-recipes.md has examples. tests/cli/test_ci_recipes.sh runs its script.
#
# The job uses mxlint from the image (MXLINT, else mxlint on PATH); without one it builds mxlint from an
# mxkit checkout (MXKIT_SOURCE, e.g. a submodule) or a clone of MXKIT_GIT_URL at MXKIT_GIT_REF, which
# needs a Debian 12 image with sudo or root (scripts/setup-deps installs the build dependencies). Both go
# to /tmp, outside the project, so that `mxlint .` does not lint them.

.mxlint:
  stage: test
  image: debian:bookworm
  variables:
    MXLINT_PATHS: "."
    MXLINT_ARGS: ""
    MXLINT: ""
    MXKIT_SOURCE: ""
    MXKIT_GIT_URL: ""
    MXKIT_GIT_REF: main
  script:
    - |
      set -eu
      if [ -z "$MXLINT" ] && command -v mxlint >/dev/null 2>&1; then MXLINT=$(command -v mxlint); fi
      if [ -z "$MXLINT" ]; then
        if [ -z "$MXKIT_SOURCE" ]; then
          if [ -z "$MXKIT_GIT_URL" ]; then
            echo "mxlint: no mxlint in the image; set MXLINT, MXKIT_SOURCE or MXKIT_GIT_URL" >&2
            exit 2
          fi
          command -v git >/dev/null 2>&1 || { apt-get update -qq && apt-get install -y -qq git >/dev/null; }
          MXKIT_SOURCE=/tmp/mxkit-src
          git clone --depth 1 --branch "$MXKIT_GIT_REF" "$MXKIT_GIT_URL" "$MXKIT_SOURCE"
        fi
        "$MXKIT_SOURCE/scripts/setup-deps"
        cmake -S "$MXKIT_SOURCE" -B /tmp/mxkit-build -G Ninja -DCMAKE_BUILD_TYPE=Release \
              -DMXKIT_BUILD_TESTS=OFF -DMXKIT_BUILD_BENCH=OFF >/dev/null
        cmake --build /tmp/mxkit-build --target mxlint
        MXLINT=/tmp/mxkit-build/apps/mxlint
      fi
      set +e
      # Paths and arguments are split at spaces on purpose: they are lists.
      "$MXLINT" --format gitlab -o gl-code-quality-report.json $MXLINT_ARGS $MXLINT_PATHS
      rc=$?
      # The same findings as text in the job log.
      "$MXLINT" $MXLINT_ARGS $MXLINT_PATHS
      exit $rc
  artifacts:
    when: always
    reports:
      codequality: gl-code-quality-report.json

mxlint:
  extends: .mxlint
