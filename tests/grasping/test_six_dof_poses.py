"""The robot-convention grasp pose (result.json's and the service's ``grasp_pose``) carries each
ranked candidate's full orientation, approach and score."""
import numpy as np

from shapegrasp.grasping.poses import matrix_from_quaternion, robot_grasp_pose


def _grasp(rot, score, strategy):
    return {"position_camera_m": [0.0, 0.0, 0.5], "rotation_camera": np.asarray(rot).tolist(), "width_m": 0.05,
            "node_id": "rect0", "strategy": strategy, "score": score}


def test_every_candidate_has_its_orientation_approach_and_score():
    down = np.eye(3)  # approach along the camera's z
    side = np.array([[1.0, 0, 0], [0, 0, -1.0], [0, 1.0, 0]])  # columns x, y, z: approach (z) = (0, -1, 0)
    g = {**_grasp(down, 0.9, "top_down"), "candidates": [_grasp(side, 0.7, "camera_side")]}
    t = np.eye(4)
    t[:3, 3] = [0.1, 0.0, 0.0]
    out = robot_grasp_pose(g, camera_to_base=t)
    assert out["strategy"] == "top_down" and out["score"] == 0.9
    (c,) = out["candidates"]
    assert c["rank"] == 2 and c["strategy"] == "camera_side" and c["score"] == 0.7
    assert c["approach"]["camera"] == {"x": 0.0, "y": -1.0, "z": 0.0}
    q = c["camera"]["pose"]["orientation"]
    assert np.allclose(matrix_from_quaternion([q["x"], q["y"], q["z"], q["w"]]), side)
    assert c["base"]["pose"]["position"]["x"] == 0.1
    assert "candidates" not in c
