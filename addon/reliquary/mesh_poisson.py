"""Screened Poisson as a component's mesh method ("method": "poisson" in the mesh settings).

Called by reconstruction.mesh_component after its normals, sampling and smoothing steps, so both
methods share them; the surface is the native screened_poisson (Kazhdan & Hoppe 2013): watertight
and edge-manifold, coloured from the nearest points, trimmed by density when asked.
"""
import time

from . import native

METHODS = ("ball_pivoting", "poisson")


def check_poisson_settings(s, where):
    """Validates the poisson keys of a mesh settings dict in place (ValueError names the key)."""
    if s["method"] not in METHODS:
        raise ValueError("%s.method: expected one of %s, got %r" % (where, ", ".join(METHODS), s["method"]))
    d = s["poisson_depth"]
    if isinstance(d, bool) or not isinstance(d, int) or not (d == 0 or 1 <= d <= 11):
        raise ValueError("%s.poisson_depth: expected 0 (from size) or 1..11, got %r" % (where, d))
    t = s["poisson_trim"]
    if isinstance(t, bool) or not isinstance(t, (int, float)) or not 0.0 <= float(t) < 1.0:
        raise ValueError("%s.poisson_trim: expected a quantile in [0, 1), got %r" % (where, t))
    s["poisson_trim"] = float(t)


def poisson_mesh(sampled, s, report, times, progress=None):
    """The screened Poisson Mesh of the oriented, sampled points of a component."""
    from .reconstruction import Mesh, topology

    get = s.__getitem__ if isinstance(s, dict) else lambda k: getattr(s, k)  # dict or a settings object
    t0 = time.perf_counter()
    depth = int(get("poisson_depth"))
    r = native.load().screened_poisson(sampled.positions, sampled.normals, colors=sampled.colors,
                                       depth=depth or 8, spacing=0.0 if depth else float(get("size")),
                                       trim_quantile=float(get("poisson_trim")), progress=progress)
    times["screened_poisson"] = time.perf_counter() - t0
    rep = r["report"]
    mesh = Mesh(r["vertices"], r["faces"], sampled.offset, r["colors"])
    report.update(faces=len(mesh.faces), vertices=len(mesh.vertices), method="poisson",
                  poisson={k: rep[k] for k in ("depth", "cell", "iso_value", "samples", "trimmed_vertices",
                                               "trim_threshold")},
                  time_s={k: round(v, 3) for k, v in times.items()})
    topo = topology(mesh) if len(mesh.faces) else {"boundary_edges": 0, "nonmanifold_edges": 0}
    report["boundary_edges"] = int(topo["boundary_edges"])
    report["nonmanifold_edges"] = int(topo["nonmanifold_edges"])
    report["message"] = ""
    mesh.report = report
    return mesh
