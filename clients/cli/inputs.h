// Loading the scene and request documents that the commands share.
#pragma once

#include <string>

#include "api/documents.h"
#include "core/scene.h"

namespace mirsplan::cli {

// Raised after the errors have been reported on stderr; the command exits 2.
struct InputError {};

// Parses, validates and builds the scene document at `path`.
Scene load_scene(const std::string& path);
// Parses the JSON document at `path` (syntax only).
api::json load_document(const std::string& path, const std::string& what);

// Runs `parse` on the document; ValidationError is reported (naming `what`)
// and becomes InputError.
template <class Parse>
auto validated(const std::string& what, Parse parse) -> decltype(parse());

void report(const std::string& what, const api::ValidationError& e);

template <class Parse>
auto validated(const std::string& what, Parse parse) -> decltype(parse()) {
  try {
    return parse();
  } catch (const api::ValidationError& e) {
    report(what, e);
    throw InputError{};
  }
}

}  // namespace mirsplan::cli
