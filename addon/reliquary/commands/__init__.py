"""CLI subcommands: one module per area, each with register(subparsers).

A module's register() adds its subparsers and sets ``func`` (args -> exit code) on each.
"""
COMMAND_MODULES = ("scan", "normals", "geometry", "simulate", "evaluate", "mesh", "holes", "reconstruct", "web",
                   "register")

# Which module registers each command, so a run imports only the one it needs (a whole-process
# cost: every module imports numpy helpers, settings, the site writer...). A command missing here
# still works (all modules are imported); tests/python/test_cli.py checks the two agree.
COMMANDS = {"info": "scan", "convert": "scan", "normals": "normals", "outliers": "normals", "smooth": "normals",
            "sample": "geometry", "align": "geometry", "segment": "geometry", "simulate": "simulate",
            "evaluate": "evaluate", "mesh": "mesh", "icp": "holes", "holes": "holes", "fill": "holes",
            "deform": "holes", "close-holes": "holes", "reconstruct": "reconstruct", "web": "web",
            "register": "register"}
