#!/usr/bin/env bash
# Every C++ file of the project follows .clang-format (clang-format 14, as
# Debian bookworm ships it). Fails with the list of files that do not;
# `bash tests/check_format.sh --fix` rewrites them in place.
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.h' '*.cpp' 2>/dev/null || find core api server clients tests -name '*.h' -o -name '*.cpp')
if [[ ${1:-} == --fix ]]; then
  clang-format -i "${files[@]}"
  exit 0
fi
bad=()
for f in "${files[@]}"; do
  clang-format --dry-run --Werror "$f" > /dev/null 2>&1 || bad+=("$f")
done
if (( ${#bad[@]} )); then
  printf 'not formatted (run bash tests/check_format.sh --fix):\n' >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "format: ${#files[@]} files follow .clang-format"
