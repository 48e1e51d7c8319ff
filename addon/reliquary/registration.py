"""Target-less multi-station registration (bpy-free): scans in, poses and one merged cloud out.

The work is native (``_native.register_scans``: FPFH, global match by consistency cliques,
trimmed point-to-plane ICP, a pose graph with a line process); this module splits files into
scans, chooses float32-safe local frames, composes the matrices, and writes POSES.json and the
merged cloud. The CLI (commands/register.py) and the Blender operator (blender/registration.py)
both call it.

Frames. A scan's *scan coordinates* are the coordinates its points have in its file before any
pose the file gives: the scanner frame for a .ptx block (its header pose undone), the file's
coordinates otherwise. The *reference frame* is the frame the reference scan's points are in as
read (for a .ptx: its header pose applied; otherwise its file coordinates). Each scan's
``matrix`` maps its scan coordinates into the reference frame (row-major 4x4 in POSES.json).
"""
import json
import os

import numpy as np

from . import cloud as cloud_io
from . import native
from .cloud import PointCloud

POSES_FORMAT = "reliquary-poses-1"

# RegistrationOptions defaults live in C++ (registration.h); these are the names the Python
# layer passes through (a dict of any of them).
OPTION_NAMES = ("fine_voxel", "feature_voxel", "normal_radius", "feature_radius", "keypoint_voxel",
                "max_keypoints", "match_tolerance", "hypotheses", "fine_hypotheses", "fine_points",
                "early_fine_points", "early_coarse_points", "hopeless_overlap", "fine_ratio",
                "overlap_distance", "plane_distance", "max_free_space", "free_space_cell_deg",
                "free_space_weight",
                "check_points",
                "min_overlap", "ambiguity_ratio", "min_constraint", "line_process_distance",
                "switch_off_weight", "reference", "seed")


class Scan:
    """One scanner station: points in a float32-safe local frame and how that frame relates.

    local = scan_coordinates - origin;  file frame = file_pose @ scan coordinates.
    """

    def __init__(self, file, scan, name, cloud, local, origin, file_pose, viewpoint):
        self.file = file            # path it came from
        self.scan = scan            # index of the scan within the file
        self.name = name
        self.cloud = cloud          # the station's points as read (PointCloud, file frame)
        self.local = local          # (N, 3) float32 scan coordinates minus origin
        self.origin = origin        # (3,) float64
        self.file_pose = file_pose  # (4, 4) scan coordinates -> file frame
        self.viewpoint = viewpoint  # (3,) scanner position in local coordinates, or None

    def __len__(self):
        return int(self.local.shape[0])


def _translation(v):
    M = np.eye(4)
    M[:3, 3] = v
    return M


def split_scans(path, c):
    """The scans of one read cloud: one per station id (a single scan when it has none)."""
    base = os.path.basename(str(path))
    if c.station is None or len(c.stations) <= 1:
        groups = [(0, None)]
    else:
        groups = [(s, np.flatnonzero(c.station == s)) for s in range(len(c.stations))]
        groups = [(s, idx) for s, idx in groups if len(idx)] or [(0, None)]
    multi = len(groups) > 1
    scans = []
    for s, idx in groups:
        part = c if idx is None or len(idx) == len(c) else c.subset(idx)  # one station: no copy
        st = c.stations[s] if s < len(c.stations) else {}
        pose = np.asarray(st.get("transform", np.eye(4)), dtype=np.float64) if st else np.eye(4)
        world = part.world_positions()
        position = st.get("position") if st else None
        if not np.allclose(pose, np.eye(4)):
            inv = np.linalg.inv(pose)
            coords = world @ inv[:3, :3].T + inv[:3, 3]
            view = None if position is None else inv[:3, :3] @ np.asarray(position, float) + inv[:3, 3]
        else:
            coords = world
            view = None if position is None else np.asarray(position, dtype=np.float64)
        origin = np.round(coords.mean(axis=0), 1) if len(coords) else np.zeros(3)
        local = (coords - origin).astype(np.float32)
        name = base if not multi else "%s#%d" % (base, s)
        scans.append(Scan(str(path), int(s), name, part, local, origin, pose,
                          None if view is None else view - origin))
    return scans


