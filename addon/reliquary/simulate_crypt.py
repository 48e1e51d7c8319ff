"""`simulate --crypt BAYS`: a TLS simulation of a long crypt of vaulted bays (bpy-free).

The crypt (native generate_crypt, docs/simulator.md): BAYS barrel-vaulted bays in a row with
transverse arches on piers, shelves of crania in the niches between the piers along both long
walls, a stack of bones in every other bay, 8 stations per bay. The scan streams to OUT/scan.ply
station by station (the whole scan is never in memory: 300 M points need about one station's
grid), beside OUT/truth.ply and OUT/scene.json.
"""
import os

from . import native, safe_write

SCENE_FORMAT = "reliquary-crypt-1"


def station_entries(stations):
    """scene.json's "stations": the simulator's station dicts as JSON-ready entries."""
    return [{"index": i, "position": s["position"], "yaw": s["yaw"], "pose": s["pose"].tolist(),
             "columns": s["columns"], "rows": s["rows"], "points": s["points"]} for i, s in enumerate(stations)]


def scene_document(summary, part_names, stations, scanner, **head):
    """scene.json of a simulation (the chapel's or the crypt's) from the native summary: `head`
    first (format, seed, ...), then points, parts, stations, scanner, parameters, sizes, timings."""
    m = native.load()
    doc = dict(head)
    doc.update({
        "points": summary["points"],
        "angular_step_deg": summary["angular_step_deg"],
        "parts": [{"id": i, "name": name, "points": summary["points_per_part"][i],
                   "triangles": summary["triangles_per_part"][i], "area": summary["area_per_part"][i]}
                  for i, name in enumerate(part_names)],
        "materials": list(m.chapel_material_names()),
        "stations": stations,
        "scanner": scanner,
        "parameters": summary["parameters"],
        "triangles": summary["triangles"],
        "vertices": summary["vertices"],
        "seconds": {"generate": summary["generate_seconds"], "scan": summary["scan_seconds"],
                    "write": summary["write_seconds"]},
    })
    return doc


def simulate_crypt(out_dir, bays, points, seed=1, parameters=None, scanner=None, stations=None,
                   angular_step_deg=0.0, progress=None):
    """Writes OUT/scan.ply, truth.ply and scene.json; returns the scene.json document."""
    m = native.load()
    params = dict(parameters or {})
    params["bays"] = int(bays)
    scanner_used = dict(min_range=0.4, max_range=120.0, range_noise=0.002, range_noise_per_m=0.0004,
                        elevation_min_deg=-45.0, elevation_max_deg=90.0)
    scanner_used.update(scanner or {})
    os.makedirs(out_dir, exist_ok=True)
    summary = m.simulate_crypt(out_dir, parameters=params, points=points, stations=stations, seed=seed,
                               angular_step_deg=angular_step_deg, scanner=scanner_used, progress=progress)
    names = m.crypt_part_names(summary["parameters"])
    doc = scene_document(summary, names, stations=station_entries(summary["stations"]), scanner=scanner_used,
                         format=SCENE_FORMAT, seed=seed, requested_points=points,
                         units="metres; x along the crypt from its west end wall, y south to north, z up, floor at z = 0")
    doc["files"] = {"scan_ply": "scan.ply", "truth_ply": "truth.ply"}
    safe_write.write_json(os.path.join(out_dir, "scene.json"), doc, indent=1)
    return doc
