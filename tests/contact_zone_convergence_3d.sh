#!/usr/bin/env bash
# The contact-resolved 3D onset against the same scene one level finer: the
# coarse onset (tests/checkpoint/scene_3d.prm: band cells 3 um, 9 clusters
# loaded by the shear, dt 2.5 us, to 0.1 ms) with 0, 1 and 2 contact levels
# within 1 um of the floor (cells of 3, 1.5 and 0.75 um in the 0.6 um gap).
# The largest cluster force at 0.1 ms was 72.38 / 80.66 / 81.32 pN, and
# 81.65 with 3 levels (0.375 um, 442k DoFs, too large for the suite): the
# changes 8.28, 0.66, 0.32 pN fall by 2.06 per level from one level on,
# first order, with the Richardson value 81.97 (doc/detachment_3d.md, "A
# contact zone under the cell"). Passes if
#   - one and two levels agree to TOLERANCE = 1.5% (measured 0.82%; at R/4
#     over five placements a second level moved t_c by 1.1% and the force
#     at 0.5 ms by 0.6%);
#   - the first level moves the force more than 4 times as much as the
#     second (measured 12.5 times): the unresolved gap is the error, and it
#     converges once resolved;
#   - D12 agrees to 0.2% over the three (measured 0.07%): the zone changes
#     the flow in the gap, not the cell's shape.
#   contact_zone_convergence_3d.sh CELLFRONT SOURCE_DIR
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cf_setup "$@"
TOLERANCE=0.015
scene() { # LEVELS
  cf_scene "levels$1" tests/checkpoint/scene_3d.prm << PRM
subsection mesh adaptation
  set contact levels = $1
  set contact height = 1
end
subsection simulation control
  set time step         = 2.5e-6
  set end time          = 0.1e-3
  set output interval   = 0
  set progress interval = 0
  set verbosity         = quiet
  set output directory  = output-levels$1
end
PRM
}
for levels in 0 1 2; do
  scene "$levels"
  cf_run "levels$levels" > "$work/levels$levels.log"
done
# cells.csv columns: 10 D12, 24 the largest cluster force [pN].
column() { tail -n 1 "$work/output-levels$1/cells.csv" | awk -F, -v c="$2" '{ print $c }'; }
F0=$(column 0 24) F1=$(column 1 24) F2=$(column 2 24)
cf_check_relative "largest cluster force at 0.1 ms, 1 contact level against 2" "$F1" "$F2" "$TOLERANCE"
ratio=$(awk -v a="$F0" -v b="$F1" -v c="$F2" 'BEGIN { d1 = b - a; d2 = c - b; if (d1 < 0) d1 = -d1; if (d2 < 0) d2 = -d2; printf "%.3g\n", (d2 > 0 ? d1 / d2 : 1e30) }')
cf_check "change of the force from 0 to 1 level ($F0 to $F1) over the change from 1 to 2 (to $F2)" "$ratio" ">" 4
cf_check_relative "D12 at 0.1 ms, no contact level against 2" "$(column 0 10)" "$(column 2 10)" 0.002
cf_check_relative "D12 at 0.1 ms, 1 contact level against 2" "$(column 1 10)" "$(column 2 10)" 0.002
cf_finish "contact zone convergence checks: OK"
