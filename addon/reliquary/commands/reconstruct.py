"""`reconstruct`: Workflows I and II of a project file without Blender (the workflow layer)."""
import argparse
import os

from .. import project as project_io
from ..progress import TerminalProgress
from ..settings import ScaleSettings
from . import _args as A


def register(subparsers):
    p = subparsers.add_parser(
        "reconstruct", help="run a project (scans -> components -> meshes -> holes -> model) without Blender",
        description="Workflows I and II of PROJECT.json: writes DIR/NAME_model.ply (the full-resolution "
                    "coloured model), DIR/NAME.glb (the web model) and DIR/report.json, the same schema "
                    "and the same model as the headless Blender run (scripts/reconstruct.py).")
    p.add_argument("project", help="the project file (see docs/project-file.md)")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--name", type=A.file_stem, help="output name (default: the project's name)")
    scale = p.add_argument_group("scale-out (docs/scale-out.md)")
    scale.add_argument("--workers", type=A.int_range(0, 4096), default=ScaleSettings.default("workers"),
                       help=ScaleSettings.doc("workers"))
    scale.add_argument("--scheduler", type=_scheduler, metavar="tcp://HOST:PORT", help=ScaleSettings.doc("scheduler"))
    scale.add_argument("--memory", type=_memory, metavar="SIZE",
                       help=ScaleSettings.doc("memory") + "; set, the scans are read and segmented as a stream "
                       "into per-component files")
    scale.add_argument("--shared", type=A.path, metavar="DIR", help=ScaleSettings.doc("shared"))
    scale.add_argument("--threads", type=A.int_range(1, 64), default=ScaleSettings.default("threads"), metavar="N",
                       help=ScaleSettings.doc("threads"))
    scale.add_argument("--tile-points", type=A.int_range(0, 2_000_000_000), default=ScaleSettings.default("tile_points"),
                       metavar="N", help=ScaleSettings.doc("tile_points"))
    p.set_defaults(func=reconstruct)


def _scheduler(text):
    """A Dask scheduler's address (not empty: the default is no scheduler)."""
    try:
        return ScaleSettings.parse({"scheduler": text}).scheduler or _fail("expected tcp://HOST:PORT, got ''")
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc).split(": ", 1)[-1]) from None


def _memory(text):
    """A memory size (4GB, 512MiB, 3e9), kept as typed."""
    from ..distributed import parse_memory

    try:
        parse_memory(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc).split(": ", 1)[-1]) from None
    return text


def _fail(message):
    raise ValueError(message)


def reconstruct(args):
    from ..workflow import Run, reconstruct as run_project

    project = project_io.load(args.project)
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)
    scale = ScaleSettings.parse(dict(workers=args.workers, scheduler=args.scheduler or "", memory=args.memory or "",
                                     shared=args.shared or "", tile_points=args.tile_points, threads=args.threads),
                                where="options")
    run = Run(progress=TerminalProgress, log=print)
    if scale.scaled():
        from ..distributed import Runner

        with Runner(out, scale, log=print) as runner:
            report = run_project(project, out, run, name=args.name, runner=runner)
    else:
        report = run_project(project, out, run, name=args.name, threads=scale.threads)
    if "model" in report:
        m = report["model"]
        print("model: %d triangles from %d pieces, %d non-manifold edges, %d holes left" % (
            m["triangles"], m["pieces"], m["nonmanifold_edges"], m["holes_left"]))
    for name, e in report.get("evaluation", {}).get("figures", {}).items():
        print("  %-14s precision %.3f recall %.3f F %.3f" % (name, e["precision"], e["recall"], e["fscore"]))
    print("wrote %s" % ", ".join(report.get(k) for k in ("model_ply", "glb") if report.get(k))
          + ("; " if report.get("model_ply") else "") + os.path.join(out, "report.json"))
    return 0
