# The library unit tests in mxeval's JSON format: mxkit's own (stdlib, the other official libraries) and the
# studio example's.
. "$(dirname "$0")/lib.sh"

for file in "$SOURCE/tests/stdlib/supplemental_tests.json" "$SOURCE/tests/pbrlib/pbrlib_tests.json" \
            "$SOURCE/tests/bxdf/bxdf_helpers_tests.json" "$SOURCE/tests/libraries/official_libraries_tests.json" \
            "$SOURCE/examples/libraries/studiolib/tests/studiolib_tests.json"; do
  run "mxeval --test $(basename "$file")" mxeval --test "$file"
  expect_rc 0
  expect_out "^[1-9][0-9]* passed, 0 failed$"
done
finish
