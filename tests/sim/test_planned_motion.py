"""Collision-aware arm motion: the collision model comes from the camera's depth, the planned
path goes round a neighbour that blocks the straight move from home, the arm follows it and
lifts; a grasp whose every path collides gives way and says why in ``tried``."""
from __future__ import annotations

import numpy as np
import pytest
from support.plugins import build_plugin, make_context
from support.sim_objects import box_spec, episode_config, top_down

from shapegrasp.artifacts import GraspPose, ObjectMask, Observation
from shapegrasp.errors import InputError
from shapegrasp.sim.collision import ARM, FINGERS, HAND, TABLE, CollisionChecker, SceneCloud, scene_cloud
from shapegrasp.sim.handle import PlacedObject, SimulationHandle
from shapegrasp.sim.object_spec import ObjectSpec, PartSpec

pytestmark = [pytest.mark.sim]

TOWER_X = -0.10  # between the robot (base at x = -0.5) and the target at the origin


def tower_spec(height: float = 0.22) -> ObjectSpec:
    return ObjectSpec(object_id="tower", category="box", parts=[
        PartSpec(name="body", shape="box", size=(0.03, 0.06, height / 2), position=(0.0, 0.0, height / 2),
                 color=(0.2, 0.3, 0.8), density=3000.0)])


def _observe(handle: SimulationHandle) -> tuple[Observation, ObjectMask]:
    """What the overhead camera sees of the handle's world: RGB-D, and the target's mask."""
    from shapegrasp.sim.camera import Camera, overhead_pose
    from shapegrasp.sim.scene_builder import build_world, pose_from_tuple

    world = build_world(handle.object_spec, pose_from_tuple(handle.object_pose), timestep=handle.timestep,
                        render=True, clutter=[(c.spec, pose_from_tuple(c.pose)) for c in handle.clutter])
    c2w = overhead_pose(handle.table_center_xy, handle.table_top_z, 0.9, 10.0)  # high enough to see the tower
    cam = Camera(world.scene, c2w, 200, 150, 50.0)
    frame = cam.render()
    mask = np.isin(frame.shape_ids, list(world.render_ids))
    v, u = np.argwhere(mask).mean(axis=0).round().astype(int)
    obs = Observation(rgb=frame.rgb, depth=frame.depth, intrinsics=cam.intrinsics, in_points=[(int(u), int(v))],
                      object_name="box", task="pick up", camera_to_world=c2w)
    return obs, ObjectMask(mask=mask, method="rendered")


def _grasp(T: np.ndarray, node: str = "n0", **kw) -> GraspPose:
    return GraspPose(node_id=node, pixel=(0.0, 0.0), position_camera_m=(0.0, 0.0, 0.5),
                     rotation_camera=np.eye(3).tolist(), yaw_deg=0.0, width_m=0.04, part_width_m=0.03,
                     position_world_m=tuple(T[:3, 3]), rotation_world=T[:3, :3].tolist(), **kw)


def _blocked_world(height: float = 0.22) -> SimulationHandle:
    tower = PlacedObject(spec=tower_spec(height), pose=(TOWER_X, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0))
    return SimulationHandle(object_spec=box_spec(), object_pose=(0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0),
                            seed=0, clutter=[tower])


