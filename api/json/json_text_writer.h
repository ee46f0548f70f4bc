// JSON text written straight into a string, byte for byte what
// nlohmann::json::dump(indent) gives for the same document, without building
// the tree first: for answers of tens of thousands of trace samples, where
// the tree's allocations cost more than the penetration depths did.
// The caller writes object keys in sorted order (nlohmann's objects are
// sorted maps); the writer does the punctuation and the indentation.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace mirsplan::api {

class JsonTextWriter {
 public:
  // indent < 0: compact, as dump(); else dump(indent): newlines, `indent` spaces a level.
  JsonTextWriter(std::string& out, int indent) : out_(out), indent_(indent) {}

  void begin_object() { open('{'); }
  void end_object() { close('}'); }
  void begin_array() { open('['); }
  void end_array() { close(']'); }
  // A key that needs no escaping ("cost"); it is quoted here.
  void key(std::string_view name);
  // A key already quoted and escaped, as json(name).dump() writes it.
  void quoted_key(std::string_view quoted);
  void number(double value);      // non-finite: null, as nlohmann writes it
  void integer(long long value);  // 3, not 3.0
  void boolean(bool value);
  void null();
  void string(std::string_view value);  // quoted and escaped as dump() does

 private:
  void open(char bracket);
  void close(char bracket);
  void before_value();    // the comma and the line break before an array element
  void before_element();  // ... before any element of the innermost container
  void new_line();

  std::string& out_;
  int indent_;
  std::vector<bool> has_elements_;  // one per open container
  bool after_key_ = false;
};

}  // namespace mirsplan::api
