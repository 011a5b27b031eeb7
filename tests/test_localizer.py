"""Sensors and localizers (thesis §4.3, §5.3, Figs. 20-21), checked against filterpy."""

import numpy as np
import pytest
from filterpy.kalman import KalmanFilter

from fleet.agent import AgentBatch, AgentParams, Controller, simulate
from fleet.localizer import GATE_1D, GATE_2D, REACQUIRE, OdometryFilter, ThesisFilter
from fleet.path import appendix_c_path, chain, wrap_angle
from fleet.sensors import IMU_PRESET, SensorModel, Sensors
from fleet.thesis_cases import APPENDIX_C, NOISE_CASES


def circle_truth(n, steps, dt=0.1):
    """Bicycle-like truth for ``n`` agents: each drives its own speed and curvature."""
    v = 2.0 + np.arange(n)
    kappa = 0.3 * np.sin(np.arange(n) + 1.0)
    x = y = h = np.zeros(n)
    for _ in range(steps):
        ds = v * dt
        turn = kappa * ds
        x = x + ds * np.sinc(turn / 2 / np.pi) * np.cos(h + turn / 2)
        y = y + ds * np.sinc(turn / 2 / np.pi) * np.sin(h + turn / 2)
        h = h + turn
        yield x, y, h, ds, kappa


def recorded(model, n=5, steps=80, dt=0.1):
    sensors = Sensors(model, np.arange(n), dt)
    state = sensors.initial_state(np.zeros(n), np.zeros(n))
    out = []
    for k, (x, y, h, ds, kappa) in enumerate(circle_truth(n, steps, dt)):
        state, readings = sensors.read(state, (k + 1) * dt, x, y, h, ds, kappa)
        out.append((readings, kappa, ds, x, y))
    return sensors.model, out


MODEL = SensorModel(
    gps_sigma=0.5,
    gps_rate_hz=4.0,
    encoder_sigma=0.05,
    encoder_slots=32,
    slip_sigma=0.01,
    gps_outlier=0.05,
    gps_outlier_m=8.0,
    seed=11,
)


def test_thesis_filter_matches_filterpy_per_agent():
    model, data = recorded(MODEL)
    n = 5
    filt = ThesisFilter(model, 0.1)
    state = filt.initial_state(np.zeros(n), np.zeros(n), np.zeros(n))
    refs = []
    for _ in range(n):
        kf = KalmanFilter(dim_x=2, dim_z=4)
        kf.x = np.zeros(2)
        kf.F = np.eye(2)
        kf.Q = np.zeros((2, 2))
        kf.P = 0.1 * np.eye(2)
        refs.append({"kf": kf, "x": 0.0, "y": 0.0, "h": 0.0})
    for readings, kappa, ds, _, _ in data:
        state = filt.step(state, readings, kappa, ds)
        est = state.estimate
        for i, ref in enumerate(refs):
            ref["h"] += kappa[i] * ds[i]
            ref["x"] += ds[i] * np.cos(ref["h"])
            ref["y"] += ds[i] * np.sin(ref["h"])
            kf = ref["kf"]
            kf.predict()
            z_enc = [ref["x"] - readings.encoder_x[i], ref["y"] - readings.encoder_y[i]]
            r_enc = model.encoder_sigma[i] ** 2
            if readings.gps_valid[i]:
                z = [ref["x"] - readings.gps_x[i], ref["y"] - readings.gps_y[i], *z_enc]
                R = np.diag([model.gps_sigma[i] ** 2] * 2 + [r_enc] * 2)
                kf.update(np.array(z), R=R, H=np.array([[1, 0], [0, 1], [1, 0], [0, 1.0]]))
            else:
                kf.update(np.array(z_enc), R=r_enc * np.eye(2), H=np.eye(2))
            assert abs(est.x[i] - (ref["x"] - kf.x[0])) < 1e-9
            assert abs(est.y[i] - (ref["y"] - kf.x[1])) < 1e-9
            assert abs(state.p[i] - kf.P[0, 0]) < 1e-12 and abs(kf.P[0, 1]) < 1e-15


