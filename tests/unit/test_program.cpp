// Running another program (io/program.h): its output and exit status, arguments passed as they are
// (no shell), and a program that does not exist reported as not started.
#include <doctest/doctest.h>

#include "mxkit/io/program.h"

using namespace mxkit;

TEST_CASE("runProgram returns what the program printed and its exit status") {
    ProgramRun run = runProgram({"sh", "-c", "printf 'a\\000b'; echo ignored >&2; exit 3"});
    CHECK(run.started);
    CHECK(run.exitCode == 3);
    CHECK_FALSE(run.succeeded());
    CHECK(run.output == std::string("a\0b", 3));
}

TEST_CASE("runProgram passes arguments without a shell re-reading them") {
    ProgramRun run = runProgram({"printf", "%s|", "two words", "$HOME", "'quoted'", "; false"});
    CHECK(run.succeeded());
    CHECK(run.output == "two words|$HOME|'quoted'|; false|");
}

TEST_CASE("runProgram reports a program that cannot be started") {
    ProgramRun run = runProgram({"mxkit-no-such-program-here"});
    CHECK_FALSE(run.started);
    CHECK_FALSE(run.succeeded());
    CHECK(runProgram({}).started == false);
}

TEST_CASE("runProgram gives the program an empty standard input") {
    ProgramRun run = runProgram({"cat"});
    CHECK(run.succeeded());
    CHECK(run.output.empty());
}
