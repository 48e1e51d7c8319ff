"""The project file (bpy-free): a versioned JSON export of a Workflow I scene.

The scene is the source of truth; this file is its export, and what a background run
(`scripts/reconstruct.py`) rebuilds the scene from. Coordinates are the scene's world frame:
survey coordinates minus the project ``offset`` (float64), in metres. Relative paths are relative
to the project file's folder.

    {
      "version": 2,                        # version 1 files are migrated on load (migrate_v1)
      "name": "chapel",
      "offset": [x, y, z],                 # scene offset (survey coordinates of world origin)
      "preview_points": 2000000,           # total preview cap
      "pose": "none" | "pca" | "upright",  # how the scans were aligned (matrices below win)
      "scans": [{"name": "scan", "path": "scan.ply", "preview_points": 2000000,
                 "matrix": [[4 x 4]]}],    # object matrix (optional, default identity / pose)
      "landmarks": {"wall-1": [[x, y, z], ...]},          # per plane, world coordinates
      "planes": [{"name": "wall-1", "landmarks": "wall-1", "method": "orthogonal" | "z",   # or a
                                                   # PLANES.json path: its planes and components
                  "flip": false, "matrix": [[4 x 4]]},      # matrix optional: the fit if absent
                 {"name": "wall-1-in", "offset_of": "wall-1", "distance": 0.2}],
      "components": [{"name": "wall-shelf-1",
                      "planes": [{"plane": "wall-1", "keep": "positive", "offset": 0.0}],
                      "manual": {"mode": "add" | "subtract",
                                 "selection": {"scan": [preview vertex indices]}},
                      "mesh": {"sampling": "poisson", "by": "radius", "size": 0.01, "radii": [2, 4], ...},
                      "holes": {"close_max_edges": 60, "fill": [{"face": "auto", "mode": "holes"}],
                                "patches": [{"path": "patch.ply", "support": 0.1}]}}],
      "remainder": "remainder",
      "remainder_mesh": {mesh settings},   # optional (default: meshed with the defaults); false: not
                                           # meshed, and the run warns how many points are left out
      "remainder_holes": {holes settings}, # optional: and close / fill its holes
      "finish": {"weld": 0.0, "simplify_faces": 0, "camera": true, "web": true, "truth": "truth.ply", "tau": 0.01},
      "annotations": [{"label": "Shelf", "text": "...", "position": [x, y, z]}],  # hotspots of the site
      "settings": {"pick_tolerance": 0.01}
    }

"mesh", "holes", "remainder_mesh", "remainder_holes" and "finish" are optional (Workflow II); their keys and
defaults are those of settings.MeshSettings, HolesSettings and FinishSettings. A component without "mesh" is meshed with the defaults.

A fitted plane's normal points towards the centre of the scans unless "flip" is true; its
positive side is the side the normal points to.
"""
import json
import os

import numpy as np

from . import safe_write
from .settings import FinishSettings, HolesSettings, MeshSettings

VERSION = 2
POSES = ("none", "pca", "upright")
METHODS = ("orthogonal", "z")
KEEPS = ("positive", "negative")
MANUAL_MODES = ("add", "subtract")
DEFAULT_PREVIEW_POINTS = 2_000_000


class ProjectError(ValueError):
    """A project file that does not follow the schema; the message names the key path."""


def _fail(where, message):
    raise ProjectError("%s: %s" % (where, message))


def _type_name(v):
    return {dict: "an object", list: "a list", str: "a string", bool: "a boolean",
            type(None): "null"}.get(type(v), type(v).__name__)


def _get(obj, key, where, kind, required=True, default=None):
    if key not in obj:
        if required:
            _fail(where, "missing key %r" % key)
        return default
    v = obj[key]
    ok = {
        "str": isinstance(v, str) and v != "",
        "int": isinstance(v, int) and not isinstance(v, bool),
        "num": isinstance(v, (int, float)) and not isinstance(v, bool) and np.isfinite(v),
        "bool": isinstance(v, bool),
        "list": isinstance(v, list),
        "dict": isinstance(v, dict),
    }[kind]
    if not ok:
        _fail("%s.%s" % (where, key), "expected %s, got %s" % (
            {"str": "a non-empty string", "int": "an integer", "num": "a finite number",
             "bool": "true or false", "list": "a list", "dict": "an object"}[kind],
            json.dumps(v) if not isinstance(v, (dict, list)) else _type_name(v)))
    return v


