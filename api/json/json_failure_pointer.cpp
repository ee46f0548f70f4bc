#include "json/json_failure_pointer.h"

#include <vector>

#include <nlohmann/json.hpp>

#include "json/json_pointer.h"

namespace mirsplan::api {

namespace {

using json = nlohmann::json;

constexpr std::size_t kMaxTokenLength = 40;

// A SAX handler that only follows the path: per open container, the number of
// elements started (arrays) or the current key (objects).
class PathTracker : public nlohmann::json_sax<json> {
 public:
  ParseFailure failure;

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(false); }
  bool key(string_t& key) override {
    frames_.back().key = key;
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(true); }
  bool end_array() override { return close(); }

  bool parse_error(std::size_t, const std::string& last_token,
                   const nlohmann::detail::exception&) override {
    // Inner containers hold their element count-1; the innermost one is
    // about to start element `count`, the value that failed.
    std::string pointer;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      if (!f.array) {
        pointer = child_pointer(pointer, f.key);
      } else {
        pointer = child_pointer(pointer, i + 1 < frames_.size() ? f.count - 1 : f.count);
      }
    }
    failure.pointer = pointer;
    failure.token = last_token.size() > kMaxTokenLength
                        ? last_token.substr(0, kMaxTokenLength) + "..."
                        : last_token;
    return false;
  }

 private:
  struct Frame {
    bool array = false;
    std::size_t count = 0;
    std::string key;
  };

  bool value() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().count;
    return true;
  }
  bool open(bool array) {
    value();
    frames_.push_back(Frame{array, 0, {}});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return true;
  }

  std::vector<Frame> frames_;
};

}  // namespace

ParseFailure locate_parse_failure(const std::string& text) {
  PathTracker tracker;
  json::sax_parse(text, &tracker);
  return tracker.failure;
}

}  // namespace mirsplan::api
