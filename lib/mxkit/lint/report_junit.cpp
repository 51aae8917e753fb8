#include "mxkit/lint/report_junit.h"

#include <fmt/core.h>

namespace mxkit::lint {
namespace {

// XML 1.0 allows no control characters but tab, LF and CR, not even escaped: they become '?'.
std::string escape(std::string_view s) {
    std::string out;
    out.reserve(s.size());
    for (char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default:
                if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') out += '?';
                else out += c;
        }
    }
    return out;
}

}  // namespace

std::string formatJUnit(const std::string& name, const std::vector<JUnitSuite>& suites) {
    std::size_t tests = 0, failures = 0;
    double seconds = 0;
    std::string body;
    for (const JUnitSuite& suite : suites) {
        std::size_t suiteFailures = 0;
        for (const JUnitCase& c : suite.cases) suiteFailures += c.failure ? 1 : 0;
        tests += suite.cases.size();
        failures += suiteFailures;
        seconds += suite.seconds;
        body += fmt::format("  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"0\" skipped=\"0\" time=\"{:.3f}\">\n",
                            escape(suite.name), suite.cases.size(), suiteFailures, suite.seconds);
        for (const JUnitCase& c : suite.cases) {
            body += fmt::format("    <testcase name=\"{}\" classname=\"{}\"", escape(c.name), escape(c.classname));
            if (!c.file.empty()) body += fmt::format(" file=\"{}\"", escape(c.file));
            if (c.line) body += fmt::format(" line=\"{}\"", c.line);
            body += fmt::format(" time=\"{:.3f}\"", c.seconds);
            if (!c.failure && c.systemOut.empty()) {
                body += "/>\n";
                continue;
            }
            body += ">\n";
            if (c.failure)
                body += fmt::format("      <failure message=\"{}\" type=\"{}\">{}</failure>\n", escape(c.failure->message),
                                    escape(c.failure->type), escape(c.failure->text));
            if (!c.systemOut.empty()) body += fmt::format("      <system-out>{}</system-out>\n", escape(c.systemOut));
            body += "    </testcase>\n";
        }
        body += "  </testsuite>\n";
    }
    return fmt::format("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"{}\" tests=\"{}\" failures=\"{}\" "
                       "errors=\"0\" time=\"{:.3f}\">\n{}</testsuites>\n",
                       escape(name), tests, failures, seconds, body);
}

}  // namespace mxkit::lint
