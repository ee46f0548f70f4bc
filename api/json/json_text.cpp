// parse_json_text: JSON text -> document, every failure a ValidationError at "".
#include <cstring>
#include <string>

#include <mirsplan/api/documents.h>

#include "json/duplicate_keys.h"
#include "json/json_failure_pointer.h"

namespace mirsplan::api {

namespace {

// No wire document is nested more than a handful of levels; a body of
// 100,000 '[' is an attack, rejected before any parser or walker recurses.
constexpr int kMaxDepth = 64;

// The byte (1-based) where the nesting first exceeds kMaxDepth, or 0. Brackets
// inside strings do not count; other syntax is left to the parser.
std::size_t too_deep_at(const std::string& text) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxDepth) return i + 1;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return 0;
}

constexpr std::size_t kMaxMessageLength = 300;

// nlohmann's what() starts with "[json.exception.parse_error.101] " and ends
// with the last token read, which may be a megabyte of unterminated string or
// invalid UTF-8 (that would make the error response itself unserialisable).
// Keeps the rest, printable ASCII only, cut to a readable length.
std::string readable_parse_message(const char* what) {
  const char* text = what;
  if (*text == '[') {
    if (const char* end = std::strstr(text, "] ")) text = end + 2;
  }
  std::string message;
  for (; *text != '\0' && message.size() < kMaxMessageLength; ++text) {
    const auto c = static_cast<unsigned char>(*text);
    if (c >= 0x20 && c < 0x7f) {
      message += static_cast<char>(c);
    } else {
      static const char kHex[] = "0123456789abcdef";
      message += "\\x";
      message += kHex[c >> 4];
      message += kHex[c & 15];
    }
  }
  if (*text != '\0') message += "...";
  return message;
}

}  // namespace

json parse_json_text(const std::string& text) {
  if (const std::size_t byte = too_deep_at(text)) {
    throw ValidationError(
        {{"", "invalid JSON at byte " + std::to_string(byte) + ": nested deeper than " +
                  std::to_string(kMaxDepth) + " levels"}});
  }
  try {
    std::vector<FieldError> duplicates;
    json doc = parse_rejecting_duplicate_keys(text, &duplicates);
    if (!duplicates.empty()) throw ValidationError(std::move(duplicates));
    return doc;
  } catch (const json::parse_error& e) {
    throw ValidationError({{"", "invalid JSON at byte " + std::to_string(e.byte) + ": " +
                                    readable_parse_message(e.what())}});
  } catch (const json::out_of_range& e) {
    // A number beyond a double's range (1e400): not finite, so reported like
    // any other non-finite number, at the field it is in.
    const ParseFailure failure = locate_parse_failure(text);
    throw ValidationError(
        {{failure.pointer, "must be a finite number (" + failure.token + " overflows a double)"}});
  }
}

}  // namespace mirsplan::api
