#pragma once
// What an element inherits: the colorspace, namespace, fileprefix and geomprefix in force at it.
//
// As MaterialX's Element::getActiveColorSpace(), getActiveFilePrefix(), getActiveGeomPrefix() and
// getQualifiedName() answer it: the element's own attribute, else the nearest ancestor's. What an included
// document's root declares reaches the elements it brings in because the loader hands it to them, as
// Document::importLibrary does (resolve/loader.h, kIncludedRootAttributes); so these functions see one
// document, wherever its elements were read from. Elements have no parent pointers: callers pass the
// chain from the root down (ElementPath, root first).

#include <string>
#include <string_view>

#include "mxkit/resolve/filename.h"

namespace mxkit {

// The nearest value of `attribute` on the last element of `path` or its ancestors; empty when none has it.
std::string_view inheritedAttribute(const ElementPath& path, std::string_view attribute);

std::string_view activeColorSpace(const ElementPath& path);
std::string_view activeFilePrefix(const ElementPath& path);
std::string_view activeGeomPrefix(const ElementPath& path);
std::string_view activeNamespace(const ElementPath& path);

// The colour space a document's colours are worked in: its root's colorspace, else lin_rec709. The
// specification's default is "none", but every MaterialX application that renders or bakes (its viewer,
// graph editor, TextureBaker, the render tests, the JavaScript bindings) sets lin_rec709 as the target, so
// an srgb_texture image in a document without a colorspace is decoded to linear there, and here.
std::string_view workingColorSpace(const Element& root);

// A name as the last element of `path` means it: prefixed with the namespace in force ("ns:name"), unless
// there is none or the name already carries that prefix.
std::string qualifiedName(const ElementPath& path, std::string_view name);

}  // namespace mxkit
