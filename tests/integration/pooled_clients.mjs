// Node's pooled HTTP clients against a running mirsplan-server, for
// pooled_clients.py (issue 26): each slot keeps one connection in its pool,
// POSTs the example scene, then for each of its pauses idles that long and
// POSTs (and DELETEs) the scene again on the kept connection.
//
//   node pooled_clients.mjs PLAN.json    (PLAN: {url, scene, fetch: [[pause s, ...], ...], agent: [...]})
//
// Two clients: fetch (undici's pool; each slot a worker thread, so that it
// has a pool of its own) and http.request with a keep-alive Agent of one
// socket (which reports whether a request went on a reused socket). Prints
// one JSON line a try: {client, pause, ok, status, reused, error}.
import http from "node:http";
import { readFileSync } from "node:fs";
import { Worker, isMainThread, parentPort, workerData } from "node:worker_threads";

const sleep = (s) => new Promise((resolve) => setTimeout(resolve, s * 1000));

// One POST and DELETE of the scene by fetch; the status of the POST.
async function fetchTry(url, scene) {
  const post = await fetch(url + "/v1/scenes", {
    method: "POST",
    headers: { "Content-Type": "application/json" },
    body: scene,
  });
  const doc = await post.json();
  if (post.status !== 201) return { status: post.status, error: JSON.stringify(doc).slice(0, 300) };
  const del = await fetch(url + "/v1/scenes/" + doc.id, { method: "DELETE" });
  await del.arrayBuffer();
  if (del.status !== 204) return { status: del.status, error: "DELETE answered " + del.status };
  return { status: post.status };
}

function agentRequest(agent, url, method, path, body) {
  return new Promise((resolve, reject) => {
    const req = http.request(url + path, { method, agent, headers: body ? { "Content-Type": "application/json" } : {} });
    req.on("response", (res) => {
      const chunks = [];
      res.on("data", (c) => chunks.push(c));
      res.on("end", () =>
        resolve({ status: res.statusCode, body: Buffer.concat(chunks).toString(), reused: req.reusedSocket }),
      );
      res.on("error", reject);
    });
    req.on("error", reject);
    req.end(body);
  });
}

async function agentTry(agent, url, scene) {
  const post = await agentRequest(agent, url, "POST", "/v1/scenes", scene);
  if (post.status !== 201) return { status: post.status, reused: post.reused, error: post.body.slice(0, 300) };
  const id = JSON.parse(post.body).id;
  const del = await agentRequest(agent, url, "DELETE", "/v1/scenes/" + id);
  if (del.status !== 204) return { status: del.status, reused: post.reused, error: "DELETE answered " + del.status };
  return { status: post.status, reused: post.reused };
}

// The tries of one slot in order; a failed try is reported, and the slot goes on.
async function runSlot(client, url, scene, pauses, report) {
  const agent = client === "agent" ? new http.Agent({ keepAlive: true, maxSockets: 1 }) : null;
  const once = () => (agent ? agentTry(agent, url, scene) : fetchTry(url, scene));
  const first = await once().catch((e) => ({ error: String(e.cause ?? e) }));
  if (first.error) report({ client, pause: null, ok: false, ...first });
  for (const pause of pauses) {
    await sleep(pause);
    const result = await once().catch((e) => ({ error: String(e.cause ?? e) }));
    report({ client, pause, ok: !result.error && result.status === 201, ...result });
  }
  agent?.destroy();
}

if (isMainThread) {
  const plan = JSON.parse(readFileSync(process.argv[2], "utf8"));
  const scene = readFileSync(plan.scene);
  const report = (line) => process.stdout.write(JSON.stringify(line) + "\n");
  const slots = [];
  for (const pauses of plan.fetch) {
    slots.push(
      new Promise((resolve, reject) => {
        const worker = new Worker(new URL(import.meta.url), { workerData: { url: plan.url, scene: plan.scene, pauses } });
        worker.on("message", report);
        worker.on("error", reject);
        worker.on("exit", resolve);
      }),
    );
  }
  for (const pauses of plan.agent) slots.push(runSlot("agent", plan.url, scene, pauses, report));
  await Promise.all(slots);
} else {
  const { url, scene, pauses } = workerData;
  await runSlot("fetch", url, readFileSync(scene), pauses, (line) => parentPort.postMessage(line));
}