def load_scans(paths, progress=None):
    """Reads every file and splits it into scans (in input order)."""
    scans = []
    for path in paths:
        c = cloud_io.read(path, progress=progress)
        if len(c) == 0:
            raise ValueError("%s: the scan is empty (no points)" % path)
        scans.extend(split_scans(path, c))
    return scans


def read_poses(path):
    """POSES.json -> (reference, list of scan dicts with a (4, 4) 'matrix')."""
    with open(path) as f:
        try:
            doc = json.load(f)
        except json.JSONDecodeError as exc:
            raise ValueError("%s: not valid JSON (line %d: %s)" % (path, exc.lineno, exc.msg))
    if not isinstance(doc, dict) or not isinstance(doc.get("scans"), list):
        raise ValueError("%s: expected {'reference': K, 'scans': [...]} (a POSES.json)" % path)
    out = []
    for i, s in enumerate(doc["scans"]):
        M = np.asarray(s.get("matrix") if isinstance(s, dict) else None, dtype=np.float64)
        if M.shape != (4, 4) or not np.all(np.isfinite(M)):
            raise ValueError("%s: scans[%d].matrix: expected a 4x4 matrix of numbers" % (path, i))
        out.append(dict(s, matrix=M))
    return doc.get("reference", 0), out


def register(scans, reference=0, use_poses=False, initial_poses=None, options=None, progress=None):
    """Registers `scans` (from load_scans). Returns a dict:

    ``scans``: per scan {file, scan, name, matrix (4, 4), registered, rms, overlap, points};
    ``links``: per tried pair {a, b, rms, overlap, inliers, used, weight, status};
    ``reference``: K. ``initial_poses``: optional list of (4, 4) scan -> common frame (e.g. from a
    POSES.json); with ``use_poses`` and none given, the files' own poses are the start.
    """
    if len(scans) < 2:
        names = ", ".join(s.name for s in scans) or "nothing"
        raise ValueError("registration needs at least 2 scans, got %d (%s)" % (len(scans), names))
    if not 0 <= reference < len(scans):
        raise ValueError("--reference %d: expected a scan index in [0, %d)" % (reference, len(scans)))
    for s in scans:
        if len(s) == 0:
            raise ValueError("%s: scan %d is empty (no points)" % (s.file, s.scan))
    opts = dict(options or {})
    unknown = sorted(set(opts) - set(OPTION_NAMES))
    if unknown:
        raise ValueError("unknown registration option(s): %s" % ", ".join(unknown))
    opts["reference"] = reference
    viewpoints = np.array([s.viewpoint if s.viewpoint is not None else [np.nan] * 3 for s in scans],
                          dtype=np.float32)
    initial = None
    if use_poses or initial_poses is not None:
        starts = initial_poses if initial_poses is not None else [s.file_pose for s in scans]
        if len(starts) != len(scans):
            raise ValueError("expected %d starting poses, got %d" % (len(scans), len(starts)))
        initial = [np.asarray(M, np.float64) @ _translation(s.origin) for M, s in zip(starts, scans)]
    r = native.load().register_scans([s.local for s in scans], viewpoints=viewpoints,
                                     initial=initial, options=opts, progress=progress)
    ref = scans[reference]
    to_ref = ref.file_pose @ _translation(ref.origin)
    out_scans = []
    for s, rs in zip(scans, r["scans"]):
        M = to_ref @ np.asarray(rs["matrix"]) @ _translation(-s.origin)
        out_scans.append({"file": s.file, "scan": s.scan, "name": s.name, "matrix": M,
                          "registered": bool(rs["registered"]), "rms": float(rs["rms"]),
                          "overlap": float(rs["overlap"]), "points": len(s)})
    links = [{k: l[k] for k in ("a", "b", "rms", "overlap", "inliers", "used", "weight", "status")}
             for l in r["links"]]
    return {"reference": reference, "scans": out_scans, "links": links}


