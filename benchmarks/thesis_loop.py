"""A plain scalar port of the thesis's Appendix C simulation loop: the benchmarks' peer.

One vehicle, Python floats, the thesis's own algorithm: the path sampled every
``dels`` by forward Euler (steps 1-2), the closest point found by stepping forward
(step 4), the distance to the line through it and its better neighbour (step 5),
the two-case bang-bang planner (steps 6-10), the sign-and-magnitude steering terms
(steps 11-15) and the point-mass turn (step 16). The loop stops at the last point.
"""

from __future__ import annotations

import math


def sample_path(segments, dels=0.05):
    """Appendix C: points every ``dels`` with heading, curvature and segment index."""
    total = sum(length for length, _, _ in segments)
    xs, ys, hs, ks, idx = [0.0], [0.0], [segments[0][2]], [0.0], [0]
    s, i = 0.0, 0
    while s < total:
        s += dels
        h = hs[-1] + dels * segments[i][1]
        ks.append(segments[i][1])
        idx.append(i)
        xs.append(xs[-1] + dels * math.cos(h))
        ys.append(ys[-1] + dels * math.sin(h))
        hs.append(h)
        acc = 0.0
        for j, (length, _, _) in enumerate(segments):
            acc += length
            if s < acc:
                i = j
                break
    return xs, ys, ks, idx


def run(segments, dt=0.1, vmax=8.0, amaxlat=7.35, amaxlon=7.35, k_path=100.0, k_heading=10.0, mass=1.75):
    """Drive the sampled path; returns ``(steps, max_error)``."""
    dels = 0.05
    xs, ys, ks, seg_of = sample_path(segments, dels)
    n_pts = len(xs)
    x = y = x_last = y_last = heading = v = 0.0
    j, travelled, steps, max_error = 1, 0.0, 0, 0.0

    def top(i):
        k = segments[i][1]
        return math.sqrt(amaxlat / abs(k)) if abs(k) > amaxlat / (vmax * vmax) else vmax

    while j < n_pts - 2:
        err = math.hypot(xs[j] - x, ys[j] - y)
        err_next = math.hypot(xs[j + 1] - x, ys[j + 1] - y)
        while err > err_next and j < n_pts - 2:
            j += 1
            err, err_next = err_next, math.hypot(xs[j + 1] - x, ys[j + 1] - y)
            travelled += dels
            if seg_of[j - 1] != seg_of[j]:
                travelled = 0.0
        err_last = math.hypot(xs[j - 1] - x, ys[j - 1] - y)
        a, b = (err, err_next) if err_next < err_last else (err_last, err)
        d2 = (dels**4 + 2 * dels**2 * a**2 - 2 * dels**2 * b**2 + a**4 - 2 * a**2 * b**2 + b**4) / (
            4 * dels**2
        )
        err = math.sqrt(abs(a * a - d2))
        max_error = max(max_error, err)
        # steps 6-10: the bang-bang planner
        i = seg_of[j]
        v1 = top(i)
        v3 = top(i + 1) if i + 1 < len(segments) else 0.0
        d3 = segments[i][0] - travelled
        ddecel = 0.5 * (v1 * v1 - v3 * v3) / amaxlon
        daccel = 0.5 * (v1 * v1 - v * v) / amaxlon
        if daccel + ddecel >= d3:
            v_peak = math.sqrt(max(amaxlon * d3 + 0.5 * v * v + 0.5 * v3 * v3, 0.0))
            change = 1 if v_peak - v > 0 else -1
        else:
            t1 = (v1 - v) / amaxlon
            d1 = 0.5 * (v1 * v1 - v * v) / amaxlon
            d2 = d3 - 0.5 * (v1 * v1 - v3 * v3) / amaxlon
            t2 = (d2 - d1) / v1 + t1
            change = 1 if t1 > 0 else (0 if t2 > 0 else -1)
        v = max(v + amaxlon * change * dt, 0.0)
        ds = v * dt
        # steps 11-15: steering terms
        c = (xs[j] - x) * math.sin(heading) - math.cos(heading) * (ys[j] - y)
        f_path = -math.copysign(1.0, c) * k_path * err if c else 0.0
        path_heading = math.atan2(ys[j] - ys[j - 1], xs[j] - xs[j - 1]) % (2 * math.pi)
        cross = (x - x_last) * (ys[j] - ys[j - 1]) - (xs[j] - xs[j - 1]) * (y - y_last)
        h_err = abs(path_heading - heading % (2 * math.pi))
        if h_err > math.pi:
            h_err = 2 * math.pi - h_err
        f_head = math.copysign(1.0, cross) * k_heading * h_err if cross else 0.0
        force = f_path + f_head + mass * v * v * ks[j]
        # step 16: the point-mass turn
        if v > 0:
            heading += force * ds / (mass * v * v)
        x_last, y_last = x, y
        x += ds * math.cos(heading)
        y += ds * math.sin(heading)
        steps += 1
        if steps > 100_000:
            break
    return steps, max_error


APPENDIX_C = [(10.0, 0.0, 0.0), (2 * math.pi * 2 / 4, 0.5, 0.0), (10.0, 0.0, math.pi / 2)]

if __name__ == "__main__":
    print(run(APPENDIX_C))
