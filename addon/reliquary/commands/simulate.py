"""`simulate`: a TLS simulation of a charnel chapel with ground truth (bpy-free).

Writes OUT_DIR/scan.ply, scan.pts, truth.ply, scene.json and stations/ (see docs/simulator.md).
"""
import json
import os

from .. import native, safe_write
from ..progress import TerminalProgress
from . import _args as A

SCENE_FORMAT = "reliquary-chapel-1"
INCOMPLETE = "INCOMPLETE"  # present in OUT_DIR while a run is unfinished (or was interrupted)


def register(subparsers):
    p = subparsers.add_parser(
        "simulate", help="simulate a laser scan of a charnel chapel, with ground truth")
    p.add_argument("out_dir")
    p.add_argument("--points", type=A.positive_int, default=1000000,
                   help="wanted returns over all stations (sets the angular step; default 1e6)")
    p.add_argument("--stations", type=A.int_range(1, 10000), default=None,
                   help="number of stations (default 17, or those listed in --scene)")
    p.add_argument("--seed", type=A.seed, default=None, help="scene and noise seed (default 1)")
    p.add_argument("--scene", default=None,
                   help="JSON overriding the scene: {'parameters': {...}, 'scanner': {...}, "
                        "'stations': [[x, y, z], ...], 'seed': S} or just the parameters; "
                        "an OUT_DIR/scene.json from an earlier run works")
    p.add_argument("--angular-step", type=A.float_range(0, 45), default=0.0,
                   help="angular step in degrees (overrides --points)")
    p.add_argument("--no-station-files", action="store_true",
                   help="skip stations/*.ptx and *.pts (saves time and disk for big scans)")
    p.add_argument("--no-pts", action="store_true", help="skip scan.pts")
    p.add_argument("--e57", action="store_true",
                   help="also write scan.e57: one scan per station, each with its pose")
    p.add_argument("--decimals", type=A.int_range(0, 9), default=4,
                   help="decimals of a metre in .pts/.ptx (default 4; 3 = millimetres)")
    p.add_argument("--unregistered", default=None, metavar="DEG,M",
                   help="also write each station to OUT/unregistered/ in its own scanner frame, "
                        "turned by up to DEG degrees and moved up to M metres; true poses in scene.json")
    p.add_argument("--crypt", type=A.int_range(1, 200), default=None, metavar="BAYS",
                   help="simulate a crypt of BAYS vaulted bays (8 stations each) instead of the chapel, "
                        "streamed to scan.ply (docs/simulator.md); --scene may override its parameters")
    p.set_defaults(func=run)


def load_scene_file(path):
    with open(path, encoding="utf-8") as f:
        try:
            doc = json.load(f)
        except json.JSONDecodeError as exc:
            raise ValueError("%s: not valid JSON (line %d: %s)" % (path, exc.lineno, exc.msg))
        except (ValueError, RecursionError) as exc:  # not UTF-8, a 5000-digit integer, [[[[...
            raise ValueError("%s: not readable JSON: %s" % (path, str(exc).splitlines()[0] if str(exc) else
                                                              exc.__class__.__name__))
    if not isinstance(doc, dict):
        raise ValueError("%s: expected a JSON object" % path)
    known = {"parameters", "scanner", "stations", "seed"}
    if "parameters" in doc or doc.get("format") == SCENE_FORMAT:
        parameters = doc.get("parameters", {})
        scanner = doc.get("scanner", {})
        stations = doc.get("stations")
        seed = doc.get("seed")
    else:  # a bare parameter dict
        parameters = {k: v for k, v in doc.items() if k not in known}
        scanner, stations, seed = doc.get("scanner", {}), doc.get("stations"), doc.get("seed")
    if stations is not None:
        stations = [s["position"] if isinstance(s, dict) else s for s in stations]
    return parameters, scanner, stations, seed


