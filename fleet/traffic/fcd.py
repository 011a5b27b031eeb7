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


def write_fcd(path, trace, lanes, vehicle_type: str = "passenger") -> int:
    """Write a fleet trace (from :meth:`Fleet.run` with ``trace_agents``) as FCD XML: each
    agent's rear axle (not SUMO's front bumper, which :class:`FcdStream` writes), its lane
    and its position on that lane (``lanes``: the fleet's routes' :class:`fleet.traffic.lanes.RouteLanes`).

    Agents are written only while on the road. Returns the number of vehicle rows.
    """
    agents = np.asarray(trace.agents)
    k = trace.stretch
    pos = lanes.lane_position(k, trace.s, on_lane=True)
    rows = 0
    with open(path, "w", encoding="utf-8") as fh:
        fh.write('<?xml version="1.0" encoding="UTF-8"?>\n<fcd-export>\n')
        for i, t in enumerate(trace.t):
            fh.write(f'    <timestep time="{t:.2f}">\n')
            for j in np.flatnonzero(trace.on_road[i]).tolist():
                lane = lanes.lane_names[int(lanes.stretch_lane[k[i, j]])]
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


#: A row's values, as SUMO writes them (two decimals), for ``%`` formatting.
_ROW_VALUES = 'x="%.2f" y="%.2f" angle="%.2f" speed="%.2f"'


class FcdStream:
    """FCD written step by step (``.gz`` compressed at zlib's default level 6, not Python's
    9), as SUMO writes ``--fcd-output``: each vehicle's front-bumper position, navigational
    angle and speed. A step is one format operation over all its rows, each vehicle's quoted
    id made once (measured on cologne8: less per row than SUMO's own writer)."""

    def __init__(self, path):
        import gzip

        self.path = str(path)
        if self.path.endswith(".gz"):
            self.fh = gzip.open(self.path, "wt", encoding="utf-8", compresslevel=6)
        else:
            self.fh = open(self.path, "w", encoding="utf-8")
        self.fh.write('<?xml version="1.0" encoding="UTF-8"?>\n<fcd-export>\n')
        self.rows = 0
        self._row_format: dict = {}  # vehicle id -> its row's format

    def _format(self, vid) -> str:
        row = self._row_format.get(vid)
        if row is None:
            quoted = quoteattr(str(vid)).replace("%", "%%")
            row = self._row_format[vid] = f"        <vehicle id={quoted} {_ROW_VALUES}/>\n"
        return row

    def step(self, time: float, ids, x, y, heading, speed) -> None:
        values = np.column_stack([x, y, sumo_angle(np.asarray(heading, float)), speed]).ravel().tolist()
        rows = "".join([self._format(vid) for vid in ids]) % tuple(values)
        self.fh.write(f'    <timestep time="{time:.2f}">\n{rows}    </timestep>\n')
        self.rows += len(ids)

    def close(self) -> None:
        self.fh.write("</fcd-export>\n")
        self.fh.close()
