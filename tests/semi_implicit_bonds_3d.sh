#!/usr/bin/env bash
# The bonds' springs in the 3D semi-implicit force (`front coupling/
# semi-implicit bonds`; Microvilli::add_springs(), their stiffness against
# central differences in tests/microvilli_3d) on the coarse 3D detachment
# onset (tests/checkpoint/scene_3d.prm: 9 clusters bonded, loaded by the
# shear for 0.1 ms), with the semi-implicit membrane force and a fixed step,
# against the same runs with explicit bonds. The quantity is the largest
# cluster force at 0.1 ms, which the step moves most (doc/detachment_3d.md,
# "Semi-implicit bonds in 3D"). Passes if
#   - at dt = 0.625 us (K dX of the bonds about 1/16 of its value at 10 us)
#     the largest cluster force with the springs is that of the explicit
#     bonds to TOLERANCE = 1%, D12 to 1e-4: the explicit limit. Measured
#     0.25% and 1e-5; the explicit bonds themselves move by 2.2% from 0.625
#     to 1.25 us, so 1% is below their own time error there;
#   - at dt = 5 us (0.7 of the explicit bonds' bound) the springs act: the
#     two differ by more than TOLERANCE, and the springs' force is the
#     closer one to the small step's (measured: 2% below it, explicit bonds
#     17% below).
#   semi_implicit_bonds_3d.sh CELLFRONT SOURCE_DIR
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cf_setup "$@"
TOLERANCE=0.01
scene() { # NAME SEMI_IMPLICIT_BONDS DT
  cf_scene "$1" tests/checkpoint/scene_3d.prm << PRM
subsection front coupling
  set membrane force      = semi-implicit
  set semi-implicit bonds = $2
end
subsection simulation control
  set time step         = $3
  set end time          = 0.1e-3
  set output interval   = 0
  set progress interval = 0
  set verbosity         = quiet
  set output directory  = output-$1
end
PRM
}
scene explicit_small false 0.625e-6
scene springs_small true 0.625e-6
scene explicit_large false 5e-6
scene springs_large true 5e-6
for name in explicit_small springs_small explicit_large springs_large; do
  cf_run "$name" > "$work/$name.log"
done
# cells.csv columns: 10 D12, 24 the largest cluster force [pN].
column() { tail -n 1 "$work/output-$1/cells.csv" | awk -F, -v c="$2" '{ print $c }'; }
relative() { awk -v a="$1" -v b="$2" 'BEGIN { d = (a - b) / b; printf "%.3g\n", d < 0 ? -d : d }'; }
F_explicit_small=$(column explicit_small 24)
F_springs_small=$(column springs_small 24)
F_explicit_large=$(column explicit_large 24)
F_springs_large=$(column springs_large 24)
cf_check_relative "largest cluster force at 0.625 us, springs against explicit bonds" "$F_springs_small" "$F_explicit_small" "$TOLERANCE"
cf_check_relative "D12 at 0.625 us, springs against explicit bonds" "$(column springs_small 10)" "$(column explicit_small 10)" 1e-4
cf_check "largest cluster force at 5 us: springs against explicit bonds, relative difference" "$(relative "$F_springs_large" "$F_explicit_large")" ">" "$TOLERANCE"
cf_check "largest cluster force at 5 us, springs: relative difference to the 0.625 us one (explicit bonds': $(relative "$F_explicit_large" "$F_explicit_small"))" "$(relative "$F_springs_large" "$F_explicit_small")" "<" "$(relative "$F_explicit_large" "$F_explicit_small")"
cf_finish "3D semi-implicit bond checks: OK"
