#!/usr/bin/env python3
"""Writes the seed corpora of tests/fuzz/corpus/<harness>/ (committed; run
this again after changing it). Seeds are the shipped examples cut down to a
few points, the documents the unit and integration tests use, and the bad
inputs they send (tests/api/*_test.cpp, tests/integration/test_server.py),
scaled down where the test makes them huge. Deterministic: same files on
every run. Usage: tests/fuzz/make_corpus.py"""
import gzip
import json
import random
import shutil
import struct
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
CORPUS = HERE / "corpus"


def compact(doc):
    return json.dumps(doc, separators=(",", ":")).encode()


def cube(x=0, y=0, z=0, s=10):
    return [[x + s * (i & 1), y + s * (i >> 1 & 1), z + s * (i >> 2 & 1)] for i in range(8)]


# ------------------------------------------------------------------ scene

def shipped_scene_cut_down(path, points_per_part=8, parts_per_object=2):
    doc = json.loads(path.read_text())
    for obj in doc["objects"]:
        if "points" in obj:
            obj["points"] = obj["points"][:points_per_part]
        else:
            obj["parts"] = [{"points": p["points"][:points_per_part]} for p in obj["parts"][:parts_per_object]]
    return doc


def scene_seeds():
    pts = json.dumps(cube(0, 0, 0, 1))
    good = '{"name": "a", "stiffness": 1, "points": %s}' % pts
    kcube = "[0,0,0],[1,0,0],[0,1,0],[1,1,0],[0,0,1],[1,0,1],[0,1,1],[1,1,1]"
    obj = lambda points: '{"objects":[{"name":"liver","stiffness":2,"points":[%s]}]}' % points
    seeds = {
        "synthetic-abdomen": compact(shipped_scene_cut_down(REPO / "clients/examples/synthetic-abdomen.scene.json")),
        "one-organ": (REPO / "tests/consumer/one-organ.scene.json").read_bytes(),
        # tests/api/documents/test_scene_text.cpp: every field, both forms, JSON's whitespace.
        "all-fields": (' {\n\t"name" : "abdomen-1.v2",\r\n "objects": [ {"parts": [{"points": [' + kcube +
                       ']}, {"points": [' + kcube + ',[0.5,0.5,2]]}], "max_penetration": 0, "stiffness": 2.5,'
                       ' "name": "liver"}, {"name": "kidney_L", "stiffness": 1e1, "points": [' + kcube + ']}]} \n').encode(),
        "coordinate-system": ('{"coordinate_system": "RAS", "name": "ras", "objects": [{"name": "liver", '
                              '"stiffness": 2, "points": [' + kcube + ']}]}').encode(),
        "number-edges": obj(kcube + ",[-0,-0.0,-0e0],[0.1,1E2,1e+2],[1.5e-3,-2.5E-7,123456789012345678901]").encode(),
        "double-range": obj(kcube + ",[4.9e-324,2.2250738585072014e-308,1.7976931348623157e308]").encode(),
        "big-integers": obj(kcube + ",[9007199254740993,-9223372036854775809,18446744073709551617]").encode(),
        "long-decimals": obj(kcube + ",[0.30000000000000004,3.141592653589793238462643383279,1e-320]").encode(),
        "escaped-key": ('{"objects":[{"na\\u006de":"liver","stiffness":2,"points":[' + kcube + ']}]}').encode(),
        "bom": b"\xef\xbb\xbf" + obj(kcube).encode(),
        "coplanar-part": ('{"objects":[{"name":"liver","stiffness":2,"parts":[{"points":[' + kcube +
                          ']},{"points":[[0,0,0],[1,0,0],[0,1,0],[1,1,0]]}]}]}').encode(),
        # tests/integration/test_server.py, malformed bodies (the deep ones shallower).
        "truncated": b'{"objects": [{"name": "a", "stiffness": 1, "points": [[0,0,0],',
        "empty": b"",
        "not-json": b"objects: []",
        "trailing-garbage": ('{"objects": [%s]} x' % good).encode(),
        "deep-arrays": b"[" * 2000 + b"]" * 2000,
        "deep-objects": b'{"a":' * 1000 + b"1" + b"}" * 1000,
        "unclosed-deep": b"[" * 4000,
        "1e400": ('{"objects": [{"name": "a", "stiffness": 1e400, "points": %s}]}' % pts).encode(),
        "minus-1e400-in-a-point": ('{"objects": [{"name": "a", "stiffness": 1, "points": [[0,0,-1e400], %s}]}' % pts[1:]).encode(),
        "nan": ('{"objects": [{"name": "a", "stiffness": NaN, "points": %s}]}' % pts).encode(),
        "invalid-utf8": b'{"name": "\xff\xfe\xfd", "objects": []}',
        "objects-a-string": b'{"objects": "liver"}',
        "name-a-number": ('{"name": 7, "objects": [%s]}' % good).encode(),
        "top-level-array": b"[1, 2, 3]",
        "stiffness-a-string": ('{"objects": [{"name": "a", "stiffness": "2", "points": %s}]}' % pts).encode(),
        "unknown-nested-field": ('{"objects": [{"name": "a", "stiffness": 1, "colour": "red", "points": %s}]}' % pts).encode(),
        "three-points": b'{"objects": [{"name": "a", "stiffness": 1, "points": [[0,0,0],[1,0,0],[0,1,0]]}]}',
        "duplicate-names": ('{"objects": [%s, %s]}' % (good, good)).encode(),
        "duplicate-keys": ('{"objects": [%s], "objects": []}' % good).encode(),
        "long-name": ('{"name": "%s", "objects": [%s]}' % ("n" * 300, good)).encode(),
        "parts-and-points": ('{"objects":[{"name":"l","stiffness":1,"parts":[],"points":[' + kcube + ']}]}').encode(),
        "max-penetration-negative": ('{"objects":[{"name":"l","stiffness":1,"max_penetration":-1,"points":[' + kcube + ']}]}').encode(),
        "leading-zero": obj(kcube + ",[01,0,0]").encode(),
        "bad-point": obj(kcube + ",[1,2]").encode(),
    }
    rnd = random.Random(13)
    seeds["garbage"] = bytes(rnd.randrange(256) for _ in range(512))
    return seeds