def test_observed_scene_is_columns_on_the_observed_table():
    pts = np.array([[0.0, 0.0, 0.10], [0.001, 0.002, 0.05], [0.2, 0.0, 0.03]])
    cols = SceneCloud(pts, 0.0, 0.01).columns()
    assert len(cols) == 2 and sorted(map(tuple, cols.round(3).tolist())) == [(0.0, 0.0, 0.1), (0.2, 0.0, 0.03)]
    # a flat table 0.6 m below a camera looking straight down, and a 5 cm block on it
    from shapegrasp.sim.camera import intrinsics_for, look_at

    K = intrinsics_for(120, 90, 45.0)
    C = look_at([0.0, 0.0, 0.6], [0.0, 0.0, 0.0], image_down_hint=(-1.0, 0.0, 0.0))
    depth = np.full((90, 120), 0.6 - 0.012, np.float32)  # table top at z = 0.012
    depth[40:50, 55:65] = 0.6 - 0.062
    depth[0:3, :] = np.nan
    cloud = scene_cloud(depth, K, C, voxel_m=0.01)
    assert cloud.table_z == pytest.approx(0.012, abs=1e-4)
    assert len(cloud.points) > 0 and np.allclose(cloud.points[:, 2], 0.062, atol=0.006)
    mask = np.zeros(depth.shape, bool)
    mask[40:50, 55:65] = True
    assert len(scene_cloud(depth, K, C, exclude=mask).points) == 0


@pytest.mark.slow
def test_checker_sees_the_observed_tower_on_the_straight_move_and_the_planner_goes_round():
    from shapegrasp.sim.arm_plan import APPROACH, ArmPlanner, MotionConfig
    from shapegrasp.sim.grasp_plan import GraspLiftSettings, grasp_target, plan
    from shapegrasp.sim.motion import first_collision, plan_joint_path

    handle = _blocked_world()
    obs, mask = _observe(handle)
    planner = ArmPlanner(handle, obs, mask.mask, MotionConfig.from_params(GraspLiftSettings()))
    assert planner.table_z == pytest.approx(handle.table_top_z, abs=2e-3)  # from the depth, not the simulator
    cfg = episode_config(frames=0)
    T, _ = grasp_target(top_down((0.0, 0.0, 0.04), (0.0, 1.0)), cfg, planner.table_z)
    direct, _ = plan(planner.jaco, T, cfg, np.random.default_rng(0), planner.table_z)
    home, pre = direct.approach
    hits = first_collision(planner.checker, [home, pre], APPROACH)
    assert hits and hits[0].split(" -> ")[1] in ("scene", "scene_hand"), hits  # the straight move runs into the tower
    res = plan_joint_path(planner.checker, home, pre, APPROACH, time_limit_s=5.0)
    assert res.path is not None, res.reason
    assert res.details["sampled"] and len(res.path) > 2
    assert not first_collision(planner.checker, res.path, APPROACH, step=0.005)
    assert np.allclose(res.path[0], home) and np.allclose(res.path[-1], pre)


@pytest.mark.slow
def test_the_planned_path_goes_round_the_neighbour_and_the_lift_succeeds(tmp_path):
    handle = _blocked_world()
    obs, mask = _observe(handle)
    grasp = _grasp(top_down((0.0, 0.0, 0.04), (0.0, 1.0)), label="body")
    direct = build_plugin("executor", "jaco_sim", context=make_context(tmp_path / "d"), hold_s=0.3,
                          gif_frames=0, motion="direct").run(observation=obs, grasp=grasp, simulation=handle)
    assert not direct.success and direct.details["cause"] == "collision on approach", direct.reason
    assert any("clutter_0" in h for h in direct.details["approach_collision"])
    # the straight move goes by the table the camera saw, not the simulator's own height
    from shapegrasp.sim.collision import observed_table_height

    assert direct.details["table_z"] == pytest.approx(
        observed_table_height(obs.depth, obs.intrinsics, obs.camera_to_world), abs=1e-5)
    nearer = obs.model_copy(update={"depth": obs.depth - 0.004})  # a camera that reads 4 mm short
    shifted = build_plugin("executor", "jaco_sim", context=make_context(tmp_path / "d2"), hold_s=0.3,
                           gif_frames=0, motion="direct").run(observation=nearer, grasp=grasp, simulation=handle)
    assert shifted.details["table_z"] > handle.table_top_z + 0.002  # its table, not the simulator's
    blind = obs.model_copy(update={"depth": np.full_like(obs.depth, np.nan)})  # no valid depth: one line, early
    for motion in ("direct", "planned"):
        ex = build_plugin("executor", "jaco_sim", context=make_context(tmp_path / f"b_{motion}"), motion=motion)
        with pytest.raises(InputError, match=r"^executor jaco_sim.*the depth image has no valid pixel[^\n]*$"):
            ex.run(observation=blind, grasp=grasp, simulation=handle, mask=mask)
    ex = build_plugin("executor", "jaco_sim", context=make_context(tmp_path / "p"), hold_s=0.3, gif_frames=0,
                      plan_time_s=5.0)
    out = ex.run(observation=obs, grasp=grasp, simulation=handle, mask=mask)
    assert out.success, out.reason
    assert out.lift_height_m > 0.05 and out.pinched and out.tried == []
    motion = out.details["motion"]
    assert motion["planner"] == "RRTConnect" and not motion["direct"] and motion["waypoints"] > 2
    assert motion["palm_checked_on_descent"] and motion["boxes"]["scene"] > 10
    assert max(out.details["neighbours_moved_m"].values()) < 0.005  # the tower was not touched
    phases = out.trajectory["phases"]
    assert [p["phase"] for p in phases] == ["approach", "descend", "close", "lift"]
    assert len(phases[0]["waypoints"]) == motion["waypoints"] and len(out.trajectory["joints"]) == 6
    assert out.details["pregrasp_tracking_error_m"] < 0.01  # the arm followed the path to the pre-grasp


