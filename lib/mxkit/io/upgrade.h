#pragma once
// Upgrading a document written for an older MaterialX (1.22 ... 1.38) to 1.39, in memory, as MaterialX does
// when it reads one: the same version steps, one after the other (docs/upgrade.md lists each).
//
// Every element the upgrade keeps keeps its SourceLocation; an element or attribute it creates takes the
// location of what it was made from, so findings about the upgraded document point into the file as written.

#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "mxkit/model/document.h"

namespace mxkit {

// The version every upgrade ends at.
inline constexpr std::string_view kCurrentVersion = "1.39";

// "1.38" -> {1, 38}; nothing when the text is no "major.minor".
std::optional<std::pair<int, int>> parseVersion(std::string_view version);

// Older than 1.39 (a version that parses and is below it).
bool isLegacyVersion(std::string_view version);

enum class UpgradeStatus {
    Current,      // 1.39 or newer, or no version attribute (MaterialX takes such a document as current)
    Upgraded,     // was older, is now 1.39
    Unsupported,  // older than 1.39, but not a version MaterialX's steps start from (before 1.22, 1.27-1.33)
};

struct UpgradeResult {
    UpgradeStatus status = UpgradeStatus::Current;
    std::string fromVersion;  // the version attribute as written; empty when there was none
    Diagnostics diagnostics;  // what could not be upgraded and was kept as written (warnings)
};

// Upgrades the document in place; a Current or Unsupported document is left exactly as it was.
UpgradeResult upgradeDocument(Document& document);

}  // namespace mxkit
