#pragma once
// Node-library unit tests: JSON files of cases (schemas/mxeval-tests.schema.json) that evaluate an element
// of a document at a point and compare with an expected value. `mxeval --test` runs them.

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mxkit/eval/context.h"
#include "mxkit/eval/definitions.h"
#include "mxkit/eval/overrides.h"
#include "mxkit/model/diagnostic.h"
#include "mxkit/resolve/search_path.h"

namespace mxkit::eval {

struct TestCase {
    std::string name;
    std::filesystem::path document;  // resolved against the test file's folder
    std::string element;
    std::string output;              // empty: the element's only output
    EvalPoint point;
    std::vector<InputOverride> overrides;
    std::vector<float> expected;
    float tolerance = 1e-5f;
    SourceLocation location;         // of the case in the test file
};

struct TestFile {
    std::vector<TestCase> cases;
    Diagnostics diagnostics;  // JSON syntax and schema problems, located in the test file
};

TestFile readTestFile(const std::filesystem::path& path);

struct TestOutcome {
    bool passed = false;
    std::vector<float> actual;
    std::string message;  // why it failed (a compile error, the difference)
};

// Builds the definitions a document is evaluated against (its own and the libraries').
using LookupFactory = std::function<std::unique_ptr<DefinitionLookup>(const Document&)>;

TestOutcome runTestCase(const TestCase& testCase, const SearchPath& searchPath, const LookupFactory& lookup);

}  // namespace mxkit::eval
