"""Agents by name, so a job names its driver as plain data."""

from __future__ import annotations

from pathlib import Path

from metdrive_sumo.agents.base import Agent

CHECKPOINT_DIR = Path(__file__).resolve().parents[2] / "checkpoints"
DEFAULT_CHECKPOINTS = {"metdrive": "metdrive-lite.pt", "transfuser": "transfuser-lite.pt"}  # learned agents
AGENTS = ("expert", *DEFAULT_CHECKPOINTS)
DEFAULT_AGENT = "metdrive"  # with its shipped checkpoint


def default_checkpoint(name: str) -> Path:
    """The shipped checkpoint of a learned agent."""
    if name not in DEFAULT_CHECKPOINTS:
        raise ValueError(f"agent {name!r} has no checkpoint (learned agents: {', '.join(DEFAULT_CHECKPOINTS)})")
    return CHECKPOINT_DIR / DEFAULT_CHECKPOINTS[name]


def make_agent(name: str, checkpoint: str | Path | None = None, safety: bool = True) -> Agent:
    """A fresh agent for one episode; learned agents load ``checkpoint`` (default: the shipped one)
    and, with ``safety``, brake for what their auxiliary heads predict (agents.safety).

    A missing or corrupt checkpoint raises CheckpointError with one clear line.
    """
    if name == "expert":
        if checkpoint is not None:
            raise ValueError("the expert agent takes no checkpoint")
        from metdrive_sumo.agents.expert import ExpertAgent

        return ExpertAgent()
    if name in DEFAULT_CHECKPOINTS:
        from metdrive_sumo.agents.metdrive import MetDriveAgent

        return MetDriveAgent(checkpoint if checkpoint is not None else default_checkpoint(name), name=name,
                             safety=safety)
    raise ValueError(f"unknown agent {name!r} (known: {', '.join(AGENTS)})")
