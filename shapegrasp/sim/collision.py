"""Collision checks for arm motions: the Jaco's collision shapes (from its URDF) against the
scene as the camera observed it (python-fcl).

The robot: every ``<collision>`` shape of ``assets/j2n6s300.urdf`` (capsules, cylinders,
spheres, boxes) as an FCL object placed by the forward kinematics of SAPIEN's Pinocchio
model. Self-collision is checked between link pairs that are not adjacent in the kinematic
tree and that do not already touch at the home configuration (the way a MoveIt SRDF
disables "adjacent" and "default" pairs). The scene: the depth image back-projected to the
world (``camera_to_world``), every valid pixel; the table is the observed support height
(the most common height of the observed points, nothing from the simulator) as a
half-space. What stands above the table is kept as columns: per ``voxel_m`` square of the
table the highest observed point, filled down to the table (a camera sees a thing's top and
one side; what rests on a table fills the space below what is seen of it). Pixels of the
object being grasped (its mask) can be left out of a cloud: the hand must reach them.

A check names what each group of links is tested against (:data:`ARM`: links 1-6, :data:`HAND`:
the palm, :data:`FINGERS`): ``{"arm": ("table", "scene"), "hand": ("neighbours",)}``.
"""
from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from typing import Any

import numpy as np

from .jaco import FINGER_LINKS, N_ARM, Jaco, pose_to_matrix
from .jaco_urdf import ASSET

ARM, HAND, FINGERS = "arm", "hand", "fingers"  # the link groups a check names: links 1-6, the palm, the fingers
TABLE = "table"

# links that stand on the table (the base) and whose contact with it is no collision
ON_TABLE = ("j2n6s300_link_base", "j2n6s300_link_1")


def _rpy(r: float, p: float, y: float) -> np.ndarray:
    from scipy.spatial.transform import Rotation

    return Rotation.from_euler("xyz", [r, p, y]).as_matrix()


def urdf_shapes(path: Any = ASSET) -> list[tuple[str, Any, np.ndarray]]:
    """(link name, fcl geometry, 4x4 shape pose in the link frame) for each collision shape of a URDF."""
    import fcl

    out = []
    for link in ET.parse(str(path)).getroot().iter("link"):
        for col in link.iter("collision"):
            o = col.find("origin")
            T = np.eye(4)
            if o is not None:
                T[:3, 3] = [float(v) for v in o.get("xyz", "0 0 0").split()]
                T[:3, :3] = _rpy(*[float(v) for v in o.get("rpy", "0 0 0").split()])
            g = col.find("geometry")[0]
            if g.tag == "capsule":
                geom = fcl.Capsule(float(g.get("radius")), float(g.get("length")))
            elif g.tag == "cylinder":
                geom = fcl.Cylinder(float(g.get("radius")), float(g.get("length")))
            elif g.tag == "sphere":
                geom = fcl.Sphere(float(g.get("radius")))
            elif g.tag == "box":
                geom = fcl.Box(*[float(v) for v in g.get("size").split()])
            else:
                raise ValueError(f"collision geometry {g.tag!r} of {link.get('name')} is not supported")
            out.append((link.get("name"), geom, T))
    return out


def observed_cloud(depth: np.ndarray, intrinsics: Any, camera_to_world: np.ndarray, voxel_m: float,
                   exclude: np.ndarray | None = None) -> np.ndarray:
    """(N, 3) world points of every valid depth pixel (not in ``exclude``), one per ``voxel_m`` cube
    (its centre; ``voxel_m`` 0: every point as measured)."""
    d = np.asarray(depth, dtype=np.float64)
    ok = np.isfinite(d) & (d > 0)
    if exclude is not None:
        ok &= ~np.asarray(exclude, dtype=bool)
    v, u = np.nonzero(ok)
    z = d[v, u]
    pts = np.column_stack([(u - intrinsics.cx) * z / intrinsics.fx, (v - intrinsics.cy) * z / intrinsics.fy, z])
    C = np.asarray(camera_to_world, dtype=np.float64)
    pts = pts @ C[:3, :3].T + C[:3, 3]
    if len(pts) == 0 or voxel_m <= 0:
        return pts
    keys = np.floor(pts / voxel_m).astype(np.int64)
    _, first = np.unique(keys, axis=0, return_index=True)
    return (np.floor(pts[first] / voxel_m) + 0.5) * voxel_m


