#include "json/json_text_writer.h"

#include <cmath>

#include <nlohmann/json.hpp>

namespace mirsplan::api {

void JsonTextWriter::key(std::string_view name) {
  before_element();
  out_ += '"';
  out_ += name;
  out_ += '"';
  out_ += indent_ < 0 ? ":" : ": ";
  after_key_ = true;
}

void JsonTextWriter::quoted_key(std::string_view quoted) {
  before_element();
  out_ += quoted;
  out_ += indent_ < 0 ? ":" : ": ";
  after_key_ = true;
}

void JsonTextWriter::number(double value) {
  before_value();
  if (!std::isfinite(value)) {
    out_ += "null";
    return;
  }
  // nlohmann's own shortest round-trip formatting (the serializer's dump_float),
  // so that the text is the one dump() writes: 0.0, 1e-05, 12.5.
  char buffer[64];
  const char* end = nlohmann::detail::to_chars(buffer, buffer + sizeof buffer, value);
  out_.append(buffer, static_cast<std::size_t>(end - buffer));
}

void JsonTextWriter::integer(long long value) {
  before_value();
  out_ += std::to_string(value);
}

void JsonTextWriter::null() {
  before_value();
  out_ += "null";
}

void JsonTextWriter::boolean(bool value) {
  before_value();
  out_ += value ? "true" : "false";
}

void JsonTextWriter::string(std::string_view value) {
  before_value();
  out_ += nlohmann::json(value).dump();
}

void JsonTextWriter::open(char bracket) {
  before_value();
  out_ += bracket;
  has_elements_.push_back(false);
}

void JsonTextWriter::close(char bracket) {
  const bool any = has_elements_.back();
  has_elements_.pop_back();
  if (any) new_line();  // an empty container stays "{}" / "[]"
  out_ += bracket;
}

void JsonTextWriter::before_value() {
  if (after_key_) {
    after_key_ = false;
  } else if (!has_elements_.empty()) {
    before_element();
  }
}

void JsonTextWriter::before_element() {
  if (has_elements_.back()) out_ += ',';
  has_elements_.back() = true;
  new_line();
}

void JsonTextWriter::new_line() {
  if (indent_ < 0) return;
  out_ += '\n';
  out_.append(has_elements_.size() * static_cast<std::size_t>(indent_), ' ');
}

}  // namespace mirsplan::api
