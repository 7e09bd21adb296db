"""§2.9 joint-space trajectory generation: cubic polynomials (Eq. (37)–(43)), cubics through
via points, linear segments with parabolic blends (LSPB, used in §6.4), and quintics.

Every generator returns a :class:`Trajectory` sampled at the given times, vectorized over
joints: start and end values broadcast to a common ``(J,)`` shape (a scalar is one joint),
and ``t`` is a 1-D array of times within the motion; positions, velocities and accelerations
are ``(len(t), J)``.
Infeasible requests raise :class:`TrajectoryError` naming the problem.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.interpolate import CubicSpline

from ._arrays import float_array

Array = NDArray[np.float64]


class TrajectoryError(ValueError):
    """A trajectory request that cannot be met (bad times, infeasible velocity, ...)."""


@dataclass(frozen=True)
class Trajectory:
    """Samples ``θ, θ̇, θ̈`` of a joint-space trajectory (Fig. 2.6's outputs)."""

    t: Array             # (K,)
    position: Array      # (K, J)
    velocity: Array      # (K, J)
    acceleration: Array  # (K, J)


def _times(t: ArrayLike, start: float, end: float) -> Array:
    t = float_array(t, "t")
    if t.ndim != 1 or t.size == 0 or not np.all(np.isfinite(t)):
        raise TrajectoryError("t must be a non-empty 1-D array of finite times")
    span = 1e-12 * max(1.0, abs(end))
    if t.min() < start - span or t.max() > end + span:
        raise TrajectoryError(f"sample times must lie within [{start:g}, {end:g}] s, got "
                              f"[{t.min():g}, {t.max():g}]")
    return np.clip(t, start, end)


def _duration(tf: float) -> float:
    if not (np.isfinite(tf) and tf > 0):
        raise TrajectoryError(f"the duration must be positive and finite, got {tf!r}")
    return float(tf)


def _joints(**values: ArrayLike) -> list[Array]:
    arrays = [np.atleast_1d(float_array(v, name)) for name, v in values.items()]
    shape = np.broadcast_shapes(*(a.shape for a in arrays))
    if len(shape) != 1:
        raise TrajectoryError(f"joint values must be scalars or 1-D, got shape {shape}")
    out = [np.broadcast_to(a, shape).astype(float) for a in arrays]
    if not all(np.all(np.isfinite(a)) for a in out):
        raise TrajectoryError("joint values must be finite")
    return out


def cubic_coefficients(theta0: ArrayLike, thetaf: ArrayLike, tf: float,
                       thetad0: ArrayLike = 0.0, thetadf: ArrayLike = 0.0) -> Array:
    """``[a0, a1, a2, a3]`` of Eq. (37) meeting ``θ(0), θ(tf), θ̇(0), θ̇(tf)``, shape ``(4, J)``.

    Eq. (40)–(42) as printed; ``a3`` is Craig's (7.11),
    ``a3 = −2(θf − θ0)/tf³ + (θ̇f + θ̇0)/tf²`` — the printed Eq. (43) has
    ``−(θ̇f − θ̇0)/tf²`` (see the ledger, ``ch2.traj.eq43``).
    """
    tf = _duration(tf)
    theta0, thetaf, thetad0, thetadf = _joints(theta0=theta0, thetaf=thetaf, thetad0=thetad0,
                                               thetadf=thetadf)
    delta = thetaf - theta0
    a2 = 3.0 * delta / tf**2 - 2.0 * thetad0 / tf - thetadf / tf
    a3 = -2.0 * delta / tf**3 + (thetadf + thetad0) / tf**2
    return np.stack([theta0, thetad0, a2, a3])


def _polynomial(coefficients: Array, tau: Array) -> tuple[Array, Array, Array]:
    """θ, θ̇, θ̈ of ``Σ a_k τ^k`` (Eq. (37)–(39)), coefficients ``(K+1, J)``, ``τ`` ``(T,)``."""
    order = coefficients.shape[0]
    powers = tau[:, None] ** np.arange(order)[None, :]                  # (T, K+1)
    k = np.arange(order)
    d1 = (coefficients * k[:, None])[1:]
    d2 = (coefficients * (k * (k - 1))[:, None])[2:]
    return powers @ coefficients, powers[:, :-1] @ d1, powers[:, :-2] @ d2


def cubic(theta0: ArrayLike, thetaf: ArrayLike, tf: float, t: ArrayLike,
          thetad0: ArrayLike = 0.0, thetadf: ArrayLike = 0.0) -> Trajectory:
    """A cubic from ``θ0`` to ``θf`` in ``tf`` seconds, Eq. (37)–(43); ``t`` within ``[0, tf]``."""
    t = _times(t, 0.0, _duration(tf))
    coefficients = cubic_coefficients(theta0, thetaf, tf, thetad0, thetadf)
    return Trajectory(t, *_polynomial(coefficients, t))


def quintic(theta0: ArrayLike, thetaf: ArrayLike, tf: float, t: ArrayLike,
            thetad0: ArrayLike = 0.0, thetadf: ArrayLike = 0.0,
            thetadd0: ArrayLike = 0.0, thetaddf: ArrayLike = 0.0) -> Trajectory:
    """A quintic meeting position, velocity and acceleration at both ends (Craig (7.19))."""
    tf = _duration(tf)
    t = _times(t, 0.0, tf)
    p0, pf, v0, vf, a0, af = _joints(theta0=theta0, thetaf=thetaf, thetad0=thetad0,
                                     thetadf=thetadf, thetadd0=thetadd0, thetaddf=thetaddf)
    delta = pf - p0
    coefficients = np.stack([
        p0, v0, a0 / 2,
        (20 * delta - (8 * vf + 12 * v0) * tf - (3 * a0 - af) * tf**2) / (2 * tf**3),
        (-30 * delta + (14 * vf + 16 * v0) * tf + (3 * a0 - 2 * af) * tf**2) / (2 * tf**4),
        (12 * delta - 6 * (vf + v0) * tf - (a0 - af) * tf**2) / (2 * tf**5),
    ])
    return Trajectory(t, *_polynomial(coefficients, t))


def via_point_velocities(times: Array, positions: Array, v0: Array, vf: Array) -> Array:
    """Velocities at the via points by Craig's heuristic (§7.3): the mean of the adjacent
    segment slopes, or zero where the slope changes sign; ``v0``/``vf`` at the ends."""
    slopes = np.diff(positions, axis=0) / np.diff(times)[:, None]
    inner = np.where(np.sign(slopes[:-1]) == np.sign(slopes[1:]), (slopes[:-1] + slopes[1:]) / 2,
                     0.0)
    return np.vstack([v0[None], inner, vf[None]])


def via_points(times: ArrayLike, positions: ArrayLike, t: ArrayLike, *,
               start_velocity: ArrayLike = 0.0, end_velocity: ArrayLike = 0.0,
               continuous_acceleration: bool = False) -> Trajectory:
    """Cubics through via points (§2.9, "via-points can be specified").

    ``times`` ``(P,)`` strictly increasing; ``positions`` ``(P,)`` or ``(P, J)``.  Each segment
    is the cubic of Eq. (37)–(43) between consecutive points; the via velocities follow
    :func:`via_point_velocities`.  With ``continuous_acceleration`` the via velocities are
    instead chosen so that acceleration is continuous too (a clamped cubic spline).
    """
    times = float_array(times, "times")
    positions = float_array(positions, "positions")
    if positions.ndim == 1:
        positions = positions[:, None]
    if times.ndim != 1 or times.size < 2 or positions.shape[0] != times.size:
        raise TrajectoryError("times must be 1-D with one entry per via point (at least 2)")
    if not np.all(np.diff(times) > 0):
        raise TrajectoryError("via-point times must be strictly increasing")
    if not (np.all(np.isfinite(times)) and np.all(np.isfinite(positions))):
        raise TrajectoryError("via points must be finite")
    t = _times(t, times[0], times[-1])
    joints = positions.shape[1]
    v0, vf = (np.broadcast_to(float_array(v, "velocities"), (joints,)) for v in
              (start_velocity, end_velocity))
    if continuous_acceleration:
        spline = CubicSpline(times, positions, bc_type=((1, v0), (1, vf)), axis=0)
        return Trajectory(t, spline(t), spline(t, 1), spline(t, 2))
    velocities = via_point_velocities(times, positions, v0, vf)
    segment = np.clip(np.searchsorted(times, t, side="right") - 1, 0, times.size - 2)
    out = [np.empty((t.size, joints)) for _ in range(3)]
    for k in np.unique(segment):
        mask = segment == k
        duration = times[k + 1] - times[k]
        coefficients = cubic_coefficients(positions[k], positions[k + 1], duration,
                                          velocities[k], velocities[k + 1])
        values = _polynomial(coefficients, t[mask] - times[k])
        for array, value in zip(out, values, strict=True):
            array[mask] = value
    return Trajectory(t, *out)


def lspb(theta0: ArrayLike, thetaf: ArrayLike, tf: float, t: ArrayLike,
         velocity: ArrayLike | None = None) -> Trajectory:
    """Linear segment with parabolic blends from ``θ0`` to ``θf`` in ``tf`` (§6.4; Craig §7.3).

    ``velocity`` is the cruise speed (magnitude); by default ``1.5 |θf − θ0| / tf``, the
    Robotics Toolbox default the thesis's ``lspb`` used.  It must satisfy
    ``|θf − θ0| / tf < V <= 2 |θf − θ0| / tf``: slower cannot cover the distance in time, faster
    leaves no linear segment.  The blend time is ``tb = (θ0 − θf + V tf) / V``.
    """
    tf = _duration(tf)
    t = _times(t, 0.0, tf)
    theta0, thetaf = _joints(theta0=theta0, thetaf=thetaf)
    delta = thetaf - theta0
    distance = np.abs(delta)
    if velocity is None:
        speed = 1.5 * distance / tf
    else:
        speed = np.broadcast_to(np.abs(float_array(velocity, "velocity")), delta.shape).copy()
    moving = distance > 0
    if np.any(moving & (speed <= distance / tf)):
        raise TrajectoryError("cruise velocity too low: it must exceed |θf − θ0| / tf = "
                              f"{(distance / tf)[moving].max():.6g} to arrive in time")
    if np.any(moving & (speed > 2 * distance / tf * (1 + 1e-12))):
        raise TrajectoryError("cruise velocity too high: at most 2 |θf − θ0| / tf = "
                              f"{(2 * distance / tf)[moving].min():.6g}")
    sign = np.sign(delta)
    with np.errstate(divide="ignore", invalid="ignore"):
        blend = np.where(moving, (speed * tf - distance) / speed, 0.0)
        accel = np.where(moving, speed / blend, 0.0)
    tc = t[:, None]
    first = tc <= blend
    last = tc >= tf - blend
    position = np.where(
        first, theta0 + sign * accel * tc**2 / 2,
        np.where(last, thetaf - sign * accel * (tf - tc) ** 2 / 2,
                 (theta0 + thetaf - sign * speed * tf) / 2 + sign * speed * tc))
    velocity_out = sign * np.where(first, accel * tc, np.where(last, accel * (tf - tc), speed))
    acceleration = sign * np.where(first, accel, np.where(last, -accel, 0.0))
    position = np.where(moving, position, theta0)
    return Trajectory(t, position, velocity_out, acceleration)
