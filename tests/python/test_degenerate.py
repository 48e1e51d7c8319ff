"""drop_degenerate (native, mesh_degenerate.h) against the numpy implementation it replaced: the
same faces, in the same order, with the same count, on face soups full of slivers (flips, drops,
collapses, coincident vertices, non-manifold edges) and on a grid with T-junction slivers."""
import numpy as np
import pytest

from reliquary import native
from reliquary.reconstruction import Mesh, drop_degenerate, zero_area_faces


# --- the numpy implementation drop_degenerate had until 2026-12-18 (the oracle) -----------------

def _zero_area(v, f):
    """Mask of the faces of (v, f) whose triangle has no area (collinear or repeated vertices)."""
    n = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    return np.einsum("ij,ij->i", n, n) == 0


def _slivers(v, current, passes):
    """Yields (zero-area faces, the faces touching their vertices) of the faces current() returns
    (the caller's, as it edits them), up to `passes` times while there are any: only those faces
    can be a sliver's twin or hold an edge a fix would make."""
    for _ in range(passes):
        f = current()
        bad = np.flatnonzero(_zero_area(v, f))
        if len(bad) == 0:
            return
        yield bad, np.flatnonzero(np.isin(f, np.unique(f[bad])).any(axis=1))


def reference_drop_degenerate(mesh, passes=4):
    """The mesh without zero-area triangles, which viewers and Open3D's distance queries trip on.

    A zero-area triangle (a, b, o) with o on its longest edge ab is removed by flipping ab with
    the neighbouring triangle (b, a, d) into (a, d, o) and (d, b, o): the surface and its topology
    stay, only the sliver goes. On the boundary (no neighbour) or with repeated vertices the
    triangle is dropped (it covers nothing). Report key `degenerate_faces_fixed`."""
    v = np.asarray(mesh.vertices, dtype=np.float64)
    f = np.array(mesh.faces, dtype=np.int64)
    fixed = 0
    for bad, near in _slivers(v, lambda: f, passes):
        # directed edge -> (face, corner), kept up to date as faces are flipped (a lookup per edge,
        # not a scan of every face per sliver: 750 slivers on a 500 k-face model took 98 s that way)
        directed = {}
        for i, row in zip(near.tolist(), f[near].tolist()):
            for c in range(3):
                directed.setdefault((row[c], row[(c + 1) % 3]), []).append((i, c))

        def forget(i):
            for c in range(3):
                key = (int(f[i][c]), int(f[i][(c + 1) % 3]))
                directed[key] = [x for x in directed.get(key, []) if x[0] != i]

        def learn(i):
            for c in range(3):
                directed.setdefault((int(f[i][c]), int(f[i][(c + 1) % 3])), []).append((i, c))
        drop = []
        for i in bad:
            a_, b_, c_ = f[i]
            if a_ == b_ or b_ == c_ or a_ == c_:
                drop.append(i)
                continue
            lengths = [np.sum((v[f[i][(k + 1) % 3]] - v[f[i][k]]) ** 2) for k in range(3)]
            k = int(np.argmax(lengths))
            a, b, o = int(f[i][k]), int(f[i][(k + 1) % 3]), int(f[i][(k + 2) % 3])
            twins = directed.get((b, a), [])  # the directed edge b -> a
            if len(twins) != 1:
                drop.append(i)  # boundary (or a non-manifold edge): the sliver covers nothing
                continue
            j, c = twins[0]
            d = int(f[j][(c + 2) % 3])
            if d == o or directed.get((o, d)) or directed.get((d, o)):
                continue  # the new edge o-d exists already: leave this one
            forget(i)
            forget(j)
            f[i] = (a, d, o)
            f[j] = (d, b, o)
            learn(i)
            learn(j)
            fixed += 1
        if drop:
            f = np.delete(f, drop, axis=0)
            fixed += len(drop)
    f, collapsed = _collapse_slivers(v, f, passes)
    fixed += collapsed
    # the last few sit on coincident vertices where a collapse would glue two sheets: dropped (they
    # cover nothing; each leaves a loop of zero area), so no written mesh has a zero-area triangle
    left = _zero_area(v, f)
    if left.any():
        f = f[~left]
        fixed += int(left.sum())
    if not fixed:
        return mesh
    return f.astype(np.int32), fixed


def _collapse_slivers(v, f, passes):
    """(faces, slivers removed): the zero-area triangles a flip cannot remove (the edge it would make
    exists already; Liepa closings of collinear rims leave such fans) go by collapsing their middle
    vertex o onto the nearer end of the edge it lies on, where the link condition holds (the two
    vertices share no neighbour but the ones across their common edges), so the surface stays
    manifold and moves by at most |o - end|."""
    fixed = 0
    for bad, near in _slivers(v, lambda: f, passes):
        faces_of = {}
        for i, row in zip(near.tolist(), f[near].tolist()):
            for x in row:
                faces_of.setdefault(x, set()).add(i)

        def ring(x):
            return {y for i in faces_of.get(x, ()) for y in f[i].tolist()} - {x}

        touched, gone = set(), set()
        for i in bad.tolist():
            row = [int(x) for x in f[i]]
            if i in gone or touched.intersection(row) or len(set(row)) < 3:
                continue
            lengths = [np.sum((v[row[(k + 1) % 3]] - v[row[k]]) ** 2) for k in range(3)]
            k = int(np.argmax(lengths))
            a, b, o = row[k], row[(k + 1) % 3], row[(k + 2) % 3]
            for t in sorted((a, b), key=lambda t: np.sum((v[t] - v[o]) ** 2)):
                shared = faces_of.get(o, set()) & faces_of.get(t, set())  # faces on the edge o-t
                across = {y for j in shared for y in f[j].tolist()} - {o, t}
                if ring(o) & ring(t) != across or not shared:
                    continue  # collapsing would glue two sheets together
                for j in faces_of.get(o, set()) - shared:
                    f[j][f[j] == o] = t
                gone |= shared
                touched |= ring(o) | ring(t) | {o, t}
                break
        if not gone:
            break
        f = np.delete(f, sorted(gone), axis=0)
        fixed += len(gone)
    return f, fixed


