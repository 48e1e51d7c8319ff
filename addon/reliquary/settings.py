"""Typed settings of the workflow steps (bpy-free): every default is defined here, once.

The project file, the CLI, the Blender properties and the step functions of ``workflow`` all read
their defaults and ranges from these dataclasses. ``parse(data, where)`` validates a dict (from
a project file or a Blender panel) and names the key path in its error; ``to_dict()`` gives it
back in the project file's form.
"""
from dataclasses import MISSING, dataclass, field, fields
import math


class SettingsError(ValueError):
    """A setting that does not follow the schema; the message names the key path."""


def setting(default, doc, *, choices=None, lo=None, hi=None, kind=None):
    """A dataclass field with its documentation and what values it accepts.

    kind: "int", "float", "bool", "str" (inferred from the default when None)."""
    kind = kind or {bool: "bool", int: "int", float: "float", str: "str"}.get(type(default), "any")
    meta = dict(doc=doc, choices=choices, lo=lo, hi=hi, kind=kind)
    if isinstance(default, (list, dict)):
        return field(default_factory=lambda d=default: type(d)(d), metadata=meta)
    return field(default=default, metadata=meta)


def _check_value(value, meta, where):
    kind = meta["kind"]
    if kind == "bool":
        if not isinstance(value, bool):
            raise SettingsError("%s: expected true or false, got %r" % (where, value))
        return value
    if kind in ("int", "float"):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise SettingsError("%s: expected a number, got %r" % (where, value))
        if isinstance(value, float) and not math.isfinite(value):
            raise SettingsError("%s: expected a finite number, got %r" % (where, value))
        if kind == "int":
            if isinstance(value, float) and not value.is_integer():
                raise SettingsError("%s: expected a whole number, got %r" % (where, value))
            value = int(value)
        else:
            value = float(value)
        lo, hi = meta["lo"], meta["hi"]
        if (lo is not None and value < lo) or (hi is not None and value > hi):
            raise SettingsError("%s: expected %s..%s, got %g" % (
                where, "%g" % lo if lo is not None else "", "%g" % hi if hi is not None else "", value))
        return value
    if kind == "str":
        if not isinstance(value, str):
            raise SettingsError("%s: expected a string, got %r" % (where, value))
    choices = meta["choices"]
    if choices is not None and value not in choices:
        raise SettingsError("%s: expected one of %s, got %r" % (where, ", ".join(map(repr, choices)), value))
    return value


class Settings:
    """Base of the settings dataclasses: parse / to_dict / replace with validation."""

    @classmethod
    def parse(cls, data=None, where=None):
        where = where or cls.KEY
        if data is None:
            data = {}
        if isinstance(data, cls):
            return data
        if not isinstance(data, dict):
            raise SettingsError("%s: expected an object, got %r" % (where, data))
        known = {f.name: f for f in fields(cls)}
        unknown = sorted(set(data) - set(known))
        if unknown:
            raise SettingsError("%s: unknown key(s) %s (known: %s)" % (where, ", ".join(unknown), ", ".join(known)))
        values = {}
        for name, value in data.items():
            values[name] = cls._parse_field(name, value, "%s.%s" % (where, name))
        out = cls(**values)
        out.check(where)
        return out

    @classmethod
    def _parse_field(cls, name, value, where):
        return _check_value(value, next(f for f in fields(cls) if f.name == name).metadata, where)

    def check(self, where):
        """Rules across fields (override)."""

    def to_dict(self):
        out = {}
        for f in fields(self):
            v = getattr(self, f.name)
            if isinstance(v, Settings):
                v = v.to_dict()
            elif isinstance(v, (list, tuple)):
                v = [x.to_dict() if isinstance(x, Settings) else x for x in v]
            out[f.name] = v
        return out

    @classmethod
    def default(cls, name):
        """The default of field `name` (what the Blender properties and the CLI use)."""
        f = next(f for f in fields(cls) if f.name == name)
        return f.default if f.default is not MISSING else f.default_factory()

    @classmethod
    def doc(cls, name):
        return next(f for f in fields(cls) if f.name == name).metadata["doc"]


def parse_radii(text, where="radii"):
    """Radii typed as text ("2,4", "1.5; 3 6") -> a list of floats (SettingsError names `where`)."""
    try:
        return [float(v) for v in str(text).replace(";", ",").replace(" ", ",").split(",") if v]
    except ValueError:
        raise SettingsError("%s: expected comma-separated multiples of r like 2,4, got %r" % (where, text)) from None


def format_radii(radii):
    return ",".join("%g" % float(r) for r in radii)


