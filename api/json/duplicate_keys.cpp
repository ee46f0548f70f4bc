#include "json/duplicate_keys.h"

#include <set>

#include "json/json_pointer.h"

namespace mirsplan::api {
namespace {

struct Frame {
  bool object;
  std::set<std::string> keys;  // objects: keys seen so far
  std::string key;             // objects: the key of the value being read
  std::size_t index = 0;       // arrays: index of the element being read
  bool started = false;        // arrays: any element yet
};

std::string pointer_of(const std::vector<Frame>& stack) {
  std::string pointer;
  for (const Frame& f : stack)
    pointer = f.object ? child_pointer(pointer, f.key) : child_pointer(pointer, f.index);
  return pointer;
}

}  // namespace

nlohmann::json parse_rejecting_duplicate_keys(const std::string& text,
                                              std::vector<FieldError>* errors) {
  using event = nlohmann::json::parse_event_t;
  std::vector<Frame> stack;
  auto enter_element = [&] {
    if (stack.empty() || stack.back().object) return;
    Frame& array = stack.back();
    array.index = array.started ? array.index + 1 : 0;
    array.started = true;
  };
  auto callback = [&](int, event e, nlohmann::json& parsed) {
    switch (e) {
      case event::object_start:
        enter_element();
        stack.push_back({true, {}, {}, 0, false});
        break;
      case event::array_start:
        enter_element();
        stack.push_back({false, {}, {}, 0, false});
        break;
      case event::object_end:
      case event::array_end:
        stack.pop_back();
        break;
      case event::key: {
        Frame& object = stack.back();
        object.key = parsed.get<std::string>();
        if (!object.keys.insert(object.key).second)
          errors->push_back(
              {pointer_of(stack), "duplicate key: \"" + object.key + "\" is given twice"});
        break;
      }
      case event::value:
        enter_element();
        break;
    }
    return true;
  };
  return nlohmann::json::parse(text, callback);
}

}  // namespace mirsplan::api
