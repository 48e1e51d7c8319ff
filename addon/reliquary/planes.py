"""PLANES.json: named cutting planes and the components they cut out (bpy-free).

See docs/planes-json.md. Coordinates in the file are world coordinates; ``build_components``
subtracts the cloud's offset in float64 and returns what ``_native.segment`` takes.
"""
import json
import math
import re

import numpy as np


NAME = re.compile(r"^[A-Za-z0-9_.-]+$")
PLANE_KEYS = {"point", "normal", "landmarks", "method", "flip"}
USE_KEYS = {"plane", "offset", "keep"}
REMAINDER = "remainder"


def _vector(value, where):
    if (not isinstance(value, (list, tuple)) or len(value) != 3
            or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value)):
        raise ValueError("%s: expected 3 numbers, got %s" % (where, json.dumps(value)))
    try:
        v = np.asarray([float(x) for x in value], dtype=np.float64)
    except OverflowError:
        raise ValueError("%s: a number is out of range (beyond 1e308)" % where) from None
    if not np.all(np.isfinite(v)):
        raise ValueError("%s: numbers must be finite" % where)
    return v


def _name(name, where):
    if not isinstance(name, str) or not NAME.match(name):
        raise ValueError("%s: name %s must be letters, digits, '_', '-' or '.'" % (where, json.dumps(name)))
    return name


def load(path):
    """Reads and validates a PLANES.json file; returns the parsed dict (see validate)."""
    try:
        with open(path, "r", encoding="utf-8") as f:
            data = json.load(f)
    except json.JSONDecodeError as exc:
        raise ValueError("%s: not valid JSON: %s" % (path, exc)) from None
    except (ValueError, RecursionError) as exc:  # bytes not UTF-8, a 5000-digit integer, [[[[...
        text = str(exc).splitlines()[0] if str(exc) else exc.__class__.__name__
        raise ValueError("%s: not readable JSON: %s" % (path, text)) from None
    return validate(data, str(path))


