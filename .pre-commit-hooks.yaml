# pre-commit (https://pre-commit.com) hooks: lint the MaterialX files a commit touches. docs/ci-recipes.md
# shows how to use each. Every hook runs once over all the staged files (require_serial): mxlint lints them
# in parallel itself, and --fix renames references across the files it is given.

# mxlint, mxlint-fix: the installed mxlint (on PATH: `cmake --install`, a package, a CI image).
- id: mxlint
  name: mxlint
  description: Lint MaterialX documents and node libraries with an installed mxlint (mxkit)
  entry: mxlint
  language: system
  files: \.mtlx$
  require_serial: true
- id: mxlint-fix
  name: mxlint --fix
  description: Apply mxlint's safe fixes (renames, legacy upgrade) with an installed mxlint, then lint
  entry: mxlint --fix
  language: system
  files: \.mtlx$
  require_serial: true

# mxlint-build, mxlint-fix-build: nothing installed beforehand. The first run builds mxlint from this
# repository into pre-commit's cache (a Release build of libmxkit and mxlint: a few minutes; needs the
# build dependencies of README.md), later runs reuse it.
- id: mxlint-build
  name: mxlint (built into the pre-commit cache)
  description: Lint MaterialX documents with mxlint built from mxkit's sources on first use
  entry: scripts/pre-commit-mxlint
  language: script
  files: \.mtlx$
  require_serial: true
- id: mxlint-fix-build
  name: mxlint --fix (built into the pre-commit cache)
  description: Apply mxlint's safe fixes with mxlint built from mxkit's sources on first use, then lint
  entry: scripts/pre-commit-mxlint --fix
  language: script
  files: \.mtlx$
  require_serial: true
