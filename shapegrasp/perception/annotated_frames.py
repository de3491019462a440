"""Hand-annotated real frames (benchmarks/real_frames/*.json): object polygons drawn back to
front, the in-points a user would click, and per part task the accepted part region; and the
two mask scores the real-frame benchmark and tests report (IoU against the annotation, and
leak: the share of a mask lying on the other annotated objects)."""
from __future__ import annotations

import hashlib
import json
import tempfile
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from ..errors import InputError


@dataclass
class AnnotatedObject:
    frame: str
    id: str
    name: str
    category: str
    in_points: list[tuple[int, int]]
    mask: np.ndarray  # (H, W) bool: the visible object (what lies in front of it is cut out)
    task: str | None = None
    part: str | None = None
    accepted: np.ndarray | None = None  # (H, W) bool: the part region the grasp should land on


@dataclass
class AnnotatedFrame:
    name: str
    rgb: Path
    depth: Path
    camera: Path
    confidence: Path | None
    objects: list[AnnotatedObject]

    def others(self, obj: AnnotatedObject) -> np.ndarray:
        """The union of the other objects' visible masks."""
        out = np.zeros_like(obj.mask)
        for o in self.objects:
            if o is not obj:
                out |= o.mask
        return out


def _poly(points, shape) -> np.ndarray:
    img = np.zeros(shape, np.uint8)
    cv2.fillPoly(img, [np.asarray(points, np.int32).reshape(-1, 1, 2)], 1)
    return img.astype(bool)


def _image_shape(path: Path) -> tuple[int, int]:
    img = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if img is None:
        raise InputError(f"cannot read the annotated frame's image {path}")
    return img.shape[:2]


def load_annotations(annotations: str | Path, frames_dir: str | Path | None = None) -> list[AnnotatedFrame]:
    """The frames of one annotation file, read from ``frames_dir`` (default: the file's
    ``folder``, relative to the repository root). Raises InputError when a frame is missing."""
    ann_path = Path(annotations)
    doc = json.loads(ann_path.read_text())
    root = ann_path.resolve().parents[2]  # benchmarks/real_frames/X.json -> the repository
    folder = Path(frames_dir) if frames_dir is not None else root / doc["folder"]
    if not folder.is_dir():
        raise InputError(f"frames folder {folder} does not exist")
    if "camera" in doc:  # intrinsics written in the annotation (the dataset's own file uses other keys)
        text = json.dumps({k: doc["camera"][k] for k in ("fx", "fy", "cx", "cy", "depth_scale")})
        camera = Path(tempfile.gettempdir()) / f"shapegrasp_camera_{hashlib.sha1(text.encode()).hexdigest()[:12]}.json"
        camera.write_text(text)
    else:
        camera = folder / doc["camera_file"]
    frames = []
    for name, fr in doc["frames"].items():
        rgb = folder / fr["rgb"]
        if not rgb.is_file():
            raise InputError(f"frame {name}: {rgb} does not exist")
        shape = _image_shape(rgb)
        objects = []
        for o in fr["objects"]:
            if "mask_file" in o:
                mask = cv2.imread(str(folder / o["mask_file"]), cv2.IMREAD_GRAYSCALE) > 127
            else:
                mask = _poly(o["polygon"], shape)
                for hole in o.get("holes", []):
                    mask &= ~_poly(hole, shape)
            task = o.get("task") or {}
            objects.append(AnnotatedObject(
                frame=name, id=o["id"], name=o["name"], category=o["category"],
                in_points=[(int(u), int(v)) for u, v in o["in_points"]], mask=mask,
                task=task.get("task"), part=task.get("part"),
                accepted=_poly(task["accepted"], shape) if task else None))
        for i, obj in enumerate(objects):  # back to front: what comes later covers it
            for front in objects[i + 1:]:
                obj.mask &= ~front.mask
        frames.append(AnnotatedFrame(name=name, rgb=rgb, depth=folder / fr["depth"], camera=camera,
                                     confidence=folder / fr["confidence"] if "confidence" in fr else None,
                                     objects=objects))
    return frames


def iou(a: np.ndarray, b: np.ndarray) -> float:
    union = int((a | b).sum())
    return float((a & b).sum()) / union if union else 0.0


def leak(mask: np.ndarray, others: np.ndarray) -> float:
    """The share of ``mask`` lying on other annotated objects."""
    area = int(mask.sum())
    return float((mask & others).sum()) / area if area else 0.0
