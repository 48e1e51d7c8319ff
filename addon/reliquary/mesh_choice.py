"""The mesh method chosen per component from its own scan (MeshSettings.method = "auto").

Ball pivoting runs first (the paper's method). Where it leaves more than TRY_POISSON_BELOW of the
component's scan points uncovered (thin, tangled surfaces such as heaps of bones, where the balls
fall through), screened Poisson of the same oriented sample, trimmed to the scan's support
(poisson_support), is made too, and the mesh that covers more of the scan is kept. The rule reads
only the scan, never a ground truth:

- coverage: the share of the component's scan points within `tau` of the mesh (`tau` = the
  sampling size, or twice the sample's mean spacing when sampling by count or not at all);
- Poisson is kept only when its coverage is higher by more than MARGIN; otherwise ball pivoting
  stays. Poisson cannot win by inventing surface: nothing farther than its support from the
  sample is kept.

(A precision term, the share of the mesh's area within `tau` of a scan point, was tried and
left out of the decision: on a scan sparser than `tau` it penalises every interpolating surface,
the correct ones included; it is still reported.) The report of the kept mesh gets `choice` =
{"method", "scores": {method: {coverage, precision, score}}, "tau"}; "poisson" is absent there
when ball pivoting covered enough not to try it.
"""
from dataclasses import replace

import numpy as np

from . import native
from .pipeline import sub_progress

MARGIN = 0.005            # Poisson must cover this much more of the scan than ball pivoting
TRY_POISSON_BELOW = 0.9   # ball pivoting's coverage below which Poisson is tried (it costs more)
MAX_POINTS = 200000       # scan points / mesh samples scored (a fixed-stride subset beyond this)


def scan_agreement(mesh, points, tau, samples=MAX_POINTS, seed=1):
    """{coverage, precision, score} of a Mesh against scan points in the mesh's frame (N, 3)."""
    nat = native.load()
    pts = np.ascontiguousarray(points, dtype=np.float32)
    if len(mesh.faces) == 0 or len(pts) == 0:
        return dict(coverage=0.0, precision=0.0, score=0.0)
    step = max(1, len(pts) // samples)
    q = np.ascontiguousarray(pts[::step])
    d = np.asarray(nat.MeshIndex(mesh.vertices, mesh.faces).closest_points(q, max_distance=tau)["distances"])
    coverage = float(np.mean(d <= tau))
    s = nat.sample_surface(mesh.vertices, mesh.faces, count=min(samples, max(1000, 4 * len(mesh.faces))), seed=seed)
    dm = np.asarray(nat.PointIndex(pts).nearest(np.ascontiguousarray(s["points"]))[1])
    precision = float(np.mean(dm <= tau))
    score = 0.0 if coverage + precision == 0 else 2 * coverage * precision / (coverage + precision)
    return dict(coverage=round(coverage, 5), precision=round(precision, 5), score=round(score, 5))


def mesh_auto(full, sampled, s, report, times, ball_pivoting_mesh, poisson_mesh, unit, progress=None):
    """Ball pivoting and screened Poisson of `sampled` (oriented), scored against the scan points
    `full` (same frame); returns the kept Mesh. The two meshers (reconstruction's, passed in so
    this module does not import it back) take (sampled, settings, report, times, progress); `unit`
    is reconstruction.support_unit of the sample."""
    tau = float(s.size) if s.sampling != "none" and s.by == "radius" else unit
    bp = ball_pivoting_mesh(sampled, s, dict(report), dict(times), sub_progress(progress, 0.0, 0.3))
    scores = {"ball_pivoting": scan_agreement(bp, full.positions, tau)}
    mesh, keep = bp, "ball_pivoting"
    if scores["ball_pivoting"]["coverage"] < TRY_POISSON_BELOW:
        sp = poisson_mesh(sampled, replace(s, method="poisson"), dict(report), dict(times),
                          sub_progress(progress, 0.3, 0.9))
        scores["poisson"] = scan_agreement(sp, full.positions, tau)
        if scores["poisson"]["coverage"] > scores["ball_pivoting"]["coverage"] + MARGIN:
            mesh, keep = sp, "poisson"
    mesh.report["method"] = keep
    mesh.report["choice"] = {"method": keep, "scores": scores, "tau": tau}
    return mesh
