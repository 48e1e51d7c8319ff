"""texture_bake: the per-triangle-pair atlas (cells inside the atlas, never overlapping, every
triangle once), the bake (the texture, sampled as the viewer samples it, reproduces a colour
field the web model's own vertex colours cannot), and the PNG writer (decoded back exactly)."""
import os
import struct
import sys
import zlib

import numpy as np
import pytest

from reliquary import texture_bake
from reliquary.errors import Cancelled
from reliquary.reconstruction import Mesh

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "web"))
from room import box_room  # noqa: E402


def field(p):
    """A smooth colour field with detail finer than a 1 m mesh (wavelength 0.6-0.9 m)."""
    p = np.asarray(p, dtype=np.float64)
    r = 128 + 90 * np.sin(2 * np.pi * p[:, 0] / 0.7) * np.cos(2 * np.pi * p[:, 2] / 0.9)
    g = 128 + 90 * np.sin(2 * np.pi * (p[:, 1] + p[:, 2]) / 0.6)
    b = 100 + 60 * np.cos(2 * np.pi * (p[:, 0] - p[:, 1]) / 0.8)
    return np.clip(np.stack([r, g, b], 1), 0, 255)


def room(cells, offset=(0.0, 0.0, 0.0)):
    v, f, _ = box_room(cells=cells)
    off = np.asarray(offset, dtype=np.float64)
    return Mesh((v - off).astype(np.float32), f, off, np.rint(field(v)).astype(np.uint8))


def sample(image, uv):
    """Bilinear lookup as WebGL does it (LINEAR, clamp to edge); uv in Blender's convention."""
    h, w = image.shape[:2]
    x = np.clip(uv[:, 0] * w - 0.5, 0, w - 1)
    y = np.clip((1.0 - uv[:, 1]) * h - 0.5, 0, h - 1)
    x0, y0 = np.floor(x).astype(int), np.floor(y).astype(int)
    x1, y1 = np.minimum(x0 + 1, w - 1), np.minimum(y0 + 1, h - 1)
    fx, fy = (x - x0)[:, None], (y - y0)[:, None]
    im = image.astype(np.float64)
    return ((1 - fx) * (1 - fy) * im[y0, x0] + fx * (1 - fy) * im[y0, x1]
            + (1 - fx) * fy * im[y1, x0] + fx * fy * im[y1, x1])


def random_points(mesh, uv, n, seed=0):
    """n random surface points of mesh: (positions in the model frame, their uv, their vertex colour)."""
    rng = np.random.default_rng(seed)
    t = rng.integers(0, len(mesh.faces), n)
    w = rng.dirichlet([1, 1, 1], n)
    f = mesh.faces[t]
    pos = np.einsum("ij,ijk->ik", w, mesh.vertices.astype(np.float64)[f]) + mesh.offset
    tex = np.einsum("ij,ijk->ik", w, uv[f])
    col = np.einsum("ij,ijk->ik", w, mesh.colors.astype(np.float64)[f])
    return pos, tex, col


def test_atlas_cells_tile_without_overlap():
    web = room(0.5)
    at = texture_bake.atlas(web, size=256)
    cl = at["cells"]
    side = cl["leg"] + 2 * texture_bake.GUTTER
    assert cl["x"].min() >= 0 and cl["y"].min() >= 0
    assert (cl["x"] + side).max() <= 256 and (cl["y"] + side).max() <= 256
    cover = np.zeros((256, 256), dtype=np.int32)
    for x, y, s in zip(cl["x"], cl["y"], side):
        cover[y:y + s, x:x + s] += 1
    assert cover.max() == 1, "cells overlap"
    assert 0.5 < at["used"] <= 1.0, at["used"]
    # every triangle exactly once: as the first of a cell or as its partner
    tri = np.concatenate([cl["first"], cl["g"][cl["g"] >= 0]])
    assert np.array_equal(np.sort(tri), np.arange(len(web.faces)))
    # partners share the edge a-b, and d is the partner's third corner
    has = cl["g"] >= 0
    assert has.mean() > 0.9, has.mean()
    for i in np.nonzero(has)[0][:200]:
        g = set(web.faces[cl["g"][i]].tolist())
        assert {cl["a"][i], cl["b"][i], cl["d"][i]} == g
        assert set(web.faces[cl["first"][i]].tolist()) == {cl["a"][i], cl["b"][i], cl["c"][i]}


