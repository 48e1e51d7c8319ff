"""Where Workflow II's component tasks run (bpy-free): this process, a local Dask cluster, or an
existing Dask cluster (Debian's python3-distributed), with data through a shared folder.

    runner = Runner(out_dir, workers=2)                  # or scheduler="tcp://host:8786", memory=4e9
    with runner:
        report = workflow.reconstruct(project, out_dir, run, runner=runner)

A Runner streams Workflow I out of core (outofcore.stream_workflow_one: every component in its own
spill file, binary PLY, in the work folder), then runs one task per component (workflow.component_task:
mesh -> holes). On Dask a task gets the path of its component's file and writes its mesh and inserts
as PLY files beside it; only paths and small reports go through the scheduler, never arrays. The
results are read back and merged in project order, so the model does not depend on which worker
finished first: one process, a local cluster and a remote cluster give the same model.

Every worker must see the work folder at the same path (a shared or network file system:
docs/scale-out.md) and import the same Reliquary (PYTHONPATH). A worker should run one task at a time
(`--nthreads 1`): the native code already uses every core, and each task's peak memory is then its
own process's.
"""
import os
import pickle
import shutil
import signal
import socket
import time
import zlib

import numpy as np

from .outofcore import SpilledCloud, read_local, spilled, stream_workflow_one, write_local
from .settings import ScaleSettings


def parse_memory(text):
    """'4GB', '512 MiB', '3e9' -> bytes (int); ValueError saying what was expected."""
    units = {"": 1, "b": 1, "k": 1e3, "kb": 1e3, "m": 1e6, "mb": 1e6, "g": 1e9, "gb": 1e9, "t": 1e12, "tb": 1e12,
             "kib": 2 ** 10, "mib": 2 ** 20, "gib": 2 ** 30, "tib": 2 ** 40}
    s = str(text).strip().lower().replace(" ", "")
    i = len(s)
    while i and not (s[i - 1].isdigit() or s[i - 1] == "."):
        i -= 1
    try:
        value = float(s[:i]) * units[s[i:]]
    except (ValueError, KeyError):
        raise ValueError("memory: expected a size like 4GB, 512MiB or 3e9 (bytes), got %r" % (text,)) from None
    if not value >= 64e6 or value != value:
        raise ValueError("memory: expected at least 64MB, got %r" % (text,))
    return int(value)


def _task_name(name):
    """A file-name-safe, unique-enough stem for a component (names may hold any character)."""
    safe = "".join(ch if ch.isalnum() or ch in "-_." else "_" for ch in name)[:60]
    return "%s-%08x" % (safe, zlib.crc32(name.encode("utf-8", "surrogatepass"))) if safe != name else safe


def _write_mesh(path, m):
    write_local(path, m.to_cloud())


def _read_mesh(path, offset, report):
    from .reconstruction import Mesh

    c = read_local(path, offset)
    faces = c.faces if c.faces is not None else np.zeros((0, 3), np.int32)
    return Mesh(c.positions, faces, offset, c.colors, report)


def run_component(path, count, name, mesh_settings, holes_settings, offset, interior, out_prefix, remainder=False):
    """The Dask task: one component from its spill file to mesh + insert files (out_prefix*.ply).

    Returns only small JSON-ready data: file paths, the component's reports, its step entries and
    where and how it ran (worker, time, peak memory of the worker process during the task)."""
    from .workflow import Run, component_task

    if not os.path.isfile(path):
        raise FileNotFoundError("worker %s cannot read %s: the work folder must be shared by every worker "
                                "at the same path (--shared)" % (socket.gethostname(), path))
    t0 = time.perf_counter()
    run = Run()
    offset = np.asarray(offset, dtype=np.float64)
    cloud = SpilledCloud(path, count, offset).load()
    c = component_task(name, cloud, mesh_settings, holes_settings, offset, run,
                       None if interior is None else np.asarray(interior, dtype=np.float64), remainder=remainder)
    del cloud
    _write_mesh(out_prefix + ".mesh.ply", c.mesh)
    inserts = []
    for i, (kind, key, m) in enumerate(c.holes.inserts):
        p = "%s.insert%03d.ply" % (out_prefix, i)
        if len(m.faces):
            _write_mesh(p, m)
        inserts.append((kind, key, p if len(m.faces) else None, m.report))
    with open(out_prefix + ".holes.pkl.partial", "wb") as f:
        pickle.dump(c.holes.found, f, protocol=pickle.HIGHEST_PROTOCOL)
    os.replace(out_prefix + ".holes.pkl.partial", out_prefix + ".holes.pkl")
    worker = _worker()
    return dict(name=name, points=c.points, mesh=out_prefix + ".mesh.ply", mesh_report=c.mesh.report,
                inserts=inserts, holes=out_prefix + ".holes.pkl", report=c.report, steps=run.steps,
                task=dict(task=name, worker=worker, host=socket.gethostname(), pid=os.getpid(),
                          time_s=round(time.perf_counter() - t0, 3), peak_mb=run.meter.process_peak_mb(),
                          points=c.points))


