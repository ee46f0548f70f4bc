// Where in a document JSON parsing stopped, as a JSON pointer: nlohmann
// rejects a number that overflows a double (1e400) during the parse, before
// any validator could name the field.
#pragma once

#include <string>

namespace mirsplan::api {

struct ParseFailure {
  std::string pointer;  // the value being read when the parse stopped; "" for the top level
  std::string token;    // the text of the offending token, cut to a readable length
};

// Parses `text` again without building a document and reports where it
// failed. Only meaningful for text that does fail to parse.
ParseFailure locate_parse_failure(const std::string& text);

}  // namespace mirsplan::api
