"""The recording's topic names (the table of topics and schemas is in `data.episode`).

A module of constants alone: a job process that may publish frames needs the names without the
recording's readers and encoders.
"""

CAMERA, LIDAR, TF, SCENE = "/camera", "/lidar", "/tf", "/scene"
EGO, TARGET, LIGHT, CONTROL, WAYPOINTS = "/ego", "/target", "/light", "/control", "/waypoints"
STATE_TOPICS = (EGO, TARGET, LIGHT, CONTROL)
ACTORS_ENTITY = "actors"  # the /scene entity holding the actor cubes, the ego's last
