import { describe, expect, it } from "vitest";
import { SseParser } from "./sse";

describe("SseParser", () => {
  it("parses the server's progress and end events", () => {
    const p = new SseParser();
    const evs = p.push('event: progress\ndata: {"evaluations": 812}\n\nevent: end\ndata: {"id": "pl_1", "status": "succeeded"}\n\n');
    expect(evs).toEqual([
      { event: "progress", data: '{"evaluations": 812}', id: "" },
      { event: "end", data: '{"id": "pl_1", "status": "succeeded"}', id: "" },
    ]);
  });

  it("joins chunks split mid-line and mid-field", () => {
    const p = new SseParser();
    expect(p.push("eve")).toEqual([]);
    expect(p.push("nt: progress\nda")).toEqual([]);
    expect(p.push('ta: {"a":')).toEqual([]);
    expect(p.push(' 1}\n')).toEqual([]);
    expect(p.push("\n")).toEqual([{ event: "progress", data: '{"a": 1}', id: "" }]);
  });

  it("takes CR LF split across chunks as one line end, and lone CRs", () => {
    const p = new SseParser();
    expect(p.push("data: x\r")).toEqual([]);
    expect(p.push("\n\r")).toEqual([{ event: "message", data: "x", id: "" }]);
    expect(p.push("\ndata: y\r\r")).toEqual([{ event: "message", data: "y", id: "" }]);
  });

  it("ignores comments, unknown fields and blocks without data; joins data lines", () => {
    const p = new SseParser();
    const evs = p.push(": keep-alive\n\nretry: 100\nfoo: bar\n\nid: 7\ndata: one\ndata:two\ndata\n\n");
    expect(evs).toEqual([{ event: "message", data: "one\ntwo\n", id: "7" }]);
  });

  it("resets the event name after each event", () => {
    const p = new SseParser();
    expect(p.push("event: end\ndata: a\n\ndata: b\n\n").map((e) => e.event)).toEqual(["end", "message"]);
  });
});
