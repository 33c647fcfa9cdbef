#!/usr/bin/env bash
# The boundary-integral solver (tools/capsule_bim.cc) with the Hookean law at
# G = 0.4 and G = 0.125 against Breyiannis & Pozrikidis (2000), Theor.
# Comput. Fluid Dyn. 13:327-347, digitized (doc/data/bp2000-capsule-shear-D.csv,
# reading error about +-0.005): D within 0.006 at every t = 1..7. N = 128
# markers: converged to about 1e-3 (doc/capsule_bim.md), so the tolerance is
# the digitization error plus that.
#   capsule_bim_bp2000.sh CAPSULE_BIM SOURCE_DIR
set -euo pipefail
bim=$1
src=$2
fail=0
for G in 0.125 0.4; do
  "$bim" --law hookean --G "$G" --N 128 --dt 2e-3 --end 7 --sample 0.5 > bim_$G.csv
  awk -F, -v G="$G" 'NR == FNR { if ($1 + 0 == G + 0 && $1 != "G") ref[$2 + 0] = $3; next }
    !/^#/ && ($1 + 0) in ref && $1 + 0 >= 1 {
      e = $2 - ref[$1 + 0]; printf "G = %s, t = %s: D = %.4f, B&P %.4f, difference %+.4f\n", G, $1, $2, ref[$1 + 0], e
      if (e > 0.006 || e < -0.006) { print "FAILED: more than 0.006 from B&P"; bad = 1 } }
    END { exit bad }' "$src/doc/data/bp2000-capsule-shear-D.csv" bim_$G.csv || fail=1
done
[ $fail = 0 ] && echo "BIM B&P checks: OK" || exit 1
