"""`web`: a static walkthrough site (index.html, viewer, compressed models) from a .glb or .ply model."""
from .. import website
from ..settings import FinishSettings
from ..progress import TerminalProgress


def register(subparsers):
    p = subparsers.add_parser(
        "web", help="write a static walkthrough site (walk, orbit, measure, annotations; works offline)",
        description="Writes OUT_DIR/index.html, viewer.js and the model as meshopt-compressed glTF: a "
                    "simplified level shown first and the full model streamed after. Serve the folder "
                    "with any static web server (e.g. `python3 -m http.server -d OUT_DIR`).")
    p.add_argument("model", help="the model (.glb, e.g. from Export Web Model, or a .ply mesh)")
    p.add_argument("out_dir", help="the site folder (created; an earlier site there is replaced)")
    p.add_argument("--title", default=None, help="the page title (default: the model's file name)")
    p.add_argument("--annotations", default=None,
                   help="JSON list of {label, text, position} (position in the model file's coordinates, z up)")
    p.add_argument("--web-faces", type=int, default=website.WEB_FACES,
                   help="triangles of the first, simplified level (default %(default)s; 0: one level only)")
    p.add_argument("--texture", type=int, default=FinishSettings.texture,
                   help="side of the first level's baked colour texture, texels (default %(default)s; 0: vertex "
                        "colours only)")
    p.set_defaults(func=run)


def run(args):
    if args.web_faces < 0:
        raise ValueError("--web-faces: expected 0 or more, got %d" % args.web_faces)
    if args.texture != 0 and not 64 <= args.texture <= 8192:
        raise ValueError("--texture: expected 0 or 64 to 8192 texels, got %d" % args.texture)
    with TerminalProgress("writing the site") as progress:
        r = website.site_from_model(args.model, args.out_dir, title=args.title, annotations_path=args.annotations,
                                    web_faces=args.web_faces, texture=args.texture, progress=progress)
    levels = ", ".join("%s %d triangles %.2f MB" % (lv["file"], lv["triangles"], lv["bytes"] / 1e6) for lv in r["levels"])
    tex = ", %d² texture %.2f MB" % (r["texture"]["size"], r["texture"]["image_bytes"] / 1e6) if "texture" in r else ""
    print("wrote %s: %.2f MB (%s%s; %d annotations) in %.1f s" % (
        r["out_dir"], r["bytes"] / 1e6, levels, tex, r["annotations"], r["seconds"]))
