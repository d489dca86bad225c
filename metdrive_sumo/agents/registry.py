"""Agents by name, so a job names its driver as plain data."""

from __future__ import annotations

from metdrive_sumo.agents.base import Agent

AGENTS = ("expert",)


def make_agent(name: str) -> Agent:
    """A fresh agent for one episode."""
    if name == "expert":
        from metdrive_sumo.agents.expert import ExpertAgent

        return ExpertAgent()
    raise ValueError(f"unknown agent {name!r} (known: {', '.join(AGENTS)})")