HEADING_AND_LATENCY = SensorModel(
    gps_sigma=0.5,
    gps_rate_hz=10.0,
    gps_latency_s=0.2,
    gps_invalid=0.1,
    gps_outlier=0.6,  # runs of gated fixes, so that the filter re-acquires
    gps_outlier_m=30.0,
    encoder_sigma=np.inf,
    encoder_slots=32,
    slip_sigma=0.01,
    heading_sigma=0.05,
    seed=12,
)
GYRO = SensorModel(
    gps_sigma=0.05,
    gps_rate_hz=5.0,
    encoder_sigma=np.inf,
    encoder_slots=16,
    wheel_travel_sigma=0.002,
    slip_sigma=0.02,
    gyro_rate_hz=100.0,
    gyro_sigma=0.01,
    gyro_bias_sigma=0.02,
    gyro_bias_walk=1e-3,
    gyro_latency_s=0.1,
    seed=13,
)


def reference_motion(x, d_left, d_right, kappa, yaw_rate, m, i, floors, dt):
    """The default filter's model, from the thesis's wheel kinematics, for one agent:
    ``(f(x), var_d, var_turn, turn)``. Works on complex states (for complex-step slopes).

    The turn of the step is the inverse-variance mean of the wheels' (eq. 12, less the
    slip state's turn per metre times the travel), the servo's (curvature times travel)
    and, with a reading, the gyro's (rate less the bias state, times dt); the rear axle
    moves by the chord of that arc at the mid heading (eqs. 17-20 without their
    half-angle slip); the speed becomes d/dt; slip and bias persist.
    """
    count = np.pi * m.wheel_diameter[i] / m.encoder_slots[i]
    q_wheel = 2 * count**2 / 12 + 2 * m.wheel_travel_sigma[i] ** 2
    var_wheel = 2 * q_wheel / m.track[i] ** 2
    d = 0.5 * (d_left + d_right)
    var_command = (floors.steering * d) ** 2 + 1e-12
    sources = [((d_right - d_left) / m.track[i] - x[4] * d, var_wheel), (kappa * d, var_command)]
    if x.size > 5 and np.isfinite(yaw_rate):
        sources.append(((yaw_rate - x[5]) * dt, (m.gyro_sigma[i] * dt) ** 2 + 1e-18))
    info = sum(1 / var for _, var in sources)
    turn = sum(value / var for value, var in sources) / info
    var_d = 0.5 * (q_wheel + (m.slip_sigma[i] * d) ** 2)
    return move(x, d, turn, dt), var_d, 1 / info, turn


def move(x, d, turn, dt):
    chord = d * (np.sin(turn / 2) / (turn / 2) if turn != 0 else 1.0)
    out = x.copy()
    out[0] = x[0] + chord * np.cos(x[2] + turn / 2)
    out[1] = x[1] + chord * np.sin(x[2] + turn / 2)
    out[2] = x[2] + turn
    out[3] = d / dt
    return out


def complex_step(f, x, h=1e-30):
    """Jacobian of ``f`` at ``x`` by complex steps: exact to rounding, no differences."""
    cols = []
    for j in range(x.size):
        step = x.astype(complex)
        step[j] += 1j * h
        cols.append(np.imag(f(step)) / h)
    return np.array(cols).T


def reference_predict(x, P, readings, i, kappa, m, floors, dt):
    args = (readings.d_left[i], readings.d_right[i], kappa[i])
    yaw = readings.yaw_rate[i] if readings.yaw_rate is not None else np.nan
    mean, var_d, var_turn, turn = reference_motion(x, *args, yaw, m, i, floors, dt)
    F = complex_step(lambda z: reference_motion(z, *args, yaw, m, i, floors, dt)[0], x)
    d = 0.5 * (args[0] + args[1])
    G = complex_step(lambda u: move(x.astype(complex), u[0], u[1], dt), np.array([d, turn]))
    Q = G @ np.diag([var_d, var_turn]) @ G.T
    Q[np.diag_indices(4)] += (floors.position, floors.position, floors.heading, floors.speed)
    Q[4, 4] += floors.slip_walk
    if x.size > 5:
        Q[5, 5] += m.gyro_bias_walk[i] ** 2 * dt
    return mean, F, Q


