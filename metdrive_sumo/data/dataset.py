"""Recorded episodes (a folder of MCAP files) -> a torch Dataset of training samples.

Reading MCAP per sample would be slow, so a cache is built once per folder, in ``DIR/cache/``,
and rebuilt whenever the set of ``*.mcap`` files, their sizes or modification times change. Each
episode is decoded once, into ``DIR/cache.parts/<file stem>/`` (the files below for its frames
alone), in parallel; a rebuild decodes only new or changed episodes and puts the parts end to end:

================================ ==================================================================
manifest.json                    format, content hash, frames, policy rate, rig, shapes, and per
                                 episode: file, bytes, mtime_ns, sha256, first frame, frames, result
states.npy                       (N, 11) float64 EgoRecord rows of every frame, episode after episode;
                                 target points and commands re-derived from the episode's route rebuilt
                                 from its net and edges (Episode.with_targets_of), so recordings made
                                 under older target rules train on today's, as the closed loop hands out
perturbed.npy                    (N,) bool: the control executed on that frame was perturbed
episodes.npy                     (E + 1,) int64 first frame of each episode, then N
camera.bin, camera_index.npy     the recorded JPEG bytes back to back, (N + 1,) int64 byte offsets
bev.bin, bev_index.npy           zstd-compressed (C, H, W) uint8 BEV counts, (N + 1,) offsets
occupancy.npy                    (N, H / 4, W / 4) uint8 ground-truth actor occupancy (Episode.occupancy)
light_hazard.npy                 (N,) bool: a light the ego must stop for ahead (features.light_hazards)
light_green.npy                  (N,) bool: a green light's stop line just ahead (features.light_greens_near)
================================ ==================================================================

Every array is memory-mapped, so opening is instant and random access costs one JPEG decode
and one small zstd decompression per sample. The content hash is the SHA-256 of the sorted
``name sha256`` lines of the episode files: the same files give the same hash wherever they lie.

A sample at frame t of an episode is kept when its label window (t, t + K * stride] lies inside
the episode and no control executed in [t, t + K * stride) was perturbed: the recovery after a
perturbation burst is learned, the burst itself never shows up in a label. A path label (``path``,
with ``num_path_points``) is NaN, unknown, where the episode ends before it or a control executed
while the ego drove it was perturbed.
"""

from __future__ import annotations

import functools
import hashlib
import json
import multiprocessing
import shutil
import tempfile
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import sumolib
import torch
import zstandard

from metdrive_sumo.control.pid import ControllerConfig
from metdrive_sumo.data.episode import EpisodeInfo, decode_jpeg_rgb, read_episode
from metdrive_sumo.data.features import (COLUMNS, HISTORY_CONTROLS, camera_input, controller_controls,
                                         future_path, future_waypoints, history_features, light_greens_near, light_hazards,
                                         path_end_row, smooth_controls, target_point_ego, track_arc_m)
from metdrive_sumo.errors import UserError
from metdrive_sumo.hashing import file_sha256
from metdrive_sumo.training.recipe import TrainRecipe
from metdrive_sumo.types import Route
from metdrive_sumo.world.route import RouteError, route_through, with_target_rule
from metdrive_sumo.world.sumo import read_net
from metdrive_sumo.world.towns import NetError, resolve_net

CACHE_FORMAT = 5  # 4: target points re-derived from the rebuilt route; 5: light_green.npy
CACHE_DIR = "cache"
PARTS_DIR = "cache.parts"  # one decoded episode per subfolder, kept across rebuilds of the cache


class DatasetError(UserError):
    """A folder that cannot serve as a dataset."""


def episode_files(folder: str | Path) -> list[Path]:
    folder = Path(folder)
    if not folder.is_dir():
        raise DatasetError(f"dataset folder not found: {folder}")
    files = sorted(folder.glob("*.mcap"))
    if not files:
        raise DatasetError(f"no .mcap episodes in {folder}")
    return files


def content_hash(names_and_digests: list[tuple[str, str]]) -> str:
    """SHA-256 over the sorted 'name sha256' lines of a set of files."""
    lines = "".join(f"{name} {digest}\n" for name, digest in sorted(names_and_digests))
    return hashlib.sha256(lines.encode()).hexdigest()


def _stat(path: Path) -> dict[str, int]:
    stat = path.stat()
    return {"bytes": stat.st_size, "mtime_ns": stat.st_mtime_ns}


