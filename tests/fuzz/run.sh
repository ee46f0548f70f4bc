#!/usr/bin/env bash
# The libFuzzer harnesses of tests/fuzz (clang, ASan + UBSan, leaks on).
#   tests/fuzz/run.sh [seconds]          replay tests/fuzz/regressions, then fuzz
#                                        every harness that long (default 60),
#                                        two at a time, on a copy of its corpus
#   tests/fuzz/run.sh --runs N [harness...]
#                                        the same, but each harness (default all)
#                                        runs until N executions (the long runs
#                                        docs/benchmarks.md reports)
#   tests/fuzz/run.sh --runs N --resume [harness...]
#                                        the long runs in segments: each harness
#                                        goes on from its last segment's corpus
#                                        (work/<harness>/) until its segments add
#                                        up to N executions. Stop a segment with
#                                        SIGINT (Ctrl-C, or kill -INT -- -<pgid>):
#                                        its executions are counted and the
#                                        corpus kept. work/<harness>/segments
#                                        lists them (one line each).
#   tests/fuzz/run.sh --runs N [--resume] --jobs J [harness...]
#                                        the same with J fuzzer processes a
#                                        harness, on one corpus (libFuzzer
#                                        reloads what the others add); their
#                                        executions add up to one segment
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
common=(-timeout=10 -rss_limit_mb=2048)

