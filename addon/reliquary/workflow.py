"""The workflow layer (bpy-free): each step of Workflows I and II, written once.

Front ends call only these: the CLI (`reliquary reconstruct`, and the per-step commands through
``reconstruction``), the headless Blender run (scripts/reconstruct.py, which then puts the results
in the scene) and the Blender operators. A step takes settings (``settings``) and data and
returns its result; a ``Run`` collects one report entry per step (time, peak memory, points in
and out), in the schema of report.json.

    run = Run()
    clouds = read_scans(project, run)                  # Workflow I
    clouds = pose(project, clouds, run)
    parts = segment(project, clouds, run)              # {name: PointCloud}, remainder first
    result = reconstruct_model(project, parts, run)    # Workflow II: meshes, holes, model, web, camera
    write_outputs(result, out_dir, project["name"], run)
"""
import os
import time
from dataclasses import dataclass, field
from typing import Optional

import numpy as np

from . import cloud as cloud_io
from . import reconstruction
from .defaults import remainder_left_out
from .measure import StepMeter
from .reconstruction import Mesh
from .settings import FinishSettings, HolesSettings, MeshSettings, SeamsSettings


class Run:
    """The report of one run: a step entry per step, printed as it ends.

    progress(label) gives the callable a step reports to (None: silent); `log` prints a line.
    """

    def __init__(self, progress=None, log=None):
        self.meter = StepMeter()
        self.steps = []
        self._progress = progress
        self._log = log

    def progress(self, label):
        return None if self._progress is None else self._progress(label)

    def step(self, label, t0, points_in, points_out, **extra):
        entry = dict(step=label, time_s=round(time.perf_counter() - t0, 3), points_in=int(points_in),
                     points_out=int(points_out), **extra)
        entry.update(self.meter.take())
        self.steps.append(entry)
        if self._log is not None:
            self._log("reconstruct: %-16s %8.2fs  in %10d  out %10d%s" % (
                label, entry["time_s"], points_in, points_out,
                "  %7.0f MB" % entry["peak_mb"] if entry.get("peak_mb") is not None else ""))
        return entry


def _with_progress(run, label, fn):
    """fn(progress) inside the front end's progress display for `label` (a context manager or None)."""
    shown = run.progress(label)
    if shown is None:
        return fn(None)
    with shown as progress:
        return fn(progress)


# --- Workflow I ---------------------------------------------------------------------------------

def read_scans(project, run):
    """The project's scans as PointClouds local to the project's offset (or one chosen on read)."""
    offset = np.asarray(project["offset"], dtype=np.float64) if any(project["offset"]) else None
    t0 = time.perf_counter()
    clouds = []
    for s in project["scans"]:
        if not os.path.isfile(s["path"]):
            raise ValueError("project scan %s: no such file" % s["path"])
        clouds.append(_with_progress(run, "reading " + os.path.basename(s["path"]),
                                     lambda p, s=s, o=offset: cloud_io.read(s["path"], offset=o, progress=p)))
        if offset is None:  # every further scan in the first one's frame
            offset = clouds[0].offset
    project["offset"] = [float(x) for x in offset]
    n = sum(len(c) for c in clouds)
    run.step("import", t0, n, n, scans={s["path"]: len(c) for s, c in zip(project["scans"], clouds)})
    return clouds


def pose(project, clouds, run):
    """Object matrices of the scans: the project's own, or the pose it asks for (stored in it):
    "upright" levels the scan from its own vertical (pose.py), "pca" warns when it tilts that."""
    from .pose import pose_matrices

    t0 = time.perf_counter()
    n = sum(len(c) for c in clouds)
    extra = {}
    if project["pose"] != "none" and not any("matrix" in s for s in project["scans"]):
        matrices, rep = _with_progress(run, "pose", lambda p: pose_matrices(
            clouds, [np.eye(4)] * len(clouds), mode=project["pose"], progress=p))
        project["scans"] = [dict(s, matrix=m.tolist()) for s, m in zip(project["scans"], matrices)]
        extra = {k: rep[k] for k in ("source", "vertical", "tilt_before_deg", "tilt_deg", "warning") if k in rep}
        if "warning" in rep and run._log is not None:
            run._log("reconstruct: warning: " + rep["warning"])
    run.step("pose", t0, n, n, pose=project["pose"], **extra)
    return [np.asarray(s.get("matrix", np.eye(4)), dtype=np.float64) for s in project["scans"]]


