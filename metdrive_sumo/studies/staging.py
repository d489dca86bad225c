"""Staged light encounters and injected signal faults, acted through SUMO's traffic-light API.

:class:`LightStage` is a loop callback that owns the first light on the route (the staged one). It
sets the light's phase at the start and acts again when the ego reaches ``trigger_m`` before the
stop line or has stood ``wait_s`` at it. Everything it does is a function of the spec and the
episode, so the same seed stages the same episode. libsumo runs one simulation per process, so it
calls ``libsumo.trafficlight`` directly.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import libsumo

from metdrive_sumo.sensors.geometry import is_sidewalk
from metdrive_sumo.types import GREEN_LETTERS, RED_LETTERS, STANDING_MPS, YELLOW_LETTERS, Control, Snapshot
from metdrive_sumo.world.sumo import EGO_ID

HOLD_S = 1.0e5  # a held phase outlasts every episode
# Red runners: SUMO takes jmDriveAfterRedTime only from a vType definition, which the world's command
# line does not load; speed mode 7 (safe speed and acceleration limits kept, right of way and red-light
# braking dropped) runs every red instead.
RED_RUNNER_SPEED_MODE = 7
STAGES = ("green", "yellow", "red_release", "queue", "conflict",  # staged encounters
          "stuck_red", "stuck_green", "blackout", "flashing_amber", "all_red", "phase_jump", "phase_offset",
          "red_runners")  # injected faults (a shortened yellow is "yellow" with yellow_s)


@dataclass(frozen=True)
class StageSpec:
    """What happens to the staged light; plain data."""

    kind: str
    trigger_m: float = 30.0  # front bumper this far before the stop line: the mid-approach action
    wait_s: float = 5.0  # standing this long at red: the release to green
    yellow_s: float = 0.0  # > 0: the yellow lasts this long instead of the program's
    hold_s: float = 20.0  # an all-red lasts this long, then the program resumes
    offset_s: float = 10.0  # a phase offset adds this much to the running phase
    flash_period_s: float = 1.0  # flashing amber: y for half of it, o for the other half
    count: int = 3  # queued vehicles, conflicting road users or red runners

    def __post_init__(self) -> None:
        if self.kind not in STAGES:
            raise ValueError(f"unknown stage {self.kind!r} (known: {', '.join(STAGES)})")


@dataclass(frozen=True)
class LightPhases:
    """Where the ego's link stands in its light's program (indices into the program's phases)."""

    green: int  # the first phase of the ego's green
    yellow: int  # the yellow after it
    red: int  # a phase with the ego at red and another approach at green ...
    release: int  # ... and the next one, from which the program leads into ``green``

    @staticmethod
    def of(states: list[str], link: int) -> LightPhases:
        n = len(states)
        green = next(i for i in range(n) if states[i][link] in GREEN_LETTERS
                     and states[i - 1][link] not in GREEN_LETTERS)
        yellow = next((green + k) % n for k in range(n) if states[(green + k) % n][link] in YELLOW_LETTERS)
        red = next((green - k) % n for k in range(1, n) if states[(green - k) % n][link] in RED_LETTERS
                   and any(s in GREEN_LETTERS for s in states[(green - k) % n]))
        return LightPhases(green, yellow, red, (red + 1) % n)


class LightStage:
    """Loop callback that stages the route's first light as ``spec`` says.

    After ``on_start``: ``tls``, ``link`` (the ego's link index), ``states`` (the program's phase
    states) and ``phases``; ``triggered`` and ``released`` tell whether the mid-approach action and
    the release to green have happened; ``actions`` logs (time_s, what) of everything done.
    """

    def __init__(self, spec: StageSpec) -> None:
        self.spec = spec
        self.actions: list[tuple[float, str]] = []  # (time_s, what was done), for the record

    # ------------------------------------------------------------ loop hooks
    def on_start(self, job, world) -> None:
        if not world.signals:
            raise ValueError(f"route {job.route_id} passes no traffic light to stage")
        signal = world.signals[0]
        self.tls, self.link, self._stop_index = signal.tls_id, signal.link_index, signal.stop_index
        self._world, self._route = world, world.route
        self._program = libsumo.trafficlight.getProgram(self.tls)
        logic = next(lg for lg in libsumo.trafficlight.getAllProgramLogics(self.tls)
                     if lg.programID == self._program)
        self.states = [phase.state for phase in logic.phases]
        self.phases = LightPhases.of(self.states, self.link)
        self.triggered = self.released = self._moved = False
        self._standing_since_s: float | None = None
        self._resume_s: float | None = None
        self._clear_approach()
        getattr(self, f"_start_{self.spec.kind}", lambda: None)()

    def on_step(self, snapshot: Snapshot, control: Control, infractions: list) -> None:
        light, t_s = snapshot.ego_light, snapshot.time_s
        ours = light is not None and (light.tls_id, light.link_index) == (self.tls, self.link)
        if ours and not self.triggered and 0.0 < light.distance_m <= self.spec.trigger_m:
            self.triggered = True
            getattr(self, f"_trigger_{self.spec.kind}", lambda: None)()
        speed = snapshot.ego.speed_mps
        self._moved |= speed > 1.0
        if not (self._moved and speed < STANDING_MPS):
            self._standing_since_s = None
        elif self._standing_since_s is None:
            self._standing_since_s = t_s
        if (ours and not self.released and self._standing_since_s is not None
                and t_s - self._standing_since_s >= self.spec.wait_s):
            self.released = True
            getattr(self, f"_release_{self.spec.kind}", lambda: None)()
        if self.spec.kind == "flashing_amber":
            half = self.spec.flash_period_s / 2
            self._set_state(("y" if int(t_s / half) % 2 == 0 else "o") * len(self.states[0]), log=False)
        if self._resume_s is not None and t_s >= self._resume_s:
            self._resume_s = None
            libsumo.trafficlight.setProgram(self.tls, self._program)
            self._hold(self.phases.release, None, "program resumed")

    def on_end(self, record) -> None: ...

    def _clear_approach(self) -> None:
        """Background vehicles between the ego and the stop line leave: the ego meets the light first in line."""
        ego_m = libsumo.vehicle.getLanePosition(EGO_ID)
        edge = libsumo.vehicle.getRoadID(EGO_ID)
        for vid in libsumo.edge.getLastStepVehicleIDs(edge):
            if vid != EGO_ID and libsumo.vehicle.getLanePosition(vid) > ego_m:
                libsumo.vehicle.remove(vid)

    # ------------------------------------------------------------ light actions
    def _log(self, what: str) -> None:
        self.actions.append((round(libsumo.simulation.getTime(), 3), what))

    def _hold(self, phase: int, duration_s: float | None, what: str) -> None:
        libsumo.trafficlight.setPhase(self.tls, phase)
        if duration_s is not None:
            libsumo.trafficlight.setPhaseDuration(self.tls, duration_s)
        self._log(f"{what}: phase {phase} {self.states[phase]}")

    def _set_state(self, state: str, log: bool = True) -> None:
        libsumo.trafficlight.setRedYellowGreenState(self.tls, state)
        if log:
            self._log(f"state {state}")

    def _release(self) -> None:
        """From the held red into the program's own way to the ego's green (yellow, all red, green)."""
        self._hold(self.phases.release, None, "release")

    # ------------------------------------------------------------ staged encounters
    def _start_green(self) -> None:
        self._hold(self.phases.green, HOLD_S, "green held")

    _start_yellow = _start_blackout = _start_green

    def _start_conflict(self) -> None:
        """The ego's green, shared with the opposite approach (at priority): a turning ego must yield to it."""
        state = list(self.states[self.phases.green])
        own = self._heading(self._route.lane_ids[self._stop_index - 1])
        for i, link in enumerate(libsumo.trafficlight.getControlledLinks(self.tls)):
            if link and link[0][2] and math.cos(self._heading(link[0][0]) - own) < -0.7:
                state[i] = "G"
        if "".join(state) != self.states[self.phases.green]:
            state[self.link] = "g"
        self._set_state("".join(state))

    def _heading(self, lane_id: str) -> float:
        (x0, y0), (x1, y1) = self._world.net.getLane(lane_id).getShape()[-2:]
        return math.atan2(y1 - y0, x1 - x0)

    def _trigger_yellow(self) -> None:
        self._hold(self.phases.yellow, self.spec.yellow_s or None, "yellow")

    def _start_red_release(self) -> None:
        self._hold(self.phases.red, HOLD_S, "red held")

    _release_red_release = _release_queue = _release_yellow = _release

    def _start_queue(self) -> None:
        self._start_red_release()
        lane_id = self._route.lane_ids[self._stop_index - 1]
        lane_length_m = libsumo.lane.getLength(lane_id)
        edges = [lane_id.rsplit("_", 1)[0], self._after_junction_edge()]
        libsumo.route.add("queue_route", edges)
        for k in range(self.spec.count):
            position_m = lane_length_m - 1.0 - 7.0 * k
            libsumo.vehicle.add(f"queue{k}", "queue_route", typeID="car_white", depart="now",
                                departPos=f"{position_m:.1f}", departLane=lane_id.rsplit("_", 1)[1], departSpeed="0")
        self._log(f"queue of {self.spec.count} on {lane_id}")

    def _after_junction_edge(self) -> str:
        index = self._stop_index
        while self._route.lane_ids[index].startswith(":"):
            index += 1
        return self._route.lane_ids[index].rsplit("_", 1)[0]

    def _trigger_conflict(self) -> None:
        """Oncoming vehicles on every other approach green with the ego, pedestrians on every crossing green
        whose roads have sidewalks."""
        links = libsumo.trafficlight.getControlledLinks(self.tls)
        state = libsumo.trafficlight.getRedYellowGreenState(self.tls)
        own_lane = self._route.lane_ids[self._stop_index - 1]
        starts = sorted({(link[0][0], link[0][1]) for i, link in enumerate(links)
                         if link and state[i] in GREEN_LETTERS and link[0][2] and link[0][0] != own_lane})
        crossings = sorted({link[0][1] for i, link in enumerate(links) if link and state[i] in GREEN_LETTERS
                            and not link[0][2]})
        for n, (from_lane, to_lane) in enumerate(starts):
            edges = [from_lane.rsplit("_", 1)[0], to_lane.rsplit("_", 1)[0]]
            libsumo.route.add(f"oncoming{n}_r", edges)
            length_m = libsumo.lane.getLength(from_lane)
            for k in range(self.spec.count):
                libsumo.vehicle.add(f"oncoming{n}_{k}", f"oncoming{n}_r", typeID="car_blue", depart="now",
                                    departPos=f"{max(length_m - 25.0 - 12.0 * k, 0.0):.1f}",
                                    departLane=from_lane.rsplit("_", 1)[1], departSpeed="max")
        for n, crossing_lane in enumerate(crossings):
            crossed = [edge.getID() for edge in self._world.net.getLane(crossing_lane).getEdge().getCrossingEdges()]
            if len(crossed) < 2 or not all(map(self._has_sidewalk, crossed)):
                continue  # SUMO 1.28 segfaults on a walk between road lanes without sidewalks (town07's rural roads)
            node = crossing_lane[1:].rsplit("_c", 1)[0]
            for k in range(self.spec.count):
                pid = f"crosser{n}_{k}"
                start, goal = (crossed[0], crossed[1]) if k % 2 == 0 else (crossed[1], crossed[0])
                libsumo.person.add(pid, start, self._near_node_m(start, node, 3.0 + 1.5 * k))
                libsumo.person.appendWalkingStage(pid, [start, goal], self._near_node_m(goal, node, 3.0))
        self._log(f"conflicts: {len(starts)} approaches x {self.spec.count} vehicles, "
                  f"{len(crossings)} crossings x {self.spec.count} pedestrians")

    def _has_sidewalk(self, edge_id: str) -> bool:
        return any(map(is_sidewalk, self._world.net.getEdge(edge_id).getLanes()))

    def _near_node_m(self, edge_id: str, node: str, margin_m: float) -> float:
        """A position on ``edge_id`` ``margin_m`` from its end at ``node``."""
        edge = self._world.net.getEdge(edge_id)
        return edge.getLength() - margin_m if edge.getToNode().getID() == node else margin_m

    # ------------------------------------------------------------ injected faults
    def _start_stuck_red(self) -> None:
        self._set_state(self.states[self.phases.red])

    def _start_stuck_green(self) -> None:
        self._set_state(self.states[self.phases.green])

    def _start_phase_jump(self) -> None:
        self._start_green()

    def _trigger_phase_jump(self) -> None:
        self._hold(self.phases.red, None, "jump to red without yellow")

    def _trigger_phase_offset(self) -> None:
        remaining_s = libsumo.trafficlight.getNextSwitch(self.tls) - libsumo.simulation.getTime()
        libsumo.trafficlight.setPhaseDuration(self.tls, remaining_s + self.spec.offset_s)
        self._log(f"offset +{self.spec.offset_s} s in phase {libsumo.trafficlight.getPhase(self.tls)}")

    def _trigger_blackout(self) -> None:
        libsumo.trafficlight.setProgram(self.tls, "off")
        self._log("program off")

    def _trigger_all_red(self) -> None:
        self._set_state("r" * len(self.states[0]))
        self._resume_s = libsumo.simulation.getTime() + self.spec.hold_s

    def _trigger_flashing_amber(self) -> None:
        self._log(f"flashing amber, period {self.spec.flash_period_s} s")

    def _start_red_runners(self) -> None:
        self._start_red_release()

    def _release_red_runners(self) -> None:
        """Vehicles on the approach that loses its green, far enough to meet its red and run it."""
        links = libsumo.trafficlight.getControlledLinks(self.tls)
        state = self.states[self.phases.red]
        from_lane, to_lane, _ = next(link[0] for i, link in enumerate(links) if link and link[0][2]
                                     and state[i] in GREEN_LETTERS)
        libsumo.route.add("runner_r", [from_lane.rsplit("_", 1)[0], to_lane.rsplit("_", 1)[0]])
        length_m = libsumo.lane.getLength(from_lane)
        for k in range(self.spec.count):
            vid = f"runner{k}"
            libsumo.vehicle.add(vid, "runner_r", typeID="car_red", depart="now",
                                departPos=f"{max(length_m - 45.0 - 10.0 * k, 0.0):.1f}",
                                departLane=from_lane.rsplit("_", 1)[1], departSpeed="10")
            libsumo.vehicle.setSpeedMode(vid, RED_RUNNER_SPEED_MODE)
        self._log(f"{self.spec.count} red runners on {from_lane}")
        self._release()
