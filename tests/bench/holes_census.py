"""What the holes left in a reconstructed model ARE: a table per component and per reason left open.

  PYTHONPATH=addon /usr/bin/python3 tests/bench/holes_census.py PROJECT.json CACHE_DIR [--json OUT.json]
        [--seams '{"max_area": 2.0}'] [--dump DIR]

The workflow runs up to the merge once (components meshed and filled as the project says, the
model merged; cached in CACHE_DIR/merged.npz, the station views in CACHE_DIR/views.npz), then
the seams step (seams.close_model) with the project's settings (or --seams overriding them) and
prints, per component, the loops left open by reason (opening, seen through, too large, too long,
unsupported, never closed) with their edge counts, and how many loops lie near the scan's
bounding box (half the rim within 5 cm of it): candidates for the scan's outer limit in an open
scene; in a closed room (the chapel) the walls are that box, so this counts wall loops, and the
real openings are the project's (reason "opening").
A loop's component is the one most of its rim vertices came from. --dump writes each open loop's
neighbourhood (faces within 20 cm of its rim, rim faces red) as PLY for tests/bench/render_mesh.py.
"""
import argparse
import json
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "addon"))

from reliquary import native, workflow  # noqa: E402
from reliquary import project as project_io  # noqa: E402
from reliquary.reconstruction import Mesh, find_holes  # noqa: E402
from reliquary.station_views import StationViews  # noqa: E402


def merged_model(project_path, cache):
    """(model Mesh, vertex component labels, component names, views, scan lo, scan hi), cached."""
    path = os.path.join(cache, "merged.npz")
    if os.path.isfile(path):
        z = np.load(path, allow_pickle=False)
        views = StationViews()
        views.positions = z["station_positions"]
        views._points = [[z["station_%d" % s]] for s in range(len(views.positions))]
        views._keep = [1.0] * len(views.positions)
        model = Mesh(z["V"], z["F"], z["offset"], z["C"])
        return model, z["label"], list(z["names"]), views, z["lo"], z["hi"]
    project = project_io.load(project_path)
    project["seams"] = dict(project.get("seams") or {}, enabled=False)
    project["finish"] = dict(project.get("finish") or {}, truth=None, simplify_faces=0, camera=False, web=False)
    run = workflow.Run()
    parts, _, _, interior = workflow.workflow_one(project, run)
    result = workflow.reconstruct_model(project, parts, run, interior=interior)
    model = result.model
    names = [c.name for c in result.components]
    pv = np.concatenate([c.mesh.vertices for c in result.components])
    pl = np.concatenate([np.full(len(c.mesh.vertices), i, np.int32) for i, c in enumerate(result.components)])
    ins = [(i, m) for i, c in enumerate(result.components) for _, _, m in c.holes.inserts if len(m.faces)]
    if ins:
        pv = np.concatenate([pv] + [m.vertices for _, m in ins])
        pl = np.concatenate([pl] + [np.full(len(m.vertices), i, np.int32) for i, m in ins])
    idx = np.asarray(native.load().PointIndex(np.ascontiguousarray(pv, np.float32)).nearest(model.vertices)[0])
    label = pl[idx]
    views = workflow_views(parts)
    allp = np.concatenate([p.positions for p in parts.values() if len(p)])
    lo, hi = allp.min(axis=0), allp.max(axis=0)
    os.makedirs(cache, exist_ok=True)
    extra = {"station_%d" % s: views.points(s) for s in range(len(views.positions))}
    np.savez(path, V=model.vertices, F=model.faces, offset=model.offset, C=model.colors, label=label,
             names=np.array(names), station_positions=views.positions, lo=lo, hi=hi, **extra)
    return model, label, names, views, lo, hi


def workflow_views(parts):
    from reliquary.cloud import station_arrays

    views = StationViews()
    for p in parts.values():
        if len(p):
            st = station_arrays(p)
            views.add(p.positions, st[0], st[1])
    return views


def reason_of(entry):
    r = entry["reason"]
    return "opening" if r.startswith("opening") else "seen through" if r.startswith("seen") else r


def census(model, label, names, views, lo, hi, project, seams_override=None, dump=None):
    from reliquary.seams import close_model

    settings = dict(project.get("seams") or {})
    settings.update(seams_override or {})
    t0 = time.perf_counter()
    out, inserts, report = close_model(model, settings, openings=project.get("openings"), views=views)
    seconds = time.perf_counter() - t0
    # The loops of the result, each with its component and (through its rim) the reason recorded.
    loops = find_holes(out)
    nat = native.load()
    src = nat.PointIndex(np.ascontiguousarray(model.vertices, np.float32))
    vlabel = label[np.asarray(src.nearest(out.vertices)[0])]
    open_entries = report["open"]
    cent = np.array([e["centroid"] for e in open_entries]) if open_entries else np.zeros((0, 3))
    rows = []
    for h in loops:
        rim = out.vertices[h["loop"]].astype(np.float64)
        comp = names[int(np.bincount(vlabel[h["loop"]]).argmax())]
        outer = float(np.mean(np.any((rim < lo + 0.05) | (rim > hi - 0.05), axis=1)))
        reason = "never closed"
        if len(cent):
            d = np.linalg.norm(cent - h["centroid"], axis=1)
            k = int(np.argmin(d))
            if d[k] < 0.02 + 0.1 * h["perimeter"]:
                reason = reason_of(open_entries[k])
        rows.append(dict(component=comp, reason=reason, edges=h["edges"], perimeter=round(h["perimeter"], 3),
                         outer=round(outer, 2), centroid=[round(float(x), 3) for x in h["centroid"]],
                         area=round(h["area"], 4)))
    if dump:
        os.makedirs(dump, exist_ok=True)
        for i, (h, row) in enumerate(zip(loops, rows)):
            if i >= 12:
                break
            print("loop_%02d" % i, row)
            write_neighbourhood(out, h, os.path.join(dump, "loop_%02d.ply" % i))
    return out, inserts, report, rows, seconds


