"""Does the baked texture make the simplified web model look like the full one? Renders (the
walkthrough viewer itself, headless Chromium, software GL) of the web model with its baked atlas,
of the web model with vertex colours only, and of the full model, from the same views inside the
chapel; PSNR (RGB) and SSIM (luminance, 11x11 Gaussian window, sigma 1.5) of each web render
against the full model's.

  PYTHONPATH=addon /usr/bin/python3 tests/bench/bench_web_texture.py [--model assets/chapel/truth.ply]
        [--web-faces 150000] [--texture 2048]

The bake is the one every site writer uses (texture_bake.site_texture, bpy-free: a
per-triangle-pair atlas, closest-point colours from the full model, PNG, no mipmaps). The earlier
Blender bake (Smart UV Project + Cycles selected-to-active, JPEG) was measured by this script up
to commit c41aea6 (`--baker cycles` there); its figures are in docs/benchmarks.md.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "addon"))


def write_sites(model, web_faces, texture, out):
    """Two sites in out/: textured/ (baked web level + full) and plain/ (web level with vertex colours)."""
    from reliquary import texture_bake, website
    from reliquary.reconstruction import simplify

    full = website.read_model(model)
    small = simplify(full, web_faces)
    cam = website.default_camera(full)
    t0 = time.perf_counter()
    textured, tex, baked = texture_bake.site_texture(small, full, texture)
    t_bake = time.perf_counter() - t0
    website.write_site(os.path.join(out, "textured"), full, textured, cam, [], "textured", texture=tex)
    website.write_site(os.path.join(out, "plain"), full, small, cam, [], "plain")
    info = dict(bake_s=t_bake, web_triangles=len(small.faces), full_triangles=len(full.faces),
                textured_vertices=len(textured.vertices), web_vertices=len(small.vertices), camera=cam, **baked)
    with open(os.path.join(out, "bake.json"), "w") as f:
        json.dump(info, f)


def _gauss(img, sigma=1.5, radius=5):
    x = np.arange(-radius, radius + 1)
    k = np.exp(-x * x / (2 * sigma * sigma))
    k /= k.sum()
    out = np.apply_along_axis(lambda r: np.convolve(r, k, mode="valid"), 1, img)
    return np.apply_along_axis(lambda c: np.convolve(c, k, mode="valid"), 0, out)


def ssim(a, b):
    """Mean SSIM of two luminance images in [0, 255] (Wang et al. 2004 constants)."""
    a, b = a.astype(np.float64), b.astype(np.float64)
    c1, c2 = (0.01 * 255) ** 2, (0.03 * 255) ** 2
    ma, mb = _gauss(a), _gauss(b)
    va, vb = _gauss(a * a) - ma * ma, _gauss(b * b) - mb * mb
    cov = _gauss(a * b) - ma * mb
    s = ((2 * ma * mb + c1) * (2 * cov + c2)) / ((ma * ma + mb * mb + c1) * (va + vb + c2))
    return float(s.mean())


def psnr(a, b):
    mse = np.mean((a.astype(np.float64) - b.astype(np.float64)) ** 2)
    return float("inf") if mse == 0 else float(10 * np.log10(255.0 ** 2 / mse))


def render(site, views_path, prefix, level, size):
    r = subprocess.run(["node", os.path.join(ROOT, "tests", "web", "render_views.mjs"), site, views_path, prefix,
                        "--level", level, "--size", size], capture_output=True, text=True, timeout=1800)
    if r.returncode != 0:
        raise RuntimeError("render_views failed: " + r.stderr[-2000:])
    return json.loads(r.stdout.strip().splitlines()[-1])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--model", default=os.path.join(ROOT, "assets", "chapel", "truth.ply"))
    ap.add_argument("--web-faces", type=int, default=150000)
    ap.add_argument("--texture", type=int, default=2048)
    ap.add_argument("--size", default="960x600")
    args = ap.parse_args()
    print("load before:", open("/proc/loadavg").read().split()[:3])
    tmp = tempfile.mkdtemp(prefix="bench-webtex-")
    write_sites(args.model, args.web_faces, args.texture, tmp)
    info = json.load(open(os.path.join(tmp, "bake.json")))
    # views: along the chapel's long axis through the start point, four headings each, slightly down
    from reliquary import website

    cam = info["camera"]
    start = np.asarray(cam["location"], dtype=np.float64)
    views = []
    for dx in (-1.5, 0.0, 1.5, 3.0):
        for a in range(4):
            ang = a * np.pi / 2 + 0.4
            eye = start + [dx, 0.0, 0.0]
            d = [np.cos(ang), np.sin(ang), -0.15]
            views.append(dict(eye=[float(x) for x in website.to_gltf(eye)], direction=[float(x) for x in website.to_gltf(d)]))
    vpath = os.path.join(tmp, "views.json")
    json.dump(views, open(vpath, "w"))
    shots = {}
    for name, site, level in (("full", "textured", "full"), ("textured", "textured", "web"), ("vertex", "plain", "web")):
        meta = render(os.path.join(tmp, site), vpath, os.path.join(tmp, name), level, args.size)
        w, h = meta["width"], meta["height"]
        shots[name] = [np.fromfile(os.path.join(tmp, "%s_%d.rgba" % (name, i)), dtype=np.uint8).reshape(h, w, 4)[::-1, :, :3]
                       for i in range(len(views))]
    lum = lambda im: im @ np.array([0.299, 0.587, 0.114])
    rows = {}
    for name in ("textured", "vertex"):
        p = [psnr(a, b) for a, b in zip(shots[name], shots["full"])]
        s = [ssim(lum(a), lum(b)) for a, b in zip(shots[name], shots["full"])]
        rows[name] = dict(psnr_mean=round(float(np.mean(p)), 2), psnr_min=round(float(np.min(p)), 2),
                          ssim_mean=round(float(np.mean(s)), 4), ssim_min=round(float(np.min(s)), 4))
    sizes = {n: os.path.getsize(os.path.join(tmp, site, "web.glb")) for n, site in (("textured", "textured"), ("vertex", "plain"))}
    print("load after:", open("/proc/loadavg").read().split()[:3])
    print(json.dumps(dict(info, views=len(views), size=args.size, metrics=rows, web_glb_bytes=sizes), indent=1))
    print("| web model | PSNR dB mean (min) | SSIM mean (min) | web.glb MB |")
    print("| --- | --- | --- | --- |")
    for name, label in (("textured", "%d tri + %d² baked texture" % (info["web_triangles"], args.texture)),
                        ("vertex", "%d tri, vertex colours only" % info["web_triangles"])):
        m = rows[name]
        print("| %s | %.2f (%.2f) | %.4f (%.4f) | %.2f |" % (label, m["psnr_mean"], m["psnr_min"], m["ssim_mean"], m["ssim_min"],
                                                        sizes[name] / 1e6))
    np.save(os.path.join(tmp, "example_full.npy"), shots["full"][1])
    print("renders kept in", tmp)


if __name__ == "__main__":
    main()
