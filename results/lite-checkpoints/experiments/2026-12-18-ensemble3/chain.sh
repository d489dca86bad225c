#!/bin/bash
# DATA_DIR: a data folder outside the repo; DATA_DIR/tree: a checkout of the repo at the commit this ran on.
: "${DATA_DIR:?set DATA_DIR}"
# 2026-12-18-light-head's light-head recipe (viewpoint poses up to the default 1 m), stages by hand, the expert
# collect reused from 2026-12-18-steer-gain2 (frame-identical across gains).
export PYTHONPATH=$DATA_DIR/tree
M=metdrive-sumo
cd $DATA_DIR
set -e
O=$DATA_DIR/lh
VP="--viewpoint-shift 0.5 --light-weight 1"
/usr/bin/time -v $M train --data $O/episodes --out $O/metdrive --model metdrive --epochs 4 --lr 1e-3 --seed 0 --threads 2 $VP > lh-train.log 2> lh-train.err
/usr/bin/time -v $M collect --nets town01 town03 town04 town06 town07 town10 --routes 4 --route-length 1000 --traffic dense --preset lite --out $O/episodes --seed 1000 --workers 2 --learner $O/metdrive/best.pt > lh-collect.log 2> lh-collect.err
/usr/bin/time -v $M train --data $O/episodes --out $O/metdrive-dagger1 --model metdrive --epochs 1 --lr 5e-4 --seed 0 --threads 2 --init $O/metdrive/best.pt $VP > lh-ft.log 2> lh-ft.err
echo ok > lh.rc
