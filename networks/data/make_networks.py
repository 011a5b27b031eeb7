"""Regenerate the bundled networks with SUMO's own netgenerate and netconvert.

    python networks/data/make_networks.py

Each network is small (a few hundred kB) and made by the commands printed here:
``grid`` (a 4x4 grid, two lanes, 10 m junction radius, traffic lights), ``grid_priority``
and ``grid_rbl`` (the same grid without lights: priority roads, or right-before-left),
``spider``
(six arms, three rings, traffic lights) and ``curvy`` (a random network with no angle
under 70 degrees between roads, whose edges are re-drawn as arcs and rebuilt with
netconvert at a 10 m junction radius, so it has curved roads a car can drive).

``town`` (a 12x12 grid of 4 km three-lane avenues with traffic lights: 6,274 km of lane,
room for 100,000 cars) is the fleet benchmark's network, kept gzipped (0.2 MB; 2.3 MB as
XML).
"""

from __future__ import annotations

import math
import random
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

HERE = Path(__file__).resolve().parent


def tool(name: str) -> str:
    import sumo

    return str(Path(sumo.SUMO_HOME) / "bin" / name)


def run(args: list[str]) -> None:
    print("$", " ".join(Path(a).name if i == 0 else a for i, a in enumerate(args)), file=sys.stderr)
    subprocess.run(args, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


#: The 4x4 test grid: 120 m blocks, two lanes each way, 10 m junction radii.
GRID = ["--grid", "--grid.number=4", "--grid.length=120", "--default.lanenumber=2",
        "--default.junctions.radius=10", "--seed=1"]  # fmt: skip


def grid() -> None:
    """``grid``: the test grid with traffic lights."""
    run([tool("netgenerate"), *GRID, "--tls.guess=true", "-o", str(HERE / "grid.net.xml")])


def unsignalled_grids() -> None:
    """``grid_priority`` and ``grid_rbl``: the ``grid`` without traffic lights, its junctions
    priority roads (the through roads of the middle rows and columns have right of way) or
    right-before-left (every arm yields to the one on its right)."""
    for name, kind in (("grid_priority", "priority"), ("grid_rbl", "right_before_left")):
        run(
            [
                tool("netgenerate"),
                *GRID,
                f"--default-junction-type={kind}",
                "-o",
                str(HERE / f"{name}.net.xml"),
            ]
        )


def town(out: Path = HERE / "town.net.xml.gz") -> Path:
    """The fleet benchmark's network (SUMO reads and writes ``.gz`` as it is)."""
    if not out.exists():
        run(
            [
                tool("netgenerate"),
                "--grid",
                "--grid.number=12",
                "--grid.length=4000",
                "--default.lanenumber=3",
                "--default.junctions.radius=10",
                "--tls.guess=true",
                "--seed=1",
                "-o",
                str(out),
            ]
        )
    return out


def spider() -> None:
    run(
        [
            tool("netgenerate"),
            "--spider",
            "--spider.arm-number=6",
            "--spider.circle-number=3",
            "--spider.space-radius=80",
            "--spider.omit-center=true",
            "--default.lanenumber=1",
            "--tls.guess=true",
            "--seed=1",
            "-o",
            str(HERE / "spider.net.xml"),
        ]
    )


def curvy() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        base = Path(tmp) / "rand.net.xml"
        run(
            [
                tool("netgenerate"),
                "--rand",
                "--rand.iterations=60",
                "--rand.bidi-probability=1",
                "--rand.min-distance=80",
                "--rand.min-angle=70",
                "--default.lanenumber=1",
                "--seed=7",
                "-o",
                str(base),
            ]
        )
        run([tool("netconvert"), "-s", str(base), "--plain-output-prefix", str(Path(tmp) / "plain")])
        nodes = {
            n.get("id"): (float(n.get("x")), float(n.get("y")))
            for n in ET.parse(Path(tmp) / "plain.nod.xml").getroot().iter("node")
        }
        tree = ET.parse(Path(tmp) / "plain.edg.xml")
        rng = random.Random(7)
        bulge = {}
        for edge in tree.getroot().iter("edge"):
            a, b = edge.get("from"), edge.get("to")
            key = tuple(sorted((a, b)))
            if key not in bulge:
                bulge[key] = rng.choice([-1, 1]) * rng.uniform(0.08, 0.2)  # sagitta / length
            sign = bulge[key] if (a, b) == key else -bulge[key]
            (x0, y0), (x1, y1) = nodes[a], nodes[b]
            edge.set("shape", " ".join(f"{x:.2f},{y:.2f}" for x, y in _arc(x0, y0, x1, y1, sign)))
        tree.write(Path(tmp) / "plain.edg.xml")
        run(
            [
                tool("netconvert"),
                "-n",
                str(Path(tmp) / "plain.nod.xml"),
                "-e",
                str(Path(tmp) / "plain.edg.xml"),
                "--default.junctions.radius=10",
                "--tls.guess=true",
                "-o",
                str(HERE / "curvy.net.xml"),
            ]
        )


def _arc(x0, y0, x1, y1, sagitta_ratio, points=12):
    """Points on a circular arc from (x0, y0) to (x1, y1) bulging left by ``sagitta_ratio`` of the chord."""
    dx, dy = x1 - x0, y1 - y0
    chord = math.hypot(dx, dy)
    h = sagitta_ratio * chord
    radius = (chord**2 / 4 + h**2) / (2 * abs(h))
    nx, ny = -dy / chord, dx / chord
    mx, my = (x0 + x1) / 2, (y0 + y1) / 2
    side = math.copysign(1.0, h)
    cx, cy = mx - side * nx * (radius - abs(h)), my - side * ny * (radius - abs(h))
    a0, a1 = math.atan2(y0 - cy, x0 - cx), math.atan2(y1 - cy, x1 - cx)
    sweep = (a1 - a0 + math.pi) % (2 * math.pi) - math.pi
    return [
        (cx + radius * math.cos(a0 + sweep * k / points), cy + radius * math.sin(a0 + sweep * k / points))
        for k in range(points + 1)
    ]


if __name__ == "__main__":
    for make in (grid, unsignalled_grids, spider, curvy):
        make()
    (HERE / "town.net.xml.gz").unlink(missing_ok=True)
    town()
    sys.exit(0)
