"""Each run in a process of its own, watched: a crash, even a native one inside SUMO, or a
hang, fails that run alone, and the sweep goes on.

libsumo holds one simulation per process, and SUMO can die of a signal (SUMO 1.28
segfaults on some sequences of TraCI calls), taking its process with it. So every run
is a child process, forked from the sweep, so that it starts in milliseconds with the
project imported and the routes the sweep fitted already in memory. The child reports as it goes into
memory it shares with the sweep (:class:`SharedJournal`): SUMO's time, the window, the
vehicles on the road, the step and the last SUMO calls made. When the child dies of a
signal, hangs past the watchdog or raises, the sweep still has all of that for the run's
``.error.json``. The child's rows come back through a pipe; the sweep writes the files.
"""

from __future__ import annotations

import faulthandler
import multiprocessing as mp
import os
import signal
import tempfile
import time
import traceback
from dataclasses import dataclass, field
from multiprocessing.connection import wait
from pathlib import Path

from experiments.interrupts import Interrupts
from fleet.traffic.sumo import Journal

#: Kill a run whose journal has not moved for this long [s] (fitting, or SUMO's steps).
WATCHDOG_S = 900.0
#: Bytes of the last SUMO calls kept in shared memory.
CALLS_BYTES = 4096


class SharedJournal(Journal):
    """A :class:`Journal` mirrored into shared memory, where it outlives its process."""

    def __init__(self, numbers, calls):
        super().__init__()
        self.numbers, self.shared_calls = numbers, calls

    def phase(self, name: str) -> None:
        super().phase(name)
        self._write_calls()
        self.numbers[4] = time.time()

    def window(self, begin: float, end: float) -> None:
        super().window(begin, end)
        self.numbers[1], self.numbers[2] = begin, end
        self.numbers[4] = time.time()

    def step(self, sumo_time: float, vehicles: int) -> None:
        super().step(sumo_time, vehicles)
        n = self.numbers
        n[0], n[3], n[5], n[4] = sumo_time, vehicles, self.steps, time.time()

    def call(self, text: str) -> None:
        super().call(text)
        self._write_calls()

    def _write_calls(self) -> None:
        blob = "\n".join([self.current_phase, *self.calls]).encode()[-(CALLS_BYTES - 1) :]
        self.shared_calls.value = blob


def read_journal(numbers, calls) -> dict:
    """What a child's shared journal holds, as plain values."""
    lines = calls.value.decode(errors="replace").split("\n")
    return {
        "phase": lines[0] if lines else "",
        "sumo_time_s": numbers[0] if numbers[5] > 0 else None,
        "window_s": [numbers[1], numbers[2]],
        "vehicles_on_road": int(numbers[3]),
        "step": int(numbers[5]),
        "last_sumo_calls": [line for line in lines[1:] if line],
        "updated": numbers[4],
    }


def _child(spec, point: dict, conn, numbers, calls, fault) -> None:
    """A run in its own process: its rows, or its failure, through ``conn``. ``fault`` is
    a file the sweep opened for it (so that it outlives the sweep's scratch folder)."""
    from experiments.runner import failure_reason, run_id, run_point

    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the sweep handles interrupts
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    faulthandler.enable(file=fault)  # a native crash's Python stack, for the error record
    journal = SharedJournal(numbers, calls)
    try:
        outcome = run_point(spec, point, journal)
    except Exception as exc:  # the run's failure is its result; the sweep records it
        outcome = (run_id(point, spec.identity), (failure_reason(exc), traceback.format_exc()))
    conn.send(outcome)
    conn.close()


@dataclass
class Job:
    """One run's child process and what the sweep watches of it."""

    rid: str
    point: dict
    process: object
    conn: object
    numbers: object
    calls: object
    fault_file: Path
    started: float = field(default_factory=time.time)

    def journal(self) -> dict:
        return read_journal(self.numbers, self.calls)

    def outcome(self, watchdog_s: float):
        """``None`` while the run goes on; else its rows, or ``(reason, details)``."""
        if self.conn.poll():
            try:
                result = self.conn.recv()
            except EOFError:
                result = None
            if result is not None:
                self.process.join(timeout=30)
                return result[1]
        if not self.process.is_alive():
            self.process.join()
            return self._died(self.process.exitcode)
        quiet = time.time() - max(self.journal()["updated"], self.started)
        if quiet > watchdog_s:
            self.kill()
            return self._failure(f"hung: no progress for {quiet:.0f} s (watchdog {watchdog_s:g} s); killed")
        return None

    def _died(self, code):
        if code is not None and code < 0:
            name = signal.Signals(-code).name
            return self._failure(f"killed by {name} (signal {-code}), a native crash or a kill", name)
        return self._failure(f"its process exited with status {code} before reporting")

    def _failure(self, reason: str, signal_name: str | None = None):
        record = {"journal": self.journal(), "signal": signal_name}
        try:
            record["native_stack"] = self.fault_file.read_text()[:6000]  # the innermost frames first
        except OSError:
            record["native_stack"] = ""
        return reason, record

    def kill(self) -> None:
        if self.process.is_alive():
            self.process.kill()
            self.process.join(timeout=10)


class Isolated:
    """Runs points, each in a child process, at most ``workers`` at once."""

    def __init__(self, spec, workers: int, watchdog_s: float = WATCHDOG_S):
        self.spec, self.workers, self.watchdog_s = spec, workers, watchdog_s
        self.context = mp.get_context("fork")
        self.scratch = Path(tempfile.mkdtemp(prefix="pathfleet-runs-"))

    def start(self, rid: str, point: dict) -> Job:
        ctx = self.context
        receive, send = ctx.Pipe(duplex=False)
        numbers, calls = ctx.RawArray("d", 6), ctx.RawArray("c", CALLS_BYTES)
        fault_file = self.scratch / f"{rid}.fault.txt"
        with open(fault_file, "w") as fault:  # the child inherits it open
            args = (self.spec, point, send, numbers, calls, fault)
            process = ctx.Process(target=_child, args=args, daemon=True)
            process.start()
        send.close()  # the child holds the sending end: its death ends the pipe
        return Job(rid, point, process, receive, numbers, calls, fault_file)

    def run(self, todo, run_id, settle, interrupts=None, started=None, show=None) -> None:
        """Run ``todo`` (points); ``settle(rid, outcome, point)`` as each ends,
        ``started(job)`` as each starts, ``show(jobs)`` about once a second. A signal
        caught by ``interrupts`` (:class:`experiments.interrupts.Interrupts`) is held back
        throughout, forks and finalizers included, and raised once the loop has stopped."""
        interrupts = interrupts or Interrupts()
        pending, running = list(todo), {}
        try:
            with interrupts.held_back():
                while (pending or running) and not interrupts.caught:
                    while pending and len(running) < self.workers:
                        point = pending.pop(0)
                        job = self.start(run_id(point), point)
                        running[job.rid] = job
                        if started is not None:
                            started(job)
                    wait(
                        [j.conn for j in running.values()] + [j.process.sentinel for j in running.values()],
                        1.0,
                    )
                    for rid, job in list(running.items()):
                        outcome = job.outcome(self.watchdog_s)
                        if outcome is not None:
                            del running[rid]
                            settle(rid, outcome, job.point)
                    if show is not None:
                        show(list(running.values()))
        finally:
            for job in running.values():
                job.kill()  # interrupted: running points are lost, completed ones are saved
            for file in self.scratch.glob("*"):
                file.unlink(missing_ok=True)
            os.rmdir(self.scratch)


__all__ = ["Isolated", "Job", "SharedJournal", "WATCHDOG_S", "read_journal"]
