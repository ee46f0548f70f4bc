#!/usr/bin/env bash
# The unit tests once more under the sanitizers, and the fuzz harnesses, as
# CI runs them (after docker/install-deps.sh):
#  - build-asan, clang with ASan+UBSan and -Werror, its libraries also
#    instrumented for libFuzzer: the core, api and server unit tests, then
#    every harness of tests/fuzz for MIRSPLAN_FUZZ_SECONDS (60) after its
#    regression inputs (tests/fuzz/run.sh). One build serves both.
#  - build-tsan, GCC with TSan: the tests that run work on several threads,
#    built as one executable (tests/CMakeLists.txt, thread_tests).
# Only those targets are built, with line tables for debug information, to
# keep CI time down. Any finding stops the run with a stack trace and a
# non-zero exit.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"

# -O2 keeps the planning tests fast enough; line tables name the lines in the
# reports at a fraction of full debug information's compile time.
configure() {  # <dir> <line-tables flag> <cmake options...>
  local dir="$1" lines="$2"
  shift 2
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 $lines -DNDEBUG" -DMIRSPLAN_WERROR=ON \
        -DMIRSPLAN_BUILD_WEB=OFF "$@" >/dev/null
}

# Runs one test binary, split into one shard a core so both cores work; the
# output of a shard is printed only when it fails.
run_sharded() {  # <binary> [gtest flags...]
  local binary="$1" pids=() status=0
  shift
  local logs
  logs="$(mktemp -d)"
  for ((i = 0; i < jobs; i++)); do
    GTEST_TOTAL_SHARDS="$jobs" GTEST_SHARD_INDEX="$i" "$binary" "$@" >"$logs/$i.log" 2>&1 &
    pids+=("$!")
  done
  for ((i = 0; i < jobs; i++)); do
    if ! wait "${pids[$i]}"; then
      status=1
      echo "== $(basename "$binary") shard $i of $jobs failed:"
      cat "$logs/$i.log"
    fi
  done
  if [[ $status -eq 0 ]]; then
    echo "== $(basename "$binary") $*: $(awk '/^\[  PASSED  \]/ { n += $4 } END { print n }' "$logs"/*.log) tests passed"
  fi
  rm -rf "$logs"
  return "$status"
}

echo "== ASan+UBSan, -Werror (build-asan, clang)"
CC=clang CXX=clang++ configure build-asan -gline-tables-only -DMIRSPLAN_FUZZ=ON
cmake --build build-asan -j"$jobs" --target core_tests api_tests server_tests fuzzers
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:print_stacktrace=1:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
# PenetrationAccuracy.SampledSphereSixtyPoses holds libccd's EPA and MPR (the
# baseline engines) to the accuracy figures docs/engines.md quotes for the GCC
# build, where CTest checks them; built by clang, the floating point of their
# support callbacks rounds differently (18 of 60 poses off where GCC has 12).
# The four sweeps of the synthetic-abdomen generator (a benchmark tool, over
# 5 seeds and up to 100 organs each) take 2.5 minutes of CPU here, where
# clang with ASan inlines little of Eigen; they run in CTest, and the
# generator's code runs here in its other tests.
# Every other test runs here.
sweeps='SyntheticAbdomen.StartAndGoalLieInTheBoxAndOutsideEveryHull:SyntheticAbdomen.StraightLineCrossesSeveralOrgansButNotTheVessel'
sweeps+=':SyntheticAbdomen.RequestUsesPlanDefaultsAndFifteenMillimetreTrocar:SyntheticAbdomen.SceneBuildsForSmallAndLargeCounts'
for layer in core api server; do
  filter=()
  [[ $layer == core ]] && filter=(--gtest_filter=-PenetrationAccuracy.SampledSphereSixtyPoses:$sweeps)
  run_sharded "build-asan/tests/${layer}_tests" "${filter[@]}"
done

echo "== fuzzing (tests/fuzz, build-asan)"
MIRSPLAN_FUZZ_BUILD=build-asan bash tests/fuzz/run.sh "${MIRSPLAN_FUZZ_SECONDS:-60}"

echo "== TSan (build-tsan)"
configure build-tsan -g1 -DMIRSPLAN_SANITIZE=thread
cmake --build build-tsan -j"$jobs" --target thread_tests
export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1
# The tests that run work on several threads: the parallel multistart and
# planner (same result on any thread count, progress from one thread at a
# time), the per-thread separation cache, NLopt on several threads, and the
# server's thread pool, job service (its dispatcher, heartbeat, workers,
# claims and cancellation) and scene cache (a shared rebuild).
threads='*ThreadCount*:*OneThreadAtATime*:SyntheticPlanThreads.*:PenetrationWarm.*:NloptOptimizer.RunsOnSeveralThreads*'
threads+=':ThreadPool.*:JobServiceTest.*:SceneRegistryTest.*'
# TSan maps its shadow memory at fixed addresses; with the kernel's larger
# ASLR ranges (vm.mmap_rnd_bits > 28) GCC 12's TSan cannot start, so the
# tests run without address randomisation.
norandom=()
if setarch "$(uname -m)" -R true 2>/dev/null; then norandom=(setarch "$(uname -m)" -R); fi
"${norandom[@]}" build-tsan/tests/thread_tests --gtest_filter="$threads" --gtest_brief=1
echo "== sanitizers: clean"
