"""The inspected trunk as a cylinder seen by a pinhole camera.

Camera frame: x right, y down, z forward (OpenCV). The trunk axis ``a`` points down the trunk.
Surface coordinates: ``theta`` around the axis (0 faces the camera), ``h`` along the axis from
the point where the optical axis passes (metres, positive downwards). The per-pixel maps are
computed on a coarse grid and upsampled by the renderer: they are smooth except at the
silhouette, where a signed distance (in coarse pixels) gives a sub-pixel mask edge.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .camera import SimCamera
from .specs import FrameSpec, TreeSpec


@dataclass(frozen=True)
class Trunk:
    """Cylinder pose in camera coordinates."""

    origin: np.ndarray  # point on the axis at h = 0 (m)
    axis: np.ndarray  # unit vector down the trunk
    front: np.ndarray  # unit, perpendicular to the axis, from the axis towards the camera
    side: np.ndarray  # axis x front
    radius_m: float

    def surface_point(self, theta: np.ndarray, h: np.ndarray, radius: np.ndarray | float | None = None) -> np.ndarray:
        r = self.radius_m if radius is None else radius
        ct, st = np.cos(theta), np.sin(theta)
        return (
            self.origin[None, :]
            + np.asarray(h)[..., None] * self.axis[None, :]
            + (np.asarray(r * ct)[..., None] * self.front[None, :] + np.asarray(r * st)[..., None] * self.side[None, :])
        )

    def normal(self, theta: np.ndarray) -> np.ndarray:
        return np.cos(theta)[..., None] * self.front + np.sin(theta)[..., None] * self.side

    def tangent(self, theta: np.ndarray) -> np.ndarray:
        return -np.sin(theta)[..., None] * self.front + np.cos(theta)[..., None] * self.side


def trunk_pose(tree: TreeSpec, frame: FrameSpec) -> Trunk:
    radius = tree.diameter_m / 2.0
    axis = np.array(
        [math.sin(frame.tilt_rad), math.cos(frame.tilt_rad) * math.cos(frame.lean_rad), math.sin(frame.lean_rad)]
    )
    axis /= np.linalg.norm(axis)
    centre_dist = frame.distance_m + radius
    off = float(np.clip(frame.offset_m, -0.9 * centre_dist, 0.9 * centre_dist))
    origin = np.array([off, 0.0, math.sqrt(centre_dist**2 - off**2)])
    # front: from the axis towards the camera, perpendicular to the axis
    to_cam = -origin
    front = to_cam - np.dot(to_cam, axis) * axis
    front /= np.linalg.norm(front)
    side = np.cross(axis, front)
    return Trunk(origin=origin, axis=axis, front=front, side=side, radius_m=radius)


def project(camera: SimCamera, points: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Pixel coordinates (x, y) and depth z of camera-frame points (..., 3)."""
    z = points[..., 2]
    zs = np.where(z > 1e-6, z, 1e-6)
    return camera.fx_px * points[..., 0] / zs + camera.cx_px, camera.fy_px * points[..., 1] / zs + camera.cy_px, z


@dataclass(frozen=True)
class CoarseMaps:
    """Per-pixel maps on the coarse grid (shape (h, w)); float32."""

    edge_px: np.ndarray  # signed distance to the silhouette in FULL-resolution pixels (> 0 inside)
    theta: np.ndarray
    h_m: np.ndarray
    depth_m: np.ndarray
    cos_view: np.ndarray  # cosine between surface normal and direction to the camera
    normal: np.ndarray  # (h, w, 3)


def coarse_grid(camera: SimCamera, shape: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
    """Full-resolution pixel coordinates of the centres of a coarse grid (as cv2.resize maps them)."""
    h, w = shape
    xs = (np.arange(w) + 0.5) * (camera.width_px / w) - 0.5
    ys = (np.arange(h) + 0.5) * (camera.height_px / h) - 0.5
    return np.meshgrid(xs, ys)


def coarse_maps(tree: TreeSpec, frame: FrameSpec, camera: SimCamera, shape: tuple[int, int],
                edge_profile: np.ndarray | None = None, profile_step_m: float = 0.005) -> CoarseMaps:
    """Ray-cylinder intersection on a coarse grid. ``edge_profile`` (metres, indexed by
    h / profile_step_m, wrapped) roughens the silhouette: bark scales stick out of the outline.
    Written per component (rays are (u, v, 1)): a few passes over the grid."""
    trunk = trunk_pose(tree, frame)
    xs, ys = coarse_grid(camera, shape)
    u = (xs - camera.cx_px) / camera.fx_px
    v = (ys - camera.cy_px) / camera.fy_px
    a, o = trunk.axis, trunk.origin
    da = u * a[0] + v * a[1] + a[2]  # ray . axis
    oa = float(o @ a)
    o_perp = o - oa * a
    radius: np.ndarray | float = trunk.radius_m
    if edge_profile is not None:
        # the radius wanders with the position along the axis (taken where the ray passes the
        # axis' depth: close enough for a profile of mm bumps): scales stick out of the outline
        h_axis = da * o[2] - oa
        idx = np.mod(np.round(h_axis / profile_step_m).astype(np.int64), len(edge_profile))
        radius = trunk.radius_m + edge_profile[idx]
    # |t d_perp - o_perp|^2 = R^2 with d_perp = d - (d.a) a
    qa = u * u + v * v + 1.0 - da * da
    qb = u * o_perp[0] + v * o_perp[1] + o_perp[2]  # d_perp . o_perp = d . o_perp
    qc = float(o_perp @ o_perp) - np.asarray(radius) ** 2
    disc = qb * qb - qa * qc
    t = (qb - np.sqrt(np.maximum(disc, 0.0))) / qa
    px, py, pz = t * u, t * v, t
    h = (px - o[0]) * a[0] + (py - o[1]) * a[1] + (pz - o[2]) * a[2]
    rx, ry, rz = px - o[0] - h * a[0], py - o[1] - h * a[1], pz - o[2] - h * a[2]
    inv = 1.0 / np.maximum(np.sqrt(rx * rx + ry * ry + rz * rz), 1e-12)
    rx, ry, rz = rx * inv, ry * inv, rz * inv
    theta = np.arctan2(rx * trunk.side[0] + ry * trunk.side[1] + rz * trunk.side[2],
                       rx * trunk.front[0] + ry * trunk.front[1] + rz * trunk.front[2])
    cos_view = -(rx * px + ry * py + rz * pz) / np.maximum(np.sqrt(px * px + py * py + pz * pz), 1e-12)
    # signed distance to the silhouette: disc / |grad disc|, gradient in full-res pixels
    step_x = camera.width_px / shape[1]
    step_y = camera.height_px / shape[0]
    gy, gx = np.gradient(disc, step_y, step_x)
    edge = disc / np.maximum(np.hypot(gx, gy), 1e-12)
    edge = np.where(t > 0, edge, -1e3)
    n = np.stack([rx, ry, rz], axis=-1)
    f32 = np.float32
    return CoarseMaps(
        edge_px=edge.astype(f32),
        theta=theta.astype(f32),
        h_m=h.astype(f32),
        depth_m=pz.astype(f32),
        cos_view=np.clip(cos_view, 0.0, 1.0).astype(f32),
        normal=n.astype(f32),
    )
