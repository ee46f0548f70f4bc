// mirsplan bench ports: the port search on a real abdomen (issue 14). For each
// plan request of an anatomy folder (HuBMAP's layout: scene.json,
// meshes/abdominal_skin.stl, requests/*.json), the ports on the skin around
// the umbilicus for that request's goal and plan settings, against the plan
// from the request's own entry point; optionally a heat map of the candidates
// as a PNG (an anterior view).
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <mirsplan/port_search.h>
#include <mirsplan/thread_pool.h>

#include "clients/cli/bench/bench_commands.h"
#include "clients/cli/bench/png.h"
#include "clients/cli/files.h"
#include "clients/cli/inputs.h"
#include "clients/cli/surface_file.h"

namespace mirsplan::cli {
namespace {

namespace fs = std::filesystem;

using Rgb = std::array<std::uint8_t, 3>;

Vec3 parse_point(const std::string& text, const char* flag) {
  std::istringstream in(text);
  Vec3 p;
  char comma1 = 0, comma2 = 0;
  if (!(in >> p.x() >> comma1 >> p.y() >> comma2 >> p.z()) || comma1 != ',' || comma2 != ',')
    throw UsageError(std::string(flag) + " takes x,y,z (mm)");
  return p;
}

// Viridis-like, from the worst cost (dark) to the best (bright).
Rgb cost_colour(double t) {
  static const Rgb stops[] = {
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  t = std::clamp(t, 0.0, 1.0) * 4.0;
  const int k = std::min(3, static_cast<int>(t));
  const double f = t - k;
  Rgb c{};
  for (int i = 0; i < 3; ++i)
    c[i] = static_cast<std::uint8_t>(std::lround(stops[k][i] * (1 - f) + stops[k + 1][i] * f));
  return c;
}

class Canvas {
 public:
  Canvas(int size, double min_x, double max_y, double scale)
      : size_(size),
        min_x_(min_x),
        max_y_(max_y),
        scale_(scale),
        rgb_(static_cast<std::size_t>(size) * size * 3, 255) {}
  // The anterior view: patient x to the right, y up.
  double u(const Vec3& p) const { return (p.x() - min_x_) * scale_; }
  double v(const Vec3& p) const { return (max_y_ - p.y()) * scale_; }
  void dot(double cu, double cv, double radius, const Rgb& colour, double inner = -1) {
    for (int y = static_cast<int>(cv - radius - 1); y <= static_cast<int>(cv + radius + 1); ++y) {
      for (int x = static_cast<int>(cu - radius - 1); x <= static_cast<int>(cu + radius + 1); ++x) {
        const double d = std::hypot(x + 0.5 - cu, y + 0.5 - cv);
        if (d <= radius && d >= inner) set(x, y, colour);
      }
    }
  }
  void cross(double cu, double cv, double half, const Rgb& colour) {
    for (int k = static_cast<int>(-half); k <= static_cast<int>(half); ++k) {
      for (int w = -1; w <= 1; ++w) {
        set(static_cast<int>(cu) + k, static_cast<int>(cv) + k + w, colour);
        set(static_cast<int>(cu) + k, static_cast<int>(cv) - k + w, colour);
      }
    }
  }
  void set(int x, int y, const Rgb& c) {
    if (x < 0 || y < 0 || x >= size_ || y >= size_) return;
    std::copy(c.begin(), c.end(), rgb_.begin() + (static_cast<std::size_t>(y) * size_ + x) * 3);
  }
  const std::vector<std::uint8_t>& pixels() const { return rgb_; }

 private:
  int size_;
  double min_x_, max_y_, scale_;
  std::vector<std::uint8_t> rgb_;
};

// Every candidate as a disc: grey when rejected, darker grey when pruned,
// coloured by cost when planned (a red ring when infeasible); black rings on
// the returned ports, a black cross at the request's own entry point, a red
// one over the goal. A bar along the bottom runs from the worst cost (left)
// to the best (right).
std::string heat_map(const PortSearchResult& r, double spacing, const Vec3& entry,
                     const Vec3& goal) {
  constexpr int kSize = 640, kBar = 24;
  double min_x = std::min(entry.x(), goal.x()), max_x = std::max(entry.x(), goal.x());
  double min_y = std::min(entry.y(), goal.y()), max_y = std::max(entry.y(), goal.y());
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& c : r.candidates) {
    min_x = std::min(min_x, c.entry_point.x());
    max_x = std::max(max_x, c.entry_point.x());
    min_y = std::min(min_y, c.entry_point.y());
    max_y = std::max(max_y, c.entry_point.y());
    if (c.cost) lo = std::min(lo, *c.objective), hi = std::max(hi, *c.objective);
  }
  const double margin = spacing + 0.05 * std::max(max_x - min_x, max_y - min_y);
  min_x -= margin, max_x += margin, min_y -= margin, max_y += margin;
  const double scale = (kSize - kBar) / std::max(max_x - min_x, max_y - min_y);
  Canvas canvas(kSize, min_x, max_y, scale);
  const double radius = std::max(2.0, 0.5 * spacing * scale);
  std::vector<int> order(r.candidates.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  // Back to front (the viewer is anterior, +z).
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return r.candidates[a].entry_point.z() < r.candidates[b].entry_point.z();
  });
  for (int i : order) {
    const auto& c = r.candidates[i];
    Rgb colour{210, 210, 210};
    if (c.outcome == PortOutcome::pruned || c.outcome == PortOutcome::cancelled)
      colour = {140, 140, 140};
    if (c.objective) colour = cost_colour(hi > lo ? (hi - *c.objective) / (hi - lo) : 1.0);
    const double u = canvas.u(c.entry_point), v = canvas.v(c.entry_point);
    canvas.dot(u, v, radius, colour);
    if (c.objective && !c.feasible) canvas.dot(u, v, radius, {220, 30, 30}, radius - 1.5);
  }
  for (const RankedPort& port : r.top) {
    const auto& c = r.candidates[port.candidate];
    canvas.dot(canvas.u(c.entry_point), canvas.v(c.entry_point), radius + 3, {0, 0, 0}, radius + 1);
  }
  canvas.cross(canvas.u(entry), canvas.v(entry), radius + 3, {0, 0, 0});
  canvas.cross(canvas.u(goal), canvas.v(goal), radius + 3, {220, 30, 30});
  for (int x = 0; x < kSize; ++x)
    for (int y = kSize - kBar + 6; y < kSize - 4; ++y)
      canvas.set(x, y, cost_colour(static_cast<double>(x) / (kSize - 1)));
  return png_rgb(kSize, kSize, canvas.pixels());
}

struct Row {
  std::string target;
  PortSearchResult result;
  double wall_s = 0.0;
  PlanResult shipped;
};

}  // namespace

