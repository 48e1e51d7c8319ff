"""Shared by the Blender background tests: puts the add-on on sys.path and registers it."""
import os
import sys

SOURCE_DIR = os.environ.get("RELIQUARY_SOURCE_DIR") or os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(SOURCE_DIR, "addon"))


def register():
    import reliquary

    reliquary.register()
    return reliquary
