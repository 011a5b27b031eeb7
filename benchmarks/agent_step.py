"""Agent-steps per second of the batched follower on the Appendix C path.

Rows: the default follower (time-optimal profile, bicycle), the faithful thesis
follower, and the default follower with sensors and the default localizer on
(``sensors: true``), for 1, 1,000 and 100,000 agents; and the peer timed in the same
run: the plain scalar port of the Appendix C loop in ``thesis_loop.py``. Ratios are
to the peer.

    python benchmarks/agent_step.py [--json] [--agents 1 1000 100000]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from experiments.tables import best_rate, emit, load_script, single_core
from fleet.agent import AgentBatch, Controller
from fleet.path import appendix_c_path
from fleet.thesis_cases import APPENDIX_C, NOISE_CASES

single_core()
thesis_loop = load_script(Path(__file__).resolve().parent / "thesis_loop.py")


def follower_rate(n: int, controller: Controller, steps: int = 5, sensors: bool = False) -> float:
    params = APPENDIX_C.params(n)
    noisy = dict(sensors=NOISE_CASES["gps4hz"], localizer="default") if sensors else {}
    batch = AgentBatch([appendix_c_path()], np.zeros(n, dtype=np.int64), params, controller, **noisy)
    rng = np.random.default_rng(0)
    start = batch.initial_state(lateral_offset=rng.uniform(-0.1, 0.1, n))
    # Warm up into mid-route, where agents are moving on every kind of segment.
    warm = start
    for _ in range(15):
        warm, _ = batch.step(warm)

    def work():
        state = warm
        for _ in range(steps):
            state, _ = batch.step(state)

    return best_rate(work, n * steps)


def peer_rate() -> float:
    steps, _ = thesis_loop.run(thesis_loop.APPENDIX_C)
    return best_rate(lambda: thesis_loop.run(thesis_loop.APPENDIX_C), steps)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--json", action="store_true", help="print the rows as JSON")
    parser.add_argument("--agents", type=int, nargs="+", default=[1, 1000, 100_000])
    args = parser.parse_args(argv)

    peer = peer_rate()
    rows = [{"system": "scalar-appendix-c", "agents": 1, "sensors": False, "agent_steps_per_s": peer}]
    dt = APPENDIX_C.dt
    # The full stack: GPS (1 m, 4 Hz) and 4-slot encoders per agent, the default EKF.
    variants = [
        ("pathfleet-default", Controller(dt=dt), False),
        ("pathfleet-thesis", Controller.thesis(dt), False),
        ("pathfleet-default", Controller(dt=dt), True),
    ]
    for n in args.agents:
        for system, controller, sensors in variants:
            rate = follower_rate(n, controller, sensors=sensors)
            rows.append({"system": system, "agents": n, "sensors": sensors, "agent_steps_per_s": rate})
    for row in rows:
        row["ratio_to_peer"] = row["agent_steps_per_s"] / peer
    columns = [
        ("system", "system", ""),
        ("agents", "agents", ","),
        ("sensors", "sensors", ""),
        ("agent_steps_per_s", "agent-steps/s", ",.0f"),
        ("ratio_to_peer", "x scalar port", ".2f"),
    ]
    emit(rows, columns, args.json, ["peer: the scalar Appendix C loop (benchmarks/thesis_loop.py), same run"])
    return 0


if __name__ == "__main__":
    sys.exit(main())
