// read_valid_scene_text: a scene document's text straight to a SceneSpec.
// A JSON tree of a million points costs a second to build and as much
// memory as ten copies of the text; this reads the points as it meets them.
// It accepts only what parse_scene(parse_json_text(text)) accepts, and gives
// up on anything else (an error, an escape in a string, a byte order mark):
// the tree-based path then reports every error with its pointer, as before.
#include <charconv>
#include <set>
#include <string_view>

#include <mirsplan/api/documents.h>

#include "documents/scene_coordinate_system.h"
#include "json/json_reader.h"

namespace mirsplan::api {
namespace {

constexpr std::size_t kMinPartPoints = 4;  // as parse_scene

class SceneTextReader {
 public:
  explicit SceneTextReader(std::string_view text)
      : p_(text.data()), end_(text.data() + text.size()) {}

  bool scene(SceneSpec* spec) {
    if (!take('{')) return false;
    bool has_name = false, has_objects = false, has_frame = false;
    do {
      std::string_view key;
      if (!string(&key) || !take(':')) return false;
      if (key == "name" && !has_name) {
        has_name = true;
        if (!name(&spec->name)) return false;
      } else if (key == "coordinate_system" && !has_frame) {
        has_frame = true;
        std::string_view frame;
        if (!string(&frame) || !is_scene_coordinate_system(frame)) return false;
        spec->coordinate_system = std::string(frame);
      } else if (key == "objects" && !has_objects) {
        has_objects = true;
        if (!objects(&spec->objects)) return false;
      } else {
        return false;  // unknown or repeated
      }
    } while (take(','));
    if (!take('}') || !has_objects) return false;
    space();
    return p_ == end_;
  }

 private:
  void space() {
    while (p_ < end_ && (*p_ == ' ' || *p_ == '\n' || *p_ == '\r' || *p_ == '\t')) ++p_;
  }
  bool take(char c) {
    space();
    if (p_ == end_ || *p_ != c) return false;
    ++p_;
    return true;
  }

  // Printable ASCII without escapes: every key and name a valid document has.
  bool string(std::string_view* out) {
    if (!take('"')) return false;
    const char* begin = p_;
    for (; p_ < end_ && *p_ != '"'; ++p_) {
      const auto c = static_cast<unsigned char>(*p_);
      if (c < 0x20 || c >= 0x7f || c == '\\') return false;
    }
    if (p_ == end_) return false;
    *out = std::string_view(begin, static_cast<std::size_t>(p_ - begin));
    ++p_;
    return true;
  }
  bool name(std::string* out) {
    std::string_view text;
    if (!string(&text)) return false;
    *out = std::string(text);
    return is_valid_name(*out);
  }

  // JSON's number grammar, then the nearest double (as strtod, which the
  // tree's parser uses). An integer token is read by that parser as an
  // integer and only then made a double: "-0" is 0, not -0.
  bool number(double* out) {
    space();
    const char* begin = p_;
    if (p_ < end_ && *p_ == '-') ++p_;
    if (p_ == end_) return false;
    if (*p_ == '0') {
      ++p_;
    } else if (!digits()) {
      return false;
    }
    bool integral = true;
    if (p_ < end_ && *p_ == '.') {
      ++p_;
      integral = false;
      if (!digits()) return false;
    }
    if (p_ < end_ && (*p_ == 'e' || *p_ == 'E')) {
      ++p_;
      integral = false;
      if (p_ < end_ && (*p_ == '+' || *p_ == '-')) ++p_;
      if (!digits()) return false;
    }
    const auto [end, error] = std::from_chars(begin, p_, *out);
    if (error != std::errc() || end != p_) return false;  // out of range: the tree path says so
    if (integral && *out == 0.0) *out = 0.0;
    return true;
  }
  bool digits() {
    const char* begin = p_;
    while (p_ < end_ && *p_ >= '0' && *p_ <= '9') ++p_;
    return p_ != begin;
  }

  bool points(std::vector<Vec3>* out) {
    if (!take('[')) return false;
    do {
      Vec3 p;
      if (!take('[') || !number(&p[0]) || !take(',') || !number(&p[1]) || !take(',') ||
          !number(&p[2]) || !take(']'))
        return false;
      out->push_back(p);
    } while (take(','));
    return take(']') && out->size() >= kMinPartPoints;
  }

  bool part(PartSpec* out) {
    std::string_view key;
    return take('{') && string(&key) && key == "points" && take(':') && points(&out->points) &&
           take('}');
  }

  bool object(ObjectSpec* out) {
    if (!take('{')) return false;
    enum { kName = 1, kStiffness = 2, kMaxPenetration = 4, kParts = 8, kPoints = 16 };
    int seen = 0;
    do {
      std::string_view key;
      if (!string(&key) || !take(':')) return false;
      const int field = key == "name"              ? kName
                        : key == "stiffness"       ? kStiffness
                        : key == "max_penetration" ? kMaxPenetration
                        : key == "parts"           ? kParts
                        : key == "points"          ? kPoints
                                                   : 0;
      if (field == 0 || (seen & field)) return false;
      seen |= field;
      bool ok = true;
      if (field == kName) {
        ok = name(&out->name);
      } else if (field == kStiffness) {
        ok = number(&out->stiffness) && out->stiffness > 0.0;
      } else if (field == kMaxPenetration) {
        double d = 0;
        ok = number(&d) && d >= 0.0;
        out->max_penetration = d;
      } else if (field == kParts) {
        ok = take('[');
        do {
          out->parts.emplace_back();
          ok = ok && part(&out->parts.back());
        } while (ok && take(','));
        ok = ok && take(']');
      } else {
        out->parts.emplace_back();
        ok = points(&out->parts.back().points);
      }
      if (!ok) return false;
    } while (take(','));
    const int required = kName | kStiffness;
    return take('}') && (seen & required) == required &&
           ((seen & kParts) != 0) != ((seen & kPoints) != 0);
  }

  bool objects(std::vector<ObjectSpec>* out) {
    if (!take('[')) return false;
    std::set<std::string> names;
    do {
      out->emplace_back();
      if (!object(&out->back()) || !names.insert(out->back().name).second) return false;
    } while (take(','));
    return take(']');
  }

  const char* p_;
  const char* end_;
};

}  // namespace

std::optional<SceneSpec> read_valid_scene_text(std::string_view text) {
  SceneSpec spec;
  if (!SceneTextReader(text).scene(&spec)) return std::nullopt;
  return spec;
}

}  // namespace mirsplan::api
