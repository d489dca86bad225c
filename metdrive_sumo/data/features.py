"""Model inputs and labels from ego states: the one place both training and the closed loop build them.

Per policy step the loop (or a recording) yields an `EgoRecord`. From a sequence of them:
- the history features METDrive's temporal branch reads, oldest first, current last:
  [theta_rad (heading relative to the current heading), steer, throttle, dx, dy], where (dx, dy)
  is the unit vector to that step's target point in the *current* ego frame;
- the target point in the current ego frame (metres, x forward, y left);
- the future waypoints (labels): the ego's own future positions in the current ego frame;
- the camera image input, (3, H, W) float32 RGB in [0, 1], from the JPEG a recording stores or, in the
  closed loop, from a fresh render put through the same JPEG encoding (:func:`render_camera_input`);
- the future path (labels of the path head): points a fixed distance apart along the ego's own future
  track, in the current ego frame. Unlike the waypoints they keep their spacing when the ego is slow,
  so steering from them does not weaken with speed (TransFuser++'s path checkpoints).
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from metdrive_sumo.control.pid import ControllerConfig, ControllerState, waypoints_to_control
from metdrive_sumo.types import GREEN_LETTERS, RED_LETTERS, YELLOW_LETTERS, Route
from metdrive_sumo.world.route import POINT_SPACING_M

HISTORY_FEATURES = ("theta_rad", "steer", "throttle", "dx", "dy")  # the temporal branch's input channels
HISTORY_CONTROLS = ("controller", "recorded")  # where training takes the history's controls from

__all__ = ["HISTORY_CONTROLS", "HISTORY_FEATURES", "EgoRecord", "ego_records_to_array", "history_features",
           "encode_camera_jpeg", "camera_input", "render_camera_input",
           "target_point_ego", "future_waypoints", "track_arc_m", "future_path", "path_end_row",
           "next_target", "to_ego_frame", "smooth_controls",
           "controller_controls"]


@dataclass(frozen=True)
class EgoRecord:
    """The ego at one policy step: pose, applied inputs and the route target it was heading for."""

    time_s: float
    x_m: float
    y_m: float
    heading_rad: float
    speed_mps: float
    steer: float
    throttle: float
    brake: float
    target_x_m: float
    target_y_m: float
    command: int


def ego_records_to_array(records: list[EgoRecord]) -> np.ndarray:
    """(N, 11) float64 in EgoRecord field order: the compact form recordings and datasets keep."""
    return np.array([[r.time_s, r.x_m, r.y_m, r.heading_rad, r.speed_mps, r.steer, r.throttle, r.brake,
                      r.target_x_m, r.target_y_m, r.command] for r in records], dtype=np.float64)


COLUMNS = {name: i for i, name in enumerate(EgoRecord.__dataclass_fields__)}


def encode_camera_jpeg(rgb: np.ndarray, quality: int) -> np.ndarray:
    """The JPEG bytes (uint8 array) of an (H, W, 3) uint8 RGB render, encoded as recordings store it (4:2:0)."""
    _, jpeg = cv2.imencode(".jpg", cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR), [  # a contiguous copy encodes faster
        cv2.IMWRITE_JPEG_QUALITY, quality, cv2.IMWRITE_JPEG_SAMPLING_FACTOR, cv2.IMWRITE_JPEG_SAMPLING_FACTOR_420])
    return jpeg


def camera_input(bgr: np.ndarray) -> np.ndarray:
    """The network's (3, H, W) float32 RGB image input in [0, 1] from a decoded (H, W, 3) uint8 BGR image."""
    image = np.stack(cv2.split(bgr)[::-1]).astype(np.float32)  # the fastest way measured
    image *= 1.0 / 255.0
    return image


