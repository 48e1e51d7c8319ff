"""Defaults that follow the data (bpy-free): what a component's settings leave to the scan.

A project (or a Blender panel) that does not set a component's sampling size, or its plane fills,
gets them from the component's points here, at the moment the step runs:

- ``size`` 0 (the default): the Poisson-disk radius / voxel edge is DERIVED_SIZE_FACTOR x the
  component's measured mean nearest-neighbour spacing (native ``mean_spacing``: far outliers and
  exact duplicates left out; at most SPACING_QUERIES points measured). The ball radii are
  multiples of the sampled cloud's own measured spacing r, so they follow the data as they are.
- ``fill`` "auto" (the default): a plane fill {face auto, mode holes} (paper Fig. 9) is made when
  the mesh has large holes (not small, not its outer rim) and the best-supported face of the
  component's box has AUTO_FILL_NEAR of the points near it (shelf bays, walls: box-shaped); the
  fill's own visibility test still trims whatever would hide scanned surface. Never on the
  remainder (the vault and whatever is left: not a box).

Settings written in the project always win. Every derived value goes into the step's report
(``derived``), so the report says what was chosen and from what.
"""
from dataclasses import replace

from .settings import AUTO_FILL_NEAR, DERIVED_SIZE_FACTOR, SPACING_QUERIES, MeshSettings


def measured_spacing(positions, progress=None):
    """Mean nearest-neighbour spacing of (N, 3) float32 positions, metres (robust; 0 for < 2 points)."""
    from . import native

    if len(positions) < 2:
        return 0.0
    try:
        return float(native.load().mean_spacing(positions, k=1, max_queries=SPACING_QUERIES,
                                                ignore_duplicates=True, progress=progress))
    except ValueError:  # every point a duplicate of another: no spacing to measure
        return 0.0


def resolve_mesh(cloud, settings, progress=None):
    """(MeshSettings with size set, derived dict) for one component's PointCloud.

    Only a size of 0 is derived; an explicit size is kept (derived is then {})."""
    s = MeshSettings.parse(settings)
    if s.size > 0 or s.sampling == "none" or (s.sampling == "poisson" and s.by == "count"):
        return s, {}
    spacing = measured_spacing(cloud.positions, progress)
    if not spacing > 0:
        raise ValueError("mesh: the component's point spacing could not be measured (%d points); "
                         "set mesh.size" % len(cloud))
    size = float("%.4g" % max(DERIVED_SIZE_FACTOR * spacing, 1e-4))
    return replace(s, size=size), {"size": size, "spacing": round(spacing, 6), "factor": DERIVED_SIZE_FACTOR}


def large_holes(found):
    """The boundary loops (reconstruction.find_holes) that are neither small nor the outer rim."""
    return [h for h in found if h["kind"] in ("planar", "curved")]


def auto_fill(cloud, mesh, found, fill, is_remainder=False, progress=None):
    """(insert Mesh or None, verdict dict): the automatic plane fill of one component (see above).

    fill: reconstruction.fill_from_plane (passed in: this module stays below reconstruction)."""
    large = large_holes(found)
    verdict = {"large_holes": len(large)}
    if is_remainder:
        verdict["fill"] = "no: the remainder is not box-shaped"
        return None, verdict
    if not large:
        verdict["fill"] = "no: no large holes"
        return None, verdict
    insert = fill(cloud, mesh, face="auto", mode="holes", progress=progress)
    r = insert.report
    near = float(r["face_counts"][r["face"]]) / max(len(cloud), 1) if 0 <= r["face"] < 6 else 0.0
    verdict.update(face=int(r["face"]), near_share=round(near, 4))
    if near < AUTO_FILL_NEAR:
        verdict["fill"] = "no: at most %.1f %% of the points lie near a box face (not box-shaped; %d %% needed)" % (
            100 * near, round(100 * AUTO_FILL_NEAR))
        return None, verdict
    if not len(insert.faces):
        verdict["fill"] = "no: every face would hide scanned surface"
        return None, verdict
    verdict["fill"] = "face %d, %d triangles" % (r["face"], len(insert.faces))
    return insert, verdict


def remainder_left_out(project, parts):
    """The warning for a remainder that is not meshed (remainder_mesh false), or None."""
    name = project.get("remainder", "remainder")
    n = len(parts.get(name, ())) if parts else 0
    if project.get("remainder_mesh") is not False or n == 0:
        return None
    total = sum(len(c) for c in parts.values())
    return ("the remainder %r is not meshed (remainder_mesh false): %d of %d points (%.0f %%) are left out of "
            "the model" % (name, n, total, 100.0 * n / max(total, 1)))