SAMPLINGS = ("poisson", "voxel", "none")
# Defaults that follow the data (defaults.py applies them; tuned on assets/chapel, checked on other
# simulated chapels: docs/benchmarks.md, "Default settings"):
DERIVED_SIZE_FACTOR = 0.5       # size 0: Poisson radius / voxel edge = this x the component's mean spacing
SPACING_QUERIES = 200000        # the spacing is measured on at most this many evenly strided points
AUTO_FILL_NEAR = 0.08           # fill 'auto': a face is box-like when this share of the points lie near it
PCA_TILT_WARN_DEG = 3.0         # pose 'pca' warns when it tilts the scan's own vertical by more (pose.py)
MESH_METHODS = ("auto", "ball_pivoting", "poisson")
SAMPLING_BY = ("radius", "count")
FILL_MODES = ("holes", "hull")


@dataclass
class MeshSettings(Settings):
    """Normals, sampling, smoothing and ball pivoting of one component (paper section 3.3)."""

    KEY = "mesh"
    sampling: str = setting("poisson", "poisson, voxel or none", choices=SAMPLINGS)
    by: str = setting("radius", "radius: size is the Poisson radius / voxel edge; count: a target point count",
                      choices=SAMPLING_BY)
    size: float = setting(0.0, "Poisson-disk radius or voxel edge, metres (0: %g x the component's measured mean "
                               "point spacing)" % DERIVED_SIZE_FACTOR, lo=0.0, hi=100.0)
    count: int = setting(200000, "target point count when by is count", lo=100)
    normals_k: int = setting(16, "neighbours for the PCA normals", lo=3, hi=256)
    # 1 r first: a ball rolls only over surface curved no tighter than itself, and 1.5 r (about 1.7 cm
    # at a 1 cm sample) is larger than a bone; 3 r last: a larger ball bridges the gaps between bones
    # and crania (docs/benchmarks.md, Workflow II, 2026-12-18)
    radii: list = setting([1.0, 2.0, 3.0], "ball radii, increasing multiples of the sampled cloud's measured mean "
                                           "spacing r",
                          kind="radii")
    min_component: int = setting(50, "drop mesh pieces with fewer faces (0 keeps all)", lo=0)
    smooth: bool = setting(True, "move the sampled points onto the scan's robust MLS surface first")
    smooth_radius: float = setting(0.04, "metres: only scan points this close shape the surface (fewer than 10: "
                                         "the point stays, so sparse scans keep their detail)", lo=1e-4, hi=10.0)
    method: str = setting("ball_pivoting", "auto (ball pivoting; where it leaves > 10 % of the scan uncovered, also "
                                  "screened Poisson, and the one covering more of the scan is kept), "
                                  "ball_pivoting, or poisson (screened Poisson)", choices=MESH_METHODS)
    poisson_depth: int = setting(0, "screened Poisson octree depth (0: the finest cell is size)", lo=0, hi=11)
    poisson_trim: float = setting(0.0, "screened Poisson: density quantile of the vertices removed "
                                       "(0 keeps the closed surface)", lo=0.0, hi=0.999)
    poisson_support: float = setting(1.0, "screened Poisson: surface farther than this many times max(size, 2 x "
                                          "the sample's mean spacing) from every sampled point is removed "
                                          "(0 keeps the closed surface)",
                                     lo=0.0, hi=100.0)

    @classmethod
    def _parse_field(cls, name, value, where):
        if name != "radii":
            return super()._parse_field(name, value, where)
        radii = parse_radii(value, where) if isinstance(value, str) else value
        if not isinstance(radii, (list, tuple)) or not radii:
            raise SettingsError("%s: expected a non-empty list of multiples of r, got %r" % (where, value))
        meta = dict(kind="float", lo=None, hi=None, choices=None)
        radii = [_check_value(r, meta, "%s[%d]" % (where, i)) for i, r in enumerate(radii)]
        if any(r <= 0 for r in radii):
            raise SettingsError("%s: expected positive multiples of r, got %s" % (where, radii))
        if any(b <= a for a, b in zip(radii, radii[1:])):
            raise SettingsError("%s: expected increasing radii, got %s" % (where, radii))
        if radii[-1] > 100:
            raise SettingsError("%s: %g r is absurd (at most 100 r)" % (where, radii[-1]))
        return radii

    def check(self, where):
        if 0 < self.size < 1e-4:
            raise SettingsError("%s.size: expected 0 (derived from the spacing) or 0.0001..100, got %g" % (where, self.size))
        if self.sampling == "voxel" and self.by == "count":
            raise SettingsError("%s: voxel sampling is by size; use by 'radius' or Poisson sampling for a count" % where)


