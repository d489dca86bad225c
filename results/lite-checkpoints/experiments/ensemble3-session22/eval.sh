#!/bin/bash
# 40 held-out routes (town02 + town05, 10 dense routes each, seeds 1000 and 2000) for ensembles with --lidar-brake.
. /work/venv2/bin/activate
export PYTHONPATH=/work/data/s22/tree
M=/work/venv2/bin/metdrive-sumo
cd /work/data/s22
SHIP=/work/data/s22/tree/checkpoints/metdrive-lite.pt
LH=/work/data/s22/lh/metdrive-dagger1/best.pt
LAT=/work/data/s21/lat/metdrive-dagger1/best.pt
for s in 1000 2000; do
  /usr/bin/time -v $M eval --agent metdrive --checkpoint $SHIP --ensemble $LH $LAT --lidar-brake --nets town02 town05 --routes 10 --seed $s --workers 2 --out ev-ens3lb-$s > ev-ens3lb-$s.log 2> ev-ens3lb-$s.err
done
touch ev-ens3lb.done
