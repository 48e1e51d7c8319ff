"""Out-of-core Workflow I (bpy-free): scans read in chunks, each point routed to its component's
spill file (binary PLY) on disk, so the whole scan is never in memory.

    parts, n, plane_report, interior = stream_workflow_one(project, run, work_dir)
    parts["roof"]            # a SpilledCloud: len() without reading; .load() -> PointCloud

Binary little-endian PLY scans (what `simulate` and the caches write) are read and parsed
`chunk_points` rows at a time by the native reader (`read_point_cloud_buffer`: each chunk is the
file's header with the chunk's row count, then the chunk's bytes), so every chunk is parsed exactly
as a whole-file read would parse it. E57 files are read one scan (setup) at a time; other formats
(.pts, .ptx, .xyz) one file at a time, since their rows have no fixed size.

The spill files hold the same points in the same order with the same attributes as
workflow.segment's in-memory components (pipeline.component_clouds): within a component the points
keep their scan order, scans follow in project order, station ids are renumbered into the joined
station list. Positions are the float32 positions local to the project's offset, as they are in
memory (a comment line names the offset): world coordinates in double would not give a position
near 0 back bit for bit (1e-9 + 512300 - 512300 is not 1e-9), and the same project must give the
same model in and out of core. Station positions in the comments are world coordinates.
"""
import contextlib
import os
import time

import numpy as np

from . import cloud as cloud_io
from . import native
from .cloud import PointCloud

_PLY_TYPES = {"char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "<i2", "int16": "<i2",
              "ushort": "<u2", "uint16": "<u2", "int": "<i4", "int32": "<i4", "uint": "<u4", "uint32": "<u4",
              "float": "<f4", "float32": "<f4", "double": "<f8", "float64": "<f8"}
HEADER_BYTES = 1 << 18  # room reserved for a spill file's header: count, properties, ~3 000 station comments


# --- chunked reading ----------------------------------------------------------------------------

