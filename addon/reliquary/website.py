"""The public walkthrough: a static site folder (bpy-free) that any web server or an offline kiosk serves.

    OUT/index.html     the page (title, the site configuration inline, so nothing else is fetched first)
    OUT/viewer.js      the bundled viewer (addon/reliquary/web, three.js + three-mesh-bvh, built at setup)
    OUT/web.glb        the simplified model, loaded first
    OUT/full.glb       the full model, streamed in after (left out when there is only one level)
    OUT/site.json      the same configuration as in index.html: title, camera, annotations, levels

Models are binary glTF with EXT_meshopt_compression (meshoptimizer's codecs, native/meshopt_codec.h)
and KHR_mesh_quantization: positions as 16-bit integers on the model's bounding box (the node's
scale and translation bring them back to metres; 0.15 mm steps on a 10 m room), colours as bytes,
texture coordinates as 16-bit. COLOR_0 holds the scan's sRGB bytes unchanged (the viewer draws
them unlit, with colour management off); other glTF viewers show them slightly too dark.

Frames: meshes, the camera and annotations are given in the model's frame (z up, positions local
to the mesh offset, as everywhere in reliquary); the files are in glTF's frame (y up: x, z, -y).
"""
import json
import os
import shutil
import struct
import tempfile
import time

import numpy as np

from . import native, safe_write
from .pipeline import check_progress, sub_progress
from .reconstruction import Mesh
from .walkthrough import EYE_HEIGHT, walkthrough_view

GENERATOR = "reliquary website"
WEB_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "web")
WEB_FACES = 150000  # triangles of the simplified level when only the full model is given

_COMPONENT = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}
_WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}


def viewer_files():
    """(index.html template, viewer.js) of the built viewer; ValueError saying how to build it."""
    template = os.path.join(WEB_DIR, "index.html")
    bundle = os.path.join(WEB_DIR, "dist", "viewer.js")
    if not os.path.isfile(bundle):
        raise ValueError("web: the viewer is not built (%s is missing): run scripts/setup.sh, "
                         "or `npm ci && npm run build` in %s" % (bundle, WEB_DIR))
    return template, bundle


def to_gltf(p):
    """Model frame (z up) -> glTF frame (y up): (x, y, z) -> (x, z, -y). p (..., 3)."""
    p = np.asarray(p, dtype=np.float64)
    return np.stack([p[..., 0], p[..., 2], -p[..., 1]], axis=-1)


def from_gltf(p):
    p = np.asarray(p, dtype=np.float64)
    return np.stack([p[..., 0], -p[..., 2], p[..., 1]], axis=-1)


# --- writing a model ----------------------------------------------------------------------------

def _srgb_to_linear(c):
    c = np.asarray(c, dtype=np.float64)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def _linear_to_srgb(c):
    c = np.clip(np.asarray(c, dtype=np.float64), 0, 1)
    return np.where(c <= 0.0031308, c * 12.92, 1.055 * c ** (1 / 2.4) - 0.055)


