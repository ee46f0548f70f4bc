# mirsplan-server as a service, with its SQLite store on a named volume.
#
#   docker compose -f docker/compose.yaml up -d --build
#   curl -s http://127.0.0.1:8080/healthz
#
# The image's HEALTHCHECK (GET /healthz) applies as it is. The port is published on
# the host's loopback only; set MIRSPLAN_PUBLISH=8080 (or 0.0.0.0:8080) to expose it,
# and then give the server an --auth-token-file (see the commented lines below).
name: mirsplan

services:
  mirsplan:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    image: mirsplan:latest
    ports:
      - "${MIRSPLAN_PUBLISH:-127.0.0.1:8080}:8080"
    environment:
      MIRSPLAN_HOST: 0.0.0.0
      MIRSPLAN_PORT: "8080"
      MIRSPLAN_DATA_DIR: /data
      MIRSPLAN_LOG_FORMAT: json
      # MIRSPLAN_WORKERS: "2"
      # MIRSPLAN_AUTH_TOKEN_FILE: /run/secrets/mirsplan-tokens
    volumes:
      - mirsplan-data:/data
    # secrets: [mirsplan-tokens]
    restart: unless-stopped
    # SIGTERM lets running plans finish within --shutdown-grace-seconds (10 s by default);
    # give it that long and a little more before the kill.
    stop_signal: SIGTERM
    stop_grace_period: 15s

volumes:
  mirsplan-data: {}

# secrets:
#   mirsplan-tokens:
#     file: ./tokens.txt      # one token a line
