#!/usr/bin/env bash
# The semi-implicit membrane force in 3D (front::SurfaceStiffness,
# ImmersedSurfaces::forces_for_step) on a stiff capsule in shear, where the
# membrane's bound sets the step: prm/validation/capsule_shear_3d.prm at
# Ca = 0.005 (Eh = 200), finest cells R/4, 642 vertices, to kt = 0.5.
# Passes if
#   - with `semi-implicit membrane stability constant = 32` (four times the
#     explicit force's step) D12 lies within TOLERANCE = 0.2% of the
#     explicit force's at its constant 8. doc/numerics.md ("In 3D")
#     measured 0.03%; the explicit force at 32 wrinkles and is 4% off, and a
#     wrong sign or a missing K goes the same way. (At kt = 0.25, in the
#     transient, the larger step lags by 1.2%: a first-order time error.);
#   - it takes at most a third of the explicit run's steps;
#   - on two ranks (each computing half of the triangles' stiffness, summed)
#     D12 equals the one-rank value to 1e-6 relative (the flow solver's
#     tolerance is 1e-8; the ranks change only the order of sums);
#   - the volume, restored every step, is that of the start to 1e-9.
#   semi_implicit_membrane_3d.sh CELLFRONT SOURCE_DIR
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cf_setup "$@"
TOLERANCE=0.002
scene() { # NAME FORCE CONSTANT
  cf_scene "$1" prm/validation/capsule_shear_3d.prm <<PRM
subsection mesh adaptation
  set maximum level = 2
end
subsection cells
  set surface subdivisions = 3
  set membrane stiffness   = 200
end
subsection front coupling
  set membrane force = $2
end
subsection simulation control
  set end time                                 = 0.5
  set semi-implicit membrane stability constant = $3
  set output directory                         = output-$1
end
PRM
}
scene explicit explicit 32
scene semi semi-implicit 32
scene semi2 semi-implicit 32
cf_run explicit > "$work/explicit.log"
cf_run semi > "$work/semi.log"
cf_mpi_environment
(cd "$work" && "${cf_mpirun[@]}" -np 2 "$exe" semi2.prm > "$work/semi2.log")
last() { tail -n 1 "$work/output-$1/cells.csv"; }
column() { awk -F, -v c="$2" '{ print $c }' <<< "$(last "$1")"; }
steps() { grep -oE '"steps": [0-9]+' "$work/output-$1/summary.json" | awk '{ print $2 }'; }
D_explicit=$(column explicit 10)
D_semi=$(column semi 10)
D_semi2=$(column semi2 10)
cf_check_relative "D12 at kt = 0.5, semi-implicit at 32 against explicit at 8" "$D_semi" "$D_explicit" "$TOLERANCE"
cf_check "steps semi-implicit ($(steps semi)) times 3" "$(($(steps semi) * 3))" "<=" "$(steps explicit)"
cf_check_relative "D12 on two ranks against one" "$D_semi2" "$D_semi" 1e-6
cf_check "|volume change|" "$(awk -v v="$(column semi 5)" 'BEGIN { print v < 0 ? -v : v }')" "<=" 1e-9
cf_finish "3D semi-implicit membrane checks: OK"
