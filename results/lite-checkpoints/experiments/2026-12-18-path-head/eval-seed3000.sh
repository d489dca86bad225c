#!/bin/bash
# DATA_DIR: a data folder outside the repo; DATA_DIR/tree: a checkout of the repo at the commit this ran on.
: "${DATA_DIR:?set DATA_DIR}"
# A third route seed (3000): the new default agent, and 2026-12-17-viewpoint-chain's checkpoint as it was scored (no LiDAR brake).
cd $DATA_DIR
M=metdrive-sumo
/usr/bin/time -v $M eval --agent metdrive --nets town02 town05 --routes 10 --seed 3000 --workers 2 --out ev-new-3000 > ev-new-3000.log 2> ev-new-3000.err
/usr/bin/time -v $M eval --agent metdrive --checkpoint $DATA_DIR/ship15.pt --no-lidar-brake --nets town02 town05 --routes 10 --seed 3000 --workers 2 --out ev-ship15-3000 > ev-ship15-3000.log 2> ev-ship15-3000.err
touch ev3.done
