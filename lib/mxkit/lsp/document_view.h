#pragma once
// A document read for the questions an editor asks of a position in it (hover, go to definition): what
// the text there names — a node's category, a nodedef=, nodegraph= or interfacename= value, an XInclude's
// href — and what that name means, answered by the functions lint answers it with (lint/context.h's
// Definitions over semantics/resolution.h, semantics/connections.h, resolve/loader.h).

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mxkit/lint/context.h"
#include "mxkit/lsp/locations.h"
#include "mxkit/resolve/filename.h"

namespace mxkit::lsp {

struct Target {
    enum class Kind { None, NodeCategory, NodeDef, NodeGraph, InterfaceName, Include };
    Kind kind = Kind::None;
    ElementPath path;   // the root to the element that holds the name (the node, the input, the include)
    std::string value;  // the category, the name or the href, as written
    Span span;          // of the name in the text
};

class DocumentView {
public:
    // `libraries` and `searchPath` are those the lint checks the file against (Linter::settingFor); both
    // outlive the view.
    DocumentView(std::string_view text, const std::string& path, const LibrarySet& libraries, const SearchPath& searchPath);
    DocumentView(const DocumentView&) = delete;
    DocumentView& operator=(const DocumentView&) = delete;

    // What the byte at `offset` (or just before it: a cursor at a name's end) is part of.
    Target targetAt(const TextLines& lines, std::size_t offset) const;

    // The nodedefs a node category or nodedef= means: the one the node resolves to (or that nodedef=
    // names); for a node that resolves to none, every nodedef of its category, so that the editor can
    // show the candidates.
    std::vector<const NodeDef*> nodeDefsOf(const Target& target) const;
    const Element* nodeGraphOf(const Target& target) const;
    // The interface input an interfacename= names: the enclosing graph's own input of that name, else the
    // input of the nodedef the graph implements.
    const Element* interfaceInputOf(const Target& target) const;
    std::optional<std::filesystem::path> includedFileOf(const Target& target) const;
    // The inputs and outputs of a nodedef, inherited ones included.
    std::vector<PortDef> inputsOf(const NodeDef& nodedef) const;
    std::vector<PortDef> outputsOf(const NodeDef& nodedef) const;

private:
    std::string path_;
    const SearchPath* searchPath_;
    std::optional<Document> raw_;       // the text alone: where the cursor is
    std::optional<Document> expanded_;  // with its XIncludes expanded: what names mean
    std::unique_ptr<lint::Definitions> definitions_;
};

}  // namespace mxkit::lsp
