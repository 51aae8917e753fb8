// Wall time of a command run again and again, each run a new process: the figure the cold-start
// targets are about. A shell loop around `date` adds two forks and a shell's own start to every sample
// (~10 ms on this machine, as much as the tools themselves), so the bench scripts time through this.
//   mxkit_bench_timeit RUNS COMMAND [ARG...]
//       prints "best B ms  median M ms  (RUNS runs)"
//   mxkit_bench_timeit RUNS COMMAND [ARG...] --vs OTHER [ARG...]
//       runs the two in turns and prints each one's line, then "ratio: median R  (B..W)": the median, best
//       and worst of COMMAND's time over OTHER's in the same turn. The virtual build machines have noisy
//       spells that move both alike; a ratio of neighbouring runs is steadier than a ratio of medians.
// The command's output goes to /dev/null; a run that exits non-zero is still timed (bad-input cases).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace {

// One run of argv[0] with its arguments, in ms; -1 when it cannot be run.
double timeOnce(char** argv) {
    auto start = std::chrono::steady_clock::now();
    pid_t pid = fork();
    if (pid < 0) {
        std::perror("fork");
        return -1;
    }
    if (pid == 0) {
        int null = open("/dev/null", O_WRONLY);
        dup2(null, 1);
        dup2(null, 2);
        execvp(argv[0], argv);
        _exit(127);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    auto stop = std::chrono::steady_clock::now();
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
        std::fprintf(stderr, "mxkit_bench_timeit: cannot run %s\n", argv[0]);
        return -1;
    }
    return std::chrono::duration<double, std::milli>(stop - start).count();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

void printTimes(const std::vector<double>& ms) {
    std::printf("best %7.2f ms  median %7.2f ms  (%zu runs)\n", *std::min_element(ms.begin(), ms.end()), median(ms),
                ms.size());
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: %s RUNS COMMAND [ARG...] [--vs OTHER [ARG...]]\n", argv[0]);
        return 2;
    }
    char* end = nullptr;
    long runs = std::strtol(argv[1], &end, 10);
    if (*end != '\0' || runs < 1 || runs > 100000) {
        std::fprintf(stderr, "%s: RUNS must be a number from 1 to 100000, not '%s'\n", argv[0], argv[1]);
        return 2;
    }
    // Split COMMAND ... --vs OTHER ... in place: argv ends each with a null pointer.
    char** other = nullptr;
    for (int i = 2; i < argc; ++i)
        if (std::strcmp(argv[i], "--vs") == 0) {
            argv[i] = nullptr;
            other = argv + i + 1;
            break;
        }
    if (argv[2] == nullptr || (other && *other == nullptr)) {
        std::fprintf(stderr, "%s: --vs needs a command on both sides\n", argv[0]);
        return 2;
    }
    std::vector<double> ms, otherMs, ratios;
    for (long i = 0; i < runs; ++i) {
        double a = timeOnce(argv + 2);
        if (a < 0) return 2;
        ms.push_back(a);
        if (!other) continue;
        double b = timeOnce(other);
        if (b < 0) return 2;
        otherMs.push_back(b);
        ratios.push_back(a / b);
    }
    printTimes(ms);
    if (other) {
        printTimes(otherMs);
        std::printf("ratio: median %.2f  (%.2f..%.2f)\n", median(ratios), *std::min_element(ratios.begin(), ratios.end()),
                    *std::max_element(ratios.begin(), ratios.end()));
    }
    return 0;
}