# ------------------------------------------------------------------ plan request

def plan_seeds():
    minimal = {"entry_point": [15, 5, 60], "start": [15, 5, 12], "goal": [25, 5, -5]}
    full = dict(minimal, degree=5, steps=50, engine="ccd-mpr", safety_margin=2.5, length_weight=0.125,
                probe={"shape": "cylinder", "radius": 0.30000000000000004},
                bounding_box={"min": [-10, -10, -10], "max": [40, 20, 70]},
                optimizer={"seed": 18446744073709551614, "time_limit_ms": 1234.5, "initial": "straight",
                           "method": "multistart", "restarts": 5, "tolerance": 0.01, "max_evaluations": 500})
    points = [[15, 5, 12], [14, 5, 8], [13, 5, 4], [12, 5, 0], [11, 5, -2], [25, 5, -5]]
    seeds = {
        "example": compact(json.loads((REPO / "clients/examples/synthetic-abdomen.request.json").read_text())),
        "one-organ": (REPO / "tests/consumer/one-organ.request.json").read_bytes(),
        "minimal": compact(minimal),
        "with-scene-id": compact(dict(minimal, scene_id="sc_0123456789abcdef0123456789abcdef")),
        "full": compact(full),
        "warm-start": compact(dict(minimal, degree=5, optimizer={"initial": {"control_points": points}})),
        "warm-start-short": compact(dict(minimal, optimizer={"initial": {"control_points": points[:5]}})),
        "warm-start-bad-point": compact(dict(minimal, optimizer={"initial": {"control_points": points[:3] + [[1, 2]]}})),
        "warm-start-a-string": compact(dict(minimal, optimizer={"initial": {"control_points": "previous"}})),
        "capsule": compact(dict(minimal, probe={"shape": "capsule", "radius": 1.5}, engine="ccd-epa")),
        "prism-sides": compact(dict(minimal, probe={"shape": "prism", "sides": 5, "radius": 0.7})),
        "methods": compact(dict(minimal, optimizer={"method": "nelder-mead"})),
        "cmaes": compact(dict(minimal, optimizer={"method": "cmaes", "restarts": 1000})),
        # tests/integration/test_server.py: the plan cases of the bad-input tests.
        "degre": compact(dict(minimal, degre=5)),
        "steps-1": compact(dict(minimal, steps=1)),
        "degree-16": compact(dict(minimal, degree=16)),
        "steps-a-string": compact(dict(minimal, steps="100")),
        "start-outside": compact(dict(minimal, start=[1000.0, 0.0, 0.0])),
        "engine-fast": compact(dict(minimal, engine="fast")),
        "capsule-sides": compact(dict(minimal, probe={"shape": "capsule", "sides": 4})),
        "seed-negative": compact(dict(minimal, optimizer={"seed": -1})),
        "method-unknown": compact(dict(minimal, optimizer={"method": "simulated-annealing"})),
        "max-evaluations-0": compact(dict(minimal, optimizer={"max_evaluations": 0})),
        "box-without-max": compact(dict(minimal, bounding_box={"min": [0, 0, 0]})),
        "safety-margin-negative": compact(dict(minimal, safety_margin=-1)),
        "steps-1e400": compact(minimal)[:-1] + b',"steps":1e400}',
        "steps-nan": compact(minimal)[:-1] + b',"steps":NaN}',
        "not-an-object": b'"plan please"',
        "truncated": compact(full)[:-7],
    }
    return seeds


