#!/usr/bin/env bash
# The Python client installed as Python users install it: `pip install
# clients/python` into a fresh venv, then the client's whole test suite
# (test_python_client.py) against the installed package, not the source tree.
# Usage: tests/integration/python_client_installed.sh   (MIRSPLAN_SERVER: the server binary)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/mirsplan-pip.XXXXXX")
trap 'rm -rf "$work"' EXIT

# Debian's python3 with its jsonschema and yaml, which the suite's helpers use;
# the client itself needs nothing beyond the standard library.
/usr/bin/python3 -m venv --system-site-packages "$work/venv"
# pip builds in the folder it is given: a copy keeps the checkout clean. This
# machine reaches no package index, so Debian's wheels of setuptools and wheel
# (python3-setuptools-whl, python3-wheel-whl) stand in for it.
cp -r "$repo/clients/python" "$work/source"
"$work/venv/bin/pip" install --quiet --no-index --find-links /usr/share/python-wheels "$work/source"
rm -rf "$work/source"

cd "$work"
MIRSPLAN_CLIENT_INSTALLED="$work/venv" "$work/venv/bin/python" -m unittest discover -s "$here" \
  -p test_python_client.py -v
