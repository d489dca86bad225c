#!/bin/bash
# DATA_DIR: a data folder outside the repo; DATA_DIR/tree: a checkout of the repo at the commit this ran on.
: "${DATA_DIR:?set DATA_DIR}"
# 2026-12-17-viewpoint-chain's shipped recipe (viewpoint shift 0.5) plus a path head of 10 points 1 m apart, steering along it;
# stages by hand, the expert collect reused from 2026-12-18-steer-gain2.
export PYTHONPATH=$DATA_DIR/tree
M=metdrive-sumo
cd $DATA_DIR
set -e
O=$DATA_DIR/pp
VP="--viewpoint-shift 0.5 --path-points 10"
/usr/bin/time -v $M train --data $O/episodes --out $O/metdrive --model metdrive --epochs 4 --lr 1e-3 --seed 0 --threads 2 $VP > pp-train.log 2> pp-train.err
/usr/bin/time -v $M collect --nets town01 town03 town04 town06 town07 town10 --routes 4 --route-length 1000 --traffic dense --preset lite --out $O/episodes --seed 1000 --workers 2 --learner $O/metdrive/best.pt > pp-collect.log 2> pp-collect.err
/usr/bin/time -v $M train --data $O/episodes --out $O/metdrive-dagger1 --model metdrive --epochs 1 --lr 5e-4 --seed 0 --threads 2 --init $O/metdrive/best.pt $VP > pp-ft.log 2> pp-ft.err
echo ok > pp.rc
