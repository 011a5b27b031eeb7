"""Traces in SUMO's floating car data (FCD) format, for sumo-gui and SUMO's tools.

SUMO's FCD output is ``<fcd-export><timestep time=".."><vehicle id=".." x=".." y=".."
angle=".." type=".." speed=".." pos=".." lane=".." slope="0"/>...``, with the angle in
degrees clockwise from north (navigation convention).
"""

from __future__ import annotations

from xml.sax.saxutils import quoteattr

import numpy as np


def sumo_angle(heading, decimals: int = 2):
    """SUMO's vehicle angle [deg]: clockwise from north, from a heading counter-clockwise
    from east, rounded to ``decimals`` as the FCD writes it and within [0, 360) after the
    rounding (359.996 would print as 360.00)."""
    return np.mod(np.round(np.mod(90.0 - np.degrees(heading), 360.0), decimals), 360.0)


def write_fcd(path, trace, fleet, vehicle_type: str = "passenger") -> int:
    """Write a fleet trace (from :meth:`Fleet.run` with ``trace_agents``) as FCD XML: each
    agent's rear axle (not SUMO's front bumper, which :class:`FcdStream` writes), its lane
    and its position on that lane.

    Agents are written only while on the road. Returns the number of vehicle rows.
    """
    agents = np.asarray(trace.agents)
    k = trace.stretch
    pos = fleet.lane_position(k, trace.s, on_lane=True)
    rows = 0
    with open(path, "w", encoding="utf-8") as fh:
        fh.write('<?xml version="1.0" encoding="UTF-8"?>\n<fcd-export>\n')
        for i, t in enumerate(trace.t):
            fh.write(f'    <timestep time="{t:.2f}">\n')
            for j in np.flatnonzero(trace.on_road[i]).tolist():
                lane = fleet.lane_names[int(fleet.stretch_lane[k[i, j]])]
                fh.write(
                    f'        <vehicle id="{int(agents[j])}" x="{trace.x[i, j]:.2f}" '
                    f'y="{trace.y[i, j]:.2f}" '
                    f'angle="{sumo_angle(trace.heading[i, j]):.2f}" type={quoteattr(vehicle_type)} '
                    f'speed="{trace.v[i, j]:.2f}" pos="{pos[i, j]:.2f}" lane={quoteattr(lane)} '
                    'slope="0.00"/>\n'
                )
                rows += 1
            fh.write("    </timestep>\n")
        fh.write("</fcd-export>\n")
    return rows


class FcdStream:
    """FCD written step by step (``.gz`` compressed), as SUMO writes ``--fcd-output``:
    each vehicle's front-bumper position, navigational angle and speed."""

    def __init__(self, path):
        import gzip

        self.path = str(path)
        opener = gzip.open if self.path.endswith(".gz") else open
        self.fh = opener(self.path, "wt", encoding="utf-8")
        self.fh.write('<?xml version="1.0" encoding="UTF-8"?>\n<fcd-export>\n')
        self.rows = 0

    def step(self, time: float, ids, x, y, heading, speed) -> None:
        angle = sumo_angle(np.asarray(heading, float))
        lines = [f'    <timestep time="{time:.2f}">\n']
        for vid, px, py, a, v in zip(ids, np.asarray(x).tolist(), np.asarray(y).tolist(), angle.tolist(),
                                     np.asarray(speed).tolist()):  # fmt: skip
            where = f'x="{px:.2f}" y="{py:.2f}" angle="{a:.2f}" speed="{v:.2f}"'
            lines.append(f"        <vehicle id={quoteattr(str(vid))} {where}/>\n")
        lines.append("    </timestep>\n")
        self.fh.write("".join(lines))
        self.rows += len(ids)

    def close(self) -> None:
        self.fh.write("</fcd-export>\n")
        self.fh.close()
