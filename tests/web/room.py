"""A synthetic box room for the web tests and benchmarks (bpy-free): inward-facing walls, floor and
ceiling on a grid, a checker of colours (so motion and blank frames show), and a shelf box."""
import numpy as np


def _quad_grid(origin, u, v, nu, nv):
    """A grid of 2*nu*nv triangles spanning origin + s*u + t*v (s, t in [0, 1]); normal u x v."""
    s, t = np.meshgrid(np.linspace(0, 1, nu + 1), np.linspace(0, 1, nv + 1), indexing="ij")
    p = origin + s[..., None] * u + t[..., None] * v
    idx = np.arange((nu + 1) * (nv + 1)).reshape(nu + 1, nv + 1)
    a, b, c, d = idx[:-1, :-1], idx[1:, :-1], idx[1:, 1:], idx[:-1, 1:]
    f = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)])
    return p.reshape(-1, 3), f


def box_room(size=(6.0, 4.0, 3.0), cells=0.25, shelf=True, seed=1):
    """(vertices (N, 3) float32, faces (F, 3) int32, colours (N, 3) uint8): a room [0, size] with
    normals pointing inside; with shelf, a 1 x 0.4 x 1 m box on the floor against the y = size_y wall."""
    rng = np.random.default_rng(seed)
    X, Y, Z = size
    e = np.eye(3)
    faces_spec = [  # origin, u, v with u x v pointing into the room
        ((0, 0, 0), e[0] * X, e[1] * Y),      # floor (normal +z)
        ((0, 0, Z), e[1] * Y, e[0] * X),      # ceiling (normal -z)
        ((0, 0, 0), e[2] * Z, e[0] * X),      # wall y=0 (normal +y)
        ((0, Y, 0), e[0] * X, e[2] * Z),      # wall y=Y (normal -y)
        ((0, 0, 0), e[1] * Y, e[2] * Z),      # wall x=0 (normal +x)
        ((X, 0, 0), e[2] * Z, e[1] * Y),      # wall x=X (normal -x)
    ]
    if shelf:
        o = np.array([2.5, Y - 0.4, 0.0])
        sx, sy, sz = e[0] * 1.0, e[1] * 0.4, e[2] * 1.0
        faces_spec += [  # outward normals (a solid box)
            (o + sz, sx, sy), (o, sy, sx), (o, sx, sz), (o + sx, sy, sz), (o, sz, sy), (o + sy, sz, sx)]
    V, F, C = [], [], []
    base = 0
    for k, (origin, u, v) in enumerate(faces_spec):
        u, v = np.asarray(u, float), np.asarray(v, float)
        nu = max(1, int(round(np.linalg.norm(u) / cells)))
        nv = max(1, int(round(np.linalg.norm(v) / cells)))
        p, f = _quad_grid(np.asarray(origin, float), u, v, nu, nv)
        # checker: the cell index of each vertex along u and v, coloured per surface
        s = np.floor(((p - origin) @ (u / np.dot(u, u))) * nu * 0.999 / 2).astype(int)
        t = np.floor(((p - origin) @ (v / np.dot(v, v))) * nv * 0.999 / 2).astype(int)
        hue = np.array([[150, 120, 90], [200, 200, 190], [170, 60, 50], [60, 110, 170], [80, 150, 80], [190, 170, 60]])[k % 6]
        light = np.where((s + t) % 2 == 0, 1.0, 0.6)[:, None]
        col = np.clip(hue * light + rng.normal(0, 6, (len(p), 3)), 0, 255)
        V.append(p); F.append(f + base); C.append(col); base += len(p)
    return (np.concatenate(V).astype(np.float32), np.concatenate(F).astype(np.int32),
            np.concatenate(C).astype(np.uint8))
