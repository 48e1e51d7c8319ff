"""The web model's colour texture, baked without Blender (bpy-free): a per-triangle atlas of the
simplified model, each texel coloured by the full model's vertex colours at the closest point of
its surface (native MeshIndex, Embree), written as PNG.

Why not Smart UV Project + a Cycles selected-to-active bake (what Export Web Walkthrough did
before; docs/benchmarks.md "Baked texture vs vertex colours"): at 150 k triangles Smart UV makes
tens of thousands of small islands, and its island margins plus the bake's 16 px dilation take
most of a 2048² atlas, so each triangle had few texels; the viewer's mipmaps then mixed
neighbouring islands; rays cast along the cage normals pick up the wrong surface at thin parts
(shelf boards: light streaks); JPEG's 8×8 blocks and 4:2:0 chroma bled across the island borders;
and it took 16 min. Here:

- Atlas: adjacent triangles are paired across their longest shared edge into one square cell
  (the shared edge is the cell's diagonal, so colour is continuous across it); a cell's side
  follows the square root of its area (texel density even over the model), cells are packed in
  shelves, and each has a one-texel gutter: bilinear filtering never reads another cell's texels.
  No mipmaps (the sampler says LINEAR): their lower levels would mix cells.
- Colours: every texel centre (gutter ones clamped onto their triangle) is mapped to a point of
  the web model, then to the closest point of the full model, whose vertex colours (sRGB bytes,
  interpolated as the viewer interpolates them) give the texel. No rays, no cage: the web model
  lies within the simplification error of the full one, so the nearest surface is the right one.
- PNG (lossless, zlib, per-row filters): no block artefacts at the cell borders.
"""
import struct
import zlib

import numpy as np

from . import native
from .pipeline import check_progress, sub_progress
from .reconstruction import Mesh

class AtlasFull(ValueError):
    """The web model has too many triangles for the texture size (at least MIN_LEG texels a leg)."""


GUTTER = 1          # texels around each cell (bilinear filtering reads one texel beyond a point)
MIN_LEG = 2         # texels of a cell's shortest triangle leg
MAX_LEG = 126       # and its longest


def _pairs(faces, vertices):
    """Triangles paired across shared edges, longest first: (first, a, b, c, g, d, flip) arrays;
    triangle `first` is (a, b, c) in its own winding, a-b the edge it shares with its partner g
    (-1: none), whose corner opposite that edge is d; flip: g runs a-b the same way as first."""
    f = np.asarray(faces, dtype=np.int64)
    m = len(f)
    # edge k of face i runs f[i, k] -> f[i, (k+1)%3]; opposite corner f[i, (k+2)%3]
    e0 = f.reshape(-1)
    e1 = f[:, [1, 2, 0]].reshape(-1)
    lo, hi = np.minimum(e0, e1), np.maximum(e0, e1)
    key = lo * (int(f.max()) + 1 if m else 1) + hi
    order = np.argsort(key, kind="stable")
    ks = key[order]
    same = np.nonzero(ks[1:] == ks[:-1])[0]
    # an edge shared by exactly two faces (not three or more)
    ok = np.ones(len(same), dtype=bool)
    if len(same) > 1:
        ok[1:] &= same[1:] != same[:-1] + 1
        ok[:-1] &= same[:-1] + 1 != same[1:]
    same = same[ok]
    ea, eb = order[same], order[same + 1]  # half-edge ids (3 * face + k)
    fa, fb = ea // 3, eb // 3
    keep = fa != fb
    ea, eb, fa, fb = ea[keep], eb[keep], fa[keep], fb[keep]
    v = np.asarray(vertices, dtype=np.float64)
    length = np.linalg.norm(v[e0[ea]] - v[e1[ea]], axis=1)
    partner = np.full(m, -1, dtype=np.int64)
    edge_of = np.full(m, -1, dtype=np.int64)
    for i in np.argsort(-length, kind="stable"):  # greedy matching, longest shared edge first
        a, b = fa[i], fb[i]
        if partner[a] < 0 and partner[b] < 0:
            partner[a], partner[b] = b, a
            edge_of[a] = ea[i]
            edge_of[b] = eb[i]
    first = np.nonzero((partner < 0) | (np.arange(m) < partner))[0]
    k = np.where(edge_of[first] >= 0, edge_of[first] % 3, 0)
    a = f[first, k]
    b = f[first, (k + 1) % 3]
    c = f[first, (k + 2) % 3]
    g = partner[first]
    d = np.full(len(first), -1, dtype=np.int64)
    has = g >= 0
    kg = edge_of[g[has]] % 3
    d[has] = f[g[has], (kg + 2) % 3]
    flip = np.zeros(len(first), dtype=bool)  # the partner runs the shared edge the same way (inconsistent winding)
    flip[has] = f[g[has], kg] == a[has]
    return first, a, b, c, g, d, flip