# ------------------------------------------------------------------ evaluate request

def evaluate_seeds():
    tips = {"entry_point": [15, 5, 60], "tips": [[15, 5, 12], [25, 5, -5]]}
    cps = {"entry_point": [15, 5, 60], "control_points": [[15, 5, 12], [20, 5, 5], [25, 5, -5]]}
    return {
        "tips": compact(tips),
        "control-points": compact(dict(cps, steps=50, probe={"shape": "capsule", "radius": 1.5}, engine="ccd-epa")),
        "prism": compact(dict(cps, steps=33, probe={"shape": "prism", "sides": 5, "radius": 0.7})),
        "no-trace": compact(dict(tips, trace=False)),
        # tests/integration/test_server.py: test_evaluate_invalid_requests and the bad-input cases.
        "neither": compact({"entry_point": [15, 5, 60]}),
        "both": compact(dict(tips, control_points=cps["control_points"])),
        "one-control-point": compact({"entry_point": [15, 5, 60], "control_points": [[15, 5, 12]]}),
        "tips-with-steps": compact(dict(tips, steps=4)),
        "entry-point-2d": compact(dict(tips, entry_point=[1, 2])),
        "cylinder-sides": compact(dict(tips, probe={"shape": "cylinder", "sides": 6})),
        "reference-capsule": compact(dict(tips, engine="reference", probe={"shape": "capsule"})),
        "extra": compact(dict(tips, extra=True)),
        "trace-a-string": compact(dict(tips, trace="false")),
        "trace-0": compact(dict(tips, trace=0)),
        "truncated": b'{"entry_point": [0, 0',
        "1e400": b'{"entry_point": [0, 0, 1e400], "tips": [[0, 0, 0]]}',
    }


# ------------------------------------------------------------------ import manifest

def manifest_seeds():
    one = lambda f, frame="LPS", units="mm": {"name": "patient-1", "coordinate_system": frame, "units": units,
                                             "objects": [{"name": "liver", "mesh": f}]}
    hubmap = json.loads((REPO / "clients/examples/hubmap-vh-male.manifest.json").read_text())
    return {
        "hubmap": compact(hubmap),
        "hubmap-two": compact(dict(hubmap, objects=hubmap["objects"][:2])),
        "one-stl": compact(one("box.stl")),
        "one-obj-ras-cm": compact(one("box.obj", "RAS", "cm")),
        "one-ply-m": compact(one("box.ply", "LPS", "m")),
        "labelmap-number": compact({"objects": [{"name": "organ", "labelmap": "seg.nii.gz", "label": 2, "stiffness": 1.0}]}),
        "labelmap-name": compact({"objects": [{"name": "organ", "labelmap": "seg.nii", "label": "liver"}]}),
        "labelmap-absent-label": compact({"objects": [{"name": "organ", "labelmap": "seg.nii", "label": 9}]}),
        "decomposition": compact({"decomposition": {"max_parts": 8, "max_excess": 0.2},
                                  "objects": [{"name": "liver", "mesh": "l.stl"},
                                              {"name": "colon", "mesh": "c.stl", "decomposition": {"max_parts": 4, "resolution": 1.5, "surface_points": 500}}]}),
        # tests/api/import/test_scene_import.cpp: every error at once.
        "every-error": compact({"coordinate_system": "LLS", "units": "inch", "colour": "red",
                                "decomposition": {"max_parts": 0, "max_excess": -1, "surface_points": 2},
                                "objects": [{"name": "liver", "mesh": "a.stl", "labelmap": "b.nii"},
                                            {"name": "liver", "mesh": "/etc/passwd"},
                                            {"name": "colon", "labelmap": "seg.nii.gz"},
                                            {"name": "kidney", "mesh": "k.stl", "label": 3},
                                            {"name": "spleen", "labelmap": "seg.nii.gz", "label": "spleeen"},
                                            {"name": "mystery", "mesh": "m.stl"},
                                            {"name": "twice", "mesh": "seg.nii.gz", "stiffness": 1}]}),
        "unknown-suffix": compact(one("a.xyz")),
        "wrong-labelmap-suffix": compact({"objects": [{"name": "organ", "labelmap": "seg.img", "label": 3}]}),
        "dot-dot": compact(one("../../etc/passwd.stl")),
        "not-an-object": b"[]",
    }


