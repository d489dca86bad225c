"""Verdicts on one light encounter: pure functions of its recorded timeline.

Kinds, most severe first (an encounter's ``kind`` is the first that applies; ``kinds`` lists all):

- ``ran_red``: the front bumper crosses the stop line while the light is red, the rule of
  :mod:`metdrive_sumo.evaluation.criteria` (consecutive samples at > 0 and <= 0 m, red at the second);
  yellow is never an infraction.
- ``stalled_at_green``: below ``STALL_SPEED_MPS`` for ``STALL_S`` or longer while the light is green
  and the way is clear (nothing on the path within ``CLEAR_GAP_M``, nobody in or about to enter the
  junction part of the path).
- ``late_start``: waiting when the light turns green, the ego departs ``LATE_START_S`` or more after
  the way is clear.
- ``late_on_amber``: the ego crosses on yellow although, at the yellow's onset, it could have stopped
  comfortably (ITE's stopping sight distance: ``AMBER_REACTION_S`` of reaction, then
  ``AMBER_DECEL_MPS2``).
- ``oscillating``: at least ``OSCILLATION_MIN_REVERSALS`` speed reversals of ``REVERSAL_MPS`` or more,
  at more than ``OSCILLATION_PER_MIN`` a minute. A clean stop and start has two reversals (the peak
  before braking and the trough at the line), a queue shuffle two more; ten a minute is one full
  speed cycle every 12 s, more than the longest wait of the staged families makes of those, while
  the paper's TransFuser++ (0 to 22 km/h and back at a Town02 light) cycles every few seconds.
- ``correct``: none of the above.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from metdrive_sumo.types import GREEN_LETTERS, RED_LETTERS, STANDING_MPS, YELLOW_LETTERS

STALL_SPEED_MPS = STANDING_MPS  # the leaderboard's blocked speed
STALL_S = 3.0
CLEAR_GAP_M = 10.0
LATE_START_S = 2.0
DEPART_SPEED_MPS = 0.1
AMBER_REACTION_S = 1.0
AMBER_DECEL_MPS2 = 3.0  # ITE's comfortable deceleration (10 ft/s^2)
REVERSAL_MPS = 1.0
OSCILLATION_MIN_REVERSALS = 4
OSCILLATION_PER_MIN = 10.0
KINDS = ("ran_red", "stalled_at_green", "late_start", "late_on_amber", "oscillating", "correct")


@dataclass(frozen=True)
class Timeline:
    """One encounter's samples, one per simulation step (parallel sequences)."""

    time_s: np.ndarray
    state: str  # the light's SUMO letter at each sample
    distance_m: np.ndarray  # front bumper to stop line along the route (> 0 before it)
    speed_mps: np.ndarray
    clear: np.ndarray  # bool: the way ahead is clear (see module docstring)

    @staticmethod
    def of(columns: dict) -> Timeline:
        gap = np.array([np.inf if g is None else g for g in columns["gap_ahead_m"]], float)
        return Timeline(np.asarray(columns["time_s"], float), columns["state"],
                        np.asarray(columns["distance_m"], float), np.asarray(columns["speed_mps"], float),
                        (gap > CLEAR_GAP_M) & ~np.asarray(columns["junction_busy"], bool))


@dataclass(frozen=True)
class Verdict:
    kind: str
    kinds: tuple[str, ...]
    departure_delay_s: float | None  # from green (and a clear way) to moving, when waiting at green onset
    longest_stall_s: float  # at green with a clear way
    reversals: int
    reversals_per_min: float
    rms_jerk_mps3: float

    def to_json(self) -> dict:
        return {key: getattr(self, key) if key != "kinds" else list(self.kinds) for key in self.__dataclass_fields__}


def crossing_index(t: Timeline) -> int | None:
    """The sample at which the front bumper passes the stop line, if it does."""
    crossed = np.flatnonzero((t.distance_m[:-1] > 0) & (t.distance_m[1:] <= 0))
    return int(crossed[0]) + 1 if len(crossed) else None


def ran_red(t: Timeline) -> bool:
    i = crossing_index(t)
    return i is not None and t.state[i] in RED_LETTERS


