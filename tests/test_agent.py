"""The batched agent: batching invariance, guards (thesis Appendix B); the §5 runs are
``test_thesis.py``'s."""

import numpy as np
import pytest

from fleet.agent import AgentBatch, AgentParams, Controller, simulate
from fleet.path import appendix_c_path, chain


def mixed_batch(n, controller):
    rng = np.random.default_rng(7)
    paths = [appendix_c_path(), chain(0, 0, 1.0, [(5, 0), (4, -0.3), (2, 0.6), (6, 0)])]
    params = AgentParams.broadcast(
        n,
        vmax=rng.uniform(3, 9, n),
        amaxlat=rng.uniform(3, 8, n),
        amaxlon=rng.uniform(2, 7, n),
        k_path=rng.uniform(50, 300, n),
        k_heading=rng.uniform(5, 40, n),
        mass=1.75,
    )
    return AgentBatch(paths, rng.integers(0, 2, n), params, controller), rng.uniform(-0.2, 0.2, n)


@pytest.mark.parametrize("controller", [Controller(dt=0.05), Controller.thesis(0.05)])
def test_a_batch_runs_each_agent_exactly_as_alone(controller):
    batch, offsets = mixed_batch(12, controller)
    together, _ = simulate(batch, batch.initial_state(lateral_offset=offsets), 30.0)
    for i in (0, 5, 11):
        params = AgentParams(**{k: v[i : i + 1] for k, v in vars(batch.params).items()})
        alone_batch = AgentBatch(batch.paths, batch.path_of_agent[i : i + 1], params, controller)
        alone, _ = simulate(alone_batch, alone_batch.initial_state(lateral_offset=offsets[i : i + 1]), 30.0)
        for field in ("x", "y", "heading", "v", "arrival_time"):
            assert abs(getattr(alone, field)[0] - getattr(together, field)[i]) <= 1e-12
        assert alone.metrics.max_abs_cross_track[0] == together.metrics.max_abs_cross_track[i]
    assert together.arrived.all()


def test_identical_agents_share_one_profile():
    batch, _ = mixed_batch(4, Controller())
    same = AgentParams.broadcast(50, vmax=5, amaxlat=5, amaxlon=5, k_path=100, k_heading=10)
    shared = AgentBatch(batch.paths, np.zeros(50, dtype=int), same, Controller())
    assert shared.profiles.rows.size == len(batch.paths[0])  # one table, not fifty
    # ... and it is the profile of that path: the closed-form Appendix C bound at 5 m/s,
    # planned 5 % below amaxlat (the lateral margin)
    a, v_arc = 5.0, np.sqrt(0.95 * 5.0 / 0.5)
    ramp_up, ramp_down = 25 / (2 * a), (25 - v_arc**2) / (2 * a)
    straight = 5 / a + (5 - v_arc) / a + (10 - ramp_up - ramp_down) / 5
    expected = 2 * straight + np.pi / v_arc
    assert np.allclose(shared.profiles.time_of_agent, expected, rtol=0, atol=1e-12)


def test_without_delay_compensation_table3_gains_go_unstable_on_the_bicycle():
    path = appendix_c_path()
    errors = {}
    for compensate in (True, False):
        params = AgentParams.broadcast(
            1, vmax=10, amaxlat=7.35, amaxlon=7.35, k_path=2000, k_heading=100, mass=10
        )
        batch = AgentBatch([path], [0], params, Controller(dt=0.05, delay_compensation=compensate))
        state, _ = simulate(batch, batch.initial_state(), 20.0)
        errors[compensate] = state.metrics.max_abs_cross_track[0]
    assert errors[True] < 0.01
    assert errors[False] > 5 * errors[True]


def test_start_at_rest_off_the_path_stays_finite():
    params = AgentParams.broadcast(3, vmax=5, amaxlat=5, amaxlon=5, k_path=2000, k_heading=100, mass=1.0)
    batch = AgentBatch([appendix_c_path()], [0, 0, 0], params, Controller())
    state = batch.initial_state(
        lateral_offset=np.array([0.5, -0.5, 0.0]), heading_offset=np.array([0.3, -0.3, 0])
    )
    for _ in range(20):
        state, info = batch.step(state)
        assert np.all(np.isfinite(info.curvature_cmd)) and np.all(np.isfinite(state.x))