def test_textured_mesh_keeps_the_triangles_and_their_winding():
    web = room(0.5)
    at = texture_bake.atlas(web, size=256)
    mesh, uv = texture_bake.textured_mesh(web, at)
    assert len(mesh.faces) == len(web.faces) and uv.shape == (len(mesh.vertices), 2)
    assert uv.min() >= 0 and uv.max() <= 1
    def key(m):  # each triangle as its corners from the smallest rotation: same set = same triangles, same winding
        p = np.round(m.vertices[m.faces].astype(np.float64), 5)
        return sorted(min(tuple(np.roll(t, -k, axis=0).ravel()) for k in range(3)) for t in p)

    assert key(mesh) == key(web), "the split mesh has other triangles (or another winding)"
    # a shared edge inside a cell keeps its vertices: fewer than 3 vertices per triangle
    assert len(mesh.vertices) < 3 * len(mesh.faces)


def test_bake_reproduces_the_full_models_colours():
    full, web = room(0.05, offset=(0.3, -0.2, 0.1)), room(1.0)
    r = texture_bake.bake(web, full, size=512)
    assert r["image"].shape == (512, 512, 3) and r["image"].dtype == np.uint8
    pos, tex, vcol = random_points(r["mesh"], r["uv"], 20000)
    truth = field(pos)
    err_tex = np.sqrt(np.mean((sample(r["image"], tex) - truth) ** 2))
    err_vc = np.sqrt(np.mean((vcol - truth) ** 2))
    assert err_tex < 6.0, err_tex  # the full model's own interpolation and 8-bit rounding
    assert err_vc > 4 * err_tex, (err_vc, err_tex)
    assert r["distance_median"] < 1e-3


def test_bake_refuses_and_cancels():
    full, web = room(0.25), room(1.0)
    with pytest.raises(ValueError, match="no vertex colours"):
        texture_bake.bake(web, Mesh(full.vertices, full.faces, full.offset, None))
    with pytest.raises(ValueError, match="texture size"):
        texture_bake.bake(web, full, size=10)
    with pytest.raises(ValueError, match="do not fit"):
        texture_bake.bake(room(0.1), full, size=64)
    with pytest.raises(Cancelled):
        texture_bake.bake(web, full, size=256, progress=lambda f: f < 0.5)


def _decode_png(data):
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    at, idat, header = 8, b"", None
    while at < len(data):
        n, kind = struct.unpack_from(">I4s", data, at)
        body = data[at + 8:at + 8 + n]
        assert struct.unpack_from(">I", data, at + 8 + n)[0] == zlib.crc32(kind + body) & 0xFFFFFFFF
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        at += 12 + n
    w, h, depth, ctype = header[:4]
    ch = {2: 3, 6: 4}[ctype]
    raw = np.frombuffer(zlib.decompress(idat), dtype=np.uint8).reshape(h, 1 + w * ch)
    out = np.zeros((h, w * ch), dtype=np.int32)
    for y in range(h):
        ft, row = raw[y, 0], raw[y, 1:].astype(np.int32)
        up = out[y - 1] if y else np.zeros(w * ch, dtype=np.int32)
        cur = np.zeros(w * ch, dtype=np.int32)
        for x in range(w * ch):
            a = cur[x - ch] if x >= ch else 0
            b = up[x]
            c = up[x - ch] if x >= ch else 0
            pred = [0, a, b, (a + b) // 2, 0][ft]
            if ft == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
            cur[x] = (row[x] + pred) & 0xFF
        out[y] = cur
    return out.reshape(h, w, ch).astype(np.uint8)


def test_png_round_trip():
    rng = np.random.default_rng(3)
    smooth = np.cumsum(rng.integers(-3, 4, (40, 37, 3)), axis=1) + 128
    img = np.clip(smooth, 0, 255).astype(np.uint8)
    img[5:9, 10:30] = rng.integers(0, 256, (4, 20, 3))  # noise: other filters win on these rows
    back = _decode_png(texture_bake.encode_png(img))
    assert np.array_equal(back, img)
    rgba = np.concatenate([img, np.full(img.shape[:2] + (1,), 200, np.uint8)], axis=2)
    assert np.array_equal(_decode_png(texture_bake.encode_png(rgba)), rgba)
    with pytest.raises(ValueError, match="expected"):
        texture_bake.encode_png(img.astype(np.float32))