def planes(project, clouds, run):
    """name -> 4x4 plane matrix, and the fits' report (RMS per landmark plane)."""
    from .project import plane_matrices, scans_centre

    t0 = time.perf_counter()
    matrices = [np.asarray(s.get("matrix", np.eye(4)), dtype=np.float64) for s in project["scans"]]
    mats, fits = plane_matrices(project, scan_centre=scans_centre(clouds, matrices))
    report = {n: {"rms": float(f["rms"]), "landmarks": len(f["residuals"]), "method": f["method"]}
              for n, f in fits.items()}
    run.step("planes", t0, sum(len(v) for v in project["landmarks"].values()), len(mats), planes=report,
             counts="landmarks in, planes out")
    return mats, report


def segment(project, clouds, run, consume=True):
    """{name: PointCloud} of the project's components, the remainder first (paper section 3.2).

    consume: the scans' arrays become the components' (no second copy of the scan; the scans
    are reordered in place)."""
    from .pipeline import component_clouds
    from .project import segment_project

    t0 = time.perf_counter()
    n = sum(len(c) for c in clouds)
    labels, names = _with_progress(run, "segment", lambda p: segment_project(project, clouds, progress=p))
    matrices = [np.asarray(s.get("matrix", np.eye(4)), dtype=np.float64) for s in project["scans"]]
    parts = component_clouds(list(zip(clouds, matrices)), labels, len(names) - 1, consume=consume)
    out = dict(zip(names, parts))
    run.step("segment", t0, n, sum(len(c) for c in parts), components={k: len(v) for k, v in out.items()})
    return out


# --- Workflow II --------------------------------------------------------------------------------

def wants_model(project):
    """Whether the project asks for Workflow II (meshes, holes, model)."""
    return bool(project.get("finish") or project.get("remainder_mesh")
                or any(c.get("mesh") or c.get("holes") for c in project["components"]))


def component_settings(project):
    """[(name, MeshSettings, HolesSettings)] in project order; the remainder last, meshed with the
    defaults unless the project says "remainder_mesh": false (defaults.remainder_left_out warns)."""
    out = [(c["name"], MeshSettings.parse(c.get("mesh")), HolesSettings.parse(c.get("holes")))
           for c in project["components"]]
    if project.get("remainder_mesh") is not False:
        out.append((project["remainder"], MeshSettings.parse(project.get("remainder_mesh")),
                    HolesSettings.parse(project.get("remainder_holes"))))
    return out


def mesh(cloud, settings, interior=None, progress=None):
    """One component's Mesh: normals, sampling, smoothing, ball pivoting (paper section 3.3)."""
    return reconstruction.mesh_component(cloud, settings, progress=progress, interior_point=interior)


@dataclass
class HolesResult:
    found: list                      # the mesh's boundary loops (reconstruction.find_holes)
    inserts: list                    # [(kind "close" | "fill" | "patch", key, Mesh)]
    auto_fill: Optional[dict] = None  # fill "auto": what defaults.auto_fill decided and why

    def classes(self):
        kinds = {}
        for h in self.found:
            kinds[h["kind"]] = kinds.get(h["kind"], 0) + 1
        return kinds


def holes(cloud, component_mesh, settings, offset=None, progress=None, remainder=False):
    """Finds the mesh's holes, then closes, fills and patches them as `settings` (HolesSettings) say.

    Every insert is its own Mesh. Patch paths are read as meshes and moved into `offset`'s frame.
    fill "auto": defaults.auto_fill decides (never on the `remainder`); its verdict is `auto_fill`."""
    from .defaults import auto_fill
    from .pipeline import sub_progress

    s = HolesSettings.parse(settings)
    found = reconstruction.find_holes(component_mesh, max_small_edges=s.small_max_edges, max_planarity=s.planar_max)
    inserts = []
    fills = [] if s.fill == "auto" else s.fill
    jobs = len(fills) + len(s.patches) + (1 if s.close_max_edges > 0 else 0) + (s.fill == "auto")
    done = 0

    def part():
        return sub_progress(progress, done / max(jobs, 1), (done + 1) / max(jobs, 1))
    if s.close_max_edges > 0:
        inserts.append(("close", "", reconstruction.close_small_holes(component_mesh, s.close_max_edges, progress=part())))
        done += 1
    verdict = None
    if s.fill == "auto":
        insert, verdict = auto_fill(cloud, component_mesh, found, reconstruction.fill_from_plane,
                                    is_remainder=remainder, progress=part())
        if insert is not None:
            inserts.append(("fill", "auto", insert))
        done += 1
    for f in fills:
        inserts.append(("fill", str(f.face), reconstruction.fill_from_plane(
            cloud, component_mesh, face=f.face, mode=f.mode, progress=part())))
        done += 1
    for p in s.patches:
        patch = read_patch(p.path, component_mesh.offset if offset is None else offset)
        inserts.append(("patch", os.path.basename(p.path), reconstruction.fit_patch(
            patch, component_mesh, support=p.support, rim_distance=p.rim_distance, icp_distance=p.icp_distance,
            icp_trim=p.icp_trim, progress=part())))
        done += 1
    return HolesResult(found, inserts, verdict)


