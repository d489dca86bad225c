"""Episode videos for people who would rather look than read: camera, BEV and a top-down map side by side.

A video is rendered from a recording (:func:`render`), so ``run --video`` records the episode
(to ``--record`` or to a temporary file) and renders it afterwards: one drawing path for both.
The top-down map is ego-centred and heading-up: roads and sidewalks, the route, actors, the ego.
A status bar shows time, speed, the governing light and the command.
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from metdrive_sumo.data.episode import Episode, decode_jpeg_rgb, read_episode
from metdrive_sumo.data.features import COLUMNS
from metdrive_sumo.errors import UserError
from metdrive_sumo.sensors import TownGeometry
from metdrive_sumo.types import Command
from metdrive_sumo.world.sumo import read_net
from metdrive_sumo.world.towns import resolve_net

PANEL_PX = 256  # height of every panel; the top-down map is square
STATUS_PX = 30
MAP_PX_PER_M = 3.0
MAP_EGO_ROW = 0.7  # the ego sits this far down the map panel, looking up
SHIFT_BITS = 3  # sub-pixel precision of the OpenCV drawing
BACKGROUND_BGR = (60, 80, 60)
SIDEWALK_BGR = (150, 150, 150)
ROAD_BGR = (85, 85, 85)
ROUTE_BGR = (255, 140, 30)
ACTOR_BGR = (200, 200, 230)
EGO_BGR = (40, 40, 230)
LIGHT_BGR = {"red": (40, 40, 230), "yellow": (30, 200, 240), "green": (70, 200, 70), "none": (120, 120, 120)}


def light_colour(state: str) -> str:
    """A SUMO signal letter as the colour a driver sees."""
    if not state:
        return "none"
    return "red" if state in "rRu" else "yellow" if state in "yY" else "green" if state in "gG" else "none"


class TopDownMap:
    """Ego-centred, heading-up raster of one town at MAP_PX_PER_M, drawn from a prebuilt road image."""

    def __init__(self, geometry: TownGeometry, margin_m: float = 60.0) -> None:
        layers = [(geometry.sidewalks, SIDEWALK_BGR), (geometry.lanes, ROAD_BGR), (geometry.junctions, ROAD_BGR)]
        vertices = np.concatenate([layer.vertices_xy_m for layer, _ in layers])
        self.origin_xy_m = vertices.min(axis=0) - margin_m  # world point of raster pixel (0, height)
        size_px = np.ceil((vertices.max(axis=0) + margin_m - self.origin_xy_m) * MAP_PX_PER_M).astype(int)
        self.height_px = int(size_px[1])
        self.image = np.full((self.height_px, int(size_px[0]), 3), BACKGROUND_BGR, np.uint8)
        for layer, colour in layers:
            polygons = [self._raster(layer.polygon(i)) for i in range(len(layer))]
            cv2.fillPoly(self.image, polygons, colour, lineType=cv2.LINE_AA)

    def _raster(self, xy_m: np.ndarray) -> np.ndarray:
        col = (xy_m[:, 0] - self.origin_xy_m[0]) * MAP_PX_PER_M
        row = self.height_px - (xy_m[:, 1] - self.origin_xy_m[1]) * MAP_PX_PER_M
        return np.round(np.column_stack([col, row])).astype(np.int32)

    @staticmethod
    def _world_to_panel(ego_xy_m: np.ndarray, heading_rad: float) -> np.ndarray:
        """(2, 3) affine world metres -> panel pixels: forward is up, left is left."""
        c, s, k = np.cos(heading_rad), np.sin(heading_rad), MAP_PX_PER_M
        rotation = np.array([[k * s, -k * c], [-k * c, -k * s]])  # rows: panel column, panel row
        centre = np.array([PANEL_PX / 2, PANEL_PX * MAP_EGO_ROW])
        return np.column_stack([rotation, centre - rotation @ ego_xy_m])

    def draw(self, ego_xy_m: np.ndarray, heading_rad: float, route_xy_m: np.ndarray, actor_boxes: np.ndarray,
             ego_size_m: tuple[float, float]) -> np.ndarray:
        """(PANEL_PX, PANEL_PX, 3) BGR map; actor_boxes (A, 5): x, y, heading, length, width."""
        to_panel = self._world_to_panel(np.asarray(ego_xy_m, dtype=np.float64), heading_rad)
        raster_to_world = np.array([[1 / MAP_PX_PER_M, 0.0, self.origin_xy_m[0]],
                                    [0.0, -1 / MAP_PX_PER_M, self.origin_xy_m[1] + self.height_px / MAP_PX_PER_M]])
        raster_to_panel = to_panel[:, :2] @ raster_to_world[:, :2]
        affine = np.column_stack([raster_to_panel, to_panel[:, :2] @ raster_to_world[:, 2] + to_panel[:, 2]])
        panel = cv2.warpAffine(self.image, affine, (PANEL_PX, PANEL_PX), flags=cv2.INTER_LINEAR,
                               borderValue=BACKGROUND_BGR)
        route = (route_xy_m @ to_panel[:, :2].T + to_panel[:, 2]) * 2 ** SHIFT_BITS
        cv2.polylines(panel, [np.round(route).astype(np.int32)], False, ROUTE_BGR, 2, cv2.LINE_AA, SHIFT_BITS)
        boxes = [(box, ACTOR_BGR) for box in actor_boxes]
        boxes.append((np.array([*ego_xy_m, heading_rad, *ego_size_m]), EGO_BGR))
        for (x, y, yaw, length, width), colour in boxes:
            f, l = np.array([np.cos(yaw), np.sin(yaw)]) * length / 2, np.array([-np.sin(yaw), np.cos(yaw)]) * width / 2
            corners = np.array([x, y]) + np.array([f + l, f - l, -f - l, -f + l])
            pixels = (corners @ to_panel[:, :2].T + to_panel[:, 2]) * 2 ** SHIFT_BITS
            cv2.fillPoly(panel, [np.round(pixels).astype(np.int32)], colour, cv2.LINE_AA, SHIFT_BITS)
        return panel


def bev_image(bev: np.ndarray) -> np.ndarray:
    """(C, H, W) BEV in [0, 1] -> (PANEL_PX, PANEL_PX, 3) BGR: ground grey, obstacles yellow, target red."""
    ground, obstacle = np.where(bev[0] > 0, 90 + 140 * bev[0], 0), bev[1]
    yellow = 140 + 115 * obstacle
    hit = obstacle > 0
    image = np.stack([np.where(hit, 40, ground), np.where(hit, yellow, ground), np.where(hit, yellow, ground)], -1)
    if len(bev) > 2:
        image[bev[2] > 0] = 0.4 * image[bev[2] > 0] + 0.6 * np.array([0, 0, 255])
    return cv2.resize(image.astype(np.uint8), (PANEL_PX, PANEL_PX), interpolation=cv2.INTER_NEAREST)


def compose(rgb: np.ndarray, bev: np.ndarray, top_down_bgr: np.ndarray, status: str, light: str) -> np.ndarray:
    """One video frame (BGR): camera | BEV | map, with a status bar below."""
    width = round(rgb.shape[1] * PANEL_PX / rgb.shape[0])
    camera = cv2.resize(np.ascontiguousarray(rgb[..., ::-1]), (width, PANEL_PX), interpolation=cv2.INTER_AREA)
    panels = np.hstack([camera, bev_image(bev), top_down_bgr])
    bar = np.full((STATUS_PX, panels.shape[1], 3), 25, np.uint8)
    cv2.circle(bar, (STATUS_PX // 2, STATUS_PX // 2), STATUS_PX // 2 - 5, LIGHT_BGR[light], -1, cv2.LINE_AA)
    cv2.putText(bar, status, (STATUS_PX + 4, STATUS_PX - 10), cv2.FONT_HERSHEY_SIMPLEX, 0.55, (235, 235, 235), 1,
                cv2.LINE_AA)
    return np.vstack([panels, bar])


def status_line(episode: Episode, frame: int) -> str:
    s = episode.states[frame]
    light = light_colour(episode.light_states[frame])
    return (f"{episode.info.town} route {episode.info.route_id}  t={s[COLUMNS['time_s']]:6.1f} s  "
            f"v={s[COLUMNS['speed_mps']] * 3.6:5.1f} km/h  light {light}  "
            f"{Command(int(s[COLUMNS['command']])).name.lower()}" + ("  PERTURBED" if episode.perturbed[frame] else ""))


def check_video_path(path: Path) -> None:
    """A video goes to a .mp4 file (not a directory); its folder is created."""
    if path.suffix != ".mp4" or path.is_dir():
        raise UserError(f"video path must be an .mp4 file, got {path}")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise UserError(f"cannot make the folder of video {path}: {error.strerror}") from error


def render(recording: str | Path, out: str | Path) -> int:
    """Render a recorded episode to an mp4 (mp4v) at the policy rate; returns the number of frames."""
    out = Path(out)
    check_video_path(out)
    episode = read_episode(recording)
    top_down = TopDownMap(TownGeometry.from_sumolib(read_net(resolve_net(episode.info.net))))
    part = out.with_name(f".{out.name}.part.mp4")  # OpenCV picks the container by the extension
    frames = (_frame(episode, top_down, i) for i in range(len(episode)))
    first = next(frames)
    writer = cv2.VideoWriter(str(part), cv2.VideoWriter_fourcc(*"mp4v"), episode.info.policy_hz,
                             (first.shape[1], first.shape[0]))
    try:
        if not writer.isOpened():
            raise UserError(f"cannot write video {out}")
        writer.write(first)
        for frame in frames:
            writer.write(frame)
        writer.release()
        part.replace(out)
    finally:
        writer.release()
        part.unlink(missing_ok=True)
    return len(episode)


def _frame(episode: Episode, top_down: TopDownMap, i: int) -> np.ndarray:
    s = episode.states[i]
    map_bgr = top_down.draw(s[[COLUMNS["x_m"], COLUMNS["y_m"]]], s[COLUMNS["heading_rad"]], episode.route_xy_m,
                            episode.actor_boxes[i], episode.ego_size_m)
    return compose(decode_jpeg_rgb(episode.camera_jpeg[i]), episode.bev(i), map_bgr, status_line(episode, i),
                   light_colour(episode.light_states[i]))
