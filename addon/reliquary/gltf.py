"""Binary glTF 2.0 (.glb) of a coloured triangle mesh, bpy-free (what `reliquary reconstruct` writes).

One mesh, one primitive: POSITION (float32, glTF's y-up: x, z, -y of our z-up frame), COLOR_0
(normalised uint8 RGBA), NORMAL (float32, area-weighted) and uint32 indices; one material whose base
colour the vertex colours multiply. Degenerate (zero-area) triangles are left out, since viewers
and Open3D's distance queries trip on them. Written to a temporary file renamed into place.
"""
import json
import os
import struct

import numpy as np

from . import safe_write


def _pad(data, fill=b"\x00"):
    return data + fill * ((4 - len(data) % 4) % 4)


def nondegenerate_faces(vertices, faces):
    """The faces whose triangle has a non-zero area (and three distinct vertices)."""
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64).reshape(-1, 3)
    if len(f) == 0:
        return f
    distinct = (f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2])
    n = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    return f[distinct & (np.einsum("ij,ij->i", n, n) > 0)]


def write_glb(path, mesh, name="model"):
    """Writes `mesh` (reconstruction.Mesh: vertices local to offset, faces, colours) as .glb.

    The offset is kept as the node's translation, so survey coordinates survive."""
    path = os.fspath(path)
    if not path.lower().endswith(".glb"):
        raise ValueError("%s: expected a .glb path" % path)
    v = np.asarray(mesh.vertices, dtype=np.float32).reshape(-1, 3)
    f = nondegenerate_faces(v, mesh.faces)
    if len(f) == 0:
        raise ValueError("%s: the mesh has no triangle with an area to write" % path)
    used = np.zeros(len(v), dtype=bool)
    used[f.ravel()] = True
    remap = np.cumsum(used) - 1
    f = remap[f].astype(np.uint32)
    v = v[used]
    yup = np.ascontiguousarray(np.stack([v[:, 0], v[:, 2], -v[:, 1]], axis=1), dtype=np.float32)
    tri = yup[f]
    fn = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    normals = np.zeros_like(yup, dtype=np.float64)
    for k in range(3):
        np.add.at(normals, f[:, k], fn)
    length = np.linalg.norm(normals, axis=1, keepdims=True)
    normals = np.where(length > 0, normals / np.where(length > 0, length, 1), [0.0, 1.0, 0.0]).astype(np.float32)
    chunks, views, accessors = [], [], []

    def add(array, target, component, kind, normalized=False, bounds=False):
        data = np.ascontiguousarray(array).tobytes()
        offset = sum(len(c) for c in chunks)
        chunks.append(_pad(data))
        views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(data), "target": target})
        acc = {"bufferView": len(views) - 1, "componentType": component, "count": int(len(array)), "type": kind}
        if normalized:
            acc["normalized"] = True
        if bounds:
            acc["min"] = [float(x) for x in array.min(axis=0)]
            acc["max"] = [float(x) for x in array.max(axis=0)]
        accessors.append(acc)
        return len(accessors) - 1

    attributes = {"POSITION": add(yup, 34962, 5126, "VEC3", bounds=True),
                  "NORMAL": add(normals, 34962, 5126, "VEC3")}
    if mesh.colors is not None and len(mesh.colors) == len(used):
        rgba = np.full((len(v), 4), 255, dtype=np.uint8)
        rgba[:, :3] = np.asarray(mesh.colors, dtype=np.uint8)[used]
        attributes["COLOR_0"] = add(rgba, 34962, 5121, "VEC4", normalized=True)
    indices = add(f.ravel(), 34963, 5125, "SCALAR")
    off = np.asarray(mesh.offset, dtype=np.float64)
    node = {"mesh": 0, "name": name}
    if off.any():
        node["translation"] = [float(off[0]), float(off[2]), float(-off[1])]
    doc = {
        "asset": {"version": "2.0", "generator": "Reliquary"},
        "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [node],
        "meshes": [{"name": name, "primitives": [{"attributes": attributes, "indices": indices, "material": 0}]}],
        "materials": [{"name": "scan colours", "doubleSided": True,
                       "pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 1], "metallicFactor": 0.0,
                                                "roughnessFactor": 0.9}}],
        "accessors": accessors, "bufferViews": views,
        "buffers": [{"byteLength": sum(len(c) for c in chunks)}],
    }
    js = _pad(json.dumps(doc, separators=(",", ":")).encode("utf-8"), b" ")
    binary = b"".join(chunks)
    total = 12 + 8 + len(js) + 8 + len(binary)
    with safe_write.path(path) as tmp, open(tmp, "wb") as out:
        out.write(struct.pack("<4sII", b"glTF", 2, total))
        out.write(struct.pack("<II", len(js), 0x4E4F534A))
        out.write(js)
        out.write(struct.pack("<II", len(binary), 0x004E4942))
        out.write(binary)
    return path


def glb_summary(path):
    """What a .glb holds, read from its JSON chunk: meshes, triangles, COLOR_0 present."""
    with open(path, "rb") as f:
        magic, _version, _length = struct.unpack("<4sII", f.read(12))
        if magic != b"glTF":
            raise ValueError("%s: not a binary glTF file" % path)
        chunk_length, _chunk_type = struct.unpack("<II", f.read(8))
        doc = json.loads(f.read(chunk_length))
    accessors = doc.get("accessors", [])
    triangles, color = 0, True
    prims = [p for m in doc.get("meshes", []) for p in m.get("primitives", [])]
    for p in prims:
        if "indices" in p:
            triangles += accessors[p["indices"]]["count"] // 3
        color = color and "COLOR_0" in p.get("attributes", {})
    return dict(meshes=len(doc.get("meshes", [])), primitives=len(prims), triangles=triangles,
                color_0=bool(prims) and color, materials=len(doc.get("materials", [])))