def read_patch(path, offset):
    """A patch mesh file as a Mesh local to `offset`."""
    c = cloud_io.read(path)
    if c.faces is None or len(c.faces) == 0:
        raise ValueError("patch %s has no triangles" % path)
    return Mesh(local_positions(c, offset), c.faces, np.asarray(offset, dtype=np.float64), c.colors)


def local_positions(cloud, offset):
    """A cloud's positions local to `offset` (float32; the shift is done in float64)."""
    shift = np.asarray(cloud.offset, dtype=np.float64) - np.asarray(offset, dtype=np.float64)
    if not shift.any():
        return cloud.positions
    return np.ascontiguousarray(cloud.positions.astype(np.float64) + shift, dtype=np.float32)


def merge(pieces, settings=None, progress=None):
    """The model: every component mesh and insert welded into one (reconstruction.merge)."""
    s = FinishSettings.parse(settings)
    return reconstruction.merge(pieces, weld_distance=s.weld, progress=progress)


def station_views(parts):
    """The stations' range images (station_views.StationViews) of every part, built part by part (out
    of core one spilled part is in memory at a time), indexed; None when a part has no station
    positions (or no part has points)."""
    from .reconstruction import station_arrays
    from .station_views import StationViews

    views = None
    for p in parts.values():
        if not len(p):
            continue
        c = p.load() if hasattr(p, "load") else p
        st = station_arrays(c)
        if st is None:
            return None
        views = views or StationViews()
        views.add(c.positions, st[0], st[1])
        del c
    if views is not None:
        views._indices()  # the per-station indexes, here (on the caller's thread) rather than in the seams step
    return views


def seams(model, project, parts, progress=None, before=None, views=None):
    """The merged model with its seams bridged and its loops closed but the openings (seams.close_model):
    returns (Mesh, inserts [(kind, key, Mesh)], report).

    The closings are judged by the stations' range images (station_views.py; `views`, or built here
    from `parts`): no index of every scan point is made. Without station positions the scan points
    themselves are needed (seams.seen_through)."""
    from .seams import close_model

    views = views or station_views(parts)
    scan = None
    if views is None:  # a part without station positions: the older test, on every scan point
        scan = [(p.load() if hasattr(p, "load") else p).positions for p in parts.values() if len(p)]
        scan = np.concatenate(scan) if scan else None
    return close_model(model, project.get("seams"), openings=project.get("openings"), views=views,
                       scan=scan, progress=progress, before=before)


def simplify(model, settings=None, progress=None):
    """The web model (None when finish.simplify_faces is 0 or the model is already small enough)."""
    s = FinishSettings.parse(settings)
    if s.simplify_faces <= 0:
        return None
    return reconstruction.simplify(model, s.simplify_faces, progress=progress)


def camera(model):
    """Where the walkthrough starts (bpy-free; see walkthrough.walkthrough_view)."""
    from .walkthrough import walkthrough_view

    return walkthrough_view(model.vertices, model.faces)


EVALUATION_KEYS = ("precision", "recall", "fscore", "chamfer", "hausdorff", "accuracy", "completeness",
                   "recall_all", "unseen_fraction", "unseen_covered")