def _vec3(v, where):
    if (not isinstance(v, list) or len(v) != 3
            or not all(isinstance(x, (int, float)) and not isinstance(x, bool) and np.isfinite(x) for x in v)):
        _fail(where, "expected 3 finite numbers [x, y, z], got %s" % json.dumps(v)[:80])
    return [float(x) for x in v]


def _matrix(v, where):
    if (not isinstance(v, list) or len(v) != 4
            or not all(isinstance(r, list) and len(r) == 4 for r in v)
            or not all(isinstance(x, (int, float)) and not isinstance(x, bool) and np.isfinite(x)
                       for r in v for x in r)):
        _fail(where, "expected a 4x4 matrix (4 rows of 4 finite numbers)")
    m = np.asarray(v, dtype=np.float64)
    if abs(np.linalg.det(m[:3, :3])) < 1e-12:
        _fail(where, "matrix is singular")
    return [[float(x) for x in r] for r in v]


def _choice(obj, key, where, choices, default):
    v = obj.get(key, default)
    if v not in choices:
        _fail("%s.%s" % (where, key), "expected one of %s, got %s" % (", ".join(map(repr, choices)), json.dumps(v)))
    return v


def validate(data, source="project"):
    """Checks `data` against the schema; returns a normalised copy (defaults filled in)."""
    if not isinstance(data, dict):
        _fail(source, "expected a JSON object at the top level, got %s" % _type_name(data))
    version = data.get("version")
    if version not in (1, VERSION) or isinstance(version, bool):
        _fail(source + ".version", "expected 1 or %d, got %s (this Reliquary reads version 1 and %d project files)"
              % (VERSION, json.dumps(version), VERSION))
    if version == 1:
        data = migrate_v1(data)
    if isinstance(data.get("planes"), str):
        data = dict(data, **planes_json_section(data["planes"], source))
    out = {"version": VERSION}
    out["name"] = _get(data, "name", source, "str", required=False, default="reliquary")
    out["offset"] = _vec3(data.get("offset", [0.0, 0.0, 0.0]), source + ".offset")
    out["preview_points"] = _get(data, "preview_points", source, "int", required=False,
                                 default=DEFAULT_PREVIEW_POINTS)
    if out["preview_points"] < 1:
        _fail(source + ".preview_points", "must be positive")
    out["pose"] = _choice(data, "pose", source, POSES, "none")

    scans, scan_names = [], set()
    for i, s in enumerate(_get(data, "scans", source, "list")):
        where = "%s.scans[%d]" % (source, i)
        if not isinstance(s, dict):
            _fail(where, "expected an object, got %s" % _type_name(s))
        scan = {"name": _get(s, "name", where, "str"), "path": _get(s, "path", where, "str")}
        if scan["name"] in scan_names:
            _fail(where + ".name", "scan name %r is used twice" % scan["name"])
        scan_names.add(scan["name"])
        scan["preview_points"] = _get(s, "preview_points", where, "int", required=False,
                                      default=out["preview_points"])
        if "matrix" in s:
            scan["matrix"] = _matrix(s["matrix"], where + ".matrix")
        scans.append(scan)
    if not scans:
        _fail(source + ".scans", "a project needs at least one scan")
    out["scans"] = scans

    landmarks = {}
    for group, pts in _get(data, "landmarks", source, "dict", required=False, default={}).items():
        where = "%s.landmarks.%s" % (source, group)
        if not isinstance(pts, list):
            _fail(where, "expected a list of [x, y, z], got %s" % _type_name(pts))
        landmarks[group] = [_vec3(p, "%s[%d]" % (where, j)) for j, p in enumerate(pts)]
    out["landmarks"] = landmarks

    planes, plane_names = [], set()
    for i, p in enumerate(_get(data, "planes", source, "list", required=False, default=[])):
        where = "%s.planes[%d]" % (source, i)
        if not isinstance(p, dict):
            _fail(where, "expected an object, got %s" % _type_name(p))
        plane = {"name": _get(p, "name", where, "str")}
        if plane["name"] in plane_names:
            _fail(where + ".name", "plane name %r is used twice" % plane["name"])
        if "offset_of" in p:
            plane["offset_of"] = _get(p, "offset_of", where, "str")
            if plane["offset_of"] not in plane_names:
                _fail(where + ".offset_of", "unknown plane %r (an offset copy must follow its plane)"
                      % plane["offset_of"])
            plane["distance"] = float(_get(p, "distance", where, "num"))
        else:
            plane["landmarks"] = _get(p, "landmarks", where, "str", required=False, default=plane["name"])
            if plane["landmarks"] not in landmarks:
                _fail(where + ".landmarks", "no landmarks named %r" % plane["landmarks"])
            if len(landmarks[plane["landmarks"]]) < 3:
                _fail(where + ".landmarks", "plane %r needs at least 3 landmarks, %r has %d"
                      % (plane["name"], plane["landmarks"], len(landmarks[plane["landmarks"]])))
            plane["method"] = _choice(p, "method", where, METHODS, "orthogonal")
            plane["flip"] = _get(p, "flip", where, "bool", required=False, default=False)
        if "matrix" in p:
            plane["matrix"] = _matrix(p["matrix"], where + ".matrix")
        plane_names.add(plane["name"])
        planes.append(plane)
    out["planes"] = planes

    components, comp_names = [], set()
    for i, c in enumerate(_get(data, "components", source, "list", required=False, default=[])):
        where = "%s.components[%d]" % (source, i)
        if not isinstance(c, dict):
            _fail(where, "expected an object, got %s" % _type_name(c))
        comp = {"name": _get(c, "name", where, "str"), "planes": []}
        if comp["name"] in comp_names:
            _fail(where + ".name", "component name %r is used twice" % comp["name"])
        comp_names.add(comp["name"])
        for j, use in enumerate(_get(c, "planes", where, "list", required=False, default=[])):
            w = "%s.planes[%d]" % (where, j)
            if not isinstance(use, dict):
                _fail(w, "expected an object, got %s" % _type_name(use))
            name = _get(use, "plane", w, "str")
            if name not in plane_names:
                _fail(w + ".plane", "unknown plane %r" % name)
            comp["planes"].append({"plane": name, "keep": _choice(use, "keep", w, KEEPS, "positive"),
                                   "offset": float(_get(use, "offset", w, "num", required=False, default=0.0))})
        manual = c.get("manual")
        if manual is not None:
            w = where + ".manual"
            if not isinstance(manual, dict):
                _fail(w, "expected an object, got %s" % _type_name(manual))
            sel = {}
            for scan_name, idx in _get(manual, "selection", w, "dict").items():
                if scan_name not in scan_names:
                    _fail("%s.selection.%s" % (w, scan_name), "unknown scan %r" % scan_name)
                if not isinstance(idx, list) or not all(isinstance(x, int) and not isinstance(x, bool)
                                                        and x >= 0 for x in idx):
                    _fail("%s.selection.%s" % (w, scan_name), "expected a list of preview vertex indices")
                sel[scan_name] = idx
            comp["manual"] = {"mode": _choice(manual, "mode", w, MANUAL_MODES, "add"), "selection": sel}
        for key, check in (("mesh", _mesh_settings), ("holes", _holes_settings)):
            if key in c:
                comp[key] = check(c[key], where + "." + key)
        if not comp["planes"] and not (comp.get("manual") and comp["manual"]["mode"] == "add"):
            _fail(where, "component %r has no cutting plane and no manual selection to add" % comp["name"])
        components.append(comp)
    out["components"] = components
    out["remainder"] = _get(data, "remainder", source, "str", required=False, default="remainder")
    if out["remainder"] in comp_names:
        _fail(source + ".remainder", "%r is also a component name" % out["remainder"])
    if data.get("remainder_mesh") is False:  # not meshed: the run warns how many points are left out
        out["remainder_mesh"] = False
    elif "remainder_mesh" in data:
        out["remainder_mesh"] = _mesh_settings(data["remainder_mesh"], source + ".remainder_mesh")
    if "remainder_holes" in data:
        out["remainder_holes"] = _holes_settings(data["remainder_holes"], source + ".remainder_holes")
    if "finish" in data:
        out["finish"] = _finish_settings(data["finish"], source + ".finish")
    annotations = _get(data, "annotations", source, "list", required=False, default=[])
    if annotations:
        from .website import check_annotations

        try:
            out["annotations"] = check_annotations(annotations, where=source + ".annotations")
        except ValueError as exc:
            raise ProjectError(str(exc)) from None
    settings = _get(data, "settings", source, "dict", required=False, default={})
    out["settings"] = dict(settings)
    return out


