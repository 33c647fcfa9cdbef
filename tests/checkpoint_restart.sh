#!/usr/bin/env bash
# Checkpoint and restart (checkpoint/step interval, cellfront --resume): a
# short, coarse detachment scene (10 times the default shear, half the
# microvilli: 60 steps to 0.3 ms, not detached by then) with a checkpoint every 4
# steps runs once uninterrupted; then again, killed with SIGKILL at a random
# step after the first checkpoint exists, and resumed. The resumed run must
# print the same report (bonds, ruptures, t_c) and a final state (velocity
# and pressure norms, marker sums) equal to 1e-10 relative, and leave the
# same cells.csv (no missing or repeated row) and the same steps and t_c in
# summary.json. The same on two ranks, resumed on two; and the two-rank
# checkpoint resumed on one rank (another partition: equal to the solver
# tolerance, 1e-6 here), from checkpoint.previous/ (as after a kill between
# the renames of a checkpoint). And on one rank with the matrix-free
# multigrid momentum preconditioner, which is reused across steps as the AMG
# is: the resumed run must print the same report to the last digit.
#   checkpoint_restart.sh CELLFRONT SOURCE_DIR
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cf_setup "$@"
cf_mpi_environment

# SCENE=3d (checkpoint_restart_3d.sh): the 3D detachment onset instead, a
# checkpoint every 8 of its 40 steps.
scene=${SCENE:-2d}
# A checkpoint every `every` steps; the kill comes 1 to `spread` steps after
# the first one (on two ranks after the second, so that a commit has moved
# a checkpoint into checkpoint.previous/ before the kill).
every=4 spread=36
[ "$scene" = 3d ] && every=8 spread=20
# FORCE=semi-implicit (checkpoint_restart_3d_semi_implicit.sh): the
# semi-implicit membrane force with the bonds' springs, whose last spread
# forces the checkpoint must carry.
prm() { # output-dir
  cf_checkpoint_scene "$scene" "$1" "$every"
  if [ "${FORCE:-explicit}" = semi-implicit ]; then
    cat << PRM
subsection front coupling
  set membrane force      = semi-implicit
  set semi-implicit bonds = true
end
PRM
  fi
}
matrix_free_prm() { # output-dir
  prm "$1"
  cat << PRM
subsection flow solver
  set momentum preconditioner = matrix-free multigrid
end
PRM
}
compare() { # label reference-output output tolerance
  local a b worst
  a=$(cf_report "$2")
  b=$(cf_report "$3")
  cf_check "$1: report lines" "$(grep -c . <<< "$a")" ">" 0
  cf_check "$1: report lines (the reference's: $(grep -c . <<< "$a"))" "$(grep -c . <<< "$b")" "==" "$(grep -c . <<< "$a")"
  # Word by word: numbers within the tolerance, everything else identical
  # (a word that differs otherwise makes the difference 1e300). The energy
  # balance's "relative mismatch" (E + W) / |E| is a difference of two
  # nearly equal numbers: a relative change tol of E and W moves it by
  # about tol in absolute terms, so it is compared absolutely.
  worst=$(paste -d'\n' <(tr ' ,' '\n\n' <<< "$a") <(tr ' ,' '\n\n' <<< "$b") \
    | awk '
      NR % 2 == 1 { x = $0; next }
      {
        y = $0
        after_mismatch = (previous == "mismatch"); previous = x
        if (x == y) next
        if (x ~ /^-?[0-9.]+([eE][-+]?[0-9]+)?$/ && y ~ /^-?[0-9.]+([eE][-+]?[0-9]+)?$/) {
          d = x - y; if (d < 0) d = -d
          s = x < 0 ? -x : x
          if (after_mismatch) s = 1
          if (s > 0 && d / s > worst) worst = d / s
          if (s == 0 && d > worst) worst = d
          next
        }
        print "words differ: \"" x "\" and \"" y "\"" > "/dev/stderr"; worst = 1e300
      }
      END { printf "%.3g\n", worst }')
  cf_check "$1: largest relative difference of the report" "$worst" "<=" "$4"
}
same_summary() { # label reference-dir dir
  local key
  for key in steps contact_time; do
    cf_check_is "$1: summary.json $key (the uninterrupted run's)" \
      "$(cf_json $key "$3/summary.json")" "$(cf_json $key "$2/summary.json")"
  done
}
# Start a run in the background, kill it with SIGKILL once a checkpoint
# exists and `extra` more steps have been written to cells.csv.
kill_after_checkpoint() { # output-dir extra command...
  local out=$1 extra=$2
  shift 2
  "$@" > "$out.log" 2>&1 &
  local pid=$!
  cf_track "$pid"
  cf_wait_for_rows "$out/checkpoint/state.bin" 0 "$pid" \
    || { cf_check_text "$out: a checkpoint before the run ended" "" .; return; }
  local rows0 rows
  rows0=$(wc -l < "$out/cells.csv")
  cf_wait_for_rows "$out/cells.csv" $((rows0 + extra)) "$pid" \
    || { cf_check_text "$out: killed before the run ended" "" .; return; }
  rows=$(wc -l < "$out/cells.csv")
  # The program itself (and, under mpirun, its ranks), by process id.
  local victims
  victims=$(pgrep -P "$pid" || true)
  kill -9 "$pid" $victims 2> /dev/null || true
  wait "$pid" 2> /dev/null || true
  echo "$out: killed after step $((rows - 3)) (the last complete checkpoint at step $(cat "$out/checkpoint/info.txt" "$out/checkpoint.previous/info.txt" 2> /dev/null | sed -n 's/^step //p' | head -1))"
}
# resume LABEL LOG COMMAND...: a resumed run ends with status 0.
resume() {
  local label=$1 log=$2 status=0
  shift 2
  "$@" > "$log" 2>&1 || status=$?
  cf_check "$label: exit status" "$status" "==" 0
  grep "^resumed" "$log" || true
}
same_cells() { # label reference-dir dir
  local difference
  difference=$(diff "$2/cells.csv" "$3/cells.csv" | grep -c '^[<>]' || true)
  cf_check "$1: rows of cells.csv that differ from the uninterrupted run's" "$difference" "==" 0
}

cd "$work"
# One rank.
prm "$work/A" > A.prm
prm "$work/B" > B.prm
"$exe" A.prm > A.out 2>&1
kill_after_checkpoint "$work/B" $((1 + RANDOM % spread)) "$exe" B.prm
resume "1 rank, resumed on 1" B.out "$exe" --resume "$work/B/checkpoint"
compare "1 rank, resumed on 1" A.out B.out 1e-10
same_cells "1 rank, resumed on 1" "$work/A" "$work/B"
same_summary "1 rank, resumed on 1" "$work/A" "$work/B"

# One rank, the matrix-free multigrid. Every checkpoint rebuilds its
# preconditioner in the uninterrupted run as the resumed run builds it anew;
# in between it is reused (fewer builds than operator setups), so the
# resumed steps repeat the uninterrupted ones only if the checkpoint resets
# the reuse.
matrix_free_prm "$work/M" > M.prm
matrix_free_prm "$work/N" > N.prm
"$exe" M.prm > M.out 2>&1
setups=$(sed -n 's/.* \([0-9]*\) matrix-free momentum operator setups.*/\1/p' M.out)
builds=$(sed -n 's/.* \([0-9]*\) multigrid builds.*/\1/p' M.out)
cf_check "matrix-free, uninterrupted: multigrid builds (fewer than the ${setups:-?} operator setups)" "$builds" "<" "${setups:-0}"
kill_after_checkpoint "$work/N" $((1 + RANDOM % spread)) "$exe" N.prm
resume "matrix-free, 1 rank, resumed on 1" N.out "$exe" --resume "$work/N/checkpoint"
compare "matrix-free, 1 rank, resumed on 1" M.out N.out 0
same_cells "matrix-free, 1 rank, resumed on 1" "$work/M" "$work/N"
same_summary "matrix-free, 1 rank, resumed on 1" "$work/M" "$work/N"

# Two ranks, resumed on two and on one.
prm "$work/A2" > A2.prm
prm "$work/B2" > B2.prm
prm "$work/C1" > C1.prm
"${cf_mpirun[@]}" -np 2 "$exe" A2.prm > A2.out 2>&1
kill_after_checkpoint "$work/B2" $((every + 1 + RANDOM % (spread - every))) "${cf_mpirun[@]}" -np 2 "$exe" B2.prm
cp -r "$work/B2" "$work/C1"
# As if killed between the two renames of a checkpoint's commit: the last
# complete checkpoint already renamed to checkpoint.previous/, checkpoint/
# not yet there; --resume must take checkpoint.previous/. Built from the
# last complete checkpoint, not by deleting checkpoint/: the kill may itself
# have landed inside a commit, after checkpoint.previous/ was removed and
# before checkpoint/ was renamed (then checkpoint/ is the only complete one),
# or between the renames (then this state is already there).
if [ -d "$work/C1/checkpoint" ]; then
  rm -rf "$work/C1/checkpoint.previous"
  mv "$work/C1/checkpoint" "$work/C1/checkpoint.previous"
fi
resume "2 ranks, resumed on 2" B2.out "${cf_mpirun[@]}" -np 2 "$exe" --resume "$work/B2/checkpoint"
compare "2 ranks, resumed on 2" A2.out B2.out 1e-10
same_cells "2 ranks, resumed on 2" "$work/A2" "$work/B2"
cf_check "2 ranks, resumed on 2: summary.json ranks" "$(cf_json ranks "$work/B2/summary.json")" "==" 2
resume "2 ranks, resumed on 1" C1.out "$exe" --resume "$work/C1/checkpoint" C1.prm
compare "2 ranks, resumed on 1" A2.out C1.out 1e-6
# For scale: the uninterrupted runs on one and on two ranks.
compare "1 rank and 2 ranks, uninterrupted" A.out A2.out 1e-6

echo "--- uninterrupted run (1 rank):"
cf_report A.out
cf_finish "checkpoint checks: OK"