def evaluate(mesh_or_meshes, truth, tau, scan=None, samples=100000, progress=None):
    """The evaluator's figures (native evaluate) of a mesh (or pieces) against a ground-truth Mesh."""
    from . import native

    parts = mesh_or_meshes if isinstance(mesh_or_meshes, (list, tuple)) else [mesh_or_meshes]
    parts = [p for p in parts if p is not None and len(p.faces)]
    v = np.concatenate([p.vertices for p in parts]).astype(np.float32)
    bases = np.cumsum([0] + [len(p.vertices) for p in parts[:-1]])
    f = np.concatenate([p.faces + b for p, b in zip(parts, bases)]).astype(np.int32)
    e = native.load().evaluate(v, f, truth.vertices, truth.faces, tau=tau, samples=samples,
                               scan=None if scan is None else np.ascontiguousarray(scan, dtype=np.float32),
                               progress=progress)
    return {k: round(float(e[k]), 5) for k in EVALUATION_KEYS if k in e}


@dataclass
class ComponentResult:
    name: str
    points: int
    mesh: Mesh
    holes: HolesResult
    report: dict = field(default_factory=dict)   # {"mesh": report.json's meshes[name], "holes": holes[name]}


@dataclass
class ModelResult:
    components: list                     # [ComponentResult]
    model: Optional[Mesh] = None         # the merged model
    web: Optional[Mesh] = None           # the simplified web model
    view: Optional[dict] = None          # the walkthrough camera (walkthrough_view)
    report: dict = field(default_factory=dict)
    inserts: list = field(default_factory=list)  # the model's own inserts [(kind, key, Mesh)] (seams step)

    def pieces(self):
        """The model's pieces in merge order: every component mesh, then every insert."""
        return ([c.mesh for c in self.components]
                + [m for c in self.components for _, _, m in c.holes.inserts if len(m.faces)])


def interior_point(clouds, matrices):
    """Where unoriented normals turn to: the centre of the scans' bounding box (inside the room)."""
    from .project import scans_centre

    return scans_centre(clouds, matrices)


def component_task(name, cloud, mesh_settings, holes_settings, offset, run, interior=None, meshed=None,
                   remainder=False):
    """One component's Workflow II work, the unit a runner distributes: mesh -> holes.

    Adds the "mesh NAME" and "holes NAME" step entries to `run`; returns a ComponentResult whose
    report holds the component's entries of report.json's "meshes" and "holes". meshed: the
    component's Mesh when it was made elsewhere (tiles.py; its step entry is the caller's).
    remainder: this is the project's remainder (never given an automatic plane fill)."""
    t0 = time.perf_counter()
    m = meshed or _with_progress(run, "mesh " + name, lambda p: mesh(cloud, mesh_settings, interior, p))
    r = m.report
    mesh_report = {k: r[k] for k in ("points_sampled", "mean_spacing", "radii_abs", "boundary_edges",
                                     "nonmanifold_edges", "derived", "tiles") if k in r}
    if meshed is None:
        run.step("mesh " + name, t0, len(cloud), r.get("points_sampled", len(cloud)), triangles=len(m.faces))
    t0 = time.perf_counter()
    h = _with_progress(run, "holes " + name, lambda p: holes(cloud, m, holes_settings, offset, p, remainder=remainder))
    closed = sum(int(i.report.get("closed", 0)) for kind, _, i in h.inserts if kind == "close")
    filled = closed + sum(1 for kind, _, i in h.inserts if kind != "close" and len(i.faces))
    holes_report = {"found": len(h.found), "classes": h.classes(), "closed": closed,
                    "inserts": {insert_name(name, k, key): len(i.faces) for k, key, i in h.inserts if len(i.faces)}}
    if h.auto_fill is not None:
        holes_report["auto_fill"] = h.auto_fill
    new = sum(len(i.faces) for _, _, i in h.inserts)
    run.step("holes " + name, t0, len(m.faces), len(m.faces) + new, counts="triangles", holes_found=len(h.found),
             holes_filled=filled, triangles=new)
    return ComponentResult(name, len(cloud), m, h, {"mesh": mesh_report, "holes": holes_report})


class _Cancel:
    """The progress display of a component task run on a thread: none, but a cancel flag the
    native code polls (a task on another thread is cancelled with the whole run)."""

    def __init__(self, event):
        self.event = event

    def __call__(self, label):
        return self

    def __enter__(self):
        return lambda fraction: not self.event.is_set()

    def __exit__(self, *exc):
        return False


class _SharedMeter:
    """A StepMeter view for tasks running at once: step peaks are the process's peak so far (one
    peak counter per process: concurrent steps cannot each have their own)."""

    def __init__(self, meter, lock):
        self.meter, self.lock = meter, lock

    def take(self):
        with self.lock:
            return {"peak_mb": self.meter.process_peak_mb(), "peak": "process so far (concurrent tasks)"}


