"""The highway-env peer: the thesis follower races highway-env's ControlledVehicle.

Both drive lane 0 of ``racetrack-v0`` for one flying lap at the same constant speed:
highway-env's vehicle with its own lane-keeping controller (``steering_control``,
kinematic bicycle), pathfleet's default follower on the same lanes converted to a
segment chain. Compared: max and RMS distance from the lane centre, and lap time.
"""

from __future__ import annotations

import numpy as np

from fleet.agent import AgentBatch, AgentParams, Controller, simulate
from fleet.vehicle import VehiclePreset
from networks.highway import loop_route, make_road, route_lanes, route_path

# highway-env's vehicle: 5 m long, wheelbase 5 m (its bicycle uses LENGTH), steering +-pi/3.
HIGHWAY_CAR = VehiclePreset(
    "highway-env",
    mass=1.0,
    wheelbase=5.0,
    track=1.6,
    wheel_diameter=0.6,
    max_steer=np.pi / 3,
    max_steer_rate=10.0,
    length=5.0,
    width=2.0,
    vmax=20.0,  # the peer's fastest lap
    amaxlat=50.0,  # a lap at constant speed: the planner never slows for grip
    amaxlon=5.0,
)


def highway_lap(road, route, path, speed, dt):
    """highway-env's ControlledVehicle around the loop: (lap time, max |e|, rms e).

    The lap is timed by pathfleet's own arrival rule (:meth:`AgentBatch.step
    <fleet.agent.AgentBatch.step>`): the car's station on ``path`` reaches its end,
    measured past the end along the end tangent and interpolated within the step.
    Timing in whole steps would add up to one ``dt`` to highway-env's lap; timing by
    its own lanes would race it over a different length (the tangent chain cuts the
    lanes' kinks). The errors are from highway-env's own lane centres."""
    from highway_env.vehicle.controller import ControlledVehicle

    lanes = route_lanes(road, route)
    first = lanes[0]
    car = ControlledVehicle(
        road,
        first.position(0.0, 0.0),
        first.heading_at(0.0),
        speed,
        target_lane_index=(route[0], route[1], 0),
        target_speed=speed,
    )
    car.route = [(a, b, 0) for a, b in zip(route[:-1], route[1:])][1:]
    road.vehicles = [car]
    end_x, end_y, end_heading = path.segments[-1].end_pose()
    station, t, errors = 0.0, 0.0, []
    lap_time = np.nan
    while np.isnan(lap_time) and t < 10 * path.length / speed:
        car.act()
        car.step(dt)
        x, y = car.position
        s, _ = path.project(x, y, s_last=station, window=(1.0, 4.0 * speed * dt))
        beyond = (x - end_x) * np.cos(end_heading) + (y - end_y) * np.sin(end_heading)
        # A loop ends where it starts: past the end only on the lap's last stretch.
        near_end = station > path.length - 4.0 * speed * dt and beyond > 0
        new_station = path.length + beyond if near_end else float(s[0])
        if new_station >= path.length:
            lap_time = t + dt * (path.length - station) / (new_station - station)
        station = new_station
        t += dt
        lane = road.network.get_lane(car.lane_index)
        errors.append(lane.local_coordinates(car.position)[1])
    e = np.abs(np.asarray(errors))
    return lap_time, float(e.max()), float(np.sqrt(np.mean(e**2)))


def pathfleet_lap(path, speed, dt, Mp=0.1, ts=2.0):
    """The default follower, gains designed from (Mp, ts) at the lap speed (§3.3)."""
    params = AgentParams.designed(
        1,
        Mp,
        ts,
        vehicle_preset=HIGHWAY_CAR,
        scheduled=False,
        vmax=speed,
        v_start=speed,
        v_end=speed,
    )
    batch = AgentBatch([path], [0], params, Controller(dt=dt))
    state, trace = simulate(
        batch, batch.initial_state(speed=speed), 10 * path.length / speed, trace_agents=[0]
    )
    e = np.abs(trace.e[1:, 0])
    return float(state.arrival_time[0]), float(e.max()), float(np.sqrt(np.mean(e**2)))


def run_highway_peer(exp, out=None) -> list[dict]:
    """Rows for each speed of ``grid.vmax`` (default 10, 15, 20 m/s)."""
    speeds = exp.grid.get("vmax", [10.0, 15.0, 20.0])
    dt = exp.dt
    mp, ts = float(exp.agent.get("Mp", 0.1)), float(exp.agent.get("ts", 2.0))
    road = make_road("racetrack-v0")
    route = loop_route(road)
    path = route_path(road, route)
    rows = []
    for speed in speeds:
        laps = {
            "highway-env ControlledVehicle": highway_lap(road, route, path, speed, dt),
            "pathfleet default": pathfleet_lap(path, speed, dt, mp, ts),
        }
        for follower, (t, e_max, e_rms) in laps.items():
            rows.append(
                {
                    "follower": follower,
                    "speed_mps": speed,
                    "lap_time_s": t,
                    "max_cross_track_m": e_max,
                    "rms_cross_track_m": e_rms,
                }
            )
    if out:
        import json
        from pathlib import Path

        Path(out).mkdir(parents=True, exist_ok=True)
        (Path(out) / "highway_peer.json").write_text(json.dumps(rows, indent=2))
    return rows
