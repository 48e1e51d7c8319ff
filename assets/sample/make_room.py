"""Makes room.pts: a small two-scan Leica .pts of a box room (walls, floor, a plinth), seeded.

The simulator (python3 -m reliquary simulate) makes realistic chapel scans; this file only keeps a
tiny, readable sample for the import demo. Run: /usr/bin/python3 assets/sample/make_room.py
"""
import numpy as np

rng = np.random.default_rng(7)
offset = np.array([512300.0, 5401200.0, 90.0])  # survey coordinates, as a real scan has


def plane(n, origin, u, v, colour):
    s, t = rng.random(n), rng.random(n)
    p = origin + s[:, None] * u + t[:, None] * v
    return p, np.tile(colour, (n, 1))


def scan(station):
    parts = [
        plane(6000, np.array([0, 0, 0.0]), np.array([4.0, 0, 0]), np.array([0, 3.0, 0]), [170, 90, 60]),
        plane(3000, np.array([0, 0, 0.0]), np.array([4.0, 0, 0]), np.array([0, 0, 2.5]), [200, 190, 170]),
        plane(3000, np.array([0, 3.0, 0]), np.array([4.0, 0, 0]), np.array([0, 0, 2.5]), [200, 190, 170]),
        plane(2500, np.array([0, 0, 0.0]), np.array([0, 3.0, 0]), np.array([0, 0, 2.5]), [190, 185, 160]),
        plane(2500, np.array([4.0, 0, 0]), np.array([0, 3.0, 0]), np.array([0, 0, 2.5]), [190, 185, 160]),
        plane(800, np.array([1.5, 1.2, 0.6]), np.array([1.0, 0, 0]), np.array([0, 0.6, 0]), [60, 110, 170]),
    ]
    p = np.concatenate([a for a, _ in parts])
    c = np.concatenate([b for _, b in parts])
    r = np.linalg.norm(p - station, axis=1)
    p = p + rng.normal(0, 0.002, p.shape)  # range noise
    intensity = np.clip(-400 - 120 * r + rng.normal(0, 40, r.shape), -2048, 2047).astype(int)
    return p + offset, intensity, c


with open(__file__.replace("make_room.py", "room.pts"), "w") as f:
    for station in (np.array([1.0, 1.0, 1.5]), np.array([3.0, 2.0, 1.5])):
        p, i, c = scan(station)
        f.write("%d\n" % len(p))
        for (x, y, z), ii, (r, g, b) in zip(p, i, c):
            f.write("%.4f %.4f %.4f %d %d %d %d\n" % (x, y, z, ii, r, g, b))
