#include "import/space_note.h"

#include <algorithm>
#include <cctype>

#include "import/stl_layout.h"

namespace mirsplan {
namespace {

std::string upper(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return text;
}

bool starts_with(const std::string& text, const char* prefix) { return text.rfind(prefix, 0) == 0; }

enum class Line { note, skip, stop };

// Looks for the note in the header lines at the start of `bytes`; `classify`
// says of each (left-trimmed, non-empty) line whether it may carry the note,
// is another header line, or ends the header.
template <class Classify>
std::optional<std::string> note_in_lines(const std::string& bytes, Classify classify) {
  // Headers are short: a note far into the file is not a header note.
  const std::size_t limit = std::min<std::size_t>(bytes.size(), 1 << 16);
  for (std::size_t start = 0; start < limit;) {
    std::size_t end = std::min(bytes.find('\n', start), bytes.size());
    const std::size_t first = bytes.find_first_not_of(" \t\r", start);
    const std::string line = first < end ? bytes.substr(first, end - first) : std::string();
    start = end + 1;
    if (line.empty()) continue;
    const Line kind = classify(line);
    if (kind == Line::stop) break;
    if (kind == Line::note) {
      if (auto note = space_note_in(line)) return note;
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> space_note_in(const std::string& text) {
  const std::string u = upper(text);
  for (std::size_t at = u.find("SPACE="); at != std::string::npos; at = u.find("SPACE=", at + 1)) {
    const std::string value = u.substr(at + 6, 3);
    if (value == "RAS" || value == "LPS") return value;
  }
  return std::nullopt;
}

std::optional<std::string> mesh_space_note(const std::string& bytes, MeshFormat format) {
  switch (format) {
    case MeshFormat::stl:
      if (stl_is_binary(bytes)) return space_note_in(bytes.substr(0, kStlHeaderBytes));
      // ASCII: the first line, "solid <name>", is the header.
      return note_in_lines(bytes, [seen = false](const std::string& line) mutable {
        if (seen) return Line::stop;
        seen = true;
        return starts_with(upper(line), "SOLID") ? Line::note : Line::stop;
      });
    case MeshFormat::obj:
      return note_in_lines(
          bytes, [](const std::string& line) { return line[0] == '#' ? Line::note : Line::stop; });
    case MeshFormat::ply:
      return note_in_lines(bytes, [](const std::string& line) {
        if (starts_with(line, "end_header")) return Line::stop;
        return starts_with(line, "comment") || starts_with(line, "obj_info") ? Line::note
                                                                             : Line::skip;
      });
  }
  return std::nullopt;
}

}  // namespace mirsplan