def support_height(points: np.ndarray, bin_m: float = 0.005) -> float:
    """The most common height of the observed points (the table fills most of the view)."""
    z = points[:, 2]
    hist, edges = np.histogram(z, bins=max(1, int(np.ceil((z.max() - z.min()) / bin_m))))
    k = int(np.argmax(hist))
    band = z[(z >= edges[k]) & (z <= edges[k + 1])]
    return float(np.median(band))


@dataclass
class SceneCloud:
    """The observed scene: points above the table (world, m), the table height, and the
    columns standing on it (per ``voxel_m`` square of the table, its highest point)."""

    points: np.ndarray
    table_z: float
    voxel_m: float

    def columns(self) -> np.ndarray:
        """(N, 3) the highest point observed in each occupied square (where it was seen, not the
        square's centre: a column stands at most half a square beyond what the camera saw)."""
        if len(self.points) == 0:
            return np.zeros((0, 3))
        keys = np.floor(self.points[:, :2] / self.voxel_m).astype(np.int64)
        _, inv = np.unique(keys, axis=0, return_inverse=True)
        order = np.lexsort((-self.points[:, 2], inv.ravel()))  # by square, highest first
        first = order[np.r_[True, np.diff(inv.ravel()[order]) != 0]]
        return self.points[first]


def observed_table_height(depth: np.ndarray, intrinsics: Any, camera_to_world: np.ndarray) -> float:
    """The table's height (world z, m) as the camera saw it: the most common height of the depth."""
    pts = observed_cloud(depth, intrinsics, camera_to_world, 0.0)
    if len(pts) == 0:
        raise ValueError("the depth image has no valid pixel: no scene to plan in")
    return support_height(pts)


def scene_cloud(depth: np.ndarray, intrinsics: Any, camera_to_world: np.ndarray, *, voxel_m: float = 0.01,
                exclude: np.ndarray | None = None, table_band_m: float = 0.01) -> SceneCloud:
    """The scene as observed: the table height and the points standing above it."""
    table = observed_table_height(depth, intrinsics, camera_to_world)
    pts = observed_cloud(depth, intrinsics, camera_to_world, 0.0, exclude)
    return SceneCloud(pts[pts[:, 2] > table + table_band_m], table, voxel_m)


