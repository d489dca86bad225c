"""Agents by name, so a job names its driver as plain data."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from metdrive_sumo.agents.base import Agent
from metdrive_sumo.agents.safety import SafetyConfig
from metdrive_sumo.control.pid import ControllerConfig
from metdrive_sumo.errors import UserError

CHECKPOINT_DIR = Path(__file__).resolve().parents[2] / "checkpoints"
DEFAULT_CHECKPOINTS = {"metdrive": "metdrive-lite.pt", "transfuser": "transfuser-lite.pt"}  # learned agents
AGENTS = ("expert", *DEFAULT_CHECKPOINTS)
DEFAULT_AGENT = "metdrive"  # with its shipped checkpoint
BACKENDS = ("torch", "onnxruntime")  # a learned agent's forward (model.inference); torch is the reference


def default_checkpoint(name: str) -> Path:
    """The shipped checkpoint of a learned agent."""
    if name not in DEFAULT_CHECKPOINTS:
        raise UserError(f"agent {name!r} has no checkpoint (learned agents: {', '.join(DEFAULT_CHECKPOINTS)})")
    return CHECKPOINT_DIR / DEFAULT_CHECKPOINTS[name]


@dataclass(frozen=True)
class AgentSpec:
    """Who drives, as plain picklable data: any worker process builds the agent from it."""

    name: str = DEFAULT_AGENT
    checkpoint: Path | None = None  # a learned agent's weights (None: the shipped ones)
    safety: bool = True  # a learned agent brakes for what its auxiliary heads predict (agents.safety)
    aim_index: float = ControllerConfig.aim_index  # where a learned agent's steering aims (control.pid)
    lidar_brake: bool = True  # a learned agent brakes for LiDAR returns along its waypoints (agents.safety)
    ensemble: tuple[Path, ...] = ()  # more checkpoints whose outputs a learned agent averages with its own
    backend: str = "torch"  # what runs a learned agent's network: one of BACKENDS (outputs within 1e-5 of torch's)
    start_speed_mps: float = ControllerConfig.start_speed_mps  # a learned agent, once stopped, starts at (control.pid)
    light_threshold: float = SafetyConfig.light_threshold  # a light head's probability that stops it (agents.safety)
    clear_light_threshold: float = SafetyConfig.clear_light_threshold  # ... below which it may start off


def make_agent(spec: AgentSpec) -> Agent:
    """A fresh agent for one episode.

    A missing or corrupt checkpoint raises CheckpointError with one clear line.
    """
    if spec.name == "expert":
        if (spec.checkpoint is not None or spec.ensemble or spec.backend != "torch"
                or spec.start_speed_mps != AgentSpec.start_speed_mps
                or spec.light_threshold != AgentSpec.light_threshold
                or spec.clear_light_threshold != AgentSpec.clear_light_threshold):
            raise UserError("the expert agent takes no checkpoint, backend, start speed or light thresholds")
        from metdrive_sumo.agents.expert import ExpertAgent

        return ExpertAgent()
    if spec.name in DEFAULT_CHECKPOINTS:
        from metdrive_sumo.agents.metdrive import MetDriveAgent

        checkpoint = spec.checkpoint if spec.checkpoint is not None else default_checkpoint(spec.name)
        return MetDriveAgent(checkpoint, name=spec.name, safety=spec.safety, aim_index=spec.aim_index,
                             lidar_brake=spec.lidar_brake, ensemble=spec.ensemble, backend=spec.backend,
                             start_speed_mps=spec.start_speed_mps,
                             safety_config=SafetyConfig(light_threshold=spec.light_threshold,
                                                        clear_light_threshold=spec.clear_light_threshold))
    raise UserError(f"unknown agent {spec.name!r} (known: {', '.join(AGENTS)})")