if [[ $# -ge 1 && "$1" != --runs && ! "$1" =~ ^[0-9]+$ ]]; then
  harness="$1"
  shift
  exec "$build/tests/fuzz/fuzz_$harness" "${common[@]}" $(dict_args "$harness") "$@"
fi
limit=(-max_total_time="${1:-60}")
what="${1:-60}s"
runs=0 resume=0 jobs=1
if [[ "${1:-}" == --runs ]]; then
  [[ "${2:-}" =~ ^[0-9]+$ ]] || { echo "usage: $0 --runs N [--resume] [harness...]" >&2; exit 2; }
  runs="$2"
  limit=(-runs="$runs")
  what="$runs runs"
  shift 2
  if [[ "${1:-}" == --resume ]]; then
    resume=1
    what="$runs runs over resumed segments"
    shift
  fi
  if [[ "${1:-}" == --jobs ]]; then
    [[ "${2:-}" =~ ^[1-9][0-9]*$ ]] || { echo "usage: $0 --runs N [--resume] [--jobs J] [harness...]" >&2; exit 2; }
    jobs="$2"
    what="$what, $jobs processes a harness"
    shift 2
  fi
  [[ $# -gt 0 ]] && harnesses=("$@")
fi
# SIGINT reaches the fuzzers too; they print their counts and exit 72. The
# script waits for them and reports, then starts no further harness.
interrupted=0
trap 'interrupted=1' INT TERM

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
# With --resume, work/<harness>/ is kept: `executions` holds the segments'
# sum so far, and this segment runs for the rest.
job_log() {  # <work dir> <job number>
  if (($2 == 1)); then echo "$1/log"; else echo "$1/log.$2"; fi
}
fuzz_one() {
  local harness="$1" work="$build/work/$1"
  trap '' TERM  # the fuzzer below ends the segment; this shell records it
  trap 'true' INT
  local run_limit=("${limit[@]}") before=0
  if [[ $resume -eq 1 && -d "$work/corpus" ]]; then
    before="$(cat "$work/executions" 2>/dev/null || echo 0)"
    rm -f "$work/rc"
  else
    rm -rf "$work"
    mkdir -p "$work/corpus"
    cp -r "tests/fuzz/corpus/$harness/." "$work/corpus/"
  fi
  if [[ $resume -eq 1 ]]; then
    if ((before >= runs)); then
      echo "complete" >"$work/rc"
      return 0
    fi
    run_limit=(-runs=$((runs - before)))
  fi
  # The commit the segment's build came from: the one checked out now, at its start.
  local started=$SECONDS rc=0 commit
  commit="$(git -C "$repo" rev-parse --short HEAD)"
  # J processes share the runs left; job 1 logs to work/log, job k to work/log.k.
  local each=("${run_limit[@]}") pids=() k
  if ((jobs > 1)); then
    local left="${run_limit[0]#-runs=}"
    each=(-runs=$(((left + jobs - 1) / jobs)))
  fi
  rm -f "$work"/log.*
  for ((k = 1; k <= jobs; k++)); do
    "$build/tests/fuzz/fuzz_$harness" "${common[@]}" $(dict_args "$harness") -max_len="$(max_len "$harness")" \
      "${each[@]}" -print_final_stats=1 -artifact_prefix="$work/" "$work/corpus" \
      >"$(job_log "$work" "$k")" 2>&1 &
    pids+=("$!")
  done
  # A finding in one job stops the others (SIGINT: they print their counts).
  # A trapped SIGINT ends `wait` early with no pid: wait again.
  local left_pids=("${pids[@]}") ended job_rc
  while ((${#left_pids[@]} > 0)); do
    ended=""
    wait -n -p ended "${left_pids[@]}" && job_rc=0 || job_rc=$?
    [[ -n "$ended" ]] || continue
    for k in "${!left_pids[@]}"; do [[ "${left_pids[$k]}" == "$ended" ]] && unset "left_pids[$k]"; done
    left_pids=("${left_pids[@]}")
    if ((job_rc != 0 && job_rc != 72)); then
      ((rc == 0 || rc == 72)) && rc=$job_rc
      kill -INT "${left_pids[@]}" 2>/dev/null || true
    elif ((job_rc == 72 && rc == 0)); then
      rc=72
    fi
  done
  echo $((SECONDS - started)) >"$work/seconds"
  local ran=0 n
  for ((k = 1; k <= jobs; k++)); do
    n="$(sed -n 's/^stat::number_of_executed_units: *//p' "$(job_log "$work" "$k")")"
    ran=$((ran + ${n:-0}))
  done
  echo "$ran" >"$work/ran"
  if [[ $resume -eq 1 ]]; then
    echo $((before + ran)) >"$work/executions"
    local processes=""
    ((jobs > 1)) && processes=", $jobs processes"
    printf '%s %s s, %s runs, exit %s, %s%s\n' "$(date -u +%FT%TZ)" "$(cat "$work/seconds")" "$ran" "$rc" \
      "$commit" "$processes" >>"$work/segments"
  fi
  echo "$rc" >"$work/rc"
  return "$rc"
}

report() {  # <harness> <exit status>
  local harness="$1" work="$build/work/$1" found
  found="$(find "$work" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | head -1)"
  if [[ "$2" == complete ]]; then
    echo "fuzz_$harness: already $(cat "$work/executions") of $runs runs, over $(wc -l <"$work/segments") segment(s)"
    return
  fi
  # 72: libFuzzer's exit status after SIGINT, which ends a resumable segment.
  if [[ $resume -eq 1 && "$2" -eq 72 && -z "$found" ]] && grep -q 'libFuzzer: run interrupted' "$work/log"; then
    echo "fuzz_$harness: segment stopped after $(tail -1 "$work/segments" | cut -d' ' -f4) runs" \
      "in $(cat "$work/seconds")s; $(cat "$work/executions") of $runs in all"
    return
  fi
  if [[ "$2" -ne 0 || -n "$found" ]]; then
    local logs=("$work"/log*) with
    with="$(grep -lE 'ERROR|runtime error|Timeout|out-of-memory' "${logs[@]}" | tr '\n' ' ' || true)"
    with="${with% }"
    echo "FINDING: fuzz_$harness: ${found:-no input file written} (log: ${with:-$work/log})"
    grep -hE 'ERROR|FUZZ FINDING|runtime error|==[0-9]+==' "${logs[@]}" | head -5 || true
    status=1
    return
  fi
  local done_line ran
  done_line="$(grep -E '^#[0-9]+[[:space:]]+DONE' "$work/log" | tail -1)"
  ran="$(cat "$work/ran" 2>/dev/null)"
  if [[ $resume -eq 1 ]]; then
    echo "fuzz_$harness: $(cat "$work/executions") of $runs runs in all, over $(wc -l <"$work/segments") segment(s);" \
      "this one ${done_line#*DONE   }"
  else
    echo "fuzz_$harness: ${ran:-?} runs in $(cat "$work/seconds")s; ${done_line#*DONE   }"
  fi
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
    # A trapped signal ends `wait` early: wait until the harness has ended.
    while kill -0 "${pids[$j]}" 2>/dev/null; do wait "${pids[$j]}" || true; done
    report "${batch[$j]}" "$(cat "$build/work/${batch[$j]}/rc" 2>/dev/null || echo 1)"
  done
  [[ $interrupted -eq 1 ]] && break
done
if [[ $status -ne 0 ]]; then
  echo "== fuzz: findings (copy the input under tests/fuzz/regressions/<harness>/ once fixed)"
else
  echo "== fuzz: clean"
fi
exit "$status"
