"""Steering control and gain design (thesis §2.4, §2.5.3, §3.3, Appendix B steps 11-15).

The steering effort is a lateral force in the vehicle frame, the sum of three terms:
nominal ``m*v^2*rho`` (step 14), path ``-Kpath*e`` (steps 5, 11-12) and heading
``-Kheading*psi_e`` (step 13). With ``e`` the signed cross-track error (positive left)
and ``psi_e`` the signed heading error, this equals the thesis's sign-and-magnitude
form (Fig. 10, Fig. 11). The vehicle drives the curvature ``F/(m*v^2)`` (step 16).

Gain design turns an allowed overshoot ``Mp`` and a 1 % settling time ``ts`` into
``Kpath`` and ``Kheading`` (eqs. 26-31) as a pure function, as ``control.place`` does.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

#: Below this speed [m/s] the curvature ``F/(m*v^2)`` is evaluated at this speed.
DEFAULT_MIN_STEERING_SPEED = 0.5


def steering_force(mass, v, path_curvature, cross_track, heading_error, k_path, k_heading):
    """Total lateral steering force [N]: nominal + path + heading terms (Appendix B step 15).

    Args:
        mass: vehicle mass ``m`` [kg].
        v: speed [m/s].
        path_curvature: curvature ``rho`` the nominal term feeds forward [1/m];
            pass 0 to drop the nominal term.
        cross_track: signed distance ``e`` from the path [m], positive left.
        heading_error: ``psi_vehicle - psi_path`` wrapped to (-pi, pi] [rad].
        k_path: path gain ``Kpath`` [N/m].
        k_heading: heading gain ``Kheading`` [N/rad].
    """
    nominal = mass * v * v * path_curvature
    return nominal - k_path * cross_track - k_heading * heading_error


def commanded_curvature(force, mass, v, min_speed=DEFAULT_MIN_STEERING_SPEED):
    """Curvature the force asks for, ``F/(m*v^2)`` [1/m] (Appendix B step 16).

    The thesis divides by ``v^2`` and so by zero at rest. Here ``v`` is held at or
    above ``min_speed`` [m/s]; pass 0 for the thesis's bare division.
    """
    v_eff = np.maximum(v, min_speed)
    return force / (mass * v_eff * v_eff)


def scheduled_gains(k_path, k_heading, v, design_speed, knee_speed):
    """Gains ``(Kpath, Kheading)`` designed at ``design_speed`` [m/s], scheduled to ``v``.

    The loop ``m s^2 + (Kheading/v) s + Kpath`` (§3.3) keeps its damping at every speed
    with ``Kheading*v/v_d``: a gain designed at ``vmax`` is far too stiff in slow traffic.
    Below ``knee_speed``, where the steering angle, not the grip, limits the curvature
    (``sqrt(amaxlat/kappa_max)``), a fixed natural frequency would ask for ever tighter
    corrections in distance (``wn/v`` per metre) and saturate the wheel; there ``wn``
    falls with speed, ``Kpath*(v/v_k)^2`` and ``Kheading*(v/v_d)*(v/v_k)``, so the
    correction of a given error stays within the steering angle and the damping holds.
    Agents with ``design_speed`` 0 keep the fixed gains (the thesis's).
    """
    scheduled = design_speed > 0
    low = np.where(scheduled, np.minimum(1.0, v / np.where(knee_speed > 0, knee_speed, np.inf)), 1.0)
    speed_ratio = np.where(scheduled, v / np.where(scheduled, design_speed, 1.0), 1.0)
    return k_path * low * low, k_heading * speed_ratio * low


def damping_ratio(Mp):
    """Damping ratio ``zeta`` for a fractional overshoot ``Mp`` (eq. 26)."""
    Mp = np.asarray(Mp, float)
    if np.any((Mp <= 0) | (Mp >= 1)):
        raise ValueError(f"overshoot Mp={Mp!r} must lie in (0, 1), e.g. 0.1 for 10 %")
    log_inv = np.log(1.0 / Mp)
    return log_inv / np.sqrt(np.pi**2 + log_inv**2)


def unit_response(zeta, t):
    """Free response ``x(t)`` of ``x'' + 2*zeta*x' + x = 0`` from ``x(0) = 1, x'(0) = 0``.

    This is a vehicle starting 1 m off a straight path, parallel to it, with unit
    natural frequency; ``x`` = 1 - (the unit step response of eq. 25).
    """
    t = np.asarray(t, float)
    if zeta < 1:
        wd = np.sqrt(1 - zeta * zeta)
        return np.exp(-zeta * t) * (np.cos(wd * t) + zeta / wd * np.sin(wd * t))
    if zeta == 1:
        return np.exp(-t) * (1 + t)
    r = np.sqrt(zeta * zeta - 1)
    p1, p2 = -zeta + r, -zeta - r
    return (p2 * np.exp(p1 * t) - p1 * np.exp(p2 * t)) / (p2 - p1)


@lru_cache(maxsize=256)
def normalized_settling_time(zeta: float, band: float = 0.01) -> float:
    """Exact ``wn * ts`` for the response to stay within ``band`` (1 %) of zero.

    The thesis uses the envelope estimate ``ts = 4.6/(zeta*wn)`` (eq. 27), which
    ignores the cosine inside the envelope; this finds the true last crossing.
    """
    horizon = 4.0 * (-np.log(band) + 5.0) / max(zeta if zeta < 1 else zeta - np.sqrt(zeta * zeta - 1), 1e-3)
    t = np.linspace(0.0, horizon, 400_001)
    outside = np.flatnonzero(np.abs(unit_response(zeta, t)) > band)
    if outside.size == 0:
        return 0.0
    lo, hi = t[outside[-1]], t[min(outside[-1] + 1, t.size - 1)]
    for _ in range(60):  # bisect the last crossing
        mid = 0.5 * (lo + hi)
        if abs(unit_response(zeta, mid)) > band:
            lo = mid
        else:
            hi = mid
    return float(hi)


def design_gains(Mp, ts, mass, speed, method="exact"):
    """Gains ``(Kpath, Kheading)`` [N/m, N/rad] from an overshoot and a 1 % settling time.

    Args:
        Mp: allowed fractional overshoot (0.5: starting 1 m off the path, the vehicle
            overshoots by 0.5 m).
        ts: 1 % settling time [s].
        mass: vehicle mass ``m`` [kg].
        speed: design speed ``v`` [m/s].
        method: ``"exact"`` (default) or ``"thesis"``.

    ``"thesis"`` follows eqs. (26)-(31): ``wn = 4.6/(zeta*ts)``, ``Kpath = m*wn^2`` and
    ``Kheading = 4*zeta*wn*m*v/pi``. That last one comes from eq. (24), which replaces
    ``sin(theta)`` by the quadrant chord ``2*theta/pi``; for the small errors a
    follower sees the slope is 1, so the loop gets only ``2/pi`` of the damping and
    overshoots more (``Mp = 0.1`` gives about 28 %).

    ``"exact"`` linearizes with ``sin(theta) ~ theta``, so the loop is
    ``m s^2 + (Kheading/v) s + Kpath`` and ``Kheading = 2*zeta*wn*m*v``; and it picks
    ``wn`` from the exact 1 % settling time of that loop rather than the envelope
    estimate. Both the overshoot and the settling time then come out as asked.
    """
    if ts <= 0 or mass <= 0 or speed <= 0:
        raise ValueError(
            f"ts={ts!r} s, mass={mass!r} kg and speed={speed!r} m/s "
            "must all be positive"
        )
    zeta = float(damping_ratio(Mp))
    if method == "thesis":
        wn = 4.6 / (zeta * ts)  # eq. (27)
        return mass * wn * wn, 4.0 * zeta * wn * mass * speed / np.pi  # eqs. (29), (31)
    if method == "exact":
        wn = normalized_settling_time(round(zeta, 12)) / ts
        return mass * wn * wn, 2.0 * zeta * wn * mass * speed
    raise ValueError(f"gain design method {method!r} is unknown; use 'exact' or 'thesis'")


def response_metrics(t, x, band=0.01):
    """Overshoot and settling time of a recorded return to the path.

    ``x`` is the cross-track error from a start off the path at ``x[0]``. Returns
    ``(overshoot, settling_time)``: the largest excursion past zero as a fraction
    of ``|x[0]|``, and the last time ``|x|`` exceeds ``band*|x[0]|`` [s],
    interpolated between samples.
    """
    t, x = np.asarray(t, float), np.asarray(x, float)
    x0 = x[0]
    overshoot = float(max(0.0, np.max(-np.sign(x0) * x) / abs(x0)))
    outside = np.flatnonzero(np.abs(x) > band * abs(x0))
    i = outside[-1]
    if i + 1 >= t.size:
        return overshoot, float("inf")
    a, b = abs(x[i]), abs(x[i + 1])
    lim = band * abs(x0)
    frac = (a - lim) / (a - b) if a != b else 0.0
    return overshoot, float(t[i] + frac * (t[i + 1] - t[i]))
