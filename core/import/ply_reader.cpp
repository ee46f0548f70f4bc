#include "import/ply_reader.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <sstream>

#include <mirsplan/anatomy_files.h>

namespace mirsplan {
namespace {

enum class Encoding { ascii, little, big };

enum class Type { i8, u8, i16, u16, i32, u32, f32, f64 };

std::optional<Type> type_named(const std::string& name) {
  static const std::pair<const char*, Type> names[] = {
      {"char", Type::i8},   {"int8", Type::i8},     {"uchar", Type::u8},   {"uint8", Type::u8},
      {"short", Type::i16}, {"int16", Type::i16},   {"ushort", Type::u16}, {"uint16", Type::u16},
      {"int", Type::i32},   {"int32", Type::i32},   {"uint", Type::u32},   {"uint32", Type::u32},
      {"float", Type::f32}, {"float32", Type::f32}, {"double", Type::f64}, {"float64", Type::f64}};
  for (const auto& [n, t] : names)
    if (name == n) return t;
  return std::nullopt;
}

std::size_t size_of(Type t) {
  switch (t) {
    case Type::i8:
    case Type::u8:
      return 1;
    case Type::i16:
    case Type::u16:
      return 2;
    case Type::i32:
    case Type::u32:
    case Type::f32:
      return 4;
    case Type::f64:
      return 8;
  }
  return 0;
}

struct Property {
  std::string name;
  Type type;                       // of the value, or of a list's items
  std::optional<Type> list_count;  // set for a list property
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
};

[[noreturn]] void fail(const std::string& what) {
  throw AnatomyFileError("not a readable PLY file: " + what);
}

// The header's lines, up to and including end_header; `body` is set to the
// offset of the first byte after it.
std::vector<std::string> header_lines(const std::string& bytes, std::size_t* body) {
  std::vector<std::string> lines;
  std::size_t at = 0;
  while (at < bytes.size()) {
    std::size_t end = bytes.find('\n', at);
    if (end == std::string::npos) break;
    std::string line = bytes.substr(at, end - at);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    at = end + 1;
    lines.push_back(line);
    if (line == "end_header") {
      *body = at;
      return lines;
    }
    if (lines.size() > 10000) break;
  }
  fail("its header has no end_header line (truncated?)");
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::uint64_t count_of(const std::string& text) {
  if (text.empty() || text.size() > 12 || text.find_first_not_of("0123456789") != std::string::npos)
    fail("an element count '" + text + "' is not a whole number");
  return std::stoull(text);
}

// Reads the values of the body, in the encoding of the header.
class Reader {
 public:
  Reader(const std::string& bytes, std::size_t at, Encoding encoding)
      : bytes_(bytes), at_(at), encoding_(encoding) {}

  double value(Type type) { return encoding_ == Encoding::ascii ? ascii() : binary(type); }
  std::size_t remaining() const { return bytes_.size() - at_; }
  bool ascii_encoded() const { return encoding_ == Encoding::ascii; }

 private:
  double ascii() {
    while (at_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[at_]))) ++at_;
    std::size_t end = at_;
    while (end < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[end]))) ++end;
    if (end == at_) fail("the data ends before the header's elements do (truncated?)");
    const std::string token = bytes_.substr(at_, end - at_);
    at_ = end;
    char* stop = nullptr;
    const double v = std::strtod(token.c_str(), &stop);
    if (*stop != '\0') fail("'" + token.substr(0, 40) + "' is not a number");
    return v;
  }

  double binary(Type type) {
    const std::size_t n = size_of(type);
    if (remaining() < n) fail("the data ends before the header's elements do (truncated?)");
    unsigned char raw[8];
    std::memcpy(raw, bytes_.data() + at_, n);
    at_ += n;
    const bool swap = (encoding_ == Encoding::big) == is_little_endian();
    if (swap)
      for (std::size_t i = 0; i < n / 2; ++i) std::swap(raw[i], raw[n - 1 - i]);
    switch (type) {
      case Type::i8:
        return static_cast<std::int8_t>(raw[0]);
      case Type::u8:
        return raw[0];
      case Type::i16:
        return as<std::int16_t>(raw);
      case Type::u16:
        return as<std::uint16_t>(raw);
      case Type::i32:
        return as<std::int32_t>(raw);
      case Type::u32:
        return as<std::uint32_t>(raw);
      case Type::f32:
        return as<float>(raw);
      case Type::f64:
        return as<double>(raw);
    }
    return 0;
  }

  template <class T>
  static double as(const unsigned char* raw) {
    T v;
    std::memcpy(&v, raw, sizeof v);
    return static_cast<double>(v);
  }
  static bool is_little_endian() {
    const std::uint16_t one = 1;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    return first == 1;
  }

  const std::string& bytes_;
  std::size_t at_;
  Encoding encoding_;
};

// The least bytes one item of `element` takes: what its count is checked
// against before anything is read or allocated.
std::uint64_t least_bytes(const Element& element, bool ascii) {
  std::uint64_t n = 0;
  for (const Property& p : element.properties)
    n += ascii ? 2 : size_of(p.list_count ? *p.list_count : p.type);
  return n;
}

int face_index(double v, std::uint64_t vertex_count) {
  if (!(v >= 0) || v != std::floor(v) || v >= static_cast<double>(vertex_count)) {
    std::ostringstream what;
    what << "a face refers to vertex " << v << " of " << vertex_count;
    throw AnatomyFileError(what.str());
  }
  return static_cast<int>(v);
}

