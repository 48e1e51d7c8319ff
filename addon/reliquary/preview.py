"""Preview subsampling for the scene (bpy-free): full clouds never live in Blender data."""
import numpy as np

DEFAULT_PREVIEW_POINTS = 2_000_000


def preview_indices(n, cap=DEFAULT_PREVIEW_POINTS, seed=0):
    """Sorted indices of at most `cap` points out of `n`, spread evenly (seeded, reproducible)."""
    if cap <= 0:
        raise ValueError("preview cap must be positive, got %d" % cap)
    if n <= cap:
        return np.arange(n)
    rng = np.random.default_rng(seed)
    return np.sort(rng.choice(n, size=cap, replace=False))
