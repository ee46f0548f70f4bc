# mirsplan-server as three replicas over one PostgreSQL, behind haproxy.
#
#   export MIRSPLAN_DB_PASSWORD='something long'      # read on PostgreSQL's first start
#   docker compose -f docker/compose.yaml up -d --build
#   curl -s http://127.0.0.1:8080/readyz               # through haproxy, any replica
#   curl -s http://127.0.0.1:8404/                     # haproxy's stats page
#
# PostgreSQL holds the scenes, plans and the plan queue; each replica migrates the
# schema on start (safe when they start together) and any replica answers any
# request, so haproxy (haproxy.cfg) balances round robin without stickiness and
# drops a replica whose /readyz says 503. Only haproxy is published, on the host's
# loopback; set MIRSPLAN_PUBLISH=8080 (or 0.0.0.0:8080) to expose it, and then
# give the servers an --auth-token-file (see the commented lines below).
#
# A fourth replica: copy the mirsplan-3 block as mirsplan-4 (its name twice), add
# `server mirsplan-4 mirsplan-4:8080` to haproxy.cfg, then `up -d` again (haproxy
# reads its file on start: `docker compose -f docker/compose.yaml restart haproxy`).
# Each replica keeps 17 database connections; max_connections=200 below leaves
# room for about ten.
name: mirsplan

# What every replica shares (YAML anchors; the services below merge it in).
x-mirsplan-env: &mirsplan-env
  MIRSPLAN_HOST: 0.0.0.0
  MIRSPLAN_PORT: "8080"
  # The password comes from PGPASSWORD (libpq reads it), so it needs no escaping in the URL.
  MIRSPLAN_DATABASE: postgresql://mirsplan@postgres:5432/mirsplan
  PGPASSWORD: ${MIRSPLAN_DB_PASSWORD:-mirsplan-insecure-default}
  MIRSPLAN_LOG_FORMAT: json
  # MIRSPLAN_WORKERS: "2"
  # MIRSPLAN_LEASE_SECONDS: "30"
  # MIRSPLAN_AUTH_TOKEN_FILE: /run/secrets/mirsplan-tokens

x-mirsplan: &mirsplan
  # Every replica names the build, so `up` builds the image once (the others hit
  # the cache) instead of trying to pull mirsplan:latest from a registry.
  build:
    context: ..
    dockerfile: docker/Dockerfile
  image: mirsplan:latest
  depends_on:
    postgres:
      condition: service_healthy
  # The image's HEALTHCHECK (GET /healthz) applies as it is. Its /data volume is
  # unused with a database (`down -v` removes the empty anonymous volumes).
  # secrets: [mirsplan-tokens]
  restart: unless-stopped
  # SIGTERM: /readyz turns 503 (haproxy stops sending within 2-4 s), queued plans
  # stay for the other replicas, running ones get --shutdown-grace-seconds (10 s)
  # and are then cancelled with their best-so-far result. Raise both together to
  # let longer plans finish on a restart.
  stop_signal: SIGTERM
  stop_grace_period: 15s

services:
  postgres:
    image: postgres:15
    environment:
      POSTGRES_USER: mirsplan
      POSTGRES_DB: mirsplan
      # CHANGE ME: the default is for a try on a laptop; set MIRSPLAN_DB_PASSWORD.
      # Used when the volume is first initialised only; later changes need ALTER ROLE.
      POSTGRES_PASSWORD: ${MIRSPLAN_DB_PASSWORD:-mirsplan-insecure-default}
    command: ["postgres", "-c", "max_connections=200"]
    volumes:
      - postgres-data:/var/lib/postgresql/data
    # Not published: `docker compose -f docker/compose.yaml exec postgres psql -U mirsplan`.
    healthcheck:
      # Over TCP: the image's first-start init server listens on the socket only,
      # so this stays unready until the real server is up.
      test: ["CMD", "pg_isready", "-h", "127.0.0.1", "-U", "mirsplan", "-d", "mirsplan"]
      interval: 5s
      timeout: 3s
      retries: 10
      start_period: 30s
    restart: unless-stopped
    stop_grace_period: 30s

  mirsplan-1:
    <<: *mirsplan
    environment:
      <<: *mirsplan-env
      MIRSPLAN_REPLICA_NAME: mirsplan-1

  mirsplan-2:
    <<: *mirsplan
    environment:
      <<: *mirsplan-env
      MIRSPLAN_REPLICA_NAME: mirsplan-2

  mirsplan-3:
    <<: *mirsplan
    environment:
      <<: *mirsplan-env
      MIRSPLAN_REPLICA_NAME: mirsplan-3

  # mirsplan-4:
  #   <<: *mirsplan
  #   environment:
  #     <<: *mirsplan-env
  #     MIRSPLAN_REPLICA_NAME: mirsplan-4

  haproxy:
    image: haproxy:2.6
    volumes:
      - ./haproxy.cfg:/usr/local/etc/haproxy/haproxy.cfg:ro
    ports:
      - "${MIRSPLAN_PUBLISH:-127.0.0.1:8080}:8080"
      - "${MIRSPLAN_STATS_PUBLISH:-127.0.0.1:8404}:8404"
    # Started after the replicas, not after their health: haproxy's own checks
    # decide which replica gets traffic, and it starts even when a name does not resolve.
    depends_on: [mirsplan-1, mirsplan-2, mirsplan-3]
    healthcheck:
      # No curl in the image: bash's /dev/tcp asks haproxy's monitor-uri.
      test: ["CMD", "bash", "-c", "exec 3<>/dev/tcp/127.0.0.1/8080 && printf 'GET /haproxy-healthz HTTP/1.0\\r\\n\\r\\n' >&3 && IFS= read -r status <&3 && [[ $$status == HTTP/1.?' 200'* ]]"]
      interval: 10s
      timeout: 3s
      retries: 3
    restart: unless-stopped
    # The image stops haproxy with SIGUSR1 (open requests may end); haproxy.cfg's
    # hard-stop-after 30s caps that, e.g. for an event stream.
    stop_grace_period: 35s

volumes:
  postgres-data: {}

# secrets:
#   mirsplan-tokens:
#     file: ./tokens.txt      # one token a line