def _shelf_pack(sides, width):
    """Cells of the given sides (texels, sorted descending) in shelves of a width-wide atlas:
    (x, y) per cell and the height used."""
    x = np.empty(len(sides), dtype=np.int64)
    y = np.empty(len(sides), dtype=np.int64)
    cx = cy = row = 0
    for i, s in enumerate(sides.tolist()):
        if cx + s > width:
            cy += row
            cx = row = 0
        x[i], y[i] = cx, cy
        cx += s
        row = max(row, s)
    return x, y, cy + row


def atlas(mesh, size=2048):
    """A per-triangle-pair UV atlas of mesh (see the module doc).

    Returns dict(cells: (first, a, b, c, g, d, flip, x, y, leg) arrays, size, used (fraction of the
    atlas's texels in cells)). Raises ValueError when even the smallest cells do not fit.
    """
    if mesh.empty:
        raise ValueError("bake: the web model has no triangles")
    first, a, b, c, g, d, flip = _pairs(mesh.faces, mesh.vertices)
    v = mesh.vertices.astype(np.float64)
    area = 0.5 * np.linalg.norm(np.cross(v[a] - v[c], v[b] - v[c]), axis=1)
    has = g >= 0
    area[has] += 0.5 * np.linalg.norm(np.cross(v[a[has]] - v[d[has]], v[b[has]] - v[d[has]]), axis=1)
    root = np.sqrt(np.maximum(area, 0))
    total = float(size) * size * 0.97  # room for the shelves' ragged ends

    def legs(k):
        return np.clip(np.floor(root * k), MIN_LEG, MAX_LEG).astype(np.int64)

    lo, hi = 0.0, float(MAX_LEG) / max(float(root.min()), 1e-12)
    if np.sum((MIN_LEG + 2 * GUTTER) ** 2 * np.ones(len(root))) > total:
        raise AtlasFull("bake: %d triangles do not fit a %d² atlas (at least %d texels each); give a "
                         "larger texture or fewer triangles" % (len(mesh.faces), size, (MIN_LEG + 2) ** 2 // 2))
    for _ in range(60):  # the largest density whose cells fit
        k = 0.5 * (lo + hi)
        if np.sum((legs(k) + 2 * GUTTER) ** 2) <= total:
            lo = k
        else:
            hi = k
    while True:
        leg = legs(lo)
        order = np.argsort(-leg, kind="stable")
        x, y, used_h = _shelf_pack(leg[order] + 2 * GUTTER, size)
        if used_h <= size:
            break
        lo *= 0.98
    inv = np.empty_like(order)
    inv[order] = np.arange(len(order))
    cells = dict(first=first, a=a, b=b, c=c, g=g, d=d, flip=flip, x=x[inv], y=y[inv], leg=leg)
    return dict(cells=cells, size=size, used=float(np.sum((leg + 2 * GUTTER) ** 2)) / (size * size))


def textured_mesh(mesh, at):
    """mesh split at the atlas's cell borders: (Mesh with one vertex per (vertex, cell corner),
    uv (N, 2) in Blender's convention, v up), colours kept (the vertex-colour fallback)."""
    cl, size = at["cells"], at["size"]
    x0 = (cl["x"] + GUTTER).astype(np.float64)
    y0 = (cl["y"] + GUTTER).astype(np.float64)
    L = cl["leg"].astype(np.float64)
    # corners in texel coordinates (x right, y down from the image's top row)
    pc = np.stack([x0, y0], 1)
    pa = np.stack([x0 + L, y0], 1)
    pb = np.stack([x0, y0 + L], 1)
    pd = np.stack([x0 + L, y0 + L], 1)
    has = cl["g"] >= 0
    fl = cl["flip"][has][:, None]
    gv = np.stack([cl["d"][has], cl["b"][has], cl["a"][has]], 1)
    gt = np.stack([pd[has], pb[has], pa[has]], 1)
    tri_v = [np.stack([cl["c"], cl["a"], cl["b"]], 1), np.where(fl, gv[:, [0, 2, 1]], gv)]  # each keeps its winding
    tri_t = [np.stack([pc, pa, pb], 1), np.where(fl[..., None], gt[:, [0, 2, 1]], gt)]
    fv = np.concatenate(tri_v).reshape(-1)
    ft = np.concatenate(tri_t).reshape(-1, 2)
    key = np.concatenate([fv[:, None].astype(np.float64), ft], axis=1)
    _, first, inverse = np.unique(key, axis=0, return_index=True, return_inverse=True)
    verts = fv[first]
    uv = ft[first] / size
    uv[:, 1] = 1.0 - uv[:, 1]
    faces = inverse.reshape(-1, 3).astype(np.int64)
    out = Mesh(mesh.vertices[verts], faces, mesh.offset, None if mesh.colors is None else mesh.colors[verts])
    return out, uv


def bake(web, full, size=2048, progress=None):
    """The full model's vertex colours baked onto a per-triangle atlas of the web model.

    web, full: reconstruction.Mesh (full with colours; offsets may differ). size: the atlas side
    in texels. Returns dict(mesh (web split at cell borders), uv (N, 2), image (size, size, 3)
    uint8, top row first, used (atlas fraction in cells), texels (baked), distance_median m).
    """
    if full.colors is None:
        raise ValueError("bake: the full model has no vertex colours to bake")
    if full.empty:
        raise ValueError("bake: the full model has no triangles")
    size = int(size)
    if not 64 <= size <= 16384:
        raise ValueError("bake: texture size: expected 64 to 16384 texels, got %d" % size)
    nat = native.load()
    check_progress(progress, 0.0)
    at = atlas(web, size)
    check_progress(progress, 0.1)
    index = nat.MeshIndex(full.vertices, full.faces)
    shift = (np.asarray(web.offset, dtype=np.float64) - np.asarray(full.offset, dtype=np.float64))
    V = web.vertices.astype(np.float64) + shift
    fcol = full.colors.astype(np.float32)
    ffaces = np.asarray(full.faces, dtype=np.int64)
    image = np.zeros((size, size, 3), dtype=np.uint8)
    image[:] = np.rint(fcol.mean(axis=0)).astype(np.uint8)  # texels no cell uses
    cl = at["cells"]
    sides = np.unique(cl["leg"])
    done, total, dists = 0, len(cl["leg"]), []
    for L in sides.tolist():
        sel = np.nonzero(cl["leg"] == L)[0]
        s = L + 2 * GUTTER
        j, i = np.mgrid[0:s, 0:s]  # row (y), column (x) within the cell
        tx = (i.reshape(-1) + 0.5 - GUTTER) / L  # u along c->a (f) ; texel centre, cell coordinates
        ty = (j.reshape(-1) + 0.5 - GUTTER) / L  # v along c->b
        in_f = tx + ty <= 1.0
        for chunk in np.array_split(sel, max(1, len(sel) * s * s // 400000)):
            if not len(chunk):
                continue
            n = len(chunk)
            u = np.broadcast_to(tx, (n, s * s))
            w = np.broadcast_to(ty, (n, s * s))
            f_side = np.broadcast_to(in_f, (n, s * s)) | (cl["g"][chunk] < 0)[:, None]
            # f: c + u (a - c) + v (b - c); g: d + (1 - u) (b - d) + (1 - v) (a - d)
            uu = np.where(f_side, u, 1.0 - u)
            vv = np.where(f_side, w, 1.0 - w)
            uu, vv = np.clip(uu, 0, 1), np.clip(vv, 0, 1)
            over = uu + vv
            scale = np.where(over > 1, 1.0 / np.maximum(over, 1e-12), 1.0)
            uu, vv = uu * scale, vv * scale
            d = np.where(cl["g"][chunk] >= 0, cl["d"][chunk], cl["c"][chunk])
            o = np.where(f_side, cl["c"][chunk][:, None], d[:, None])
            pu = np.where(f_side, cl["a"][chunk][:, None], cl["b"][chunk][:, None])
            pv = np.where(f_side, cl["b"][chunk][:, None], cl["a"][chunk][:, None])
            P = V[o] + uu[..., None] * (V[pu] - V[o]) + vv[..., None] * (V[pv] - V[o])
            q = index.closest_points(P.reshape(-1, 3).astype(np.float32))
            t = np.asarray(q["triangles"])
            bary = np.asarray(q["barycentrics"], dtype=np.float32)
            hit = t >= 0
            col = np.zeros((len(t), 3), dtype=np.float32)
            tri = ffaces[t[hit]]
            col[hit] = (bary[hit, 0:1] * fcol[tri[:, 0]] + bary[hit, 1:2] * fcol[tri[:, 1]]
                        + bary[hit, 2:3] * fcol[tri[:, 2]])
            col[~hit] = fcol.mean(axis=0)
            dists.append(np.asarray(q["distances"])[hit][:: max(1, len(t) // 2000)])
            rows = (cl["y"][chunk][:, None] + j.reshape(-1)[None, :]).reshape(-1)
            cols = (cl["x"][chunk][:, None] + i.reshape(-1)[None, :]).reshape(-1)
            image[rows, cols] = np.clip(np.rint(col), 0, 255).astype(np.uint8)
            done += n
            check_progress(progress, 0.1 + 0.85 * done / total)
    mesh, uv = textured_mesh(web, at)
    check_progress(progress, 1.0)
    dist = np.concatenate(dists) if dists else np.zeros(0)
    return dict(mesh=mesh, uv=uv, image=image, used=at["used"], texels=int(np.sum((cl["leg"] + 2 * GUTTER) ** 2)),
                distance_median=float(np.median(dist)) if len(dist) else float("nan"))


# --- PNG ------------------------------------------------------------------------------------------

def _chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def encode_png(image, level=6, progress=None):
    """image (H, W, 3) or (H, W, 4) uint8, top row first, as PNG bytes (8-bit RGB/RGBA; each row
    with the filter of the smallest absolute sum, as libpng's heuristic). progress is checked
    between bands of rows (Cancelled)."""
    img = np.ascontiguousarray(image)
    if img.dtype != np.uint8 or img.ndim != 3 or img.shape[2] not in (3, 4):
        raise ValueError("png: expected (H, W, 3 or 4) uint8, got %s %s" % (img.shape, img.dtype))
    h, w, ch = img.shape
    z = zlib.compressobj(level)
    parts = []
    band = max(1, (1 << 20) // max(1, w * ch))  # about 1 MB of pixels per step
    for r0 in range(0, h, band):
        check_progress(progress, r0 / h)
        r1 = min(h, r0 + band)
        x = img[max(0, r0 - 1):r1].reshape(-1, w * ch).astype(np.int16)
        left = np.zeros_like(x)
        left[:, ch:] = x[:, :-ch]
        up = np.zeros_like(x)
        up[1:] = x[:-1]
        ul = np.zeros_like(x)
        ul[1:, ch:] = x[:-1, :-ch]
        if r0 > 0:  # the row above the band was only there for the Up/Paeth predictors
            x, left, up, ul = x[1:], left[1:], up[1:], ul[1:]
        p = left + up - ul
        pa, pb, pc = np.abs(p - left), np.abs(p - up), np.abs(p - ul)
        paeth = np.where((pa <= pb) & (pa <= pc), left, np.where(pb <= pc, up, ul))
        cand = np.stack([x, x - left, x - up, x - ((left + up) >> 1), x - paeth]) & 0xFF  # filters 0-4
        signed = np.where(cand > 127, 256 - cand, cand)
        best = np.argmin(signed.sum(axis=2), axis=0)
        rows = cand[best, np.arange(len(x))].astype(np.uint8)
        parts.append(z.compress(np.concatenate([best.astype(np.uint8)[:, None], rows], axis=1).tobytes()))
    parts.append(z.flush())
    check_progress(progress, 1.0)
    header = struct.pack(">IIBBBBB", w, h, 8, 2 if ch == 3 else 6, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", header) + _chunk(b"IDAT", b"".join(parts)) + _chunk(b"IEND", b"")


def site_texture(web, full, size=2048, progress=None):
    """What the site writers call: (web split at the atlas's cells, website.write_site's texture
    dict (uv, PNG image, mime, mipmaps False), bake's report without the arrays)."""
    r = bake(web, full, size, progress=sub_progress(progress, 0.0, 0.8))
    png = encode_png(r["image"], progress=sub_progress(progress, 0.8, 1.0))
    report = {k: v for k, v in r.items() if k not in ("mesh", "uv", "image")}
    report.update(size=int(size), image_bytes=len(png))
    return r["mesh"], dict(uv=r["uv"], image=png, mime="image/png", mipmaps=False), report