def encode_glb(mesh, shift=None, uv=None, image=None, image_mime="image/jpeg", name="model", progress=None,
               mipmaps=True):
    """mesh (reconstruction.Mesh) as .glb bytes: meshopt-compressed, quantised (see the module doc).

    shift (3,) is added to the vertices first (to bring a level into another's offset); uv (N, 2)
    texture coordinates in Blender's convention (v up) and image (PNG/JPEG bytes) give a texture;
    mipmaps False: the sampler filters LINEAR without mipmaps (a per-triangle atlas, whose lower
    mip levels would mix neighbouring cells).
    Returns (bytes, dict(vertices, triangles, bytes, position_step)).
    """
    nat = native.load()
    if mesh.empty:
        raise ValueError("web: the %s model has no triangles" % name)
    v = mesh.vertices.astype(np.float64)
    if shift is not None:
        v = v + np.asarray(shift, dtype=np.float64)
    if uv is not None:
        uv = np.asarray(uv, dtype=np.float64).reshape(-1, 2)
        if len(uv) != len(v):
            raise ValueError("web: texture coordinates: expected (%d, 2), got %s" % (len(v), uv.shape))
        if image is None:
            raise ValueError("web: texture coordinates without an image")
    order = nat.meshopt_order(mesh.faces, len(v))
    vo = np.asarray(order["vertex_order"])
    faces = np.asarray(order["faces"])
    p = to_gltf(v[vo])
    n = len(p)
    lo, hi = p.min(axis=0), p.max(axis=0)
    extent = float((hi - lo).max())
    step = extent / 65535.0 if extent > 0 else 1.0
    q = np.clip(np.rint((p - lo) / step), 0, 65535).astype(np.uint16)

    streams = []  # (name, rows uint8 (n, stride), accessor dict)
    pos = np.zeros((n, 4), dtype=np.uint16)
    pos[:, :3] = q
    streams.append(("POSITION", pos.view(np.uint8).reshape(n, 8),
                    dict(componentType=5123, type="VEC3", min=[int(x) for x in q.min(axis=0)],
                         max=[int(x) for x in q.max(axis=0)])))
    if mesh.colors is not None:
        col = np.full((n, 4), 255, dtype=np.uint8)
        col[:, :3] = mesh.colors[vo]
        streams.append(("COLOR_0", col, dict(componentType=5121, type="VEC3", normalized=True)))
    if uv is not None:
        t = uv[vo].copy()
        t[:, 1] = 1.0 - t[:, 1]
        tq = np.clip(np.rint(t * 65535), 0, 65535).astype(np.uint16)
        streams.append(("TEXCOORD_0", np.ascontiguousarray(tq).view(np.uint8).reshape(n, 4),
                        dict(componentType=5123, type="VEC2", normalized=True)))

    binary = bytearray()
    views, accessors, attributes = [], [], {}
    fallback = 0

    def put(data):
        while len(binary) % 4:
            binary.append(0)
        at = len(binary)
        binary.extend(data)
        return at

    def fallback_at(length):
        nonlocal fallback
        at = fallback
        fallback += (length + 3) // 4 * 4
        return at

    for attr, rows, acc in streams:
        stride = rows.shape[1]
        data = nat.meshopt_encode_vertices(rows, progress=progress)
        at = put(data)
        views.append(dict(buffer=1, byteOffset=fallback_at(n * stride), byteLength=n * stride, byteStride=stride,
                          target=34962, extensions={"EXT_meshopt_compression": dict(
                              buffer=0, byteOffset=at, byteLength=len(data), byteStride=stride, count=n,
                              mode="ATTRIBUTES")}))
        accessors.append(dict(bufferView=len(views) - 1, count=n, **acc))
        attributes[attr] = len(accessors) - 1
    index_size = 2 if n <= 65535 else 4
    data = nat.meshopt_encode_triangles(faces, n, progress=progress)
    at = put(data)
    count = 3 * len(faces)
    views.append(dict(buffer=1, byteOffset=fallback_at(count * index_size), byteLength=count * index_size,
                      target=34963, extensions={"EXT_meshopt_compression": dict(
                          buffer=0, byteOffset=at, byteLength=len(data), byteStride=index_size, count=count,
                          mode="TRIANGLES")}))
    accessors.append(dict(bufferView=len(views) - 1, count=count, componentType=5123 if index_size == 2 else 5125,
                          type="SCALAR"))
    material = {"name": name, "pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 1], "metallicFactor": 0,
                                                        "roughnessFactor": 1},
                "extensions": {"KHR_materials_unlit": {}}}
    doc = {"asset": {"version": "2.0", "generator": GENERATOR,
                     "extras": {"colors": "COLOR_0 holds sRGB bytes (scan colours), drawn unlit"}},
           "extensionsUsed": ["EXT_meshopt_compression", "KHR_mesh_quantization", "KHR_materials_unlit"],
           "extensionsRequired": ["EXT_meshopt_compression", "KHR_mesh_quantization"],
           "scene": 0, "scenes": [{"nodes": [0]}],
           "nodes": [{"name": name, "mesh": 0, "translation": [float(x) for x in lo], "scale": [step] * 3}],
           "meshes": [{"name": name, "primitives": [{"attributes": attributes, "indices": len(accessors) - 1,
                                                      "material": 0, "mode": 4}]}],
           "materials": [material], "accessors": accessors, "bufferViews": views}
    if image is not None:
        at = put(image)
        views.append(dict(buffer=0, byteOffset=at, byteLength=len(image)))
        doc["images"] = [{"bufferView": len(views) - 1, "mimeType": image_mime}]
        doc["samplers"] = [{"magFilter": 9729, "minFilter": 9987 if mipmaps else 9729, "wrapS": 33071, "wrapT": 33071}]
        doc["textures"] = [{"source": 0, "sampler": 0}]
        material["pbrMetallicRoughness"]["baseColorTexture"] = {"index": 0}
    while len(binary) % 4:
        binary.append(0)
    doc["buffers"] = [{"byteLength": len(binary)},
                      {"byteLength": max(fallback, 4), "extensions": {"EXT_meshopt_compression": {"fallback": True}}}]
    js = json.dumps(doc, separators=(",", ":")).encode()
    js += b" " * (-len(js) % 4)
    total = 12 + 8 + len(js) + 8 + len(binary)
    out = b"".join([struct.pack("<4sII", b"glTF", 2, total), struct.pack("<I4s", len(js), b"JSON"), js,
                    struct.pack("<I4s", len(binary), b"BIN\0"), bytes(binary)])
    return out, dict(vertices=n, triangles=len(faces), bytes=len(out), position_step=step)


