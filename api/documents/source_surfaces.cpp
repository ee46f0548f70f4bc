// The import's source surfaces, kept with an imported scene (fidelity.h):
// their stored text and the JSON the browser draws.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include <mirsplan/api/fidelity.h>

#include "json/json_text_writer.h"

namespace mirsplan::api {
namespace {

constexpr const char* kHeader = "mirsplan-source-surfaces 1\n";
constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

std::string base64(const std::string& bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t n = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) n |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) n |= static_cast<unsigned char>(bytes[i + 2]);
    const std::size_t given = std::min<std::size_t>(3, bytes.size() - i);
    for (std::size_t k = 0; k < 4; ++k)
      out += k <= given ? kAlphabet[(n >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

std::string unbase64(const std::string& text, std::size_t from) {
  std::string out;
  std::uint32_t n = 0;
  int bits = 0;
  for (std::size_t i = from; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '=') break;
    const char* at = std::strchr(kAlphabet, c);
    if (!at || c == '\0') throw std::runtime_error("source surfaces: not base64");
    n = (n << 6) | static_cast<std::uint32_t>(at - kAlphabet);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((n >> bits) & 0xff);
    }
  }
  return out;
}

template <typename T>
void put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

// Reads what put wrote, refusing to run past the end.
class Reader {
 public:
  explicit Reader(const std::string& bytes) : bytes_(bytes) {}
  template <typename T>
  T get() {
    need(sizeof(T));
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  std::string text(std::size_t n) {
    need(n);
    at_ += n;
    return bytes_.substr(at_ - n, n);
  }
  void need(std::size_t n) const {
    if (n > bytes_.size() - at_) throw std::runtime_error("source surfaces: truncated");
  }
  bool done() const { return at_ == bytes_.size(); }

 private:
  const std::string& bytes_;
  std::size_t at_ = 0;
};

}  // namespace

std::string source_surfaces_text(const std::vector<SourceSurface>& sources) {
  std::string bytes;
  put<std::uint32_t>(bytes, static_cast<std::uint32_t>(sources.size()));
  for (const SourceSurface& s : sources) {
    put<std::uint32_t>(bytes, static_cast<std::uint32_t>(s.name.size()));
    bytes += s.name;
    put<std::uint32_t>(bytes, static_cast<std::uint32_t>(s.mesh.vertices.size()));
    put<std::uint32_t>(bytes, static_cast<std::uint32_t>(s.mesh.triangles.size()));
    for (const Vec3& v : s.mesh.vertices)
      for (int k = 0; k < 3; ++k) put<double>(bytes, v[k]);
    for (const auto& t : s.mesh.triangles)
      for (int k = 0; k < 3; ++k) put<std::int32_t>(bytes, t[k]);
  }
  return kHeader + base64(bytes);
}

std::vector<SourceSurface> parse_source_surfaces_text(const std::string& text) {
  const std::size_t header = std::strlen(kHeader);
  if (text.compare(0, header, kHeader) != 0)
    throw std::runtime_error("source surfaces: unknown header");
  const std::string bytes = unbase64(text, header);
  Reader in(bytes);
  std::vector<SourceSurface> sources(in.get<std::uint32_t>());
  for (SourceSurface& s : sources) {
    s.name = in.text(in.get<std::uint32_t>());
    const std::uint32_t vertices = in.get<std::uint32_t>(), triangles = in.get<std::uint32_t>();
    in.need(std::size_t(vertices) * 24 + std::size_t(triangles) * 12);
    s.mesh.vertices.resize(vertices);
    for (Vec3& v : s.mesh.vertices)
      for (int k = 0; k < 3; ++k) v[k] = in.get<double>();
    s.mesh.triangles.resize(triangles);
    for (auto& t : s.mesh.triangles)
      for (int k = 0; k < 3; ++k) {
        t[k] = in.get<std::int32_t>();
        if (t[k] < 0 || static_cast<std::uint32_t>(t[k]) >= vertices)
          throw std::runtime_error("source surfaces: a triangle's index is out of range");
      }
  }
  if (!in.done()) throw std::runtime_error("source surfaces: trailing bytes");
  return sources;
}

std::string source_surfaces_json_text(const std::vector<SourceSurface>& sources) {
  std::string out;
  JsonTextWriter w(out, -1);
  w.begin_object();
  w.key("objects");
  w.begin_array();
  for (const SourceSurface& s : sources) {
    w.begin_object();
    w.key("name");
    w.string(s.name);
    w.key("triangles");
    w.begin_array();
    for (const auto& t : s.mesh.triangles)
      for (int k = 0; k < 3; ++k) w.integer(t[k]);
    w.end_array();
    w.key("vertices");
    w.begin_array();
    for (const Vec3& v : s.mesh.vertices)
      for (int k = 0; k < 3; ++k) w.number(v[k]);
    w.end_array();
    w.end_object();
  }
  w.end_array();
  w.end_object();
  return out;
}

}  // namespace mirsplan::api