# ------------------------------------------------------------------ meshes

QUADS = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]


def tris():
    for q in QUADS:
        yield (q[0], q[1], q[2])
        yield (q[0], q[2], q[3])


def corner(c):
    return (1.0 + 10 * (c & 1), 2.0 + 10 * (c >> 1 & 1), 3.0 + 10 * (c >> 2 & 1))


def binary_stl(header=b"made by make_corpus.py", poison=None):
    out = header.ljust(80, b"\0") + struct.pack("<I", 12)
    for n, t in enumerate(tris()):
        out += struct.pack("<3f", 0, 0, 0)
        for c in t:
            p = list(corner(c))
            if poison is not None and n == 0:
                p[1] = poison
            out += struct.pack("<3f", *p)
        out += b"\0\0"
    return out


def ascii_stl(name="cube"):
    lines = ["solid " + name]
    for t in tris():
        lines += ["  facet normal 0 0 0", "    outer loop"]
        lines += ["      vertex %g %g %g" % corner(c) for c in t]
        lines += ["    endloop", "  endfacet"]
    return ("\n".join(lines + ["endsolid " + name]) + "\n").encode()


def obj(comments=""):
    text = comments + "".join("v %g %g %g\n" % corner(c) for c in range(8))
    text += "".join("f %d %d %d %d\n" % tuple(i + 1 for i in q) for q in QUADS)
    return text.encode()


def ply(comments=""):
    text = ("ply\nformat ascii 1.0\n" + comments + "element vertex 8\nproperty float x\nproperty float y\n"
            "property float z\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n")
    text += "".join("%g %g %g\n" % corner(c) for c in range(8))
    text += "".join("4 %d %d %d %d\n" % q for q in QUADS)
    return text.encode()


def binary_ply():
    head = ("ply\nformat binary_little_endian 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
            "property float z\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n").encode()
    body = b"".join(struct.pack("<3f", *corner(c)) for c in range(8))
    body += b"".join(struct.pack("<B4i", 4, *q) for q in QUADS)
    return head + body


def mesh_seeds():
    # The harness reads the first byte as the format: 0 STL, 1 OBJ, 2 PLY.
    stl, o, p = b"\0", b"\1", b"\2"
    box = binary_stl()
    return {
        "stl-binary": stl + box,
        "stl-binary-slicer-lps": stl + binary_stl(b"solid cube SPACE=LPS"),
        "stl-ascii": stl + ascii_stl(),
        "stl-ascii-ras": stl + ascii_stl("liver SPACE=RAS"),
        "stl-truncated": stl + box[:200],
        "stl-short": stl + box[:40],
        "stl-nan": stl + binary_stl(poison=float("nan")),
        "stl-empty": stl,
        "obj": o + obj(),
        "obj-slicer": o + obj("# Slicer\n# SPACE=LPS\n"),
        "obj-bad-index": o + obj().replace(b"f 1 3 4 2", b"f 1 3 4 99"),
        "ply": p + ply(),
        "ply-comment": p + ply("comment SPACE=RAS\n"),
        "ply-binary": p + binary_ply(),
        "ply-truncated": p + ply()[:150],
    }


# ------------------------------------------------------------------ NIfTI

def labels_6():
    n = 6
    out = bytearray(n * n * n)
    for k in range(n):
        for j in range(n):
            for i in range(n):
                inner = 1 <= i <= 4 and 1 <= j <= 4 and 1 <= k <= 4
                out[i + n * (j + n * k)] = 0 if not inner else 1 if k <= 2 else 2 if i <= 2 else 5
    return bytes(out)


