"""A Python client for the grasp service (``python -m shapegrasp.serve``).

    from shapegrasp.client import GraspClient

    client = GraspClient("http://127.0.0.1:8080")
    res = client.grasp(rgb, depth, camera, in_points=[[412, 300]], object="mug", task="pick up",
                       camera_to_base=T_base_camera)
    pose = res.pose("base")            # geometry_msgs/PoseStamped fields
    res.opening_m, res.approach("base")

``rgb`` / ``depth`` / ``camera`` are file paths or in-memory data: an RGB uint8 array
(sent as PNG), a depth array (uint16 millimetres as 16-bit PNG, float metres as .npy), a
camera dict (fx, fy, cx, cy, ...). A refused or failed request raises :class:`GraspError`
with the server's one-line message, its HTTP status, error type and stage.
"""
from __future__ import annotations

import io
import json
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

DEFAULT_TIMEOUT_S = 300.0


class GraspError(RuntimeError):
    """The service refused or failed the request (``status``: HTTP status; ``type``, ``stage``:
    the server's error type and the stage it came from; ``retryable``: worth sending again)."""

    def __init__(self, message: str, *, status: int | None = None, type_: str | None = None,
                 stage: str | None = None, request_id: str | None = None, body: Any = None) -> None:
        super().__init__(message)
        self.status, self.type, self.stage, self.request_id, self.body = status, type_, stage, request_id, body

    @property
    def retryable(self) -> bool:
        return self.status in (502, 503, 504) or self.status is None


class GraspResult(dict):
    """The service's answer (the content of result.json plus ``request_id``, ``run_dir``), with
    helpers for the robot-convention pose (``grasp_pose``)."""

    @property
    def grasp_pose(self) -> dict[str, Any]:
        gp = self.get("grasp_pose")
        if not gp:
            raise KeyError("no grasp was planned (planner=none?): the answer has no grasp_pose")
        return gp

    def pose(self, frame: str = "camera") -> dict[str, Any]:
        """The PoseStamped dict in ``frame`` ('camera', 'base' with camera_to_base, 'world' when the
        camera file had camera_to_world)."""
        gp = self.grasp_pose
        if frame not in gp:
            raise KeyError(f"no grasp pose in frame {frame!r} (have: "
                           f"{', '.join(k for k in ('camera', 'base', 'world') if k in gp)}); "
                           f"send camera_to_base for the base frame")
        return gp[frame]

    def position(self, frame: str = "camera") -> np.ndarray:
        p = self.pose(frame)["pose"]["position"]
        return np.array([p["x"], p["y"], p["z"]])

    def quaternion(self, frame: str = "camera") -> np.ndarray:
        """(x, y, z, w)."""
        q = self.pose(frame)["pose"]["orientation"]
        return np.array([q["x"], q["y"], q["z"], q["w"]])

    def approach(self, frame: str = "camera") -> np.ndarray:
        a = self.grasp_pose["approach"][frame]
        return np.array([a["x"], a["y"], a["z"]])

    @property
    def opening_m(self) -> float:
        return float(self.grasp_pose["gripper_opening_m"])

    @property
    def part(self) -> dict[str, Any]:
        """The grasped part: ``selected`` (id, label, score, ...)."""
        return dict(self.get("selected") or {})


def _image_file(name: str, value: Any) -> tuple[str, bytes, str]:
    """(filename, bytes, content type) for an image/array argument: a path or an array."""
    if isinstance(value, (str, Path)):
        p = Path(value).expanduser()
        return p.name, p.read_bytes(), "application/octet-stream"
    if isinstance(value, (bytes, bytearray)):
        return name, bytes(value), "application/octet-stream"
    arr = np.asarray(value)
    if arr.dtype == np.uint8 and arr.ndim == 3 and arr.shape[2] == 3 or arr.dtype == np.uint16 and arr.ndim == 2:
        import cv2

        ok, buf = cv2.imencode(".png", cv2.cvtColor(arr, cv2.COLOR_RGB2BGR) if arr.ndim == 3 else arr)
        if not ok:
            raise ValueError(f"{name}: could not encode the array as PNG")
        return f"{name}.png", buf.tobytes(), "image/png"
    out = io.BytesIO()
    np.save(out, arr, allow_pickle=False)
    return f"{name}.npy", out.getvalue(), "application/octet-stream"


