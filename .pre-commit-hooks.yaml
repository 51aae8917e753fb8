# pre-commit (https://pre-commit.com) hook: lint the MaterialX files a change touches.
- id: mxlint
  name: mxlint
  description: Lint MaterialX documents and node libraries (mxkit)
  entry: mxlint
  language: system
  files: \.mtlx$
