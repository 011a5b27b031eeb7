"""Per-agent random streams, batched and reproducible.

Every draw is a pure function of ``(seed, agent, step, channel)``: a counter-based
generator (SplitMix64 finalizer over a packed counter). So each agent has its own
stream, derived from one experiment seed; an agent draws the same numbers alone or
in a fleet of 100,000, whatever its index there; and no Python loop over agents or
per-agent generator objects are needed.
"""

from __future__ import annotations

import numpy as np

_GOLDEN = np.uint64(0x9E3779B97F4A7C15)
_M1 = np.uint64(0xBF58476D1CE4E5B9)
_M2 = np.uint64(0x94D049BB133111EB)
_AGENT = np.uint64(0xD6E8FEB86659FD93)
_STEP = np.uint64(0xA0761D6478BD642F)
_CHANNEL = np.uint64(0xE7037ED1A0B428DB)
_TO_UNIT = 1.0 / 2.0**53


def _mix(z):
    """The SplitMix64 finalizer: a bijection of uint64 with full avalanche."""
    z = (z ^ (z >> np.uint64(30))) * _M1
    z = (z ^ (z >> np.uint64(27))) * _M2
    return z ^ (z >> np.uint64(31))


def _bits(seed, agent, step, channel):
    with np.errstate(over="ignore"):
        key = _mix(np.uint64(seed) * _GOLDEN + np.uint64(1))
        z = key ^ (np.asarray(agent, dtype=np.uint64) * _AGENT)
        z = _mix(z ^ (np.uint64(step) * _STEP) ^ (np.uint64(channel) * _CHANNEL))
        return _mix(z + _GOLDEN)


def uniform(seed: int, agent, step: int, channel: int):
    """Uniform draws in (0, 1), one per entry of ``agent``."""
    return ((_bits(seed, agent, step, channel) >> np.uint64(11)).astype(np.float64) + 0.5) * _TO_UNIT


def normal(seed: int, agent, step: int, channel: int):
    """Standard normal draws (Box-Muller on two uniform channels)."""
    u1 = uniform(seed, agent, step, 2 * channel)
    u2 = uniform(seed, agent, step, 2 * channel + 1)
    return np.sqrt(-2.0 * np.log(u1)) * np.cos(2.0 * np.pi * u2)