@pytest.mark.parametrize(
    "model", [MODEL, HEADING_AND_LATENCY, GYRO], ids=["gps-encoder", "heading-latency", "gyro"]
)
def test_default_filter_matches_filterpy_per_agent(model):
    """The compiled step against filterpy, agent by agent: the prediction from the model
    written here (its F and Q by complex steps), then the gated GPS (latency-compensated,
    re-acquired after REACQUIRE gated fixes), encoder-position and heading updates."""
    model, data = recorded(model)
    n = 5
    latency = int(round(model.gps_latency_s / 0.1))
    filt = OdometryFilter(model, 0.1, latency_steps=latency)
    state = filt.initial_state(np.zeros(n), np.zeros(n), np.zeros(n))
    assert state.x.shape[1] == (6 if model.has_gyro else 5)
    refs, history, in_a_row = [], [], [0] * n
    for i in range(n):
        kf = KalmanFilter(dim_x=state.x.shape[1], dim_z=2)
        kf.x = state.x[i].copy()
        kf.P = state.P[i].copy()
        refs.append(kf)
        history.append([kf.x[:2].copy() for _ in range(latency)])
    outliers = invalid = reacquired = gyro_steps = 0
    for readings, kappa, ds, _, _ in data:
        new = filt.step(state, readings, kappa, ds)
        for i, kf in enumerate(refs):
            mean, F, Q = reference_predict(kf.x, kf.P, readings, i, kappa, model, filt.floors, 0.1)
            # filterpy's linear predict reproduces the EKF mean with B*u = f(x) - F*x.
            kf.predict(u=np.array([1.0]), B=(mean - F @ kf.x)[:, None], F=F, Q=Q)
            gyro_steps += readings.yaw_rate is not None and np.isfinite(readings.yaw_rate[i])
            gps = np.array([readings.gps_x[i], readings.gps_y[i]])
            if latency:  # the fix is from `latency` steps ago: add the motion estimated since
                gps = gps + (kf.x[:2] - history[i][0])
            H = np.eye(kf.x.size)[:2]
            for z, sigma, valid, is_gps in (
                (gps, model.gps_sigma[i], readings.gps_valid[i], True),
                ((readings.encoder_x[i], readings.encoder_y[i]), model.encoder_sigma[i], True, False),
            ):
                if not valid or not np.isfinite(sigma):
                    continue
                if not np.isfinite(z).all():
                    invalid += 1
                    continue
                R = sigma**2 * np.eye(2)
                y = np.asarray(z) - H @ kf.x
                gate = np.inf if is_gps and in_a_row[i] >= REACQUIRE else GATE_2D
                reacquired += is_gps and in_a_row[i] >= REACQUIRE
                if y @ np.linalg.solve(H @ kf.P @ H.T + R, y) >= gate:
                    outliers += 1
                    in_a_row[i] += is_gps
                    continue
                in_a_row[i] = 0 if is_gps else in_a_row[i]
                kf.update(np.asarray(z), R=R, H=H)
            z = readings.heading[i]
            if np.isfinite(model.heading_sigma[i]):
                # filterpy takes z - Hx as it comes: hand it the wrapped innovation.
                innovation = float(wrap_angle(z - kf.x[2]))
                r = model.heading_sigma[i] ** 2
                if innovation**2 / (kf.P[2, 2] + r) < GATE_1D:
                    kf.update(np.array([kf.x[2] + innovation]), R=np.array([[r]]), H=np.eye(kf.x.size)[2:3])
                else:
                    outliers += 1
            history[i] = (history[i] + [kf.x[:2].copy()])[1:] if latency else history[i]
            assert np.max(np.abs(new.x[i] - kf.x)) < 1e-9
            assert np.max(np.abs(new.P[i] - kf.P)) < 1e-9
        state = new
    assert outliers == int(state.rejected_outlier.sum())
    assert invalid == int(state.rejected_invalid.sum())
    if np.any(model.gps_outlier > 0):
        assert outliers > 0
    if model.gps_latency_s > 0:  # the jumps are large enough to gate runs of fixes
        assert reacquired > 0 and invalid > 0
    if model.has_gyro:
        assert gyro_steps == n * len(data)  # a 100 Hz gyro has a reading every step