def _camera_file(value: Any) -> tuple[str, bytes, str]:
    if isinstance(value, (str, Path)):
        p = Path(value).expanduser()
        return p.name, p.read_bytes(), "application/json"
    data = value.model_dump() if hasattr(value, "model_dump") else dict(value)
    return "camera.json", json.dumps({k: np.asarray(v).tolist() if isinstance(v, np.ndarray) else v
                                      for k, v in data.items()}).encode(), "application/json"


class GraspClient:
    """Talks to one grasp service; keeps one HTTP connection pool (close it, or use ``with``)."""

    def __init__(self, url: str = "http://127.0.0.1:8080", *, timeout: float = DEFAULT_TIMEOUT_S) -> None:
        import httpx

        self.url = url.rstrip("/")
        self._http = httpx.Client(base_url=self.url, timeout=timeout)

    def __enter__(self) -> GraspClient:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        self._http.close()

    def health(self) -> dict[str, Any]:
        """``GET /health``: status, worker count and states."""
        return self._answer(self._send("GET", "/health"))

    def grasp(self, rgb: Any, depth: Any, camera: Any, in_points: Sequence[Sequence[float]], object: str,
              task: str, *, options: Mapping[str, Any] | None = None, camera_to_base: Any = None,
              object_attributes: Sequence[str] | None = None, pictures: bool = False,
              camera_frame_id: str | None = None, base_frame_id: str | None = None,
              stamp_s: float | None = None, mask: Any = None, confidence: Any = None,
              timeout: float | None = None) -> GraspResult:
        """``POST /grasp`` with one frame; the answer, or GraspError with the server's message.
        ``options``: the per-request options the service allows (``{"decomp": "2d"}``; its
        ``/health`` lists them)."""
        files = {"rgb": _image_file("rgb", rgb), "depth": _image_file("depth", depth), "camera": _camera_file(camera)}
        for name, value in (("mask", mask), ("confidence", confidence)):
            if value is not None:
                files[name] = _image_file(name, value)
        data: dict[str, str] = {"in_points": json.dumps(np.asarray(in_points).tolist()), "object": object,
                                "task": task, "pictures": "true" if pictures else "false"}
        if options:
            data["options"] = json.dumps(dict(options))
        if camera_to_base is not None:
            data["camera_to_base"] = json.dumps(np.asarray(camera_to_base, dtype=float).tolist())
        if object_attributes:
            data["object_attributes"] = json.dumps(list(object_attributes))
        for key, value in (("camera_frame_id", camera_frame_id), ("base_frame_id", base_frame_id),
                           ("stamp_s", stamp_s)):
            if value is not None:
                data[key] = str(value)
        kw: dict[str, Any] = {"files": files, "data": data}
        if timeout is not None:
            kw["timeout"] = timeout
        return GraspResult(self._answer(self._send("POST", "/grasp", **kw)))

    def _send(self, method: str, path: str, **kw: Any) -> Any:
        import httpx

        try:
            return self._http.request(method, path, **kw)
        except httpx.TimeoutException as exc:
            raise GraspError(f"no answer from {self.url}{path} in time ({type(exc).__name__})") from None
        except httpx.TransportError as exc:
            raise GraspError(f"cannot reach the grasp service at {self.url}: {exc}") from None

    @staticmethod
    def _answer(response: Any) -> dict[str, Any]:
        try:
            body = response.json()
        except ValueError:
            body = None
        if response.status_code >= 400:
            msg = body.get("error") if isinstance(body, Mapping) else None
            raise GraspError(msg or f"HTTP {response.status_code}: {response.text[:200]}",
                             status=response.status_code,
                             type_=body.get("type") if isinstance(body, Mapping) else None,
                             stage=body.get("stage") if isinstance(body, Mapping) else None,
                             request_id=body.get("request_id") if isinstance(body, Mapping) else None, body=body)
        if not isinstance(body, dict):
            raise GraspError(f"the service answered HTTP {response.status_code} without a JSON object",
                             status=response.status_code)
        return body