def _read_if_made_alike(path: Path, target_rule: str) -> dict[str, Any] | None:
    """The JSON at ``path`` (a manifest or a part's part.json) if it is of this cache format and rule."""
    try:
        made = json.loads(path.read_text())
    except (OSError, ValueError):
        return None
    return made if (made.get("format"), made.get("target_rule")) == (CACHE_FORMAT, target_rule) else None


def _cache_is_current(cache: Path, files: list[Path], target_rule: str) -> bool:
    manifest = _read_if_made_alike(cache / "manifest.json", target_rule)
    recorded = [(e["file"], e["bytes"], e["mtime_ns"]) for e in manifest["episodes"]] if manifest else None
    return recorded == [(f.name, *_stat(f).values()) for f in files]


def build_cache(folder: str | Path, force: bool = False, workers: int = 2,
                target_rule: str = TrainRecipe.target_rule) -> dict[str, Any]:
    """Build (or reuse) the folder's cache and return its manifest; targets by ``target_rule``
    (world.route.with_target_rule; a cache of the other rule is rebuilt).

    Each episode is first decoded into a part of its own (``DIR/cache.parts/<file stem>/``, ``workers``
    processes at a time) that is kept while its file is unchanged, so a folder that gains episodes (a
    DAgger round) decodes only the new ones; the cache is the parts put end to end."""
    folder = Path(folder)
    files = episode_files(folder)
    cache = folder / CACHE_DIR
    if not force and _cache_is_current(cache, files, target_rule):
        return json.loads((cache / "manifest.json").read_text())
    parts = folder / PARTS_DIR
    parts.mkdir(exist_ok=True)
    for gone in {part.name for part in parts.iterdir()} - {path.stem for path in files}:
        shutil.rmtree(parts / gone, ignore_errors=True)  # an episode no longer in the folder, or a crashed build's
    stale = [path for path in files if force or not _part_is_current(parts / path.stem, path, target_rule)]
    if min(workers, len(stale)) <= 1:  # no process to start for a single episode
        for path in stale:
            _write_part(path, parts, target_rule)
    else:
        with ProcessPoolExecutor(max_workers=min(workers, len(stale)),
                                 mp_context=multiprocessing.get_context("spawn")) as pool:
            list(pool.map(_write_part, stale, [parts] * len(stale), [target_rule] * len(stale)))
    staging = Path(tempfile.mkdtemp(dir=folder, prefix=".cache-"))
    staging.chmod(0o755)
    try:
        manifest = _join_parts(staging, [parts / path.stem for path in files])
        shutil.rmtree(cache, ignore_errors=True)
        staging.rename(cache)
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    return manifest


def rebuilt_route(info: EpisodeInfo) -> Route:
    """The route an episode drove, rebuilt from its net and edges by today's rules (world.route)."""
    try:
        return route_through(_net(info.net), info.route_edges)
    except (NetError, RouteError) as error:
        raise DatasetError(f"cannot rebuild the route of a {info.town} episode: {error}") from error


@functools.lru_cache(maxsize=16)
def _net(spec: str) -> sumolib.net.Net:
    return read_net(resolve_net(spec))


def _part_is_current(part: Path, path: Path, target_rule: str) -> bool:
    info = _read_if_made_alike(part / "part.json", target_rule)
    return info is not None and (info["episode"]["bytes"], info["episode"]["mtime_ns"]) == tuple(_stat(path).values())


