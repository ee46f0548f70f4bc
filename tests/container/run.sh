#!/usr/bin/env bash
# The containerised integration test: builds docker/Dockerfile into an image with
# podman, starts mirsplan-server inside that image on a free loopback port, and
# runs the HTTP integration tests (tests/integration) against it.
#
# No Docker engine runs on these machines and no image registry is reachable, so:
#  - podman, buildah and debootstrap come from Debian's archive (installed if missing);
#  - the base image docker.io/library/debian:bookworm-slim is made locally with
#    debootstrap, once, and reused from podman's store on later runs;
#  - the image is built with --format docker (the OCI format drops HEALTHCHECK),
#    --isolation chroot and --network host;
#  - `podman run` cannot work here (setrlimit is not permitted), so the server runs
#    in a buildah working container: buildah from + buildah run --isolation chroot.
#
# Self-contained and idempotent; cleans up its container on exit.
# Environment:
#   MIRSPLAN_IMAGE           tag to build (default localhost/mirsplan:test)
#   MIRSPLAN_DEBIAN_MIRROR   debootstrap mirror (default http://deb.debian.org/debian)
#   MIRSPLAN_REBUILD_BASE=1  make the base image again even if it exists
#   MIRSPLAN_NO_CACHE=1      build every layer again (podman build --no-cache)
#   MIRSPLAN_KEEP_CONTAINER=1  leave the working container (and its server log) behind
set -euo pipefail
cd "$(dirname "$0")/../.."