def learned(model, steps=600):
    """Drive the circle truth for a minute; the filter's final state and the sensors'."""
    n = 5
    sensors = Sensors(model, np.arange(n), 0.1)
    truth = sensors.initial_state(np.zeros(n), np.zeros(n))
    filt = OdometryFilter(sensors.model, 0.1)
    state = filt.initial_state(np.zeros(n), np.zeros(n), np.zeros(n))
    for k, (x, y, h, ds, kappa) in enumerate(circle_truth(n, steps)):
        truth, readings = sensors.read(truth, 0.1 * (k + 1), x, y, h, ds, kappa)
        state = filt.step(state, readings, kappa, ds)
    return state, truth


def test_the_filter_learns_each_agents_wheel_slip():
    """A constant slip difference between the wheels turns the wheels' heading at
    ``(s_r - s_l)/l_t`` per metre; the GPS reveals it, and the slip state converges."""
    model = SensorModel(
        gps_sigma=0.05, gps_rate_hz=10.0, encoder_sigma=np.inf, encoder_slots=64, slip_sigma=0.02, seed=3
    )
    state, truth = learned(model)
    slip_turn = (truth.slip[:, 1] - truth.slip[:, 0]) / model.track  # [rad/m]
    assert np.abs(slip_turn).max() > 0.1  # a real bias: 0.1 rad/m turns a car 1 rad/s at 10 m/s
    assert np.all(np.abs(state.x[:, 4] - slip_turn) < 0.1 * np.abs(slip_turn).max())


def test_the_filter_learns_each_agents_gyro_bias():
    """The gyro's bias is a state too: two minutes of driving shrink its uncertainty to a
    third of the prior spread, and every agent's estimate lies within three posterior
    sigmas of the bias its gyro really has."""
    model = SensorModel(
        gps_sigma=0.05, gps_rate_hz=10.0, encoder_sigma=np.inf, encoder_slots=64, seed=4, **IMU_PRESET
    )
    state, truth = learned(model, steps=1200)
    sigma = np.sqrt(state.P[:, 5, 5])
    assert np.all(sigma < model.gyro_bias_sigma / 3)
    assert np.all(np.abs(state.x[:, 5] - truth.gyro_bias) < 3 * sigma)


def test_each_agent_draws_its_own_stream_whatever_the_batch():
    model = MODEL.broadcast(1)
    alone = Sensors(MODEL, [3], 0.1)
    crowd = Sensors(MODEL, [0, 1, 2, 3, 4], 0.1)
    s1 = alone.initial_state(np.zeros(1), np.zeros(1))
    s5 = crowd.initial_state(np.zeros(5), np.zeros(5))
    for k in range(20):
        s1, r1 = alone.read(
            s1, 0.1 * (k + 1), np.ones(1), np.ones(1), np.zeros(1), np.full(1, 0.2), np.zeros(1)
        )
        s5, r5 = crowd.read(
            s5, 0.1 * (k + 1), np.ones(5), np.ones(5), np.zeros(5), np.full(5, 0.2), np.zeros(5)
        )
        assert r1.encoder_x[0] == r5.encoder_x[3]
        assert np.isnan(r1.gps_x[0]) == np.isnan(r5.gps_x[3])
    assert len(set(np.round(r5.encoder_x, 12))) == 5  # agents differ
    assert model.gps_sigma.shape == (1,)


def test_gps_rate_and_encoder_quantization():
    model, data = recorded(SensorModel(gps_rate_hz=4.0, encoder_slots=4, seed=1), n=3, steps=100)
    fixes = np.array([r.gps_valid for r, *_ in data]).sum(axis=0)
    assert np.all(np.abs(fixes - 40) <= 1)  # 10 s at 4 Hz
    travel = np.array([r.d_left for r, *_ in data])
    count = np.pi * 0.05588 / 4
    assert np.allclose(travel / count, np.round(travel / count))  # whole counts only