@dataclass
class FillSettings(Settings):
    """One plane fill from a face of the component's oriented bounding box (paper Fig. 9)."""

    KEY = "fill"
    face: object = setting("auto", "'auto' or a box face 0..5", kind="face")
    mode: str = setting("holes", "holes: only where the mesh has no surface; hull: the paper's whole hull",
                        choices=FILL_MODES)

    @classmethod
    def _parse_field(cls, name, value, where):
        if name == "face":
            if value == "auto" or (isinstance(value, int) and not isinstance(value, bool) and 0 <= value <= 5):
                return value
            if isinstance(value, str) and value in "012345" and len(value) == 1:
                return int(value)
            raise SettingsError("%s: expected 'auto' or 0..5, got %r" % (where, value))
        return super()._parse_field(name, value, where)


@dataclass
class PatchSettings(Settings):
    """A user-made patch over a curved hole: trimmed ICP onto the mesh, then CSRBF (Figs. 10-11)."""

    KEY = "patch"
    path: str = setting("", "the patch mesh (.ply), relative to the project file")
    support: float = setting(0.1, "CSRBF support radius, metres (0: 3 x the patch's mean edge length)",
                             lo=0.0, hi=100.0)
    icp_distance: float = setting(0.1, "ICP correspondence limit, metres", lo=1e-4, hi=100.0)
    icp_trim: float = setting(0.3, "fraction of the worst ICP pairs ignored", lo=0.0, hi=0.9)
    rim_distance: float = setting(0.05, "CSRBF: rim vertices within this of the mesh are pulled onto it, metres",
                                  lo=1e-4, hi=100.0)

    def check(self, where):
        if not self.path:
            raise SettingsError("%s.path: expected the path of a patch mesh" % where)


@dataclass
class HolesSettings(Settings):
    """Hole finding and filling of one component mesh (paper section 3.4)."""

    KEY = "holes"
    close_max_edges: int = setting(30, "close holes of at most this many edges (Liepa 2003; 0: do not close)",
                                   lo=0, hi=1_000_000)
    small_max_edges: int = setting(60, "holes of at most this many edges are classed 'small'", lo=1, hi=1_000_000)
    planar_max: float = setting(0.05, "holes whose rim deviates less than this fraction of their size from a "
                                      "plane are classed 'planar'", lo=0.0, hi=1.0)
    fill: object = setting("auto", "plane fills: [{face, mode}]; 'auto': one {face auto, mode holes} when the component "
                                   "has large holes and a box face with %d %% of its points near (never on the "
                                   "remainder); []: none" % round(100 * AUTO_FILL_NEAR), kind="fills")
    patches: list = setting([], "user patches: [{path, support, ...}]", kind="patches")

    @classmethod
    def _parse_field(cls, name, value, where):
        item = {"fill": FillSettings, "patches": PatchSettings}.get(name)
        if item is None:
            return super()._parse_field(name, value, where)
        if name == "fill" and value == "auto":
            return value
        if not isinstance(value, list):
            raise SettingsError("%s: expected a list%s, got %r" % (where, " or 'auto'" if name == "fill" else "", value))
        return [item.parse(v, "%s[%d]" % (where, i)) for i, v in enumerate(value)]


