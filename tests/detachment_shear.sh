#!/usr/bin/env bash
# Short, coarse runs of the detachment scene (prm/detachment.prm, level 3)
# for 4 ms at wall shear stresses of 1.6 Pa and 0.4 Pa: bonds must exist at
# the start of both, 1.6 Pa must detach the cell with its first rupture at
# the trailing edge (the paper's Fig. 5c), and 0.4 Pa must not detach it.
# (At 2.4 and 3.2 Pa the calibrated default re-forms clusters at the front
# as fast as they break, and the first to break need not be the rearmost:
# doc/detachment.md, "Against the paper".)
#   detachment_shear.sh CELLFRONT SOURCE_DIR
set -euo pipefail
exe=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run() {
  cat > "$work/run.prm" <<PRM
include $src/prm/detachment.prm
include $src/tests/quiet_run.prm
subsection units
  set shear rate = $1
end
subsection mesh adaptation
  set maximum level = 3
end
subsection cells
  set number of markers = 128
end
subsection simulation control
  set time step             = 5e-6
  set end time              = 4e-3
  set stop after detachment = 0.1e-3
end
PRM
  (cd "$work" && "$exe" run.prm)
}
high=$(run 2000)
low=$(run 500)
echo "1.6 Pa:"; echo "$high"
echo "0.4 Pa:"; echo "$low"
fail=0
for out in "$high" "$low"; do
  n=$(grep -o "[0-9]* bonded microvilli at the start" <<< "$out" | awk '{print $1}')
  if [ -z "$n" ] || [ "$n" -lt 5 ]; then echo "FAILED: fewer than 5 bonded microvilli at the start"; fail=1; fi
done
grep -q "^detached: contact time" <<< "$high" || { echo "FAILED: 1.6 Pa does not detach the cell"; fail=1; }
grep -q "first rupture at the trailing edge: yes" <<< "$high" || { echo "FAILED: the first rupture at 1.6 Pa is not at the trailing edge"; fail=1; }
grep -q "^not detached at the end" <<< "$low" || { echo "FAILED: 0.4 Pa detaches the cell"; fail=1; }
[ $fail = 0 ] && echo "detachment checks: OK"
exit $fail