def run_components(tasks, parts, offset, run, interior, remainder, threads=1, load=None):
    """[ComponentResult] of component_task for each of `tasks`, in their order. threads > 1: that many
    tasks at once on threads of this process (the native steps release the GIL; each is parallel
    itself, but find_holes, close_holes and the Python around them are not, so two tasks keep two
    cores busy), the biggest components first; their step entries are added in project order,
    whichever finished first, so report.json and the model do not depend on the schedule.
    load: part -> PointCloud, called in the task (out of core: outofcore.spilled reads the part's
    spill file, so only the running tasks' points are in memory)."""
    load = load or (lambda part: part)
    if threads <= 1 or len(tasks) < 2:
        return [component_task(n, load(parts[n]), ms, hs, offset, run, interior, remainder=n == remainder)
                for n, ms, hs in tasks]
    import threading
    from concurrent.futures import ThreadPoolExecutor

    stop, lock = threading.Event(), threading.Lock()
    subs = []
    for _ in tasks:
        sub = Run(progress=_Cancel(stop), log=run._log)
        sub.meter = _SharedMeter(run.meter, lock)
        subs.append(sub)
    order = sorted(range(len(tasks)), key=lambda i: -len(parts[tasks[i][0]]))  # the longest first
    pool = ThreadPoolExecutor(max_workers=threads, thread_name_prefix="component")

    def task(i):
        name, ms, hs = tasks[i]
        return component_task(name, load(parts[name]), ms, hs, offset, subs[i], interior, remainder=name == remainder)
    try:
        futures = {i: pool.submit(task, i) for i in order}
        results = [futures[i].result() for i in range(len(tasks))]
    except BaseException:
        stop.set()  # the running tasks end at their next progress check (Cancelled)
        raise
    finally:
        pool.shutdown(wait=True, cancel_futures=True)
    for sub in subs:
        run.steps.extend(dict(e, threads=threads) for e in sub.steps)
    return results


