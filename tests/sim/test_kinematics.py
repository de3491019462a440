"""The Jaco model: URDF in sync with its generator, forward and inverse kinematics agree."""
from __future__ import annotations

import numpy as np
import pytest

from shapegrasp.sim.jaco import SEEDS, Jaco, pose_error, pose_to_matrix
from shapegrasp.sim.jaco_urdf import ASSET, D1, D2, LIMITS, generate_urdf
from shapegrasp.sim.scene_builder import new_scene

from sim_objects import top_down


@pytest.fixture(scope="module")
def jaco():
    scene = new_scene(1 / 250, render=False)
    base = np.eye(4)
    base[:3, 3] = [-0.5, 0.0, 0.0]
    return Jaco(scene, base)


def test_urdf_file_matches_generator():
    assert ASSET.read_text() == generate_urdf()
    assert "<visual>" not in generate_urdf(visuals=False)


def test_dh_geometry_arm_straight_up(jaco):
    # DH q2 = 90 deg, q3 = -90 deg: upper arm and forearm point straight up; the elbow is D1 + D2 high
    q = np.radians([0.0, 90.0, -90.0, 0.0, 0.0, 0.0])
    elbow = jaco.fk(q, link="j2n6s300_link_4")
    assert np.allclose(elbow[:3, 3], [-0.5, -0.0098, D1 + D2], atol=1e-5)


def test_pinocchio_fk_matches_physx_links(jaco):
    rng = np.random.default_rng(3)
    for _ in range(5):
        q = np.array([rng.uniform(lo, hi) for lo, hi in LIMITS]) * 0.5
        jaco.teleport(q)
        for name in ("j2n6s300_link_4", "j2n6s300_pinch", "j2n6s300_thumb_distal"):
            physx = pose_to_matrix(jaco.links[name].entity_pose)
            dp, dr = pose_error(physx, jaco.fk(q, link=name))
            assert dp < 1e-4 and dr < 2e-3  # float32 poses in PhysX


@pytest.mark.parametrize("xyz,yaw", [((0.0, 0.0, 0.05), 0.0), ((0.1, 0.12, 0.03), 1.0),
                                     ((-0.12, -0.1, 0.08), 2.0), ((0.15, -0.15, 0.15), -0.7),
                                     ((0.0, 0.2, 0.25), 3.0)])
def test_ik_reaches_table_poses(jaco, xyz, yaw):
    T = top_down(xyz, (np.cos(yaw), np.sin(yaw)))
    rng = np.random.default_rng(0)
    q = jaco.ik(T, SEEDS + [rng.uniform(-np.pi, np.pi, 6) for _ in range(8)], table_top_z=0.0)
    assert q is not None
    dp, dr = pose_error(jaco.fk(q), T)
    assert dp < 1e-3 and dr < 1e-2
    assert jaco.within_limits(q)


def test_ik_rejects_unreachable_pose(jaco):
    T = top_down((1.5, 0.0, 0.05), (0.0, 1.0))
    assert jaco.ik(T, SEEDS, table_top_z=0.0) is None