def _write_part(path: Path, parts: Path, target_rule: str) -> None:
    """Decode one episode into ``parts/<stem>/``: the cache's files for its frames alone."""
    compressor = zstandard.ZstdCompressor(level=3)
    stat = _stat(path)  # before reading: a file replaced meanwhile makes the part stale, not wrong
    episode = read_episode(path)
    episode = episode.with_targets_of(with_target_rule(rebuilt_route(episode.info), target_rule))
    rig = episode.rig
    staging = Path(tempfile.mkdtemp(dir=parts, prefix=f".{path.stem}-"))
    try:
        camera_offsets, bev_offsets, occupancy = [0], [0], []
        with (staging / "camera.bin").open("wb") as camera_out, (staging / "bev.bin").open("wb") as bev_out:
            for i, jpeg in enumerate(episode.camera_jpeg):
                camera_out.write(jpeg)
                camera_offsets.append(camera_offsets[-1] + len(jpeg))
                counts = np.rint(episode.bev(i) * rig.bev.max_count).astype(np.uint8)
                packed = compressor.compress(counts.tobytes())
                bev_out.write(packed)
                bev_offsets.append(bev_offsets[-1] + len(packed))
                occupancy.append(episode.occupancy(i))
        np.save(staging / "states.npy", episode.states)
        np.save(staging / "perturbed.npy", episode.perturbed)
        np.save(staging / "occupancy.npy", np.stack(occupancy))
        np.save(staging / "light_hazard.npy",
                light_hazards(episode.states, episode.light_states, episode.light_distances_m))
        np.save(staging / "light_green.npy", light_greens_near(episode.light_states, episode.light_distances_m))
        np.save(staging / "camera_index.npy", np.array(camera_offsets, dtype=np.int64))
        np.save(staging / "bev_index.npy", np.array(bev_offsets, dtype=np.int64))
        info = {"format": CACHE_FORMAT, "target_rule": target_rule, "policy_hz": episode.info.policy_hz,
                "image_shape_hwc": list(decode_jpeg_rgb(episode.camera_jpeg[0]).shape),
                "rig": {"camera": asdict(rig.camera), "lidar": asdict(rig.lidar), "bev": asdict(rig.bev)},
                "bev_shape_chw": list(rig.bev.shape), "bev_max_count": rig.bev.max_count,
                "episode": {"file": path.name, **stat, "sha256": file_sha256(path), "frames": len(episode),
                            "town": episode.info.town, "seed": episode.info.seed, "route_id": episode.info.route_id,
                            "status": episode.result.get("status", ""),
                            "perturbed_frames": int(episode.perturbed.sum())}}
        (staging / "part.json").write_text(json.dumps(info, indent=1))
        shutil.rmtree(parts / path.stem, ignore_errors=True)
        staging.rename(parts / path.stem)
    finally:
        shutil.rmtree(staging, ignore_errors=True)


def _join_parts(staging: Path, parts: list[Path]) -> dict[str, Any]:
    """Put the episodes' parts end to end as the folder's cache in ``staging``; return its manifest."""
    infos = [json.loads((part / "part.json").read_text()) for part in parts]
    first = infos[0]
    for info in infos:
        if (info["rig"], info["policy_hz"]) != (first["rig"], first["policy_hz"]):
            raise DatasetError(f"{info['episode']['file']}: recorded with another sensor rig or policy rate "
                               f"than {first['episode']['file']}")
    starts = np.cumsum([0] + [info["episode"]["frames"] for info in infos])
    for name in ("camera", "bev"):
        offsets = [np.zeros(1, np.int64)]
        with (staging / f"{name}.bin").open("wb") as out:
            for part in parts:
                with (part / f"{name}.bin").open("rb") as source:
                    shutil.copyfileobj(source, out, length=1 << 24)
                offsets.append(np.load(part / f"{name}_index.npy")[1:] + offsets[-1][-1])
        np.save(staging / f"{name}_index.npy", np.concatenate(offsets))
    for name in ("states", "perturbed", "occupancy", "light_hazard", "light_green"):
        np.save(staging / f"{name}.npy", np.concatenate([np.load(part / f"{name}.npy") for part in parts]))
    np.save(staging / "episodes.npy", starts.astype(np.int64))
    episodes = [{**info["episode"], "first_frame": int(start)} for info, start in zip(infos, starts)]
    manifest = {
        "format": CACHE_FORMAT, "target_rule": first["target_rule"],
        "content_hash": content_hash([(e["file"], e["sha256"]) for e in episodes]),
        "frames": int(starts[-1]), "policy_hz": first["policy_hz"], "image_shape_hwc": first["image_shape_hwc"],
        "bev_shape_chw": first["bev_shape_chw"], "bev_max_count": first["bev_max_count"], "rig": first["rig"],
        "episodes": episodes,
    }
    (staging / "manifest.json").write_text(json.dumps(manifest, indent=1))
    return manifest


