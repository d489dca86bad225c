#!/bin/bash
# DATA_DIR: a data folder outside the repo; DATA_DIR/tree: a checkout of the repo at the commit this ran on.
: "${DATA_DIR:?set DATA_DIR}"
# 40 held-out routes (town02 + town05, 10 dense routes each, seeds 1000 and 2000) for ensembles with --lidar-brake.
export PYTHONPATH=$DATA_DIR/tree
M=metdrive-sumo
cd $DATA_DIR
SHIP=$DATA_DIR/tree/checkpoints/metdrive-lite.pt
LH=$DATA_DIR/lh/metdrive-dagger1/best.pt
LAT=$DATA_DIR/lat/metdrive-dagger1/best.pt
for s in 1000 2000; do
  /usr/bin/time -v $M eval --agent metdrive --checkpoint $SHIP --ensemble $LH $LAT --lidar-brake --nets town02 town05 --routes 10 --seed $s --workers 2 --out ev-ens3lb-$s > ev-ens3lb-$s.log 2> ev-ens3lb-$s.err
done
touch ev-ens3lb.done