def render_camera_input(rgb: np.ndarray, jpeg_quality: int) -> np.ndarray:
    """The image input of a fresh (H, W, 3) uint8 RGB render, through JPEG at ``jpeg_quality`` as every
    recorded training image went (0: the raw render)."""
    if not jpeg_quality:
        return camera_input(cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    return camera_input(cv2.imdecode(encode_camera_jpeg(rgb, jpeg_quality), cv2.IMREAD_COLOR))


def to_ego_frame(points_xy_m: np.ndarray, x_m: float, y_m: float, heading_rad: float) -> np.ndarray:
    """World points (..., 2) into the frame of a pose (x forward, y left)."""
    c, s = np.cos(heading_rad), np.sin(heading_rad)
    d = np.asarray(points_xy_m, dtype=np.float64) - (x_m, y_m)
    return np.stack([d[..., 0] * c + d[..., 1] * s, -d[..., 0] * s + d[..., 1] * c], axis=-1)


def history_features(states: np.ndarray, current: int, length: int, stride: int) -> np.ndarray:
    """(length, 5) float32 features of rows current - (length-1)*stride ... current of an (N, 11) state array.

    Steps before the first row repeat the first row (an episode's start looks like standing still).
    """
    rows = np.clip(current - stride * np.arange(length - 1, -1, -1), 0, None)
    now = states[current]
    heading_now = now[COLUMNS["heading_rad"]]
    theta = np.angle(np.exp(1j * (states[rows, COLUMNS["heading_rad"]] - heading_now)))
    target = to_ego_frame(states[rows][:, [COLUMNS["target_x_m"], COLUMNS["target_y_m"]]],
                          now[COLUMNS["x_m"]], now[COLUMNS["y_m"]], heading_now)
    ego_xy = to_ego_frame(states[rows][:, [COLUMNS["x_m"], COLUMNS["y_m"]]],
                          now[COLUMNS["x_m"]], now[COLUMNS["y_m"]], heading_now)
    vector = target - ego_xy
    vector /= np.maximum(np.linalg.norm(vector, axis=1, keepdims=True), 1e-6)
    return np.column_stack([theta, states[rows, COLUMNS["steer"]], states[rows, COLUMNS["throttle"]],
                            vector]).astype(np.float32)


def smooth_controls(states: np.ndarray, window: int) -> np.ndarray:
    """A copy of an (N, 11) state array whose steer, throttle and brake are trailing means over `window` rows.

    Causal (row i averages rows i-window+1 ... i, fewer at the start), so the closed loop can apply it to
    its own history exactly as training did; the paper averaged its noisy expert controls likewise.
    """
    if window < 1:
        raise ValueError(f"control smoothing window must be >= 1 row, got {window}")
    smoothed = np.array(states, dtype=np.float64)
    columns = [COLUMNS["steer"], COLUMNS["throttle"], COLUMNS["brake"]]
    sums = np.cumsum(np.vstack([np.zeros((1, 3)), smoothed[:, columns]]), axis=0)
    rows = np.arange(len(smoothed))
    first = np.maximum(rows - window + 1, 0)
    smoothed[:, columns] = (sums[rows + 1] - sums[first]) / (rows + 1 - first)[:, None]
    return smoothed


def controller_controls(states: np.ndarray, num_waypoints: int, config: ControllerConfig,
                        num_path_points: int = 0, path_spacing_m: float = 1.0) -> np.ndarray:
    """A copy of one episode's (N, 11) states (rows ``config.step_dt_s`` apart) whose steer, throttle and
    brake are what TransFuser's controller applies when it follows the episode's own future waypoints
    (``num_waypoints``, ``config.waypoint_dt_s`` apart) and, with ``num_path_points``, steers along its
    own future path (``path_spacing_m`` apart), as a model with a path head drives.

    The closed loop's history holds the controller's outputs, not the expert's (pure pursuit and
    smooth pedals; the controller's throttle is nearly 0 or 0.75), so training reads the same kind.
    Row r gets the control chosen at row r - 1, as a snapshot carries the inputs applied before it;
    rows without a full label window, and row 0, keep the recorded ones.
    """
    relabelled = np.array(states, dtype=np.float64)
    waypoint_stride = round(config.waypoint_dt_s / config.step_dt_s)
    state = ControllerState(config)
    columns = [COLUMNS["steer"], COLUMNS["throttle"], COLUMNS["brake"]]
    arc_m = track_arc_m(states)
    for row in range(len(states) - 1):
        waypoints = future_waypoints(states, row, num_waypoints, waypoint_stride)
        path = future_path(states, row, num_path_points, path_spacing_m, arc_m) if num_path_points else None
        if waypoints is None or (num_path_points and path is None):
            break
        control = waypoints_to_control(waypoints, float(states[row, COLUMNS["speed_mps"]]), state, path_ego=path).control
        relabelled[row + 1, columns] = control.steer, control.throttle, control.brake
    return relabelled


def target_point_ego(states: np.ndarray, current: int) -> np.ndarray:
    """(2,) float32 target point of row `current` in its own ego frame."""
    now = states[current]
    point = (now[COLUMNS["target_x_m"]], now[COLUMNS["target_y_m"]])
    return to_ego_frame(np.array(point), now[COLUMNS["x_m"]], now[COLUMNS["y_m"]],
                        now[COLUMNS["heading_rad"]]).astype(np.float32)


def future_waypoints(states: np.ndarray, current: int, count: int, stride: int) -> np.ndarray | None:
    """(count, 2) float32 ego positions stride, 2*stride, ... rows ahead, in the current ego frame;
    None when the episode ends before the last one."""
    rows = current + stride * np.arange(1, count + 1)
    if rows[-1] >= len(states):
        return None
    now = states[current]
    return to_ego_frame(states[rows][:, [COLUMNS["x_m"], COLUMNS["y_m"]]], now[COLUMNS["x_m"]], now[COLUMNS["y_m"]],
                        now[COLUMNS["heading_rad"]]).astype(np.float32)


def track_arc_m(states: np.ndarray) -> np.ndarray:
    """(N,) distance the ego has driven at each row of an (N, 11) state array, from the first row."""
    steps_m = np.linalg.norm(np.diff(states[:, [COLUMNS["x_m"], COLUMNS["y_m"]]], axis=0), axis=1)
    return np.concatenate([[0.0], np.cumsum(steps_m)])


def future_path(states: np.ndarray, current: int, count: int, spacing_m: float,
                arc_m: np.ndarray | None = None) -> np.ndarray | None:
    """(count, 2) float32 points ``spacing_m``, 2 * ``spacing_m``, ... further along the ego's own track than
    row ``current`` (linear between rows), in the current ego frame; None when the episode ends first.
    ``arc_m`` is :func:`track_arc_m` of ``states`` (computed when not given)."""
    arc_m = track_arc_m(states) if arc_m is None else arc_m
    wanted_m = arc_m[current] + spacing_m * np.arange(1, count + 1)
    if count == 0 or wanted_m[-1] > arc_m[-1]:
        return None
    ahead = slice(current, path_end_row(arc_m, current, count, spacing_m) + 1)
    track = states[ahead][:, [COLUMNS["x_m"], COLUMNS["y_m"]]]
    points = np.column_stack([np.interp(wanted_m, arc_m[ahead], track[:, 0]),
                              np.interp(wanted_m, arc_m[ahead], track[:, 1])])
    now = states[current]
    return to_ego_frame(points, now[COLUMNS["x_m"]], now[COLUMNS["y_m"]], now[COLUMNS["heading_rad"]]).astype(np.float32)


def path_end_row(arc_m: np.ndarray, current: int | np.ndarray, count: int, spacing_m: float) -> int | np.ndarray:
    """The last row :func:`future_path` reads for row ``current`` (or each of an array of rows); the
    number of rows when the episode ends first."""
    return np.searchsorted(arc_m, arc_m[current] + count * spacing_m)


def next_target(route: Route, route_index: int) -> tuple[np.ndarray, int]:
    """The route's next sparse target point ahead of a dense route index (world xy) and its command,
    as the leaderboard hands them to an agent: the first target at least ``route.target_handover_m``
    ahead along the route, else the goal."""
    ahead = np.flatnonzero(route.target_point_index >= route_index + route.target_handover_m / POINT_SPACING_M)
    k = int(ahead[0]) if len(ahead) else len(route.target_xy_m) - 1
    return route.target_xy_m[k], int(route.target_commands[k])


LIGHT_HAZARD_RANGE_M = 20.0  # a red light's stop line closer than this along the route is a hazard
LIGHT_HAZARD_YELLOW_DECEL_MPS2 = 3.5  # a yellow is one only if stopping needs no harder braking (the expert's
# yellow_max_decel_mps2; the expert decides once per light, on its stop margin, so near the limit they differ)


def light_hazards(states: np.ndarray, light_states: tuple[str, ...], light_distances_m: np.ndarray) -> np.ndarray:
    """(N,) bool label of the auxiliary light head: the governing light is red, or yellow and stoppable
    at ``LIGHT_HAZARD_YELLOW_DECEL_MPS2``, and its stop line lies 0 to ``LIGHT_HAZARD_RANGE_M`` ahead."""
    letter, distance_m, near = _governing_lights(light_states, light_distances_m)
    red = np.isin(letter, list(RED_LETTERS))
    speed_mps = states[:, COLUMNS["speed_mps"]]
    stoppable = speed_mps**2 / (2 * np.maximum(distance_m, 0.1)) <= LIGHT_HAZARD_YELLOW_DECEL_MPS2
    yellow = np.isin(letter, list(YELLOW_LETTERS)) & stoppable
    return (red | yellow) & near


def light_greens_near(light_states: tuple[str, ...], light_distances_m: np.ndarray) -> np.ndarray:
    """(N,) bool: the governing light is green and its stop line lies 0 to ``LIGHT_HAZARD_RANGE_M`` ahead
    (the frames where the light head must say "go" although a light is close)."""
    letter, _, near = _governing_lights(light_states, light_distances_m)
    return np.isin(letter, list(GREEN_LETTERS)) & near


def _governing_lights(light_states: tuple[str, ...],
                      light_distances_m: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per frame the governing light's letter, its stop line's distance (-1 where none) and whether that
    line lies 0 to ``LIGHT_HAZARD_RANGE_M`` ahead."""
    distance_m = np.nan_to_num(np.asarray(light_distances_m, dtype=np.float64), nan=-1.0)
    letter = np.array([s[:1] for s in light_states])
    return letter, distance_m, (distance_m >= 0.0) & (distance_m <= LIGHT_HAZARD_RANGE_M)
