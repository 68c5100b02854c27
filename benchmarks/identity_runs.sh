# Issue 14 identity check: bash benchmarks/identity_runs.sh REPO OUT (REPO: a checkout with its .venv).
# An atlas, then 2 s runs of tdr_1m_2p0mps and rslip_2p0mps planned from the shared atlas
# /tmp/h14_id/atlas.json (the first script to finish its atlas provides it); compare two OUTs with
# benchmarks/bag_identity.py.
set -x
R=$1; O=$2; mkdir -p $O
T=$R/.venv/bin/tdrslip
C=$R/config/experiments
A=/tmp/h14_id/atlas.json
$T atlas --out $O/atlas.json
[ -e $A ] || cp $O/atlas.json $A
for x in tdr_1m_2p0mps rslip_2p0mps; do
  $T experiment run $C/$x.yaml --runs 1 --out $O/$x -p experiment:duration_s:=2 -p planner:atlas:=$A
done
