"""Voxel set -> closed 2-manifold triangle mesh on the integer lattice (CoACD's 3D input).

The boundary quads of a voxel set form a 2-manifold exactly when the set is
*well-composed* (Latecki 1997): no 2x2 square in an axis plane holds only one diagonal
pair (voxels meeting along an edge only), and no 2x2x2 cube holds only an antipodal pair,
or all but one (meeting at a vertex only). ``make_well_composed`` removes those
configurations by adding voxels (the solid only grows, by at most a voxel at such spots);
``boundary_mesh`` then emits the outward quads as triangles with shared lattice vertices,
so CoACD runs with its manifold preprocessing off.
"""
from __future__ import annotations

import numpy as np

# the 8 corners of a 2x2x2 cube as offsets; corner c and 7 - c are antipodal
_CORNERS = np.array([[a, b, c] for a in (0, 1) for b in (0, 1) for c in (0, 1)])


def _fix_edge_contacts(occ: np.ndarray) -> bool:
    """Fill one voxel of every diagonal-only 2x2 square, in place; True if any changed."""
    changed = False
    for ax in range(3):
        a1, a2 = [x for x in range(3) if x != ax]

        def win(o1: int, o2: int) -> tuple:
            s = [slice(None)] * 3
            s[a1] = slice(o1, occ.shape[a1] - 1 + o1)
            s[a2] = slice(o2, occ.shape[a2] - 1 + o2)
            return tuple(s)

        p, q, r, s = occ[win(0, 0)], occ[win(1, 1)], occ[win(1, 0)], occ[win(0, 1)]
        bad1, bad2 = p & q & ~r & ~s, r & s & ~p & ~q
        if bad1.any() or bad2.any():
            changed = True
            occ[win(1, 0)] |= bad1
            occ[win(0, 0)] |= bad2
    return changed


def _fix_vertex_contacts(occ: np.ndarray) -> bool:
    """Join antipodal-only pairs and fill antipodal-only gaps of 2x2x2 cubes, in place."""
    changed = False
    n0, n1, n2 = (m - 1 for m in occ.shape)
    cube = np.stack([occ[a:a + n0, b:b + n1, c:c + n2] for a, b, c in _CORNERS])
    count = cube.sum(axis=0)
    for c in range(4):
        o = 7 - c
        two = (count == 2) & cube[c] & cube[o]  # only an antipodal pair: join through corner c ^ 1
        six = (count == 6) & ~cube[c] & ~cube[o]  # all but an antipodal pair: fill corner c
        for where, corner in ((two, c ^ 1), (six, c)):
            if where.any():
                changed = True
                a, b, cc = _CORNERS[corner]
                occ[a:a + n0, b:b + n1, cc:cc + n2] |= where
    return changed


def make_well_composed(occ: np.ndarray, max_rounds: int = 50) -> np.ndarray:
    """The voxel set grown until it is well-composed (its boundary is a 2-manifold)."""
    occ = np.pad(np.asarray(occ, bool), 1)
    for _ in range(max_rounds):
        changed = _fix_edge_contacts(occ)
        changed |= _fix_vertex_contacts(occ)
        if not changed:
            break
    return occ[1:-1, 1:-1, 1:-1]


def boundary_mesh(occ: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(vertices (V, 3) float64 lattice coordinates, faces (F, 3) int32), outward oriented."""
    occ = np.pad(np.asarray(occ, bool), 1)
    quads = []
    unit = np.array([[0, 0], [1, 0], [1, 1], [0, 1]])
    for ax in range(3):
        ax1, ax2 = (ax + 1) % 3, (ax + 2) % 3
        diff = occ.astype(np.int8) - np.roll(occ, -1, axis=ax).astype(np.int8)
        for sign in (1, -1):  # +1: solid then empty along +ax (face normal +ax)
            idx = np.argwhere(diff == sign)
            if not len(idx):
                continue
            corners = np.repeat(idx[:, None, :], 4, axis=1).astype(np.int64)
            corners[:, :, ax] += 1
            corners[:, :, ax1] += unit[:, 0]
            corners[:, :, ax2] += unit[:, 1]
            quads.append(corners if sign == 1 else corners[:, ::-1])
    if not quads:
        return np.zeros((0, 3)), np.zeros((0, 3), np.int32)
    q = np.concatenate(quads) - 1  # undo the padding offset
    verts, inverse = np.unique(q.reshape(-1, 3), axis=0, return_inverse=True)
    qi = inverse.reshape(-1, 4)
    faces = np.concatenate([qi[:, [0, 1, 2]], qi[:, [0, 2, 3]]]).astype(np.int32)
    return verts.astype(np.float64), faces
