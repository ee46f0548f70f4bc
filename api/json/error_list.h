// Collects the errors found while validating one document, so that a caller
// sees every problem at once rather than fixing them one round trip at a time.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <mirsplan/api/errors.h>

namespace mirsplan::api {

class ErrorList {
 public:
  // A document of 30,000 points can have 30,000 errors; past this many only
  // the count is kept, so the report stays readable.
  static constexpr std::size_t kMaxListed = 100;

  void add(std::string pointer, std::string message);
  bool empty() const { return count_ == 0; }
  std::size_t count() const { return count_; }
  // The listed errors, plus one at "" saying how many were left out.
  std::vector<FieldError> errors() const;
  // Throws ValidationError when any error was recorded.
  void throw_if_any() const;

 private:
  std::vector<FieldError> listed_;
  std::size_t count_ = 0;
};

}  // namespace mirsplan::api
