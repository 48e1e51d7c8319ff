"""CLI subcommands: one module per area, each with register(subparsers).

A module's register() adds its subparsers and sets ``func`` (args -> exit code) on each.
"""
COMMAND_MODULES = ("scan", "normals", "geometry", "simulate", "evaluate", "mesh", "holes", "reconstruct", "web",
                   "register")