def poses_document(result):
    """The POSES.json object (matrices row-major nested lists), in input order."""
    scans = []
    for s in result["scans"]:
        scans.append({"file": s["file"], "scan": s["scan"], "name": s["name"],
                      "matrix": [[float(v) for v in row] for row in np.asarray(s["matrix"])],
                      "registered": s["registered"], "rms": s["rms"], "overlap": s["overlap"]})
    links = [{"a": l["a"], "b": l["b"], "rms": l["rms"], "overlap": l["overlap"],
              "inliers": l["inliers"], "used": l["used"], "status": l["status"]}
             for l in result["links"]]
    return {"format": POSES_FORMAT, "reference": result["reference"], "scans": scans, "links": links}


def write_poses(path, result):
    """Writes POSES.json atomically (temporary file in the same folder, then renamed)."""
    path = str(path)
    tmp = os.path.join(os.path.dirname(os.path.abspath(path)), "." + os.path.basename(path) + ".tmp")
    with open(tmp, "w") as f:
        json.dump(poses_document(result), f, indent=1)
    os.replace(tmp, path)


def merged_cloud(scans, result):
    """The registered scans in the reference frame as one PointCloud: station id per point (the
    scan's index in the input), station positions (the scanner origin of each registered scan
    whose position is known), colours / intensity / labels when every merged scan has them."""
    keep = [i for i, s in enumerate(result["scans"]) if s["registered"]]
    ref = scans[result["reference"]]
    offset = ref.cloud.offset.copy()
    # Filled in place, a million points at a time in float64: no per-scan copies to concatenate
    # (at 60 M points those were 0.8 GB of the peak).
    total = sum(len(scans[i]) for i in keep)
    positions = np.empty((total, 3), np.float32)
    station = np.empty(total, np.int32)
    stations = []
    at = 0
    for i, (sc, rs) in enumerate(zip(scans, result["scans"])):
        M = np.asarray(rs["matrix"]) @ _translation(sc.origin)  # local -> reference frame
        if rs["registered"] and sc.viewpoint is not None:
            stations.append({"position": M[:3, :3] @ sc.viewpoint + M[:3, 3]})
        else:
            stations.append({"position": None})
        if i in keep:
            n = len(sc)
            for s0 in range(0, n, 1 << 20):
                block = sc.local[s0:s0 + (1 << 20)].astype(np.float64) @ M[:3, :3].T
                block += M[:3, 3] - offset
                positions[at + s0:at + s0 + len(block)] = block
            station[at:at + n] = i
            at += n
    clouds = [scans[i].cloud for i in keep]
    def stack(name):
        vals = [getattr(c, name) for c in clouds]
        return None if not vals or any(v is None for v in vals) else np.concatenate(vals)
    label_names = set.intersection(*[set(c.labels) for c in clouds]) if clouds else set()
    labels = {n: np.concatenate([c.labels[n] for c in clouds]) for n in sorted(label_names)}
    return PointCloud(positions=positions, offset=offset, colors=stack("colors"),
                      intensity=stack("intensity"),
                      station=station if keep else None,
                      stations=stations, labels=labels)


def write_merged(path, scans, result, progress=None):
    """Writes the merged cloud (binary PLY, or .pts by extension; the writer is atomic)."""
    c = merged_cloud(scans, result)
    cloud_io.write(path, c, progress=progress)
    return c


def bundle_table(result):
    """A survey-style bundle report: one line per link, then per scan (a list of lines)."""
    names = [s["name"] for s in result["scans"]]
    lines = ["%-28s %9s %8s %8s  %s" % ("link", "rms mm", "overlap", "inliers", "status")]
    for l in result["links"]:
        if l["status"] in ("no match",) and l["inliers"] == 0:
            continue
        pair = "%s - %s" % (names[l["a"]], names[l["b"]])
        lines.append("%-28s %9.2f %7.0f%% %8d  %s" % (pair[:28], 1000 * l["rms"], 100 * l["overlap"],
                                                    l["inliers"], l["status"]))
    lines.append("")
    lines.append("%-28s %9s %8s  %s" % ("scan", "rms mm", "overlap", "status"))
    for i, s in enumerate(result["scans"]):
        status = "reference" if i == result["reference"] else ("registered" if s["registered"] else "NOT REGISTERED")
        lines.append("%-28s %9.2f %7.0f%%  %s" % (s["name"][:28], 1000 * s["rms"], 100 * s["overlap"], status))
    return lines