class EpisodeDataset(torch.utils.data.Dataset):
    """Training samples from a folder of recorded episodes (see the module docstring for the cache).

    A sample is a dict of float32 tensors: ``image`` (3, H, W) in [0, 1], ``bev`` (C, H, W),
    ``history`` (history_len, 5) from features.history_features, ``target_point`` (2,) and
    ``waypoints`` (num_waypoints, 2) in the ego frame (x forward, y left, metres), ``speed_mps`` () and
    ``occupancy`` (1, H / 4, W / 4) in {0, 1}, the other actors on the BEV's extent,
    ``light_hazard`` () in {0, 1}, a light to stop for ahead, ``light_green`` () in {0, 1}, a green light's
    stop line just ahead, and ``path`` (num_path_points, 2), points
    ``path_spacing_m`` apart along the ego's future track (features.future_path; NaN where unknown).
    ``control_smoothing_rows`` > 1 averages the history's controls (features.smooth_controls).
    ``history_controls``: "recorded" keeps the controls the recording applied; "controller" replaces them
    by TransFuser's controller following the recorded path (features.controller_controls), which is
    what a learned agent's history holds in the closed loop, with the controller's ``steer_gain``
    (control.pid.ControllerConfig), steering along the path when the model has a path head.
    ``target_rule`` places the target points (world.route.with_target_rule). ``keep_perturbed`` keeps the
    samples whose label window holds perturbed controls too (for labels of the frame itself, the light's).

    Attributes: ``manifest`` (the cache's manifest.json), ``content_hash``, ``frames`` ((S,) global
    frame of each sample), ``starts`` ((E + 1,) first frame of each episode, then N), ``states``
    ((N, 11), controls relabelled and smoothed if asked), ``history_stride`` and ``waypoint_stride`` (frames),
    ``arc_m`` ((N,) distance driven since the episode's first frame) and ``path_known`` ((N,) bool: the
    frame's path label is known).
    """

    def __init__(self, folder: str | Path, *, history_len: int = 8, history_dt_s: float = TrainRecipe.history_dt_s,
                 num_waypoints: int = 4, waypoint_dt_s: float = 0.5,
                 control_smoothing_rows: int = TrainRecipe.control_smoothing_rows,
                 history_controls: str = TrainRecipe.history_controls, target_rule: str = TrainRecipe.target_rule,
                 steer_gain: float = TrainRecipe.steer_gain, num_path_points: int = 0,
                 path_spacing_m: float = 1.0, keep_perturbed: bool = False) -> None:
        self.folder = Path(folder)
        self.manifest = build_cache(self.folder, target_rule=target_rule)
        self.cache = self.folder / CACHE_DIR
        rate = self.manifest["policy_hz"]
        self.history_len = history_len
        self.history_stride = _rows(history_dt_s, rate, "history_dt_s")
        self.num_waypoints = num_waypoints
        self.waypoint_stride = _rows(waypoint_dt_s, rate, "waypoint_dt_s")
        self.num_path_points, self.path_spacing_m = num_path_points, path_spacing_m
        self.starts = np.load(self.cache / "episodes.npy")
        if history_controls not in HISTORY_CONTROLS:
            raise DatasetError(f"history_controls must be one of {', '.join(HISTORY_CONTROLS)}, got {history_controls!r}")
        states = np.load(self.cache / "states.npy")
        episodes = [states[a:b] for a, b in zip(self.starts[:-1], self.starts[1:])]
        if history_controls == "controller":
            controller = ControllerConfig(step_dt_s=1.0 / rate, waypoint_dt_s=waypoint_dt_s, steer_gain=steer_gain)
            episodes = [controller_controls(rows, num_waypoints, controller, num_path_points, path_spacing_m)
                        for rows in episodes]
        self.states = np.concatenate([smooth_controls(rows, control_smoothing_rows) for rows in episodes])
        perturbed = np.load(self.cache / "perturbed.npy")
        self.frames = self._sample_frames(np.zeros_like(perturbed) if keep_perturbed else perturbed)
        self.arc_m = np.concatenate([track_arc_m(rows) for rows in episodes])  # per episode, from its first row
        self.path_known = self._path_known(perturbed)
        self._files: dict[str, np.ndarray] | None = None  # memory maps, opened per process on first use

    @property
    def content_hash(self) -> str:
        return self.manifest["content_hash"]

    def _sample_frames(self, perturbed: np.ndarray) -> np.ndarray:
        """Global frame indices whose label window lies inside their episode and is free of perturbation."""
        horizon = self.num_waypoints * self.waypoint_stride
        perturbed_before = np.concatenate([[0], np.cumsum(perturbed)])  # perturbed frames in [0, i)
        keep = []
        for start, end in zip(self.starts[:-1].tolist(), self.starts[1:].tolist()):
            frames = np.arange(start, max(start, end - horizon))
            keep.append(frames[perturbed_before[frames + horizon] == perturbed_before[frames]])
        return np.concatenate(keep) if keep else np.zeros(0, np.int64)

    def _path_known(self, perturbed: np.ndarray) -> np.ndarray:
        """(N,) bool: the frame's path label lies inside its episode and was driven without perturbation."""
        known = np.zeros(len(self.states), bool)
        if not self.num_path_points:
            return known
        perturbed_before = np.concatenate([[0], np.cumsum(perturbed)])
        for start, end in zip(self.starts[:-1].tolist(), self.starts[1:].tolist()):
            rows = np.arange(end - start)
            last = path_end_row(self.arc_m[start:end], rows, self.num_path_points, self.path_spacing_m)
            known[start:end] = (last < end - start) & (perturbed_before[start + last] == perturbed_before[start + rows])
        return known

    def __len__(self) -> int:
        return len(self.frames)

    def __getstate__(self) -> dict[str, Any]:  # DataLoader workers reopen the memory maps themselves
        return {**self.__dict__, "_files": None}

    def _open(self) -> dict[str, Any]:
        if self._files is None:
            self._files = {
                "camera": np.memmap(self.cache / "camera.bin", np.uint8, mode="r"),
                "camera_index": np.load(self.cache / "camera_index.npy"),
                "bev": np.memmap(self.cache / "bev.bin", np.uint8, mode="r"),
                "bev_index": np.load(self.cache / "bev_index.npy"),
                "unzstd": zstandard.ZstdDecompressor(),
                "occupancy": np.load(self.cache / "occupancy.npy", mmap_mode="r"),
                "light_hazard": np.load(self.cache / "light_hazard.npy"),
                "light_green": np.load(self.cache / "light_green.npy"),
            }
        return self._files

    def __getitem__(self, index: int) -> dict[str, torch.Tensor]:
        frame = int(self.frames[index])
        files = self._open()
        episode = int(np.searchsorted(self.starts, frame, side="right")) - 1
        states = self.states[self.starts[episode]:self.starts[episode + 1]]
        row = frame - int(self.starts[episode])
        a, b = files["camera_index"][frame:frame + 2]
        image = camera_input(cv2.imdecode(files["camera"][a:b], cv2.IMREAD_COLOR))
        a, b = files["bev_index"][frame:frame + 2]
        counts = np.frombuffer(files["unzstd"].decompress(files["bev"][a:b]), np.uint8)
        bev = counts.reshape(self.manifest["bev_shape_chw"]).astype(np.float32)
        bev *= 1.0 / self.manifest["bev_max_count"]
        return {
            "image": torch.from_numpy(image),
            "bev": torch.from_numpy(bev),
            "history": torch.from_numpy(history_features(states, row, self.history_len, self.history_stride)),
            "target_point": torch.from_numpy(target_point_ego(states, row)),
            "waypoints": torch.from_numpy(future_waypoints(states, row, self.num_waypoints, self.waypoint_stride)),
            "speed_mps": torch.tensor(states[row, COLUMNS["speed_mps"]], dtype=torch.float32),
            "occupancy": torch.from_numpy(files["occupancy"][frame][None].astype(np.float32)),
            "light_hazard": torch.tensor(float(files["light_hazard"][frame])),
            "light_green": torch.tensor(float(files["light_green"][frame])),
            "path": torch.from_numpy(self._path_label(states, frame, row)),
        }

    def _path_label(self, states: np.ndarray, frame: int, row: int) -> np.ndarray:
        """(num_path_points, 2) float32 path label of a frame, NaN when it is unknown."""
        if not self.path_known[frame]:
            return np.full((self.num_path_points, 2), np.nan, np.float32)
        episode_arc_m = self.arc_m[frame - row:frame - row + len(states)]
        return future_path(states, row, self.num_path_points, self.path_spacing_m, episode_arc_m)


def _rows(dt_s: float, policy_hz: float, name: str) -> int:
    rows = dt_s * policy_hz
    if rows < 1 or abs(rows - round(rows)) > 1e-6:
        raise DatasetError(f"{name} = {dt_s} s is not a whole number of frames at {policy_hz} Hz")
    return round(rows)