def write_neighbourhood(mesh, hole, path, radius=0.2):
    from reliquary import cloud as cloud_io

    rim = mesh.vertices[hole["loop"]]
    idx = native.load().PointIndex(np.ascontiguousarray(rim, np.float32))
    centres = mesh.vertices[mesh.faces].mean(axis=1)
    near = np.asarray(idx.nearest(np.ascontiguousarray(centres, np.float32))[1]) < radius
    f = mesh.faces[near]
    rimset = np.zeros(len(mesh.vertices), bool)
    rimset[hole["loop"]] = True
    colors = np.full((3 * len(f), 3), 190, np.uint8) if mesh.colors is None else mesh.colors[f.ravel()].copy()
    on = rimset[f].sum(axis=1) >= 2
    colors.reshape(-1, 3, 3)[on] = (230, 30, 30)
    v = mesh.vertices[f.ravel()]
    piece = Mesh(v, np.arange(len(v), dtype=np.int32).reshape(-1, 3), mesh.offset, colors)
    cloud_io.write(path, piece.to_cloud())


def table(rows):
    comps = sorted({r["component"] for r in rows})
    reasons = sorted({r["reason"] for r in rows})
    lines = ["%-14s %s" % ("component", "  ".join("%-22s" % r for r in reasons)) + "  total"]
    for c in comps + ["ALL"]:
        cells = []
        for r in reasons:
            sel = [x for x in rows if (c == "ALL" or x["component"] == c) and x["reason"] == r]
            cells.append("%-22s" % ("%d loops %d edges" % (len(sel), sum(x["edges"] for x in sel)) if sel else "-"))
        sel = [x for x in rows if c == "ALL" or x["component"] == c]
        lines.append("%-14s %s  %d/%d" % (c, "  ".join(cells), len(sel), sum(x["edges"] for x in sel)))
    return "\n".join(lines)


def parser(doc):
    """The command line every census-based script starts from: PROJECT.json CACHE_DIR."""
    ap = argparse.ArgumentParser(description=doc.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("project", help="the project file")
    ap.add_argument("cache", help="folder of the cached merged model (made on the first run)")
    return ap


def main():
    ap = parser(__doc__)
    ap.add_argument("--json")
    ap.add_argument("--seams", default="{}")
    ap.add_argument("--dump")
    ap.add_argument("--truth", help="also score the closed model against this truth mesh (F at finish.tau)")
    a = ap.parse_args()
    project = project_io.load(a.project)
    model, label, names, views, lo, hi = merged_model(a.project, a.cache)
    out, inserts, report, rows, seconds = census(model, label, names, views, lo, hi, project,
                                                 json.loads(a.seams), a.dump)
    print("close_model %.2f s: before %s, after %s" % (seconds, report["before"], report["after"]))
    print(table(rows))
    outer = [r for r in rows if r["outer"] >= 0.5]
    print("near the scan's bounding box (>= half the rim within 5 cm; in a closed room: the walls): %d loops %d edges"
          % (len(outer), sum(r["edges"] for r in outer)))
    sizes = np.array([r["edges"] for r in rows])
    if len(sizes):
        for lo_, hi_ in ((0, 10), (10, 30), (30, 100), (100, 1000), (1000, 10 ** 9)):
            sel = (sizes >= lo_) & (sizes < hi_)
            print("loops of %d..%d edges: %d (%d edges)" % (lo_, hi_, sel.sum(), sizes[sel].sum()))
    if a.truth:
        from reliquary.workflow import evaluate, read_patch

        scan = np.concatenate([views.points(s) for s in range(len(views.positions))])  # every return kept
        tau = project.get("finish", {}).get("tau", 0.01)
        fig = evaluate(out, read_patch(a.truth, out.offset), tau, scan=scan, samples=300000)
        print("model at tau %.3f: precision %.3f recall %.3f F %.3f" % (tau, fig["precision"], fig["recall"], fig["fscore"]))
        for k, key, m in inserts:
            f = evaluate(m, read_patch(a.truth, out.offset), tau, samples=50000)
            print("  insert %s %s: %d faces, precision %.3f" % (k, key, len(m.faces), f["precision"]))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(dict(rows=rows, report={k: v for k, v in report.items() if k != "closings"},
                           inserts=[(k, key, len(m.faces)) for k, key, m in inserts], seconds=seconds), f, indent=1)


if __name__ == "__main__":
    main()
