#!/usr/bin/env bash
# Prints, one a line, the Debian packages that provide the shared libraries the
# given ELF binaries load (as ldd resolves them). The Dockerfile's build stage
# runs it on the built binaries, and the runtime stage installs exactly that list.
#   bash docker/runtime-packages.sh build/server/mirsplan-server build/clients/cli/mirsplan
set -euo pipefail
[ $# -gt 0 ] || { echo "usage: $0 BINARY..." >&2; exit 2; }

owner() {  # the package that ships file $1, trying the /usr-merged spellings too
  local f=$1 alt real
  case $f in /usr/*) alt=${f#/usr} ;; *) alt=/usr$f ;; esac
  real=$(readlink -f "$f")
  for p in "$f" "$alt" "$real"; do
    dpkg-query -S "$p" 2>/dev/null | head -n1 | cut -d: -f1 && return 0
  done
  return 1
}

libs=$(ldd "$@" | awk '/=> \// { print $3 } /^[[:space:]]*\/[^ ]*ld-linux/ { print $1 }' | sort -u)
if ldd "$@" | grep -F 'not found' >&2; then
  echo "runtime-packages: unresolved libraries (above)" >&2; exit 1
fi
for l in $libs; do
  owner "$l" || { echo "runtime-packages: no package owns $l" >&2; exit 1; }
done | sort -u