def reconstruct_model(project, parts, run, interior=None, runner=None, threads=1, release_parts=False):
    """Workflow II on segmented components: per component mesh -> holes, then merge -> simplify ->
    camera -> evaluation (when finish.truth is set). Returns a ModelResult.

    runner: None runs the component tasks here, one after another; else a callable
    runner(tasks, parts, offset, run, interior, remainder=NAME) -> [ComponentResult] in the order of `tasks`
    ([(name, MeshSettings, HolesSettings)]), e.g. distributed.Runner (Dask).
    threads: without a runner, how many component tasks run at once here (run_components).
    release_parts: the caller no longer needs `parts`: once the components are meshed and the
    stations' views taken from them, the dict is emptied (the scan's points freed before the merge
    and seams steps; not when finish.truth evaluates against them)."""
    finish = FinishSettings.parse(project.get("finish"))
    offset = np.asarray(project["offset"], dtype=np.float64)
    out = ModelResult(components=[])
    report = out.report
    report["meshes"], report["holes"] = {}, {}
    warning = remainder_left_out(project, parts)
    if warning:
        report.setdefault("warnings", []).append(warning)
        if run._log is not None:
            run._log("reconstruct: warning: " + warning)
    tasks = [(n, ms, hs) for n, ms, hs in component_settings(project) if parts.get(n) is not None and len(parts[n])]
    if runner is None:
        out.components = run_components(tasks, parts, offset, run, interior, project["remainder"], threads)
    else:
        out.components = runner(tasks, parts, offset, run, interior, remainder=project["remainder"])
    for c in out.components:
        report["meshes"][c.name], report["holes"][c.name] = c.report["mesh"], c.report["holes"]
    if not out.components:
        return out
    views = None
    if SeamsSettings.parse(project.get("seams")).enabled and runner is None:
        # in memory the stations' views are taken while the merge runs (its native weld releases the
        # GIL); out of core each part would be read back during the merge, so they wait for the seams step
        from concurrent.futures import ThreadPoolExecutor

        with ThreadPoolExecutor(max_workers=1, thread_name_prefix="station-views") as pool:
            views = pool.submit(station_views, parts)
            t0 = time.perf_counter()
            pieces = out.pieces()
            out.model = _with_progress(run, "merge", lambda p: merge(pieces, finish, p))
            views = views.result()
        if release_parts and views is not None and not finish.truth:
            parts.clear()  # nothing reads the scan's points from here on
    else:
        t0 = time.perf_counter()
        pieces = out.pieces()
        out.model = _with_progress(run, "merge", lambda p: merge(pieces, finish, p))
    topo = reconstruction.topology(out.model)
    loops = reconstruction.find_holes(out.model)
    report["model"] = {"triangles": len(out.model.faces), "vertices": len(out.model.vertices), "pieces": len(pieces),
                       "welded_vertices": out.model.report.get("welded_vertices"),
                       "boundary_edges": int(topo["boundary_edges"]), "nonmanifold_edges": int(topo["nonmanifold_edges"]),
                       "holes_left": len(loops)}
    run.step("merge", t0, sum(len(p.faces) for p in pieces), len(out.model.faces), counts="triangles",
             triangles=len(out.model.faces), nonmanifold_edges=int(topo["nonmanifold_edges"]), holes_left=len(loops))
    if SeamsSettings.parse(project.get("seams")).enabled:
        t0 = time.perf_counter()
        faces_in = len(out.model.faces)
        out.model, out.inserts, report["seams"] = _with_progress(run, "seams", lambda p: seams(
            out.model, project, parts, p, before={"boundary_edges": topo["boundary_edges"], "holes": len(loops)},
            views=views))
        after = report["seams"]["after"]
        report["model"].update(triangles=len(out.model.faces), vertices=len(out.model.vertices),
                               pieces=len(pieces) + len(out.inserts), boundary_edges=after["boundary_edges"],
                               nonmanifold_edges=after["nonmanifold_edges"], holes_left=after["holes"],
                               inserts={insert_name("model", k, key): {"kind": k, "triangles": len(m.faces),
                                                                       "area": round(float(mesh_area(m)), 4)}
                                        for k, key, m in out.inserts})
        run.step("seams", t0, faces_in, len(out.model.faces), counts="triangles", strips=report["seams"]["seams"]["strips"],
                 closed=report["seams"]["closed"], holes_left=after["holes"])
    report["model"]["zero_area_faces"] = reconstruction.zero_area_faces(out.model)
    if finish.simplify_faces > 0:
        t0 = time.perf_counter()
        out.web = _with_progress(run, "simplify", lambda p: simplify(out.model, finish, p))
        report["web"] = {"triangles": len(out.web.faces), "ratio": round(out.web.report["ratio"], 4)}
        run.step("simplify", t0, len(out.model.faces), len(out.web.faces), counts="triangles",
                 triangles=len(out.web.faces))
    if finish.camera:
        t0 = time.perf_counter()
        out.view = camera(out.model)
        report["camera"] = {"location": [round(float(x), 3) for x in out.view["location"]],
                            "direction": [round(float(x), 3) for x in out.view["direction"]],
                            "floor_z": round(out.view["floor_z"], 3)}
        run.step("camera", t0, 0, 1, counts="camera")
    if finish.truth:
        t0 = time.perf_counter()
        truth = read_patch(finish.truth, offset)
        figures = {}
        for c in out.components:
            scan = parts[c.name].positions
            figures[c.name] = _with_progress(run, "evaluate " + c.name, lambda p: evaluate(
                [c.mesh] + [i for _, _, i in c.holes.inserts], truth, finish.tau, scan=scan, progress=p))
        scan = np.concatenate([p.positions for p in parts.values() if len(p)])
        figures["model"] = _with_progress(run, "evaluate model", lambda p: evaluate(
            out.model, truth, finish.tau, scan=scan, samples=300000, progress=p))
        for k, key, m in out.inserts:  # an insert that hides scanned surface or floats off the truth shows here
            figures[insert_name("model", k, key)] = _with_progress(run, "evaluate model " + k, lambda p: evaluate(
                m, truth, finish.tau, samples=50000, progress=p))
        report["evaluation"] = {"truth": finish.truth, "tau": finish.tau, "figures": figures}
        run.step("evaluate", t0, len(out.components) + 1, len(figures), counts="meshes",
                 fscore=figures["model"].get("fscore"))
    return out


def mesh_area(mesh):
    """Surface area of a Mesh (m^2)."""
    v, f = mesh.vertices.astype(np.float64), mesh.faces
    return 0.5 * np.linalg.norm(np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]), axis=1).sum() if len(f) else 0.0


