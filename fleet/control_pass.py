"""The control law after the plan, one compiled pass over the batch (Appendix B steps
11-15, with the cap of a coupled run): :meth:`fleet.agent.AgentBatch.control` calls it, and
the agents' step in one call (:mod:`fleet.fused`) too. ``AgentBatch.control_plain`` is its
numpy reference, which the tests hold it equal to.
"""

from __future__ import annotations

import math

import numpy as np

from fleet.jit import kernel, np_max, np_min
from fleet.path import curvature_one, heading_one, locate_one, wrap_one


@kernel
def _control_batch(
    planned_v, planned_ds, planned_time, v, driven, cap, brake, seg, s, e, heading_error,
    mass, amaxlat, k_path, k_heading, min_speed, design_speed, knee_speed, end_station,
    s0, length, path_of, first, last, h0, k0, sharpness, dt, flags, active,
    v_out, ds_out, time_out, curvature_out,
):  # fmt: skip
    """:meth:`~fleet.agent.AgentBatch.control_plain` after the plan, per agent: the cap (``_cap_speed``),
    the nominal term's curvature (``feedforward_curvature``), the errors predicted half a
    step ahead (``tracking_errors``) and the steering law (``steering_curvature``).
    ``flags``: thesis planner, feedforward mode (index in :data:`fleet.agent.FEEDFORWARDS`), delay
    compensation, lateral limit, gain scheduling, capped. An agent not ``active`` is held."""
    thesis, feedforward, delay, lateral, scheduled, capped = flags
    for i in range(v.size):
        if not active[i]:
            v_out[i], ds_out[i], time_out[i], curvature_out[i] = v[i], 0.0, dt, driven[i]
            continue
        vi, v_new, ds, moving = v[i], planned_v[i], planned_ds[i], planned_time[i]
        if capped:
            floor = np_max(vi - brake[i] * dt, 0.0)
            limited = np_max(np_min(v_new, cap[i]), floor)
            if limited < v_new:
                v_new, ds, moving = limited, 0.5 * (vi + limited) * dt, dt
        v_steer = v_new if thesis else ds / moving
        g, si = seg[i], s[i]
        here = curvature_one(g, si, s0, k0, sharpness)
        rho = 0.0
        if feedforward == 1:  # "point"
            rho = here
        elif feedforward == 0:  # "step-mean"
            ahead = np_min(si + ds, end_station[i])
            g2 = locate_one(g, ahead, s0, length, path_of, first, last)
            heading_ahead = heading_one(g2, ahead, s0, h0, k0, sharpness)
            turn = wrap_one(heading_ahead - heading_one(g, si, s0, h0, k0, sharpness))
            span = ahead - si
            rho = turn / span if span > 1e-9 else here
        ei, psi = e[i], heading_error[i]
        if delay:
            half = 0.5 * ds
            rel = driven[i] - here
            ei = ei + half * math.sin(psi) + 0.5 * half * half * rel * math.cos(psi)
            psi = psi + half * rel
        if lateral:
            reach = 0.5 * mass[i] * amaxlat[i] / k_path[i]
            ei = np_min(np_max(ei, -reach), reach)
        kp, kh = k_path[i], k_heading[i]
        if scheduled and design_speed[i] > 0:
            v_gain = np_max(v_steer, min_speed[i])
            low = np_min(1.0, v_gain / (knee_speed[i] if knee_speed[i] > 0 else np.inf))
            kp, kh = kp * low * low, kh * (v_gain / design_speed[i]) * low
        force = mass[i] * v_steer * v_steer * rho - kp * ei - kh * psi
        v_eff = np_max(v_steer, min_speed[i])
        kappa = force / (mass[i] * v_eff * v_eff)
        if lateral:
            grip = amaxlat[i] / np_max(np_max(vi, v_new), min_speed[i]) ** 2
            kappa = np_min(np_max(kappa, -grip), grip)
        v_out[i], ds_out[i], time_out[i], curvature_out[i] = v_new, ds, moving, kappa
