#include "import/obj_reader.h"

#include <charconv>
#include <cstdint>
#include <string_view>
#include <vector>

#include <mirsplan/anatomy_files.h>

namespace mirsplan {
namespace {

[[noreturn]] void fail(std::size_t line, const std::string& what) {
  throw AnatomyFileError("not a readable OBJ file: line " + std::to_string(line) + ": " + what);
}

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// The whitespace-separated words of one statement.
std::vector<std::string_view> words_of(std::string_view statement) {
  std::vector<std::string_view> words;
  std::size_t at = 0;
  while (at < statement.size()) {
    while (at < statement.size() && blank(statement[at])) ++at;
    const std::size_t from = at;
    while (at < statement.size() && !blank(statement[at])) ++at;
    if (at > from) words.push_back(statement.substr(from, at - from));
  }
  return words;
}

struct Face {
  std::size_t line;
  std::vector<std::int64_t> corners;  // 1-based vertex numbers, as resolved
};

}  // namespace

TriangleSoup read_obj(const std::string& bytes) {
  std::vector<Corner> vertices;
  std::vector<Face> faces;
  const auto take = [&](const std::string& statement, std::size_t line) {
    const std::vector<std::string_view> words = words_of(statement);
    if (words.empty()) return;
    if (words[0] == "v") {
      if (words.size() < 4) fail(line, "a vertex needs three coordinates");
      Corner& v = vertices.emplace_back();
      for (int k = 0; k < 3; ++k) {
        if (!parse_float(words[1 + k], &v[k]))
          fail(line, "'" + std::string(words[1 + k].substr(0, 40)) + "' is not a coordinate");
      }
    } else if (words[0] == "f") {
      if (words.size() < 4) fail(line, "a face needs at least three corners");
      Face& face = faces.emplace_back();
      face.line = line;
      for (std::size_t k = 1; k < words.size(); ++k) {
        const std::string_view index = words[k].substr(0, words[k].find('/'));
        std::int64_t i = 0;
        const auto [stop, error] = std::from_chars(index.data(), index.data() + index.size(), i);
        if (index.empty() || error != std::errc() || stop != index.data() + index.size())
          fail(line, "'" + std::string(words[k].substr(0, 40)) + "' is not a vertex number");
        if (i == 0) fail(line, "vertex number 0 (OBJ counts vertices from 1)");
        // A negative number counts back from the last vertex read so far.
        if (i < 0) i += static_cast<std::int64_t>(vertices.size()) + 1;
        face.corners.push_back(i);
      }
    }
  };
  std::string statement;  // one statement, perhaps continued over several lines
  std::size_t line = 0, first_line = 1;
  for (std::size_t at = 0; at < bytes.size();) {
    std::size_t end = bytes.find('\n', at);
    if (end == std::string::npos) end = bytes.size();
    std::string_view text(bytes.data() + at, end - at);
    at = end + 1;
    ++line;
    const std::size_t hash = text.find('#');
    if (hash != std::string_view::npos) text = text.substr(0, hash);
    while (!text.empty() && blank(text.back())) text.remove_suffix(1);
    const bool continued = !text.empty() && text.back() == '\\';
    if (continued) text.remove_suffix(1);
    statement.append(text);
    if (continued) {
      statement.push_back(' ');
      continue;
    }
    take(statement, first_line);
    statement.clear();
    first_line = line + 1;
  }
  take(statement, first_line);
  TriangleSoup soup;
  const auto count = static_cast<std::int64_t>(vertices.size());
  for (const Face& face : faces) {
    for (const std::int64_t i : face.corners) {
      if (i < 1 || i > count)
        fail(face.line,
             "a face refers to vertex " + std::to_string(i) + " of " + std::to_string(count));
    }
    for (std::size_t k = 2; k < face.corners.size(); ++k) {
      soup.push_back({vertices[face.corners[0] - 1], vertices[face.corners[k - 1] - 1],
                      vertices[face.corners[k] - 1]});
    }
  }
  return soup;
}

}  // namespace mirsplan
