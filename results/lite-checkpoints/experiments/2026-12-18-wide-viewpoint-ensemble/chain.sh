#!/bin/bash
# DATA_DIR: a data folder outside the repo; DATA_DIR/tree: a checkout of the repo at the commit this ran on.
: "${DATA_DIR:?set DATA_DIR}"
# The pipeline's stages by hand (its expert collect reused from 2026-12-18-steer-gain2: frame-identical across gains),
# with the light head and viewpoint poses up to 1.5 m aside.
export PYTHONPATH=$DATA_DIR/tree
cd $DATA_DIR
set -e
O=$DATA_DIR/lat
VP="--viewpoint-shift 0.5 --viewpoint-lateral-m 1.5 --light-weight 1"
/usr/bin/time -v metdrive-sumo train --data $O/episodes --out $O/metdrive --model metdrive --epochs 4 --lr 1e-3 --seed 0 --threads 2 $VP > lat-train.log 2> lat-train.err
/usr/bin/time -v metdrive-sumo collect --nets town01 town03 town04 town06 town07 town10 --routes 4 --route-length 1000 --traffic dense --preset lite --out $O/episodes --seed 1000 --workers 2 --learner $O/metdrive/best.pt > lat-collect.log 2> lat-collect.err
/usr/bin/time -v metdrive-sumo train --data $O/episodes --out $O/metdrive-dagger1 --model metdrive --epochs 1 --lr 5e-4 --seed 0 --threads 2 --init $O/metdrive/best.pt $VP > lat-ft.log 2> lat-ft.err
echo ok > lat.rc