def migrate_v1(data):
    """A version 1 project as version 2. Version 1 used a component's holes.close_max_edges also as
    the size below which a hole counts as 'small'; version 2 has small_max_edges for that."""
    data = json.loads(json.dumps(data))
    holes = [c.get("holes") for c in data.get("components", []) if isinstance(c, dict)] + [data.get("remainder_holes")]
    for h in holes:
        if isinstance(h, dict) and "small_max_edges" not in h and isinstance(h.get("close_max_edges"), int) \
                and h["close_max_edges"] > 0:
            h["small_max_edges"] = h["close_max_edges"]
    data["version"] = VERSION
    return data


def planes_json_section(path, source="project"):
    """A PLANES.json file (docs/planes-json.md) as the landmarks, planes and components of a project.

    Given planes (point + normal) keep their orientation (a "matrix"); landmark planes become a
    landmark group and a fitted plane, with the project's normal convention."""
    from . import planes as planes_io
    from .pipeline import plane_matrix

    try:
        data = planes_io.load(path)
    except (OSError, ValueError) as exc:
        raise ProjectError("%s.planes: %s" % (source, exc)) from None
    landmarks, planes = {}, []
    for name, p in data["planes"].items():
        if "landmarks" in p:
            landmarks[name] = p["landmarks"]
            planes.append({"name": name, "landmarks": name, "method": p.get("method", "orthogonal"),
                           "flip": p.get("flip", False)})
        else:
            m = plane_matrix(p["point"], p["normal"])
            planes.append({"name": name, "matrix": m.tolist(), "landmarks": name})
            # three points on the plane, so it can be refitted; its matrix keeps the given normal
            landmarks[name] = [(m[:3, 3] + a * m[:3, 0] + b * m[:3, 1]).tolist() for a, b in ((0, 0), (1, 0), (0, 1))]
    components = [{"name": name, "planes": [{"plane": u["plane"], "keep": u.get("keep", "positive"),
                                             "offset": float(u.get("offset", 0.0))} for u in uses]}
                  for name, uses in data["components"].items()]
    return {"landmarks": landmarks, "planes": planes, "components": components}


