#pragma once
// Running another program (git, for mxlint's .gitignore and mxdiff --git) and reading what it prints:
// started directly, never through a shell, so no argument is ever re-parsed; its standard input is
// empty and its standard error discarded, so a prompt or a message cannot hang or clutter a tool.

#include <string>
#include <vector>

namespace mxkit {

struct ProgramRun {
    bool started = false;  // false: the program could not be started (not installed, not executable)
    int exitCode = -1;     // its exit status; -1 when it was killed by a signal or did not start
    std::string output;    // everything it wrote to standard output
    bool succeeded() const { return started && exitCode == 0; }
};

// Runs `arguments[0]` (found on PATH unless it contains a '/') with `arguments`, and waits for it.
ProgramRun runProgram(const std::vector<std::string>& arguments);

}  // namespace mxkit