def follower(sensors, localizer, path=None, max_time=60.0, **overrides):
    params = APPENDIX_C.params(1, **overrides)
    controller = Controller(dt=APPENDIX_C.dt)
    batch = AgentBatch(
        [path or appendix_c_path()], [0], params, controller, sensors=sensors, localizer=localizer
    )
    return batch, simulate(batch, batch.initial_state(), max_time, trace_agents=[0])


def long_route():
    wiggle = [(20.0, 0.0), (3.0, 0.1), (6.0, -0.1), (3.0, 0.1)]
    return chain(0, 0, 0, wiggle * 10)  # 320 m of gentle S-bends


TRIM = {"curvature_bias": 0.01}  # the truck pulls with a 100 m radius: a steering trim error


def estimate_errors(localizer):
    batch, _ = follower(NOISE_CASES["fig20"], localizer, long_route(), 120.0, **TRIM)
    state, errors, gains = batch.initial_state(), [], []
    while not state.arrived.all() and state.t < 120.0:
        if localizer == "thesis":  # the encoder's Kalman gain per axis, from the prior P = p*I
            gains.append(state.localizer.p[0] / (state.localizer.p[0] + 0.02**2))
        state, _ = batch.step(state)
        est = state.localizer.estimate
        errors.append(np.hypot(est.x[0] - state.x[0], est.y[0] - state.y[0]))
        if localizer == "thesis":
            gains.append(state.localizer.p[0] / (state.localizer.p[0] + 0.02**2))
    return state, np.asarray(errors), np.asarray(gains)


def test_thesis_gain_collapses_and_its_estimate_drifts_over_a_long_run():
    state, errors, gains = estimate_errors("thesis")
    q = errors.size // 4
    assert gains[0] > 0.99 and gains[-1] < 0.005
    assert errors[-q:].mean() > 3 * errors[:q].mean()
    assert errors[-q:].mean() > 0.3


def test_default_filter_error_stays_bounded_over_the_same_run():
    state, errors, _ = estimate_errors("default")
    q = errors.size // 4
    assert state.arrived[0]
    assert errors[-q:].mean() < 1.5 * errors[:q].mean() + 0.01
    assert errors.max() < 0.15


def test_outages_only_predict_and_the_covariance_grows():
    model = SensorModel(gps_dropout=1.0, encoder_sigma=np.inf, encoder_slots=32, seed=3)
    m, data = recorded(model, n=2, steps=50)
    filt = OdometryFilter(m, 0.1)
    state = filt.initial_state(np.zeros(2), np.zeros(2), np.zeros(2))
    variance = []
    for readings, kappa, ds, _, _ in data:
        assert not readings.gps_valid.any()
        state = filt.step(state, readings, kappa, ds)
        variance.append(state.position_variance.copy())
    variance = np.array(variance)
    # prediction alone: the position uncertainty only grows (sampled every 10 steps)
    assert np.all(np.diff(variance[::10], axis=0) > 0)
    assert np.all(variance[-1] > 3 * variance[0])


@pytest.mark.parametrize("localizer", ["thesis", "default"])
def test_corrupt_and_jumping_fixes_are_rejected_and_counted(localizer):
    # The faithful filter has no gate, so it only gets corrupt (NaN) fixes; the default gets 50 m jumps too.
    jumps = 0.2 if localizer == "default" else 0.0
    bad = SensorModel(
        gps_sigma=0.05,
        gps_rate_hz=10.0,
        gps_invalid=0.3,
        gps_outlier=jumps,
        gps_outlier_m=50.0,
        encoder_sigma=np.inf,
        encoder_slots=64,
        seed=5,
    )
    batch, (state, trace) = follower(bad, localizer)
    loc = state.localizer
    assert state.arrived[0]
    assert loc.rejected_invalid[0] > 5
    if localizer == "default":
        assert loc.rejected_outlier[0] > 3
        assert state.metrics.max_estimate_error[0] < 0.5
    # (the thesis filter drifts whatever the input: its model is the point mass)
    est = loc.estimate
    assert np.isfinite(est.x).all() and np.isfinite(est.y).all() and np.isfinite(trace.x).all()