def _checked(cls):
    """A settings class's parse as a project check: the dict form, errors as ProjectError."""
    def check(value, where):
        try:
            return cls.parse(value, where).to_dict()
        except ValueError as exc:
            raise ProjectError(str(exc)) from None
    return check


_mesh_settings = _checked(MeshSettings)
_holes_settings = _checked(HolesSettings)
_finish_settings = _checked(FinishSettings)


def _project_paths(project, fix):
    """Applies fix(path) to every file path of the project besides the scans (patches, truth)."""
    for holes in [c.get("holes") for c in project.get("components", [])] + [project.get("remainder_holes")]:
        for patch in (holes or {}).get("patches", []):
            patch["path"] = fix(patch["path"])
    finish = project.get("finish")
    if finish and finish.get("truth"):
        finish["truth"] = fix(finish["truth"])


def load(path):
    """Reads and validates a project file; relative scan paths become absolute."""
    path = os.path.abspath(str(path))
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except json.JSONDecodeError as exc:
        raise ProjectError("%s: not valid JSON: line %d column %d: %s" % (path, exc.lineno, exc.colno, exc.msg)) from None
    except UnicodeDecodeError as exc:
        raise ProjectError("%s: not UTF-8 text (byte %d)" % (path, exc.start)) from None
    except ValueError as exc:  # e.g. a number too long to convert
        raise ProjectError("%s: %s" % (path, str(exc).splitlines()[0])) from None
    except OSError as exc:
        raise ProjectError("%s: %s" % (path, exc.strerror or exc)) from None
    base = os.path.dirname(path)
    if isinstance(data, dict) and isinstance(data.get("planes"), str):  # a PLANES.json beside the project
        data["planes"] = os.path.normpath(os.path.join(base, os.path.expanduser(data["planes"])))
    project = validate(data, source=os.path.basename(path))
    for scan in project["scans"]:
        scan["path"] = os.path.normpath(os.path.join(base, os.path.expanduser(scan["path"])))
    _project_paths(project, lambda p: os.path.normpath(os.path.join(base, os.path.expanduser(p))))
    project["path"] = path
    return project


