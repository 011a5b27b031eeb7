"""Fitted routes kept on disk across runs and processes: a rerun, every run of a sweep and
every probe of a tune read a route's fit instead of fitting it again.

The cache is ``fits.sqlite`` under :func:`experiments.baseline.cache_root` (default
``~/.cache/pathfleet``; delete the file to clear it). An entry is keyed by the network
file's SHA-256 and how it is read (vehicle class, turnarounds), the geometry, the
junction tolerance, the route's edges and start lane, the vehicle preset, and the fitter's own source
(:data:`FITTER_SOURCES`): an edited network, preset or fitter fits again. A route that
could not be fitted is kept with its reason, so it is not tried again either. Writing
drops the fits of any other version of the fitter, so the file does not grow with each
edit of the code.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import pickle
import sqlite3
from functools import lru_cache
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
#: The code a fit depends on: a change to any of these files refits every route.
FITTER_SOURCES = (
    "networks/fit.py",
    "networks/sumo.py",
    "networks/routes.py",
    "networks/best_lanes.py",
    "networks/drivable.py",
    "fleet/path.py",
    "fleet/fleet.py",
    "fleet/vehicle.py",
)
#: How long a writer waits for another process's write to end [s].
LOCK_TIMEOUT_S = 60.0
#: Keys per query (SQLite's default limit on a statement's parameters is 999).
QUERY_BATCH = 500


@lru_cache(maxsize=1)
def fitter_digest() -> str:
    digest = hashlib.sha256()
    for name in FITTER_SOURCES:
        digest.update((ROOT / name).read_bytes())
    return digest.hexdigest()


def cache_file() -> Path:
    from experiments.baseline import cache_root

    return cache_root() / "fits.sqlite"


class FitCache:
    """The cached fits of one network, read as ``net`` reads it, for one geometry and
    junction tolerance. Values are what :func:`experiments.point_fleet._fit` keeps per route:
    ``("fitted", RouteGeometry)`` or ``("failed", reason)``."""

    def __init__(self, net, geometry: str, junction_tol):
        from experiments.runner import file_digest

        scope = [
            file_digest(net.path),
            net.vclass,
            net.allow_turnarounds,
            geometry,
            junction_tol,
            fitter_digest(),
        ]
        self.scope = json.dumps(scope)
        self.file = cache_file()

    def key(self, route_key) -> str:
        edges, car, start_lane = route_key  # the preset, every number of it
        blob = json.dumps([self.scope, list(edges), dataclasses.astuple(car), start_lane])
        return hashlib.sha256(blob.encode()).hexdigest()

    def _connect(self):
        self.file.parent.mkdir(parents=True, exist_ok=True)
        db = sqlite3.connect(self.file, timeout=LOCK_TIMEOUT_S)
        db.execute("CREATE TABLE IF NOT EXISTS fits (key TEXT PRIMARY KEY, fitter TEXT, value BLOB)")
        return db

    def read(self, route_keys) -> dict:
        """The cached outcome of each of ``route_keys`` that has one."""
        wanted = {self.key(k): k for k in route_keys}
        keys, rows = list(wanted), []
        try:
            with self._connect() as db:
                for start in range(0, len(keys), QUERY_BATCH):
                    batch = keys[start : start + QUERY_BATCH]
                    marks = ",".join("?" * len(batch))
                    rows += db.execute(
                        f"SELECT key, value FROM fits WHERE key IN ({marks})", batch
                    ).fetchall()
        except sqlite3.DatabaseError:  # a damaged file: fit again, and start it anew
            self.file.unlink(missing_ok=True)
            return {}
        except OSError:  # no cache where there is no room for one (a read-only home): fit
            return {}
        found = {}
        for key, value in rows:
            try:
                found[wanted[key]] = pickle.loads(value)
            except (pickle.UnpicklingError, EOFError, AttributeError, ImportError):
                continue  # from another version of a class: fitted again
        return found

    def write(self, outcomes: dict) -> None:
        """Keep ``outcomes`` (route key -> outcome), in one transaction; the fits of any
        other version of the fitter go, so the file holds this code's fits only."""
        if not outcomes:
            return
        fitter = fitter_digest()
        rows = [
            (self.key(k), fitter, pickle.dumps(v, protocol=pickle.HIGHEST_PROTOCOL))
            for k, v in outcomes.items()
        ]
        try:
            with self._connect() as db:
                db.execute("DELETE FROM fits WHERE fitter != ?", (fitter,))
                db.executemany("INSERT OR REPLACE INTO fits VALUES (?, ?, ?)", rows)
        except sqlite3.DatabaseError:
            self.file.unlink(missing_ok=True)  # damaged: the next run starts it anew
        except OSError:
            pass  # nowhere to keep it: the next run fits again


__all__ = ["FITTER_SOURCES", "FitCache", "cache_file", "fitter_digest"]
