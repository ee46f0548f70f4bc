#include "json/error_list.h"

namespace mirsplan::api {

void ErrorList::add(std::string pointer, std::string message) {
  ++count_;
  if (listed_.size() < kMaxListed) listed_.push_back({std::move(pointer), std::move(message)});
}

std::vector<FieldError> ErrorList::errors() const {
  std::vector<FieldError> all = listed_;
  if (count_ > listed_.size()) {
    all.push_back({"", std::to_string(count_ - listed_.size()) +
                           " more errors omitted (only the first " + std::to_string(kMaxListed) +
                           " are listed)"});
  }
  return all;
}

void ErrorList::throw_if_any() const {
  if (!empty()) throw ValidationError(errors());
}

}  // namespace mirsplan::api