@pytest.mark.slow
def test_a_grasp_whose_every_path_collides_gives_way_and_says_why(tmp_path):
    handle = _blocked_world()
    obs, mask = _observe(handle)
    # 12 cm down into the tower: its pre-grasp and descent run through what the camera saw
    buried = _grasp(top_down((TOWER_X, 0.0, 0.10), (0.0, 1.0)), node="n0", label="body")
    ok = _grasp(top_down((0.0, 0.0, 0.04), (0.0, 1.0)), node="n1", label="body")
    buried.alternatives = [ok]
    ex = build_plugin("executor", "jaco_sim", context=make_context(tmp_path), hold_s=0.3, gif_frames=0,
                      plan_time_s=2.0)
    out = ex.run(observation=obs, grasp=buried, simulation=handle, mask=mask)
    assert [t["node_id"] for t in out.tried] == ["n0"] and out.tried[0]["plan_s"] > 0
    assert "collides" in out.tried[0]["reason"] or "collision" in out.tried[0]["reason"], out.tried
    assert out.success, out.reason  # the next part's grasp was planned and lifted
    assert out.attempts[0]["node_id"] == "n1"
    alone = ex.run(observation=obs, grasp=buried.model_copy(update={"alternatives": []}), simulation=handle,
                   mask=mask)
    assert not alone.attempted and not alone.success and alone.details["cause"] == "no plan"
    assert alone.reason.startswith("no grasp could be planned (1 tried)") and len(alone.tried) == 1


def test_self_collision_pairs_exclude_neighbours_and_home_touching_links():
    from shapegrasp.sim.jaco import HOME, Jaco
    from shapegrasp.sim.scene_builder import new_scene

    base = np.eye(4)
    base[:3, 3] = (-0.5, 0.0, 0.0)
    checker = CollisionChecker(Jaco(new_scene(1 / 250, render=False), base), {})
    names = {(checker.shapes[i][1], checker.shapes[k][1]) for i, k in checker.self_pairs}
    assert ("j2n6s300_link_1", "j2n6s300_link_2") not in names and len(names) > 20
    assert checker.collisions(HOME, {ARM: (TABLE,), HAND: (TABLE,), FINGERS: (TABLE,)}) == []
    folded = HOME.copy()
    folded[1] += 2.0  # the shoulder swings the hand down onto the base
    assert checker.jaco.within_limits(folded)
    hits = checker.collisions(folded, {}, first=False)
    assert "link_base -> self:end_effector" in hits and all("self:" in h for h in hits)
