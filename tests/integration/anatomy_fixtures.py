"""Anatomy files made by the tests, with known geometry, and multipart bodies.

Standard library only: binary STL and OBJ meshes of convex solids, a NIfTI-1
labelmap with a known sform, and multipart/form-data written by hand (the
way curl -F sends it).
"""

import struct
import uuid

# ---------------------------------------------------------------- meshes


def box_triangles(lo, hi):
    """The 12 triangles of an axis-aligned box, outward-facing."""
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    v = [(x, y, z) for z in (z0, z1) for y in (y0, y1) for x in (x0, x1)]  # index = x + 2y + 4z
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    out = []
    for a, b, c, d in quads:
        out.append((v[a], v[b], v[c]))
        out.append((v[a], v[c], v[d]))
    return out


def binary_stl(triangles, header=b"mirsplan integration test box"):
    """Binary STL: 80-byte header (not starting with 'solid'), count, 50 bytes a triangle."""
    out = [header.ljust(80, b" ")[:80], struct.pack("<I", len(triangles))]
    for tri in triangles:
        out.append(struct.pack("<3f", 0.0, 0.0, 0.0))
        for vertex in tri:
            out.append(struct.pack("<3f", *vertex))
        out.append(struct.pack("<H", 0))
    return b"".join(out)


def octahedron_obj(centre, radius):
    """A regular octahedron as OBJ text (6 vertices, 8 faces, outward-facing)."""
    cx, cy, cz = centre
    r = radius
    vertices = [(cx + r, cy, cz), (cx - r, cy, cz), (cx, cy + r, cz), (cx, cy - r, cz), (cx, cy, cz + r),
                (cx, cy, cz - r)]
    faces = [(1, 3, 5), (3, 2, 5), (2, 4, 5), (4, 1, 5), (3, 1, 6), (2, 3, 6), (4, 2, 6), (1, 4, 6)]
    lines = ["# octahedron, mirsplan integration test"]
    lines += ["v %r %r %r" % v for v in vertices]
    lines += ["f %d %d %d" % f for f in faces]
    return ("\n".join(lines) + "\n").encode("ascii")


def octahedron_bounds(centre, radius):
    return {"min": [c - radius for c in centre], "max": [c + radius for c in centre]}


# -------------------------------------------------------------- labelmaps


def nifti1(dims, labels, srow, qform_code=0, sform_code=1):
    """A NIfTI-1 .nii file (uint8 voxels, i fastest): the 348-byte header,
    4 bytes of no extension, then the voxels from offset 352. `srow` is the
    sform's three rows (voxel index -> RAS mm); `labels(i, j, k)` a voxel's label."""
    nx, ny, nz = dims
    header = bytearray(348)
    struct.pack_into("<i", header, 0, 348)
    struct.pack_into("<8h", header, 40, 3, nx, ny, nz, 1, 1, 1, 1)
    struct.pack_into("<h", header, 70, 2)  # datatype: DT_UINT8
    struct.pack_into("<h", header, 72, 8)  # bitpix
    spacing = [sum(srow[r][c] ** 2 for r in range(3)) ** 0.5 for c in range(3)]
    struct.pack_into("<8f", header, 76, 1.0, spacing[0], spacing[1], spacing[2], 1.0, 1.0, 1.0, 1.0)
    struct.pack_into("<f", header, 108, 352.0)  # vox_offset
    struct.pack_into("<f", header, 112, 1.0)  # scl_slope
    struct.pack_into("<B", header, 123, 2)  # xyzt_units: mm
    struct.pack_into("<h", header, 252, qform_code)
    struct.pack_into("<h", header, 254, sform_code)
    for row in range(3):
        struct.pack_into("<4f", header, 280 + 16 * row, *srow[row])
    header[344:348] = b"n+1\0"
    voxels = bytes(labels(i, j, k) for k in range(nz) for j in range(ny) for i in range(nx))
    return bytes(header) + b"\0\0\0\0" + voxels


def labelmap_lps_bounds(dims, labels, srow, label):
    """The LPS bounds of the union of the voxels carrying `label`, each voxel
    the cell of half a voxel around its centre: the sform maps its corners to
    RAS, and LPS is RAS with x and y negated."""
    corners = []
    nx, ny, nz = dims
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                if labels(i, j, k) != label:
                    continue
                for di in (-0.5, 0.5):
                    for dj in (-0.5, 0.5):
                        for dk in (-0.5, 0.5):
                            p = (i + di, j + dj, k + dk)
                            ras = [sum(srow[r][c] * p[c] for c in range(3)) + srow[r][3] for r in range(3)]
                            corners.append((-ras[0], -ras[1], ras[2]))
    return {"min": [min(c[a] for c in corners) for a in range(3)],
            "max": [max(c[a] for c in corners) for a in range(3)]}


def voxel_count(dims, labels, label):
    nx, ny, nz = dims
    return sum(1 for k in range(nz) for j in range(ny) for i in range(nx) if labels(i, j, k) == label)


# -------------------------------------------------------------- multipart


def multipart(parts):
    """multipart/form-data from (name, filename or None, bytes) parts:
    returns (body, Content-Type header value)."""
    boundary = "mirsplan-" + uuid.uuid4().hex
    out = []
    for name, filename, content in parts:
        disposition = 'form-data; name="%s"' % name
        if filename is not None:
            disposition += '; filename="%s"' % filename
        out.append(b"--" + boundary.encode("ascii") + b"\r\n")
        out.append(("Content-Disposition: %s\r\n" % disposition).encode("utf-8"))
        out.append(b"Content-Type: application/octet-stream\r\n\r\n")
        out.append(content)
        out.append(b"\r\n")
    out.append(b"--" + boundary.encode("ascii") + b"--\r\n")
    return b"".join(out), "multipart/form-data; boundary=" + boundary
