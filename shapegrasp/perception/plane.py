"""Support-plane fitting on depth: a seeded numpy RANSAC with a least-squares refit."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..artifacts import CameraIntrinsics


@dataclass
class PlaneFit:
    """A plane a x + b y + c z + d = 0 in the camera frame, unit normal towards the camera
    (so the signed height of a point above the plane, ``n . p + d``, is positive)."""

    coefficients: np.ndarray  # (4,)
    inlier_fraction: float  # of the points the fit was given
    n_points: int

    def height(self, points: np.ndarray) -> np.ndarray:
        return points @ self.coefficients[:3] + self.coefficients[3]

    def as_list(self) -> list[float]:
        return [round(float(c), 6) for c in self.coefficients]

    @classmethod
    def from_coefficients(cls, coefficients: list[float], inlier_fraction: float | None = None) -> "PlaneFit":
        """A plane given as [a, b, c, d] (e.g. a SupportPlane artifact's coefficients)."""
        return cls(coefficients=np.asarray(coefficients, dtype=np.float64),
                   inlier_fraction=float(inlier_fraction or 0.0), n_points=0)


def _oriented(n: np.ndarray, d: float) -> np.ndarray:
    n = n / np.linalg.norm(n)
    if d < 0:  # the camera (origin) must be on the positive side
        n, d = -n, -d
    return np.array([*n, d])


def fit_plane_ransac(points: np.ndarray, *, threshold: float = 0.008, iterations: int = 200,
                     max_points: int = 6000, seed: int = 0) -> PlaneFit | None:
    """The plane with the most points within ``threshold`` metres, or None if < 3 points."""
    pts = np.asarray(points, dtype=np.float64)
    n_all = len(pts)
    if n_all < 3:
        return None
    rng = np.random.default_rng(seed)
    sub = pts if n_all <= max_points else pts[rng.choice(n_all, max_points, replace=False)]
    tri = rng.integers(0, len(sub), size=(iterations, 3))
    a, b, c = sub[tri[:, 0]], sub[tri[:, 1]], sub[tri[:, 2]]
    normals = np.cross(b - a, c - a)
    norms = np.linalg.norm(normals, axis=1)
    ok = norms > 1e-9
    if not ok.any():
        return None
    normals = normals[ok] / norms[ok, None]
    ds = -(normals * a[ok]).sum(axis=1)
    dist = np.abs(sub @ normals.T + ds)  # (n_sub, n_hyp)
    counts = (dist < threshold).sum(axis=0)
    best = int(np.argmax(counts))
    n, d = normals[best], ds[best]
    for _ in range(2):  # refit on the inliers of all points, then once more
        inl = np.abs(pts @ n + d) < threshold
        if inl.sum() < 3:
            break
        q = pts[inl]
        centroid = q.mean(axis=0)
        r = q - centroid
        # normal = least-variance direction: the 3x3 scatter's eigenvector (as the SVD of r, far cheaper)
        _, vecs = np.linalg.eigh(r.T @ r)
        n = vecs[:, 0]
        d = -float(n @ centroid)
    coeffs = _oriented(n, d)
    frac = float((np.abs(pts @ coeffs[:3] + coeffs[3]) < threshold).mean())
    return PlaneFit(coefficients=coeffs, inlier_fraction=frac, n_points=n_all)


def fit_support_plane(depth: np.ndarray, intrinsics: CameraIntrinsics, region: np.ndarray | None = None, *,
                      threshold: float = 0.008, min_inlier_fraction: float = 0.3, min_points: int = 200,
                      seed: int = 0) -> PlaneFit | None:
    """Fit the dominant plane to the valid depth pixels (within ``region`` when given).

    Returns None when there are fewer than ``min_points`` valid pixels or the best plane
    holds less than ``min_inlier_fraction`` of them (no dominant support surface)."""
    valid = np.isfinite(depth)
    if region is not None:
        valid &= region
    vs, us = np.nonzero(valid)
    if len(vs) < min_points:
        return None
    pts = intrinsics.deproject(us, vs, depth[vs, us])
    fit = fit_plane_ransac(pts, threshold=threshold, seed=seed)
    if fit is None or fit.inlier_fraction < min_inlier_fraction:
        return None
    return fit


def height_map(depth: np.ndarray, intrinsics: CameraIntrinsics, plane: PlaneFit) -> np.ndarray:
    """(H, W) signed height of every pixel's point above the plane, NaN where depth is invalid."""
    h, w = depth.shape
    vv, uu = np.mgrid[0:h, 0:w]
    pts = intrinsics.deproject(uu, vv, depth)
    return (pts @ plane.coefficients[:3] + plane.coefficients[3]).astype(np.float32)


def fit_planes(depth: np.ndarray, intrinsics: CameraIntrinsics, *, threshold: float = 0.008,
               max_planes: int = 4, min_fraction: float = 0.05, seed: int = 0) -> list[PlaneFit]:
    """Up to ``max_planes`` planes, largest first: RANSAC, then again on what the planes so far
    leave over, while a plane still holds ``min_fraction`` of the valid pixels (a table, the
    floor, a chair's seat)."""
    vs, us = np.nonzero(np.isfinite(depth))
    pts = intrinsics.deproject(us, vs, depth[vs, us])
    left = np.ones(len(pts), bool)
    planes: list[PlaneFit] = []
    for i in range(max_planes):
        fit = fit_plane_ransac(pts[left], threshold=threshold, seed=seed + i)
        if fit is None:
            break
        inl = np.abs(fit.height(pts)) < threshold
        share = float((inl & left).sum()) / max(len(pts), 1)
        if share < min_fraction:
            break
        planes.append(PlaneFit(fit.coefficients, share, len(pts)))
        left &= ~inl
    return planes


def support_plane_under(planes: list[PlaneFit], depth: np.ndarray, intrinsics: CameraIntrinsics,
                        in_points: list[tuple[int, int]], *, threshold: float, max_height_m: float,
                        below_tol_m: float, window_m: float, min_window_share: float
                        ) -> tuple[PlaneFit | None, str]:
    """The plane the clicked object stands on: of the ``planes``, those the in-points are not
    below (by more than ``below_tol_m``) nor higher than ``max_height_m`` above, holding at
    least ``min_window_share`` of the valid pixels within ``window_m`` (on the object's scale
    at its depth) of the in-points; the one holding most of them. So a table wins over the
    larger floor or carpet around it. Returns (plane or None, why)."""
    h, w = depth.shape
    clicks = []
    for u, v in in_points:
        win = depth[max(v - 2, 0):v + 3, max(u - 2, 0):u + 3]
        if np.isfinite(win).any():
            clicks.append((u, v, float(np.nanmedian(win))))
    if not clicks:
        return None, "no valid depth at the in-points"
    z = float(np.median([c[2] for c in clicks]))
    r = int(window_m * intrinsics.fx / z)
    u0 = max(min(c[0] for c in clicks) - r, 0)
    v0 = max(min(c[1] for c in clicks) - r, 0)
    u1 = min(max(c[0] for c in clicks) + r + 1, w)
    v1 = min(max(c[1] for c in clicks) + r + 1, h)
    sub = depth[v0:v1, u0:u1]
    vs, us = np.nonzero(np.isfinite(sub))
    near = intrinsics.deproject(us + u0, vs + v0, sub[vs, us])
    click_pts = intrinsics.deproject(np.array([c[0] for c in clicks]), np.array([c[1] for c in clicks]),
                                     np.array([c[2] for c in clicks]))
    best, best_share, why = None, 0.0, []
    for i, plane in enumerate(planes):
        hc = plane.height(click_pts)
        share = float((np.abs(plane.height(near)) < threshold).mean()) if len(near) else 0.0
        if hc.min() < -below_tol_m:
            why.append(f"plane {i + 1}: the in-points are below it")
        elif hc.max() > max_height_m:
            why.append(f"plane {i + 1}: the in-points are {hc.max():.2f} m above it")
        elif share < min_window_share:
            why.append(f"plane {i + 1}: {share:.0%} of the pixels around the in-points")
        elif share > best_share:
            best, best_share = plane, share
    if best is None:
        return None, "; ".join(why) or "no plane found"
    return best, (f"the plane under the in-points: {best_share:.0%} of the valid pixels within "
                  f"{window_m:g} m of them, {best.inlier_fraction:.0%} of the frame")
