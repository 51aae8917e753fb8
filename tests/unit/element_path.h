#pragma once
// The chain of elements from a document's root to a named descendant, as the semantics functions take it.

#include <doctest/doctest.h>

#include <initializer_list>

#include "mxkit/model/document.h"
#include "mxkit/resolve/filename.h"

namespace mxkit_test {

// The path from the root through the children named by `names`, in order.
inline mxkit::ElementPath pathTo(const mxkit::Document& doc, std::initializer_list<const char*> names) {
    mxkit::ElementPath path{&doc.root};
    for (const char* n : names) {
        const mxkit::Element* next = path.back()->findChild(n);
        REQUIRE_MESSAGE(next, "no child named " << n);
        path.push_back(next);
    }
    return path;
}

}  // namespace mxkit_test