def test_bad_parameters_are_named():
    with pytest.raises(ValueError, match="vmax"):
        AgentParams.broadcast(2, vmax=[1.0, -1.0], amaxlat=1, amaxlon=1, k_path=1, k_heading=1)
    with pytest.raises(ValueError, match="k_paht"):
        AgentParams.broadcast(1, vmax=1, amaxlat=1, amaxlon=1, k_path=1, k_heading=1, k_paht=3)
    with pytest.raises(ValueError, match="planner"):
        Controller(planner="fast")
    params = AgentParams.broadcast(2, vmax=1, amaxlat=1, amaxlon=1, k_path=1, k_heading=1)
    with pytest.raises(ValueError, match="path_of_agent"):
        AgentBatch([appendix_c_path()], [0, 3], params, Controller())


@pytest.mark.parametrize("controller", [Controller(dt=0.1), Controller.thesis(0.1),
                                        Controller(dt=0.1, feedforward="point", delay_compensation=False)],
                         ids=["default", "thesis", "point feedforward"])  # fmt: skip
def test_the_compiled_control_law_is_the_plain_one(controller):
    """What the agents run (:meth:`AgentBatch.control`, one compiled pass after the plan)
    commands what :meth:`AgentBatch.control_plain` does, stage by stage in numpy: with
    and without a cap, designed and scheduled gains, anywhere on a clothoid path."""
    from fleet.path import chain

    n = 4000
    from dataclasses import replace

    path = chain(0.0, 0.0, 0.3, [(20.0, 0.0), (15.0, 0.0, 0.08), (20.0, 0.08), (15.0, 0.08, -0.05),
                                 (25.0, -0.05), (10.0, 0.0)])  # fmt: skip
    rng = np.random.default_rng(2)
    params = AgentParams.designed(n, 0.1, 3.0, vehicle_preset="passenger")
    params = replace(params, design_speed=rng.choice([0.0, 12.0], n))  # some scheduled, some not
    batch = AgentBatch([path], np.zeros(n, dtype=np.int64), params, controller)
    state = batch.initial_state(lateral_offset=rng.uniform(-2.0, 2.0, n),
                                heading_offset=rng.uniform(-0.4, 0.4, n),
                                station=rng.uniform(0.0, path.length, n))  # fmt: skip
    v, driven = rng.uniform(0.0, 20.0, n), rng.uniform(-0.1, 0.1, n)
    caps = [None, rng.uniform(0.0, 15.0, n)]
    for cap, brake in zip(caps, [None, rng.uniform(3.0, 9.0, n)]):
        got = batch.control(state.nav, v, driven, cap, brake)
        want = batch.control_plain(state.nav, v, driven, cap, brake)
        for name in ("v", "ds", "moving_time", "curvature"):
            np.testing.assert_allclose(getattr(got, name), getattr(want, name), rtol=1e-12, atol=1e-12,
                                       err_msg=name)  # fmt: skip
    assert (got.v < batch.control_plain(state.nav, v, driven).v).any()  # the cap bit somewhere
    # Agents off the road do no work (issue 23 item 1): the others' commands are the same
    # to the last bit, and the idle ones are held at their speed, still, their curvature.
    active = rng.uniform(size=n) < 0.3
    part = batch.control(state.nav, v, driven, caps[1], brake, active=active)
    for name in ("v", "ds", "moving_time", "curvature"):
        np.testing.assert_array_equal(getattr(part, name)[active], getattr(got, name)[active], err_msg=name)
    idle = ~active
    np.testing.assert_array_equal(part.v[idle], v[idle])
    np.testing.assert_array_equal(part.curvature[idle], driven[idle])
    assert (part.ds[idle] == 0).all() and (part.moving_time[idle] == controller.dt).all()


def _state_arrays(state, prefix="state"):
    """Every array of an agent state's tree, by its path of field names."""
    from dataclasses import fields, is_dataclass

    out = {}
    for f in fields(state):
        value = getattr(state, f.name)
        if is_dataclass(value):
            out.update(_state_arrays(value, f"{prefix}.{f.name}"))
        elif value is not None:
            out[f"{prefix}.{f.name}"] = np.asarray(value)
    return out


