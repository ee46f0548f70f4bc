// mirsplan bench evaluate: `mirsplan evaluate` end to end, as a user runs it
// (a process that loads the scene, parses the request, evaluates, writes the
// answer), on N poses of bench pd's random trajectories, with "trace": false
// and with the full trace, against bench pd's plain-libccd baseline per pose.
// A process's time on N poses minus its time on one pose leaves out what does
// not grow with the poses: start-up and loading the scene. Times are CPU
// times (user + system), the process's own and this one's: everything here
// is single-threaded, and on a shared machine the wall clock also counts the
// others' work.
#include <cerrno>
#include <cstdio>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <mirsplan/planner.h>

#include "clients/cli/bench/bench_commands.h"
#include "clients/cli/bench/bench_workloads.h"
#include "clients/cli/bench/pd_baseline.h"
#include "clients/cli/bench/statistics.h"
#include "clients/cli/files.h"
#include "clients/cli/inputs.h"

extern char** environ;

namespace mirsplan::cli {
namespace {

namespace fs = std::filesystem;

// 100 of bench pd's trajectories of 150 steps.
constexpr int kDefaultPoses = 15000;
constexpr int kDefaultRepeats = 5;

// This process's CPU time, ms.
double cpu_ms() {
  timespec t{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

double ms(const timeval& t) { return t.tv_sec * 1e3 + t.tv_usec / 1e3; }

// A temporary directory, removed with everything in it.
class TemporaryDirectory {
 public:
  TemporaryDirectory() {
    std::string pattern = (fs::temp_directory_path() / "mirsplan-bench-evaluate-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("cannot create a temporary directory");
    path_ = pattern;
  }
  ~TemporaryDirectory() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

std::string this_executable() {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  if (error) throw std::runtime_error("cannot find the mirsplan executable (/proc/self/exe)");
  return self.string();
}

// CPU time of one `mirsplan evaluate` process; its stderr goes to `log`,
// shown when it fails.
double time_evaluate(const std::string& exe, const std::string& scene, const std::string& request,
                     const std::string& answer, const std::string& log) {
  std::vector<std::string> words = {exe,         "evaluate", "--scene", scene,
                                    "--request", request,    "--out",   answer};
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&files, STDERR_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0600);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, exe.c_str(), &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (spawned != 0) throw std::runtime_error("cannot start " + exe);
  int status = 0;
  rusage usage{};
  while (::wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::ifstream in(log);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    throw std::runtime_error("mirsplan evaluate failed on " + request + ":\n" + text);
  }
  return ms(usage.ru_utime) + ms(usage.ru_stime);
}

// The first `poses` tips of bench pd's trajectories (as many as it takes).
std::vector<Vec3> bench_tips(const PlanRequest& request, int poses) {
  const int count = (poses + bench::kTrajectorySteps - 1) / bench::kTrajectorySteps;
  std::vector<Vec3> tips;
  for (const auto& trajectory : bench::random_trajectories(request, count))
    for (const Vec3& tip : trajectory)
      if (static_cast<int>(tips.size()) < poses) tips.push_back(tip);
  return tips;
}

EvaluateRequest evaluate_request(const PlanRequest& plan, std::vector<Vec3> tips, bool trace) {
  EvaluateRequest r;
  r.entry_point = plan.entry_point;
  r.probe = plan.probe;
  r.engine = plan.engine;
  r.tips = std::move(tips);
  r.use_tips = true;
  r.trace = trace;
  return r;
}

struct Row {
  std::string scene, engine;
  std::size_t objects = 0, parts = 0;
  int poses = 0, repeats = 0;
  // Microseconds per pose, medians over the repeats.
  double baseline_us = 0;                // (b), in process
  double no_trace_us = 0, trace_us = 0;  // processes, N poses minus one pose
  double core_no_trace_us = 0, core_trace_us = 0, writing_us = 0;  // in process, for information
  double no_trace_mb = 0, trace_mb = 0;                            // the N-pose answers
  double engine_g = 0, baseline_g = 0;  // G over all poses, for information
};

Row measure(const Workload& w, const std::string& scene_file, int poses, int repeats,
            const TemporaryDirectory& dir) {
  const std::string exe = this_executable();
  const std::vector<Vec3> tips = bench_tips(w.request, poses);
  struct Variant {
    bool trace;
    std::string one, many;  // request files: one pose, all poses
    std::vector<double> extra_ms;
  };
  std::vector<Variant> variants(2);
  for (int v = 0; v < 2; ++v) {
    Variant& variant = variants[v];
    variant.trace = v == 1;
    const std::string tag = variant.trace ? "trace" : "no-trace";
    variant.one = dir.file("one-" + tag + ".json");
    variant.many = dir.file("many-" + tag + ".json");
    write_file_atomically(variant.one, api::evaluate_request_to_json(
                                           evaluate_request(w.request, {tips[0]}, variant.trace))
                                           .dump());
    write_file_atomically(
        variant.many,
        api::evaluate_request_to_json(evaluate_request(w.request, tips, variant.trace)).dump());
  }

  const EvaluateRequest core_request = evaluate_request(w.request, tips, true);
  EvaluateRequest core_no_trace = core_request;
  core_no_trace.trace = false;
  const bench::PlainCcdBaseline baseline(w.spec, w.request.probe, w.request.entry_point);
  std::vector<double> baseline_ms, core_ms, core_no_trace_ms, writing_ms;
  std::size_t answer_bytes[2] = {0, 0};
  double costs[2] = {0, 0};
  double baseline_g = 0, engine_g = 0;
  for (int r = 0; r < repeats; ++r) {  // everything alternates, so a busy moment hits all alike
    double t0 = cpu_ms();
    double g = 0;
    for (const Vec3& tip : tips) g += baseline.pose_cost(tip);
    baseline_ms.push_back(cpu_ms() - t0);
    for (Variant& variant : variants) {
      const std::string answer = dir.file("answer.json"), log = dir.file("stderr.txt");
      const double one = time_evaluate(exe, scene_file, variant.one, answer, log);
      const double many = time_evaluate(exe, scene_file, variant.many, answer, log);
      variant.extra_ms.push_back(many - one);
      if (r == 0) {
        answer_bytes[variant.trace] = fs::file_size(answer);
        costs[variant.trace] = read_json_file(answer)["cost"].get<double>();
      }
    }
    t0 = cpu_ms();
    const EvaluateResult no_trace = evaluate(w.scene, core_no_trace);
    core_no_trace_ms.push_back(cpu_ms() - t0);
    t0 = cpu_ms();
    const EvaluateResult full = evaluate(w.scene, core_request);
    core_ms.push_back(cpu_ms() - t0);
    engine_g = full.cost;
    t0 = cpu_ms();
    const std::string text = api::evaluate_result_text(full, w.scene, true, 1);
    writing_ms.push_back(cpu_ms() - t0);
    baseline_g = g;
    // The same evaluation four ways: the trace must change neither G nor the text.
    if (no_trace.cost != full.cost || costs[0] != full.cost || costs[1] != full.cost ||
        text.size() + 1 != answer_bytes[1])
      throw std::runtime_error(
          "the answers with and without trace, in and out of process, disagree");
  }

  Row row;
  row.scene = w.label;
  row.engine = w.request.engine;
  row.objects = w.scene.objects().size();
  row.parts = w.scene.part_count();
  row.poses = poses;
  row.repeats = repeats;
  const double per_pose = 1000.0 / poses, per_extra_pose = 1000.0 / (poses - 1);
  row.baseline_us = median(baseline_ms) * per_pose;
  row.no_trace_us = median(variants[0].extra_ms) * per_extra_pose;
  row.trace_us = median(variants[1].extra_ms) * per_extra_pose;
  row.core_no_trace_us = median(core_no_trace_ms) * per_pose;
  row.core_trace_us = median(core_ms) * per_pose;
  row.writing_us = median(writing_ms) * per_pose;
  row.no_trace_mb = answer_bytes[0] / 1e6;
  row.trace_mb = answer_bytes[1] / 1e6;
  row.engine_g = engine_g;
  row.baseline_g = baseline_g;
  return row;
}

void print_row(const Row& r) {
  std::printf("%s: %zu objects, %zu parts, engine %s, %d poses\n", r.scene.c_str(), r.objects,
              r.parts, r.engine.c_str(), r.poses);
  std::printf("  %-42s %10s %8s %10s\n", "", "us/pose", "b/x", "answer MB");
  std::printf("  %-42s %10.2f %8.2f\n", "(b) plain libccd, in process", r.baseline_us, 1.0);
  std::printf("  %-42s %10.2f %8.2f %10.3f\n", "mirsplan evaluate, \"trace\": false", r.no_trace_us,
              r.baseline_us / r.no_trace_us, r.no_trace_mb);
  std::printf("  %-42s %10.2f %8.2f %10.3f\n", "mirsplan evaluate, full trace", r.trace_us,
              r.baseline_us / r.trace_us, r.trace_mb);
  std::printf("  in process, for information:\n");
  std::printf("  %-42s %10.2f %8.2f\n", "  evaluate(), \"trace\": false", r.core_no_trace_us,
              r.baseline_us / r.core_no_trace_us);
  std::printf("  %-42s %10.2f %8.2f\n", "  evaluate(), full trace", r.core_trace_us,
              r.baseline_us / r.core_trace_us);
  std::printf("  %-42s %10.2f\n", "  writing the full answer (indented)", r.writing_us);
  std::printf("  G over the poses: %.6g, (b) %.6g\n\n", r.engine_g, r.baseline_g);
  std::fflush(stdout);
}

api::json row_json(const Row& r) {
  return {{"scene", r.scene},
          {"engine", r.engine},
          {"objects", r.objects},
          {"parts", r.parts},
          {"poses", r.poses},
          {"repeats", r.repeats},
          {"baseline_us_per_pose", r.baseline_us},
          {"no_trace_us_per_pose", r.no_trace_us},
          {"trace_us_per_pose", r.trace_us},
          {"no_trace_ratio", r.baseline_us / r.no_trace_us},
          {"trace_ratio", r.baseline_us / r.trace_us},
          {"core_no_trace_us_per_pose", r.core_no_trace_us},
          {"core_trace_us_per_pose", r.core_trace_us},
          {"writing_us_per_pose", r.writing_us},
          {"no_trace_answer_mb", r.no_trace_mb},
          {"trace_answer_mb", r.trace_mb},
          {"cost", r.engine_g},
          {"baseline_cost", r.baseline_g}};
}

}  // namespace

int bench_evaluate(Arguments& args) {
  std::optional<WorkloadFiles> given;
  int poses = kDefaultPoses, repeats = kDefaultRepeats;
  bool as_json = false;
  return run_command(
      "bench evaluate",
      [&] {
        given = workload_files(args);
        poses = static_cast<int>(args.integer("poses", kDefaultPoses, 2, 100000));
        repeats = static_cast<int>(args.integer("repeats", kDefaultRepeats, 1, 1000));
        as_json = args.flag("json");
        args.finish();
      },
      [&]() -> int {
        const TemporaryDirectory dir;
        const std::vector<Workload> workloads = example_and(given);
        // The scene file each process loads: the user's own, or the example written out.
        std::vector<std::string> scene_files = {dir.file("example-scene.json")};
        write_file_atomically(scene_files[0], api::scene_to_json(workloads[0].spec).dump());
        if (given) scene_files.push_back(given->scene);

        std::FILE* header = as_json ? stderr : stdout;
        std::fprintf(header,
                     "bench evaluate: %ld cores (nproc); %d poses of bench pd's random "
                     "trajectories (seed %llu, "
                     "degree %d, %d steps), %d repeat(s), median of CPU times; `mirsplan evaluate` "
                     "per pose = "
                     "(its "
                     "process time on %d poses - on 1 pose) / %d; (b) = bench pd's plain-libccd "
                     "baseline\n\n",
                     ::sysconf(_SC_NPROCESSORS_ONLN), poses,
                     static_cast<unsigned long long>(bench::kTrajectorySeed),
                     bench::kTrajectoryDegree, bench::kTrajectorySteps, repeats, poses, poses - 1);
        std::fflush(header);
        api::json rows = api::json::array();
        for (std::size_t i = 0; i < workloads.size(); ++i) {
          const Row row = measure(workloads[i], scene_files[i], poses, repeats, dir);
          if (as_json) {
            rows.push_back(row_json(row));
            std::fprintf(stderr, "  %s done\n", row.scene.c_str());
          } else {
            print_row(row);
          }
        }
        if (as_json) std::cout << rows.dump(1) << "\n";
        return 0;
      });
}

}  // namespace mirsplan::cli