def run(args):
    parameters, scanner, stations, seed = {}, {}, None, None
    if args.scene is not None:
        parameters, scanner, stations, seed = load_scene_file(args.scene)
    if args.seed is not None:
        seed = args.seed
    seed = 1 if seed is None else int(seed)
    if args.points <= 0:
        raise ValueError("--points must be positive, got %d" % args.points)
    if args.crypt is not None:
        return run_crypt(args, parameters, scanner, stations, seed)
    m = native.load()
    if args.stations is not None:
        if args.stations < 1:
            raise ValueError("--stations must be at least 1, got %d" % args.stations)
        stations = m.chapel_stations(parameters, args.stations, seed)
    os.makedirs(args.out_dir, exist_ok=True)
    # Until the last file is written the folder says it is incomplete (an interrupted or failed
    # run leaves the marker; each file itself is written atomically).
    incomplete = os.path.join(args.out_dir, INCOMPLETE)
    with safe_write.open_text(incomplete) as f:
        f.write("a `reliquary simulate` run into this folder has not finished: its files are "
                "missing or from different runs\n")
    # Scanner parameters actually used (defaults filled in), recorded in scene.json.
    scanner_used = dict(min_range=0.4, max_range=120.0, range_noise=0.002, range_noise_per_m=0.0004,
                        elevation_min_deg=-45.0, elevation_max_deg=90.0)
    scanner_used.update(scanner)
    with TerminalProgress("simulating") as progress:
        summary = m.simulate_chapel(
            args.out_dir, parameters=parameters, points=args.points, stations=stations, seed=seed,
            angular_step_deg=args.angular_step, scanner=scanner_used,
            scan_pts=not args.no_pts, station_files=not args.no_station_files,
            decimals=args.decimals, progress=progress)
    from ..simulate_crypt import scene_document, station_entries

    stations_out = station_entries(summary["stations"])
    for i, entry in enumerate(stations_out):
        if not args.no_station_files:
            entry["files"] = {"ptx": "stations/station_%02d.ptx" % i,
                              "pts": "stations/station_%02d.pts" % i}
    files = {"scan_ply": "scan.ply", "truth_ply": "truth.ply"}
    if not args.no_pts:
        files["scan_pts"] = "scan.pts"
    doc = scene_document(summary, m.chapel_part_names(), stations=stations_out, scanner=scanner_used,
                         format=SCENE_FORMAT, seed=seed, requested_points=args.points,
                         units="metres; x west to east, y south to north, z up, floor at z = 0",
                         truth_labels="per vertex: 'part' and 'material' (parts and materials never share vertices)",
                         intensity="scan.ply/.pts: Leica units -2048..2047; .ptx: [0, 1]")
    doc["files"] = files
    if args.e57:
        from ..simulate_e57 import write_stations_e57
        write_stations_e57(args.out_dir, summary["stations"])
        files["scan_e57"] = "scan.e57"
    if args.unregistered:
        from ..simulate_unregistered import parse, write_unregistered
        deg, metres = parse(args.unregistered)
        doc["unregistered"] = write_unregistered(args.out_dir, [s["pose"] for s in stations_out],
                                                 deg, metres, seed)
    safe_write.write_json(os.path.join(args.out_dir, "scene.json"), doc, indent=1)
    os.unlink(incomplete)
    print("wrote %s: %d points from %d stations (step %.4f deg), truth %d triangles; "
          "scan %.1f s, write %.1f s" % (
              args.out_dir, summary["points"], len(stations_out), summary["angular_step_deg"],
              summary["triangles"], summary["scan_seconds"], summary["write_seconds"]))
    return 0


def run_crypt(args, parameters, scanner, stations, seed):
    """`simulate --crypt BAYS`: the crypt, streamed (reliquary.simulate_crypt)."""
    from ..simulate_crypt import simulate_crypt

    if args.stations is not None or args.e57 or args.unregistered:
        raise ValueError("--crypt: --stations, --e57 and --unregistered are for the chapel (the crypt has 8 stations a bay)")
    with TerminalProgress("simulating crypt") as progress:
        doc = simulate_crypt(args.out_dir, args.crypt, args.points, seed=seed, parameters=parameters, scanner=scanner,
                             stations=stations, angular_step_deg=args.angular_step, progress=progress)
    print("wrote %s: %d points from %d stations (step %.4f deg), truth %d triangles; scan + write %.1f s" % (
        args.out_dir, doc["points"], len(doc["stations"]), doc["angular_step_deg"], doc["triangles"],
        doc["seconds"]["scan"]))
    return 0
