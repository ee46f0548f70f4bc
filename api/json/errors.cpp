#include <mirsplan/api/errors.h>

namespace mirsplan::api {

namespace {

// what() carries the whole list, so a caller that only logs the exception
// still shows every problem.
std::string summary(const std::vector<FieldError>& errors) {
  return errors.empty() ? std::string("invalid document") : format_errors(errors);
}

}  // namespace

ValidationError::ValidationError(std::vector<FieldError> errors)
    : std::runtime_error(summary(errors)), errors_(std::move(errors)) {}

std::string format_errors(const std::vector<FieldError>& errors) {
  std::string text;
  for (const FieldError& error : errors) {
    if (!text.empty()) text += '\n';
    text += error.pointer.empty() ? "(document)" : error.pointer;
    text += ": ";
    text += error.message;
  }
  return text;
}

}  // namespace mirsplan::api
