"""Homogeneous transforms, batched over leading axes (names after Modern Robotics)."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ._arrays import float_array

Array = NDArray[np.float64]


def rot_x(angle: ArrayLike) -> Array:
    """Rotation matrix about x, ``(..., 3, 3)`` for angles of shape ``(...)``."""
    return _rot(angle, 0)


def rot_y(angle: ArrayLike) -> Array:
    """Rotation matrix about y."""
    return _rot(angle, 1)


def rot_z(angle: ArrayLike) -> Array:
    """Rotation matrix about z."""
    return _rot(angle, 2)


def _rot(angle: ArrayLike, axis: int) -> Array:
    angle = float_array(angle, "angle")
    c, s = np.cos(angle), np.sin(angle)
    out = np.zeros(angle.shape + (3, 3))
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    out[..., axis, axis] = 1.0
    out[..., i, i] = c
    out[..., j, j] = c
    out[..., i, j] = -s
    out[..., j, i] = s
    return out


def rp_to_trans(rotation: ArrayLike, position: ArrayLike) -> Array:
    """The transform ``[[R, p], [0, 1]]`` (Eq. (50) layout), batched."""
    rotation = float_array(rotation, "rotation")
    position = float_array(position, "position")
    shape = np.broadcast_shapes(rotation.shape[:-2], position.shape[:-1])
    out = np.zeros(shape + (4, 4))
    out[..., :3, :3] = rotation
    out[..., :3, 3] = position
    out[..., 3, 3] = 1.0
    return out


def trans_inv(transform: ArrayLike) -> Array:
    """Inverse of a rigid transform, ``[[Rᵀ, -Rᵀp], [0, 1]]``, batched."""
    transform = float_array(transform, "transform")
    rotation_t = np.swapaxes(transform[..., :3, :3], -1, -2)
    position = -np.einsum("...ij,...j->...i", rotation_t, transform[..., :3, 3])
    return rp_to_trans(rotation_t, position)


def is_rigid_transform(transform: ArrayLike, atol: float = 1e-9) -> NDArray[np.bool_] | bool:
    """Whether each ``(4, 4)`` matrix is a proper rigid transform: finite, rotation part
    orthonormal with determinant +1, bottom row ``[0 0 0 1]``, all within ``atol``.

    One matrix (an array, or nested lists as ``ndarray.tolist()`` gives) is checked on
    plain floats and answers a ``bool``; a batch ``(..., 4, 4)`` is checked on arrays.
    """
    if type(transform) is not list or not all(type(x) is float for row in transform for x in row):
        transform = float_array(transform, "transform")
        if transform.shape != (4, 4):
            return _rigid(np.moveaxis(transform, (-2, -1), (0, 1)), atol,
                          lambda r: np.maximum.reduce([np.abs(x) for x in r]))
        transform = transform.tolist()
    return bool(_rigid(transform, atol, lambda r: max(map(abs, r))))


def rigid_residuals(m):  # noqa: ANN001, ANN201 - floats, arrays or traced components
    """The residuals of a rigid transform's entries ``m[i][j]``: columns of unit length and
    orthogonal, determinant 1, bottom row ``[0 0 0 1]`` (all zero for a rigid transform), and
    the sum of the translation."""
    (r00, r01, r02, x), (r10, r11, r12, y), (r20, r21, r22, z), (b0, b1, b2, b3) = m
    return (r00 * r00 + r10 * r10 + r20 * r20 - 1.0, r01 * r01 + r11 * r11 + r21 * r21 - 1.0,
            r02 * r02 + r12 * r12 + r22 * r22 - 1.0, r00 * r01 + r10 * r11 + r20 * r21,
            r00 * r02 + r10 * r12 + r20 * r22, r01 * r02 + r11 * r12 + r21 * r22,
            r00 * (r11 * r22 - r12 * r21) - r01 * (r10 * r22 - r12 * r20)
            + r02 * (r10 * r21 - r11 * r20) - 1.0, b0, b1, b2, b3 - 1.0), x + y + z


def _rigid(m, atol: float, largest) -> NDArray[np.bool_] | bool:  # noqa: ANN001
    """:func:`is_rigid_transform` on the entries ``m[i][j]`` (floats or arrays)."""
    residuals, translation = rigid_residuals(m)
    # NaN compares false, and max() drops it unless it comes first: the matrix is finite only
    # if the sum of the residuals and the translation is.
    return (largest(residuals) <= atol) & (abs(sum(residuals) + translation) < np.inf)


def wrap_angle(angle: ArrayLike) -> Array:
    """Wrap angles to ``(-pi, pi]``."""
    angle = float_array(angle, "angle")
    wrapped = np.remainder(angle + np.pi, 2.0 * np.pi) - np.pi
    return np.where(wrapped == -np.pi, np.pi, wrapped)


def transform_points(transform: ArrayLike, points: ArrayLike) -> Array:
    """Points ``(3,)`` or ``(..., N, 3)`` mapped by ``(..., 4, 4)`` transforms, ``R p + t``
    (Eq. (51) without the homogeneous coordinate)."""
    transform = float_array(transform, "transform")
    points = float_array(points, "points")
    if points.ndim == 1:
        return transform_points(transform, points[None])[..., 0, :]
    return (np.einsum("...ij,...nj->...ni", transform[..., :3, :3], points)
            + transform[..., None, :3, 3])
