"""E57 files without reading their points (bpy-free): what `info` prints for an .e57.

``describe(path)`` returns the native ``e57_info`` dict (header and XML only, instant on a
10 GB file) with a few derived entries; ``lines(d)`` formats it for the terminal.
"""
import numpy as np

from . import native


def describe(path):
    """Scans (name, GUID, records, pose, coordinates, fields read and listed), images."""
    d = native.load().e57_info(str(path))
    for s in d["scans"]:
        s["pose"] = np.asarray(s["pose"]).tolist()
        s["position"] = [row[3] for row in s["pose"][:3]] if s["has_pose"] else None
        s["fields_read"] = [f["name"] for f in s["fields"] if f["read"]]
        s["fields_listed"] = [f["name"] for f in s["fields"] if not f["read"]]
    d["records"] = sum(s["records"] for s in d["scans"])
    return d


def _field(f):
    if f["type"] == "Float":
        return "%s (Float %d)" % (f["name"], f["bits"])
    if f["type"] == "ScaledInteger":
        return "%s (ScaledInteger %d bits, scale %g)" % (f["name"], f["bits"], f["scale"])
    return "%s (Integer %d bits)" % (f["name"], f["bits"])


def _rotation_text(pose):
    r = np.asarray(pose, dtype=float)[:3, :3]
    angle = float(np.degrees(np.arccos(np.clip((np.trace(r) - 1.0) / 2.0, -1.0, 1.0))))
    return "rotation %.3f deg" % angle


def lines(path, d, scans=None):
    """The text `info` prints; `scans` limits the per-scan part to those indices."""
    out = ["%s: E57 %d.%d, %d scans, %d records, %d images (%s)" % (
        path, d["version_major"], d["version_minor"], len(d["scans"]), d["records"],
        len(d["images"]), d["library_version"] or "unknown writer")]
    for i, s in enumerate(d["scans"]):
        if scans is not None and i not in scans:
            continue
        out.append("  scan %d '%s' %s: %d points, %s" % (
            i, s["name"], s["guid"], s["records"], s["coordinates"] or "no coordinates"))
        if s["has_pose"]:
            t = s["position"]
            out.append("    pose       translation %.4f %.4f %.4f, %s" % (
                t[0], t[1], t[2], _rotation_text(s["pose"])))
        else:
            out.append("    pose       none (identity)")
        out.append("    fields     %s" % ", ".join(_field(f) for f in s["fields"] if f["read"]))
        if s["fields_listed"]:
            out.append("    not read   %s" % ", ".join(_field(f) for f in s["fields"] if not f["read"]))
        if s["has_intensity_limits"]:
            out.append("    intensity  limits %g .. %g" % (s["intensity_minimum"], s["intensity_maximum"]))
    for im in d["images"]:
        size = "%dx%d" % (im["width"], im["height"]) if im["width"] else "no size"
        out.append("  image '%s': %s, %s %s, %d bytes" % (
            im["name"], im["kind"] or "unknown kind", size, im["format"] or "no blob", im["bytes"]))
    return out


def resolve_scans(d, wanted):
    """Indices of the scans named or numbered in `wanted` (a list of str); ValueError otherwise."""
    out = []
    for w in wanted:
        hits = [i for i, s in enumerate(d["scans"]) if s["name"] == w]
        if not hits and w.isdigit() and int(w) < len(d["scans"]):
            hits = [int(w)]
        if not hits:
            raise ValueError("no scan named or numbered '%s' (the file has %d scans)" % (w, len(d["scans"])))
        out.extend(hits)
    return sorted(set(out))
