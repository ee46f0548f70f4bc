// The api's error model: every problem found in a document, each with a JSON
// pointer (RFC 6901) to the offending field and a plain message.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace mirsplan::api {

struct FieldError {
  std::string pointer;  // e.g. "/objects/2/parts/0/points"; "" for the whole document
  std::string message;  // e.g. "3 points, a part needs at least 4"
};

class ValidationError : public std::runtime_error {
 public:
  explicit ValidationError(std::vector<FieldError> errors);
  const std::vector<FieldError>& errors() const { return errors_; }

 private:
  std::vector<FieldError> errors_;
};

// "pointer: message" lines, one per error.
std::string format_errors(const std::vector<FieldError>& errors);

}  // namespace mirsplan::api
