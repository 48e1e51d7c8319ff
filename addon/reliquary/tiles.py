"""A component too big for one process, meshed as overlapping tiles and stitched (bpy-free).

    plan = plan_tiles(part, tile_points, settings)        # slabs along the longest horizontal axis
    paths = split_tiles(part, plan, folder)                # one spill file per tile: core + margin
    samples = [sample_tile(...) for each tile]             # wave 1: Poisson-disk sample of each core
    meshes = [mesh_tile(...) for each tile]                # wave 2: normals, smoothing, ball pivoting
    mesh = stitch(meshes)                                  # one mesh, welded along the cuts

Each tile is a slab [cut_i - margin, cut_i+1 + margin) of the component along its longest
horizontal axis. Wave 1 samples only the tile's *core* [cut_i, cut_i+1), so the samples of all
tiles together are one sample of the component, each point once. Wave 2 meshes the samples of its
core plus its neighbours' samples within the margin (in tile order, so two neighbours see the
overlap's points in the same order), smooths them against the tile's scan points (core + margin),
and keeps the triangles whose centroid lies in its core. Two neighbours therefore mesh the same
points near the cut, with the same normals and the same smoothed positions (the margin is wider
than the normals' and the smoothing's neighbourhoods and three times the largest ball), and the
kept triangles meet there at shared vertices: stitch() welds them (reconstruction.merge: coincident
boundary vertices first, never making an edge non-manifold; a face two tiles both kept is kept
once). Where the two ball-pivoting fronts triangulated the cut differently a small hole can remain;
the holes step closes it like any other.
"""
import os

import numpy as np

from .outofcore import SpilledCloud, read_chunks, read_local, spill_files, write_local

BYTES_PER_POINT = 150  # peak memory of mesh_component per scan point of a component (estimate; docs/scale-out.md)


def points_per_task(memory_bytes):
    """How many scan points one component task may hold under a memory budget (bytes)."""
    return max(10_000, int(memory_bytes * 0.8 / BYTES_PER_POINT))


def margin(settings):
    """The overlap on each side of a cut, metres: wider than the ball-pivoting balls (3x the largest,
    the spacing taken as the sampling size), the smoothing radius (2x) and the normals' neighbours."""
    from .settings import MeshSettings

    s = MeshSettings.parse(settings)
    return 3.0 * max(s.radii) * s.size + (2.0 * s.smooth_radius if s.smooth else 0.0) + 4.0 * s.size


