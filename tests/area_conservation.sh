#!/usr/bin/env bash
# Area conservation of the fronts (front coupling/conserve area): a stiff
# neo-Hookean capsule (G = 0.04, the case that loses most area) with a
# nucleus, coarse mesh, to kt = 2, once with the correction and once without.
# With it, membrane and nucleus keep their areas within 0.1%; without it they
# drift, but by less than 1% (so the correction mends a small
# discretization error and hides no bug); and the correction moves D by less
# than half the discretization error of D at this resolution: the same run
# at level 4 (256 markers) gives D = 0.1868 against 0.1745 at level 3, a
# difference of 0.012 (doc/capsule_shear.md, "Area conservation"), so the
# bound is 0.006.
#   area_conservation.sh CELLFRONT SOURCE_DIR
set -euo pipefail
exe=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run() { # conserve-area output-subdir
  cat > "$work/$2.prm" <<PRM
include $src/prm/validation/capsule_shear.prm
include $src/tests/quiet_run.prm
subsection mesh adaptation
  set maximum level = 3
end
subsection front coupling
  set conserve area = $1
end
subsection cells
  set number of markers  = 128
  set membrane stiffness = 25
  set nucleus            = true
  set nucleus density    = 0.1
  set nucleus viscosity  = 1
end
subsection simulation control
  set time step         = 2e-3
  set end time          = 2
  set output directory  = $work/$2
end
PRM
  (cd "$work" && "$exe" "$2.prm" > /dev/null)
  # Largest |area change| of membrane and nucleus over the run, D at the end.
  awk -F, '/^[0-9]/ { a = $6 < 0 ? -$6 : $6; if (a > worst[$4]) worst[$4] = a; if ($4 == "membrane") D = $11 }
    END { printf "%.3e %.3e %.5f\n", worst["membrane"], worst["nucleus"], D }' "$work/$2/cells.csv"
}
read -r am an Don <<< "$(run true on)"
read -r bm bn Doff <<< "$(run false off)"
echo "conserved:   largest area change membrane $am, nucleus $an, D = $Don"
echo "uncorrected: largest area change membrane $bm, nucleus $bn, D = $Doff"
awk -v am="$am" -v an="$an" -v bm="$bm" -v bn="$bn" -v d1="$Don" -v d0="$Doff" 'BEGIN {
  fail = 0
  if (!(am < 1e-3 && an < 1e-3)) { print "FAILED: area not within 0.1% with the correction"; fail = 1 }
  if (!(bm < 1e-2 && bn < 1e-2)) { print "FAILED: uncorrected drift above 1%"; fail = 1 }
  e = d1 - d0; if (e < 0) e = -e
  if (!(e < 6e-3)) { print "FAILED: the correction moves D by more than half its discretization error"; fail = 1 }
  if (!fail) print "area checks: OK"
  exit fail }'
