#pragma once
// Which file a filename names: a filename input's value resolved and located once, for every tool.
//
// The value as the specification reads it: the fileprefix in force prepended (inheritance.h, so an included
// document's root fileprefix counts), [interfacetoken]s substituted from the <token>s in scope and the
// instance's interface. Then located as MaterialX does: an absolute path as it is, else beside the document
// that holds the value, else through the search path (resolve/search_path.h) — never in the working
// directory. A name with <UDIM> or <UVTILE> names the tiles that exist on disk (resolve/filename.h,
// existingTiles), all found in the first of those folders that holds any. The colour space in force for
// the value is part of the answer, since it says how the file's texels are to be read.
//
// Lint (reference/missing-file), eval (image inputs), flatten (rebasing), bake (UDIM tiles) and packaging
// all take their answer from here, so they agree on what a document's filename means.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mxkit/resolve/filename.h"
#include "mxkit/resolve/search_path.h"

namespace mxkit {

struct FileReference {
    enum class Kind {
        Empty,   // no value: nothing is asked for
        Uri,     // names something other than a local file
        Open,    // still holds tokens only the host or the renderer supplies: [token]s with no value,
                 // {frame}-style host tokens, geometry tokens other than <UDIM> and <UVTILE>
        File,    // one file
        Tiles,   // a UDIM/UVTILE set
    };
    Kind kind = Kind::Empty;
    std::string value;                    // as written
    std::string resolved;                 // fileprefix folded in, known [tokens] substituted
    std::vector<std::string> unresolved;  // [interfacetoken]s left without a value
    std::string colorspace;               // the colour space in force at the value (may be empty)
    std::string documentFile;             // the file the value is relative to
    // File: the file, absolute and lexically normal. Tiles: the pattern in the folder that holds its tiles.
    // Empty when nothing was found (and for the other kinds).
    std::filesystem::path located;
    std::vector<FileTile> tiles;          // Tiles: those that exist, in UDIM order
    // Where the value would be beside its document, absolute: what a message names when it is not found.
    std::filesystem::path expected;

    bool found() const { return !located.empty(); }
    // Whether the tools look for the file at all (a local file or a tile set).
    bool local() const { return kind == Kind::File || kind == Kind::Tiles; }
};

// The reference held by the last element of `path` (an <input> or <token> of type filename; a value of
// any other type takes no fileprefix nor tokens, but is located all the same). `interfaceTokens` are the [token] values an
// instance supplies to the nodegraph the element is in. `documentFile` stands in for the holder's own file
// when the holder was read from none (a document built in memory).
FileReference resolveFileReference(const ElementPath& path, const SearchPath& searchPath,
                                   const std::map<std::string, std::string>& interfaceTokens = {},
                                   const std::string& documentFile = {});

// The value short of locating it: fileprefix prepended, [interfacetoken]s substituted. `unresolved` lists
// only [interfacetoken]s, since geometry and host tokens are expected to remain at this stage. Only an input
// whose type is exactly "filename" is resolved; any other gives its value unchanged.
SubstitutionResult resolveFilenameValue(const ElementPath& path,
                                        const std::map<std::string, std::string>& interfaceTokens = {});

// Locates a resolved name as resolveFileReference does (absolute; beside `documentFile`; the search path),
// for a name that is not held by an element (an implementation's file=).
FileReference locateReference(std::string name, const std::string& documentFile, const SearchPath& searchPath);

// The file an <implementation>'s file= names, located as above. No fileprefix is folded in: fileprefix
// applies to filename-typed values, and file= is a plain attribute (MaterialX's Implementation::getFile
// reads it as written). `documentFile` stands in for the element's own file when it was read from none.
FileReference resolveImplementationFile(const Element& implementation, const SearchPath& searchPath,
                                        const std::string& documentFile = {});

}  // namespace mxkit