# --- reading a model ----------------------------------------------------------------------------

def _node_matrix(node):
    if "matrix" in node:
        return np.asarray(node["matrix"], dtype=np.float64).reshape(4, 4).T  # column-major
    t = np.asarray(node.get("translation", [0, 0, 0]), dtype=np.float64)
    x, y, z, w = node.get("rotation", [0, 0, 0, 1])
    s = np.asarray(node.get("scale", [1, 1, 1]), dtype=np.float64)
    r = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                  [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                  [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
    m = np.eye(4)
    m[:3, :3] = r * s
    m[:3, 3] = t
    return m


def read_glb(path):
    """A binary glTF's triangles as one Mesh in the model frame (z up), with vertex colours (sRGB
    bytes) when every primitive has COLOR_0. Node transforms are applied; textures are ignored."""
    path = str(path)
    with open(path, "rb") as f:
        data = f.read()
    if len(data) < 20 or data[:4] != b"glTF":
        raise ValueError("%s: not a binary glTF file (no glTF header at byte 0)" % path)
    _magic, version, _length = struct.unpack_from("<4sII", data, 0)
    if version != 2:
        raise ValueError("%s: glTF version %d, expected 2" % (path, version))
    at, doc, binary = 12, None, b""
    while at + 8 <= len(data):
        length, kind = struct.unpack_from("<I4s", data, at)
        chunk = data[at + 8:at + 8 + length]
        if len(chunk) < length:
            raise ValueError("%s: chunk at byte %d is cut short (%d of %d bytes)" % (path, at, len(chunk), length))
        if kind == b"JSON":
            try:
                doc = json.loads(chunk)
            except ValueError as exc:
                raise ValueError("%s: the JSON chunk at byte %d does not parse (%s)" % (path, at + 8, exc))
        elif kind == b"BIN\0":
            binary = chunk
        at += 8 + length
    if doc is None:
        raise ValueError("%s: no JSON chunk" % path)
    compressed = {"EXT_meshopt_compression", "KHR_draco_mesh_compression"} & set(doc.get("extensionsRequired", []))
    if compressed:
        raise ValueError("%s: compressed glTF (%s) is not read; give the uncompressed model" % (path, ", ".join(sorted(compressed))))
    views, accs = doc.get("bufferViews", []), doc.get("accessors", [])

    def accessor(i):
        a = accs[i]
        if "sparse" in a or "bufferView" not in a:
            raise ValueError("%s: accessor %d is sparse or has no buffer view (not supported)" % (path, i))
        bv = views[a["bufferView"]]
        if bv.get("buffer", 0) != 0:
            raise ValueError("%s: accessor %d refers to an external buffer (only .glb with one buffer)" % (path, i))
        dt = np.dtype(_COMPONENT[a["componentType"]])
        width = _WIDTH[a["type"]]
        item = dt.itemsize * width
        stride = bv.get("byteStride", item)
        count = a["count"]
        start = bv.get("byteOffset", 0) + a.get("byteOffset", 0)
        need = stride * (count - 1) + item if count else 0
        if start + need > len(binary):
            raise ValueError("%s: accessor %d reads past the binary chunk" % (path, i))
        raw = np.frombuffer(binary, dtype=np.uint8, count=need, offset=start)
        rows = np.lib.stride_tricks.as_strided(raw, shape=(count, item), strides=(stride, 1)).copy()
        out = rows.view(dt).reshape(count, width)
        if a.get("normalized") and dt.kind in "iu":
            out = np.maximum(out.astype(np.float64) / np.iinfo(dt).max, -1.0)
        return out

    verts, faces, cols, base, all_colored = [], [], [], 0, True
    scene = doc.get("scenes", [{}])[doc.get("scene", 0)] if doc.get("scenes") else {"nodes": list(range(len(doc.get("nodes", []))))}
    stack = [(n, np.eye(4)) for n in scene.get("nodes", [])]
    while stack:
        ni, parent = stack.pop()
        node = doc["nodes"][ni]
        m = parent @ _node_matrix(node)
        stack.extend((c, m) for c in node.get("children", []))
        if "mesh" not in node:
            continue
        for prim in doc["meshes"][node["mesh"]].get("primitives", []):
            if prim.get("mode", 4) != 4 or "POSITION" not in prim.get("attributes", {}):
                continue
            p = accessor(prim["attributes"]["POSITION"]).astype(np.float64)
            p = p @ m[:3, :3].T + m[:3, 3]
            idx = accessor(prim["indices"]).reshape(-1, 3).astype(np.int64) if "indices" in prim else \
                np.arange(len(p) - len(p) % 3).reshape(-1, 3)
            if np.linalg.det(m[:3, :3]) < 0:
                idx = idx[:, ::-1]
            verts.append(p)
            faces.append(idx + base)
            base += len(p)
            if "COLOR_0" in prim["attributes"]:
                c = accessor(prim["attributes"]["COLOR_0"]).astype(np.float64)[:, :3]
                cols.append(np.rint(_linear_to_srgb(c) * 255).astype(np.uint8))
            else:
                all_colored = False
    if not faces:
        raise ValueError("%s: no triangles in the glTF scene" % path)
    v = from_gltf(np.concatenate(verts))
    offset = np.zeros(3)
    if np.abs(v).max() > 1e4:  # survey coordinates: keep float32 exact near the model
        offset = np.floor(v.min(axis=0))
    colors = np.concatenate(cols) if all_colored and cols else None
    return Mesh((v - offset).astype(np.float32), np.concatenate(faces), offset, colors)


def read_model(path):
    """A model file (.glb, or .ply with faces) as a reconstruction.Mesh in the model frame."""
    path = str(path)
    ext = os.path.splitext(path)[1].lower()
    if not os.path.isfile(path):
        raise ValueError("%s: no such file" % path)
    if ext == ".glb":
        return read_glb(path)
    if ext == ".ply":
        from . import cloud

        return Mesh.from_cloud(cloud.read(path), name=path)
    raise ValueError("%s: expected a .glb or .ply model, got %r" % (path, ext or "no extension"))


# --- annotations and camera ---------------------------------------------------------------------

def check_annotations(annotations, where="annotations"):
    """A list of dict(label, text, position (3,)) checked and normalised (floats, strings)."""
    if annotations is None:
        return []
    if not isinstance(annotations, list):
        raise ValueError("%s: expected a JSON list of {label, text, position}, got %s" % (where, type(annotations).__name__))
    out = []
    for i, a in enumerate(annotations):
        if not isinstance(a, dict) or "label" not in a or "position" not in a:
            raise ValueError("%s: item %d: expected {label, text, position}, got %r" % (where, i, a))
        pos = a["position"]
        try:
            pos = [float(x) for x in pos]
        except (TypeError, ValueError):
            pos = []
        if len(pos) != 3 or not all(np.isfinite(pos)):
            raise ValueError("%s: item %d (%s): position: expected 3 numbers, got %r" % (where, i, a["label"], a["position"]))
        out.append({"label": str(a["label"]), "text": str(a.get("text", "")), "position": pos})
    return out


def read_annotations(path, offset=None):
    """Annotations from a JSON file (positions in the model file's coordinates; offset (3,) the
    model's offset, subtracted so they are local like the mesh)."""
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except ValueError as exc:
        raise ValueError("%s: not valid JSON (%s)" % (path, exc))
    out = check_annotations(data, where=str(path))
    if offset is not None:
        for a in out:
            a["position"] = [float(x) for x in np.asarray(a["position"]) - np.asarray(offset, dtype=np.float64)]
    return out


def default_camera(mesh, eye_height=EYE_HEIGHT):
    """The walkthrough camera of a model (walkthrough.walkthrough_view): dict(location, direction, eye_height)."""
    view = walkthrough_view(mesh.vertices, mesh.faces, eye_height=eye_height)
    return dict(location=[float(x) for x in view["location"]], direction=[float(x) for x in view["direction"]],
                eye_height=float(eye_height))


# --- the site -----------------------------------------------------------------------------------

def _is_site(path):
    try:
        with open(os.path.join(path, "site.json"), encoding="utf-8") as f:
            return json.load(f).get("generator") == GENERATOR
    except (OSError, ValueError, AttributeError):
        return False


def write_site(out_dir, full_model, web_model=None, camera=None, annotations=None, title="Reliquary walkthrough",
               texture=None, progress=None):
    """Writes the static walkthrough site into out_dir, atomically (a temporary folder beside it,
    put in place when complete by safe_write.replace_dir: an earlier site there is swapped out in
    one renameat2(RENAME_EXCHANGE) on Linux; any other non-empty folder is refused). A cancel
    (progress returning False) or an error leaves out_dir as it was.

    full_model, web_model: reconstruction.Mesh (web_model None: one level only). camera:
    dict(location (3,), direction (3,), optional eye_height m, fov deg) in full_model's frame (z up,
    local to its offset), or None for walkthrough.walkthrough_view of the model. annotations: list
    of dict(label, text, position (3,)) in that frame. texture: dict(uv (N, 2) per web_model vertex,
    image bytes, mime, optional mipmaps bool) for the web model. Returns a report dict (files, bytes, triangles).
    """
    template, bundle = viewer_files()
    if full_model is None or full_model.empty:
        raise ValueError("web: the model has no triangles")
    annotations = check_annotations(annotations)
    if camera is None:
        camera = default_camera(web_model if web_model is not None else full_model)
        if web_model is not None:
            camera["location"] = [float(x) for x in np.asarray(camera["location"]) + web_model.offset - full_model.offset]
    loc = np.asarray(camera["location"], dtype=np.float64).reshape(3)
    d = np.asarray(camera["direction"], dtype=np.float64).reshape(3)
    if not np.all(np.isfinite(loc)) or not np.all(np.isfinite(d)) or np.linalg.norm(d) == 0:
        raise ValueError("web: camera: expected a finite location and a non-zero direction, got %r" % (camera,))
    out_dir = os.path.abspath(str(out_dir))
    parent = os.path.dirname(out_dir)
    os.makedirs(parent, exist_ok=True)
    if os.path.exists(out_dir) and not (os.path.isdir(out_dir) and (not os.listdir(out_dir) or _is_site(out_dir))):
        raise ValueError("web: %s exists and is not a walkthrough site: choose another folder" % out_dir)

    t0 = time.perf_counter()
    tmp = tempfile.mkdtemp(prefix="." + os.path.basename(out_dir) + ".tmp-", dir=parent)
    try:
        levels, report = [], dict(files={}, levels=[])
        items = ([("web", web_model)] if web_model is not None else []) + [("full", full_model)]
        for i, (name, mesh) in enumerate(items):
            tex = texture if (name == "web" and texture is not None) else {}
            if tex and mesh.colors is not None:  # the texture is the colour: no vertex colours to ship
                mesh = Mesh(mesh.vertices, mesh.faces, mesh.offset, None)
            check_progress(progress, i / (len(items) + 1))
            data, rep = encode_glb(mesh, shift=mesh.offset - full_model.offset, uv=tex.get("uv"),
                                   image=tex.get("image"), image_mime=tex.get("mime", "image/jpeg"), name=name,
                                   mipmaps=tex.get("mipmaps", True),
                                   progress=sub_progress(progress, i / (len(items) + 1), (i + 1) / (len(items) + 1)))
            fname = name + ".glb"
            with open(os.path.join(tmp, fname), "wb") as f:
                f.write(data)
            levels.append(dict(file=fname, bytes=len(data), triangles=rep["triangles"], vertices=rep["vertices"],
                               textured=bool(tex)))
            report["levels"].append(dict(rep, file=fname))
        eye = float(camera.get("eye_height", EYE_HEIGHT))
        site = {
            "generator": GENERATOR,
            "title": str(title),
            "frame": "glTF (metres, y up); model frame (x, y, z) = (x, -z, y) here, plus offset",
            "offset": [float(x) for x in full_model.offset],
            "camera": {"position": [float(x) for x in to_gltf(loc)], "direction": [float(x) for x in to_gltf(d / np.linalg.norm(d))],
                       "eye_height": eye, "fov": float(camera.get("fov", 60.0))},
            "annotations": [dict(a, position=[float(x) for x in to_gltf(a["position"])]) for a in annotations],
            "levels": levels,
        }
        site_json = json.dumps(site, indent=1)
        with open(os.path.join(tmp, "site.json"), "w", encoding="utf-8") as f:
            f.write(site_json)
        with open(template, encoding="utf-8") as f:
            html = f.read()
        esc = lambda s: s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
        html = html.replace("{{SITE_JSON}}", site_json.replace("</", "<\\/")).replace("{{TITLE}}", esc(str(title)))
        with open(os.path.join(tmp, "index.html"), "w", encoding="utf-8") as f:
            f.write(html)
        shutil.copyfile(bundle, os.path.join(tmp, "viewer.js"))
        os.chmod(tmp, 0o755)
        for name in os.listdir(tmp):
            report["files"][name] = os.path.getsize(os.path.join(tmp, name))
        check_progress(progress, 1.0)  # the last point a cancel lands: after it the site is in place
        safe_write.replace_dir(tmp, out_dir)  # one renameat2(RENAME_EXCHANGE) where Linux has it
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    report.update(out_dir=out_dir, bytes=sum(report["files"].values()), seconds=time.perf_counter() - t0,
                  annotations=len(annotations), title=str(title))
    return report


def site_from_model(model_path, out_dir, title=None, annotations_path=None, web_faces=WEB_FACES, texture=0,
                    progress=None):
    """What `reliquary web` does: read the model, simplify a copy to web_faces triangles for the
    first level (when it has more), bake its texture (texture > 0: the atlas side in texels, when
    the model has colours), place the camera, write the site. Returns write_site's report, with
    "texture" (texture_bake.site_texture's report) when baked."""
    from .reconstruction import simplify

    check_progress(progress, 0.0)
    full = read_model(model_path)
    annotations = read_annotations(annotations_path, offset=full.offset) if annotations_path else []
    web, tex, baked = None, None, None
    if web_faces and len(full.faces) > web_faces:
        web = simplify(full, web_faces, progress=sub_progress(progress, 0.05, 0.4))
        if texture and full.colors is not None:
            from .texture_bake import site_texture

            web, tex, baked = site_texture(web, full, texture, progress=sub_progress(progress, 0.4, 0.7))
    title = title or os.path.splitext(os.path.basename(str(model_path)))[0]
    report = write_site(out_dir, full, web, None, annotations, title, texture=tex,
                        progress=sub_progress(progress, 0.7, 1.0))
    if baked is not None:
        report["texture"] = baked
    return report
