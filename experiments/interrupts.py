"""SIGINT and SIGTERM during a sweep, raised as :class:`Interrupted` only where the sweep
can stop cleanly.

A Python signal handler runs in the main thread at the next bytecode, wherever that is.
numpy's BLAS threads can take the signal for the process, so blocking it in the main
thread does not keep the handler out of ``os.fork``'s own at-fork hooks or a finalizer.
An exception raised there is printed as "Exception ignored" and lost. So the sweep holds
interrupts back around such work (:meth:`Interrupts.held_back`) and raises at its end.
"""

from __future__ import annotations

import signal
from contextlib import contextmanager

SIGNALS = (signal.SIGINT, signal.SIGTERM)


class Interrupted(BaseException):
    """SIGINT or SIGTERM during a sweep; ``code`` is the exit status (130 or 143). A
    BaseException, like KeyboardInterrupt, so that a run's failure guard lets it through."""

    def __init__(self, signum: int):
        super().__init__(signal.Signals(signum).name)
        self.code = 128 + signum


class Interrupts:
    """The signals caught so far, and whether raising them is held back."""

    def __init__(self):
        self.caught: list[int] = []
        self.holds = 0

    def handle(self, signum, _frame) -> None:
        self.caught.append(signum)
        if not self.holds:
            raise Interrupted(signum)

    def raise_if_caught(self) -> None:
        if self.caught and not self.holds:
            raise Interrupted(self.caught[0])

    @contextmanager
    def held_back(self):
        """Inside the block a signal is only recorded; it is raised as the block ends."""
        self.holds += 1
        try:
            yield
        finally:
            self.holds -= 1
        self.raise_if_caught()


@contextmanager
def interrupts_raise():
    """SIGINT and SIGTERM raise :class:`Interrupted` inside the block (main thread only;
    elsewhere the caller handles signals and nothing is installed)."""
    interrupts = Interrupts()
    previous = {}
    try:
        for sig in SIGNALS:
            previous[sig] = signal.signal(sig, interrupts.handle)
    except ValueError:  # not the main thread
        previous = {}
    try:
        yield interrupts
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)


__all__ = ["Interrupted", "Interrupts", "interrupts_raise"]
