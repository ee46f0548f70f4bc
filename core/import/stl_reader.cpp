#include "import/stl_reader.h"

#include <cctype>
#include <cstdint>
#include <cstring>
#include <string_view>

#include <mirsplan/anatomy_files.h>

#include "import/stl_layout.h"

namespace mirsplan {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw AnatomyFileError("not a readable STL file: " + what);
}

float little_endian_float(const char* p) {
  const auto* b = reinterpret_cast<const unsigned char*>(p);
  const std::uint32_t bits = std::uint32_t{b[0]} | std::uint32_t{b[1]} << 8 |
                             std::uint32_t{b[2]} << 16 | std::uint32_t{b[3]} << 24;
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

// The binary layout is checked by the caller (stl_is_binary): the size is
// exactly the header, the count and 50 bytes for each triangle.
TriangleSoup read_binary(const std::string& bytes) {
  const std::uint64_t count = stl_announced_triangles(bytes);
  TriangleSoup soup(count);
  const char* p = bytes.data() + kStlHeaderBytes + 4;
  for (auto& triangle : soup) {
    p += 12;  // the facet normal
    for (Corner& corner : triangle)
      for (float& x : corner) {
        x = little_endian_float(p);
        p += 4;
      }
    p += 2;  // the attribute byte count
  }
  return soup;
}

// The words of an ASCII STL, with the line each is on.
class Words {
 public:
  explicit Words(const std::string& text) : text_(text) {}

  // The next word, empty at the end (whose line is then the last word's).
  std::string_view next() {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_]))) {
      if (text_[at_] == '\n') ++line_;
      ++at_;
    }
    const std::size_t from = at_;
    while (at_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[at_]))) ++at_;
    if (at_ > from) word_line_ = line_;
    return std::string_view(text_).substr(from, at_ - from);
  }
  void skip_line() {
    while (at_ < text_.size() && text_[at_] != '\n') ++at_;
  }
  std::size_t line() const { return word_line_; }

 private:
  const std::string& text_;
  std::size_t at_ = 0;
  std::size_t line_ = 1, word_line_ = 1;
};

bool same_word(std::string_view word, const char* keyword) {
  const std::size_t n = std::strlen(keyword);
  if (word.size() != n) return false;
  for (std::size_t i = 0; i < n; ++i)
    if (std::tolower(static_cast<unsigned char>(word[i])) != keyword[i]) return false;
  return true;
}

std::string shown(std::string_view word) {
  if (word.empty()) return "the end of the file";
  return "'" + std::string(word.substr(0, 40)) + (word.size() > 40 ? "...'" : "'");
}

TriangleSoup read_ascii(const std::string& text) {
  Words words(text);
  const auto expect = [&](const char* keyword) {
    const std::string_view word = words.next();
    if (!same_word(word, keyword)) {
      fail("line " + std::to_string(words.line()) + ": expected '" + keyword + "', found " +
           shown(word));
    }
  };
  const auto number = [&]() {
    const std::string_view word = words.next();
    float x;
    if (!parse_float(word, &x))
      fail("line " + std::to_string(words.line()) + ": expected a number, found " + shown(word));
    return x;
  };
  TriangleSoup soup;
  for (std::string_view word = words.next(); !word.empty(); word = words.next()) {
    if (!same_word(word, "solid"))
      fail("line " + std::to_string(words.line()) + ": expected 'solid', found " + shown(word));
    words.skip_line();  // the solid's name
    for (word = words.next(); !same_word(word, "endsolid"); word = words.next()) {
      if (!same_word(word, "facet")) {
        fail("line " + std::to_string(words.line()) + ": expected 'facet' or 'endsolid', found " +
             shown(word));
      }
      expect("normal");
      for (int i = 0; i < 3; ++i) number();
      expect("outer");
      expect("loop");
      auto& triangle = soup.emplace_back();
      for (Corner& corner : triangle) {
        expect("vertex");
        for (float& x : corner) x = number();
      }
      expect("endloop");
      expect("endfacet");
    }
    words.skip_line();  // endsolid's name
  }
  return soup;
}

}  // namespace

TriangleSoup read_stl(const std::string& bytes) {
  return stl_is_binary(bytes) ? read_binary(bytes) : read_ascii(bytes);
}

}  // namespace mirsplan
