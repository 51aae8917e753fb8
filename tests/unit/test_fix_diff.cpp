// lint/fix.h's unifiedDiff, which `mxlint --diff` prints.
#include <doctest/doctest.h>

#include <string>

#include "mxkit/lint/fix.h"

using mxkit::lint::unifiedDiff;

TEST_CASE("unifiedDiff: the same text gives nothing, a change gives a hunk with three lines of context") {
    std::string a = "1\n2\n3\n4\n5\n6\n7\n8\n9\n10\n11\n12\n13\n14\n15\n";
    CHECK(unifiedDiff(a, a, "f.mtlx").empty());
    std::string b = "1\n2\n3\n4\n5\n6\nsix\n8\n9\n10\n11\n12\n13\n14\n15\n";
    CHECK(unifiedDiff(a, b, "f.mtlx") ==
          "--- f.mtlx\n+++ f.mtlx (fixed)\n@@ -4,7 +4,7 @@\n 4\n 5\n 6\n-7\n+six\n 8\n 9\n 10\n");
}

TEST_CASE("unifiedDiff: changes far apart are separate hunks, near ones one hunk") {
    std::string a = "a\nb\nc\nd\ne\nf\ng\nh\ni\nj\nk\nl\n";
    std::string far = "A\nb\nc\nd\ne\nf\ng\nh\ni\nj\nk\nL\n";
    CHECK(unifiedDiff(a, far, "x") ==
          "--- x\n+++ x (fixed)\n@@ -1,4 +1,4 @@\n-a\n+A\n b\n c\n d\n@@ -9,4 +9,4 @@\n i\n j\n k\n-l\n+L\n");
    std::string near = "A\nb\nc\nd\ne\nF\ng\nh\ni\nj\nk\nl\n";
    CHECK(unifiedDiff(a, near, "x") ==
          "--- x\n+++ x (fixed)\n@@ -1,9 +1,9 @@\n-a\n+A\n b\n c\n d\n e\n-f\n+F\n g\n h\n i\n");
}

TEST_CASE("unifiedDiff: inserted and removed lines, and a last line without a newline") {
    CHECK(unifiedDiff("a\nb\n", "a\nnew\nb\n", "x") == "--- x\n+++ x (fixed)\n@@ -1,2 +1,3 @@\n a\n+new\n b\n");
    CHECK(unifiedDiff("a\nb\n", "b\n", "x") == "--- x\n+++ x (fixed)\n@@ -1,2 +1,1 @@\n-a\n b\n");
    CHECK(unifiedDiff("a", "b", "x") ==
          "--- x\n+++ x (fixed)\n@@ -1,1 +1,1 @@\n-a\n\\ No newline at end of file\n+b\n\\ No newline at end of file\n");
}
