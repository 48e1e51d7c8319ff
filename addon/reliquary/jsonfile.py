"""JSON files of the workflow (project files, report.json), bpy-free: numpy values made plain, no
NaN (invalid JSON), written to a temporary file in the same folder and renamed into place."""
import json
import math
import os

import numpy as np


def jsonable(v):
    """json.dump's `default`: numpy arrays and scalars as plain lists and numbers; settings objects
    as their dicts; anything else by its text (a report never fails to be written)."""
    if isinstance(v, np.ndarray):
        return v.tolist()
    if isinstance(v, (np.floating, np.integer, np.bool_)):
        return v.item()
    if hasattr(v, "to_dict"):
        return v.to_dict()
    return str(v)


def plain(data):
    """`data` with numpy values made plain and non-finite floats as null (strict JSON)."""
    def fix(v):
        if isinstance(v, float) and not math.isfinite(v):
            return None
        if isinstance(v, dict):
            return {k: fix(x) for k, x in v.items()}
        if isinstance(v, (list, tuple)):
            return [fix(x) for x in v]
        return v
    return fix(json.loads(json.dumps(data, default=jsonable)))


def write_json(path, data, indent=1):
    """Writes `data` as strict JSON to `path` atomically (a failed write leaves the old file)."""
    path = os.fspath(path)
    tmp = path + ".tmp"
    try:
        with open(tmp, "w", encoding="utf-8") as f:
            json.dump(plain(data), f, indent=indent, allow_nan=False)
            f.write("\n")
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise
    return path
