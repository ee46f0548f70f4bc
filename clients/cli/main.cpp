// mirsplan: the command-line planner (links core + api).
#include <cstdio>
#include <cstring>
#include <string>

#include "clients/cli/bench/bench.h"
#include "clients/cli/commands.h"

namespace {

void usage() {
  std::fputs(
      "usage: mirsplan <command> [options]\n"
      "\n"
      "commands:\n"
      "  plan       --scene S.json --request R.json [--out result.json] [--quiet]\n"
      "  evaluate   --scene S.json --request E.json [--out answer.json]\n"
      "  export     --result R.json --scene S.json [--request Q.json] --format slicer|stl|csv "
      "--out FILE\n"
      "  fidelity   --manifest M.json --scene S.json (--result R.json [--request Q.json] | "
      "--request PATH.json)\n"
      "             [--out report.json] [--quiet]\n"
      "  ports      --scene S.json --request P.json [--surface skin.stl] [--out ports.json] "
      "[--quiet]\n"
      "  scene-gen  [--seed N] [--organs K] [--points P] [--clutter N] [--scene-out S.json] "
      "[--request-out R.json]\n"
      "  scene-import --manifest M.json [--scene-out S.json] [--report R.json] [--quiet]\n"
      "  bench      table1 [--scene S.json --request R.json] [--seeds N] [--cells DxS,...]\n"
      "                   [--method M | --compare A,B,...] [--json]   (a method: "
      "NAME[/key=value...])\n"
      "  bench      optimum [--scene S.json --request R.json] [--cells DxS,...] [--seeds N] "
      "[--methods A,B,...]\n"
      "  bench      pd [--scene S.json --request R.json] [--trajectories N] [--repeats K] "
      "[--json]\n"
      "  bench      evaluate [--scene S.json --request R.json] [--poses N] [--repeats K] [--json]\n"
      "  bench      replan [--scene S.json --request R.json] [--seeds N] [--moves M] [--json]\n"
      "  bench      ingest [--scene S.json | --points P] [--repeats K] [--json]\n"
      "  bench      fidelity --manifest M.json --scene S.json --requests A.json,B.json [--paths N] "
      "[--seed K] [--json]\n"
      "  bench      ports [--anatomy DIR] [--near x,y,z] [--radius R] [--spacing S] "
      "[--png-dir D] [--json]\n"
      "\n"
      "Exit codes: 0 success, 1 failure, 2 invalid input or usage.\n",
      stderr);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    usage();
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  mirsplan::cli::Arguments args(argc - 2, argv + 2);
  if (command == "plan") return mirsplan::cli::run_plan(args);
  if (command == "evaluate") return mirsplan::cli::run_evaluate(args);
  if (command == "export") return mirsplan::cli::run_export(args);
  if (command == "fidelity") return mirsplan::cli::run_fidelity(args);
  if (command == "ports") return mirsplan::cli::run_ports(args);
  if (command == "scene-gen") return mirsplan::cli::run_scene_gen(args);
  if (command == "scene-import") return mirsplan::cli::run_scene_import(args);
  if (command == "bench") return mirsplan::cli::run_bench(args);
  std::fprintf(stderr, "mirsplan: unknown command '%s'\n", command.c_str());
  usage();
  return 2;
}