@pytest.mark.parametrize("sensing", ["exact", "gps", "encoders, heading and latency"])
def test_the_step_in_one_call_is_the_step_by_stages_to_the_bit(sensing):
    """The agents' step in one compiled call (:mod:`fleet.fused`, issue 23 item 2) gives
    what :meth:`AgentBatch.step_by_stages` gives, every array of the state equal to the
    last bit after 800 steps of a fleet on two paths (one with clothoids), with each
    agent idle on about a third of the steps, under caps, and most of them arriving."""
    from fleet.sensors import SensorModel

    n = 120
    rng = np.random.default_rng(5)
    turns = [(4.0, 0.0), (3.0, 0.0, 0.4), (4.0, 0.4), (3.0, 0.4, -0.25), (5.0, -0.25)]
    paths = [appendix_c_path(), chain(0.0, 0.0, 0.3, turns)]
    models = {
        "exact": None,
        "gps": SensorModel(gps_sigma=1.0, gps_rate_hz=4.0, gps_dropout=0.1, encoder_sigma=np.inf, seed=2),
        "encoders, heading and latency": SensorModel(
            gps_sigma=rng.uniform(0.1, 2.0, n), gps_rate_hz=10.0, gps_latency_s=0.2, gps_outlier=0.05,
            gps_outlier_m=10.0, encoder_sigma=0.05, heading_sigma=0.02, wheel_travel_sigma=0.003,
            slip_sigma=0.02, seed=4,
        ),  # fmt: skip
    }
    model = models[sensing]
    params = AgentParams.designed(n, 0.1, 2.0, vehicle_preset="rc10t3")
    batch = AgentBatch(paths, rng.integers(0, 2, n), params, Controller(), sensors=model,
                       localizer=None if model is None else "default")  # fmt: skip
    assert batch._one_pass is not None
    # Each its own state: the histogram grows in place, and a spent state's arrays too.
    one, spent, staged = batch.initial_state(), batch.initial_state(), batch.initial_state()
    for _ in range(800):
        active, cap = rng.uniform(size=n) < 0.7, rng.uniform(0.0, 6.0, n)
        one, one_info = batch.step(one, active, cap, 3.0)
        spent, spent_info = batch.step(spent, active, cap, 3.0, spent=True)
        staged, staged_info = batch.step_by_stages(staged, active, cap, 3.0)
    want = _state_arrays(staged)
    for got in (_state_arrays(one), _state_arrays(spent)):
        assert got.keys() == want.keys()
        for name in got:
            np.testing.assert_array_equal(got[name], want[name], err_msg=name)
    for info in (one_info, spent_info):
        for name in ("accel", "curvature_cmd", "curvature", "lateral_accel"):
            np.testing.assert_array_equal(getattr(info, name), getattr(staged_info, name), err_msg=name)
    assert one.arrived.mean() > 0.5 and one.metrics.steps.min() > 0
    # A state not spent is left as it was (but for its histogram, which grows in place).
    kept = {name: value.copy() for name, value in _state_arrays(one).items()}
    batch.step(one, active, cap, 3.0)
    for name, value in _state_arrays(one).items():
        if "histogram" not in name:
            np.testing.assert_array_equal(value, kept[name], err_msg=name)


def test_batches_without_a_step_in_one_call_step_by_stages():
    """A point-mass plant, the thesis's filter or a gyro step by stages (no one-call step)."""
    from fleet.sensors import SensorModel

    params = AgentParams.designed(2, 0.1, 2.0, vehicle_preset="rc10t3")
    gps = SensorModel(gps_sigma=1.0, gps_rate_hz=4.0, encoder_sigma=np.inf)
    gyro = SensorModel(gps_sigma=1.0, gps_rate_hz=4.0, encoder_sigma=np.inf, gyro_rate_hz=50.0,
                       gyro_sigma=0.01)  # fmt: skip

    def one_pass(controller=None, sensors=None, localizer=None):
        controller = Controller() if controller is None else controller
        return AgentBatch([appendix_c_path()], [0, 0], params, controller, sensors, localizer)._one_pass

    assert one_pass(Controller(plant="point-mass")) is None
    assert one_pass(sensors=gps, localizer="thesis") is None
    assert one_pass(sensors=gyro, localizer="default") is None
    assert one_pass(sensors=gps, localizer="default") is not None and one_pass() is not None