IMAGE=${MIRSPLAN_IMAGE:-localhost/mirsplan:test}
BASE=docker.io/library/debian:bookworm-slim
MIRROR=${MIRSPLAN_DEBIAN_MIRROR:-http://deb.debian.org/debian}
PY=/usr/bin/python3

T0=$SECONDS
step_start=$SECONDS
timings=()
log() { printf '[container-test %s] %s\n' "$(date +%H:%M:%S)" "$*"; }
step() { step_start=$SECONDS; log "== $*"; }
done_step() {
  local d=$((SECONDS - step_start))
  timings+=("$(printf '%-28s %4ds' "$1" "$d")")
  log "   done: $1 (${d}s)"
}
die() { log "FAILED: $*"; exit 1; }

ctr=""
server_pid=""   # the `buildah run` process
server_log=""
# buildah run does not pass SIGTERM on (it kills its child), but with chroot isolation
# the server is an ordinary process on this host, a few levels below buildah run
# (buildah-chroot-runtime, buildah-chroot-exec): signal it there.
server_proc() {
  "$PY" - "$1" <<'PYEOF'
import os, sys
kids = {}
for d in os.listdir("/proc"):
    if d.isdigit():
        try:
            with open(f"/proc/{d}/stat") as f:
                st = f.read()
        except OSError:
            continue
        comm = st[st.index("(") + 1:st.rindex(")")]
        ppid = int(st[st.rindex(")") + 2:].split()[1])
        kids.setdefault(ppid, []).append((int(d), comm))
todo = [int(sys.argv[1])]
while todo:
    for pid, comm in kids.get(todo.pop(), []):
        if comm == "mirsplan-server":
            print(pid); sys.exit(0)
        todo.append(pid)
sys.exit(1)
PYEOF
}
stop_server() {  # SIGTERM to the server itself; buildah run then exits with its status
  local p
  if p=$(server_proc "$server_pid"); then kill -TERM "$p" 2>/dev/null; else kill -TERM "$server_pid" 2>/dev/null; fi
}
workdir=$(mktemp -d /var/tmp/mirsplan-container-test.XXXXXX)
cleanup() {
  local rc=$?
  set +e
  if [ -n "$server_pid" ] && kill -0 "$server_pid" 2>/dev/null; then
    log "stopping the server (buildah run pid $server_pid)"
    stop_server
    for _ in $(seq 1 150); do kill -0 "$server_pid" 2>/dev/null || break; sleep 0.1; done
    kill -0 "$server_pid" 2>/dev/null && { log "server did not stop in 15 s: SIGKILL"; kill -KILL "$server_pid"; }
    wait "$server_pid" 2>/dev/null
  fi
  if [ -n "$ctr" ]; then
    if [ "${MIRSPLAN_KEEP_CONTAINER:-0}" = 1 ]; then
      log "keeping container $ctr"
    else
      buildah rm "$ctr" >/dev/null 2>&1 && log "removed container $ctr"
    fi
  fi
  if [ $rc -ne 0 ] && [ -n "$server_log" ] && [ -s "$server_log" ]; then
    log "server log $(basename "$server_log") (last 40 lines):"; tail -n 40 "$server_log" | sed 's/^/    /'
  fi
  if [ "${MIRSPLAN_KEEP_CONTAINER:-0}" = 1 ]; then log "logs kept in $workdir"; else rm -rf "$workdir"; fi
  if [ ${#timings[@]} -gt 0 ]; then
    log "timings:"; printf '    %s\n' "${timings[@]}"
  fi
  log "total $((SECONDS - T0))s, exit $rc"
  exit $rc
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# ---- 1. tools ---------------------------------------------------------------------
step "tools: podman, buildah, debootstrap, test dependencies"
missing=()
for p in podman buildah debootstrap; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  as_root=()
  [ "$(id -u)" -eq 0 ] || as_root=(sudo)
  log "installing: ${missing[*]}"
  "${as_root[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
fi
# The integration tests' own needs (python3 with jsonschema and yaml) come from the
# project's install script, which does nothing when everything is there.
bash docker/install-deps.sh
[ -x "$PY" ] || die "$PY is needed to run the integration tests"
log "   $(podman --version), $(buildah --version | cut -d' ' -f1-3)"
done_step "tools"

# ---- 2. base image ----------------------------------------------------------------
step "base image $BASE"
if [ "${MIRSPLAN_REBUILD_BASE:-0}" != 1 ] && podman image exists "$BASE"; then
  log "   present in podman's store, reused"
else
  old_base=$(podman image inspect --format '{{.Id}}' "$BASE" 2>/dev/null || true)
  rootfs="$workdir/rootfs"
  log "   debootstrap --variant=minbase bookworm from $MIRROR (about a minute)"
  debootstrap --variant=minbase bookworm "$rootfs" "$MIRROR" > "$workdir/debootstrap.log" 2>&1 \
    || { tail -n 20 "$workdir/debootstrap.log"; die "debootstrap failed"; }
  # Trimmed like the official slim image: dpkg keeps no docs, man pages or locales
  # (copyright files stay), apt keeps no .debs or package caches, no host leftovers.
  cat > "$rootfs/etc/dpkg/dpkg.cfg.d/docker-slim" <<'CFG'
path-exclude /usr/share/doc/*
path-include /usr/share/doc/*/copyright
path-exclude /usr/share/man/*
path-exclude /usr/share/groff/*
path-exclude /usr/share/info/*
path-exclude /usr/share/lintian/*
path-exclude /usr/share/linda/*
path-exclude /usr/share/locale/*
path-include /usr/share/locale/locale.alias
CFG
  cat > "$rootfs/etc/apt/apt.conf.d/docker-clean" <<'CFG'
DPkg::Post-Invoke { "rm -f /var/cache/apt/archives/*.deb /var/cache/apt/archives/partial/*.deb /var/cache/apt/*.bin || true"; };
APT::Update::Post-Invoke { "rm -f /var/cache/apt/archives/*.deb /var/cache/apt/archives/partial/*.deb /var/cache/apt/*.bin || true"; };
Dir::Cache::pkgcache "";
Dir::Cache::srcpkgcache "";
CFG
  printf 'Acquire::GzipIndexes "true";\n' > "$rootfs/etc/apt/apt.conf.d/docker-gzip-indexes"
  printf 'APT::AutoRemove::SuggestsImportant "false";\n' > "$rootfs/etc/apt/apt.conf.d/docker-autoremove-suggests"
  find "$rootfs/usr/share/doc" -mindepth 1 -not -name copyright -not -type d -delete
  find "$rootfs/usr/share/doc" -mindepth 1 -type d -empty -delete
  rm -rf "$rootfs"/usr/share/man/* "$rootfs"/usr/share/info/* "$rootfs"/usr/share/lintian/* \
         "$rootfs"/usr/share/locale/* "$rootfs"/var/cache/apt/archives/*.deb "$rootfs"/var/cache/apt/*.bin \
         "$rootfs"/var/lib/apt/lists/* "$rootfs"/var/log/* "$rootfs"/tmp/* "$rootfs"/var/tmp/*
  : > "$rootfs/etc/resolv.conf"
  printf 'debian\n' > "$rootfs/etc/hostname"
  tar -C "$rootfs" --numeric-owner -c . \
    | podman import --change 'CMD ["bash"]' - "$BASE" > /dev/null
  rm -rf "$rootfs"
  [ -z "$old_base" ] || podman rmi "$old_base" > /dev/null 2>&1 || true
  log "   imported $(podman image inspect --format '{{.Id}}' "$BASE" | cut -c1-12)" \
      "($(podman image inspect --format '{{.Size}}' "$BASE" | awk '{printf "%.0f MB", $1/1e6}'))"
fi
done_step "base image"

# ---- 3. build ---------------------------------------------------------------------
step "podman build -f docker/Dockerfile -t $IMAGE"
old_id=$(podman image inspect --format '{{.Id}}' "$IMAGE" 2>/dev/null || true)
log "   full build log: $workdir/build.log (printed on failure)"
stamp() { while IFS= read -r line; do printf '%s %s\n' "$(date +%H:%M:%S)" "$line"; done; }
build_flags=()
[ "${MIRSPLAN_NO_CACHE:-0}" != 1 ] || build_flags=(--no-cache)
# npm in the build stage fetches the web UI's packages over HTTPS: give it the
# CA bundle this machine's own npm trusts (a TLS-intercepting egress proxy's CA
# is in it here), as the build secret the Dockerfile reads.
ca_bundle=${NODE_EXTRA_CA_CERTS:-/etc/ssl/certs/ca-certificates.crt}
[ ! -f "$ca_bundle" ] || build_flags+=(--secret "id=npm_ca,src=$ca_bundle")
if ! podman build --format docker --isolation chroot --network host --pull=never "${build_flags[@]}" \
       -f docker/Dockerfile -t "$IMAGE" . 2>&1 | stamp > "$workdir/build.log"; then
  tail -n 60 "$workdir/build.log" | sed 's/^/    /'
  die "podman build failed"
fi
grep -E 'STEP [0-9]+/[0-9]+: |Using cache|[0-9] runtime packages:' "$workdir/build.log" \
  | cut -c1-150 | sed 's/^/    /' || true
new_id=$(podman image inspect --format '{{.Id}}' "$IMAGE")
# The image this tag pointed at before, if nothing else uses it now.
if [ -n "$old_id" ] && [ "$old_id" != "$new_id" ]; then
  podman rmi "$old_id" > /dev/null 2>&1 || true
fi
log "   $IMAGE = ${new_id:0:12} ($(podman image inspect --format '{{.Size}}' "$IMAGE" | awk '{printf "%.0f MB", $1/1e6}'))"
done_step "podman build"

# ---- 4. image configuration -------------------------------------------------------
step "image configuration"
cfg=$(podman image inspect "$IMAGE")
IMAGE_CFG=$cfg "$PY" - <<'EOF' || die "image configuration is not as docker/Dockerfile says"
import json, os, sys
img = json.loads(os.environ["IMAGE_CFG"])[0]
cfg = img.get("Config") or {}
hc = img.get("Healthcheck") or cfg.get("Healthcheck") or {}
checks = {
    "HEALTHCHECK on /healthz": "/healthz" in " ".join(hc.get("Test") or []),
    "USER mirsplan": cfg.get("User") == "mirsplan",
    "EXPOSE 8080/tcp": "8080/tcp" in (cfg.get("ExposedPorts") or {}),
    "VOLUME /data": "/data" in (cfg.get("Volumes") or {}),
    "ENTRYPOINT mirsplan-server": (cfg.get("Entrypoint") or [])[:1] == ["mirsplan-server"],
    "ENV MIRSPLAN_HOST=0.0.0.0": "MIRSPLAN_HOST=0.0.0.0" in (cfg.get("Env") or []),
    "ENV MIRSPLAN_DATA_DIR=/data": "MIRSPLAN_DATA_DIR=/data" in (cfg.get("Env") or []),
}
for name, ok in checks.items():
    print(f"    {'ok  ' if ok else 'FAIL'} {name}")
print("    healthcheck:", json.dumps(hc))
sys.exit(0 if all(checks.values()) else 1)
EOF
done_step "image configuration"

# ---- 5. server inside the image ---------------------------------------------------
free_port() { "$PY" -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
# start_server LOG URL BUILDAH-RUN-ARGS...: starts `buildah run` in the background, waits for /healthz.
start_server() {
  local out=$1 url=$2; shift 2
  buildah run --isolation chroot --network host "$@" > "$out" 2>&1 &
  server_pid=$!
  log "   buildah run pid $server_pid, waiting for $url/healthz"
  for _ in $(seq 1 300); do
    if ! kill -0 "$server_pid" 2>/dev/null; then
      local rc=0; wait "$server_pid" || rc=$?
      server_pid=""; server_log=$out; die "the server exited ($rc) before it was healthy"
    fi
    if "$PY" -c 'import sys, urllib.request as u; sys.exit(0 if u.urlopen(sys.argv[1], timeout=1).status == 200 else 1)' \
         "$url/healthz" 2>/dev/null; then
      log "   healthy: $(grep -m1 'listening on' "$out" || head -n1 "$out")"; return 0
    fi
    sleep 0.1
  done
  server_log=$out; die "no 200 from $url/healthz within 30 s"
}
# stop_server_checked: SIGTERM to mirsplan-server, which must exit 0 within 20 s.
stop_server_checked() {
  local p rc
  p=$(server_proc "$server_pid") || die "no mirsplan-server process below buildah run (pid $server_pid)"
  log "   kill -TERM $p (mirsplan-server)"
  kill -TERM "$p"
  for _ in $(seq 1 200); do kill -0 "$server_pid" 2>/dev/null || break; sleep 0.1; done
  kill -0 "$server_pid" 2>/dev/null && die "the server did not exit within 20 s of SIGTERM"
  rc=0; wait "$server_pid" || rc=$?
  server_pid=""
  [ $rc -eq 0 ] || die "the server exited $rc after SIGTERM (expected 0)"
  log "   exited 0"
}

step "start mirsplan-server in a buildah container"
ctr=$(buildah from --pull-never --name "mirsplan-test-$$" "$IMAGE")
log "   container $ctr"
# shellcheck disable=SC2016  # expanded inside the container
who=$(buildah run --isolation chroot --network host "$ctr" -- \
        bash -c 'printf "%s uid=%s" "$(id -un)" "$(id -u)"; test -w /data && printf " /data writable"')
log "   inside: $who"
[[ $who == "mirsplan uid=10001 /data writable" ]] || die "expected user mirsplan (uid 10001) with a writable /data"
PORT=$(free_port)
base_url="http://127.0.0.1:$PORT"
server_log="$workdir/server.log"
start_server "$server_log" "$base_url" "$ctr" -- \
  mirsplan-server --port "$PORT" --host 127.0.0.1 --data-dir /tmp/data
# The image's own HEALTHCHECK command, run in the container against the live server.
hc_cmd=$(IMAGE_CFG=$cfg "$PY" -c 'import json, os
t = (json.loads(os.environ["IMAGE_CFG"])[0].get("Healthcheck") or {}).get("Test") or []
print(t[1] if len(t) == 2 and t[0] == "CMD-SHELL" else "")')
[ -n "$hc_cmd" ] || die "the image has no CMD-SHELL HEALTHCHECK"
buildah run --isolation chroot --network host --env MIRSPLAN_PORT="$PORT" "$ctr" -- sh -c "$hc_cmd" \
  || die "the image's HEALTHCHECK command failed against the running server"
log "   the image's HEALTHCHECK command passes"
done_step "server start"

# ---- 6. integration tests ---------------------------------------------------------
step "integration tests against $base_url"
[ -d tests/integration ] || die "tests/integration is missing"
test_rc=0
# ServiceTest is the class that drives a server it did not start; the others
# restart, kill or reconfigure their own, which the host run covers.
(cd tests/integration && MIRSPLAN_BASE_URL=$base_url PYTHONDONTWRITEBYTECODE=1 \
  "$PY" -m unittest -v test_server.ServiceTest) || test_rc=$?
done_step "integration tests"
[ $test_rc -eq 0 ] || die "integration tests failed (exit $test_rc)"

# ---- 7. graceful stop -------------------------------------------------------------
step "SIGTERM the server"
stop_server_checked
done_step "graceful stop"

# ---- 8. the image's defaults: no flags, the store in the /data volume -------------
step "image defaults (ENV, /data)"
PORT2=$(free_port)
# Only the address is overridden (MIRSPLAN_HOST=0.0.0.0 would listen on every interface
# of this host: --network host); the data dir comes from the image's ENV.
server_log="$workdir/server-defaults.log"
start_server "$server_log" "http://127.0.0.1:$PORT2" \
  --env MIRSPLAN_HOST=127.0.0.1 --env MIRSPLAN_PORT="$PORT2" "$ctr" -- mirsplan-server
ready=$("$PY" -c 'import sys, urllib.request as u, urllib.error as e
try: print(u.urlopen(sys.argv[1], timeout=5).status)
except e.HTTPError as x: print(x.code)' "http://127.0.0.1:$PORT2/readyz")
[ "$ready" = 200 ] || die "GET /readyz answered $ready (expected 200)"
log "   /readyz 200"
# The web UI comes with the image: / is its page, and the script it names loads.
"$PY" - "http://127.0.0.1:$PORT2" <<'EOF' || die "the image does not serve the web UI at /"
import re, sys, urllib.request as u
base = sys.argv[1]
page = u.urlopen(base + "/", timeout=5)
html = page.read().decode()
assert page.headers["Content-Type"].startswith("text/html"), page.headers["Content-Type"]
script = re.search(r'<script[^>]+src="\.?(/?assets/[^"]+\.js)"', html)
assert script, "no assets/*.js script in the page"
path = "/" + script.group(1).lstrip("/")
js = u.urlopen(base + path, timeout=5)
assert js.headers["Content-Type"].startswith("text/javascript"), js.headers["Content-Type"]
assert "immutable" in js.headers["Cache-Control"], js.headers["Cache-Control"]
print("    / is the web UI; %s loads (%d bytes)" % (path, len(js.read())))
EOF
stop_server_checked
files=$(buildah run --isolation chroot --network host "$ctr" -- ls -A /data | tr '\n' ' ')
[ -n "$files" ] || die "the server wrote nothing to /data (MIRSPLAN_DATA_DIR)"
log "   /data holds: $files"
done_step "image defaults"
log "PASSED"
