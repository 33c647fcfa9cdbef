#!/usr/bin/env bash
# Breyiannis & Pozrikidis (2000), Theor. Comput. Fluid Dyn. 13:327-347, a
# single Hookean capsule in simple shear at G = 0.4: the scene
# prm/validation/bp2000_G0.4.prm run to kt = 2 must give D at t = 1, 1.5, 2
# within 2% of their digitized curve (doc/data/bp2000-capsule-shear-D.csv:
# 0.4279, 0.5395, 0.6021). The tolerance: the digitization error +-0.005
# (1.2% at D = 0.43) plus the discretization error of the scene, below 0.5%
# (doc/capsule_shear.md: level 5, dt/2 and twice the markers change D by less
# than that at t <= 2).
#   bp2000_short.sh CELLFRONT SOURCE_DIR
set -euo pipefail
exe=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/run.prm" <<PRM
include $src/prm/validation/bp2000_G0.4.prm
include $src/tests/quiet_run.prm
subsection simulation control
  set end time          = 2
end
PRM
(cd "$work" && "$exe" run.prm)
awk -F, 'NR == FNR && $1 == "0.4" { ref[$2 + 0] = $3; next }
  NR != FNR && /^[0-9]/ && $4 == "membrane" {
    for (t = 1; t <= 2; t += 0.5) if (!(t in D) && $1 >= t - 1e-9) D[t] = $11 }
  END {
    fail = 0
    for (t = 1; t <= 2; t += 0.5) {
      e = (D[t] - ref[t]) / ref[t]
      printf "t = %.1f: D = %.4f, B&P %.4f, discrepancy %+.2f%%\n", t, D[t], ref[t], 100 * e
      if (!(e < 0.02 && e > -0.02)) { print "FAILED: discrepancy above 2%"; fail = 1 } }
    if (!fail) print "B&P checks: OK"
    exit fail }' "$src/doc/data/bp2000-capsule-shear-D.csv" "$work/output/cells.csv"
