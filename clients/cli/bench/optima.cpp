#include "clients/cli/bench/optima.h"

#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "clients/cli/files.h"
#include "clients/cli/inputs.h"

namespace mirsplan::cli {
namespace {

// FNV-1a over the bit patterns of the numbers that fix the problem, so a
// stored optimum is never compared with another scene's or request's.
class Fingerprint {
 public:
  void add(double x) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    for (int k = 0; k < 8; ++k) hash_ = (hash_ ^ ((bits >> (8 * k)) & 0xFF)) * 0x100000001B3ull;
  }
  void add(const Vec3& p) {
    for (int k = 0; k < 3; ++k) add(p[k]);
  }
  void add(const std::string& s) {
    for (unsigned char c : s) hash_ = (hash_ ^ c) * 0x100000001B3ull;
  }
  std::string hex() const {
    char text[17];
    std::snprintf(text, sizeof text, "%016" PRIx64, hash_);
    return text;
  }

 private:
  std::uint64_t hash_ = 0xCBF29CE484222325ull;
};

std::string fingerprint(const Workload& w) {
  Fingerprint f;
  for (const ObjectSpec& o : w.spec.objects) {
    f.add(o.name);
    f.add(o.stiffness);
    for (const PartSpec& part : o.parts)
      for (const Vec3& p : part.points) f.add(p);
  }
  const PlanRequest& r = w.request;
  for (const Vec3& p : {r.entry_point, r.start, r.goal, r.bounding_box.min, r.bounding_box.max})
    f.add(p);
  f.add(probe_shape_name(r.probe.shape));
  f.add(r.probe.radius);
  f.add(static_cast<double>(r.probe.sides));
  f.add(r.engine);
  f.add(r.terms.safety_margin);
  f.add(r.terms.length_weight);
  return f.hex();
}

api::json point_json(const Vec3& p) { return api::json::array({p.x(), p.y(), p.z()}); }

}  // namespace

const CellOptimum* Optima::find(int degree, int steps) const {
  const auto it = cells.find({degree, steps});
  return it == cells.end() ? nullptr : &it->second;
}

std::string optima_dir() {
  const char* dir = std::getenv("MIRSPLAN_OPTIMA_DIR");
  return dir && *dir ? dir : "tests/bench/optima";
}

Optima load_optima(const Workload& workload, const std::string& dir) {
  Optima optima;
  optima.path = dir + "/" + workload.key + ".json";
  optima.workload = workload.label;
  optima.fingerprint = fingerprint(workload);
  if (!std::ifstream(optima.path)) return optima;  // none yet
  api::json doc;
  try {
    doc = read_json_file(optima.path);
    if (doc.at("fingerprint").get<std::string>() != optima.fingerprint)
      throw std::runtime_error("it was measured on another scene or request (fingerprint " +
                               doc.at("fingerprint").get<std::string>() + ", this one " +
                               optima.fingerprint + "); move it away to start a new record");
    for (const api::json& line : doc.value("searches", api::json::array()))
      optima.searches.push_back(line);
    for (const api::json& c : doc.at("cells")) {
      CellOptimum cell;
      cell.cost = c.at("cost").get<double>();
      cell.method = c.at("method").get<std::string>();
      for (const api::json& p : c.at("control_points"))
        cell.control_points.emplace_back(p.at(0).get<double>(), p.at(1).get<double>(),
                                         p.at(2).get<double>());
      optima.cells[{c.at("degree").get<int>(), c.at("steps").get<int>()}] = std::move(cell);
    }
  } catch (const api::ValidationError& e) {
    throw std::runtime_error("optima file '" + optima.path + "' is unreadable: " + e.what());
  } catch (const api::json::exception& e) {
    throw std::runtime_error("optima file '" + optima.path + "' is malformed: " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("optima file '" + optima.path + "': " + e.what());
  }
  return optima;
}

bool offer_optimum(Optima& optima, int degree, int steps, double cost,
                   const std::vector<Vec3>& control_points, const std::string& method) {
  const CellOptimum* known = optima.find(degree, steps);
  if (known && cost >= known->cost) return false;
  if (known)
    std::fprintf(stderr,
                 "\n*** NEW BEST-KNOWN G for degree %d, %d steps: %.6f by %s, below the stored "
                 "%.6f (by %s); "
                 "%s is updated ***\n\n",
                 degree, steps, cost, method.c_str(), known->cost, known->method.c_str(),
                 optima.path.c_str());
  optima.cells[{degree, steps}] = {cost, control_points, method};
  return true;
}

void save_optima(const Optima& optima) {
  api::json cells = api::json::array();
  for (const auto& [key, cell] : optima.cells) {
    api::json points = api::json::array();
    for (const Vec3& p : cell.control_points) points.push_back(point_json(p));
    cells.push_back({{"degree", key.first},
                     {"steps", key.second},
                     {"cost", cell.cost},
                     {"method", cell.method},
                     {"control_points", points}});
  }
  const api::json doc = {{"workload", optima.workload},
                         {"fingerprint", optima.fingerprint},
                         {"searches", optima.searches},
                         {"cells", cells}};
  std::filesystem::create_directories(std::filesystem::path(optima.path).parent_path());
  write_file_atomically(optima.path, doc.dump(1) + "\n");
}

}  // namespace mirsplan::cli