def late_on_amber(t: Timeline) -> bool:
    i = crossing_index(t)
    if i is None or t.state[i] not in YELLOW_LETTERS:
        return False
    onset = i
    while onset > 0 and t.state[onset - 1] in YELLOW_LETTERS:
        onset -= 1
    v, d = t.speed_mps[onset], t.distance_m[onset]
    return onset > 0 and v * AMBER_REACTION_S + v * v / (2 * AMBER_DECEL_MPS2) <= d


def _runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """[start, end) of each run of True."""
    edges = np.flatnonzero(np.diff(np.r_[0, mask.astype(np.int8), 0]))
    return list(zip(edges[::2].tolist(), edges[1::2].tolist()))


def longest_stall_s(t: Timeline) -> float:
    green = np.array([s in GREEN_LETTERS for s in t.state], bool)
    dt_s = float(np.median(np.diff(t.time_s))) if len(t.time_s) > 1 else 0.0
    runs = _runs(green & t.clear & (t.speed_mps < STALL_SPEED_MPS))
    return max((float(t.time_s[b - 1] - t.time_s[a]) + dt_s for a, b in runs), default=0.0)


def departure_delay_s(t: Timeline) -> float | None:
    """Longest delay from a green onset met standing (and the way clear) to moving off."""
    delays = []
    for i in range(1, len(t.state)):
        if t.state[i] in GREEN_LETTERS and t.state[i - 1] not in GREEN_LETTERS and t.speed_mps[i] < DEPART_SPEED_MPS:
            clear = np.flatnonzero(t.clear[i:])
            if len(clear) == 0:
                continue
            ready = i + int(clear[0])
            moving = np.flatnonzero(t.speed_mps[ready:] >= DEPART_SPEED_MPS)
            end = ready + int(moving[0]) if len(moving) else len(t.time_s) - 1
            delays.append(float(t.time_s[end] - t.time_s[ready]))
    return max(delays) if delays else None


def speed_reversals(speed_mps: np.ndarray, amplitude_mps: float = REVERSAL_MPS) -> int:
    """Turning points of the speed that it then leaves by ``amplitude_mps`` or more (a hysteresis count)."""
    if len(speed_mps) == 0:
        return 0
    low = high = float(speed_mps[0])
    direction, count = 0, 0  # +1 rising, -1 falling, 0 not yet known
    for v in map(float, speed_mps):
        low, high = min(low, v), max(high, v)
        if direction >= 0 and high - v >= amplitude_mps:
            count, direction, low = count + (direction > 0), -1, v
        elif direction <= 0 and v - low >= amplitude_mps:
            count, direction, high = count + (direction < 0), 1, v
    return count


def rms_jerk_mps3(time_s: np.ndarray, speed_mps: np.ndarray) -> float:
    if len(time_s) < 3:
        return 0.0
    jerk = np.gradient(np.gradient(speed_mps, time_s), time_s)
    return float(np.sqrt(np.mean(jerk**2)))


def classify(t: Timeline) -> Verdict:
    """The verdict on one encounter's timeline."""
    stall_s = longest_stall_s(t)
    delay_s = departure_delay_s(t)
    reversals = speed_reversals(t.speed_mps)
    minutes = float(t.time_s[-1] - t.time_s[0]) / 60.0 if len(t.time_s) > 1 else 0.0
    per_min = reversals / minutes if minutes > 0 else 0.0
    found = {
        "ran_red": ran_red(t),
        "stalled_at_green": stall_s >= STALL_S,
        "late_start": delay_s is not None and delay_s >= LATE_START_S,
        "late_on_amber": late_on_amber(t),
        "oscillating": reversals >= OSCILLATION_MIN_REVERSALS and per_min > OSCILLATION_PER_MIN,
    }
    kinds = tuple(kind for kind in KINDS if found.get(kind)) or ("correct",)
    return Verdict(kinds[0], kinds, None if delay_s is None else round(delay_s, 3), round(stall_s, 3), reversals, round(per_min, 2),
                   round(rms_jerk_mps3(t.time_s, t.speed_mps), 3))
