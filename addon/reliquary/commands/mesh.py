"""`mesh`: ball pivoting (paper section 3.3) or screened Poisson of an oriented point cloud into a PLY mesh."""
from .. import cloud as cloud_io
from .. import native
from ..progress import TerminalProgress
from .scan import read_oriented
from . import _args as A


def register(subparsers):
    p = subparsers.add_parser(
        "mesh", help="mesh an oriented point cloud by ball pivoting (writes a PLY mesh)",
        description="Ball pivoting (Bernardini et al. 1999): one pass per radius, a larger ball "
                    "bridges the holes a smaller one left. The input must have normals.")
    p.add_argument("input", help="point cloud with normals (.ply, .pts, ...)")
    p.add_argument("output", help="output mesh (.ply)")
    p.add_argument("--radii", default=None, type=A.positive_float_list,
                   help="ball radii as multiples of the mean point spacing r (default 2,4; the paper used "
                        "10,25; a project's components default to 1,2,3 of their sample spacing)")
    p.add_argument("--radius-abs", default=None, type=A.positive_float_list,
                   help="ball radii as lengths in the cloud's units (metres), e.g. 0.01,0.02; "
                        "overrides --radii")
    p.add_argument("--min-component", type=A.non_negative_int, default=0,
                   help="drop connected pieces with fewer faces than this (default 0: keep all)")
    p.add_argument("--method", choices=("ball_pivoting", "poisson", "auto"), default="ball_pivoting",
                   help="ball_pivoting (default; the mesh's vertices are the points), poisson "
                        "(screened Poisson, Kazhdan & Hoppe 2013: a watertight surface) or auto (ball "
                        "pivoting; where it leaves over 10 %% of the points uncovered, also Poisson "
                        "trimmed to the points' support, and the one that covers more is kept: the "
                        "choice a project's components make, docs/user-guide.md)")
    p.add_argument("--depth", type=int, default=None,
                   help="poisson: octree depth, finest cell = 1.1 x bounding-box side / 2^depth "
                        "(default 8)")
    p.add_argument("--spacing", type=float, default=None,
                   help="poisson: finest cell size in metres instead of --depth")
    p.add_argument("--trim", type=float, default=0.0,
                   help="poisson: remove vertices below this density quantile, e.g. 0.02, with the "
                        "unsupported surface (default 0: keep the closed surface)")
    p.add_argument("--trim-by", choices=("vertices", "points"), default="vertices",
                   help="poisson: the quantile of --trim is taken over the mesh's vertices (default) or "
                        "over the input points (the surface less supported than that share of the points goes)")
    p.set_defaults(func=mesh)


def mesh(args):
    if not str(args.output).lower().endswith(".ply"):
        raise ValueError("%s: the mesh is written as .ply" % args.output)
    if args.method == "poisson":
        from .mesh_poisson import mesh_poisson

        return mesh_poisson(args)
    if args.method == "auto":
        return mesh_auto(args)
    radii, radii_abs = args.radii, args.radius_abs  # lists of numbers > 0 (A.positive_float_list)
    c = read_oriented(args.input, "ball pivoting")
    nat = native.load()
    with TerminalProgress("ball pivoting") as progress:
        r = nat.ball_pivoting(c.positions, c.normals, radii=radii, radii_abs=radii_abs,
                              min_component=args.min_component, progress=progress)
    rep = r["report"]
    c.faces = r["faces"]
    with TerminalProgress("writing " + str(args.output)) as progress:
        cloud_io.write(args.output, c, progress=progress)
    print("wrote %s: %d faces on %d points (r = %.6g, radii %s, faces per pass %s, "
          "%d boundary edges, %d unused points)" % (
              args.output, len(c.faces), len(c), rep["mean_spacing"],
              ", ".join("%.6g" % x for x in rep["radii"]), rep["faces_per_pass"],
              rep["boundary_edges"], rep["unused_points"]))
    if rep["dropped_components"]:
        print("dropped %d components (%d faces) below %d faces" % (
            rep["dropped_components"], rep["dropped_component_faces"], args.min_component))
    if rep["message"]:
        print("note: " + rep["message"])
    return 0


def mesh_auto(args):
    """`--method auto`: mesh_choice.mesh_auto, the per-component choice of a project, on one cloud
    (every point is a sample: no sampling, no smoothing)."""
    from ..mesh_choice import mesh_auto as choose
    from ..reconstruction import ball_pivoting_mesh, poisson_mesh, support_unit
    from ..settings import MeshSettings
    from .mesh_poisson import check_poisson_options

    if args.radius_abs:
        raise ValueError("--radius-abs: --method auto takes --radii (multiples of the mean spacing)")
    if args.trim_by != "vertices":
        raise ValueError("--trim-by points: --method auto trims by the mesh's vertices (and the points' support)")
    check_poisson_options(args)
    settings = MeshSettings.parse(dict(
        method="auto", sampling="none", smooth=False, radii=args.radii or [2.0, 4.0],
        min_component=args.min_component, size=args.spacing or 0.0, poisson_depth=args.depth or 0,
        poisson_trim=args.trim), where="options")
    c = read_oriented(args.input, "meshing")
    with TerminalProgress("meshing (auto)") as progress:
        mesh = choose(c, c, settings, {}, {}, ball_pivoting_mesh, poisson_mesh, support_unit(c, settings),
                      progress=progress)
    out = cloud_io.PointCloud(positions=mesh.vertices, offset=c.offset, colors=mesh.colors, faces=mesh.faces)
    with TerminalProgress("writing " + str(args.output)) as progress:
        cloud_io.write(args.output, out, progress=progress)
    choice = mesh.report["choice"]
    print("wrote %s: %d faces, %d vertices by %s (points covered within %.4g: %s)" % (
        args.output, len(mesh.faces), len(mesh.vertices), choice["method"], choice["tau"],
        ", ".join("%s %.3f" % (k, v["coverage"]) for k, v in choice["scores"].items())))
    return 0
