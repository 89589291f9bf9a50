#!/bin/bash
# The side-by-side timing of examples/RESULTS.md ("Cheaper training"): the two agents that solve the
# slider priors at every step, seed 0, trained with the warm priors by Ipopt (the first stage's
# solver, prior.warm_solver: ipopt) and by the interior-point method (the default), all four runs
# at once. Usage, from the repository root after a Release build:
#   examples/training/warm-solver-timing.sh OUT_DIR
# Then compare the user + sys times at the end of OUT_DIR/{ipopt,interior_point}-{slider,tension}.log.
set -euo pipefail
out=${1:?usage: $0 OUT_DIR}
rcdpr=build/release/examples/rcdpr/rcdpr
if [ -e "$out" ]; then echo "$0: $out exists; give a new folder" >&2; exit 2; fi
mkdir -p "$out"
cp examples/config/default.yaml "$out/interior_point.yaml"
sed 's/^  warm_solver: interior_point.*/  warm_solver: ipopt/' examples/config/default.yaml > "$out/ipopt.yaml"
grep -q '^  warm_solver: ipopt$' "$out/ipopt.yaml" || { echo "$0: no prior.warm_solver line to change" >&2; exit 1; }
for solver in ipopt interior_point; do
  ( time "$rcdpr" train --agent slider --config "$out/$solver.yaml" --seed 0 --episodes 150 \
      --out "$out/$solver-slider" ) > "$out/$solver-slider.log" 2>&1 &
  ( time "$rcdpr" train --agent tension --config "$out/$solver.yaml" --seed 0 --episodes 300 \
      --out "$out/$solver-tension" ) > "$out/$solver-tension.log" 2>&1 &
done
wait
tail -n 3 "$out"/*.log
