"""website.py and `reliquary web`: the static walkthrough site (files, atomic replace, glTF content
decoded by three.js's MeshoptDecoder, the .glb reader, annotations, CLI errors)."""
import json
import os
import shutil
import struct
import subprocess
import sys

import numpy as np
import pytest

from reliquary import cloud, safe_write, website
from reliquary.reconstruction import Mesh

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "web"))
from room import box_room  # noqa: E402

NODE = shutil.which("node")
DECODER = os.path.join(os.path.dirname(__file__), "..", "web", "decode_glb.mjs")
NODE_MODULES = os.path.join(website.WEB_DIR, "node_modules", "three")


def room(cells=0.5):
    v, f, c = box_room(cells=cells)
    return Mesh(v, f, colors=c)


def decode(path):
    if NODE is None or not os.path.isdir(NODE_MODULES):
        pytest.skip("node or the viewer's node_modules missing (scripts/setup.sh)")
    r = subprocess.run([NODE, DECODER, str(path)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def glb_json(path):
    with open(path, "rb") as f:
        data = f.read()
    n = struct.unpack_from("<I", data, 12)[0]
    return json.loads(data[20:20 + n])


def test_site_files_and_config(tmp_path):
    out = tmp_path / "site"
    full, web = room(0.25), room(1.0)
    ann = [dict(label="Shelf <b>", text="crania", position=[6, 2, 2])]
    r = website.write_site(out, full, web, dict(location=[3, 2, 1.6], direction=[0, 1, 0]), ann, "Chapel & crypt")
    assert sorted(os.listdir(out)) == ["full.glb", "index.html", "site.json", "viewer.js", "web.glb"]
    assert not [p for p in os.listdir(tmp_path) if p != "site"], "temporary folders left behind"
    site = json.loads((out / "site.json").read_text())
    assert site["camera"]["position"] == [3.0, 1.6, -2.0]  # (x, z, -y)
    assert site["camera"]["direction"] == [0.0, 0.0, -1.0]
    assert site["annotations"][0]["position"] == [6.0, 2.0, -2.0]
    assert [lv["file"] for lv in site["levels"]] == ["web.glb", "full.glb"]
    assert site["levels"][0]["triangles"] == len(web.faces) and site["levels"][1]["triangles"] == len(full.faces)
    html = (out / "index.html").read_text()
    assert "<title>Chapel &amp; crypt</title>" in html and "{{" not in html
    inline = html.split('<script id="site" type="application/json">')[1].split("</script>")[0]
    assert json.loads(inline) == site  # the same configuration, "</" escaped
    assert "http://" not in html and "https://" not in html
    assert r["bytes"] == sum(os.path.getsize(out / n) for n in os.listdir(out))
    doc = glb_json(out / "full.glb")
    assert set(doc["extensionsRequired"]) == {"EXT_meshopt_compression", "KHR_mesh_quantization"}
    pos = doc["accessors"][doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"]]
    assert pos["componentType"] == 5123  # 16-bit quantised
    node = doc["nodes"][0]
    lo = np.array(node["translation"]) + np.array(pos["min"]) * node["scale"][0]
    hi = np.array(node["translation"]) + np.array(pos["max"]) * node["scale"][0]
    np.testing.assert_allclose(lo, [0, 0, -4], atol=1e-4)
    np.testing.assert_allclose(hi, [6, 3, 0], atol=1e-4)


def test_meshopt_roundtrip_with_threejs_decoder(tmp_path):
    """The triangles, positions (within the quantisation step) and colours decode as written."""
    full = room(0.5)
    data, rep = website.encode_glb(full)
    path = tmp_path / "m.glb"
    path.write_bytes(data)
    d = decode(path)
    p = website.from_gltf(np.array(d["positions"]).reshape(-1, 3))
    idx = np.array(d["indices"]).reshape(-1, 3)
    assert len(idx) == len(full.faces) and len(p) == len(full.vertices)
    step = rep["position_step"]
    assert step < 1e-4
    # the same set of triangles (as coordinate triples, up to rotation of the corners)
    def keyed(v, f):
        t = np.round(v[f] / 0.01).astype(np.int64).reshape(len(f), 9)  # room vertices lie on a 0.5 m grid
        rot = [np.roll(t.reshape(-1, 3, 3), k, axis=1).reshape(-1, 9) for k in range(3)]
        return {tuple(min(r[i].tolist() for r in rot)) for i in range(len(f))}
    assert keyed(p, idx) == keyed(full.vertices.astype(np.float64), full.faces)


def test_positions_and_colours_match_per_vertex(tmp_path):
    full = room(0.25)
    data, rep = website.encode_glb(full)
    (tmp_path / "m.glb").write_bytes(data)
    d = decode(tmp_path / "m.glb")
    p = website.from_gltf(np.array(d["positions"]).reshape(-1, 3))
    c = np.array(d["colors"]).reshape(-1, 3)
    # match decoded vertices back to the input by position (where the room's surfaces meet, several
    # vertices share one: those are matched only by position)
    v = full.vertices.astype(np.float64)
    key = lambda a: [tuple(k) for k in np.round(a / 0.01).astype(np.int64)]
    lookup, shared = {}, set()
    for i, k in enumerate(key(v)):
        if k in lookup:
            shared.add(k)
        lookup[k] = i
    keys = key(p)
    src = np.array([lookup[k] for k in keys])
    assert np.abs(p - v[src]).max() <= 0.5 * rep["position_step"] * 1.001
    single = np.array([k not in shared for k in keys])
    assert single.sum() > 0.5 * len(keys)
    assert np.array_equal(c[single], full.colors[src[single]])


def test_replaces_site_refuses_other_folders(tmp_path):
    out = tmp_path / "site"
    website.write_site(out, room(), None, None, [], "one")
    assert json.loads((out / "site.json").read_text())["title"] == "one"
    assert [lv["file"] for lv in json.loads((out / "site.json").read_text())["levels"]] == ["full.glb"]
    website.write_site(out, room(), None, None, [], "two")
    assert json.loads((out / "site.json").read_text())["title"] == "two"
    assert sorted(os.listdir(tmp_path)) == ["site"]
    other = tmp_path / "photos"
    other.mkdir()
    (other / "keep.jpg").write_bytes(b"x")
    with pytest.raises(ValueError, match="not a walkthrough site"):
        website.write_site(other, room(), None, None, [], "x")
    assert os.listdir(other) == ["keep.jpg"]


def test_default_camera_stands_on_the_floor(tmp_path):
    out = tmp_path / "site"
    website.write_site(out, room(0.25), None, None, [], "t")
    cam = json.loads((out / "site.json").read_text())["camera"]
    x, y, z = website.from_gltf(cam["position"])
    assert 0 < x < 6 and 0 < y < 4 and abs(z - 1.6) < 1e-6
    assert abs(cam["direction"][1]) < 1e-9  # horizontal


def test_annotations_checked():
    with pytest.raises(ValueError, match="item 0 .*position: expected 3 numbers"):
        website.check_annotations([dict(label="a", position=[1, 2])])
    with pytest.raises(ValueError, match="expected a JSON list"):
        website.check_annotations({"label": "a"})
    assert website.check_annotations([dict(label="a", position=[1, 2, 3])]) == [
        dict(label="a", text="", position=[1.0, 2.0, 3.0])]


def _plain_glb(path, positions, faces, colors_linear, node):
    """A minimal uncompressed .glb as Blender's exporter writes it (float positions, float COLOR_0)."""
    pos = np.asarray(positions, np.float32).tobytes()
    col = np.asarray(colors_linear, np.float32).tobytes()
    idx = np.asarray(faces, np.uint32).tobytes()
    binary = pos + col + idx
    n = len(positions)
    doc = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [node],
           "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "COLOR_0": 1}, "indices": 2}]}],
           "buffers": [{"byteLength": len(binary)}],
           "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(pos)},
                           {"buffer": 0, "byteOffset": len(pos), "byteLength": len(col)},
                           {"buffer": 0, "byteOffset": len(pos) + len(col), "byteLength": len(idx)}],
           "accessors": [{"bufferView": 0, "componentType": 5126, "count": n, "type": "VEC3"},
                         {"bufferView": 1, "componentType": 5126, "count": n, "type": "VEC4"},
                         {"bufferView": 2, "componentType": 5125, "count": len(idx) // 4, "type": "SCALAR"}]}
    js = json.dumps(doc).encode()
    js += b" " * (-len(js) % 4)
    with open(path, "wb") as f:
        f.write(struct.pack("<4sII", b"glTF", 2, 28 + len(js) + len(binary)))
        f.write(struct.pack("<I4s", len(js), b"JSON") + js + struct.pack("<I4s", len(binary), b"BIN\0") + binary)


def test_read_glb_frame_transform_colours(tmp_path):
    p = tmp_path / "m.glb"
    # glTF (y up) triangle, node moved by +1 along glTF x and +2 along glTF y (= model z)
    _plain_glb(p, [[0, 0, 0], [1, 0, 0], [0, 1, -1]], [[0, 1, 2]],
               [[0.0, 0, 0, 1], [1, 1, 1, 1], [0.2158, 0.2158, 0.2158, 1]], {"mesh": 0, "translation": [1, 2, 0]})
    m = website.read_glb(p)
    np.testing.assert_allclose(m.vertices, [[1, 0, 2], [2, 0, 2], [1, 1, 3]], atol=1e-6)  # (x, -z, y)
    assert m.colors.tolist() == [[0, 0, 0], [255, 255, 255], [128, 128, 128]]  # linear 0.2158 -> sRGB 128
    assert m.faces.tolist() == [[0, 1, 2]]


def test_read_glb_errors(tmp_path):
    p = tmp_path / "x.glb"
    p.write_bytes(b"not a gltf at all....")
    with pytest.raises(ValueError, match="x.glb: not a binary glTF"):
        website.read_glb(p)
    (tmp_path / "x.obj").write_text("")
    with pytest.raises(ValueError, match="expected a .glb or .ply"):
        website.read_model(tmp_path / "x.obj")


def test_cli_web_from_ply(cli, tmp_path):
    v, f, c = box_room(cells=0.25)
    model = tmp_path / "room.ply"
    from reliquary.cloud import PointCloud
    cloud.write(model, PointCloud(positions=v, colors=c, faces=f))
    ann = tmp_path / "ann.json"
    ann.write_text(json.dumps([{"label": "Door", "text": "west", "position": [0, 2, 1.5]}]))
    out = tmp_path / "site"
    r = cli("web", model, out, "--title", "Room", "--annotations", ann, "--web-faces", "500")
    assert r.returncode == 0, r.stderr
    assert "wrote" in r.stdout and "1 annotations" in r.stdout
    site = json.loads((out / "site.json").read_text())
    assert site["title"] == "Room" and len(site["levels"]) == 2
    assert site["levels"][0]["triangles"] <= 500 < site["levels"][1]["triangles"] == len(f)
    assert site["annotations"][0]["position"] == [0.0, 1.5, -2.0]


def test_cli_web_errors(cli, tmp_path):
    bad = tmp_path / "ann.json"
    bad.write_text("[{\"label\": \"a\"}]")
    v, f, c = box_room(cells=1.0)
    model = tmp_path / "room.ply"
    from reliquary.cloud import PointCloud
    cloud.write(model, PointCloud(positions=v, colors=c, faces=f))
    r = cli("web", model, tmp_path / "s", "--annotations", bad)
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and "item 0" in r.stderr
    r = cli("web", tmp_path / "missing.glb", tmp_path / "s")
    assert r.returncode == 2 and "no such file" in r.stderr
    assert not (tmp_path / "s").exists()


def test_textured_level(tmp_path):
    """A texture on the web level: TEXCOORD_0 (16-bit, v flipped to glTF's top-left origin), the
    image in the binary chunk, no COLOR_0 (the texture is the colour); the full level unchanged."""
    web = room(1.0)
    rng = np.random.default_rng(2)
    uv = rng.random((len(web.vertices), 2))
    image = b"\x89PNG\r\n\x1a\n" + bytes(100)  # the writer does not decode it
    out = tmp_path / "site"
    website.write_site(out, room(0.5), web, None, [], "t", texture=dict(uv=uv, image=image, mime="image/png"))
    site = json.loads((out / "site.json").read_text())
    assert [lv["textured"] for lv in site["levels"]] == [True, False]
    doc = glb_json(out / "web.glb")
    attrs = doc["meshes"][0]["primitives"][0]["attributes"]
    assert "TEXCOORD_0" in attrs and "COLOR_0" not in attrs
    assert doc["images"][0]["mimeType"] == "image/png"
    assert doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] == {"index": 0}
    assert "COLOR_0" in glb_json(out / "full.glb")["meshes"][0]["primitives"][0]["attributes"]
    d = decode(out / "web.glb")
    p = website.from_gltf(np.array(d["positions"]).reshape(-1, 3))
    t = np.array(d["uv"]).reshape(-1, 2)
    # each decoded vertex's uv is its input vertex's, v flipped, within the 16-bit step
    v = web.vertices.astype(np.float64)
    for k in range(0, len(p), 7):
        i = np.argmin(np.abs(v - p[k]).sum(axis=1) + np.abs(uv - [t[k, 0], 1 - t[k, 1]]).sum(axis=1))
        assert np.abs(v[i] - p[k]).max() < 1e-3
        assert abs(uv[i, 0] - t[k, 0]) <= 1 / 65535 and abs(uv[i, 1] - (1 - t[k, 1])) <= 1 / 65535
    with pytest.raises(ValueError, match="texture coordinates: expected"):
        website.write_site(tmp_path / "s2", room(0.5), web, None, [], "t", texture=dict(uv=uv[:5], image=image))


def test_cli_web_from_glb(cli, tmp_path):
    """A .glb as Blender exports it (y up, float colours) -> a site whose full level has its triangles."""
    v, f, c = box_room(cells=1.0)
    g = tmp_path / "room.glb"
    lin = np.concatenate([((c / 255.0 + 0.055) / 1.055) ** 2.4, np.ones((len(c), 1))], axis=1)
    _plain_glb(g, website.to_gltf(v), f, lin, {"mesh": 0})
    r = cli("web", g, tmp_path / "site", "--web-faces", "0")
    assert r.returncode == 0, r.stderr
    site = json.loads((tmp_path / "site" / "site.json").read_text())
    assert [lv["triangles"] for lv in site["levels"]] == [len(f)]
    cam = website.from_gltf(site["camera"]["position"])
    assert abs(cam[2] - 1.6) < 1e-6  # stands on the room's floor (z = 0)
    r = cli("web", tmp_path / "site" / "full.glb", tmp_path / "again")  # our own compressed output
    assert r.returncode == 2 and "compressed glTF" in r.stderr


# ---- replacing and cancelling ------------------------------------------------------------------

def _tree(path):
    return {n: open(os.path.join(path, n), "rb").read() for n in sorted(os.listdir(path))}


def test_replace_is_one_exchange_never_missing(tmp_path):
    """An earlier site is swapped out by renameat2(RENAME_EXCHANGE): a reader polling the folder
    never finds it missing (where the file system has the call; else two renames, documented)."""
    import threading

    a, b = tmp_path / "a", tmp_path / "b"
    a.mkdir()
    b.mkdir()
    (a / "x").write_text("a")
    (b / "x").write_text("b")
    if not safe_write.exchange(a, b):
        pytest.skip("renameat2(RENAME_EXCHANGE) not available here")
    assert (a / "x").read_text() == "b" and (b / "x").read_text() == "a"
    out = tmp_path / "site"
    website.write_site(out, room(1.0), None, None, [], "0")
    missing, stop = [], threading.Event()

    def poll():
        while not stop.is_set():
            if not os.path.isfile(out / "site.json"):
                missing.append(1)

    t = threading.Thread(target=poll)
    t.start()
    try:
        for i in range(1, 6):
            website.write_site(out, room(1.0), None, None, [], str(i))
    finally:
        stop.set()
        t.join()
    assert not missing and json.loads((out / "site.json").read_text())["title"] == "5"
    assert sorted(os.listdir(tmp_path)) == ["a", "b", "site"]


def test_cancelled_write_leaves_the_earlier_site(tmp_path):
    from reliquary.errors import Cancelled

    out = tmp_path / "site"
    website.write_site(out, room(0.5), room(1.0), None, [], "old")
    before = _tree(out)
    for at in (0.0, 0.3, 0.7, 1.0):
        with pytest.raises(Cancelled):
            website.write_site(out, room(0.25), room(1.0), None, [], "new", progress=lambda f: f < at)
        assert _tree(out) == before, at
        assert sorted(os.listdir(tmp_path)) == ["site"], os.listdir(tmp_path)
    with pytest.raises(Cancelled):
        website.write_site(tmp_path / "fresh", room(0.5), None, None, [], "x", progress=lambda f: f < 0.5)
    assert sorted(os.listdir(tmp_path)) == ["site"]


def test_cli_web_ctrl_c_exits_130_and_leaves_no_half_site(tmp_path):
    import signal
    import time

    from conftest import ADDON_DIR, wait_until_running
    from reliquary.cloud import PointCloud

    v, f, c = box_room(cells=0.04)  # 160 k triangles: a few seconds of reading, simplifying, baking
    model = tmp_path / "room.ply"
    cloud.write(model, PointCloud(positions=v, colors=c, faces=f))
    out = tmp_path / "site"
    website.write_site(out, room(1.0), None, None, [], "old")
    before, parent = _tree(out), sorted(os.listdir(tmp_path))
    env = dict(os.environ, PYTHONPATH=ADDON_DIR)
    codes = []
    for delay in (0.2, 1.0, 2.5):
        p = subprocess.Popen([sys.executable, "-m", "reliquary", "web", str(model), str(out), "--title", "new",
                              "--web-faces", "20000", "--texture", "1024"],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env)
        wait_until_running(p)
        time.sleep(delay)
        p.send_signal(signal.SIGINT)
        _, err = p.communicate(timeout=120)
        codes.append(p.returncode)
        assert p.returncode in (0, 130), err
        assert b"Traceback" not in err, err
        assert sorted(os.listdir(tmp_path)) == parent, os.listdir(tmp_path)  # no temporary folder left
        if p.returncode == 130:
            assert _tree(out) == before, delay
        else:  # it finished first: the whole new site
            assert json.loads((out / "site.json").read_text())["title"] == "new"
            website.write_site(out, room(1.0), None, None, [], "old")
            before = _tree(out)
    assert 130 in codes, codes
