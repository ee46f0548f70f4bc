openapi: 3.1.0
jsonSchemaDialect: https://json-schema.org/draft/2020-12/schema
info:
  title: mirsplan-server
  version: 1.0.0
  summary: Plans the path of a rigid laparoscopic probe through a scene of soft organs.
  description: |
    The HTTP/JSON service around the mirsplan planning core. A client uploads a
    scene (organs as point-cloud parts), then submits plan jobs on it; jobs run
    asynchronously on a worker pool and are followed by polling, by `?wait=`,
    or by the server-sent event stream `/v1/plans/{id}/events`.

    The documents (scene, plan request, evaluate request, result, evaluate
    answer) are the same ones the `mirsplan` command reads and writes; the
    server parses them with the same code, so a file that `mirsplan plan`
    accepts is a body that `POST /v1/plans` accepts (plus `scene_id`).
    Validation collects every error, each with a JSON pointer (RFC 6901).
    Unknown fields, duplicate keys, NaN/Inf/overflowing numbers (such as
    `1e400`), wrong types and wrong lengths are all errors. Lengths are in
    millimetres.

    **Conventions**

    - Bodies are `application/json` unless stated. Request bodies need
      `Content-Type: application/json` (a `charset` parameter is allowed),
      else 415; `POST /v1/scenes:import` takes `multipart/form-data`.
    - Times are RFC 3339 UTC strings with milliseconds,
      e.g. `2026-12-13T07:28:55.123Z`.
    - Ids are 128 random bits: scenes `sc_` + 32 lowercase hex characters,
      plans `pl_` + 32 lowercase hex characters, port searches `ps_` + 32
      lowercase hex characters.
    - Errors are `application/problem+json` (RFC 9457), see the `Problem`
      schema. An unknown path is a 404 problem; a known path with a method it
      does not have is a 405 problem with an `Allow` header listing the
      methods it has (this is a property of every path below and is not
      repeated per operation). `OPTIONS` on a known path answers 204 with
      `Allow`, and needs no token.
    - **CORS.** With `--cors-origin ORIGIN` (repeatable; `*` for any), a
      request whose `Origin` is listed gets `Access-Control-Allow-Origin`
      on every answer (errors included) and `Access-Control-Expose-Headers:
      Location, ETag, Retry-After, X-Request-Id, WWW-Authenticate`; a
      preflight (`OPTIONS` with `Access-Control-Request-Method`) also gets
      `Access-Control-Allow-Methods` (the path's methods),
      `Access-Control-Allow-Headers: Authorization, Content-Type,
      If-None-Match, Last-Event-ID, X-Request-Id` and `Access-Control-Max-Age:
      600`. Without the flag no CORS header is sent.
    - **The web UI.** Every other `GET` outside `/v1` is a file of the
      planning web UI (`/` is its page), served from memory with its content
      type, a strong `ETag` (304 on `If-None-Match`) and `Cache-Control`
      (`assets/*`, whose names carry their content hash: a year,
      `immutable`; the rest: `no-cache`); an unknown file is a 404 problem.
      `--web-root DIR` serves another build, `--no-web` none. The UI uses
      only the routes below.
    - Every response carries `X-Request-Id`: the client's own value when it
      sent a valid one (1 to 128 characters of `[A-Za-z0-9._-]`), otherwise a
      generated one. Problems repeat it in `request_id`.
    - Lists are paginated: `limit` (1..200, default 50) and the opaque
      `page_token` taken from the previous page's `next_page_token`
      (`null` on the last page). Newest first.

    **Authentication.** When the server is started with
    `--auth-token-file FILE`, every `/v1` request needs
    `Authorization: Bearer <token>` with one of the file's tokens, else 401
    with `WWW-Authenticate: Bearer`. The file has one token a line, optionally
    followed by its scope: `write` (the default) allows everything, `read`
    allows GET only (reads and event streams; anything else is 403
    `forbidden`), for a viewing UI. `#` starts a comment line. Logs never
    carry a token; they name it by `tk_` and the first 12 hex digits of its
    SHA-256. Without the flag no authentication is required. `/healthz`, `/readyz`, `/metrics` and `/openapi.yaml` are
    always open.

    **Persistence.** Scenes, plans and the plan queue are kept in a SQLite
    database in `--data-dir` (`:memory:` keeps nothing), or with
    `--database postgresql://…` in PostgreSQL, shared by any number of
    replicas: then any replica answers any request (a scene uploaded to one
    is planned on another; `GET`, `?wait=`, `DELETE` and the event stream of
    a plan work on every replica, whichever runs it). Every scene and every
    finished plan is returned byte for byte as stored, after a restart and
    on every replica. The schema is created and migrated by the server.

    **Re-runs.** A worker claims a queued plan with a lease
    (`--lease-seconds`, 30) that it renews every half second while the plan
    runs. A plan whose lease lapses (its replica died, or stalled longer than
    the lease) is claimed again, by any replica, and run again from the start:
    plans are deterministic, so the result is the same, all but its
    `elapsed_ms`. `attempts` counts the starts. Every write of a running plan
    is fenced by its attempt number, so a replica that lost its lease cannot
    overwrite the attempt that took over. After `--max-attempts` (3) starts a
    plan ends `failed` with `error.reason` `interrupted`. With SQLite the
    same holds across a restart: plans queued or running when the process
    stopped are run again. A `DELETE` reaches the replica running the plan
    within a second. While the database cannot be reached, requests that
    need it answer 503 `store-unavailable` (with `Retry-After`) and change
    nothing; running plans go on and store their end once it is back.

    On SIGTERM/SIGINT the server stops accepting and claiming, gives running
    jobs `--shutdown-grace-seconds`, then cancels them (they end `cancelled`,
    keeping their best-so-far result) and exits 0. Queued plans stay queued,
    for another replica or the next start.

    **Server flags** (each also from the environment as `MIRSPLAN_<UPPER_SNAKE>`,
    flags win): `--host` (127.0.0.1), `--port` (8080; 0 picks a free port),
    `--workers` (the machine's cores), `--queue-limit` (64),
    `--max-plans-per-token` (32 queued or running plans a token, on all
    replicas; 0: no limit),
    `--max-plan-seconds` (600), `--max-wait-seconds` (60),
    `--max-body-bytes` (67108864), `--max-scene-points` (2000000: a scene
    with more surface points is a 422 at `/objects`), `--scene-cache-mb` (a
    quarter of the machine's or container's memory: built scenes past it are
    evicted, least recently used first, and rebuilt from the store on demand),
    `--data-dir` (./data), `--database`
    (a `postgresql://` URL; unset: SQLite in `--data-dir`), `--lease-seconds`
    (30), `--max-attempts` (3), `--replica-name` (host name and process id),
    `--auth-token-file`, `--tls-cert` and `--tls-key` (PEM: serve HTTPS),
    `--log-format` (text|json),
    `--shutdown-grace-seconds` (10), `--web-root` (share/mirsplan/web of the
    install), `--no-web`, `--cors-origin` (repeatable; the variable
    `MIRSPLAN_CORS_ORIGINS` takes a comma-separated list).
  license:
    name: Proprietary
    identifier: LicenseRef-mirsplan
servers:
  - url: http://127.0.0.1:8080
    description: the default listen address
security:
  - {}
  - bearerAuth: []
tags:
  - name: scenes
    description: Uploaded scenes; hulls are built once, at upload.
  - name: plans
    description: Asynchronous planning jobs.
  - name: port-searches
    description: >-
      Asynchronous port placement jobs: every candidate trocar position on
      the wall gets a plan, and the best are ranked. They share the plans'
      queue, workers, limits and lifecycle.
  - name: operations
    description: Health, readiness, metrics and this document.
paths:
  /v1/scenes:
    post:
      tags: [scenes]
      operationId: createScene
      summary: Upload a scene
      description: |
        Parses and validates the scene document and builds the convex hull
        of every part (once; later plans reuse them). Answers 201 with the
        scene's summary and `Location: /v1/scenes/{id}`.
      parameters:
        - $ref: '#/components/parameters/RequestId'
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/SceneDocument'
      responses:
        '201':
          description: The scene was stored.
          headers:
            Location:
              $ref: '#/components/headers/SceneLocation'
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/SceneSummary'
        '400':
          $ref: '#/components/responses/MalformedJson'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/ValidationFailed'
        '503':
          $ref: '#/components/responses/ShuttingDown'
        default:
          $ref: '#/components/responses/UnexpectedProblem'
    get:
      tags: [scenes]
      operationId: listScenes
      summary: List scene summaries, newest first
      parameters:
        - $ref: '#/components/parameters/Limit'
        - $ref: '#/components/parameters/PageToken'
        - $ref: '#/components/parameters/RequestId'
      responses:
        '200':
          description: One page of scene summaries.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/SceneList'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '503':
          $ref: '#/components/responses/ShuttingDown'
        default:
          $ref: '#/components/responses/UnexpectedProblem'
  /v1/scenes:import:
    post:
      tags: [scenes]
      operationId: importScene
      summary: Import organ meshes and CT labelmaps as a scene
      description: |
        The HTTP form of `mirsplan scene-import`, with the same code: an
        import manifest (`ImportManifest`) and the files it names, uploaded
        as `multipart/form-data`. Each object's surface (a mesh file, or the
        voxels of one label of a NIfTI labelmap) is brought to LPS
        millimetres and decomposed into at most `max_parts` convex parts;
        the parts are stored as a scene, exactly as `POST /v1/scenes` would
        store the scene document the CLI writes.

        Answers like `POST /v1/scenes` (201, `Location`, the summary) with
        the import report added as `import` (only in this answer; `GET
        /v1/scenes/{id}` returns the plain summary).

        Every problem in the manifest or in a file is a 422 `validation`
        problem whose `errors` point into the manifest (a file's problem at
        the field naming it, e.g. `/objects/2/mesh`, its message starting
        with the file name; a label at `/objects/2/label`); problems with
        the upload's parts themselves (no `manifest` part, a part without a
        filename, a file the manifest does not name) are at pointer `""`.
        A body over `--max-body-bytes` is 413. Nothing is stored on any
        error.

        The import runs in the request's thread on one core (seconds for a
        dozen organs); plan workers are not used.
      parameters:
        - $ref: '#/components/parameters/RequestId'
      requestBody:
        required: true
        content:
          multipart/form-data:
            schema:
              type: object
              required: [manifest]
              properties:
                manifest:
                  description: |
                    The import manifest as JSON text (an `ImportManifest`).
                    The part's filename, if any, is ignored; exactly one
                    part is named `manifest`.
                  type: string
                  contentMediaType: application/json
                  contentSchema:
                    $ref: '#/components/schemas/ImportManifest'
              additionalProperties:
                description: |
                  One part per file the manifest names, with the part's
                  `filename` (Content-Disposition) equal to the path the
                  manifest gives (`meshes/liver.stl`); the part's name is
                  free (e.g. `file`). Each file once: two parts with the
                  same filename, a file the manifest names but the upload
                  lacks, and one it does not name are all 422. The format
                  follows the file name's extension: `.stl` (binary or
                  ASCII), `.obj`, `.ply` for meshes; `.nii`, `.nii.gz`
                  (NIfTI-1 or -2) for labelmaps.
                type: string
                contentMediaType: application/octet-stream
            encoding:
              manifest:
                contentType: application/json
      responses:
        '201':
          description: The scene was imported and stored.
          headers:
            Location:
              $ref: '#/components/headers/SceneLocation'
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/SceneImportAnswer'
        '400':
          description: |
            The body is not readable multipart/form-data (no boundary, or
            parts not terminated) (`bad-request`).
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          description: The body is not `multipart/form-data` (`unsupported-media-type`).
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          $ref: '#/components/responses/ValidationFailed'
        '503':
          $ref: '#/components/responses/ShuttingDown'
        default:
          $ref: '#/components/responses/UnexpectedProblem'
  /v1/scenes/{id}:
    parameters:
      - $ref: '#/components/parameters/SceneId'
    get:
      tags: [scenes]
      operationId: getScene
      summary: A scene's summary, optionally with its whole document
      parameters:
        - name: include
          in: query
          required: false
          description: |
            `points` adds the field `document`: the scene document as stored
            (every object with a `parts` array, as `mirsplan` writes it).
          schema:
            type: string
            enum: [points]
        - $ref: '#/components/parameters/RequestId'
      responses:
        '200':
          description: The scene's summary.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/SceneSummary'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '503':
          $ref: '#/components/responses/ShuttingDown'
        default:
          $ref: '#/components/responses/UnexpectedProblem'
    delete:
      tags: [scenes]
      operationId: deleteScene
      summary: Delete a scene
      description: |
        Removes the scene. Plans on it that are queued or running are
        cancelled: they end `cancelled`, keeping their best-so-far result (a
        plan that had not started has result `null`). Finished plans on it
        stay readable.
      parameters:
        - $ref: '#/components/parameters/RequestId'
      responses:
        '204':
          description: The scene was deleted. No body.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '404':
          $ref: '#/components/responses/NotFound'
        '503':
          $ref: '#/components/responses/ShuttingDown'
        default:
          $ref: '#/components/responses/UnexpectedProblem'
  /v1/scenes/{id}/geometry:
    parameters:
      - $ref: '#/components/parameters/SceneId'
    get:
      tags: [scenes]
      operationId: getSceneGeometry
      summary: Every part's convex hull as a triangle mesh, for a viewer
      description: |
        Exactly the hulls the planner uses, as flat arrays a browser can put
        on the GPU as they are: per part `vertices` [x0, y0, z0, x1, ...] in
        mm (LPS, as the scene) and `triangles` [i0, j0, k0, ...], indices
        into the part's vertices, each triangle counter-clockwise seen from
        outside (its normal points out). With `points=true` each part also
        has `points`: its surface points as uploaded, flat.

        Scenes never change, so the `ETag` depends only on the id and the
        variant: a request with a matching `If-None-Match` gets 304 with no
        body and no work.
      parameters:
        - name: points
          in: query
          required: false
          description: '`true` adds each part''s surface points; default `false`.'
          schema:
            type: string
            enum: ['true', 'false']
        - $ref: '#/components/parameters/RequestId'
      responses:
        '200':
          description: The hulls as meshes.
          headers:
            ETag:
              description: A strong validator of this variant of the scene's geometry.
              schema:
                type: string
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/SceneGeometry'
        '304':
          description: '`If-None-Match` names the current ETag. No body.'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '503':
          $ref: '#/components/responses/ShuttingDown'
        default:
          $ref: '#/components/responses/UnexpectedProblem'
  /v1/scenes/{id}/evaluate:
    parameters:
      - $ref: '#/components/parameters/SceneId'
    post:
      tags: [scenes]
      operationId: evaluateTrajectory
      summary: The cost and trace of a given trajectory, synchronously
      description: |
        No optimisation: evaluates the curve through the given control points
        at `steps` poses, or the given list of tip positions, on the scene.
        With `"trace": false` the answer has the totals only.
      parameters:
        - $ref: '#/components/parameters/RequestId'
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/EvaluateRequest'
      responses:
        '200':
          description: The evaluate answer.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/EvaluateAnswer'
        '400':
          $ref: '#/components/responses/MalformedJson'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '404':
          $ref: '#/components/responses/NotFound'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/ValidationFailed'
        '503':
          $ref: '#/components/responses/ShuttingDown'
        default:
          $ref: '#/components/responses/UnexpectedProblem'
  /v1/scenes/{id}/fidelity:
    parameters:
      - $ref: '#/components/parameters/SceneId'
    post:
      tags: [scenes]
      operationId: measureFidelity
      summary: How far the convex model is from the organs' true surfaces along a path
      description: |
        The fidelity report (docs/fidelity.md): at every pose of the
        path, each organ's model depth (the convex parts' penetration, as a
        plan sees it) beside the probe body's signed distance to the organ's
        true surface, the one the scene was imported from (the mesh, or the
        labelmap's voxels), and the poses where they disagree by at least
        `threshold_mm`. The same report as `mirsplan fidelity`.

        The body is either `{"plan_id": "pl_…"}`, a plan of this scene that
        succeeded (its trace's poses, with its request's probe, entry point
        and engine), or a path document: the fields of an evaluate request
        and an optional `bounding_box` that every control point (or every
        tip) must lie in, as a plan's do (default: the scene's bounds grown
        by the plans' margin).

        Only a scene imported with `POST /v1/scenes:import` has true
        surfaces; one uploaded as hulls with `POST /v1/scenes` is a 409. A
        `plan_id` that is unknown, of another scene, or given beside path
        fields is a 422 at `/plan_id`; a plan that has not succeeded is a
        409 naming its status. The report is computed in the request's
        thread (plan workers are not used).
      parameters:
        - $ref: '#/components/parameters/RequestId'
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/FidelityRequest'
      responses:
        '200':
          description: The fidelity report.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/FidelityReport'
        '400':
          $ref: '#/components/responses/MalformedJson'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          description: >-
            The scene has no true surfaces (uploaded as hulls, not imported;
            `conflict`), or the plan has not succeeded (the detail names its
            status: queued, running, failed or cancelled).
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/ValidationFailed'
        '503':
          $ref: '#/components/responses/ShuttingDown'
        default:
          $ref: '#/components/responses/UnexpectedProblem'
  /v1/scenes/{id}/sources:
    parameters:
      - $ref: '#/components/parameters/SceneId'
    get:
      tags: [scenes]
      operationId: getSceneSources
      summary: The true surfaces an imported scene was made of, for a viewer
      description: |
        Each object's surface as the import read it (outward, LPS mm, as the
        scene): the mesh file's triangles, or the surface of the labelmap's
        voxels. Flat arrays as the geometry's, to draw beside the hulls. A
        scene uploaded as hulls with `POST /v1/scenes` has none: 409.
      parameters:
        - $ref: '#/components/parameters/RequestId'
      responses:
        '200':
          description: The source surfaces.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/SourceSurfaces'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          description: >-
            The scene was uploaded as hulls, not imported, and has no source
            surfaces (`conflict`).
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          $ref: '#/components/responses/ShuttingDown'
        default:
          $ref: '#/components/responses/UnexpectedProblem'
  /v1/plans:
    post:
      tags: [plans]
      operationId: createPlan
      summary: Submit a plan job
      description: |
        Validates the plan request against the scene `scene_id` and queues
        the job. Answers 202 with the plan (status `queued`, or later if it
        already moved) and `Location: /v1/plans/{id}`.

        With `?wait=SECONDS` the call blocks until the plan ends or the wait
        runs out: 200 with the finished plan, or 202 as without `wait`.

        An unknown `scene_id` is a 422 with a validation error at pointer
        `/scene_id`. When the queue holds `--queue-limit` jobs the answer is
        429 with `Retry-After`.
      parameters:
        - name: wait
          in: query
          required: false
          description: |
            Seconds to wait for the plan to end, 0 to 60, fractional allowed;
            capped at the server's `--max-wait-seconds`. Not a number or
            negative: 400.
          schema:
            type: number
            minimum: 0
            maximum: 60
        - $ref: '#/components/parameters/RequestId'
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/PlanCreateRequest'
      responses:
        '200':
          description: (`wait` only) the plan ended within the wait.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/FinishedPlan'
        '202':
          description: The plan was accepted (and, with `wait`, has not ended yet).
          headers:
            Location:
              $ref: '#/components/headers/PlanLocation'
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Plan'
        '400':
          description: Malformed JSON (`malformed-json`) or a bad `wait` (`bad-request`).
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '409':
          description: >-
            The scene was deleted between the request's check and the plan's
            insert (`conflict`); no plan was stored.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/ValidationFailed'
        '429':
          description: >-
            The job queue is full (`queue-full`), or the caller's token has
            `--max-plans-per-token` plans queued or running (`token-limit`);
            retry later.
          headers:
            Retry-After:
              description: Seconds to wait before retrying (an integer).
              required: true
              schema:
                type: string
                pattern: '^[0-9]+$'
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          $ref: '#/components/responses/ShuttingDown'
        default:
          $ref: '#/components/responses/UnexpectedProblem'
    get:
      tags: [plans]
      operationId: listPlans
      summary: List plans, newest first, without their results
      description: |
        The items are plans without the field `result` (it is absent, not
        null); fetch `/v1/plans/{id}` for it. A `status` outside the five, a
        bad `limit` or a bad `page_token` is 400.
      parameters:
        - name: scene_id
          in: query
          required: false
          description: Only the plans on this scene.
          schema:
            type: string
        - name: status
          in: query
          required: false
          description: Only the plans with this status.
          schema:
            $ref: '#/components/schemas/PlanStatus'
        - $ref: '#/components/parameters/Limit'
        - $ref: '#/components/parameters/PageToken'
        - $ref: '#/components/parameters/RequestId'
      responses:
        '200':
          description: One page of plans.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/PlanList'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '503':
          $ref: '#/components/responses/ShuttingDown'
        default:
          $ref: '#/components/responses/UnexpectedProblem'
  /v1/plans/{id}:
    parameters:
      - $ref: '#/components/parameters/PlanId'
    get:
      tags: [plans]
      operationId: getPlan
      summary: A plan, with its result once it has one
      parameters:
        - $ref: '#/components/parameters/RequestId'
      responses:
        '200':
          description: The plan.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Plan'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '503':
          $ref: '#/components/responses/ShuttingDown'
        default:
          $ref: '#/components/responses/UnexpectedProblem'
    delete:
      tags: [plans]
      operationId: cancelOrDeletePlan
      summary: Cancel a queued or running plan; remove a finished one
      description: |
        - Queued or running: 202 with the plan. A queued plan is `cancelled`
          at once (result `null`); a running one becomes `cancelled` within
          one cost evaluation, keeping its best-so-far result; poll
          `GET /v1/plans/{id}` or follow `/v1/plans/{id}/events`.
        - Finished (succeeded, failed or cancelled): 204 and the plan is
          removed; a later GET is 404.
      parameters:
        - $ref: '#/components/parameters/RequestId'
      responses:
        '202':
          description: The plan is being cancelled (or was, if it was queued).
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Plan'
        '204':
          description: The finished plan was removed. No body.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '404':
          $ref: '#/components/responses/NotFound'
        '503':
          $ref: '#/components/responses/ShuttingDown'
        default:
          $ref: '#/components/responses/UnexpectedProblem'
  /v1/plans/{id}/events:
    parameters:
      - $ref: '#/components/parameters/PlanId'
    get:
      tags: [plans]
      operationId: followPlan
      summary: Live progress of a plan as server-sent events
      description: |
        A `text/event-stream` (HTML Living Standard, server-sent events).

        While the plan is queued or running the server sends

            event: progress
            data: {"evaluations": 812, "best_cost": 41.3, "restarts": 1, "elapsed_ms": 230.5, "status": "running"}

        at most about every 100 ms, and only when something changed; at
        least one `progress` event is sent to a client that connects to an
        unfinished plan. The data is a `ProgressEvent`.

        When the plan ends the server sends exactly one

            event: end
            data: {"id": "pl_...", "status": "succeeded"}

        (an `EndEvent`; status `succeeded`, `failed` or `cancelled`) and
        closes the stream, also when the plan is deleted right after it
        ended (the server keeps a deleted plan's final status for ten
        minutes for this). A client that connects after the plan ended gets
        only the `end` event, at once. Fetch `/v1/plans/{id}` for the result.
      parameters:
        - $ref: '#/components/parameters/RequestId'
      responses:
        '200':
          description: The event stream; see the operation's description.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            text/event-stream:
              schema:
                type: string
                description: |
                  Events separated by blank lines, each an `event:` line
                  (`progress` or `end`) and a `data:` line holding one JSON
                  object: a ProgressEvent or an EndEvent.
              x-sse-events:
                progress:
                  $ref: '#/components/schemas/ProgressEvent'
                end:
                  $ref: '#/components/schemas/EndEvent'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '503':
          $ref: '#/components/responses/ShuttingDown'
        default:
          $ref: '#/components/responses/UnexpectedProblem'
  /v1/plans/{id}/export:
    parameters:
      - $ref: '#/components/parameters/PlanId'
    get:
      tags: [plans]
      operationId: exportPlan
      summary: A finished plan as a file for 3D Slicer and other tools
      description: |
        The plan's result as a file to download (`Content-Disposition:
        attachment`, named after the plan), the same bytes that
        `mirsplan export` writes for it (docs/export.md):

        - `slicer`: a 3D Slicer markups file (`.mrk.json`, valid against
          Slicer's `markups-schema-v1.0.3.json`): the trace's tips, in order,
          as a `Curve`, and the entry point as a `Fiducial`. Open it with
          File > Add Data, or drop it on Slicer's window.
        - `stl`: the probe's swept volume, a closed binary STL in mm: the
          union of the probe's poses while its tip follows the Bézier path,
          meshed on a grid of a fifth of the probe's radius.
        - `csv`: the trace, one row a sample (RFC 4180, CRLF):
          `u,tip_x,tip_y,tip_z,pd_<object>...`, each object's unweighted
          depth in mm (0 where it is not penetrated), numbers in their
          shortest round-trip form.

        Coordinates are the scene's, never converted, and labelled with the
        scene's `coordinate_system`: `coordinateSystem` in the markups, a
        `SPACE=LPS` or `SPACE=RAS` note in the STL header (3D Slicer's
        convention). A scene without a `coordinate_system` (unknown) is
        exported as it is and labelled `LPS`, 3D Slicer's default; the
        markups' `mirsplan.note` says so, and the STL has no note (Slicer
        then reads it as LPS).

        A plan that is queued, running, failed, or cancelled before it had a
        result is a 409 naming its state; so is a plan whose scene was
        deleted. Port searches are not plans: they have no export.
      parameters:
        - name: format
          in: query
          required: true
          description: The file's format. Missing or any other value is a 400 naming `format`.
          schema:
            type: string
            enum: [slicer, stl, csv]
        - $ref: '#/components/parameters/RequestId'
      responses:
        '200':
          description: The file.
          headers:
            Content-Disposition:
              description: '`attachment; filename="pl_….mrk.json"` (`.stl`, `.csv`).'
              required: true
              schema:
                type: string
                pattern: '^attachment; filename="pl_[0-9a-f]{32}\.(mrk\.json|stl|csv)"$'
            ETag:
              description: >-
                A strong validator of the plan and the format (a finished plan
                never changes); weak when the answer is gzipped.
              schema:
                type: string
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/SlicerMarkups'
            model/stl:
              schema:
                type: string
                contentMediaType: model/stl
                description: |
                  Binary STL: an 80-byte header (starting `SPACE=LPS ` or
                  `SPACE=RAS ` when the scene's frame is known, then
                  `mirsplan swept volume of pl_…`), a little-endian uint32
                  triangle count, 50 bytes a triangle (outward unit normal,
                  three corners counter-clockwise seen from outside, float32;
                  a zero attribute count). Every edge is shared by exactly two
                  triangles.
            text/csv:
              schema:
                type: string
                contentMediaType: text/csv
                description: 'Header `u,tip_x,tip_y,tip_z,pd_<object>...` in the scene''s object order, then one row a trace sample.'
        '304':
          description: '`If-None-Match` names the current ETag. No body.'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          description: >-
            The plan has no result to export (`conflict`; the detail names its
            state: queued, running, failed or cancelled), or its scene was
            deleted.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          $ref: '#/components/responses/ShuttingDown'
        default:
          $ref: '#/components/responses/UnexpectedProblem'
  /v1/port-searches:
    post:
      tags: [port-searches]
      operationId: createPortSearch
      summary: Submit a port search job
      description: |
        Validates the port search request against the scene `scene_id` (a
        `surface` is sampled here, so the stored request lists the
        candidates) and queues the job on the plans' queue: the same
        `--queue-limit`, `--max-plans-per-token`, leases and attempts. Every
        candidate that no rule rejects gets a plan, run as `POST /v1/plans`
        would run its `plan_request`; the whole search, like each plan, is
        capped at `--max-plan-seconds`. Answers 202 with the port search
        and `Location: /v1/port-searches/{id}`; with `?wait=SECONDS`, 200
        once it ended within the wait.
      parameters:
        - name: wait
          in: query
          required: false
          description: As for `POST /v1/plans`.
          schema:
            type: number
            minimum: 0
            maximum: 60
        - $ref: '#/components/parameters/RequestId'
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/PortSearchCreateRequest'
      responses:
        '200':
          description: (`wait` only) the port search ended within the wait.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/FinishedPortSearch'
        '202':
          description: The port search was accepted (and, with `wait`, has not ended yet).
          headers:
            Location:
              $ref: '#/components/headers/PortSearchLocation'
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/PortSearch'
        '400':
          description: Malformed JSON (`malformed-json`) or a bad `wait` (`bad-request`).
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '409':
          description: >-
            The scene was deleted between the request's check and the
            insert (`conflict`); nothing was stored.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/ValidationFailed'
        '429':
          description: >-
            The job queue is full (`queue-full`), or the caller's token has
            `--max-plans-per-token` jobs queued or running (`token-limit`).
          headers:
            Retry-After:
              description: Seconds to wait before retrying (an integer).
              required: true
              schema:
                type: string
                pattern: '^[0-9]+$'
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          $ref: '#/components/responses/ShuttingDown'
        default:
          $ref: '#/components/responses/UnexpectedProblem'
    get:
      tags: [port-searches]
      operationId: listPortSearches
      summary: List port searches, newest first, without their results
      parameters:
        - name: scene_id
          in: query
          required: false
          description: Only the port searches on this scene.
          schema:
            type: string
        - name: status
          in: query
          required: false
          description: Only the port searches with this status.
          schema:
            $ref: '#/components/schemas/PlanStatus'
        - $ref: '#/components/parameters/Limit'
        - $ref: '#/components/parameters/PageToken'
        - $ref: '#/components/parameters/RequestId'
      responses:
        '200':
          description: One page of port searches.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/PortSearchList'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '503':
          $ref: '#/components/responses/ShuttingDown'
        default:
          $ref: '#/components/responses/UnexpectedProblem'
  /v1/port-searches/{id}:
    parameters:
      - $ref: '#/components/parameters/PortSearchId'
    get:
      tags: [port-searches]
      operationId: getPortSearch
      summary: A port search, with its result once it has one
      parameters:
        - $ref: '#/components/parameters/RequestId'
      responses:
        '200':
          description: The port search.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/PortSearch'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '503':
          $ref: '#/components/responses/ShuttingDown'
        default:
          $ref: '#/components/responses/UnexpectedProblem'
    delete:
      tags: [port-searches]
      operationId: cancelOrDeletePortSearch
      summary: Cancel a queued or running port search; remove a finished one
      description: |
        As for plans: a queued search is `cancelled` at once (result
        `null`); a running one becomes `cancelled` within one cost
        evaluation, and its result keeps the ports planned so far (the
        candidates not reached are `cancelled`). A finished one is removed
        (204).
      parameters:
        - $ref: '#/components/parameters/RequestId'
      responses:
        '202':
          description: The port search is being cancelled (or was, if it was queued).
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/PortSearch'
        '204':
          description: The finished port search was removed. No body.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '404':
          $ref: '#/components/responses/NotFound'
        '503':
          $ref: '#/components/responses/ShuttingDown'
        default:
          $ref: '#/components/responses/UnexpectedProblem'
  /v1/port-searches/{id}/events:
    parameters:
      - $ref: '#/components/parameters/PortSearchId'
    get:
      tags: [port-searches]
      operationId: followPortSearch
      summary: Live progress of a port search as server-sent events
      description: |
        As for plans, with the port search's progress: after each batch of
        plans

            event: progress
            data: {"candidates_done": 96, "candidates_total": 291, "best_cost": 25.5, "best_feasible": true, "elapsed_ms": 812.0, "status": "running"}

        then exactly one `end` event, `{"id": "ps_...", "status": ...}`.
      parameters:
        - $ref: '#/components/parameters/RequestId'
      responses:
        '200':
          description: The event stream.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            text/event-stream:
              schema:
                type: string
              x-sse-events:
                progress:
                  $ref: '#/components/schemas/PortSearchProgressEvent'
                end:
                  $ref: '#/components/schemas/PortSearchEndEvent'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '503':
          $ref: '#/components/responses/ShuttingDown'
        default:
          $ref: '#/components/responses/UnexpectedProblem'
  /healthz:
    get:
      tags: [operations]
      operationId: health
      summary: The process is alive
      security: []
      parameters:
        - $ref: '#/components/parameters/RequestId'
      responses:
        '200':
          description: Alive.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Health'
        default:
          $ref: '#/components/responses/UnexpectedProblem'
  /readyz:
    get:
      tags: [operations]
      operationId: ready
      summary: The server can take work
      description: Ready when the store is open, the workers are up and the server is not shutting down.
      security: []
      parameters:
        - $ref: '#/components/parameters/RequestId'
      responses:
        '200':
          description: Ready.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Ready'
        '503':
          description: Not ready; `reasons` says why.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/NotReady'
        default:
          $ref: '#/components/responses/UnexpectedProblem'
  /metrics:
    get:
      tags: [operations]
      operationId: metrics
      summary: Prometheus metrics
      description: |
        Prometheus text exposition format 0.0.4
        (`Content-Type: text/plain; version=0.0.4`). Families:

        | family | type | labels |
        |---|---|---|
        | `mirsplan_http_requests_total` | counter | `route`, `method`, `status` |
        | `mirsplan_http_request_duration_seconds` | histogram (`_bucket{le}`, `_sum`, `_count`) | `route` |
        | `mirsplan_plans` | gauge: jobs known, by kind (`plan`, `port_search`) and status; every pair is a sample | `kind`, `status` |
        | `mirsplan_queue_depth` | gauge: jobs of both kinds waiting for a worker | |
        | `mirsplan_workers` | gauge | |
        | `mirsplan_workers_busy` | gauge | |
        | `mirsplan_cost_evaluations_total` | counter: cost evaluations of this replica's plans and port searches | |
        | `mirsplan_http_threads` | gauge: threads serving HTTP connections, one connection each | |
        | `mirsplan_http_connections` | gauge: open connections, `busy` (a request read, its answer not yet written), `idle` (kept alive) or `waiting` for a thread | `state` |
        | `mirsplan_http_idle_connections_closed_total` | counter: idle connections closed before their keep-alive timeout, `room` (for a connection that found every thread taken) or `shutdown` (SIGTERM) | `reason` |

        `route` is the route pattern as in this document, e.g. `/v1/plans/{id}`.
      security: []
      parameters:
        - $ref: '#/components/parameters/RequestId'
      responses:
        '200':
          description: The metrics.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            text/plain:
              schema:
                type: string
        default:
          $ref: '#/components/responses/UnexpectedProblem'
  /openapi.yaml:
    get:
      tags: [operations]
      operationId: openapi
      summary: This document
      security: []
      parameters:
        - $ref: '#/components/parameters/RequestId'
      responses:
        '200':
          description: api/openapi.yaml, as shipped.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/RequestId'
          content:
            application/yaml:
              schema:
                type: string
        default:
          $ref: '#/components/responses/UnexpectedProblem'
components:
  securitySchemes:
    bearerAuth:
      type: http
      scheme: bearer
      description: |
        Only when the server runs with `--auth-token-file FILE`: one of the
        file's tokens (one a line), compared in constant time. Without the
        flag, requests need no credentials.
  parameters:
    SceneId:
      name: id
      in: path
      required: true
      description: The scene's id.
      schema:
        type: string
        examples: [sc_3f1c0a9e5b7d4c2e8a6f1b3d5c7e9a0b]
    PlanId:
      name: id
      in: path
      required: true
      description: The plan's id.
      schema:
        type: string
        examples: [pl_0b9a7e5c3d1f6a8e2c4d7b5e9a0c1f3e]
    PortSearchId:
      name: id
      in: path
      required: true
      description: The port search's id.
      schema:
        type: string
        examples: [ps_5c1e3a7b9d0f2e4a6c8b1d3f5a7e9c0b]
    Limit:
      name: limit
      in: query
      required: false
      description: Items per page, 1 to 200. Out of range or not an integer is 400.
      schema:
        type: integer
        minimum: 1
        maximum: 200
        default: 50
    PageToken:
      name: page_token
      in: query
      required: false
      description: The `next_page_token` of the previous page (opaque). Not one the server issued is 400.
      schema:
        type: string
    RequestId:
      name: X-Request-Id
      in: header
      required: false
      description: Echoed in the response when valid; otherwise the server generates one.
      schema:
        $ref: '#/components/schemas/RequestId'
  headers:
    RequestId:
      description: The request's id (the client's own when it sent a valid one, else generated).
      required: true
      schema:
        $ref: '#/components/schemas/RequestId'
    SceneLocation:
      description: The new scene, `/v1/scenes/{id}`.
      required: true
      schema:
        type: string
        pattern: '^/v1/scenes/sc_[0-9a-f]{32}$'
    PlanLocation:
      description: The plan, `/v1/plans/{id}`.
      required: true
      schema:
        type: string
        pattern: '^/v1/plans/pl_[0-9a-f]{32}$'
    PortSearchLocation:
      description: The port search, `/v1/port-searches/{id}`.
      required: true
      schema:
        type: string
        pattern: '^/v1/port-searches/ps_[0-9a-f]{32}$'
  responses:
    MalformedJson:
      description: The body is not JSON (`malformed-json`, `errors` with pointer `""`).
      headers:
        X-Request-Id:
          $ref: '#/components/headers/RequestId'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    BadRequest:
      description: A bad query parameter (`bad-request`).
      headers:
        X-Request-Id:
          $ref: '#/components/headers/RequestId'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    Forbidden:
      description: >-
        The bearer token is valid but its scope is `read`, which allows GET
        (and the event streams) only (`forbidden`).
      headers:
        X-Request-Id:
          $ref: '#/components/headers/RequestId'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    Unauthorized:
      description: Authentication is on and the request has no valid bearer token (`unauthorized`).
      headers:
        WWW-Authenticate:
          description: '`Bearer` (with parameters such as `realm` possibly).'
          required: true
          schema:
            type: string
            pattern: '^Bearer'
        X-Request-Id:
          $ref: '#/components/headers/RequestId'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    NotFound:
      description: No such scene or plan (`not-found`).
      headers:
        X-Request-Id:
          $ref: '#/components/headers/RequestId'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    MethodNotAllowed:
      description: |
        The path exists but not with this method (`method-not-allowed`).
        Possible on every path, for every method the path does not list.
      headers:
        Allow:
          description: The path's methods, comma separated.
          required: true
          schema:
            type: string
        X-Request-Id:
          $ref: '#/components/headers/RequestId'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    PayloadTooLarge:
      description: >-
        The body is larger than `--max-body-bytes` (`payload-too-large`). A
        chunked body is refused as soon as it passes the limit, without being
        read to its end; the answer then carries `Connection: close`.
      headers:
        X-Request-Id:
          $ref: '#/components/headers/RequestId'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    UnsupportedMediaType:
      description: The body is not `application/json` (`unsupported-media-type`).
      headers:
        X-Request-Id:
          $ref: '#/components/headers/RequestId'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    ValidationFailed:
      description: The body is JSON but not a valid document (`validation`); `errors` lists every problem.
      headers:
        X-Request-Id:
          $ref: '#/components/headers/RequestId'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    ShuttingDown:
      description: >-
        The server is shutting down (`shutting-down`), or its database cannot be
        reached (`store-unavailable`, with `Retry-After`; nothing was changed).
      headers:
        X-Request-Id:
          $ref: '#/components/headers/RequestId'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    UnexpectedProblem:
      description: |
        Any other problem: a 404 for an unknown path, a 405 (see
        MethodNotAllowed) or a 500 `internal` error.
      headers:
        X-Request-Id:
          $ref: '#/components/headers/RequestId'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
  schemas:
    # ------------------------------------------------------------ building blocks
    RequestId:
      type: string
      pattern: '^[A-Za-z0-9._-]{1,128}$'
    Timestamp:
      type: string
      format: date-time
      description: RFC 3339 UTC with milliseconds.
      pattern: '^[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9]{2}:[0-9]{2}:[0-9]{2}\.[0-9]{3}Z$'
      examples: ['2026-12-13T07:28:55.123Z']
    SceneIdValue:
      type: string
      pattern: '^sc_[0-9a-f]{32}$'
    PlanIdValue:
      type: string
      pattern: '^pl_[0-9a-f]{32}$'
    PortSearchIdValue:
      type: string
      pattern: '^ps_[0-9a-f]{32}$'
    Name:
      type: string
      pattern: '^[A-Za-z0-9_.-]{1,64}$'
      description: 1 to 64 characters of `[A-Za-z0-9_.-]`.
    Vec3:
      type: array
      description: A point or vector [x, y, z] in mm; finite numbers.
      items:
        type: number
      minItems: 3
      maxItems: 3
    Box:
      type: object
      description: An axis-aligned box; `min` is at most `max` on every axis.
      additionalProperties: false
      required: [min, max]
      properties:
        min:
          $ref: '#/components/schemas/Vec3'
        max:
          $ref: '#/components/schemas/Vec3'
    PointCloud:
      type: array
      description: At least 4 points, not all coplanar; the part is their convex hull.
      minItems: 4
      items:
        $ref: '#/components/schemas/Vec3'
    PerObject:
      type: object
      description: A depth in mm (unweighted) per scene object, keyed by object name.
      propertyNames:
        $ref: '#/components/schemas/Name'
      additionalProperties:
        type: number
        minimum: 0
    # ------------------------------------------------------------ scene
    SceneDocument:
      type: object
      description: |
        The scene: organs as named objects with a stiffness and one or more
        convex parts. Object names are unique within the scene.
      additionalProperties: false
      required: [objects]
      properties:
        name:
          $ref: '#/components/schemas/Name'
        coordinate_system:
          $ref: '#/components/schemas/SceneCoordinateSystem'
        objects:
          type: array
          minItems: 1
          items:
            $ref: '#/components/schemas/SceneObject'
    SceneCoordinateSystem:
      type: string
      enum: [LPS, RAS]
      description: |
        The patient frame the scene's coordinates (and so its plans' points)
        are in: `LPS` (+x left, +y posterior, +z superior: DICOM, 3D
        Slicer's files) or `RAS` (+x right, +y anterior, +z superior: NIfTI,
        3D Slicer's world). Optional: without it the frame is **unknown**.
        Nothing is ever converted; exports label their coordinates with it
        (`GET /v1/plans/{id}/export`). `POST /v1/scenes:import` converts every
        file to LPS and records `LPS`.
    SceneObject:
      type: object
      description: One organ. It has either `parts` or `points` (shorthand for a single part), not both.
      additionalProperties: false
      required: [name, stiffness]
      properties:
        name:
          $ref: '#/components/schemas/Name'
        stiffness:
          type: number
          exclusiveMinimum: 0
          description: The weight of this organ's penetration depth in the cost.
        max_penetration:
          type: number
          minimum: 0
          description: Damage threshold in mm (optional); 0 means the object must not be touched.
        parts:
          type: array
          minItems: 1
          items:
            $ref: '#/components/schemas/ScenePart'
        points:
          $ref: '#/components/schemas/PointCloud'
      oneOf:
        - required: [parts]
        - required: [points]
    ScenePart:
      type: object
      additionalProperties: false
      required: [points]
      properties:
        points:
          $ref: '#/components/schemas/PointCloud'
    SceneObjectSummary:
      type: object
      additionalProperties: false
      required: [name, stiffness, max_penetration, parts, points, hull_vertices, bounds]
      properties:
        name:
          $ref: '#/components/schemas/Name'
        stiffness:
          type: number
          exclusiveMinimum: 0
        max_penetration:
          type: [number, 'null']
          minimum: 0
        parts:
          type: integer
          minimum: 1
          description: Convex parts.
        points:
          type: integer
          minimum: 4
          description: Input points over all parts.
        hull_vertices:
          type: integer
          minimum: 4
          description: Hull vertices over all parts.
        bounds:
          $ref: '#/components/schemas/Box'
    SceneSummary:
      description: A stored scene's summary.
      allOf:
        - $ref: '#/components/schemas/SceneSummaryFields'
      unevaluatedProperties: false
    SceneSummaryFields:
      description: The fields of a scene's summary (`SceneSummary`; `SceneImportAnswer` adds `import`).
      type: object
      required: [id, name, created_at, objects, parts, points, bounds]
      properties:
        id:
          $ref: '#/components/schemas/SceneIdValue'
        name:
          type: string
          description: The document's name, "" if it had none.
          pattern: '^([A-Za-z0-9_.-]{1,64})?$'
        created_at:
          $ref: '#/components/schemas/Timestamp'
        objects:
          type: array
          minItems: 1
          items:
            $ref: '#/components/schemas/SceneObjectSummary'
        parts:
          type: integer
          minimum: 1
          description: Parts over all objects.
        points:
          type: integer
          minimum: 4
          description: Points over all objects.
        bounds:
          $ref: '#/components/schemas/Box'
        coordinate_system:
          $ref: '#/components/schemas/SceneCoordinateSystem'
          description: Only when the scene's document gives it (an imported scene's is `LPS`); absent means unknown.
        document:
          $ref: '#/components/schemas/SceneDocument'
          description: Only with `?include=points`; every object in the `parts` form.
    SceneGeometry:
      type: object
      additionalProperties: false
      required: [scene_id, bounds, objects]
      properties:
        scene_id:
          $ref: '#/components/schemas/SceneIdValue'
        bounds:
          $ref: '#/components/schemas/Box'
        objects:
          type: array
          description: In the scene's order.
          items:
            type: object
            additionalProperties: false
            required: [name, stiffness, max_penetration, parts]
            properties:
              name:
                $ref: '#/components/schemas/Name'
              stiffness:
                type: number
                exclusiveMinimum: 0
              max_penetration:
                description: mm; null when the object has none.
                type: [number, 'null']
                minimum: 0
              parts:
                type: array
                minItems: 1
                items:
                  type: object
                  additionalProperties: false
                  required: [vertices, triangles]
                  properties:
                    vertices:
                      type: array
                      description: The hull's vertices, flat; a multiple of 3 numbers, at least 12.
                      items:
                        type: number
                      minItems: 12
                    triangles:
                      type: array
                      description: Vertex indices, flat, 3 a triangle, outward; at least 4 triangles.
                      items:
                        type: integer
                        minimum: 0
                      minItems: 12
                    points:
                      type: array
                      description: (points=true only) the part's surface points, flat.
                      items:
                        type: number
                      minItems: 12
    SceneList:
      type: object
      additionalProperties: false
      required: [items, next_page_token]
      properties:
        items:
          type: array
          items:
            $ref: '#/components/schemas/SceneSummary'
        next_page_token:
          type: [string, 'null']
          description: Pass as `page_token` for the next page; null on the last page.
    # ------------------------------------------------------------ scene import
    ImportManifest:
      type: object
      description: |
        What `POST /v1/scenes:import` (and `mirsplan scene-import --manifest`)
        imports: which file holds which organ, the frame and units of the
        mesh files, and how finely to decompose. Object order is the scene's.
      additionalProperties: false
      required: [objects]
      properties:
        name:
          $ref: '#/components/schemas/Name'
          description: The scene's name.
        coordinate_system:
          type: string
          description: |
            The patient frame of the mesh files: three letters, one of L/R,
            one of P/A and one of S/I, each the direction its axis points to
            (`LPS` is DICOM's and 3D Slicer's model files', `RAS` NIfTI's).
            Meshes are converted to LPS. A `SPACE=RAS`/`SPACE=LPS` note in an
            STL header wins (the report says so). Labelmaps always use their
            own sform/qform (RAS world).
          pattern: '^([LR][PA][SI]|[LR][SI][PA]|[PA][LR][SI]|[PA][SI][LR]|[SI][LR][PA]|[SI][PA][LR])$'
          default: LPS
          examples: [LPS, RAS, LSA]
        units:
          type: string
          description: The length unit of the mesh files' coordinates; scenes are in mm.
          enum: [mm, cm, m]
          default: mm
        objects:
          type: array
          minItems: 1
          items:
            $ref: '#/components/schemas/ImportObject'
        decomposition:
          $ref: '#/components/schemas/ImportDecomposition'
          description: Defaults for every object (an object's own `decomposition` wins field by field).
      examples:
        - name: patient-042
          coordinate_system: LPS
          units: mm
          objects:
            - {name: liver, mesh: meshes/liver.stl, stiffness: 2.0, max_penetration: 6.0}
            - {name: colon, labelmap: seg.nii.gz, label: 20}
            - {name: kidney_left, labelmap: seg.nii.gz, label: kidney_left}
          decomposition: {max_excess: 0.10, surface_points: 3000}
    ImportPath:
      type: string
      description: |
        A relative path: `/`-separated, no leading `/`, no empty segment,
        printable ASCII without `\`. The CLI reads it beside the manifest;
        the server matches it against the uploaded parts' filenames.
      minLength: 1
      maxLength: 255
      pattern: '^[ -.0-\[\]-~]+(/[ -.0-\[\]-~]+)*$'
    ImportObject:
      type: object
      description: |
        One organ: a surface mesh (`mesh`), or the voxels of one `label` of a
        labelmap (`labelmap`). Names are unique in the manifest. `stiffness`
        and `max_penetration` may be left out for organs the preset table
        covers (by `name`, or by the TotalSegmentator name given as `label`);
        a given value always wins.
      additionalProperties: false
      required: [name]
      properties:
        name:
          $ref: '#/components/schemas/Name'
        mesh:
          $ref: '#/components/schemas/ImportPath'
          description: An STL (binary or ASCII), OBJ or PLY file, by its extension.
        labelmap:
          $ref: '#/components/schemas/ImportPath'
          description: A NIfTI-1 or NIfTI-2 file, `.nii` or `.nii.gz`. Several objects may share one.
        label:
          description: |
            The organ's label in the labelmap: its number, or its name in
            TotalSegmentator's `total` task (e.g. `liver` = 5,
            `kidney_left` = 3, `colon` = 20). A label no voxel carries is 422.
          oneOf:
            - type: integer
              minimum: 1
              maximum: 2147483647
            - type: string
              minLength: 1
        stiffness:
          type: number
          exclusiveMinimum: 0
          description: The weight of this organ's penetration depth; required unless a preset covers the organ.
        max_penetration:
          type: number
          minimum: 0
          description: Damage threshold in mm; from the preset table when left out and it has one.
        shape:
          type: string
          enum: [solid, tube]
          description: |
            How the organ is decomposed: `solid` (axis-aligned cells) or
            `tube` (a chain of convex lengths cut across its centreline).
            Left out: a tube when the organ's name is a tube's (the bowel,
            oesophagus, ureters, great vessels) or its surface is slender
            (A³ / (36 π V²) >= 10), else solid.
        decomposition:
          $ref: '#/components/schemas/ImportDecomposition'
      oneOf:
        - required: [mesh]
          not:
            anyOf:
              - required: [labelmap]
              - required: [label]
        - required: [labelmap, label]
          not:
            required: [mesh]
    ImportDecomposition:
      type: object
      description: How finely an organ is cut into convex parts.
      additionalProperties: false
      properties:
        max_parts:
          type: integer
          minimum: 1
          maximum: 1024
          description: At most this many convex parts; left out, 32 for a solid organ and 1024 for a tube.
        max_excess:
          type: number
          minimum: 0
          default: 0.10
          description: |
            Stop cutting once the parts' hulls wrap at most this much space
            outside the organ, as a fraction of its volume.
        surface_points:
          type: integer
          minimum: 8
          maximum: 1000000
          default: 3000
          description: Points sampled on the surface to rank candidate cuts (more choose better cuts, more slowly).
        resolution:
          type: number
          exclusiveMinimum: 0
          maximum: 100
          description: |
            Spacing in mm of the vertical lines excess and coverage are
            measured on. Left out, it is chosen from the organ's size and
            thickness (a quarter of volume / area, at most 1/300 of its
            largest extent).
        segment_length:
          type: number
          exclusiveMinimum: 0
          maximum: 1000
          description: |
            Tubes: the mm of centreline a part spans where cutting starts
            (parts are cut shorter where a bend needs it). Left out, half
            the tube's diameter.
    ImportObjectReport:
      type: object
      description: How one object was read, converted and decomposed.
      additionalProperties: false
      required: [name, file, format, coordinate_system, coordinate_system_from, triangles, volume_mm3,
                 parts, points, excess, coverage, resolution_mm, open_lines, max_parts, max_excess,
                 excess_goal_met, seconds, stiffness, stiffness_from, shape, shape_from,
                 slenderness, method]
      properties:
        name:
          $ref: '#/components/schemas/Name'
        file:
          $ref: '#/components/schemas/ImportPath'
        shape:
          type: string
          enum: [solid, tube]
        shape_from:
          type: string
          enum: [manifest, preset, detected]
          description: '`preset`: the organ''s name is a tube''s; `detected`: by its slenderness.'
        slenderness:
          type: number
          description: A³ / (36 π V²) of the surface (1 for a ball); 10 or more is a tube when not given.
        method:
          type: string
          enum: [cells, centreline]
        centreline_mm:
          type: number
          description: Tubes only; the length of the polyline through the parts' centroids.
        segment_mm:
          type: number
          description: Tubes only; the segment length cutting started from.
        voxel_mm:
          type: number
          description: Tubes only; the voxels the centreline was found on.
        lumen_mm3:
          type: number
          minimum: 0
          description: Tubes only; the lumen of a hollow tube, counted as organ in excess and coverage (0 if none).
        coverage_between_lines:
          type: number
          description: Tubes only; coverage on lines at 0.77 x `resolution_mm`, falling between the measuring lines.
        format:
          type: string
          enum: [stl, obj, ply, nifti1, nifti2]
        coordinate_system:
          type: string
          description: The frame the file's coordinates were read in (RAS for labelmaps); converted to LPS.
          pattern: '^[LRPASI]{3}$'
        coordinate_system_from:
          type: string
          enum: [manifest, file]
          description: '`file`: an STL `SPACE=` note, or a labelmap''s own transform.'
        transform:
          type: string
          enum: [sform, qform]
          description: Labelmaps only; the NIfTI transform used for voxel to world.
        label:
          type: integer
          minimum: 1
          description: Labelmaps only.
        label_name:
          type: string
          description: Labelmaps only, when the manifest gave the label by its TotalSegmentator name.
        voxels:
          type: integer
          minimum: 1
          description: Labelmaps only; voxels carrying the label.
        triangles:
          type: integer
          minimum: 0
          description: Triangles of the organ's surface (for labelmaps, of the voxels' boundary).
        volume_mm3:
          type: number
          description: The organ's volume in mm³.
        parts:
          type: integer
          minimum: 1
          description: Convex parts.
        points:
          type: integer
          minimum: 4
          description: Hull vertices over all parts (the scene's points for this object).
        excess:
          type: number
          description: |
            Volume of the union of the parts' hulls outside the organ / the
            organ's volume (0 for a convex organ, up to rounding).
        coverage:
          type: number
          description: The fraction of the organ's volume inside some part's hull (1 by construction, up to rounding).
        resolution_mm:
          type: number
          exclusiveMinimum: 0
          description: Spacing of the measuring lines (see `excess_method`).
        open_lines:
          type: integer
          minimum: 0
          description: Measuring lines that cross the surface an odd number of times (0 for a closed surface).
        max_parts:
          type: integer
          minimum: 1
        max_excess:
          type: number
          minimum: 0
        excess_goal_met:
          type: boolean
          description: '`excess` <= `max_excess`.'
        seconds:
          type: number
          minimum: 0
          description: Time to decompose this object.
        stiffness:
          type: number
          exclusiveMinimum: 0
        stiffness_from:
          type: string
          enum: [manifest, preset]
        max_penetration:
          type: number
          minimum: 0
        max_penetration_from:
          type: string
          enum: [manifest, preset]
      dependentRequired:
        max_penetration: [max_penetration_from]
        max_penetration_from: [max_penetration]
        transform: [label, voxels]
        label: [transform, voxels]
        label_name: [label]
    SceneImportReport:
      type: object
      description: The import report, as `mirsplan scene-import --report` writes it.
      additionalProperties: false
      required: [coordinate_system, units, objects, parts, points, excess_method, warnings, seconds]
      properties:
        name:
          $ref: '#/components/schemas/Name'
          description: The manifest's name, when it has one.
        coordinate_system:
          const: LPS
          description: The scene's frame.
        units:
          const: mm
          description: The scene's unit.
        objects:
          type: array
          minItems: 1
          description: One entry per manifest object, in its order.
          items:
            $ref: '#/components/schemas/ImportObjectReport'
        parts:
          type: integer
          minimum: 1
          description: Parts over all objects.
        points:
          type: integer
          minimum: 4
          description: Hull vertices over all objects.
        excess_method:
          type: string
          description: How `excess` and `coverage` were measured.
        warnings:
          type: array
          description: |
            Things to check: an STL `SPACE=` note overriding the manifest, a
            NIfTI sform and qform that disagree by more than half a voxel, an
            open surface, an excess goal not met within `max_parts`.
          items:
            type: string
        seconds:
          type: number
          minimum: 0
          description: Wall time of the whole import.
    SceneImportAnswer:
      description: The answer to `POST /v1/scenes:import`, the scene's summary plus the import report.
      allOf:
        - $ref: '#/components/schemas/SceneSummaryFields'
      required: [import]
      properties:
        import:
          $ref: '#/components/schemas/SceneImportReport'
      unevaluatedProperties: false
    # ------------------------------------------------------------ plan request
    Engine:
      type: string
      description: |
        Penetration-depth engine: `exact` (own GJK + EPA; the default),
        `ccd-epa` (libccd EPA), `ccd-mpr` (libccd MPR, fast, approximate),
        `reference` (qhull Minkowski hull; prism probe only, slow).
      enum: [exact, ccd-epa, ccd-mpr, reference]
      default: exact
    Probe:
      type: object
      description: |
        The rigid probe; its body spans the entry point to the tip. A right
        prism with `sides` faces and circumradius `radius` (the default), an
        exact cylinder or a capsule. Only a prism has `sides`.
      additionalProperties: false
      properties:
        shape:
          type: string
          enum: [prism, cylinder, capsule]
          default: prism
        sides:
          type: integer
          minimum: 3
          maximum: 64
          default: 10
        radius:
          type: number
          exclusiveMinimum: 0
          maximum: 100
          default: 2.5
          description: mm; the circumradius for a prism.
      if:
        required: [shape]
        properties:
          shape:
            enum: [cylinder, capsule]
      then:
        not:
          required: [sides]
      default:
        shape: prism
        sides: 10
        radius: 2.5
    ProbeAsRun:
      description: The probe with every default explicit (`sides` present exactly for a prism).
      allOf:
        - $ref: '#/components/schemas/Probe'
      required: [shape, radius]
      if:
        properties:
          shape:
            const: prism
      then:
        required: [sides]
    Optimizer:
      type: object
      additionalProperties: false
      properties:
        method:
          type: string
          enum: [multistart, nelder-mead, cmaes, nlopt:mlsl, nlopt:crs2-lm, nlopt:isres, nlopt:esch]
          default: multistart
          description: |
            `multistart` (the default) searches in rounds of projected-gradient
            descents on G's analytic gradient, in parallel on the server's
            workers: (1) short descents on G at a quarter of the samples from
            x0, the straight line, a curve that waits at the entry point and
            8 + 2 x dimension random curves (a Latin hypercube over the box);
            (2) full descents from the best distinct points reached (4, or one
            per 2 dimensions when more); (3) rounds of descents from two
            random moves around the best point and from the next-best point
            explored; (4) a small downhill simplex around the best point.
            Stopping rule: rounds (3) go on until `restarts` rounds in a row
            have each lowered the best G by less than 0.1 %, the
            `max_evaluations` budget is spent or `time_limit_ms` passes; the
            best so far is returned. A larger budget or more restarts only
            continue the same search, so they never give a worse result for
            a seed. With a warm start (`initial.control_points`) it skips (1)
            and (2) for x0's own descent and refines around it. `nelder-mead`: the
            paper's downhill simplex with restarts, single-threaded.
            Alternatives to compare with, single-threaded, spending the whole
            `max_evaluations`: `cmaes` (IPOP-CMA-ES: restarts from random points
            with a doubled population; samples clamped into the box) and NLopt's
            global methods `nlopt:mlsl` (Sobol sampling, MMA local searches on
            the gradient), `nlopt:crs2-lm`, `nlopt:isres` and `nlopt:esch`
            (NLopt plans in one process take turns).
        initial:
          description: |
            The first curve x0: `random` (seeded, uniform in the box),
            `straight`, or a warm start `{"control_points": [...]}`, all
            degree+1 points of a curve such as a previous plan's, to re-plan
            after a small change. The first point must equal `start` and the
            last `goal` (within 1e-9 mm per coordinate; the plan then uses
            `start` and `goal` exactly), every interior point must lie inside
            the bounding box, and the count must be degree+1; otherwise a 422
            at `/optimizer/initial/control_points` (wrong count or type) or at
            the point, e.g. `/optimizer/initial/control_points/2`. The
            default `multistart` then searches near x0 only (no exploring
            of the whole box), which is what makes a re-plan fast.
          default: random
          oneOf:
            - type: string
              enum: [random, straight]
            - type: object
              additionalProperties: false
              required: [control_points]
              properties:
                control_points:
                  type: array
                  minItems: 2
                  maxItems: 16
                  items:
                    $ref: '#/components/schemas/Vec3'
        seed:
          type: integer
          minimum: 0
          maximum: 18446744073709551615
          default: 1
          description: The same seed gives the same result, bit for bit, on one machine.
        max_evaluations:
          type: integer
          minimum: 1
          maximum: 10000000
          default: 5000
          description: Budget of cost evaluations.
        restarts:
          type: integer
          minimum: 0
          maximum: 1000
          default: 5
          description: |
            `nelder-mead`: simplex rebuilds after convergence, at most.
            `multistart`: its patience, the number of rounds in a row without
            0.1 % progress after which it stops (see `method`).
            Not used by `cmaes` and the `nlopt:` methods.
        tolerance:
          type: number
          exclusiveMinimum: 0
          default: 0.01
          description: Simplex size, or step length of a descent (mm), that counts as converged.
        time_limit_ms:
          type: number
          exclusiveMinimum: 0
          description: Wall-time budget (none by default); the server caps it at `--max-plan-seconds`.
      default:
        method: multistart
        initial: random
        seed: 1
        max_evaluations: 5000
        restarts: 5
        tolerance: 0.01
    OptimizerAsRun:
      description: |
        The optimiser with every default explicit (`time_limit_ms` only when
        given). A warm start's `initial` is written back as
        `{"control_points": [...]}`, its first and last point exactly
        `start` and `goal`.
      allOf:
        - $ref: '#/components/schemas/Optimizer'
      required: [method, initial, seed, max_evaluations, restarts, tolerance]
    Degree:
      type: integer
      minimum: 1
      maximum: 15
      default: 5
      description: Bézier degree d; 3(d-1) numbers are optimised.
    Steps:
      type: integer
      minimum: 2
      maximum: 10000
      default: 100
      description: Sampled poses S, at u = i/(S-1).
    SafetyMargin:
      type: number
      minimum: 0
      default: 0
      description: |
        mm; 0 (the default) leaves the objective as the paper's G. Above 0,
        the optimiser also minimises sum over samples and objects of
        stiffness x (margin - clearance) for objects closer than the margin
        (the margin itself for a penetrated object), so the path keeps its
        distance instead of grazing. The result's `cost` is still G; the
        minimised value is reported under `objective`.
    LengthWeight:
      type: number
      minimum: 0
      default: 0
      description: |
        Cost per mm of tip path; 0 (the default) leaves the objective as G.
        Above 0, the optimiser also minimises this weight x the path's length
        over the samples, which prefers the shorter of paths with equal
        penetration. The result's `cost` is still G.
    PlanRequest:
      type: object
      description: |
        The plan request, as `mirsplan plan --request` reads it. Every field
        but `entry_point`, `start` and `goal` has a default. `start` and
        `goal` must lie inside the bounding box, which defaults to the scene
        bounds grown by 10 mm. The `reference` engine supports the prism
        probe only.
      additionalProperties: false
      required: [entry_point, start, goal]
      properties:
        entry_point:
          $ref: '#/components/schemas/Vec3'
          description: The trocar E; the probe's body always spans E..tip.
        start:
          $ref: '#/components/schemas/Vec3'
          description: The first control point P0.
        goal:
          $ref: '#/components/schemas/Vec3'
          description: The last control point Pd.
        degree:
          $ref: '#/components/schemas/Degree'
        steps:
          $ref: '#/components/schemas/Steps'
        bounding_box:
          $ref: '#/components/schemas/Box'
          description: Holds every interior control point; default the scene bounds + 10 mm.
        probe:
          $ref: '#/components/schemas/Probe'
        optimizer:
          $ref: '#/components/schemas/Optimizer'
        engine:
          $ref: '#/components/schemas/Engine'
        safety_margin:
          $ref: '#/components/schemas/SafetyMargin'
        length_weight:
          $ref: '#/components/schemas/LengthWeight'
      allOf:
        - $ref: '#/components/schemas/ReferenceEngineNeedsPrism'
    PlanCreateRequest:
      type: object
      description: The body of `POST /v1/plans`, the plan request plus `scene_id`.
      additionalProperties: false
      required: [scene_id, entry_point, start, goal]
      properties:
        scene_id:
          type: string
          description: The scene to plan on; an unknown one is a 422 at `/scene_id`.
        entry_point:
          $ref: '#/components/schemas/Vec3'
        start:
          $ref: '#/components/schemas/Vec3'
        goal:
          $ref: '#/components/schemas/Vec3'
        degree:
          $ref: '#/components/schemas/Degree'
        steps:
          $ref: '#/components/schemas/Steps'
        bounding_box:
          $ref: '#/components/schemas/Box'
        probe:
          $ref: '#/components/schemas/Probe'
        optimizer:
          $ref: '#/components/schemas/Optimizer'
        engine:
          $ref: '#/components/schemas/Engine'
        safety_margin:
          $ref: '#/components/schemas/SafetyMargin'
        length_weight:
          $ref: '#/components/schemas/LengthWeight'
      allOf:
        - $ref: '#/components/schemas/ReferenceEngineNeedsPrism'
    PlanRequestAsRun:
      type: object
      description: The plan request as run, every default explicit, without `scene_id`.
      additionalProperties: false
      required: [entry_point, start, goal, degree, steps, bounding_box, probe, optimizer, engine]
      properties:
        entry_point:
          $ref: '#/components/schemas/Vec3'
        start:
          $ref: '#/components/schemas/Vec3'
        goal:
          $ref: '#/components/schemas/Vec3'
        degree:
          $ref: '#/components/schemas/Degree'
        steps:
          $ref: '#/components/schemas/Steps'
        bounding_box:
          $ref: '#/components/schemas/Box'
        probe:
          $ref: '#/components/schemas/ProbeAsRun'
        optimizer:
          $ref: '#/components/schemas/OptimizerAsRun'
        engine:
          $ref: '#/components/schemas/Engine'
        safety_margin:
          $ref: '#/components/schemas/SafetyMargin'
        length_weight:
          $ref: '#/components/schemas/LengthWeight'
      allOf:
        - $ref: '#/components/schemas/ReferenceEngineNeedsPrism'
    ReferenceEngineNeedsPrism:
      description: The `reference` engine supports the prism probe only.
      if:
        required: [engine]
        properties:
          engine:
            const: reference
      then:
        properties:
          probe:
            properties:
              shape:
                const: prism
    # ------------------------------------------------------------ evaluate
    EvaluateRequest:
      type: object
      description: |
        A trajectory to evaluate: either all d+1 `control_points` of a Bézier
        curve (sampled at `steps` poses, default 100), or an explicit list of
        `tips`. `steps` is only allowed with `control_points`.
      additionalProperties: false
      required: [entry_point]
      properties:
        entry_point:
          $ref: '#/components/schemas/Vec3'
        probe:
          $ref: '#/components/schemas/Probe'
        engine:
          $ref: '#/components/schemas/Engine'
        control_points:
          type: array
          minItems: 2
          maxItems: 16
          items:
            $ref: '#/components/schemas/Vec3'
        steps:
          $ref: '#/components/schemas/Steps'
        tips:
          type: array
          minItems: 1
          maxItems: 100000
          items:
            $ref: '#/components/schemas/Vec3'
        trace:
          type: boolean
          default: true
          description: |
            false: the answer has only `cost`, `cost_per_step`, `feasible` and
            `max_penetration_by_object`, no `trace`; the server keeps no
            per-pose samples either. For many poses where only the totals
            matter (the trace is most of the answer's size and time).
      oneOf:
        - required: [control_points]
        - required: [tips]
      dependentRequired:
        steps: [control_points]
      allOf:
        - $ref: '#/components/schemas/ReferenceEngineNeedsPrism'
    TraceSample:
      type: object
      description: One pose. `u` is absent for explicit tips.
      additionalProperties: false
      required: [tip, pd, pd_by_object]
      properties:
        u:
          type: number
          minimum: 0
          maximum: 1
        tip:
          $ref: '#/components/schemas/Vec3'
        pd:
          type: number
          minimum: 0
          description: Stiffness-weighted penetration depth summed over objects.
        pd_by_object:
          $ref: '#/components/schemas/PerObject'
          description: |
            Only the objects this pose penetrates (depth > 0), by name; an
            object that is absent is at 0 here. A pose touches a few organs of
            many, so `{}` is common. (`max_penetration_by_object` lists every
            object.)
    EvaluateAnswer:
      type: object
      description: |
        `trace` is present unless the request said `"trace": false`.
      additionalProperties: false
      required: [cost, cost_per_step, feasible, max_penetration_by_object]
      properties:
        cost:
          type: number
          minimum: 0
          description: G, the sum of `pd` over the trace.
        cost_per_step:
          type: number
          minimum: 0
          description: G/S.
        feasible:
          type: boolean
          description: No object's max_penetration is exceeded.
        max_penetration_by_object:
          $ref: '#/components/schemas/PerObject'
          description: The largest depth along the path, for every scene object (0 included).
        trace:
          type: array
          description: |
            One sample per pose, in order; absent with `"trace": false`.
          minItems: 1
          items:
            $ref: '#/components/schemas/TraceSample'
    # ------------------------------------------------------------ fidelity
    FidelityRequest:
      description: |
        `{"plan_id": …}` alone, or a path document (`FidelityPath`).
      oneOf:
        - $ref: '#/components/schemas/FidelityByPlan'
        - $ref: '#/components/schemas/FidelityPath'
    FidelityByPlan:
      type: object
      description: A plan of this scene that succeeded; its trace is the path.
      additionalProperties: false
      required: [plan_id]
      properties:
        plan_id:
          $ref: '#/components/schemas/PlanIdValue'
    FidelityPath:
      type: object
      description: |
        An evaluate request's path (`EvaluateRequest`: all d+1
        `control_points`, sampled at `steps` poses, or explicit `tips`) and
        an optional `bounding_box`: every control point, or every tip, must
        lie in it (else a 422 at `/control_points/<i>` or `/tips/<i>`).
        Without it the box is the scene's bounds grown by the plans' default
        margin. `trace` is accepted and ignored: the report always has its
        trace.
      additionalProperties: false
      required: [entry_point]
      properties:
        entry_point:
          $ref: '#/components/schemas/Vec3'
        probe:
          $ref: '#/components/schemas/Probe'
        engine:
          $ref: '#/components/schemas/Engine'
        control_points:
          type: array
          minItems: 2
          maxItems: 16
          items:
            $ref: '#/components/schemas/Vec3'
        steps:
          $ref: '#/components/schemas/Steps'
        tips:
          type: array
          minItems: 1
          maxItems: 100000
          items:
            $ref: '#/components/schemas/Vec3'
        trace:
          type: boolean
        bounding_box:
          $ref: '#/components/schemas/Box'
      oneOf:
        - required: [control_points]
        - required: [tips]
      dependentRequired:
        steps: [control_points]
      allOf:
        - $ref: '#/components/schemas/ReferenceEngineNeedsPrism'
    FidelityCountFields:
      type: object
      required: [pairs, phantom, missed, rate, max_model_depth, max_true_depth]
      properties:
        pairs:
          type: integer
          minimum: 0
          description: Pose-organ pairs where the model or the true surface says contact.
        phantom:
          type: integer
          minimum: 0
          description: Pairs with model depth > 0 where the probe is at least `threshold_mm` clear of the true organ.
        missed:
          type: integer
          minimum: 0
          description: Pairs where the probe is at least `threshold_mm` inside the true organ and the model depth is 0.
        rate:
          type: number
          minimum: 0
          maximum: 1
          description: (phantom + missed) / pairs; 0 without pairs.
        max_model_depth:
          type: number
          minimum: 0
          description: mm, unweighted.
        max_true_depth:
          type: number
          minimum: 0
          description: mm, the deepest the probe body goes into the true organ.
    FidelityCounts:
      allOf:
        - $ref: '#/components/schemas/FidelityCountFields'
      unevaluatedProperties: false
    FidelityReport:
      type: object
      description: |
        Only the organs with a source surface are measured; `without_source`
        names the others. Each trace sample lists the organs that the model
        or the true surface puts within `cutoff_mm` of the probe; the rest
        are clear by both.
      additionalProperties: false
      required: [scene_id, threshold_mm, tolerance_mm, cutoff_mm, poses, totals, by_object,
                 without_source, trace]
      properties:
        scene_id:
          $ref: '#/components/schemas/SceneIdValue'
        plan_id:
          description: The plan measured, when the request named one.
          $ref: '#/components/schemas/PlanIdValue'
        threshold_mm:
          type: number
          description: A disagreement is one by at least this much.
        tolerance_mm:
          type: number
          description: Every true distance is within this of exact.
        cutoff_mm:
          type: number
          description: A probe farther than this from an organ is only "clear".
        poses:
          type: integer
          minimum: 1
        totals:
          $ref: '#/components/schemas/FidelityCounts'
        by_object:
          type: array
          description: Every scene object, in the scene's order.
          items:
            allOf:
              - $ref: '#/components/schemas/FidelityCountFields'
            required: [name, source]
            properties:
              name:
                $ref: '#/components/schemas/Name'
              source:
                type: boolean
                description: Whether the object has a true surface (and was measured).
            unevaluatedProperties: false
        without_source:
          type: array
          items:
            $ref: '#/components/schemas/Name'
        trace:
          type: array
          description: One sample a pose, in order.
          minItems: 1
          items:
            type: object
            additionalProperties: false
            required: [tip, organs]
            properties:
              u:
                description: Absent for explicit tips.
                type: number
                minimum: 0
                maximum: 1
              tip:
                $ref: '#/components/schemas/Vec3'
              organs:
                type: array
                description: Ascending by the scene's object order.
                items:
                  type: object
                  additionalProperties: false
                  required: [name, model_depth, true_distance, agreement]
                  properties:
                    name:
                      $ref: '#/components/schemas/Name'
                    model_depth:
                      type: number
                      minimum: 0
                      description: mm, unweighted (PD_o).
                    true_distance:
                      type: number
                      description: mm from the probe body to the true surface; negative inside.
                    agreement:
                      type: string
                      enum: [contact, clear, graze, phantom, missed]
                      description: |
                        `contact`: both say contact; `clear`: neither does;
                        `graze`: one does, the other is off by less than
                        `threshold_mm`; `phantom`: the model says contact,
                        the probe is clear of the true organ; `missed`: the
                        probe is inside the true organ, the model depth is 0.
    SourceSurfaces:
      type: object
      additionalProperties: false
      required: [objects]
      properties:
        objects:
          type: array
          description: One per imported object, in the scene's order.
          items:
            type: object
            additionalProperties: false
            required: [name, vertices, triangles]
            properties:
              name:
                $ref: '#/components/schemas/Name'
              vertices:
                type: array
                description: '[x0, y0, z0, x1, ...] in mm (LPS), flat; a multiple of 3.'
                items:
                  type: number
              triangles:
                type: array
                description: Vertex indices, flat, 3 a triangle, counter-clockwise seen from outside.
                items:
                  type: integer
                  minimum: 0
    # ------------------------------------------------------------ result
    Result:
      type: object
      description: The result document of a plan, as `mirsplan plan` writes it.
      additionalProperties: false
      required: [status, timed_out, control_points, initial_cost, cost, cost_per_step, evaluations,
                 restarts, elapsed_ms, feasible, max_penetration_by_object, trace, convergence]
      properties:
        status:
          type: string
          enum: [succeeded, cancelled]
        timed_out:
          type: boolean
          description: The wall-time budget ended the search.
        control_points:
          type: array
          description: All d+1 control points.
          minItems: 2
          maxItems: 16
          items:
            $ref: '#/components/schemas/Vec3'
        initial_cost:
          type: number
          minimum: 0
          description: G(x0).
        cost:
          type: number
          minimum: 0
          description: G of the result, never above initial_cost unless `objective` is present.
        cost_per_step:
          type: number
          minimum: 0
          description: G/S.
        evaluations:
          type: integer
          minimum: 0
        restarts:
          type: integer
          minimum: 0
        elapsed_ms:
          type: number
          minimum: 0
        feasible:
          type: boolean
        max_penetration_by_object:
          $ref: '#/components/schemas/PerObject'
        trace:
          type: array
          minItems: 2
          items:
            allOf:
              - $ref: '#/components/schemas/TraceSample'
            required: [u]
        objective:
          type: object
          description: |
            Present only when `safety_margin` or `length_weight` is set: the
            objective J that was minimised (G plus those terms). Then
            `convergence` follows J, `value` is never above `initial_value`,
            and `cost` (G) may be above `initial_cost`.
          additionalProperties: false
          required: [safety_margin, length_weight, initial_value, value, path_length]
          properties:
            safety_margin:
              type: number
              minimum: 0
            length_weight:
              type: number
              minimum: 0
            initial_value:
              type: number
              minimum: 0
              description: J(x0).
            value:
              type: number
              minimum: 0
              description: J of the result.
            path_length:
              type: number
              minimum: 0
              description: The tip path's length over the samples (mm).
        convergence:
          type: array
          description: Every improvement of the best cost, thinned evenly to at most 256 points.
          maxItems: 256
          items:
            type: object
            additionalProperties: false
            required: [evaluation, cost]
            properties:
              evaluation:
                type: integer
                minimum: 1
              cost:
                type: number
                minimum: 0
    # ------------------------------------------------------------ plan resource
    PlanStatus:
      type: string
      enum: [queued, running, succeeded, failed, cancelled]
    Progress:
      type: object
      additionalProperties: false
      required: [evaluations, best_cost, restarts, elapsed_ms]
      properties:
        evaluations:
          type: integer
          minimum: 0
        best_cost:
          type: [number, 'null']
          description: |
            null until the first evaluation. The best value of the minimised
            objective: G, or J when `safety_margin` or `length_weight` is set
            (the final progress of a finished plan is its G).
        restarts:
          type: integer
          minimum: 0
        elapsed_ms:
          type: number
          minimum: 0
    PlanError:
      type: object
      additionalProperties: false
      required: [reason, message]
      properties:
        reason:
          type: string
          enum: [interrupted, scene_deleted, internal]
          description: >-
            `interrupted`: the plan was started `--max-attempts` times and each
            time its server stopped (died, or lost its lease) before it ended.
            `scene_deleted` is only in plans stored by earlier versions: a
            plan whose scene is deleted now ends `cancelled`.
        message:
          type: string
    PlanFields:
      description: The fields every plan representation has (all but `result`).
      type: object
      required: [id, scene_id, status, attempts, request, progress, created_at, started_at, finished_at, error]
      properties:
        id:
          $ref: '#/components/schemas/PlanIdValue'
        scene_id:
          $ref: '#/components/schemas/SceneIdValue'
        status:
          $ref: '#/components/schemas/PlanStatus'
        attempts:
          type: integer
          minimum: 0
          description: >-
            How many times a worker started the plan: 0 while it waits for its
            first start, 1 for a plan that ran once; more when its server died
            (or lost its lease) and another start re-ran it from the beginning.
        request:
          $ref: '#/components/schemas/PlanRequestAsRun'
        progress:
          $ref: '#/components/schemas/Progress'
        created_at:
          $ref: '#/components/schemas/Timestamp'
        started_at:
          oneOf:
            - $ref: '#/components/schemas/Timestamp'
            - type: 'null'
        finished_at:
          oneOf:
            - $ref: '#/components/schemas/Timestamp'
            - type: 'null'
        result:
          oneOf:
            - $ref: '#/components/schemas/Result'
            - type: 'null'
        error:
          oneOf:
            - $ref: '#/components/schemas/PlanError'
            - type: 'null'
      allOf:
        - if:
            properties:
              status:
                enum: [queued, running]
          then:
            properties:
              finished_at:
                type: 'null'
              result:
                type: 'null'
              error:
                type: 'null'
          else:
            properties:
              finished_at:
                $ref: '#/components/schemas/Timestamp'
        - if:
            properties:
              status:
                const: queued
          then:
            properties:
              started_at:
                type: 'null'
          else:
            if:
              properties:
                status:
                  const: running
            then:
              properties:
                started_at:
                  $ref: '#/components/schemas/Timestamp'
        - if:
            properties:
              status:
                const: succeeded
          then:
            properties:
              error:
                type: 'null'
              result:
                $ref: '#/components/schemas/Result'
                properties:
                  status:
                    const: succeeded
        - if:
            properties:
              status:
                const: cancelled
          then:
            description: Result is the best so far, or null when the plan never started.
            properties:
              error:
                type: 'null'
              result:
                oneOf:
                  - type: 'null'
                  - $ref: '#/components/schemas/Result'
                    properties:
                      status:
                        const: cancelled
        - if:
            properties:
              status:
                const: failed
          then:
            properties:
              error:
                $ref: '#/components/schemas/PlanError'
              result:
                type: 'null'
    Plan:
      description: |
        A plan job: its request as run, live progress, times, and once
        finished its result (succeeded, or cancelled with the best so far) or
        its error (failed).
      allOf:
        - $ref: '#/components/schemas/PlanFields'
      required: [result]
      unevaluatedProperties: false
    FinishedPlan:
      description: A plan that has ended.
      allOf:
        - $ref: '#/components/schemas/Plan'
      properties:
        status:
          enum: [succeeded, failed, cancelled]
    PlanListItem:
      description: A plan in a list, without `result` (absent).
      allOf:
        - $ref: '#/components/schemas/PlanFields'
      not:
        required: [result]
      unevaluatedProperties: false
    PlanList:
      type: object
      additionalProperties: false
      required: [items, next_page_token]
      properties:
        items:
          type: array
          items:
            $ref: '#/components/schemas/PlanListItem'
        next_page_token:
          type: [string, 'null']
          description: Pass as `page_token` for the next page; null on the last page.
    # ------------------------------------------------------------ events
    SlicerMarkups:
      type: object
      description: |
        A 3D Slicer markups file as `GET /v1/plans/{id}/export?format=slicer`
        writes it. It follows Slicer's published schema
        (`Modules/Loadable/Markups/Resources/Schema/markups-schema-v1.0.3.json`
        of github.com/Slicer/Slicer, named in `@schema`); this is the part of
        it mirsplan fills. `mirsplan` is an extra top-level field, which the
        schema allows and Slicer ignores.
      required: ['@schema', markups, mirsplan]
      properties:
        '@schema':
          type: string
          const: https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/Resources/Schema/markups-schema-v1.0.3.json#
        markups:
          type: array
          description: The tip path (`Curve`), then the entry point (`Fiducial`).
          minItems: 2
          maxItems: 2
          items:
            type: object
            required: [type, name, coordinateSystem, coordinateUnits, controlPoints]
            properties:
              type:
                enum: [Curve, Fiducial]
              name:
                type: string
              coordinateSystem:
                enum: [LPS, RAS]
              coordinateUnits:
                const: mm
              controlPoints:
                type: array
                items:
                  type: object
                  required: [id, label, position]
                  properties:
                    id:
                      type: string
                    label:
                      type: string
                    position:
                      $ref: '#/components/schemas/Vec3'
        mirsplan:
          type: object
          additionalProperties: false
          required: [plan, coordinate_system]
          properties:
            plan:
              $ref: '#/components/schemas/PlanIdValue'
            coordinate_system:
              type: string
              enum: [LPS, RAS, unknown]
              description: The scene's; `unknown` when it records none (the markups then say `LPS`).
            note:
              type: string
              description: Only for an unknown coordinate system.
    ProgressEvent:
      description: The data of an SSE `progress` event.
      type: object
      additionalProperties: false
      required: [evaluations, best_cost, restarts, elapsed_ms, status]
      properties:
        evaluations:
          type: integer
          minimum: 0
        best_cost:
          type: [number, 'null']
        restarts:
          type: integer
          minimum: 0
        elapsed_ms:
          type: number
          minimum: 0
        status:
          type: string
          enum: [queued, running]
    EndEvent:
      description: The data of the SSE `end` event, the stream's last.
      type: object
      additionalProperties: false
      required: [id, status]
      properties:
        id:
          $ref: '#/components/schemas/PlanIdValue'
        status:
          type: string
          enum: [succeeded, failed, cancelled]
    # ------------------------------------------------------------ port searches
    PortCandidates:
      type: object
      description: |
        The candidate trocar positions: either `points` (with optional unit
        or non-zero `normals`, outward, one per point; without them no
        angle test) or a triangle `surface` (the skin or the abdominal
        wall) sampled every `spacing` mm, optionally only within `radius`
        mm of `near`. At most 10,000 candidates.
      additionalProperties: false
      properties:
        points:
          type: array
          minItems: 1
          maxItems: 10000
          items:
            $ref: '#/components/schemas/Vec3'
        normals:
          type: array
          minItems: 1
          maxItems: 10000
          items:
            $ref: '#/components/schemas/Vec3'
        surface:
          type: object
          additionalProperties: false
          required: [vertices, triangles]
          properties:
            vertices:
              type: array
              minItems: 1
              items:
                $ref: '#/components/schemas/Vec3'
            triangles:
              type: array
              minItems: 1
              items:
                type: array
                minItems: 3
                maxItems: 3
                items:
                  type: integer
                  minimum: 0
        spacing:
          type: number
          minimum: 1
          default: 10
        near:
          $ref: '#/components/schemas/Vec3'
        radius:
          type: number
          exclusiveMinimum: 0
      oneOf:
        - required: [points]
        - required: [surface]
    PortSearchCreateRequest:
      type: object
      description: |
        The body of `POST /v1/port-searches`: the request `mirsplan ports
        --request` reads, plus `scene_id`. The plan settings mean what they
        mean in a plan request and are the same for every candidate;
        `optimizer.initial` may not be a list of control points.
      additionalProperties: false
      required: [scene_id, goal, candidates]
      properties:
        scene_id:
          type: string
          description: The scene to search on; an unknown one is a 422 at `/scene_id`.
        candidates:
          $ref: '#/components/schemas/PortCandidates'
        goal:
          $ref: '#/components/schemas/Vec3'
          description: The target; the last control point of every plan.
        start_depth:
          type: number
          minimum: 0
          default: 15
          description: mm from a candidate E towards the goal, its plan's start.
        max_angle:
          type: number
          minimum: 0
          maximum: 180
          default: 60
          description: >-
            Degrees: a candidate whose line E -> goal makes more with the
            surface's inward normal is rejected (`angle`).
        max_length:
          type: number
          exclusiveMinimum: 0
          default: 300
          description: mm; a candidate farther from the goal is rejected (`length`).
        top:
          type: integer
          minimum: 1
          maximum: 100
          default: 5
          description: How many ports the answer ranks, with their plans.
        prune:
          type: boolean
          default: true
          description: >-
            Skip a candidate whose lower bound shows it cannot enter the top;
            never changes the top.
        degree:
          $ref: '#/components/schemas/Degree'
        steps:
          $ref: '#/components/schemas/Steps'
        bounding_box:
          $ref: '#/components/schemas/Box'
        probe:
          $ref: '#/components/schemas/Probe'
        optimizer:
          $ref: '#/components/schemas/Optimizer'
        engine:
          $ref: '#/components/schemas/Engine'
        safety_margin:
          $ref: '#/components/schemas/SafetyMargin'
        length_weight:
          $ref: '#/components/schemas/LengthWeight'
      allOf:
        - $ref: '#/components/schemas/ReferenceEngineNeedsPrism'
    PortSearchRequestAsRun:
      type: object
      description: >-
        The request as run: every default explicit, and the candidates as
        points with their normals (a surface as it was sampled).
      additionalProperties: false
      required: [goal, candidates, start_depth, max_angle, max_length, top, prune, degree, steps,
                 bounding_box, probe, optimizer, engine]
      properties:
        candidates:
          description: >-
            The candidates as points with their normals; in the items of a
            list, only their `count`.
          oneOf:
            - type: object
              additionalProperties: false
              required: [points]
              properties:
                points:
                  type: array
                  items:
                    $ref: '#/components/schemas/Vec3'
                normals:
                  type: array
                  items:
                    $ref: '#/components/schemas/Vec3'
            - type: object
              additionalProperties: false
              required: [count]
              properties:
                count:
                  type: integer
                  minimum: 1
        goal:
          $ref: '#/components/schemas/Vec3'
          description: The target; the last control point of every plan.
        start_depth:
          type: number
          minimum: 0
          default: 15
          description: mm from a candidate E towards the goal, its plan's start.
        max_angle:
          type: number
          minimum: 0
          maximum: 180
          default: 60
          description: >-
            Degrees: a candidate whose line E -> goal makes more with the
            surface's inward normal is rejected (`angle`).
        max_length:
          type: number
          exclusiveMinimum: 0
          default: 300
          description: mm; a candidate farther from the goal is rejected (`length`).
        top:
          type: integer
          minimum: 1
          maximum: 100
          default: 5
          description: How many ports the answer ranks, with their plans.
        prune:
          type: boolean
          default: true
          description: >-
            Skip a candidate whose lower bound shows it cannot enter the top;
            never changes the top.
        degree:
          $ref: '#/components/schemas/Degree'
        steps:
          $ref: '#/components/schemas/Steps'
        bounding_box:
          $ref: '#/components/schemas/Box'
        probe:
          $ref: '#/components/schemas/ProbeAsRun'
        optimizer:
          $ref: '#/components/schemas/OptimizerAsRun'
        engine:
          $ref: '#/components/schemas/Engine'
        safety_margin:
          $ref: '#/components/schemas/SafetyMargin'
        length_weight:
          $ref: '#/components/schemas/LengthWeight'
    PortCandidateOutcome:
      type: object
      additionalProperties: false
      required: [entry_point, outcome, length]
      properties:
        entry_point:
          $ref: '#/components/schemas/Vec3'
        outcome:
          type: string
          enum: [planned, pruned, cancelled, angle, length, too_close, box]
          description: >-
            `planned`; `pruned` (its lower bound could not reach the top);
            `cancelled` (the search stopped first); or the rule that rejected
            it: `angle`, `length`, `too_close` (no room for the start), `box`
            (its start is outside the bounding box).
        normal:
          $ref: '#/components/schemas/Vec3'
        length:
          type: number
          minimum: 0
          description: mm from E to the goal.
        angle:
          type: number
          minimum: 0
          maximum: 180
          description: Degrees between E -> goal and the inward normal (with a normal only).
        lower_bound:
          type: number
          minimum: 0
          description: Not rejected; no path from this port costs less.
        cost:
          type: number
          minimum: 0
          description: (planned) its plan's G.
        objective:
          type: number
          minimum: 0
        feasible:
          type: boolean
    RankedPort:
      type: object
      additionalProperties: false
      required: [rank, candidate, entry_point, start, length, cost, cost_per_step, objective,
                 feasible, max_penetration_by_object, control_points, evaluations, plan_request]
      properties:
        rank:
          type: integer
          minimum: 1
        candidate:
          type: integer
          minimum: 0
          description: Index into `candidates`.
        entry_point:
          $ref: '#/components/schemas/Vec3'
        start:
          $ref: '#/components/schemas/Vec3'
        length:
          type: number
        angle:
          type: number
        cost:
          type: number
          minimum: 0
        cost_per_step:
          type: number
          minimum: 0
        objective:
          type: number
          minimum: 0
        feasible:
          type: boolean
        max_penetration_by_object:
          $ref: '#/components/schemas/PerObject'
        control_points:
          type: array
          items:
            $ref: '#/components/schemas/Vec3'
        evaluations:
          type: integer
          minimum: 0
        plan_request:
          $ref: '#/components/schemas/PlanRequestAsRun'
          description: The plain plan request that gives this port's plan, bit for bit.
    PortSearchResult:
      type: object
      additionalProperties: false
      required: [status, goal, counts, ports, candidates, elapsed_ms]
      properties:
        status:
          type: string
          enum: [succeeded, cancelled]
          description: cancelled (by DELETE or the time cap) keeps the ports planned so far.
        goal:
          $ref: '#/components/schemas/Vec3'
        counts:
          type: object
          additionalProperties: false
          required: [candidates, planned, pruned, cancelled, rejected]
          properties:
            candidates:
              type: integer
            planned:
              type: integer
            pruned:
              type: integer
            cancelled:
              type: integer
            rejected:
              type: object
              additionalProperties: false
              required: [angle, length, too_close, box]
              properties:
                angle:
                  type: integer
                length:
                  type: integer
                too_close:
                  type: integer
                box:
                  type: integer
        ports:
          type: array
          description: The best `top` ports, feasible first, then by objective.
          items:
            $ref: '#/components/schemas/RankedPort'
        candidates:
          type: array
          description: Every candidate's outcome, in request order (a heat map).
          items:
            $ref: '#/components/schemas/PortCandidateOutcome'
        elapsed_ms:
          type: number
          minimum: 0
    PortSearchProgress:
      type: object
      additionalProperties: false
      required: [candidates_done, candidates_total, best_cost, best_feasible, elapsed_ms]
      properties:
        candidates_done:
          type: integer
          minimum: 0
          description: Candidates settled (planned, pruned or rejected).
        candidates_total:
          type: integer
          minimum: 0
          description: 0 until the search starts.
        best_cost:
          type: [number, 'null']
          description: The best port's objective so far; null before the first plan ends.
        best_feasible:
          type: boolean
        elapsed_ms:
          type: number
          minimum: 0
    PortSearchError:
      type: object
      additionalProperties: false
      required: [reason, message]
      properties:
        reason:
          type: string
          enum: [interrupted, time_limit, internal]
          description: >-
            `interrupted` as for plans; `time_limit`: the search ran past
            `--max-plan-seconds`, and `result` holds the ports planned by then.
        message:
          type: string
    PortSearchFields:
      description: The fields every port search representation has (all but `result`).
      type: object
      required: [id, scene_id, status, attempts, request, progress, created_at, started_at, finished_at, error]
      properties:
        id:
          $ref: '#/components/schemas/PortSearchIdValue'
        scene_id:
          $ref: '#/components/schemas/SceneIdValue'
        status:
          $ref: '#/components/schemas/PlanStatus'
        attempts:
          type: integer
          minimum: 0
        request:
          $ref: '#/components/schemas/PortSearchRequestAsRun'
        progress:
          $ref: '#/components/schemas/PortSearchProgress'
        created_at:
          $ref: '#/components/schemas/Timestamp'
        started_at:
          oneOf:
            - $ref: '#/components/schemas/Timestamp'
            - type: 'null'
        finished_at:
          oneOf:
            - $ref: '#/components/schemas/Timestamp'
            - type: 'null'
        result:
          oneOf:
            - $ref: '#/components/schemas/PortSearchResult'
            - type: 'null'
        error:
          oneOf:
            - $ref: '#/components/schemas/PortSearchError'
            - type: 'null'
      allOf:
        - if:
            properties:
              status:
                enum: [queued, running]
          then:
            properties:
              finished_at:
                type: 'null'
              result:
                type: 'null'
              error:
                type: 'null'
          else:
            properties:
              finished_at:
                $ref: '#/components/schemas/Timestamp'
        - if:
            properties:
              status:
                const: succeeded
          then:
            properties:
              error:
                type: 'null'
              result:
                $ref: '#/components/schemas/PortSearchResult'
                properties:
                  status:
                    const: succeeded
        - if:
            properties:
              status:
                const: cancelled
          then:
            properties:
              error:
                type: 'null'
        - if:
            properties:
              status:
                const: failed
          then:
            properties:
              error:
                $ref: '#/components/schemas/PortSearchError'
    PortSearch:
      description: |
        A port search job: its request as run, live progress, times, and
        once finished its result (succeeded; cancelled or out of time with
        the ports so far) or its error.
      allOf:
        - $ref: '#/components/schemas/PortSearchFields'
      required: [result]
      unevaluatedProperties: false
    FinishedPortSearch:
      description: A port search that has ended.
      allOf:
        - $ref: '#/components/schemas/PortSearch'
      properties:
        status:
          enum: [succeeded, failed, cancelled]
    PortSearchListItem:
      description: >-
        A port search in a list, without `result` (absent), its request's
        candidates as `{"count": N}`.
      allOf:
        - $ref: '#/components/schemas/PortSearchFields'
      not:
        required: [result]
      unevaluatedProperties: false
    PortSearchList:
      type: object
      additionalProperties: false
      required: [items, next_page_token]
      properties:
        items:
          type: array
          items:
            $ref: '#/components/schemas/PortSearchListItem'
        next_page_token:
          type: [string, 'null']
    PortSearchProgressEvent:
      description: The data of a port search's SSE `progress` event, its progress and status.
      type: object
      additionalProperties: false
      required: [candidates_done, candidates_total, best_cost, best_feasible, elapsed_ms, status]
      properties:
        candidates_done:
          type: integer
          minimum: 0
        candidates_total:
          type: integer
          minimum: 0
        best_cost:
          type: [number, 'null']
        best_feasible:
          type: boolean
        elapsed_ms:
          type: number
          minimum: 0
        status:
          type: string
          enum: [queued, running]
    PortSearchEndEvent:
      type: object
      additionalProperties: false
      required: [id, status]
      properties:
        id:
          $ref: '#/components/schemas/PortSearchIdValue'
        status:
          type: string
          enum: [succeeded, failed, cancelled]
    # ------------------------------------------------------------ operations
    Health:
      type: object
      additionalProperties: false
      required: [status]
      properties:
        status:
          const: ok
    Ready:
      type: object
      additionalProperties: false
      required: [status]
      properties:
        status:
          const: ready
    NotReady:
      type: object
      additionalProperties: false
      required: [status, reasons]
      properties:
        status:
          const: not ready
        reasons:
          type: array
          minItems: 1
          items:
            type: string
    # ------------------------------------------------------------ errors
    FieldError:
      type: object
      additionalProperties: false
      required: [pointer, message]
      properties:
        pointer:
          type: string
          description: RFC 6901 JSON pointer into the body; "" for the whole body.
          pattern: '^(/.*)?$'
        message:
          type: string
          minLength: 1
    Problem:
      type: object
      description: |
        RFC 9457 problem details. `type` is `urn:mirsplan:problem:<kind>`;
        each kind has one status:

        | kind | status | when |
        |---|---|---|
        | malformed-json | 400 | the body is not JSON (errors: one at pointer "") |
        | bad-request | 400 | a bad query parameter, or a multipart body that does not parse |
        | unauthorized | 401 | no or a wrong bearer token (with `WWW-Authenticate: Bearer`) |
        | forbidden | 403 | a `read`-scoped token on a method other than GET |
        | not-found | 404 | unknown path, scene or plan |
        | method-not-allowed | 405 | a known path with a wrong method (with `Allow`) |
        | conflict | 409 | a plan's scene was deleted while the plan was submitted (nothing stored) |
        | payload-too-large | 413 | the body is over `--max-body-bytes` |
        | unsupported-media-type | 415 | a body that is not `application/json` (`multipart/form-data` for `/v1/scenes:import`) |
        | validation | 422 | JSON that is not a valid document (errors: every problem) |
        | queue-full | 429 | the job queue is full (with `Retry-After`) |
        | token-limit | 429 | the token has `--max-plans-per-token` plans queued or running (with `Retry-After`) |
        | shutting-down | 503 | the server is stopping |
        | store-unavailable | 503 | the database cannot be reached; nothing was changed (with `Retry-After`) |
        | busy | 503 | too many `?wait=` calls and event streams are open (with `Retry-After`) |
        | internal | 500 | a bug; should never happen |

        `errors` is present exactly for `malformed-json` and `validation`.
      required: [type, title, status, detail, request_id]
      properties:
        type:
          type: string
          enum:
            - urn:mirsplan:problem:malformed-json
            - urn:mirsplan:problem:bad-request
            - urn:mirsplan:problem:unauthorized
            - urn:mirsplan:problem:forbidden
            - urn:mirsplan:problem:not-found
            - urn:mirsplan:problem:method-not-allowed
            - urn:mirsplan:problem:conflict
            - urn:mirsplan:problem:payload-too-large
            - urn:mirsplan:problem:unsupported-media-type
            - urn:mirsplan:problem:validation
            - urn:mirsplan:problem:queue-full
            - urn:mirsplan:problem:token-limit
            - urn:mirsplan:problem:shutting-down
            - urn:mirsplan:problem:store-unavailable
            - urn:mirsplan:problem:busy
            - urn:mirsplan:problem:internal
        title:
          type: string
          minLength: 1
        status:
          type: integer
          minimum: 400
          maximum: 599
        detail:
          type: string
        errors:
          type: array
          minItems: 1
          items:
            $ref: '#/components/schemas/FieldError'
        request_id:
          $ref: '#/components/schemas/RequestId'
      allOf:
        - if:
            properties:
              type:
                enum: [urn:mirsplan:problem:malformed-json, urn:mirsplan:problem:validation]
          then:
            required: [errors]
          else:
            not:
              required: [errors]
        - if: {properties: {type: {const: 'urn:mirsplan:problem:malformed-json'}}}
          then: {properties: {status: {const: 400}}}
        - if: {properties: {type: {const: 'urn:mirsplan:problem:bad-request'}}}
          then: {properties: {status: {const: 400}}}
        - if: {properties: {type: {const: 'urn:mirsplan:problem:unauthorized'}}}
          then: {properties: {status: {const: 401}}}
        - if: {properties: {type: {const: 'urn:mirsplan:problem:forbidden'}}}
          then: {properties: {status: {const: 403}}}
        - if: {properties: {type: {const: 'urn:mirsplan:problem:not-found'}}}
          then: {properties: {status: {const: 404}}}
        - if: {properties: {type: {const: 'urn:mirsplan:problem:method-not-allowed'}}}
          then: {properties: {status: {const: 405}}}
        - if: {properties: {type: {const: 'urn:mirsplan:problem:conflict'}}}
          then: {properties: {status: {const: 409}}}
        - if: {properties: {type: {const: 'urn:mirsplan:problem:payload-too-large'}}}
          then: {properties: {status: {const: 413}}}
        - if: {properties: {type: {const: 'urn:mirsplan:problem:unsupported-media-type'}}}
          then: {properties: {status: {const: 415}}}
        - if: {properties: {type: {const: 'urn:mirsplan:problem:validation'}}}
          then: {properties: {status: {const: 422}}}
        - if: {properties: {type: {const: 'urn:mirsplan:problem:queue-full'}}}
          then: {properties: {status: {const: 429}}}
        - if: {properties: {type: {const: 'urn:mirsplan:problem:token-limit'}}}
          then: {properties: {status: {const: 429}}}
        - if: {properties: {type: {const: 'urn:mirsplan:problem:shutting-down'}}}
          then: {properties: {status: {const: 503}}}
        - if: {properties: {type: {const: 'urn:mirsplan:problem:store-unavailable'}}}
          then: {properties: {status: {const: 503}}}
        - if: {properties: {type: {const: 'urn:mirsplan:problem:busy'}}}
          then: {properties: {status: {const: 503}}}
        - if: {properties: {type: {const: 'urn:mirsplan:problem:internal'}}}
          then: {properties: {status: {const: 500}}}
      examples:
        - type: urn:mirsplan:problem:validation
          title: The document is not valid
          status: 422
          detail: 2 errors in the plan request
          errors:
            - pointer: /degre
              message: 'unknown field; allowed here: "entry_point", "start", "goal", "degree", "steps", "bounding_box", "probe", "optimizer", "engine", "scene_id"'
            - pointer: /steps
              message: must be an integer from 2 to 10000 (got 1)
          request_id: 4bf92f3577b34da6
