"""Vehicle presets, plants and rear-wheel kinematics (thesis §3.2, eqs. 12-20, Appendix D).

Two plants, both batched over agents:

* :func:`point_mass_step`, the thesis's turn model ``dtheta = F*ds/(m*v^2)`` with a
  forward-Euler move along the new heading (Appendix B step 16, Appendix C);
* :func:`bicycle_step`, the default: a kinematic bicycle about the rear axle,
  ``R = l_wb/tan(delta)`` (eq. 13), with a steering-angle and a steering-rate limit,
  integrated exactly along the arc it drives in one step.

The wheel functions are eqs. (12)-(20), for dead reckoning from rear-wheel encoders.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from fleet.jit import argument, kernel
from fleet.path import advance, advance_pose


@dataclass(frozen=True)
class VehiclePreset:
    """Physical parameters of one vehicle type.

    Attributes:
        name: preset name.
        mass: mass [kg].
        wheelbase: front to rear axle ``l_wb`` [m].
        track: distance between the rear wheels ``l_t`` [m].
        wheel_diameter: rear wheel diameter [m].
        max_steer: front wheel steering-angle limit [rad].
        max_steer_rate: steering-rate limit [rad/s].
        length, width: body size [m].
        encoder_slots: encoder counts per wheel revolution.
        vmax [m/s], amaxlat [m/s^2], amaxlon [m/s^2]: the limits it is driven at by
            default (agents, the truck, and the speeds a route's curves are fitted for).
        lateral_margin: share of ``amaxlat`` the default planner leaves for corrections.
    """

    name: str
    mass: float
    wheelbase: float
    track: float
    wheel_diameter: float
    max_steer: float
    max_steer_rate: float
    length: float
    width: float
    vmax: float
    amaxlat: float
    amaxlon: float
    encoder_slots: int = 4
    lateral_margin: float = 0.05

    @property
    def min_radius(self) -> float:
        """Smallest turning radius of the rear axle [m], ``l_wb/tan(max_steer)`` (eq. 13)."""
        return self.wheelbase / np.tan(self.max_steer)


def front_reach(length, wheelbase):
    """Rear axle to front bumper [m], the axles centred in the body: where SUMO places a
    vehicle (its position is the front bumper's)."""
    return 0.5 * (np.asarray(length, float) + wheelbase)


def rear_overhang(length, wheelbase):
    """Rear bumper to rear axle [m], the axles centred in the body."""
    return 0.5 * (np.asarray(length, float) - wheelbase)


PRESETS = {
    # Associated RC10T3 (Table 4, Appendix D). The thesis gives no steering limits; 0.5 rad
    # and 5 rad/s are those of a standard hobby servo (about 0.2 s per 60 degrees).
    "rc10t3": VehiclePreset(
        name="rc10t3",
        mass=1.655,
        wheelbase=0.2794,
        track=0.254,
        wheel_diameter=0.05588,
        max_steer=0.5,
        max_steer_rate=5.0,
        length=0.42,
        width=0.30,
        encoder_slots=4,
        vmax=8.0,  # Appendix C: 8 m/s and 3/4 g
        amaxlat=7.35,
        amaxlon=7.35,
    ),
    # A mid-size passenger car: 35 degrees at the wheels, a 0.6 rad/s wheel rate
    # (about 500 degrees/s at the steering wheel with a 15:1 ratio).
    "passenger": VehiclePreset(
        name="passenger",
        mass=1500.0,
        wheelbase=2.7,
        track=1.6,
        wheel_diameter=0.65,
        max_steer=np.deg2rad(35.0),
        max_steer_rate=0.6,
        length=5.0,
        width=1.8,
        encoder_slots=48,
        vmax=13.9,  # 50 km/h in town, 3 m/s^2 either way
        amaxlat=3.0,
        amaxlon=3.0,
        # 10 % of the grip left for corrections: p95 of max error 13 % lower than with
        # 5 % (0.077 against 0.089 m, RTK, 1,000 routes of curvy) for 0.45 % more time.
        lateral_margin=0.10,
    ),
    # The heavier road vehicles SUMO's scenarios bring. Body (length, width) and amaxlon are
    # SUMO 1.28's defaults for the vClass (its vType defaults: bus 12 x 2.5 m, accel 1.2;
    # truck 7.1 x 2.4 m, 1.3; delivery 6.5 x 2.16 m, 2.6), so that an agent is the body SUMO
    # gives its vehicle; wheelbase and steering from makers' data sheets: a 12 m city bus
    # (Mercedes-Benz Citaro: 5.845 m wheelbase, 21.2 m kerb-to-kerb turning circle, about 37
    # degrees at the inner wheel), a 7.5 t rigid truck (MAN TGL, 3.6-4.5 m, about 35 degrees)
    # and a long-wheelbase van (Mercedes-Benz Sprinter 3.665 m, 13.6 m circle, about 37
    # degrees). Steering rates are slower than the car's (heavier power steering). amaxlat:
    # 1.5 m/s^2 for a bus with standing passengers, 2.0 for a truck, 2.5 for a van.
    "bus": VehiclePreset(
        name="bus",
        mass=15000.0,
        wheelbase=5.845,
        track=2.1,
        wheel_diameter=0.96,
        max_steer=np.deg2rad(37.0),
        max_steer_rate=0.3,
        length=12.0,
        width=2.5,
        encoder_slots=48,
        vmax=13.9,
        amaxlat=1.5,
        amaxlon=1.2,
        lateral_margin=0.10,
    ),
    "truck": VehiclePreset(
        name="truck",
        mass=7500.0,
        wheelbase=4.0,
        track=1.8,
        wheel_diameter=0.9,
        max_steer=np.deg2rad(35.0),
        max_steer_rate=0.4,
        length=7.1,
        width=2.4,
        encoder_slots=48,
        vmax=13.9,
        amaxlat=2.0,
        amaxlon=1.3,
        lateral_margin=0.10,
    ),
    "delivery": VehiclePreset(
        name="delivery",
        mass=3500.0,
        wheelbase=3.665,
        track=1.7,
        wheel_diameter=0.7,
        max_steer=np.deg2rad(37.0),
        max_steer_rate=0.5,
        length=6.5,
        width=2.16,
        encoder_slots=48,
        vmax=13.9,
        amaxlat=2.5,
        amaxlon=2.6,
        lateral_margin=0.10,
    ),
}

#: The preset an agent of each SUMO vehicle class drives with (a scenario's or route file's
#: vehicles); ``passenger`` stands for the experiment's ``fleet.vehicle``. Every other class
#: (bicycles, pedestrians, rail, emergency, ...) stays SUMO's own background vehicle.
VCLASS_PRESETS = {"passenger": "passenger", "bus": "bus", "truck": "truck", "delivery": "delivery"}


def preset_for_vclass(vclass: str, passenger: VehiclePreset | None = None) -> VehiclePreset | None:
    """The preset an agent of SUMO vehicle class ``vclass`` drives with (``passenger``, by
    default the passenger car, for passenger cars), or ``None``: that class is not an
    agent (SUMO drives it)."""
    name = VCLASS_PRESETS.get(vclass)
    if name == "passenger":
        return PRESETS["passenger"] if passenger is None else passenger
    return None if name is None else PRESETS[name]


@dataclass(frozen=True)
class StackedPresets:
    """Several agents' presets as per-agent arrays of the numbers their sensors need
    (:func:`fleet.sensors.on_vehicle`): encoder slots, rear wheel diameter [m], track [m]."""

    encoder_slots: np.ndarray
    wheel_diameter: np.ndarray
    track: np.ndarray


def stacked(presets) -> StackedPresets:
    """One preset per agent, stacked for a batch of mixed vehicles."""
    return StackedPresets(
        np.array([p.encoder_slots for p in presets]),
        np.array([p.wheel_diameter for p in presets], float),
        np.array([p.track for p in presets], float),
    )


def preset(name: str) -> VehiclePreset:
    """The preset called ``name``; the error lists the known ones."""
    try:
        return PRESETS[name]
    except KeyError:
        raise ValueError(f"vehicle preset {name!r} is unknown; choose one of {sorted(PRESETS)}") from None


def point_mass_step(x, y, heading, curvature, ds):
    """Thesis turn model: turn by ``dtheta = kappa*ds`` then move ``ds`` along the new heading.

    ``kappa = F/(m*v^2)``, so ``dtheta = F*ds/(m*v^2)`` (Appendix B step 16); the move is
    the thesis's forward Euler ``dx = ds*cos(theta)``, ``dy = ds*sin(theta)``.
    """
    heading = heading + curvature * ds
    return x + ds * np.cos(heading), y + ds * np.sin(heading), heading


def bicycle_step(x, y, heading, steer, curvature_cmd, ds, dt, wheelbase, max_steer, max_steer_rate):
    """Kinematic bicycle about the rear axle, exact over one step.

    The commanded curvature becomes a front-wheel angle ``delta = atan(l_wb*kappa)``
    (eq. 13), limited to ``max_steer`` and moved toward at most ``max_steer_rate*dt``
    per step; the angle is then held for the step (zero-order hold) and the rear axle
    drives the arc ``kappa = tan(delta)/l_wb`` for ``ds`` exactly.

    Returns ``(x, y, heading, steer, curvature)``.
    """
    target = np.clip(np.arctan(wheelbase * curvature_cmd), -max_steer, max_steer)
    max_change = max_steer_rate * dt
    steer = steer + np.clip(target - steer, -max_change, max_change)
    curvature = np.tan(steer) / wheelbase
    x, y, heading = advance_pose(x, y, heading, ds, curvature)
    return x, y, heading, steer, curvature


@kernel
def _bicycle_batch(x, y, heading, steer, curvature_cmd, ds, active, dt, wheelbase, max_steer, max_steer_rate,
                   out_x, out_y, out_heading, out_steer, out_curvature, curvature):  # fmt: skip
    for i in range(x.size):
        if not active[i]:  # an agent off the road keeps its pose, wheel and last curvature
            out_x[i], out_y[i], out_heading[i] = x[i], y[i], heading[i]
            out_steer[i], out_curvature[i] = steer[i], curvature[i]
            continue
        target = min(max(math.atan(wheelbase[i] * curvature_cmd[i]), -max_steer[i]), max_steer[i])
        change = max_steer_rate[i] * dt
        wheel = steer[i] + min(max(target - steer[i], -change), change)
        kappa = math.tan(wheel) / wheelbase[i]
        out_x[i], out_y[i], out_heading[i] = advance(x[i], y[i], heading[i], ds[i], kappa, 0.0)
        out_steer[i], out_curvature[i] = wheel, kappa


def bicycle_step_batch(x, y, heading, steer, curvature_cmd, ds, active, dt, wheelbase, max_steer,
                       max_steer_rate, curvature):  # fmt: skip
    """:func:`bicycle_step` for a batch in one compiled pass, the agents not ``active``
    kept as they are (their wheel angle and last driven ``curvature`` too): the agents'
    plant. ``bicycle_step`` is its plain reference (the tests hold them equal).

    Returns ``(x, y, heading, steer, curvature)``.
    """
    n = np.size(x)
    out = [np.empty(n) for _ in range(5)]
    per_agent = [argument(a, n) for a in (x, y, heading, steer, curvature_cmd, ds)]
    limits = [argument(a, n) for a in (wheelbase, max_steer, max_steer_rate)]
    mask = argument(active, n, np.bool_)
    _bicycle_batch(*per_agent, mask, float(dt), *limits, *out, argument(curvature, n))
    return tuple(out)


# ----------------------------------------------------------------------------- rear-wheel kinematics


def radius_from_wheel_speeds(v_left, v_right, track):
    """Turn radius ``R = l_t*(v_r + v_l)/(2*(v_r - v_l))`` [m], positive left (eq. 12)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return track * (v_right + v_left) / (2.0 * (v_right - v_left))


def speed_from_wheel_speeds(v_left, v_right):
    """Vehicle speed ``v = (v_r + v_l)/2`` [m/s] at the rear axle centre (eq. 14)."""
    return 0.5 * (v_right + v_left)


def wheel_speeds(v, radius, track):
    """Rear wheel speeds ``(v_l, v_r)`` for speed ``v`` on radius ``R`` (eqs. 15-16)."""
    return v * (1.0 - track / (2.0 * radius)), v * (1.0 + track / (2.0 * radius))


def wheel_speeds_from_curvature(v, curvature, track):
    """Eqs. (15)-(16) written with curvature ``1/R``, defined on straights too."""
    return v * (1.0 - 0.5 * track * curvature), v * (1.0 + 0.5 * track * curvature)


def counts_to_distance(counts, wheel_diameter, slots=4):
    """Wheel travel [m] from encoder counts: ``counts*pi*D/slots`` (Appendix D, 4 slots)."""
    return np.asarray(counts) * np.pi * wheel_diameter / slots


def dead_reckon(x, y, heading, d_left, d_right, track, method="exact"):
    """Pose after the rear wheels travel ``d_left`` and ``d_right`` [m] (eqs. 12-20).

    ``method="thesis"`` uses the local displacement of eqs. (17)-(20),
    ``dx = d*cos(d/R)``, ``dy = d*sin(d/R)``, which puts the end point at the full turn
    angle instead of half of it. ``"exact"`` (default) moves along the arc: the chord
    ``2R*sin(phi/2)`` at angle ``phi/2``, with ``phi = d/R``.
    """
    d = 0.5 * (d_left + d_right)  # eq. (14), integrated over the step
    curvature = (d_right - d_left) / track / np.where(d != 0, d, 1.0)  # 1/R from eq. (12)
    curvature = np.where(d != 0, curvature, 0.0)
    turn = (d_right - d_left) / track
    if method == "thesis":
        dx, dy = d * np.cos(turn), d * np.sin(turn)
        cos_h, sin_h = np.cos(heading), np.sin(heading)
        return x + dx * cos_h - dy * sin_h, y + dx * sin_h + dy * cos_h, heading + turn
    if method == "exact":
        new_x, new_y, _ = advance_pose(x, y, heading, d, curvature)
        return new_x, new_y, heading + turn
    raise ValueError(f"dead-reckoning method {method!r} is unknown; use 'exact' or 'thesis'")
