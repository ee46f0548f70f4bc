// The hash routes: #/ scenes, #/scenes/{id}, #/plans/{id}, #/compare/{a}/{b}.

export type Route =
  | { kind: "scenes" }
  | { kind: "scene"; id: string }
  | { kind: "plan"; id: string }
  | { kind: "compare"; a: string; b: string };

export function parseRoute(hash: string): Route {
  const path = hash.replace(/^#/, "").replace(/^\/+/, "").replace(/\/+$/, "");
  const parts = path === "" ? [] : path.split("/").map(decodeURIComponent);
  if (parts.length === 2 && parts[0] === "scenes" && parts[1]) return { kind: "scene", id: parts[1] };
  if (parts.length === 2 && parts[0] === "plans" && parts[1]) return { kind: "plan", id: parts[1] };
  if (parts.length === 3 && parts[0] === "compare" && parts[1] && parts[2]) return { kind: "compare", a: parts[1], b: parts[2] };
  return { kind: "scenes" };
}

export function routeHash(r: Route): string {
  const e = encodeURIComponent;
  switch (r.kind) {
    case "scenes":
      return "#/";
    case "scene":
      return `#/scenes/${e(r.id)}`;
    case "plan":
      return `#/plans/${e(r.id)}`;
    case "compare":
      return `#/compare/${e(r.a)}/${e(r.b)}`;
  }
}