def test_sensor_settings_are_validated():
    with pytest.raises(ValueError, match="gps_dropout"):
        SensorModel(gps_dropout=2.0).broadcast(1)
    with pytest.raises(ValueError, match="gps_rate_hz"):
        SensorModel(gps_rate_hz=0.0).broadcast(1)
    with pytest.raises(ValueError, match="together"):
        AgentBatch(
            [appendix_c_path()],
            [0],
            AgentParams.broadcast(1, vmax=1, amaxlat=1, amaxlon=1, k_path=1, k_heading=1),
            Controller(),
            sensors=MODEL,
        )


@pytest.mark.parametrize("idle_share", [0.0, 0.7])
def test_the_compiled_sensor_read_is_the_plain_one(idle_share):
    """What the agents run (:meth:`Sensors.read`, one compiled pass) reads what
    :meth:`Sensors.read_plain` does, every channel on for some agents: the same fixes,
    dropouts, outliers, corrupt fixes, counts, encoder positions and headings. Agents off
    the road (a share of them idle each step) read nothing and keep their state."""
    n, dt = 3000, 0.1
    rng = np.random.default_rng(11)
    some = rng.uniform(size=n) < 0.5
    model = SensorModel(
        gps_sigma=rng.uniform(0.02, 2.0, n), gps_rate_hz=rng.choice([1.0, 4.0, 10.0, 20.0], n),
        gps_latency_s=0.2, gps_dropout=np.where(some, 0.3, 0.0), gps_outlier=0.2, gps_outlier_m=15.0,
        gps_invalid=np.where(some, 0.0, 0.1), encoder_sigma=np.where(some, 0.05, np.inf),
        wheel_travel_sigma=0.003, slip_sigma=0.02, heading_sigma=np.where(some, np.inf, 0.01), seed=3,
    )  # fmt: skip
    sensors = Sensors(model, np.arange(n) * 7 + 1, dt)
    x, y, heading = rng.uniform(-100, 100, n), rng.uniform(-100, 100, n), rng.uniform(-3, 3, n)
    compiled = plain = sensors.initial_state(x, y)
    for step in range(40):
        ds, kappa = rng.uniform(0.0, 2.0, n), rng.uniform(-0.3, 0.3, n)
        x, y, heading = x + ds * np.cos(heading), y + ds * np.sin(heading), heading + kappa * ds
        t = (step + 1) * dt
        active = rng.uniform(size=n) >= idle_share if idle_share else None
        before = compiled
        compiled, got = sensors.read(compiled, t, x, y, heading, ds, kappa, active)
        plain, want = sensors.read_plain(plain, t, x, y, heading, ds, kappa, active)
        if active is not None:
            idle = ~active
            assert not got.gps_valid[idle].any() and np.isnan(got.gps_x[idle]).all()
            assert (got.d_left[idle] == 0).all() and (got.d_right[idle] == 0).all()
            for name in ("travel", "counts", "next_fix", "history"):
                assert np.array_equal(getattr(compiled, name)[idle], getattr(before, name)[idle]), name
        for name in ("gps_valid", "gps_x", "gps_y", "d_left", "d_right", "encoder_x", "encoder_y", "heading"):
            np.testing.assert_allclose(getattr(got, name), getattr(want, name), rtol=1e-12, atol=1e-12,
                                       err_msg=f"{name} at step {step}")  # fmt: skip
        for name in ("travel", "counts", "next_fix", "history"):
            np.testing.assert_allclose(getattr(compiled, name), getattr(plain, name), rtol=1e-12,
                                       err_msg=name)  # fmt: skip
    assert compiled.step == plain.step == 40
    assert np.isnan(got.gps_x).any() and got.gps_valid.any() and np.isfinite(got.heading).any()
