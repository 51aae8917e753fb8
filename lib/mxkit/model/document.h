#pragma once

#include <memory>
#include <string>

#include "mxkit/model/diagnostic.h"
#include "mxkit/model/element.h"

namespace mxkit {

// One .mtlx file as read, or the result of expanding its XIncludes.
struct Document {
    Element root;  // the <materialx> element
    std::shared_ptr<const std::string> file;
    // Constructs that MaterialX files contain and that mxkit accepts although strict XML tools reject or
    // misread them (a raw '<' in an attribute value, an undeclared xi: prefix). Each is a Note with a stable
    // code, kept here so that a lint rule can point it out; reading does not fail because of them.
    Diagnostics leniencies;
    // The prefix the root binds to the XInclude namespace; "xi" when it binds none (accepted leniently).
    std::string xincludePrefix = "xi";

    const std::string& path() const;
    std::string_view version() const { return root.attribute("version"); }
};

}  // namespace mxkit
