#!/usr/bin/env bash
# The matrix-free multigrid momentum preconditioner ('flow solver/momentum
# preconditioner = matrix-free multigrid') against AMG on the assembled
# matrix: the 2D detachment onset scene (tests/detachment_onset.prm.in; also
# on two ranks) and the 3D one (tests/detachment_3d_onset.prm.in) must end
# in the same state to the solver tolerance; the 3D one also with the
# coarse level by plain aggregation ('momentum coarse aggregation = plain').
# The matrix-free pressure solves ('flow solver/pressure preconditioner =
# matrix-free multigrid', with AMG for the momentum) the same way, against
# the same AMG runs: 2D on one and two ranks, 3D.
# The tolerance: both solve every momentum system to a residual of
# tol |b| (tol = 1e-8, the scenes' 'linear solver tolerance'), so each
# velocity is off by at most kappa tol relative, kappa the condition number
# of the mass-dominated step operator rho alpha0/dt M + mu K. The state at
# the end (cell centre and its velocity, deformation, bond force) follows
# the velocities; allowing kappa up to 50 for each of the two solves, the
# compared values must agree to 100 tol = 1e-6 relative. (Measured: 1e-7
# and below.)
#   momentum_multigrid.sh CELLFRONT SOURCE_DIR
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cf_setup "$@"
mpi=(mpirun --allow-run-as-root --oversubscribe)
tolerance=1e-6

# scene NAME TEST PRECONDITIONER [AGGREGATION [PRESSURE]]: $work/NAME.prm,
# the scene of the test TEST (tests/TEST.prm.in) with the given momentum
# preconditioner (and coarse aggregation, default smoothed, and pressure
# preconditioner, default AMG), its output into out_NAME.
scene() {
  {
    sed "s#@CMAKE_SOURCE_DIR@#$src#" "$src/tests/$2.prm.in"
    cat <<PRM
subsection flow solver
  set momentum preconditioner = $3
  set momentum coarse aggregation = ${4:-smoothed}
  set pressure preconditioner = ${5:-AMG}
end
subsection simulation control
  set output directory = out_$1
end
PRM
  } > "$work/$1.prm"
}
scene amg_2d detachment_onset AMG
scene mf_2d detachment_onset "matrix-free multigrid"
scene mf_2d_two_ranks detachment_onset "matrix-free multigrid"
scene amg_3d detachment_3d_onset AMG
scene mf_3d detachment_3d_onset "matrix-free multigrid"
scene mf_3d_plain detachment_3d_onset "matrix-free multigrid" plain
scene pressure_mf_2d detachment_onset AMG smoothed "matrix-free multigrid"
scene pressure_mf_2d_two_ranks detachment_onset AMG smoothed "matrix-free multigrid"
scene pressure_mf_3d detachment_3d_onset AMG smoothed "matrix-free multigrid"
cf_run amg_2d > /dev/null
cf_run mf_2d > /dev/null
(cd "$work" && "${mpi[@]}" -np 2 "$exe" mf_2d_two_ranks.prm > /dev/null)
cf_run amg_3d > /dev/null
cf_run mf_3d > /dev/null
cf_run mf_3d_plain > /dev/null
cf_run pressure_mf_2d > /dev/null
(cd "$work" && "${mpi[@]}" -np 2 "$exe" pressure_mf_2d_two_ranks.prm > /dev/null)
cf_run pressure_mf_3d > /dev/null

last() { cf_last "$work/out_$1/cells.csv" "$2"; }
# How far the cell moved: its centre at the end less at the start.
moved() {
  cf_column "$work/out_$1/cells.csv" x_c | awk 'NR == 1 { a = $1 } { b = $1 } END { printf "%.10g\n", b - a }'
}
for run in mf_2d mf_2d_two_ranks pressure_mf_2d pressure_mf_2d_two_ranks; do
  for column in u_c v_c D theta max_bond_force; do
    cf_check_relative "2D onset, $run against AMG: $column at the end" \
      "$(last $run $column)" "$(last amg_2d $column)" "$tolerance"
  done
  cf_check_relative "2D onset, $run against AMG: x_c travelled" \
    "$(moved $run)" "$(moved amg_2d)" "$tolerance"
done
for run in mf_3d mf_3d_plain pressure_mf_3d; do
  for column in D12 theta D_profile max_bond_force; do
    cf_check_relative "3D onset, $run against AMG: $column at the end" \
      "$(last $run $column)" "$(last amg_3d $column)" "$tolerance"
  done
  cf_check_relative "3D onset, $run against AMG: x_c travelled" \
    "$(moved $run)" "$(moved amg_3d)" "$tolerance"
done
cf_finish "matrix-free multigrid checks: OK"