@dataclass
class SeamsSettings(Settings):
    """Closing the merged model (workflow.seams, addon/reliquary/seams.py): seams bridged, loops closed."""

    KEY = "seams"
    enabled: bool = setting(True, "bridge the seams and close the remaining loops of the merged model")
    gap: float = setting(0.05, "bridge facing borders at most this far apart, metres", lo=1e-4, hi=1.0)
    max_angle: float = setting(60.0, "a bridge leaves each border within this angle of its hole direction, degrees",
                               lo=1.0, hi=179.0)
    close_max_edges: int = setting(20000, "close loops of at most this many edges (Liepa 2003; 0: bridge only)",
                                   lo=0, hi=1_000_000)
    fan_max_edges: int = setting(12, "loops of at most this many edges Liepa's triangulation cannot close (a pinched "
                                     "quad) get a fan about a new centre vertex (0: none)", lo=0, hi=1000)
    max_polygon: int = setting(120, "longer loops are first cut by chords into pieces of at most this many corners "
                                    "(Liepa's triangulation is cubic in a piece's size)", lo=8, hi=2000)
    max_samples: int = setting(400, "faces of each closing tested for scan support (and, without station views, "
                                    "against the scan points; evenly spread)", lo=1, hi=1_000_000)
    max_area: float = setting(2.0, "a closing (or a piece of a cut loop) larger than this is refused: a membrane "
                                   "that large spans clutter or the inside of a solid, square metres", lo=0.0, hi=1e6)
    piece_area: float = setting(0.25, "closings at least this large are each their own piece (smaller ones share "
                                      "one), square metres", lo=0.0, hi=1e6)
    seen_tolerance: float = setting(0.03, "a station ray that crosses a closing and ends more than this beyond it went "
                                          "through it, metres", lo=1e-4, hi=1.0)
    free_area: float = setting(0.05, "closings smaller than this pass without scan support (a ragged rim, a ball "
                                     "that fell through), square metres", lo=0.0, hi=1e6)
    min_support: float = setting(0.3, "a larger closing needs a scan return within support_tolerance under this share "
                                      "of its area, unless it is flat (max_flatness)", lo=0.0, hi=1.0)
    support_tolerance: float = setting(0.015, "a scan return this near a closing's point supports it, metres",
                                       lo=1e-4, hi=1.0)
    max_flatness: float = setting(0.005, "a larger closing this flat (RMS off its plane / sqrt(area)) passes without "
                                        "scan support (an occlusion hole in a wall or floor)", lo=0.0, hi=10.0)
    max_seen_fraction: float = setting(0.1, "a closing is refused when more than this share of the station rays meeting "
                                            "it went through it (an opening, or scanned surface behind it)", lo=0.0, hi=1.0)


@dataclass
class FinishSettings(Settings):
    """Merge, web model, camera and evaluation of the whole model."""

    KEY = "finish"
    weld: float = setting(0.0, "weld seam vertices closer than this, metres (0: automatic)", lo=0.0, hi=10.0)
    simplify_faces: int = setting(100000, "triangles of the web model (0: no web model)", lo=0, hi=1_000_000_000)
    camera: bool = setting(True, "add a walkthrough camera")
    web: bool = setting(False, "write the static walkthrough site DIR/web/ (docs/user-guide.md, section 8)")
    texture: int = setting(2048, "side of the web model's baked colour texture in the site, texels (0: vertex colours only)",
                           lo=0, hi=8192)
    truth: object = setting(None, "a ground-truth mesh for the evaluator (simulations), or null", kind="path")
    tau: float = setting(0.01, "evaluator distance threshold, metres", lo=1e-5, hi=10.0)

    @classmethod
    def _parse_field(cls, name, value, where):
        if name == "truth":
            if value is not None and (not isinstance(value, str) or not value):
                raise SettingsError("%s: expected the path of a ground-truth mesh, got %r" % (where, value))
            return value
        return super()._parse_field(name, value, where)


@dataclass
class ScaleSettings(Settings):
    """Where a run's work goes: one process (the default), a local or an existing Dask cluster, and
    the out-of-core memory plan (docs/scale-out.md). Options of `reliquary reconstruct`, not of a project."""

    KEY = "scale"
    workers: int = setting(0, "start a local Dask cluster of this many worker processes (0: run in this process)",
                           lo=0, hi=4096)
    scheduler: str = setting("", "address of an existing Dask scheduler, tcp://HOST:PORT ('': none)")
    memory: str = setting("", "memory per process, e.g. 4GB ('': no cap, all in memory unless a cluster is used)")
    shared: str = setting("", "the folder every worker can read and write at the same path ('': OUT/work)")
    chunk_points: int = setting(2_000_000, "points read at a time out of core", lo=1000, hi=1_000_000_000)
    threads: int = setting(1, "component tasks run at once in this process, on threads (in memory, or out of core "
                              "with --memory: then each task's budget is memory / threads; not with a cluster)",
                           lo=1, hi=64)
    tile_points: int = setting(0, "components with more scan points are meshed as overlapping tiles of about this "
                                  "many (0: as many as --memory allows; no tiles without it)", lo=0, hi=2_000_000_000)

    def check(self, where):
        if self.workers and self.scheduler:
            raise SettingsError("%s: workers and scheduler exclude each other (a local cluster or an existing one)"
                                % where)
        if self.threads > 1 and (self.workers or self.scheduler):
            raise SettingsError("%s: threads is for a run in this process (on Dask the tasks are worker "
                                "processes: --workers)" % where)
        if self.scheduler and "://" not in self.scheduler:
            raise SettingsError("%s.scheduler: expected an address like tcp://HOST:PORT, got %r"
                                % (where, self.scheduler))

    def scaled(self):
        """True when the run leaves the plain in-memory, one-process path."""
        return bool(self.workers or self.scheduler or self.memory or self.tile_points)

