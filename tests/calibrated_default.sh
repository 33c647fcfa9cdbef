#!/usr/bin/env bash
# The calibrated default of prm/detachment.prm (benchmarks/calibrate.sh,
# doc/detachment.md "Calibration") at its own resolution (level 4, 192
# markers) on two of the targets the calibration meets:
#   * tau_w = 0.4 Pa, Hc = 6R (prm/paper/fig7a_tau0.4.prm): the cell stays
#     attached for 6 ms (the source paper's Fig. 7a text: "cannot be
#     detached" at 0.4 Pa);
#   * tau_w = 1.0 Pa, Hc = 9R (prm/paper/fig8a_Hc9R.prm): it detaches with
#     t_c within 10% of the paper's 6.0 ms (Fig. 8a text), the tolerance of
#     the calibration.
# Prints what it measured.
#   calibrated_default.sh CELLFRONT SOURCE_DIR
set -euo pipefail
exe=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run() { # SCENE END_TIME
  cat > "$work/run.prm" <<PRM
include $src/prm/paper/$1.prm
include $src/tests/quiet_run.prm
subsection simulation control
  set end time              = $2
  set stop after detachment = 0.1e-3
end
PRM
  (cd "$work" && OMP_NUM_THREADS=1 "$exe" run.prm)
}
low=$(run fig7a_tau0.4 6e-3)
low_end=$(awk -F, '/^[0-9]/ && $4 == "membrane" { t = $2 } END { print t }' "$work/output/cells.csv")
height=$(run fig8a_Hc9R 7e-3)
echo "0.4 Pa, 6R:"; echo "$low"
echo "1.0 Pa, 9R:"; echo "$height"
fail=0
grep -q "^not detached at the end" <<< "$low" || { echo "FAILED: 0.4 Pa detaches the cell within 6 ms"; fail=1; }
awk -v t="$low_end" 'BEGIN { exit !(t >= 5.99) }' || { echo "FAILED: the 0.4 Pa run ended at $low_end ms, before 6 ms"; fail=1; }
tc=$(grep -o "t_c = [0-9.e+-]* \[1/k\] = [0-9.e+-]* ms" <<< "$height" | awk '{print $6}' || true)
if [ -z "$tc" ]; then
  echo "FAILED: 1.0 Pa, 9R does not detach the cell within 7 ms"; fail=1
elif awk -v t="$tc" 'BEGIN { exit !(t >= 5.4 && t <= 6.6) }'; then
  echo "measured: attached at 0.4 Pa for $low_end ms; t_c = $tc ms at 1.0 Pa, 9R (paper: 6.0 ms, 10% tolerance: 5.4 to 6.6 ms)"
else
  echo "FAILED: t_c = $tc ms at 1.0 Pa, 9R, outside 5.4 to 6.6 ms (the paper's 6.0 ms within 10%)"; fail=1
fi
[ $fail = 0 ] && echo "calibrated default checks: OK"
exit $fail
