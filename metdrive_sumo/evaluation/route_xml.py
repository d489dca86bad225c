"""A leaderboard 1.0 route file (``<routes><route id town><waypoint .../>``) for an evaluation's jobs.

Tools written for the CARLA leaderboard read an evaluation folder together with such a file; for
example carla_garage's ``tools/result_parser.py`` matches each results record to the route whose
``id`` equals the digits of the record's ``route_id`` ("town02-3" -> "023"). The waypoints are the
route's sparse target points in SUMO's frame (x east, y north, m; yaw in degrees from east,
counter-clockwise), not CARLA coordinates.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from pathlib import Path

from metdrive_sumo.atomic import write_text_atomic
from metdrive_sumo.errors import UserError
from metdrive_sumo.evaluation.runner import RouteJob, prepare
from metdrive_sumo.evaluation.suite import net_label
from metdrive_sumo.types import Route


def leaderboard_route_id(route_id: str) -> str:
    """The id a leaderboard route file gives a record's route: the digits of its ``route_id``."""
    return "".join(c for c in route_id if c.isdigit())


def route_xml(jobs: Sequence[RouteJob], plans: Sequence[Route] | None = None) -> str:
    """The route file's text; the waypoints are those of each job's planned route (`plans`, in the jobs'
    order; default: planned here, as `eval` plans it)."""
    ids = [leaderboard_route_id(job.route_id) for job in jobs]
    for job, route_id in zip(jobs, ids):
        if not route_id:
            raise UserError(f"route id {job.route_id!r} has no digits: a leaderboard route file cannot name it")
        if ids.count(route_id) > 1:
            clash = [job.route_id for job, other in zip(jobs, ids) if other == route_id]
            raise UserError(f"route ids {clash} share the digits {route_id!r}: a leaderboard route file "
                             "cannot tell them apart")
    root = ET.Element("routes")
    for job, route_id, route in zip(jobs, ids, plans or [prepare(job).route for job in jobs]):
        element = ET.SubElement(root, "route", id=route_id, town=net_label(job.net))
        for (x_m, y_m), index in zip(route.target_xy_m.tolist(), route.target_point_index.tolist()):
            yaw_deg = math.degrees(float(route.heading_rad[index]))
            ET.SubElement(element, "waypoint", x=f"{x_m:.3f}", y=f"{y_m:.3f}", z="0.0",
                          pitch="0.0", roll="0.0", yaw=f"{yaw_deg:.3f}")
    ET.indent(root)
    return "<?xml version='1.0' encoding='UTF-8'?>\n" + ET.tostring(root, encoding="unicode") + "\n"


def write_route_xml(jobs: Sequence[RouteJob], path: Path, plans: Sequence[Route] | None = None) -> None:
    """Write the leaderboard route file of ``jobs`` (planned as `plans`) atomically."""
    write_text_atomic(path, route_xml(jobs, plans))
