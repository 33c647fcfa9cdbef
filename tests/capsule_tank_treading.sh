#!/usr/bin/env bash
# Short, coarse capsule-in-shear runs at G = 0.04 and G = 0.4 (kt up to 3):
# the stiff capsule's D must rise and level off (tank-treading: the shape
# becomes steady while the membrane rotates), the soft capsule must deform
# more, and the area must stay within 1%.
#   capsule_tank_treading.sh CELLFRONT SOURCE_DIR
set -euo pipefail
exe=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run() {
  cat > "$work/run.prm" <<PRM
include $src/prm/validation/capsule_shear.prm
include $src/tests/quiet_run.prm
subsection mesh adaptation
  set maximum level = 3
end
subsection cells
  set number of markers  = 128
  set membrane stiffness = $1
end
subsection simulation control
  set time step         = 2e-3
  set end time          = 3
end
PRM
  (cd "$work" && "$exe" run.prm)
}
stiff=$(run 25)
soft=$(run 2.5)
echo "G = 0.04: $stiff"
echo "G = 0.4:  $soft"
# "cell 0 D at 1/4, 1/2, 3/4 and all of the run: a b c d"
read -r a b c d <<< "$(grep "D at 1/4" <<< "$stiff" | sed 's/.*run://')"
read -r sa sb sc sd <<< "$(grep "D at 1/4" <<< "$soft" | sed 's/.*run://')"
area_stiff=$(grep -o "area change = [-0-9.e+]*" <<< "$stiff" | awk '{print $4}')
area_soft=$(grep -o "area change = [-0-9.e+]*" <<< "$soft" | awk '{print $4}')
awk -v a="$a" -v b="$b" -v c="$c" -v d="$d" -v sd="$sd" -v as="$area_stiff" -v aw="$area_soft" 'BEGIN {
  fail = 0
  # rises: D(3/4) > D(1/4) > 0.05
  if (!(a > 0.05 && c > a)) { print "FAILED: D does not rise"; fail = 1 }
  # levels off: the last quarter changes D by less than a tenth of the first quarter
  if (!((d - c) < 0.1 * a && (d - c) > -0.1 * a)) { print "FAILED: D does not level off"; fail = 1 }
  if (!(sd > d + 0.05)) { print "FAILED: D does not grow with G"; fail = 1 }
  if (as < -0.01 || as > 0.01 || aw < -0.01 || aw > 0.01) { print "FAILED: area drift above 1%"; fail = 1 }
  if (!fail) print "tank-treading checks: OK"
  exit fail }'
