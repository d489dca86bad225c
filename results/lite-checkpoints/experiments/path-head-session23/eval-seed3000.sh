#!/bin/bash
# A third route seed (3000): the new default agent, and session 15's checkpoint as it was scored (no LiDAR brake).
. /work/venv/bin/activate
cd /work/data/s23
M=/work/venv/bin/metdrive-sumo
/usr/bin/time -v $M eval --agent metdrive --nets town02 town05 --routes 10 --seed 3000 --workers 2 --out ev-new-3000 > ev-new-3000.log 2> ev-new-3000.err
/usr/bin/time -v $M eval --agent metdrive --checkpoint /work/data/s23/ship15.pt --no-lidar-brake --nets town02 town05 --routes 10 --seed 3000 --workers 2 --out ev-ship15-3000 > ev-ship15-3000.log 2> ev-ship15-3000.err
touch ev3.done
