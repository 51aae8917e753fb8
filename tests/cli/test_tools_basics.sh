# Every tool answers --help and --version, and refuses bad flags with exit code 2.
. "$(dirname "$0")/lib.sh"

for tool in mxlint mxflatten mxeval mxbake; do
  run "$tool --help" "$tool" --help
  expect_rc 0
  expect_out "Usage|usage"
  run "$tool --version" "$tool" --version
  expect_rc 0
  expect_out "^$tool [0-9]+\.[0-9]+\.[0-9]+ \(mxkit, MaterialX 1\.39\)$"
  run "$tool --no-such-flag" "$tool" --no-such-flag
  expect_rc 2
  expect_err "--help"
done

# mxbake is implemented: it bakes rather than saying it is not available.
run "mxbake on a document without a material" mxbake "$SOURCE/tests/data/read/ok.mtlx" -o "$WORK/bake"
expect_no_out "not available"
[ "$rc" -ne 0 ] && ok || fail "baking a document without materials succeeded"
finish
