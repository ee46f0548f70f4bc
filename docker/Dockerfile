# mirsplan-server image: build with the same install script as the README, run slim.
#
#   docker build -f docker/Dockerfile -t mirsplan .          (from the repository root)
#   podman build --format docker -f docker/Dockerfile -t mirsplan .
#       (--format docker: the OCI default format has no HEALTHCHECK and drops it)
#   docker run -p 8080:8080 -v mirsplan-data:/data mirsplan [--workers 2 ...]
#
# or `docker compose -f docker/compose.yaml up`. tests/container/run.sh builds it with
# podman and runs the HTTP integration tests against the server inside it.

# ---- build stage ----------------------------------------------------------------
FROM debian:bookworm-slim AS build
ARG DEBIAN_FRONTEND=noninteractive
WORKDIR /src

# The dependencies first, on their own layer: a source change does not reinstall them.
# MIRSPLAN_NO_TEST_DEPS=1: no GoogleTest, Benchmark or Python (the tests are not built).
COPY docker/install-deps.sh docker/install-deps.sh
RUN MIRSPLAN_NO_TEST_DEPS=1 bash docker/install-deps.sh \
 && rm -rf /var/lib/apt/lists/* /var/cache/apt/*.bin

# The web UI's npm packages on their own layer too (a source change does not
# fetch them again). Behind a TLS-intercepting proxy, hand its CA bundle in as
# the build secret npm_ca (tests/container/run.sh does):
#   podman build --secret id=npm_ca,src=/etc/ssl/certs/ca-certificates.crt ...
COPY clients/web/package.json clients/web/package-lock.json clients/web/
RUN --mount=type=secret,id=npm_ca \
    if [ -f /run/secrets/npm_ca ]; then export NODE_EXTRA_CA_CERTS=/run/secrets/npm_ca; fi \
 && cd clients/web && npm ci --no-audit --no-fund --loglevel=error

COPY . .
# The programs go to /usr/local/bin and the web UI to /usr/local/share/mirsplan/web
# through the project's own install rules (component Runtime), the same rules
# `cmake --install` uses everywhere. The UI is built here with npm (packages from
# the committed lockfile); the runtime stage needs no Node. The compiler cache
# is a build cache mount: a rebuild after a source change recompiles only what
# changed (the top CMakeLists.txt compiles through ccache).
RUN --mount=type=secret,id=npm_ca --mount=type=cache,target=/root/.cache/ccache \
    if [ -f /run/secrets/npm_ca ]; then export NODE_EXTRA_CA_CERTS=/run/secrets/npm_ca; fi \
 && cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DMIRSPLAN_BUILD_TESTS=OFF \
 && cmake --build build -j"$(nproc)" --target mirsplan-server mirsplan mirsplan_web \
 && cmake --install build --prefix /usr/local --component Runtime --strip \
 && bash docker/runtime-packages.sh /usr/local/bin/mirsplan-server /usr/local/bin/mirsplan \
      > /usr/local/share/mirsplan-runtime-packages.txt \
 && echo "runtime packages:" $(cat /usr/local/share/mirsplan-runtime-packages.txt)

# ---- runtime stage --------------------------------------------------------------
FROM debian:bookworm-slim
ARG DEBIAN_FRONTEND=noninteractive

# Exactly the packages whose shared libraries the binaries load (ldd in the build
# stage): libccd2, libqhull-r8.0, libsqlite3-0, libspdlog1.10, libfmt9, ... and libc.
COPY --from=build /usr/local/share/mirsplan-runtime-packages.txt /tmp/runtime-packages.txt
RUN apt-get update -qq \
 && xargs -a /tmp/runtime-packages.txt apt-get install -y -qq --no-install-recommends \
 && rm -rf /var/lib/apt/lists/* /var/cache/apt/*.bin /var/cache/apt/archives/*.deb /tmp/runtime-packages.txt

COPY --from=build /usr/local/bin/mirsplan-server /usr/local/bin/mirsplan /usr/local/bin/
COPY --from=build /usr/local/share/mirsplan/web /usr/local/share/mirsplan/web
RUN ! ldd /usr/local/bin/mirsplan-server /usr/local/bin/mirsplan | grep -F 'not found' \
 && mirsplan-server --help > /dev/null && mirsplan --help > /dev/null

RUN groupadd --gid 10001 mirsplan \
 && useradd --uid 10001 --gid 10001 --home-dir /data --no-create-home \
      --shell /usr/sbin/nologin mirsplan \
 && mkdir -p /data && chown mirsplan:mirsplan /data && chmod 0750 /data
VOLUME ["/data"]
WORKDIR /data
USER mirsplan

ENV MIRSPLAN_HOST=0.0.0.0 MIRSPLAN_DATA_DIR=/data
EXPOSE 8080
STOPSIGNAL SIGTERM
# No curl in the slim image: bash's /dev/tcp sends the request; healthy when the
# status line says 200. Follows MIRSPLAN_PORT when it is set.
HEALTHCHECK --interval=10s --timeout=3s --start-period=10s --retries=3 \
  CMD bash -c 'exec 3<>"/dev/tcp/127.0.0.1/${MIRSPLAN_PORT:-8080}" && printf "GET /healthz HTTP/1.0\r\nHost: localhost\r\n\r\n" >&3 && IFS= read -r status <&3 && [[ $status == HTTP/1.?" 200"* ]]'

ENTRYPOINT ["mirsplan-server"]
