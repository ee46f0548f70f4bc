#!/usr/bin/env bash
# The libFuzzer harnesses of tests/fuzz (clang, ASan + UBSan, leaks on).
#   tests/fuzz/run.sh [seconds]          replay tests/fuzz/regressions, then fuzz
#                                        every harness that long (default 60),
#                                        two at a time, on a copy of its corpus
#   tests/fuzz/run.sh --runs N [harness...]
#                                        the same, but each harness (default all)
#                                        runs until N executions (the long runs
#                                        the README reports)
#   tests/fuzz/run.sh <harness> file...  run those inputs once (a reproducer)
# Builds in build-fuzz/ (MIRSPLAN_FUZZ_BUILD to use another directory). Exits
# non-zero on any finding (crash, sanitizer report, leak, timeout, out of
# memory), naming the harness and the file that holds the input; the
# committed corpus is never written to.
set -euo pipefail
cd "$(dirname "$0")/../.."
repo="$PWD"
build="${MIRSPLAN_FUZZ_BUILD:-build-fuzz}"
harnesses=(scene plan_request evaluate_request import_manifest mesh nifti http)

# Inputs stay small so ASan stays fast; the JSON harnesses' documents are
# larger than the requests because a scene carries point clouds.
max_len() {
  case "$1" in
    plan_request | evaluate_request | import_manifest) echo 4096 ;;
    *) echo 16384 ;;
  esac
}
dict_args() {
  case "$1" in
    scene | plan_request | evaluate_request | import_manifest) echo "-dict=$repo/tests/fuzz/json.dict" ;;
    http) echo "-dict=$repo/tests/fuzz/http.dict" ;;
  esac
}

if [[ ! -f "$build/CMakeCache.txt" ]]; then
  CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMIRSPLAN_FUZZ=ON \
    -DMIRSPLAN_BUILD_WEB=OFF -DMIRSPLAN_BUILD_CLI=OFF -DMIRSPLAN_BUILD_TESTS=OFF >/dev/null
fi
cmake --build "$build" -j"$(nproc)" --target fuzzers >/dev/null

export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:print_stacktrace=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:${UBSAN_OPTIONS:-}"
# Leaks inside Assimp 5.2.5 itself (see the file) are not ours to free.
export LSAN_OPTIONS="suppressions=$repo/tests/fuzz/lsan.supp:${LSAN_OPTIONS:-}"
common=(-timeout=10 -rss_limit_mb=2048)

if [[ $# -ge 1 && "$1" != --runs && ! "$1" =~ ^[0-9]+$ ]]; then
  harness="$1"
  shift
  exec "$build/tests/fuzz/fuzz_$harness" "${common[@]}" $(dict_args "$harness") "$@"
fi
limit=(-max_total_time="${1:-60}")
what="${1:-60}s"
if [[ "${1:-}" == --runs ]]; then
  [[ "${2:-}" =~ ^[0-9]+$ ]] || { echo "usage: $0 --runs N [harness...]" >&2; exit 2; }
  limit=(-runs="$2")
  what="$2 runs"
  shift 2
  [[ $# -gt 0 ]] && harnesses=("$@")
fi

status=0
echo "== regressions"
for dir in tests/fuzz/regressions/*/; do
  [[ -d "$dir" ]] || continue
  harness="$(basename "$dir")"
  files=("$dir"*)
  [[ -e "${files[0]}" ]] || continue
  if ! "$build/tests/fuzz/fuzz_$harness" "${common[@]}" "${files[@]}" >"$build/regressions-$harness.log" 2>&1; then
    echo "FAIL: fuzz_$harness on a regression input; log:"
    tail -40 "$build/regressions-$harness.log"
    status=1
  else
    echo "fuzz_$harness: ${#files[@]} inputs replayed"
  fi
done

# One harness until `limit`: its corpus copied to work/<harness>/corpus, new
# inputs written there, findings (crash-*, leak-*, timeout-*, oom-*) to
# work/<harness>/.
fuzz_one() {
  local harness="$1" work="$build/work/$1"
  rm -rf "$work"
  mkdir -p "$work/corpus"
  cp -r "tests/fuzz/corpus/$harness/." "$work/corpus/"
  local started=$SECONDS rc=0
  "$build/tests/fuzz/fuzz_$harness" "${common[@]}" $(dict_args "$harness") -max_len="$(max_len "$harness")" \
    "${limit[@]}" -print_final_stats=1 -artifact_prefix="$work/" "$work/corpus" \
    >"$work/log" 2>&1 || rc=$?
  echo $((SECONDS - started)) >"$work/seconds"
  return "$rc"
}

report() {  # <harness> <exit status>
  local harness="$1" work="$build/work/$1" found
  found="$(find "$work" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | head -1)"
  if [[ "$2" -ne 0 || -n "$found" ]]; then
    echo "FINDING: fuzz_$harness: ${found:-no input file written} (log: $work/log)"
    grep -E 'ERROR|FUZZ FINDING|runtime error|==[0-9]+==' "$work/log" | head -5 || true
    status=1
    return
  fi
  local done_line runs
  done_line="$(grep -E '^#[0-9]+[[:space:]]+DONE' "$work/log" | tail -1)"
  runs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/log")"
  echo "fuzz_$harness: ${runs:-?} runs in $(cat "$work/seconds")s; ${done_line#*DONE   }"
}

echo "== fuzzing each harness for $what, two at a time"
available=()
for h in "${harnesses[@]}"; do
  [[ -x "$build/tests/fuzz/fuzz_$h" ]] && available+=("$h")
done
for ((i = 0; i < ${#available[@]}; i += 2)); do
  pids=()
  batch=("${available[@]:i:2}")
  for h in "${batch[@]}"; do
    fuzz_one "$h" &
    pids+=("$!")
  done
  for j in "${!batch[@]}"; do
    rc=0
    wait "${pids[$j]}" || rc=$?
    report "${batch[$j]}" "$rc"
  done
done
if [[ $status -ne 0 ]]; then
  echo "== fuzz: findings (copy the input under tests/fuzz/regressions/<harness>/ once fixed)"
else
  echo "== fuzz: clean"
fi
exit "$status"
