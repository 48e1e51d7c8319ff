"""The walkthrough in headless Chromium: writes a site for a synthetic box room with website.write_site
(the web level with its baked texture), then runs walkthrough.mjs (puppeteer-core, software GL) on
it, then opens it from file:// (file_url.mjs) with Chromium's defaults and with
--allow-file-access-from-files. Exit 0 pass, 1 fail, 77 skip (no chromium).

    /usr/bin/python3 tests/web/run_web_test.py [--screenshots DIR] [--keep DIR]
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "addon"))
sys.path.insert(0, HERE)

import numpy as np  # noqa: E402

from reliquary import website  # noqa: E402
from reliquary.reconstruction import Mesh  # noqa: E402
from room import box_room  # noqa: E402

CHROMIUM = os.environ.get("CHROMIUM", "/usr/bin/chromium")


def room_site(out_dir):
    """The site and what the browser should see in it (points in the site's glTF frame)."""
    full = Mesh(*box_room(cells=0.1)[:2], colors=box_room(cells=0.1)[2])
    web = Mesh(*box_room(cells=0.5)[:2], colors=box_room(cells=0.5)[2])
    camera = dict(location=[3.5, 2.0, 1.6], direction=[1.0, 0.0, 0.0], eye_height=1.6)
    annotations = [dict(label="Shelf of crania", text="The east wall (x = 6 m).", position=[6.0, 2.0, 2.0]),
                   dict(label="Doorway", text="Behind the start.", position=[0.0, 2.0, 1.5])]
    from reliquary.texture_bake import site_texture

    web, texture, _ = site_texture(web, full, 512)  # the web level textured, as the site writers make it
    report = website.write_site(out_dir, full, web, camera, annotations, "Box room", texture=texture)
    g = lambda p: [float(x) for x in website.to_gltf(p)]
    checks = dict(
        forward=g([1, 0, 0]), eye_y=1.6,
        wall_limit=[6.0 - 0.25 - 3.5 - 0.1, 6.0 - 0.25 - 3.5 + 0.01],  # capsule radius 0.25 m from the wall
        measure=[g([6.0, 1.0, 1.2]), g([6.0, 3.0, 1.2])], measure_distance=2.0,
        annotations_visible=[True, False], annotation_position=g([6.0, 2.0, 2.0]), annotation_label="Shelf of crania")
    return report, checks


def file_url_checks(node, site):
    """The same site from file:// (no server): Chromium's default refuses the model fetch (origin
    null) and the page says why; with --allow-file-access-from-files it loads both levels; never a
    request off the machine. Returns 0 when both hold, else 1."""
    got = {}
    for name, flags in (("default", []), ("allow_file_access", ["--allow-file-access-from-files"])):
        r = subprocess.run([node, os.path.join(HERE, "file_url.mjs"), site] + flags, capture_output=True, text=True,
                           timeout=180)
        if r.returncode != 0:
            sys.stderr.write(r.stderr)
            return 1
        got[name] = json.loads(r.stdout.strip().splitlines()[-1])
    d, a = got["default"], got["allow_file_access"]
    checks = {
        "file_default_refused_and_explained": not d["ready"] and any("CORS" in e or "fetch" in e for e in d["errors"]),
        "file_with_flag_loads_both_levels": a["ready"] and a["level"] == "full" and not a["errors"],
        "file_no_request_off_the_machine": not d["requests"] and not a["requests"],
    }
    print(json.dumps(dict(file_url=checks, default_errors=d["errors"][:1], flag_first_frame_ms=a["first_frame_ms"])))
    return 0 if all(checks.values()) else 1


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--screenshots", default=None)
    ap.add_argument("--keep", default=None, help="write the site here and keep it")
    args = ap.parse_args(argv)
    if not os.path.exists(CHROMIUM):
        print("SKIP: no chromium at %s (Debian package chromium)" % CHROMIUM)
        return 77
    node = shutil.which("node")
    if node is None:
        print("FAIL: node is missing (scripts/setup.sh installs nodejs)")
        return 1
    tmp = tempfile.mkdtemp(prefix="reliquary-web-")
    try:
        site = args.keep or os.path.join(tmp, "site")
        report, checks = room_site(site)
        cpath = os.path.join(tmp, "checks.json")
        with open(cpath, "w") as f:
            json.dump(checks, f)
        cmd = [node, os.path.join(HERE, "walkthrough.mjs"), site, cpath]
        if args.screenshots:
            os.makedirs(args.screenshots, exist_ok=True)
            cmd += ["--screenshots", os.path.abspath(args.screenshots)]
        t0 = time.monotonic()
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
        sys.stderr.write(r.stderr)
        print(r.stdout.strip())
        print("site %.2f MB, browser run %.1f s" % (report["bytes"] / 1e6, time.monotonic() - t0))
        if r.returncode == 77:
            return 77
        if r.returncode != 0:
            return 1
        return file_url_checks(node, site)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
