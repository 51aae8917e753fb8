// Wall time of a command run again and again, each run a new process: the figure the cold-start
// targets are about. A shell loop around `date` adds two forks and a shell's own start to every sample
// (~10 ms on this machine, as much as the tools themselves), so the bench scripts time through this.
//   mxkit_bench_timeit RUNS COMMAND [ARG...]     prints "best B ms  median M ms  (RUNS runs)"
// The command's output goes to /dev/null; a run that exits non-zero is still timed (bad-input cases).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: %s RUNS COMMAND [ARG...]\n", argv[0]);
        return 2;
    }
    char* end = nullptr;
    long runs = std::strtol(argv[1], &end, 10);
    if (*end != '\0' || runs < 1 || runs > 100000) {
        std::fprintf(stderr, "%s: RUNS must be a number from 1 to 100000, not '%s'\n", argv[0], argv[1]);
        return 2;
    }
    std::vector<double> ms;
    for (long i = 0; i < runs; ++i) {
        auto start = std::chrono::steady_clock::now();
        pid_t pid = fork();
        if (pid < 0) {
            std::perror("fork");
            return 2;
        }
        if (pid == 0) {
            int null = open("/dev/null", O_WRONLY);
            dup2(null, 1);
            dup2(null, 2);
            execvp(argv[2], argv + 2);
            _exit(127);
        }
        int status = 0;
        waitpid(pid, &status, 0);
        auto stop = std::chrono::steady_clock::now();
        if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
            std::fprintf(stderr, "%s: cannot run %s\n", argv[0], argv[2]);
            return 2;
        }
        ms.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
    }
    std::sort(ms.begin(), ms.end());
    std::printf("best %7.2f ms  median %7.2f ms  (%ld runs)\n", ms.front(), ms[ms.size() / 2], runs);
    return 0;
}
