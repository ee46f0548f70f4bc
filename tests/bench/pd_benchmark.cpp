// Google Benchmark twin of `mirsplan bench pd`: one cost evaluation G (150
// poses, every object part) on the synthetic abdomen with the default engine
// and with the plain-libccd baseline, on the same fixed random trajectories
// (clients/cli/bench/pd_baseline.h), plus the default engine's scaling in points
// per organ and in organs. Run: build/tests/pd_benchmark
#include <map>
#include <memory>
#include <utility>

#include <benchmark/benchmark.h>

#include <mirsplan/cost.h>
#include <mirsplan/synthetic_scene.h>

#include "clients/cli/bench/pd_baseline.h"

namespace mirsplan {
namespace {

constexpr int kTrajectories = 4;

struct Fixture {
  SyntheticAbdomen abdomen;
  Scene scene;
  std::vector<std::vector<Vec3>> trajectories;
};

// Built once per (organs, points); trajectories from `request_of`'s request,
// so that every size of a scaling group runs the same curves.
const Fixture& fixture(int organs, int points, const Fixture* request_of = nullptr) {
  static std::map<std::pair<int, int>, std::unique_ptr<Fixture>> cache;
  auto& slot = cache[{organs, points}];
  if (!slot) {
    SyntheticAbdomenOptions options;
    options.organs = organs;
    options.points = points;
    SyntheticAbdomen abdomen = make_synthetic_abdomen(options);
    Scene scene = Scene::build(abdomen.scene);
    const PlanRequest& request = request_of ? request_of->abdomen.request : abdomen.request;
    auto trajectories = bench::random_trajectories(request, kTrajectories);
    slot.reset(new Fixture{std::move(abdomen), std::move(scene), std::move(trajectories)});
  }
  return *slot;
}

template <class Cost>
void run_g(benchmark::State& state, const Cost& cost, const Fixture& f) {
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(cost.trajectory_cost(f.trajectories[i]));
    i = (i + 1) % f.trajectories.size();
  }
  state.counters["poses"] = benchmark::Counter(static_cast<double>(bench::kTrajectorySteps),
                                               benchmark::Counter::kIsIterationInvariantRate);
}

void run_exact(benchmark::State& state, const Fixture& f, const Fixture& request_of) {
  const auto engine = make_engine(kDefaultEngine);
  const PlanRequest& r = request_of.abdomen.request;
  const CostFunction cost(f.scene, r.probe, r.entry_point, *engine);
  run_g(state, cost, f);
  state.counters["parts"] = static_cast<double>(f.scene.part_count());
}

// (a) the default engine on the example abdomen (10 organs, 3000 points each).
void BM_G_DefaultEngine(benchmark::State& state) {
  const Fixture& f = fixture(10, 3000);
  run_exact(state, f, f);
}
BENCHMARK(BM_G_DefaultEngine)->Unit(benchmark::kMillisecond);

// (b) plain libccd: raw points, brute-force support, no culling, no warm start.
void BM_G_PlainLibccd(benchmark::State& state) {
  const Fixture& f = fixture(10, 3000);
  const PlanRequest& r = f.abdomen.request;
  const bench::PlainCcdBaseline baseline(f.abdomen.scene, r.probe, r.entry_point);
  run_g(state, baseline, f);
}
BENCHMARK(BM_G_PlainLibccd)->Unit(benchmark::kMillisecond);

// Points per organ (10 organs).
void BM_G_DefaultEngine_Points(benchmark::State& state) {
  const Fixture& first = fixture(10, 3000);
  run_exact(state, fixture(10, static_cast<int>(state.range(0)), &first), first);
}
BENCHMARK(BM_G_DefaultEngine_Points)
    ->Arg(3000)
    ->Arg(30000)
    ->Arg(300000)
    ->Unit(benchmark::kMillisecond);

// Organs of 100 points each, spread through a larger box; same request and curves.
void BM_G_DefaultEngine_Organs(benchmark::State& state) {
  const Fixture& first = fixture(10, 100);
  run_exact(state, fixture(static_cast<int>(state.range(0)), 100, &first), first);
}
BENCHMARK(BM_G_DefaultEngine_Organs)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mirsplan

BENCHMARK_MAIN();
