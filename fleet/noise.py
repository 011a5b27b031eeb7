"""Per-agent random streams, batched and reproducible.

Every draw is a pure function of ``(seed, agent id, step, channel)``: each agent's
stream is SplitMix64 run from a key hashed from the seed and its id, indexed by a
counter made of the step and the channel. So each agent has its own stream derived
from one experiment seed; an agent draws the same numbers alone or in a fleet of
100,000, wherever it sits there; and no per-agent generator objects or Python loops
over agents are needed.
"""

from __future__ import annotations

import math

import numpy as np

from fleet.jit import inline

_GOLDEN = np.uint64(0x9E3779B97F4A7C15)
_M1 = np.uint64(0xBF58476D1CE4E5B9)
_M2 = np.uint64(0x94D049BB133111EB)
_AGENT = np.uint64(0xD6E8FEB86659FD93)
_TO_UNIT = 1.0 / 2.0**53
#: Channels per step; a stream's counter is ``step*CHANNELS + channel``.
CHANNELS = 64


@inline
def mix(z):
    """The SplitMix64 finalizer: a bijection of uint64 with full avalanche. Compiled: for a
    kernel's one value, and from Python for a whole array of them."""
    z = (z ^ (z >> np.uint64(30))) * _M1
    z = (z ^ (z >> np.uint64(27))) * _M2
    return z ^ (z >> np.uint64(31))


@inline
def uniform_one(base, step, channel):
    """:meth:`Streams.uniform` of one agent (its ``base``), for compiled callers."""
    bits = mix(base + np.uint64(step * CHANNELS + channel) * _GOLDEN)
    return (float(bits >> np.uint64(11)) + 0.5) * _TO_UNIT


@inline
def normal_pair_one(base, step, channel):
    """:meth:`Streams.normal_pair` of one agent, for compiled callers."""
    radius = math.sqrt(-2.0 * math.log(uniform_one(base, step, channel)))
    angle = 2.0 * math.pi * uniform_one(base, step, channel + 1)
    return radius * math.cos(angle), radius * math.sin(angle)


class Streams:
    """The random streams of agents ``ids`` under ``seed``."""

    def __init__(self, seed: int, ids):
        with np.errstate(over="ignore"):
            key = mix(np.uint64(seed % 2**64) * _GOLDEN + _GOLDEN)
            self.base = mix(key ^ (np.asarray(ids, dtype=np.uint64) * _AGENT))

    def _bits(self, step: int, channel: int, where=None):
        if not 0 <= channel < CHANNELS:
            raise ValueError(f"noise channel {channel} must lie in [0, {CHANNELS})")
        base = self.base if where is None else self.base[where]
        with np.errstate(over="ignore"):
            return mix(base + np.uint64(step * CHANNELS + channel) * _GOLDEN)

    def uniform(self, step: int, channel: int, where=None):
        """Uniform draws in (0, 1), one per agent (or per index in ``where``)."""
        bits = self._bits(step, channel, where)
        return ((bits >> np.uint64(11)).astype(np.float64) + 0.5) * _TO_UNIT

    def normal_pair(self, step: int, channel: int, where=None):
        """Two independent standard normals per agent (Box-Muller on channels ``channel``, ``channel+1``)."""
        radius = np.sqrt(-2.0 * np.log(self.uniform(step, channel, where)))
        angle = 2.0 * np.pi * self.uniform(step, channel + 1, where)
        return radius * np.cos(angle), radius * np.sin(angle)
