"""Lightweight sensor synthesizer: camera, LiDAR and BEV drawn from SUMO's geometry and a Snapshot."""

from metdrive_sumo.sensors.bev import BevConfig, lidar_to_bev
from metdrive_sumo.sensors.camera import Camera, CameraConfig
from metdrive_sumo.sensors.geometry import GeometryError, TownGeometry
from metdrive_sumo.sensors.lidar import Lidar, LidarConfig
from metdrive_sumo.sensors.rig import RigConfig, SensorFrame, SensorRig

__all__ = [
    "BevConfig",
    "Camera",
    "CameraConfig",
    "GeometryError",
    "Lidar",
    "LidarConfig",
    "RigConfig",
    "SensorFrame",
    "SensorRig",
    "TownGeometry",
    "lidar_to_bev",
]
