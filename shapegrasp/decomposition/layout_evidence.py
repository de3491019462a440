"""Evidence about a decomposition that the paper's selection rule ignores.

The paper picks C3D when it has at most omega parts and the depth is trustworthy. Both
can hold while the 3D layout is a viewing artefact: a cup seen obliquely cut into strips
that run along the line of sight, slivers of a wall. Such parts have no counterpart in
the other branch's layout, which is made from a different input (the mask's outline, not
the depth). So each part of each layout is scored:

* **supported**: some part of the other layout overlaps it with IoU >= ``match_iou``;
* **thin**: its image polygon's minimum rotated rectangle is at most ``sliver_aspect`` as
  wide as it is long;
* **along the line of sight** (3D only): its 3D hull's footprint on the support plane is
  at least ``los_elongation`` times as long as wide and its long axis lies within
  ``los_angle_deg`` of the viewing ray's direction on the plane; not judged when the camera
  looks within ``min_view_tilt_deg`` of straight down (there the ray has no direction on
  the plane);
* **suspect**: not supported, and thin or along the line of sight.

A layout is also **over-split** when it has at least ``count_gap`` more parts than the other
and the layouts agree poorly (area-weighted mean best IoU < ``min_agreement``); that counts
as one more suspect. ``compare_layouts`` returns the evidence; the ``evidence`` selector
plugin decides with it.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from shapely.geometry import MultiPoint, Polygon

from ..artifacts import ConvexPart


@dataclass(frozen=True)
class EvidenceSettings:
    """The thresholds of the module docstring (their defaults: the ``evidence`` selector's Params)."""

    match_iou: float
    sliver_aspect: float
    los_elongation: float
    los_angle_deg: float
    min_view_tilt_deg: float
    count_gap: int
    min_agreement: float


@dataclass
class PartEvidence:
    """One part's evidence (``index`` into its decomposition's parts, largest first)."""

    index: int
    area_px: float
    best_iou: float
    supported: bool
    thin: bool
    along_line_of_sight: bool = False

    @property
    def suspect(self) -> bool:
        return not self.supported and (self.thin or self.along_line_of_sight)


@dataclass
class LayoutEvidence:
    """Both layouts' part evidence and how well they agree."""

    parts: dict[str, list[PartEvidence]]  # "2d" / "3d" -> per part
    agreement: float  # area-weighted mean of every part's best IoU with the other layout
    over_split: dict[str, bool] = field(default_factory=dict)
    line_of_sight_judged: bool = False

    def suspects(self, source: str) -> int:
        return sum(p.suspect for p in self.parts[source]) + int(self.over_split.get(source, False))

    def describe(self, source: str) -> str:
        ps = self.parts[source]
        sus = [p for p in ps if p.suspect]
        words = [f"{len(sus)} of {len(ps)} parts suspect"]
        thin = sum(p.thin for p in sus)
        los = sum(p.along_line_of_sight for p in sus)
        if sus:
            detail = [f"{thin} thin"] + ([f"{los} along the line of sight"] if los else [])
            words[0] += f" ({', '.join(detail)}, none matched in the other layout)"
        if self.over_split.get(source):
            words.append("over-split")
        return ", ".join(words)

    def summary(self) -> dict:
        return {"agreement": round(self.agreement, 3), "line_of_sight_judged": self.line_of_sight_judged,
                **{f"suspects_{s}": self.suspects(s) for s in self.parts},
                **{f"parts_{s}": [{"index": p.index, "best_iou": round(p.best_iou, 3), "thin": p.thin,
                                   "along_line_of_sight": p.along_line_of_sight, "suspect": p.suspect}
                                  for p in ps] for s, ps in self.parts.items()}}


def _polygon(part: ConvexPart) -> Polygon:
    poly = Polygon(part.polygon_px)
    return poly if poly.is_valid else poly.buffer(0)


def _iou(a: Polygon, b: Polygon) -> float:
    inter = a.intersection(b).area
    union = a.area + b.area - inter
    return inter / union if union > 0 else 0.0


def aspect(poly: Polygon) -> float:
    """Width / length of the polygon's minimum rotated rectangle (1 = square, 0 = a line)."""
    rect = poly.minimum_rotated_rectangle
    if not isinstance(rect, Polygon) or rect.area <= 0:
        return 0.0
    c = np.asarray(rect.exterior.coords)[:3]
    a, b = np.linalg.norm(c[1] - c[0]), np.linalg.norm(c[2] - c[1])
    return float(min(a, b) / max(a, b)) if max(a, b) > 0 else 0.0


def _plane_basis(normal: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    ref = np.array([1.0, 0.0, 0.0]) if abs(normal[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    e1 = ref - ref.dot(normal) * normal
    e1 /= np.linalg.norm(e1)
    return e1, np.cross(normal, e1)


def along_line_of_sight(vertices_m, normal: np.ndarray, s: EvidenceSettings) -> bool | None:
    """Whether the part's footprint runs along the viewing ray (None: cannot be judged)."""
    if vertices_m is None or len(vertices_m) < 3:
        return None
    v = np.asarray(vertices_m, dtype=np.float64)
    ray = v.mean(axis=0)
    ray /= np.linalg.norm(ray)
    ray_plane = ray - ray.dot(normal) * normal
    if np.linalg.norm(ray_plane) < np.sin(np.radians(s.min_view_tilt_deg)):
        return None  # looking (nearly) straight down: the ray has no direction on the plane
    e1, e2 = _plane_basis(normal)
    foot = MultiPoint([tuple(p) for p in np.stack([v @ e1, v @ e2], axis=1)]).convex_hull
    if not isinstance(foot, Polygon) or foot.area <= 0:
        return None
    c = np.asarray(foot.minimum_rotated_rectangle.exterior.coords)[:3]
    sides = [c[1] - c[0], c[2] - c[1]]
    lengths = [float(np.linalg.norm(x)) for x in sides]
    long_i = int(np.argmax(lengths))
    if min(lengths) <= 0 or lengths[long_i] / min(lengths) < s.los_elongation:
        return False
    axis = sides[long_i] / lengths[long_i]
    r2 = np.array([ray_plane @ e1, ray_plane @ e2])
    cos = abs(float(axis @ r2)) / float(np.linalg.norm(r2))
    return bool(cos >= np.cos(np.radians(s.los_angle_deg)))


def compare_layouts(parts_2d: list[ConvexPart], parts_3d: list[ConvexPart], support_plane: list[float] | None,
                    s: EvidenceSettings) -> LayoutEvidence:
    """Score both layouts' parts against each other (module docstring)."""
    polys = {"2d": [_polygon(p) for p in parts_2d], "3d": [_polygon(p) for p in parts_3d]}
    iou = np.array([[_iou(a, b) for b in polys["3d"]] for a in polys["2d"]]).reshape(len(parts_2d), len(parts_3d))
    best = {"2d": iou.max(axis=1) if iou.size else np.zeros(len(parts_2d)),
            "3d": iou.max(axis=0) if iou.size else np.zeros(len(parts_3d))}
    normal = None
    if support_plane is not None and np.linalg.norm(support_plane[:3]) > 0:
        normal = np.asarray(support_plane[:3], dtype=np.float64) / np.linalg.norm(support_plane[:3])
    out: dict[str, list[PartEvidence]] = {}
    judged = False
    for src, parts in (("2d", parts_2d), ("3d", parts_3d)):
        out[src] = []
        for i, (part, poly) in enumerate(zip(parts, polys[src])):
            los = along_line_of_sight(part.vertices_m, normal, s) if src == "3d" and normal is not None else None
            judged |= los is not None
            out[src].append(PartEvidence(i, float(poly.area), float(best[src][i]), bool(best[src][i] >= s.match_iou),
                                         aspect(poly) <= s.sliver_aspect, bool(los)))
    areas = [p.area_px for ps in out.values() for p in ps]
    weighted = sum(p.area_px * p.best_iou for ps in out.values() for p in ps)
    agreement = weighted / sum(areas) if sum(areas) > 0 else 0.0
    n2, n3 = len(parts_2d), len(parts_3d)
    poor = agreement < s.min_agreement
    over = {"2d": poor and n2 - n3 >= s.count_gap, "3d": poor and n3 - n2 >= s.count_gap}
    return LayoutEvidence(out, float(agreement), over, judged)