def insert_name(component, kind, key):
    """The name of an insert's object and report entry: <component>-<kind>[-<key>]."""
    return "%s-%s%s" % (component, kind, "-" + key if key else "")


# --- outputs ------------------------------------------------------------------------------------

def write_outputs(result, out_dir, name, run, glb=True, project=None):
    """DIR/NAME_model.ply (the full-resolution coloured model), DIR/NAME.glb (the web model, or
    the model when there is none) and, when the project's finish asks (finish.web), the
    walkthrough site DIR/web/ with the project's annotations; returns {"model_ply", "glb", "site"}."""
    from .gltf import write_glb

    os.makedirs(out_dir, exist_ok=True)
    paths = {}
    if result.model is None:
        return paths
    t0 = time.perf_counter()
    paths["model_ply"] = os.path.join(out_dir, name + "_model.ply")
    cloud_io.write(paths["model_ply"], result.model.to_cloud())
    if glb:
        paths["glb"] = os.path.join(out_dir, name + ".glb")
        write_glb(paths["glb"], result.web if result.web is not None else result.model)
    run.step("export", t0, len(result.model.faces), sum(os.path.getsize(p) for p in paths.values()),
             counts="triangles in, bytes out")
    finish = FinishSettings.parse(project.get("finish")) if project is not None else None
    if finish is not None and finish.web:
        from .website import write_site

        web, texture = result.web, None
        if web is not None and finish.texture > 0 and result.model.colors is not None:
            from .texture_bake import AtlasFull, site_texture

            t0 = time.perf_counter()
            try:
                web, texture, baked = _with_progress(run, "web texture", lambda p: site_texture(
                    result.web, result.model, finish.texture, progress=p))
                run.step("web texture", t0, len(result.web.faces), baked["texels"],
                         counts="triangles in, texels out", image_bytes=baked["image_bytes"])
            except AtlasFull as exc:  # the site still comes, with vertex colours: said in the report
                run.step("web texture", t0, len(result.web.faces), 0, counts="triangles in, texels out",
                         skipped=str(exc))
        t0 = time.perf_counter()
        paths["site"] = os.path.join(out_dir, "web")
        site = _with_progress(run, "web site", lambda p: write_site(
            paths["site"], result.model, web, camera=None if result.view is None else dict(result.view),
            annotations=project.get("annotations") or [], title=project.get("name") or name, texture=texture,
            progress=p))
        run.step("web", t0, len(result.model.faces), int(site.get("bytes", 0)), counts="triangles in, bytes out")
    return paths


def write_report(path, report):
    """report.json, strict JSON (NaN as null) written to a temporary file renamed into place."""
    from . import safe_write

    safe_write.write_json(path, report, indent=1)
    return path


def workflow_one(project, run):
    """Workflow I in memory: (parts {name: PointCloud}, points read, planes report, interior point)."""
    clouds = read_scans(project, run)
    matrices = pose(project, clouds, run)
    _, plane_report = planes(project, clouds, run)
    interior = interior_point(clouds, matrices)
    n_points = sum(len(c) for c in clouds)
    parts = segment(project, clouds, run) if project["components"] else {}
    return parts, n_points, plane_report, interior


class _InProcess:
    workflow_one = staticmethod(workflow_one)


def reconstruct(project, out_dir, run, name=None, runner=None, threads=1):
    """Workflows I and II without Blender: writes DIR/NAME_model.ply, DIR/NAME.glb and DIR/report.json
    (the schema of the Blender run's report). Returns the report.

    runner: None (all in this process, in memory) or a distributed.Runner: its workflow_one (a
    streaming import + segment when it is out of core) and its component tasks (on Dask).
    threads: without a runner, component tasks run at once in this process (run_components)."""
    name = name or project["name"]
    parts, n_points, plane_report, interior = (runner or _InProcess).workflow_one(project, run)
    report = dict(project=project.get("path"), name=name, points=n_points, steps=run.steps,
                  components={k: len(v) for k, v in parts.items()}, planes=plane_report)
    if runner is not None:
        report.update(runner.report())
    if wants_model(project) and parts:
        result = reconstruct_model(project, parts, run, interior=interior, runner=runner, threads=threads,
                                   release_parts=True)
        report.update(result.report)
        report.update(write_outputs(result, out_dir, name, run, project=project))
    report["process_peak_mb"] = run.meter.process_peak_mb()
    write_report(os.path.join(out_dir, "report.json"), report)
    return report