# --- meshes ---------------------------------------------------------------------------------------

def lattice_soup(seed, n=7, faces=160):
    """Random triangles on a lattice of integer points (exact collinear triples): corners within a
    3 x 3 window, sometimes repeated, some vertices duplicated at the same position."""
    rng = np.random.default_rng(seed)
    g = np.stack(np.meshgrid(np.arange(n), np.arange(n), indexing="ij"), -1).reshape(-1, 2)
    v = np.concatenate([g, np.zeros((len(g), 1))], axis=1)
    dup = rng.choice(len(v), size=n, replace=False)
    v = np.concatenate([v, v[dup]]).astype(np.float32)  # coincident vertices
    f = []
    for _ in range(faces):
        c = rng.integers(0, n - 2, size=2)
        corners = []
        for _ in range(3):
            x, y = c + rng.integers(0, 3, size=2)
            i = x * n + y
            if rng.random() < 0.1:
                hit = np.flatnonzero(dup == i)
                i = len(g) + hit[0] if len(hit) else i
            corners.append(i)
        if rng.random() < 0.05:
            corners[2] = corners[0]  # a repeated index
        f.append(corners)
    return v, np.array(f, np.int32)


def t_junction_grid(n=12, seed=0, double=0.0):
    """A manifold grid of quads (two triangles each); on random edges a midpoint vertex splits one
    side's triangle in two and a sliver (a, b, m) fills the T-junction, on the boundary too.
    double: the share of quads whose diagonal is split on both sides (two slivers back to back:
    no flip can remove them, a collapse does)."""
    rng = np.random.default_rng(seed)
    v = [(x, y, 0.0) for x in range(n + 1) for y in range(n + 1)]
    f = []
    for x in range(n):
        for y in range(n):
            a, b, c, d = x * (n + 1) + y, (x + 1) * (n + 1) + y, (x + 1) * (n + 1) + y + 1, x * (n + 1) + y + 1
            if rng.random() < double:
                v.append(tuple((np.array(v[a]) + np.array(v[c])) / 2))
                m = len(v) - 1
                f += [[a, b, m], [m, b, c], [c, a, m], [m, c, d], [a, m, d], [a, c, m]]
            else:
                f += [[a, b, c], [a, c, d]]
    out = []
    for tri in f:
        if rng.random() < 0.3:
            k = int(rng.integers(3))
            a, b, c = tri[k], tri[(k + 1) % 3], tri[(k + 2) % 3]
            v.append(tuple((np.array(v[a]) + np.array(v[b])) / 2))
            m = len(v) - 1
            out += [[a, m, c], [m, b, c], [a, b, m]]
        else:
            out.append(tri)
    return np.array(v, np.float32), np.array(out, np.int32)


def same_as_reference(v, f, passes=4):
    want, fixed = reference_drop_degenerate(Mesh(v, f), passes)
    r = native.load().drop_degenerate(v, f, passes=passes)
    np.testing.assert_array_equal(np.asarray(r["faces"]), want)
    assert int(r["fixed"]) == fixed
    assert int(r["fixed"]) == int(r["flipped"]) + int(r["dropped"]) + int(r["collapsed"])
    return r


@pytest.mark.parametrize("seed", range(40))
def test_soups_match_the_numpy_implementation(seed):
    v, f = lattice_soup(seed)
    assert _zero_area(v.astype(np.float64), f.astype(np.int64)).any()
    same_as_reference(v, f)


@pytest.mark.parametrize("seed", range(6))
def test_back_to_back_slivers_match_and_collapse(seed):
    v, f = t_junction_grid(seed=seed, double=0.2)
    r = same_as_reference(v, f)
    assert int(r["collapsed"]) > 0 and int(r["flipped"]) > 0


@pytest.mark.parametrize("passes", [0, 1, 4])
def test_t_junction_grid_matches_and_is_clean(passes):
    v, f = t_junction_grid()
    r = same_as_reference(v, f, passes)
    if passes:
        assert int(r["flipped"]) > 0
    out = drop_degenerate(Mesh(v, f))
    assert zero_area_faces(out) == 0
    assert out.report["degenerate_faces_fixed"] == int(native.load().drop_degenerate(v, f)["fixed"])


def test_zero_area_mask_matches_numpy():
    v, f = lattice_soup(3)
    mask = np.asarray(native.load().zero_area_mask(v, f))
    np.testing.assert_array_equal(mask, _zero_area(v.astype(np.float64), f.astype(np.int64)))
    assert zero_area_faces(Mesh(v, f)) == int(mask.sum())


def test_bad_input_is_refused():
    v, f = t_junction_grid(4)
    bad = f.copy()
    bad[2, 1] = len(v)
    with pytest.raises(ValueError, match="face 2 has vertex index"):
        native.load().drop_degenerate(v, bad)
    with pytest.raises(ValueError, match="passes"):
        native.load().drop_degenerate(v, f, passes=-1)
    with pytest.raises(ValueError, match=r"expected \(N, 3\)"):
        native.load().drop_degenerate(v[:, :2], f)