def save(path, project):
    """Validates and writes a project; scan paths inside the project's folder are made relative."""
    path = os.path.abspath(str(path))
    data = {k: v for k, v in project.items() if k != "path"}
    base = os.path.dirname(path)
    scans = []
    for s in data.get("scans", []):
        s = dict(s)
        p = os.path.abspath(s["path"])
        rel = os.path.relpath(p, base)
        s["path"] = rel if not rel.startswith("..") else p
        scans.append(s)
    data["scans"] = scans

    def relative(p):  # a relative path is already relative to the project's folder
        if not os.path.isabs(p):
            return p
        rel = os.path.relpath(p, base)
        return rel if not rel.startswith("..") else p
    data = safe_write.finite_json(data)
    _project_paths(data, relative)
    safe_write.write_json(path, validate(safe_write.finite_json(data), source=os.path.basename(path)), indent=1)
    return path


def plane_matrices(project, scan_centre=None):
    """name -> 4x4 world matrix for every plane of a validated project, plus fit results.

    Landmark planes are fitted (native) and oriented towards `scan_centre`; a stored "matrix"
    wins over the fit (the user moved the plane object). Returns (matrices, fits) where fits maps
    a landmark plane's name to its fit dict.
    """
    from .pipeline import fit_landmark_plane, offset_matrix

    matrices, fits = {}, {}
    for p in project["planes"]:
        if "offset_of" in p:
            m = np.asarray(p["matrix"]) if "matrix" in p else offset_matrix(matrices[p["offset_of"]], p["distance"])
        else:
            try:
                fit = fit_landmark_plane(project["landmarks"][p["landmarks"]], p["method"],
                                         towards=scan_centre, flip=p["flip"])
            except ValueError as exc:
                raise ProjectError("plane %r: %s" % (p["name"], exc)) from None
            fits[p["name"]] = fit
            m = np.asarray(p["matrix"]) if "matrix" in p else fit["matrix"]
        matrices[p["name"]] = np.asarray(m, dtype=np.float64)
    return matrices, fits


def scans_centre(clouds, matrices):
    """Centre of the scans' world bounding box: fitted normals point towards it."""
    lo, hi = [], []
    unit = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], dtype=np.float64)
    for c, m in zip(clouds, matrices):
        if len(c) == 0:
            continue
        m = np.asarray(m, dtype=np.float64)
        pmin = c.positions.min(axis=0).astype(np.float64)
        pmax = c.positions.max(axis=0).astype(np.float64)
        corners = (pmin + unit * (pmax - pmin)) @ m[:3, :3].T + m[:3, 3]
        lo.append(corners.min(axis=0))
        hi.append(corners.max(axis=0))
    if not lo:
        return None
    return (np.min(lo, axis=0) + np.max(hi, axis=0)) / 2


def segment_project(project, clouds, progress=None):
    """Runs a validated project's segmentation on its scans without Blender.

    clouds: the project's scans read with its offset (in order). Returns (labels per scan,
    names: index 0 the remainder, then the components). Manual selections are applied through
    the seeded preview subsample (the same preview the scene shows).
    """
    from .pipeline import segment_cloud, sub_progress
    from .preview import preview_indices

    matrices = [np.asarray(s.get("matrix", np.eye(4)), dtype=np.float64) for s in project["scans"]]
    planes, _ = plane_matrices(project, scan_centre=scans_centre(clouds, matrices))
    specs = [dict(c) for c in project["components"]]
    labels = []
    for i, (scan, c, m) in enumerate(zip(project["scans"], clouds, matrices)):
        manual = {}
        for comp in specs:
            sel = comp.get("manual", {}).get("selection", {}).get(scan["name"])
            if sel is not None:
                index = preview_indices(len(c), scan["preview_points"])
                mask = np.zeros(len(index), dtype=bool)
                mask[np.asarray(sel, dtype=np.int64)] = True
                manual[comp["name"]] = (c.positions[index], mask)
        labels.append(segment_cloud(c, m, specs, planes, manual=manual,
                                    progress=sub_progress(progress, i / len(clouds), (i + 1) / len(clouds))))
    return labels, [project["remainder"]] + [c["name"] for c in specs]
