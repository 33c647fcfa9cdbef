#!/usr/bin/env bash
# The default of prm/detachment.prm at its own resolution (level 4, 192
# markers), as the calibration (benchmarks/calibrate.sh) demands of it: at
# tau_w = 0.4 Pa the cell stays attached for the 6 ms of issue 8's target,
# at 1.6 Pa it detaches before 4.5 ms (measured 2026-12-15: t_c = 3.23 ms,
# the run stopping at 3.34 ms after 39 CPU s; the whole test 121 s in ctest
# on this project's 2-core machine; with the semi-implicit membrane force of
# 0d5b8df merged: t_c = 3.25 ms, 68 s). Prints the t_c it measured.
#   calibrated_default.sh CELLFRONT SOURCE_DIR
set -euo pipefail
exe=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run() { # SHEAR_RATE END_TIME
  cat > "$work/run.prm" <<PRM
include $src/prm/detachment.prm
include $src/tests/quiet_run.prm
subsection units
  set shear rate = $1
end
subsection simulation control
  set end time              = $2
  set stop after detachment = 0.1e-3
end
PRM
  (cd "$work" && OMP_NUM_THREADS=1 "$exe" run.prm)
}
low=$(run 500 6e-3)
low_end=$(awk -F, '/^[0-9]/ && $4 == "membrane" { t = $2 } END { print t }' "$work/output/cells.csv")
high=$(run 2000 4.5e-3)
echo "0.4 Pa:"; echo "$low"
echo "1.6 Pa:"; echo "$high"
fail=0
grep -q "^not detached at the end" <<< "$low" || { echo "FAILED: 0.4 Pa detaches the cell within 6 ms"; fail=1; }
awk -v t="$low_end" 'BEGIN { exit !(t >= 5.99) }' || { echo "FAILED: the 0.4 Pa run ended at $low_end ms, before 6 ms"; fail=1; }
tc=$(grep -o "t_c = [0-9.e+-]* \[1/k\] = [0-9.e+-]* ms" <<< "$high" | awk '{print $6}' || true)
if [ -n "$tc" ]; then
  echo "measured: attached at 0.4 Pa for $low_end ms; t_c = $tc ms at 1.6 Pa"
else
  echo "FAILED: 1.6 Pa does not detach the cell within 4.5 ms"; fail=1
fi
[ $fail = 0 ] && echo "calibrated default checks: OK"
exit $fail