def timed_task(label, fn, *args, meter=None):
    """A Dask task running fn(*args) (a tile wave's function): its result and where and how it ran.
    meter: this process's StepMeter when it has one (one meter per process: a second one's peak
    reset would hide the peak from the first); else one is made for the task."""
    from .measure import StepMeter

    own = meter is None
    meter = StepMeter() if own else meter
    if not own:
        meter.take()  # the peak from here on is the task's
    t0 = time.perf_counter()
    result = fn(*args)
    peak = meter.process_peak_mb() if own else meter.take().get("peak_mb")
    return dict(result=result, task=dict(task=label, worker=_worker(), host=socket.gethostname(), pid=os.getpid(),
                                         time_s=round(time.perf_counter() - t0, 3), peak_mb=peak))


def _worker():
    try:
        from distributed import get_worker

        return get_worker().address
    except (ImportError, ValueError):
        return "process"


def _component_result(r, offset):
    """A task's files read back as a workflow.ComponentResult."""
    from .reconstruction import empty_mesh
    from .workflow import ComponentResult, HolesResult

    with open(r["holes"], "rb") as f:
        found = pickle.load(f)
    inserts = [(kind, key, _read_mesh(p, offset, rep) if p else empty_mesh(offset, rep))
               for kind, key, p, rep in r["inserts"]]
    return ComponentResult(r["name"], r["points"], _read_mesh(r["mesh"], offset, r["mesh_report"]),
                           HolesResult(found, inserts), r["report"])


