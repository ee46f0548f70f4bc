#!/usr/bin/env bash
# The unit tests once more under the sanitizers, as CI runs them (after
# docker/install-deps.sh): build-asan with ASan+UBSan and -Werror runs the
# core, api and server tests; build-tsan with TSan runs the tests that use
# threads. Only the test targets are built, to keep CI time down. Any finding
# stops the run with a stack trace and a non-zero exit.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"

# RelWithDebInfo: -O2 keeps the planning tests fast enough, -g names the
# lines in the reports.
configure() {  # <dir> <sanitizers>
  cmake -S . -B "$1" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMIRSPLAN_WERROR=ON \
        -DMIRSPLAN_SANITIZE="$2" -DMIRSPLAN_BUILD_WEB=OFF >/dev/null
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

echo "== ASan+UBSan, -Werror (build-asan)"
configure build-asan address,undefined
cmake --build build-asan -j"$jobs" --target core_tests api_tests server_tests
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:print_stacktrace=1:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
for layer in core api server; do
  run_sharded "build-asan/tests/${layer}_tests"
done

echo "== TSan (build-tsan)"
configure build-tsan thread
cmake --build build-tsan -j"$jobs" --target core_tests server_tests
export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1
# The tests that run work on several threads: the parallel multistart and
# planner (same result on any thread count, progress from one thread at a
# time), the per-thread separation cache, NLopt on several threads, and the
# server's thread pool and plan service (its dispatcher, heartbeat, workers,
# claims and cancellation).
core_threads='*ThreadCount*:*OneThreadAtATime*:SyntheticPlanThreads.*:PenetrationWarm.*:NloptOptimizer.RunsOnSeveralThreads*'
server_threads='ThreadPool.*:PlanServiceTest.*'
# TSan maps its shadow memory at fixed addresses; with the kernel's larger
# ASLR ranges (vm.mmap_rnd_bits > 28) GCC 12's TSan cannot start, so the
# tests run without address randomisation.
norandom=()
if setarch "$(uname -m)" -R true 2>/dev/null; then norandom=(setarch "$(uname -m)" -R); fi
"${norandom[@]}" build-tsan/tests/core_tests --gtest_filter="$core_threads" --gtest_brief=1
"${norandom[@]}" build-tsan/tests/server_tests --gtest_filter="$server_threads" --gtest_brief=1
echo "== sanitizers: clean"
