#include "json/json_pointer.h"

namespace mirsplan::api {

std::string child_pointer(const std::string& parent, const std::string& key) {
  std::string pointer = parent;
  pointer.reserve(parent.size() + key.size() + 1);
  pointer += '/';
  for (char c : key) {
    if (c == '~') {
      pointer += "~0";
    } else if (c == '/') {
      pointer += "~1";
    } else {
      pointer += c;
    }
  }
  return pointer;
}

std::string child_pointer(const std::string& parent, std::size_t index) {
  return parent + '/' + std::to_string(index);
}

}  // namespace mirsplan::api