def plan_tiles(part, tile_points, settings, chunk_points=2_000_000):
    """{"axis", "cuts", "margin"}: the cuts (k - 1 coordinates, ascending) that split the component
    into k slabs of about tile_points scan points each, from a pass over its spill file."""
    m = margin(settings)
    n = len(part)
    k = max(1, int(np.ceil(n / float(tile_points))))
    lo, hi, samples = np.full(3, np.inf), np.full(3, -np.inf), []
    step = max(1, n // 200_000)
    for _, c in read_chunks(part.path, np.zeros(3), chunk_points):
        if len(c):
            lo, hi = np.minimum(lo, c.positions.min(axis=0)), np.maximum(hi, c.positions.max(axis=0))
            samples.append(c.positions[::step])
    axis = int(np.argmax((hi - lo)[:2]))
    along = np.sort(np.concatenate(samples)[:, axis]) if samples else np.zeros(0)
    k = min(k, max(1, int((hi[axis] - lo[axis]) // (2 * m))))  # a core at least two margins wide
    cuts = [float(along[int(len(along) * i / k)]) for i in range(1, k)] if k > 1 else []
    return {"axis": axis, "cuts": cuts, "margin": m}


def core_bounds(plan, i):
    """(lo, hi) of tile i's core along the plan's axis (-inf / inf at the ends)."""
    edges = [-np.inf] + plan["cuts"] + [np.inf]
    return edges[i], edges[i + 1]


def split_tiles(part, plan, folder, chunk_points=2_000_000):
    """One spill file per tile (core + margin on each side), the component's points in their order."""
    os.makedirs(folder, exist_ok=True)
    k = len(plan["cuts"]) + 1
    with spill_files([os.path.join(folder, "tile%03d.ply" % i) for i in range(k)], part.offset) as writers:
        first = True
        for _, c in read_chunks(part.path, np.zeros(3), chunk_points):
            c.offset = part.offset
            x = c.positions[:, plan["axis"]]
            for i, w in enumerate(writers):
                lo, hi = core_bounds(plan, i)
                keep = np.nonzero((x >= lo - plan["margin"]) & (x < hi + plan["margin"]))[0]
                if first:
                    w.stations = list(c.stations)
                w.append(c.subset(keep), 0)
            first = False
    return [SpilledCloud(w.path, w.count, part.offset) for w in writers]


def _along(cloud, plan):
    return cloud.positions[:, plan["axis"]]


def sample_tile(path, count, offset, plan, i, settings, out):
    """Wave 1: the Poisson-disk sample of tile i's core points (reconstruction.sample), to `out`."""
    from .reconstruction import sample
    from .settings import MeshSettings

    c = SpilledCloud(path, count, offset).load()
    lo, hi = core_bounds(plan, i)
    x = _along(c, plan)
    core = c.subset(np.nonzero((x >= lo) & (x < hi))[0])
    del c
    s = sample(core, MeshSettings.parse(settings)) if len(core) else core
    write_local(out, s)
    return dict(path=out, points=len(s), core_points=len(core))


def mesh_tile(path, count, offset, plan, i, sample_paths, settings, interior, out):
    """Wave 2: tile i's mesh from its core's samples and its neighbours' within the margin, smoothed
    against the tile's scan points; only the triangles whose centroid lies in the core are kept."""
    from dataclasses import replace

    from .pipeline import concatenate
    from .reconstruction import compact, mesh_component
    from .settings import MeshSettings

    offset = np.asarray(offset, dtype=np.float64)
    lo, hi = core_bounds(plan, i)
    m = plan["margin"]
    parts = []
    for j in range(max(0, i - 1), min(len(sample_paths), i + 2)):  # tile order: the same in both neighbours
        s = read_local(sample_paths[j], offset)
        x = _along(s, plan)
        parts.append(s.subset(np.nonzero((x >= lo - m) & (x < hi + m))[0]) if j != i else s)
    samples = concatenate([p for p in parts if len(p)], offset)
    scan = SpilledCloud(path, count, offset).load()
    ms = replace(MeshSettings.parse(settings), sampling="none")
    mesh = mesh_component(samples, ms, interior_point=interior, smooth_reference=scan)
    del scan
    if len(mesh.faces):
        centroid = mesh.vertices[mesh.faces].mean(axis=1)[:, plan["axis"]]
        mesh = compact(replace(mesh, faces=mesh.faces[(centroid >= lo) & (centroid < hi)]))
    write_local(out, mesh.to_cloud())
    rep = mesh.report
    return dict(path=out, faces=len(mesh.faces), samples=len(samples),
                mean_spacing=rep.get("mean_spacing"), radii_abs=rep.get("radii_abs"))


def stitch(tile_meshes, offset, samples_total, tile_reports):
    """The component's mesh: the tiles' kept triangles welded along the cuts, with the mesh report
    keys workflow.component_task reads."""
    from .reconstruction import merge, topology

    mesh = merge(tile_meshes, weld_distance=0.0)
    topo = topology(mesh)
    spacing = [r["mean_spacing"] for r in tile_reports if r.get("mean_spacing")]
    mesh.report = dict(points_sampled=int(samples_total), tiles=len(tile_meshes),
                       mean_spacing=float(np.median(spacing)) if spacing else 0.0,
                       radii_abs=(tile_reports[0].get("radii_abs") or []),
                       boundary_edges=int(topo["boundary_edges"]), nonmanifold_edges=int(topo["nonmanifold_edges"]),
                       welded_vertices=int(mesh.report.get("welded_vertices", 0)), faces=len(mesh.faces),
                       vertices=len(mesh.vertices))
    return mesh
