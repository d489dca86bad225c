#!/bin/bash
# DATA_DIR: a data folder outside the repo; DATA_DIR/tree: a checkout of the repo at the commit this ran on.
: "${DATA_DIR:?set DATA_DIR}"
# 40 held-out routes (town02 + town05, 10 dense routes each, seeds 1000 and 2000) for the path-head checkpoint,
# alone and with --lidar-brake.
export PYTHONPATH=$DATA_DIR/tree
M=metdrive-sumo
cd $DATA_DIR
while [ ! -f pp.rc ]; do sleep 20; done
PP=$DATA_DIR/pp/metdrive-dagger1/best.pt
for s in 1000 2000; do
  /usr/bin/time -v $M eval --agent metdrive --checkpoint $PP --nets town02 town05 --routes 10 --seed $s --workers 2 --out ev-pp-$s > ev-pp-$s.log 2> ev-pp-$s.err
done
touch ev-pp.done
for s in 1000 2000; do
  /usr/bin/time -v $M eval --agent metdrive --checkpoint $PP --lidar-brake --nets town02 town05 --routes 10 --seed $s --workers 2 --out ev-pplb-$s > ev-pplb-$s.log 2> ev-pplb-$s.err
done
touch ev-pplb.done