class PlyLayout:
    """The header of a binary little-endian PLY whose first element is a vertex element of scalar
    properties (else `chunkable` is False): what a chunked read needs."""

    def __init__(self, path):
        self.path = path
        self.chunkable = False
        with open(path, "rb") as f:
            head = f.read(HEADER_BYTES + 4096)
        end = head.find(b"end_header\n")
        if not head.startswith(b"ply\n") or end < 0:
            return
        self.data_offset = end + len(b"end_header\n")
        lines = head[:end].decode("latin-1").split("\n")
        if "format binary_little_endian 1.0" not in [ln.strip() for ln in lines]:
            return
        elements = []  # [name, count, [(type, name)], [header lines]]
        pre = []
        for ln in lines:
            w = ln.split()
            if w and w[0] == "element":
                elements.append([w[1], int(w[2]), [], []])
            elif w and w[0] == "property" and elements:
                if w[1] == "list":
                    elements[-1][2].append(None)
                else:
                    elements[-1][2].append((w[1], w[2]))
                elements[-1][3].append(ln)
            elif not elements and w:
                pre.append(ln)
        if not elements or elements[0][0] != "vertex" or None in elements[0][2]:
            return
        if any(t not in _PLY_TYPES for t, _ in elements[0][2]):
            return
        self.rows = elements[0][1]
        self.dtype = np.dtype([(n, _PLY_TYPES[t]) for t, n in elements[0][2]])
        self.stride = self.dtype.itemsize
        if os.path.getsize(path) < self.data_offset + self.rows * self.stride:
            return  # truncated: the whole-file read names the problem
        self._pre, self._props = pre, elements[0][3]
        self.chunkable = True

    def header(self, rows):
        """The file's header for a vertex element of `rows` rows (and no other element)."""
        text = "\n".join(self._pre + ["element vertex %d" % rows] + self._props + ["end_header", ""])
        return text.encode("latin-1")

    def vertices(self):
        """The vertex rows as a read-only memory map (a structured array; for a few rows by index)."""
        return np.memmap(self.path, dtype=self.dtype, mode="r", offset=self.data_offset, shape=(self.rows,))

    def read_rows(self, f, r0, r1):
        """Rows [r0, r1) as bytes, read from the open file f (plain reads, not the memory map: mapped
        pages would count in this process's resident memory until the kernel drops them)."""
        f.seek(self.data_offset + r0 * self.stride)
        data = f.read((r1 - r0) * self.stride)
        if len(data) != (r1 - r0) * self.stride:
            raise ValueError("%s: the file ended inside row %d" % (self.path, r0 + len(data) // self.stride))
        return data


def scan_rows(path):
    """The number of points a scan has when it can be told without reading it (chunked PLY), else None."""
    layout = PlyLayout(path)
    return layout.rows if layout.chunkable else None


def read_chunks(path, offset, chunk_points, progress=None):
    """Yields (first row, PointCloud) chunks of a scan, local to `offset` (None: chosen as a whole read
    would choose it when the coordinates are small; from the first chunk otherwise), in file order."""
    nat = native.load()
    layout = PlyLayout(path)
    if not layout.chunkable:
        if path.lower().endswith(".e57"):
            from .e57 import describe

            for i in range(len(describe(path)["scans"])):
                c = cloud_io.read(path, offset=offset, scans=[i])
                offset = c.offset if offset is None else offset
                yield 0, c
            return
        yield 0, cloud_io.read(path, offset=offset, progress=progress)
        return
    name = os.path.basename(path)
    with open(path, "rb") as f:
        for r0 in range(0, max(layout.rows, 1), chunk_points):
            r1 = min(layout.rows, r0 + chunk_points)
            data = layout.header(r1 - r0) + layout.read_rows(f, r0, r1)
            c = PointCloud(**nat.read_point_cloud_buffer(data, name, offset=offset))
            del data
            offset = c.offset if offset is None else offset
            yield r0, c
            if progress is not None and progress(r1 / max(layout.rows, 1)) is False:
                from .errors import Cancelled

                raise Cancelled("cancelled")


def rows_at(path, index, offset):
    """The points at sorted row `index` of a scan, as a PointCloud local to `offset` (for the preview
    rows a manual selection refers to)."""
    layout = PlyLayout(path)
    if not layout.chunkable:
        return cloud_io.read(path, offset=offset).subset(np.asarray(index))
    data = layout.header(len(index)) + layout.vertices()[np.asarray(index)].tobytes()
    return PointCloud(**native.load().read_point_cloud_buffer(data, os.path.basename(path), offset=offset))


# --- spill files --------------------------------------------------------------------------------

class SpillWriter:
    """One component's spill file, appended chunk by chunk: a binary PLY whose header (point count,
    station comments) is written when it is closed, in room reserved at the start. Written to
    PATH.partial and renamed when closed."""

    def __init__(self, path, offset):
        self.path = path
        self.offset = np.asarray(offset, dtype=np.float64)
        self.count = 0
        self.stations = []
        self.fields = None
        self._f = open(path + ".partial", "wb")
        self._f.write(b"\0" * HEADER_BYTES)

    def _layout(self, c):
        f = [(a, "<f4") for a in "xyz"]
        if c.colors is not None:
            f += [("red", "u1"), ("green", "u1"), ("blue", "u1")]
        if c.intensity is not None:
            f.append(("intensity", "<f4"))
        if c.station is not None:
            f.append(("station", "<i4"))
        f += [(k, "<i4") for k in sorted(c.labels)]
        return f

    def append(self, c, station_base):
        """Appends the points of `c` (world frame, local to the offset); its station ids are moved by
        station_base (the stations of earlier scans in this component)."""
        fields = self._layout(c)
        if self.fields is None:
            self.fields = fields
        elif fields != self.fields:
            raise ValueError("out-of-core segment: scans with different attributes (%s, then %s) cannot share a "
                             "component file; convert them to one format first" % (
                                 ",".join(n for n, _ in self.fields), ",".join(n for n, _ in fields)))
        n = len(c)
        if n == 0:
            return
        rec = np.empty(n, dtype=np.dtype(self.fields))
        for i, a in enumerate("xyz"):
            rec[a] = c.positions[:, i]
        if c.colors is not None:
            for i, a in enumerate(("red", "green", "blue")):
                rec[a] = c.colors[:, i]
        if c.intensity is not None:
            rec["intensity"] = c.intensity
        if c.station is not None:
            rec["station"] = np.asarray(c.station, dtype=np.int32) + station_base
        for k in c.labels:
            rec[k] = c.labels[k]
        rec.tofile(self._f)
        self.count += n

    def close(self):
        """Writes the header into its reserved room and renames the file into place."""
        t = {"<f8": "double", "<f4": "float", "u1": "uchar", "<i4": "int"}
        lines = ["ply", "format binary_little_endian 1.0", "comment written by Reliquary (out-of-core spill)",
                 "comment positions local to offset %r %r %r" % tuple(float(v) for v in self.offset)]
        for i, s in enumerate(self.stations):
            if s.get("position") is not None:
                lines.append("comment station %d %.6f %.6f %.6f" % ((i,) + tuple(float(v) for v in s["position"])))
        for i, s in enumerate(self.stations):
            if s.get("name"):
                lines.append("comment station_name %d %s" % (i, s["name"].replace("\n", " ").replace("\r", " ")))
        lines.append("element vertex %d" % self.count)
        lines += ["property %s %s" % (t[d], n) for n, d in (self.fields or [(a, "<f4") for a in "xyz"])]
        head = "\n".join(lines).encode("utf-8")
        pad = HEADER_BYTES - len(head) - len(b"\nend_header\n") - len(b"\ncomment ")
        if pad < 0:
            raise ValueError("out-of-core segment: %d stations do not fit a spill file's header" % len(self.stations))
        head += b"\ncomment " + b" " * pad + b"\nend_header\n"
        self._f.seek(0)
        self._f.write(head)
        self._f.close()
        os.replace(self.path + ".partial", self.path)

    def abort(self):
        self._f.close()
        try:
            os.remove(self.path + ".partial")
        except OSError:
            pass


@contextlib.contextmanager
def spill_files(paths, offset):
    """SpillWriters for `paths`, closed (renamed into place) when the block ends, or all removed
    when it raises."""
    writers = [SpillWriter(p, offset) for p in paths]
    try:
        yield writers
        for w in writers:
            w.close()
    except BaseException:
        for w in writers:
            w.abort()
        raise


class SpilledCloud:
    """A component whose points are in a spill file: len() is known, the points are read on demand."""

    def __init__(self, path, count, offset):
        self.path, self.count, self.offset = path, int(count), np.asarray(offset, dtype=np.float64)

    def __len__(self):
        return self.count

    def load(self):
        return read_local(self.path, self.offset)

    @property
    def positions(self):  # what the evaluation step reads of a component
        return self.load().positions


def read_local(path, offset):
    """A PLY whose positions are stored local to `offset` (spill and task files), as a PointCloud
    local to it: the float32 positions bit for bit."""
    c = cloud_io.read(path, offset=np.zeros(3))
    c.offset = np.asarray(offset, dtype=np.float64).copy()
    return c


def write_local(path, cloud):
    """Writes a PointCloud (or Mesh.to_cloud()) with its positions local to its offset (read_local)."""
    from dataclasses import replace

    cloud_io.write(path, replace(cloud, offset=np.zeros(3)), double_precision=False)


def spilled(part):
    """The PointCloud of a component, read from its spill file when it is one."""
    return part.load() if isinstance(part, SpilledCloud) else part


# --- Workflow I as a stream ---------------------------------------------------------------------

def _scan_bounds(path, offset, chunk_points):
    """(points, min, max, offset) of a scan's local float32 positions, in one streaming pass: from the
    raw rows of a chunked PLY (rows with a NaN or inf coordinate left out, as the reader drops them;
    rounding is monotone, so min(float32(x - o)) = float32(min(x) - o)), else by reading it in chunks.
    offset None: 0 when a chunked PLY's coordinates are all within the reader's 1 km auto-offset limit
    (as a whole-file read chooses), else the first chunk's."""
    layout = PlyLayout(path)
    n, lo, hi = 0, np.full(3, np.inf), np.full(3, -np.inf)
    if layout.chunkable:
        with open(path, "rb") as f:
            for r0 in range(0, layout.rows, chunk_points):
                sub = np.frombuffer(layout.read_rows(f, r0, min(layout.rows, r0 + chunk_points)), dtype=layout.dtype)
                xyz = np.stack([np.asarray(sub[a], dtype=np.float64) for a in "xyz"], axis=1)
                del sub
                xyz = xyz[np.isfinite(xyz).all(axis=1)]
                if len(xyz):
                    lo, hi = np.minimum(lo, xyz.min(axis=0)), np.maximum(hi, xyz.max(axis=0))
                n += len(xyz)
        if offset is None and (n == 0 or max(np.abs(lo).max(), np.abs(hi).max()) <= 1000.0):
            offset = np.zeros(3)
        if offset is not None:
            if n:
                lo, hi = (lo - offset).astype(np.float32), (hi - offset).astype(np.float32)
            return n, lo, hi, offset
        n, lo, hi = 0, np.full(3, np.inf), np.full(3, -np.inf)
    for _, c in read_chunks(path, offset, chunk_points):
        offset = c.offset if offset is None else offset
        if len(c):
            b = native.load().bounds(c.positions)
            lo, hi = np.minimum(lo, b["min"]), np.maximum(hi, b["max"])
        n += len(c)
    return n, lo, hi, offset


def _centre(boxes, matrices):
    """scans_centre over per-scan (min, max) boxes instead of clouds."""
    from .project import scans_centre

    fake = []
    for lo, hi in boxes:
        fake.append(PointCloud(positions=np.array([lo, hi], dtype=np.float32)))
    return scans_centre(fake, matrices)


def stream_workflow_one(project, run, work_dir, chunk_points=2_000_000):
    """Workflow I out of core: (parts {name: SpilledCloud}, points read, planes report, interior).

    The same steps and report entries as workflow.read_scans/pose/planes/segment, but the scans are
    read twice in chunks (bounds, then segment) and the components go to work_dir/NAME.ply.
    """
    from .pipeline import component_clouds, segment_cloud
    from .preview import preview_indices
    from .project import plane_matrices
    from .workflow import _with_progress

    os.makedirs(work_dir, exist_ok=True)
    scans = project["scans"]
    for s in scans:
        if not os.path.isfile(s["path"]):
            raise ValueError("project scan %s: no such file" % s["path"])
    offset = np.asarray(project["offset"], dtype=np.float64) if any(project["offset"]) else None
    t0 = time.perf_counter()
    # pass 1: offset, counts, bounds (chunked PLY: from the raw rows, no parse)
    counts, boxes = [], []
    for s in scans:
        n, lo, hi, offset = _scan_bounds(s["path"], offset, chunk_points)
        counts.append(n)
        boxes.append((lo, hi))
    project["offset"] = [float(x) for x in offset]
    total = sum(counts)
    run.step("import", t0, total, total, scans={s["path"]: n for s, n in zip(scans, counts)}, out_of_core=True)
    # pose: the project's matrices, or the in-memory run's pose (pose.py: upright levels from the
    # stations or the horizontal surfaces) of an every-k-th subsample (not the whole scan)
    t0 = time.perf_counter()
    extra = {}
    if project["pose"] != "none" and not any("matrix" in s for s in scans):
        from .pose import pose_matrices

        step = max(1, total // 4_000_000)
        subs = []
        for s in scans:
            kept, stations = [], []
            for _, c in read_chunks(s["path"], offset, chunk_points):  # one chunk in memory at a time
                kept.append(c.positions[::step].copy())
                stations = stations or list(c.stations or [])
            subs.append(cloud_io.PointCloud(positions=np.concatenate(kept or [np.zeros((0, 3), np.float32)]),
                                            offset=offset, stations=stations))
        matrices, rep = pose_matrices(subs, [np.eye(4)] * len(subs), mode=project["pose"])
        project["scans"] = scans = [dict(s, matrix=m.tolist()) for s, m in zip(scans, matrices)]
        extra = {k: rep[k] for k in ("source", "vertical", "tilt_before_deg", "tilt_deg", "warning") if k in rep}
        del subs
    run.step("pose", t0, total, total, pose=project["pose"], **extra)
    matrices = [np.asarray(s.get("matrix", np.eye(4)), dtype=np.float64) for s in scans]
    # planes, oriented to the centre of the scans' bounds (as workflow.planes)
    t0 = time.perf_counter()
    centre = _centre([b for b, n in zip(boxes, counts) if n], [m for m, n in zip(matrices, counts) if n])
    plane_mats, fits = plane_matrices(project, scan_centre=centre)
    plane_report = {n: {"rms": float(f["rms"]), "landmarks": len(f["residuals"]), "method": f["method"]}
                    for n, f in fits.items()}
    run.step("planes", t0, sum(len(v) for v in project["landmarks"].values()), len(plane_mats), planes=plane_report,
             counts="landmarks in, planes out")
    if not project["components"]:
        return {}, total, plane_report, centre
    # pass 2: segment chunk by chunk, each point to its component's spill file
    t0 = time.perf_counter()
    specs = [dict(c) for c in project["components"]]
    names = [project["remainder"]] + [c["name"] for c in specs]
    with spill_files([os.path.join(work_dir, "part%03d.ply" % k) for k in range(len(names))], offset) as writers:
        for i, (s, m) in enumerate(zip(scans, matrices)):
            manual = {}
            for comp in specs:
                sel = comp.get("manual", {}).get("selection", {}).get(s["name"])
                if sel is not None:
                    index = preview_indices(counts[i], s["preview_points"])
                    mask = np.zeros(len(index), dtype=bool)
                    mask[np.asarray(sel, dtype=np.int64)] = True
                    manual[comp["name"]] = (rows_at(s["path"], index, offset).positions, mask)
            bases = [len(w.stations) for w in writers]
            used = [False] * len(writers)

            def segment_scan(p, s=s, m=m, manual=manual, bases=bases, used=used):
                for _, c in read_chunks(s["path"], offset, chunk_points, p):
                    labels = segment_cloud(c, m, specs, plane_mats, manual=manual)
                    parts = component_clouds([(c, m)], [labels], len(names) - 1, consume=True)
                    for k, part in enumerate(parts):
                        if len(part):
                            if not used[k]:
                                used[k] = True
                                writers[k].stations.extend(part.stations)
                            writers[k].append(part, bases[k])
            _with_progress(run, "segment " + os.path.basename(s["path"]), segment_scan)
    out = {n: SpilledCloud(w.path, w.count, offset) for n, w in zip(names, writers)}
    run.step("segment", t0, total, sum(w.count for w in writers), components={k: len(v) for k, v in out.items()},
             out_of_core=True)
    return out, total, plane_report, centre