def validate(data, source="PLANES.json"):
    """Checks structure and types; raises ValueError naming the bad key. Returns data."""
    if not isinstance(data, dict):
        raise ValueError("%s: expected a JSON object with 'planes' and 'components'" % source)
    unknown = set(data) - {"planes", "components", "version"}
    if unknown:
        raise ValueError("%s: unknown key '%s' (expected planes, components, version)" % (source, sorted(unknown)[0]))
    if data.get("version", 1) != 1:
        raise ValueError("%s: version: only version 1 is supported, got %s" % (source, json.dumps(data["version"])))
    planes = data.get("planes")
    if not isinstance(planes, dict) or not planes:
        raise ValueError("%s: planes: expected a non-empty object of named planes" % source)
    for name, plane in planes.items():
        where = "%s: planes.%s" % (source, name)
        _name(name, "%s: planes" % source)
        if not isinstance(plane, dict):
            raise ValueError("%s: expected an object" % where)
        bad = set(plane) - PLANE_KEYS
        if bad:
            raise ValueError("%s: unknown key '%s' (expected point+normal, or landmarks [+ method])" % (where, sorted(bad)[0]))
        if "landmarks" in plane:
            if "point" in plane or "normal" in plane:
                raise ValueError("%s: give either landmarks or point+normal, not both" % where)
            lm = plane["landmarks"]
            if not isinstance(lm, list) or len(lm) < 3:
                raise ValueError("%s.landmarks: expected a list of at least 3 points, got %s" % (
                    where, len(lm) if isinstance(lm, list) else json.dumps(lm)))
            for i, p in enumerate(lm):
                _vector(p, "%s.landmarks[%d]" % (where, i))
            method = plane.get("method", "orthogonal")
            if method not in ("orthogonal", "z"):
                raise ValueError("%s.method: expected 'orthogonal' or 'z', got %s" % (where, json.dumps(method)))
            if not isinstance(plane.get("flip", False), bool):
                raise ValueError("%s.flip: expected true or false, got %s" % (where, json.dumps(plane["flip"])))
        else:
            for key in ("method", "flip"):
                if key in plane:
                    raise ValueError("%s.%s: only meaningful with landmarks" % (where, key))
            for key in ("point", "normal"):
                if key not in plane:
                    raise ValueError("%s: missing '%s' (or give landmarks)" % (where, key))
                _vector(plane[key], "%s.%s" % (where, key))
            if not np.linalg.norm(plane["normal"]) > 0:
                raise ValueError("%s.normal: must not be zero" % where)
    comps = data.get("components")
    if not isinstance(comps, dict) or not comps:
        raise ValueError("%s: components: expected a non-empty object of named components" % source)
    for name, uses in comps.items():
        where = "%s: components.%s" % (source, name)
        _name(name, "%s: components" % source)
        if name == REMAINDER:
            raise ValueError("%s: the name '%s' is reserved for unmatched points" % (where, REMAINDER))
        if not isinstance(uses, list) or not uses:
            raise ValueError("%s: expected a non-empty list of {plane, offset, keep}" % where)
        for i, use in enumerate(uses):
            at = "%s[%d]" % (where, i)
            if not isinstance(use, dict):
                raise ValueError("%s: expected an object {plane, offset, keep}" % at)
            bad = set(use) - USE_KEYS
            if bad:
                raise ValueError("%s: unknown key '%s' (expected plane, offset, keep)" % (at, sorted(bad)[0]))
            if "plane" not in use:
                raise ValueError("%s: missing 'plane'" % at)
            if use["plane"] not in planes:
                raise ValueError("%s.plane: no plane named %s (planes: %s)" % (
                    at, json.dumps(use["plane"]), ", ".join(planes)))
            off = use.get("offset", 0.0)
            if (not isinstance(off, (int, float)) or isinstance(off, bool)
                    or not (isinstance(off, float) or abs(off) < 1e300) or not math.isfinite(off)):
                raise ValueError("%s.offset: expected a finite number (metres), got %s" % (at, json.dumps(off)))
            keep = use.get("keep", "positive")
            if keep not in ("positive", "negative"):
                raise ValueError("%s.keep: expected 'positive' or 'negative', got %s" % (at, json.dumps(keep)))
    return data


def resolve_planes(data, offset=(0.0, 0.0, 0.0), towards=None):
    """name -> dict(point (3,) local, normal (3,) unit, rms or None, method) for every plane.

    Landmark planes are fitted in local coordinates (world - offset, float64) with the project
    file's convention (pipeline.fit_landmark_plane): the normal points towards `towards` (local;
    the centre of the scan), flipped when the plane says "flip"."""
    from .pipeline import fit_landmark_plane

    offset = np.asarray(offset, dtype=np.float64)
    out = {}
    for name, plane in data["planes"].items():
        if "landmarks" in plane:
            local = np.asarray(plane["landmarks"], dtype=np.float64) - offset
            try:
                fit = fit_landmark_plane(local, plane.get("method", "orthogonal"), towards=towards,
                                         flip=plane.get("flip", False))
            except ValueError as exc:
                raise ValueError("planes.%s: %s" % (name, exc)) from None
            out[name] = dict(point=fit["point"], normal=fit["normal"], rms=fit["rms"], method=fit["method"])
        else:
            n = np.asarray(plane["normal"], dtype=np.float64)
            out[name] = dict(point=np.asarray(plane["point"], dtype=np.float64) - offset,
                             normal=n / np.linalg.norm(n), rms=None, method="given")
    return out


def build_components(data, offset=(0.0, 0.0, 0.0), towards=None):
    """(names, components for _native.segment, resolved planes), components in file order."""
    planes = resolve_planes(data, offset, towards)
    names, comps = [], []
    for name, uses in data["components"].items():
        names.append(name)
        comps.append([dict(point=planes[u["plane"]]["point"], normal=planes[u["plane"]]["normal"],
                           offset=float(u.get("offset", 0.0)), keep=u.get("keep", "positive"))
                      for u in uses])
    return names, comps, planes