def nifti1(datatype=2, bitpix=8, data=None, sform=True, qform=False, units=2, dims=(6, 6, 6)):
    h = bytearray(352)
    struct.pack_into("<i", h, 0, 348)
    struct.pack_into("<8h", h, 40, len(dims), *dims, *([1] * (7 - len(dims))))
    struct.pack_into("<hh", h, 70, datatype, bitpix)
    struct.pack_into("<8f", h, 76, 1, 2, 2, 2, 1, 1, 1, 1)
    struct.pack_into("<f", h, 108, 352.0)
    h[123] = units
    if qform:
        struct.pack_into("<h", h, 252, 1)
        struct.pack_into("<6f", h, 256, 0, 0, 0.7071068, -6, -6, -6)
    if sform:
        struct.pack_into("<h", h, 254, 1)
        struct.pack_into("<12f", h, 280, 2, 0, 0, -6, 0, 2, 0, -6, 0, 0, 2, -6)
    h[344:348] = b"n+1\0"
    return bytes(h) + (labels_6() if data is None else data)


def nifti2():
    h = bytearray(544)
    struct.pack_into("<i", h, 0, 540)
    h[4:12] = b"n+2\0\r\n\x1a\n"
    struct.pack_into("<hh", h, 12, 2, 8)
    struct.pack_into("<8q", h, 16, 3, 6, 6, 6, 1, 1, 1, 1)
    struct.pack_into("<8d", h, 104, 1, 2, 2, 2, 1, 1, 1, 1)
    struct.pack_into("<q", h, 168, 544)
    struct.pack_into("<ii", h, 344, 0, 1)
    struct.pack_into("<12d", h, 400, 2, 0, 0, -6, 0, 2, 0, -6, 0, 0, 2, -6)
    struct.pack_into("<i", h, 500, 2)
    return bytes(h) + labels_6()


def nifti_seeds():
    plain = nifti1()
    labels16 = b"".join(struct.pack("<h", b) for b in labels_6())
    floats = b"".join(struct.pack("<f", b + 0.0) for b in labels_6())
    return {
        "nifti1-uint8": plain,
        "nifti1-gzip": gzip.compress(plain, mtime=0),
        "nifti1-int16-qform": nifti1(datatype=4, bitpix=16, data=labels16, sform=False, qform=True),
        "nifti1-float-both-forms-metres": nifti1(datatype=16, bitpix=32, data=floats, qform=True, units=1),
        "nifti1-4d": nifti1(dims=(6, 6, 6, 1)),
        "nifti2": nifti2(),
        "nifti2-gzip": gzip.compress(nifti2(), mtime=0),
        "truncated": plain[:300],
        "short-data": plain[:400],
        "not-a-nifti": b"not a nifti",
        "gzip-of-garbage": gzip.compress(b"\0" * 1000, mtime=0),
        "bad-gzip": gzip.compress(plain, mtime=0)[:60],
    }


# ------------------------------------------------------------------ HTTP

SCENE = "sc_" + "x" * 32  # fuzz_http.cpp puts the seeded scene's id here
PLAN = "pl_" + "x" * 32   # and the seeded plan's


def request(method, target, body=b"", headers=(), content_type="application/json", auth=True):
    lines = ["%s %s HTTP/1.1" % (method, target), "Host: fuzz"]
    if auth:
        lines.append("Authorization: Bearer fuzz-token")
    if body or method in ("POST", "PUT", "PATCH"):
        if content_type:
            lines.append("Content-Type: " + content_type)
        lines.append("Content-Length: %d" % len(body))
    lines += list(headers)
    return ("\r\n".join(lines) + "\r\n\r\n").encode() + body


def chunked(method, target, body, size=7):
    head = "%s %s HTTP/1.1\r\nHost: fuzz\r\nContent-Type: application/json\r\nTransfer-Encoding: chunked\r\n\r\n" % (method, target)
    out = head.encode()
    for i in range(0, len(body), size):
        part = body[i:i + size]
        out += b"%x\r\n" % len(part) + part + b"\r\n"
    return out + b"0\r\n\r\n"


