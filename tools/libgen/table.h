#pragma once
// The compact node tables (docs/libraries.md, "Table format") and their expansion into documents.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "mxkit/model/diagnostic.h"
#include "mxkit/model/document.h"

namespace libgen {

// Everything the tables produce, keyed by the output path relative to the library root, in the order the
// tables name them. Nodedefs are remembered across tables so that a later table (an implementation table)
// can refer to an earlier one's.
struct Generated {
    std::vector<std::pair<std::string, mxkit::Document>> files;
    std::map<std::string, std::vector<mxkit::Element>> nodedefsByFile;
};

// Reads one table and adds what it describes to `out`. Returns the errors found (file:line: message); on
// any error the output must not be written.
std::vector<std::string> expandTable(const std::filesystem::path& table, Generated& out);

}  // namespace libgen