int bench_ports(Arguments& args) {
  std::string anatomy, png_dir;
  Vec3 near(-2, 164, 152);
  double radius = 150, spacing = 10;
  std::optional<long> max_evaluations;  // the ports' plan budget; the shipped entry keeps its own
  bool as_json = false;
  return run_command(
      "bench ports",
      [&] {
        anatomy = args.value("anatomy").value_or("../shared/anatomy/hubmap-vh-male");
        if (auto v = args.value("near")) near = parse_point(*v, "--near");
        radius = static_cast<double>(args.integer("radius", 150, 1, 1000));
        spacing = static_cast<double>(args.integer("spacing", 10, 1, 100));
        if (args.value("max-evaluations"))
          max_evaluations = args.integer("max-evaluations", 0, 1, 10000000);
        png_dir = args.value("png-dir").value_or("");
        as_json = args.flag("json");
        args.finish();
      },
      [&]() -> int {
        const Scene scene = load_scene(anatomy + "/scene.json");
        const api::json surface = surface_document(anatomy + "/meshes/abdominal_skin.stl");
        std::vector<fs::path> requests;
        for (const auto& entry : fs::directory_iterator(anatomy + "/requests"))
          if (entry.path().extension() == ".json") requests.push_back(entry.path());
        std::sort(requests.begin(), requests.end());
        const ThreadPool pool(hardware_threads());
        api::json rows = api::json::array();
        if (!as_json)
          std::printf("%-18s %10s %21s %7s %6s %8s %10s %10s %7s\n", "target", "candidates",
                      "rejected ang/len/box", "planned", "pruned", "wall s", "best G", "entry G",
                      "ratio");
        for (const fs::path& path : requests) {
          const api::json shipped_doc = read_json_file(path.string());
          const PlanRequest shipped = validated("plan request '" + path.string() + "'", [&] {
            return api::parse_plan_request(shipped_doc, scene);
          });
          api::json doc = {{"goal", shipped_doc.at("goal")},
                           {"candidates",
                            {{"surface", surface},
                             {"spacing", spacing},
                             {"near", {near.x(), near.y(), near.z()}},
                             {"radius", radius}}},
                           {"start_depth", 15},
                           {"max_angle", 60},
                           {"max_length", 300},
                           {"top", 5}};
          for (const char* field : {"degree", "steps", "bounding_box", "probe", "optimizer",
                                    "engine", "safety_margin", "length_weight"})
            if (shipped_doc.contains(field)) doc[field] = shipped_doc[field];
          if (max_evaluations) doc["optimizer"]["max_evaluations"] = *max_evaluations;
          const PortSearchRequest request =
              validated("port search for '" + path.string() + "'",
                        [&] { return api::parse_port_search_request(doc, scene); });
          Row row;
          row.target = path.stem().string();
          row.shipped = plan(scene, shipped, {{}, nullptr, &pool});
          PortSearchControl control;
          control.runner = &pool;
          const auto t0 = std::chrono::steady_clock::now();
          row.result = search_ports(scene, request, control);
          row.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          const PortSearchResult& r = row.result;
          const double best = r.top.empty() ? NAN : r.top.front().plan.cost;
          const bool best_feasible = !r.top.empty() && r.top.front().plan.feasible;
          if (!png_dir.empty()) {
            fs::create_directories(png_dir);
            write_file_atomically(png_dir + "/ports-" + row.target + ".png",
                                  heat_map(r, spacing, shipped.entry_point, shipped.goal));
          }
          if (as_json) {
            rows.push_back(
                {{"target", row.target},
                 {"candidates", r.candidates.size()},
                 {"rejected",
                  {{"angle", r.rejected_angle},
                   {"length", r.rejected_length},
                   {"too_close", r.rejected_too_close},
                   {"box", r.rejected_box}}},
                 {"planned", r.planned},
                 {"pruned", r.pruned},
                 {"wall_s", row.wall_s},
                 {"best_cost", best},
                 {"best_feasible", best_feasible},
                 {"best_entry_point",
                  r.top.empty()
                      ? api::json(nullptr)
                      : api::json({r.candidates[r.top.front().candidate].entry_point.x(),
                                   r.candidates[r.top.front().candidate].entry_point.y(),
                                   r.candidates[r.top.front().candidate].entry_point.z()})},
                 {"entry_cost", row.shipped.cost},
                 {"entry_feasible", row.shipped.feasible}});
          } else {
            char rejected[64];
            std::snprintf(rejected, sizeof rejected, "%d/%d/%d", r.rejected_angle,
                          r.rejected_length, r.rejected_box);
            std::printf("%-18s %10zu %21s %7d %6d %8.2f %10.3f %10.3f %7.3f\n", row.target.c_str(),
                        r.candidates.size(), rejected, r.planned, r.pruned, row.wall_s, best,
                        row.shipped.cost, row.shipped.cost > 0 ? best / row.shipped.cost : NAN);
            std::fflush(stdout);
          }
        }
        if (as_json) std::cout << rows.dump(1) << "\n";
        return 0;
      });
}

}  // namespace mirsplan::cli