def multipart(parts, boundary="fuzzboundary"):
    body = b""
    for name, filename, content in parts:
        disposition = 'form-data; name="%s"' % name + ('; filename="%s"' % filename if filename else "")
        body += ("--%s\r\nContent-Disposition: %s\r\n\r\n" % (boundary, disposition)).encode() + content + b"\r\n"
    body += ("--%s--\r\n" % boundary).encode()
    return request("POST", "/v1/scenes:import", body, content_type="multipart/form-data; boundary=" + boundary)


def http_seeds():
    # The first byte is the harness's configuration: bit 0 auth, bit 1 CORS.
    plain, auth, cors = b"\0", b"\1", b"\2"
    scene = compact({"name": "box", "objects": [{"name": "liver", "stiffness": 2, "points": cube()}]})
    plan = compact({"scene_id": SCENE, "entry_point": [15, 5, 60], "start": [15, 5, 12], "goal": [25, 5, -5]})
    evaluate = compact({"entry_point": [15, 5, 60], "tips": [[15, 5, 12], [25, 5, -5]]})
    manifest = compact({"name": "imported", "objects": [{"name": "liver", "mesh": "liver.off"}]})
    ports = compact({"scene_id": SCENE, "goal": [25, 5, 5], "start_depth": 20, "top": 2,
                     "candidates": {"points": [[25, 5, 40], [5, 5, 40]], "normals": [[0, 0, 1], [0, 0, 2]]}})
    ports_surface = compact({"scene_id": SCENE, "goal": [25, 5, 5], "start_depth": 20,
                             "candidates": {"surface": {"vertices": [[0, 0, 30], [30, 0, 30], [30, 10, 30]],
                                                        "triangles": [[0, 1, 2]]},
                                            "spacing": 5, "near": [15, 5, 30], "radius": 20}})
    search = "ps_0123456789abcdef0123456789abcdef"
    cube_obj = obj()
    return {
        "healthz": plain + request("GET", "/healthz"),
        "readyz": plain + request("GET", "/readyz"),
        "metrics": plain + request("GET", "/metrics", headers=["Accept-Encoding: gzip"]),
        "openapi": plain + request("GET", "/openapi.yaml", headers=["If-None-Match: W/\"x\""]),
        "no-route": plain + request("GET", "/v1/nothing"),
        "method-not-allowed": plain + request("PUT", "/v1/scenes", scene),
        "scene-create": plain + request("POST", "/v1/scenes", scene, headers=["X-Request-Id: fuzz.1"]),
        "scene-create-wrong-type": plain + request("POST", "/v1/scenes", scene, content_type="text/plain"),
        "scene-create-too-large": plain + request("POST", "/v1/scenes", b"{}", headers=["Content-Length: 99999999"]),
        "scene-create-chunked": plain + chunked("POST", "/v1/scenes", scene),
        "scene-create-truncated": plain + request("POST", "/v1/scenes", scene[:40]),
        "scene-create-deep": plain + request("POST", "/v1/scenes", b"[" * 500 + b"]" * 500),
        "scene-create-expect-continue": plain + request("POST", "/v1/scenes", scene, headers=["Expect: 100-continue"]),
        "scene-list": plain + request("GET", "/v1/scenes?limit=1&page_token=2"),
        "scene-list-bad-limit": plain + request("GET", "/v1/scenes?limit=x&page_token=garbage"),
        "scene-get": plain + request("GET", "/v1/scenes/" + SCENE),
        "scene-get-document": plain + request("GET", "/v1/scenes/%s?include=document" % SCENE),
        "scene-geometry": plain + request("GET", "/v1/scenes/%s/geometry?points=all" % SCENE, headers=["Accept-Encoding: gzip, br"]),
        "scene-delete": plain + request("DELETE", "/v1/scenes/" + SCENE),
        "scene-unknown": plain + request("GET", "/v1/scenes/sc_0123456789abcdef0123456789abcdef"),
        "evaluate": plain + request("POST", "/v1/scenes/%s/evaluate" % SCENE, evaluate),
        "evaluate-bad": plain + request("POST", "/v1/scenes/%s/evaluate" % SCENE, b'{"entry_point": [0, 0'),
        "plan-create": plain + request("POST", "/v1/plans", plan),
        "plan-create-wait": plain + request("POST", "/v1/plans?wait=5", plan),
        "plan-create-bad-wait": plain + request("POST", "/v1/plans?wait=-1", plan),
        "plan-create-no-scene": plain + request("POST", "/v1/plans", plan.replace(SCENE.encode(), b"sc_0123456789abcdef0123456789abcdef")),
        "plan-list": plain + request("GET", "/v1/plans?scene_id=%s&status=queued&limit=1" % SCENE),
        "plan-list-bad-status": plain + request("GET", "/v1/plans?status=done&limit=201"),
        "plan-get": plain + request("GET", "/v1/plans/" + PLAN, headers=["If-None-Match: *"]),
        "plan-get-wait": plain + request("GET", "/v1/plans/%s?wait=1" % PLAN),
        "plan-events": plain + request("GET", "/v1/plans/%s/events" % PLAN, headers=["Last-Event-ID: 3"]),
        "plan-cancel": plain + request("DELETE", "/v1/plans/" + PLAN),
        "plan-cancel-twice": plain + request("DELETE", "/v1/plans/" + PLAN) + request("DELETE", "/v1/plans/" + PLAN),
        "keep-alive": plain + request("GET", "/v1/scenes/" + SCENE) + request("POST", "/v1/plans", plan) + request("GET", "/v1/plans"),
        "import": plain + multipart([("manifest", "", manifest), ("file", "liver.off", cube_obj)]),
        "import-no-manifest": plain + multipart([("file", "liver.off", cube_obj)]),
        "import-two-manifests": plain + multipart([("manifest", "", manifest), ("manifest", "", manifest)]),
        "import-no-filename": plain + multipart([("manifest", "", manifest), ("file", "", cube_obj)]),
        "import-not-json": plain + multipart([("manifest", "", b"{"), ("file", "liver.off", cube_obj)]),
        "import-wrong-type": plain + request("POST", "/v1/scenes:import", manifest),
        "auth-missing": auth + request("GET", "/v1/scenes", auth=False),
        "auth-wrong": auth + request("GET", "/v1/scenes", auth=False, headers=["Authorization: Bearer nope"]),
        "auth-read-scope-post": auth + request("POST", "/v1/scenes", scene, auth=False, headers=["Authorization: Bearer fuzz-read"]),
        "auth-read-scope-get": auth + request("GET", "/v1/plans/" + PLAN, auth=False, headers=["Authorization: Bearer fuzz-read"]),
        "auth-plan": auth + request("POST", "/v1/plans", plan),
        "cors-preflight": cors + request("OPTIONS", "/v1/plans", auth=False, headers=["Origin: https://ui.example", "Access-Control-Request-Method: POST"]),
        "cors-other-origin": cors + request("GET", "/v1/scenes", headers=["Origin: https://elsewhere.example"]),
        "options": plain + request("OPTIONS", "/v1/scenes/" + SCENE),
        "options-unknown": plain + request("OPTIONS", "/nowhere"),
        "http-1.0": plain + b"GET /healthz HTTP/1.0\r\n\r\n",
        "bad-request-line": plain + b"GARBAGE\r\n\r\n",
        "ports-create": plain + request("POST", "/v1/port-searches", ports),
        "ports-create-surface-wait": plain + request("POST", "/v1/port-searches?wait=1", ports_surface),
        "ports-list": plain + request("GET", "/v1/port-searches?scene_id=%s&status=succeeded&limit=2" % SCENE),
        "ports-get-unknown": plain + request("GET", "/v1/port-searches/" + search),
        "ports-events-delete": plain + request("GET", "/v1/port-searches/%s/events" % search)
        + request("DELETE", "/v1/port-searches/" + search),
        "long-uri": plain + request("GET", "/v1/scenes?" + "a" * 3000),
        "query-escapes": plain + request("GET", "/v1/plans?scene_id=%73c_%00&status=%E2%82&limit=+1"),
    }


# ------------------------------------------------------------------ write

def write(harness, seeds):
    folder = CORPUS / harness
    shutil.rmtree(folder, ignore_errors=True)
    folder.mkdir(parents=True)
    for name, data in sorted(seeds.items()):
        (folder / name).write_bytes(data)
    print("%-18s %3d seeds, %7d bytes" % (harness, len(seeds), sum(len(d) for d in seeds.values())))


def main():
    write("scene", scene_seeds())
    write("plan_request", plan_seeds())
    write("evaluate_request", evaluate_seeds())
    write("import_manifest", manifest_seeds())
    write("mesh", mesh_seeds())
    write("nifti", nifti_seeds())
    write("http", http_seeds())

if __name__ == "__main__":
    main()