class CollisionChecker:
    """Arm configurations against themselves, the table and observed scene clouds.

    ``margins`` gives a cloud (or ``"table"``) its own clearance in metres (default ``margin_m``)."""

    def __init__(self, jaco: Jaco, clouds: dict[str, SceneCloud], margin_m: float = 0.01,
                 margins: dict[str, float] | None = None) -> None:
        import fcl

        self.jaco = jaco
        margins = margins or {}
        self.shapes = []
        for name, geom, T in urdf_shapes():
            self.shapes.append((jaco.link_index[name], name, T, fcl.CollisionObject(geom, fcl.Transform())))
        self.group = {name: FINGERS if name in FINGER_LINKS else HAND if name == "j2n6s300_end_effector" else ARM
                      for _, name, _, _ in self.shapes}
        self.managers: dict[str, Any] = {}
        self.table_z = next(iter(clouds.values())).table_z if clouds else None
        # everything at or below the table top (plus the margin) is table: z <= table_z + margin
        self.table = None if self.table_z is None else fcl.CollisionObject(
            fcl.Halfspace(np.array([0.0, 0.0, 1.0]), self.table_z + margins.get(TABLE, margin_m)), fcl.Transform())
        self.n_boxes: dict[str, int] = {}
        for key, cloud in clouds.items():
            m = fcl.DynamicAABBTreeCollisionManager()
            pad = margins.get(key, margin_m)
            side = cloud.voxel_m + 2 * pad
            objs = []
            for x, y, top in cloud.columns():
                h = top - cloud.table_z + pad  # from the table top up to the highest point, plus the margin
                objs.append(fcl.CollisionObject(fcl.Box(side, side, h),
                                                fcl.Transform(np.array([x, y, cloud.table_z + h / 2]))))
            m.registerObjects(objs)
            m.setup()
            self.managers[key] = m
            self.n_boxes[key] = len(objs)
        self.checks = 0
        self.self_pairs = self._self_pairs()

    def _self_pairs(self) -> list[tuple[int, int]]:
        """Shape pairs of links that are neither parent and child nor touching at home."""
        parent = {j.get_child_link().name: (j.get_parent_link().name if j.get_parent_link() else None)
                  for j in self.jaco.robot.get_joints()}
        def adjacent(a: str, b: str) -> bool:
            return a == b or parent.get(a) == b or parent.get(b) == a or (
                parent.get(a) is not None and parent.get(a) == parent.get(b) and "finger" not in a + b
                and "thumb" not in a + b)
        pairs = [(i, k) for i in range(len(self.shapes)) for k in range(i + 1, len(self.shapes))
                 if not adjacent(self.shapes[i][1], self.shapes[k][1])]
        from .jaco import HOME

        self._place(HOME, 0.0)
        return [(i, k) for i, k in pairs if not self._touch(i, k)]

    def _place(self, arm_q: np.ndarray, closure: float) -> None:
        import fcl

        self.jaco.pm.compute_forward_kinematics(self.jaco.full_q(arm_q, closure))
        poses: dict[int, np.ndarray] = {}
        for idx, _, T, obj in self.shapes:
            if idx not in poses:
                poses[idx] = self.jaco.base @ pose_to_matrix(self.jaco.pm.get_link_pose(idx))
            W = poses[idx] @ T
            obj.setTransform(fcl.Transform(W[:3, :3], W[:3, 3]))

    def _touch(self, i: int, k: int) -> bool:
        import fcl

        return fcl.collide(self.shapes[i][3], self.shapes[k][3], fcl.CollisionRequest()) > 0

    def collisions(self, arm_q: np.ndarray, against: dict[str, tuple[str, ...]], closure: float = 0.0,
                   self_check: bool = True, first: bool = True) -> list[str]:
        """What the arm at ``arm_q`` collides with, as 'link -> table|self:<link>|<cloud>' (empty: free).

        ``against`` maps a link group (``arm``, ``hand``, ``fingers``) to what it is checked
        against: ``table`` and cloud names."""
        import fcl

        self.checks += 1
        self._place(np.asarray(arm_q, dtype=np.float64)[:N_ARM], closure)
        hits: list[str] = []
        if self_check:
            for i, k in self.self_pairs:
                if self._touch(i, k):
                    hits.append(f"{self.shapes[i][1][9:]} -> self:{self.shapes[k][1][9:]}")
                    if first:
                        return hits
        for _, name, _, obj in self.shapes:
            for what in against.get(self.group[name], ()):
                if what == TABLE:
                    hit = self.table is not None and name not in ON_TABLE and \
                        fcl.collide(obj, self.table, fcl.CollisionRequest()) > 0
                else:
                    m = self.managers.get(what)
                    if m is None:
                        continue
                    data = fcl.CollisionData(request=fcl.CollisionRequest())
                    m.collide(obj, data, fcl.defaultCollisionCallback)
                    hit = bool(data.result.is_collision)
                if hit:
                    hits.append(f"{name[9:]} -> {what}")
                    if first:
                        return hits
        return hits