class Runner:
    """Runs Workflow I out of core and the component tasks here or on Dask (see the module doc).

    settings: a ScaleSettings (or a dict of its keys): workers (0: this process; N: a local cluster of
    N worker processes), scheduler (an existing cluster's address, tcp://HOST:PORT), memory (bytes per
    process; a local cluster's worker memory limit), shared (the folder the workers read and write;
    default OUT/work), chunk_points (rows read at a time). Use as a context manager: the local
    cluster and the work folder are removed when it closes.
    """

    def __init__(self, out_dir, settings=None, log=None):
        self.settings = s = ScaleSettings.parse(settings)
        self.memory = parse_memory(s.memory) if s.memory else None
        base = os.path.abspath(s.shared) if s.shared else os.path.join(os.path.abspath(out_dir), "work")
        self.base = base
        self.work = os.path.join(base, "run-%s-%d-%d" % (socket.gethostname(), os.getpid(), int(time.time())))
        self.log = log or (lambda text: None)
        self.client = self.cluster = None
        self.tasks = []

    @property
    def kind(self):
        s = self.settings
        return "scheduler" if s.scheduler else "local cluster" if s.workers else "process"

    def __enter__(self):
        try:
            self._open()
        except BaseException:  # Ctrl-C while the cluster starts: nothing left behind
            self.close()
            raise
        return self

    def _open(self):
        os.makedirs(self.work, exist_ok=True)
        s = self.settings
        if s.scheduler or s.workers:
            from distributed import Client, LocalCluster

            if s.scheduler:
                self.client = Client(s.scheduler, timeout=30)
            else:
                # the workers inherit an ignored SIGINT: Ctrl-C in the terminal reaches the whole process
                # group, and this process (not each worker, with a traceback) cancels and closes them
                try:
                    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
                except ValueError:  # not the main thread
                    previous = None
                try:
                    self.cluster = LocalCluster(n_workers=s.workers, threads_per_worker=1, processes=True,
                                                memory_limit=self.memory or "auto", dashboard_address=None,
                                                host="127.0.0.1")
                finally:
                    if previous is not None:
                        signal.signal(signal.SIGINT, previous)
                self.client = Client(self.cluster)
            self.log("reconstruct: Dask %s at %s, workers %s" % (self.kind, self.client.scheduler.address,
                                                                  ", ".join(self.workers())))

    def __exit__(self, *exc):
        self.close()
        return False

    def close(self):
        if self.client is not None:
            self.client.close()
            self.client = None
        if self.cluster is not None:
            self.cluster.close()
            self.cluster = None
        shutil.rmtree(self.work, ignore_errors=True)
        try:
            os.rmdir(self.base)  # only when no other run uses it
        except OSError:
            pass

    def workers(self):
        if self.client is None:
            return []
        return sorted(self.client.scheduler_info()["workers"])

    def report(self):
        """What report.json says of where the run ran: runner, workers, tasks (filled as they end)."""
        return dict(runner=dict(kind=self.kind, scheduler=self.settings.scheduler or (
            self.client.scheduler.address if self.client is not None else None), memory_bytes=self.memory,
            work=self.work), workers=self.workers(), tasks=self.tasks)

    # --- Workflow I ---
    def workflow_one(self, project, run):
        return stream_workflow_one(project, run, os.path.join(self.work, "parts"),
                                   chunk_points=self.settings.chunk_points)

    # --- Workflow II's component tasks (workflow.reconstruct_model's runner) ---
    def tile_points(self):
        """Scan points above which a component is meshed as tiles (None: never)."""
        from .tiles import points_per_task

        if self.settings.tile_points:
            return self.settings.tile_points
        if not self.memory:
            return None
        threads = self.settings.threads if self.client is None else 1  # tasks at once in this process
        return points_per_task(self.memory / threads)

    def __call__(self, tasks, parts, offset, run, interior, remainder=None):
        from .workflow import run_components

        self.remainder = remainder  # the project's remainder component (no automatic plane fill)
        limit = self.tile_points()
        big = [t[0] for t in tasks if limit and len(parts[t[0]]) > limit and isinstance(parts[t[0]], SpilledCloud)]
        big = [t for t in tasks if t[0] in big]
        rest = [t for t in tasks if t not in big]
        if self.client is not None and rest:  # on Dask: the whole components first, the tiles queue behind
            submitted = self._submit(rest, parts, offset, interior)
        try:
            done = {t[0]: self._tiled(t, parts[t[0]], offset, run, interior, limit) for t in big}
        except BaseException:
            if self.client is not None and rest:
                self.client.cancel(submitted, force=True)
            raise
        if self.client is None:  # this process: one component in memory at a time (--threads N: N at once)
            first = len(run.steps)
            for c in run_components(rest, parts, offset, run, interior, self.remainder, self.settings.threads,
                                    load=spilled):
                mine = [e for e in run.steps[first:] if e["step"] in ("mesh " + c.name, "holes " + c.name)]
                self.tasks.append(dict(task=c.name, worker="process", host=socket.gethostname(), pid=os.getpid(),
                                       time_s=round(sum(e["time_s"] for e in mine), 3),
                                       peak_mb=max(e.get("peak_mb", 0) for e in mine), points=c.points))
                done[c.name] = c
        elif rest:
            done.update(zip([t[0] for t in rest], self._collect(rest, submitted, offset, run)))
        return [done[name] for name, _, _ in tasks]

    def _map(self, label, fn, arglists, run):
        """[fn(*args)] for each args, here or as Dask tasks (timed_task), in order; task entries kept."""
        labels = ["%s %d" % (label, i) for i in range(len(arglists))]
        if self.client is None:
            out = [timed_task(lb, fn, *a, meter=run.meter) for lb, a in zip(labels, arglists)]
        else:
            futures = [self.client.submit(timed_task, lb, fn, *a, key="reliquary-%s-%s" % (
                _task_name(lb).replace(" ", "_"), os.urandom(4).hex()), pure=False, priority=1)  # the critical path
                for lb, a in zip(labels, arglists)]
            got = self._gather(futures, labels, run, label)
            out = [got[lb] for lb in labels]
        self.tasks.extend(r["task"] for r in out)
        return [r["result"] for r in out]

    def _tiled(self, task, part, offset, run, interior, limit):
        """A component bigger than one task's budget: split, sampled and meshed as tiles (tiles.py),
        stitched, then its holes here (on the stitched mesh and the tiles' samples)."""
        from .pipeline import concatenate
        from .tiles import mesh_tile, plan_tiles, sample_tile, split_tiles, stitch
        from .workflow import component_task

        name, ms, hs = task
        off = [float(x) for x in offset]
        folder = os.path.join(self.work, "tiles", _task_name(name))
        t0 = time.perf_counter()
        plan = plan_tiles(part, limit, ms, self.settings.chunk_points)
        tiles = split_tiles(part, plan, folder, self.settings.chunk_points)
        inner = None if interior is None else [float(x) for x in interior]
        w1 = self._map("%s sample tile" % name, sample_tile, [
            (t.path, len(t), off, plan, i, ms.to_dict(), os.path.join(folder, "sample%03d.ply" % i))
            for i, t in enumerate(tiles)], run)
        samples = [r["path"] for r in w1]
        w2 = self._map("%s mesh tile" % name, mesh_tile, [
            (t.path, len(t), off, plan, i, samples, ms.to_dict(), inner, os.path.join(folder, "mesh%03d.ply" % i))
            for i, t in enumerate(tiles)], run)
        offset = np.asarray(offset, dtype=np.float64)
        mesh = stitch([_read_mesh(r["path"], offset, {}) for r in w2], offset, sum(r["points"] for r in w1), w2)
        run.step("mesh " + name, t0, len(part), mesh.report["points_sampled"], triangles=len(mesh.faces),
                 tiles=len(tiles), margin=round(plan["margin"], 4))
        cloud = concatenate([read_local(p, offset) for p in samples], offset)  # what the fills see
        return component_task(name, cloud, ms, hs, offset, run, interior, meshed=mesh, remainder=name == self.remainder)

    def _gather(self, futures, labels, run, label):
        """{label: result} of Dask futures as they end; Ctrl-C or a failed task cancels them all."""
        from .errors import Cancelled

        results = {}
        shown = run.progress(label + " on Dask")
        progress = shown.__enter__() if shown is not None else None
        try:
            while len(results) < len(futures):
                for fut, lb in zip(futures, labels):
                    if lb in results or not fut.done():
                        continue
                    r = fut.result()  # a task's error is raised here, with its message
                    results[lb] = r
                    t = r["task"]
                    self.log("reconstruct: %-16s %8.2fs  on %s, %7.0f MB peak (%d/%d)" % (
                        "task " + lb, t["time_s"], t["worker"], t["peak_mb"] or 0, len(results), len(futures)))
                if progress is not None and progress(len(results) / len(futures)) is False:
                    raise Cancelled("cancelled")
                if len(results) < len(futures):
                    time.sleep(0.1)
        except BaseException:
            self.client.cancel(futures, force=True)
            raise
        finally:
            if shown is not None:
                shown.__exit__(None, None, None)
        return results

    def _submit(self, tasks, parts, offset, interior):
        """One run_component future per task (its spill file's path, never its points)."""
        os.makedirs(os.path.join(self.work, "meshes"), exist_ok=True)
        futures = []
        for i, (name, ms, hs) in enumerate(tasks):
            part = parts[name]
            if not isinstance(part, SpilledCloud):  # in memory (a caller's parts): spill it first
                path = os.path.join(self.work, "parts", "task%03d.ply" % i)
                os.makedirs(os.path.dirname(path), exist_ok=True)
                write_local(path, part)
                part = SpilledCloud(path, len(part), offset)
            prefix = os.path.join(self.work, "meshes", "%03d-%s" % (i, _task_name(name)))
            futures.append(self.client.submit(
                run_component, part.path, len(part), name, ms.to_dict(), hs.to_dict(), [float(x) for x in offset],
                None if interior is None else [float(x) for x in interior], prefix, name == self.remainder,
                key="reliquary-component-%03d-%s-%s" % (i, _task_name(name), os.urandom(4).hex()), pure=False))
        self._t0 = time.perf_counter()
        return futures

    def _collect(self, tasks, futures, offset, run):
        """The tasks' results read back as ComponentResults, in the order of `tasks`."""
        results = self._gather(futures, [name for name, _, _ in tasks], run, "components")
        out = []
        for name, _, _ in tasks:  # project order, whatever order they finished in
            r = results[name]
            self.tasks.append(r["task"])
            run.steps.extend(dict(e, worker=r["task"]["worker"]) for e in r["steps"])
            out.append(_component_result(r, np.asarray(offset, dtype=np.float64)))
        self.log("reconstruct: %d component tasks on %d workers in %.2fs" % (
            len(tasks), len(self.workers()), time.perf_counter() - self._t0))
        return out
