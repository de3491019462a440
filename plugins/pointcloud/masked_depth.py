"""pointcloud=masked_depth: the mask's depth pixels deprojected into camera-frame points."""
from __future__ import annotations

from pydantic import Field

from shapegrasp.artifacts import ObjectMask, ObjectPoints, Observation, SupportPlane
from shapegrasp.perception.object_points import ObjectPointsSettings, fit_plane_outside_mask, object_points
from shapegrasp.perception.plane import PlaneFit
from shapegrasp.registry import register
from shapegrasp.stage_kinds import PointCloudBuilder


@register("masked_depth")
class MaskedDepthPointCloud(PointCloudBuilder):
    """Deprojects trustworthy mask depth (CameraIntrinsics.deproject), counts invalid pixels
    and outliers and reports the depth confidence. The support plane is the segmenter's
    when it fitted one (``support_plane`` artifact); otherwise it is fitted here, by RANSAC
    on the valid depth outside the mask. No valid point is not an error: confidence 0, and
    the 3D decomposer reports itself unavailable."""

    class Params(ObjectPointsSettings):
        """The library's depth-trust settings and the support plane fit this plugin runs when the
        segmenter fitted none."""

        plane_threshold_m: float = Field(0.008, gt=0, description="RANSAC inlier distance for the support plane, m "
                                         "(when no segmenter fitted it)")
        plane_exclude_px: int = Field(5, ge=0, description="pixels around the mask left out of the plane fit")
        min_plane_points: int = Field(200, ge=3, description="least valid pixels outside the mask to fit a plane")
        min_plane_fraction: float = Field(0.3, ge=0, le=1, description="least inlier share for a plane to count")

    params: Params

    def run(self, observation: Observation, mask: ObjectMask,
            support_plane: SupportPlane | None = None) -> ObjectPoints:
        p = self.params
        notes: list[str] = []
        if support_plane is not None and not support_plane.deferred:
            plane = (PlaneFit.from_coefficients(support_plane.coefficients, support_plane.inlier_fraction)
                     if support_plane.available else None)
            notes.append(f"support plane from {support_plane.fitted_by}" if plane is not None else
                         f"no support plane ({support_plane.fitted_by} found none)")
        else:
            plane = fit_plane_outside_mask(mask.mask, observation.depth, observation.intrinsics,
                                           exclude_px=p.plane_exclude_px, threshold_m=p.plane_threshold_m,
                                           min_fraction=p.min_plane_fraction, min_points=p.min_plane_points,
                                           seed=self.context.seed)
            if plane is None:
                notes.append("no support plane could be fit to the depth outside the mask")
        points = object_points(mask.mask, observation.depth, observation.intrinsics, plane, p,
                               confidence=observation.confidence,
                               confidence_threshold=observation.confidence_threshold)
        points.notes = notes + list(points.notes)
        return points