Encoding encoding_named(const std::string& name) {
  if (name == "ascii") return Encoding::ascii;
  if (name == "binary_little_endian") return Encoding::little;
  if (name == "binary_big_endian") return Encoding::big;
  fail("unknown encoding '" + name + "'");
}

// A property line's words: 'property <type> <name>' or 'property list <count
// type> <item type> <name>'.
Property property_of(const std::vector<std::string>& w, const std::string& line) {
  if (w.size() == 5 && w[1] == "list") {
    const auto count = type_named(w[2]), item = type_named(w[3]);
    if (!count || !item) fail("unknown type in '" + line + "'");
    if (*count == Type::f32 || *count == Type::f64) fail("a list count must be an integer type");
    return {w[4], *item, count};
  }
  if (w.size() == 3) {
    const auto type = type_named(w[1]);
    if (!type) fail("unknown type '" + w[1] + "'");
    return {w[2], *type, std::nullopt};
  }
  fail(
      "a property line is not 'property <type> <name>' or 'property list <type> <type> "
      "<name>'");
}

struct Header {
  Encoding encoding;
  std::vector<Element> elements;  // in the body's order
};

Header parse_header(const std::vector<std::string>& lines) {
  if (lines.empty() || lines[0] != "ply") fail("it does not begin with 'ply'");
  std::optional<Encoding> encoding;
  std::vector<Element> elements;
  for (std::size_t i = 1; i + 1 < lines.size(); ++i) {
    const std::vector<std::string> w = words(lines[i]);
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "format") {
      if (w.size() != 3 || w[2] != "1.0") fail("its format line is not 'format <encoding> 1.0'");
      encoding = encoding_named(w[1]);
    } else if (w[0] == "element") {
      if (w.size() != 3) fail("an element line is not 'element <name> <count>'");
      elements.push_back({w[1], count_of(w[2]), {}});
    } else if (w[0] == "property") {
      if (elements.empty()) fail("a property comes before any element");
      elements.back().properties.push_back(property_of(w, lines[i]));
    } else {
      fail("unknown header line '" + lines[i].substr(0, 60) + "'");
    }
  }
  if (!encoding) fail("its header has no format line");
  return {*encoding, std::move(elements)};
}

// What the mesh takes from the body: the vertices' positions, and the
// faces' vertex indices (turned into triangles once every vertex is read).
struct Body {
  PlyMesh mesh;
  std::uint64_t vertex_count = 0;
  std::vector<std::vector<double>> faces;
};

// Reads every item of `element`, keeping the vertices' x, y, z and the
// faces' vertex_indices (or vertex_index) and skipping the other properties.
void read_element(Reader& in, const Element& element, Body& body) {
  const std::uint64_t least = least_bytes(element, in.ascii_encoded());
  if (least > 0 && element.count > in.remaining() / least)
    fail("the header declares " + std::to_string(element.count) + " " + element.name +
         " items, more than the file's " + std::to_string(in.remaining()) + " bytes hold");
  const bool is_vertex = element.name == "vertex", is_face = element.name == "face";
  int xyz[3] = {-1, -1, -1};
  int indices = -1;
  for (std::size_t k = 0; k < element.properties.size(); ++k) {
    const Property& p = element.properties[k];
    for (int c = 0; c < 3; ++c)
      if (is_vertex && !p.list_count && p.name == std::string(1, char('x' + c))) xyz[c] = int(k);
    if (is_face && p.list_count && (p.name == "vertex_indices" || p.name == "vertex_index"))
      indices = int(k);
  }
  if (is_vertex) {
    if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0) fail("its vertex element lacks x, y or z");
    body.vertex_count = element.count;
    body.mesh.vertices.reserve(element.count);
  }
  for (std::uint64_t item = 0; item < element.count; ++item) {
    std::array<float, 3> position{};
    for (std::size_t k = 0; k < element.properties.size(); ++k) {
      const Property& p = element.properties[k];
      if (!p.list_count) {
        const double v = in.value(p.type);
        for (int c = 0; c < 3; ++c)
          if (int(k) == xyz[c]) position[c] = static_cast<float>(v);
        continue;
      }
      const double n = in.value(*p.list_count);
      if (!(n >= 0) || n != std::floor(n) || n > double(in.remaining()))
        fail("a list's length " + std::to_string(n) + " is not a count the file holds");
      std::vector<double> items(static_cast<std::size_t>(n));
      for (double& v : items) v = in.value(p.type);
      if (int(k) == indices) body.faces.push_back(std::move(items));
    }
    if (is_vertex) {
      for (const float c : position)
        if (!std::isfinite(c))
          throw AnatomyFileError("a vertex has a non-finite coordinate (NaN or infinite)");
      body.mesh.vertices.push_back(position);
    }
  }
}

// Each face as a fan of triangles from its first vertex.
void triangulate(const std::vector<std::vector<double>>& faces, std::uint64_t vertex_count,
                 PlyMesh& mesh) {
  for (const std::vector<double>& face : faces) {
    if (face.size() < 3) continue;  // points and lines bound no volume
    const int first = face_index(face[0], vertex_count);
    for (std::size_t k = 1; k + 1 < face.size(); ++k)
      mesh.triangles.push_back(
          {first, face_index(face[k], vertex_count), face_index(face[k + 1], vertex_count)});
  }
}

}  // namespace

PlyMesh read_ply(const std::string& bytes) {
  std::size_t start = 0;
  const Header header = parse_header(header_lines(bytes, &start));
  Reader in(bytes, start, header.encoding);
  Body body;
  for (const Element& element : header.elements) read_element(in, element, body);
  triangulate(body.faces, body.vertex_count, body.mesh);
  return std::move(body.mesh);
}

}  // namespace mirsplan
