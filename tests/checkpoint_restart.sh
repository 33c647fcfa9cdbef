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
# the renames of a checkpoint). The scenes' momentum preconditioner, the
# matrix-free multigrid, is reused across steps: a resumed run on the same
# ranks must print the same report to the last digit. In 2D also on one rank
# with AMG on the assembled matrix, the other path, reused in the same way.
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
amg_prm() { # output-dir
  prm "$1"
  cat << PRM
subsection flow solver
  set momentum preconditioner = AMG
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

# one_rank_restart LABEL PRM-FUNCTION RUN RESUMED BUILDS COUNT: on one rank,
# the run RUN uninterrupted and RESUMED killed and resumed, their reports
# identical. Every checkpoint rebuilds the preconditioner in the
# uninterrupted run as the resumed run builds it anew; in between it is
# reused (the report's BUILDS fewer than its COUNT), so the resumed steps
# repeat the uninterrupted ones only if the checkpoint resets the reuse.
one_rank_restart() {
  local label=$1 make_prm=$2 run=$3 resumed=$4 builds_name=$5 count_name=$6
  local builds count
  "$make_prm" "$work/$run" > "$run.prm"
  "$make_prm" "$work/$resumed" > "$resumed.prm"
  "$exe" "$run.prm" > "$run.out" 2>&1
  # Both from the run's summary line ("Cycle 0: N steps ...").
  count=$(grep "^Cycle 0: " "$run.out" | sed -n "s/.* \([0-9]*\) $count_name.*/\1/p" | head -1)
  builds=$(grep "^Cycle 0: " "$run.out" | sed -n "s/.* \([0-9]*\) $builds_name.*/\1/p" | head -1)
  cf_check "$label, uninterrupted: $builds_name (fewer than the ${count:-?} $count_name)" "$builds" "<" "${count:-0}"
  kill_after_checkpoint "$work/$resumed" $((1 + RANDOM % spread)) "$exe" "$resumed.prm"
  resume "$label, resumed on 1" "$resumed.out" "$exe" --resume "$work/$resumed/checkpoint"
  compare "$label, resumed on 1" "$run.out" "$resumed.out" 0
  same_cells "$label, resumed on 1" "$work/$run" "$work/$resumed"
  same_summary "$label, resumed on 1" "$work/$run" "$work/$resumed"
}

cd "$work"
one_rank_restart "1 rank" prm A B "multigrid builds" "matrix-free momentum operator setups"
# AMG in 2D only: the 3D scenes differ from the 2D ones in the fronts, not
# in how the AMG is kept.
if [ "$scene" = 2d ]; then
  one_rank_restart "AMG, 1 rank" amg_prm M N "AMG builds" "steps"
fi

# Two ranks, resumed on two and on one.
prm "$work/A2" > A2.prm
prm "$work/B2" > B2.prm
prm "$work/C1" > C1.prm
"${cf_mpirun[@]}" -np 2 "$exe" A2.prm > A2.out 2>&1
if [ "$scene" = 3d ]; then
  # scene_3d.prm weighs a cell in the kernel's support of the membrane
  # twice: the rank with fewer cells holds more of those, and both ranks the
  # same weight, to about a cell's.
  read -r owned_min owned_max front_min front_max <<< "$(sed -n 's/^Per rank: owned cells min \([0-9]*\), mean [0-9.]*, max \([0-9]*\);.* front min \([0-9]*\), mean [0-9.]*, max \([0-9]*\)$/\1 \2 \3 \4/p' A2.out)"
  cf_check "2 ranks, weighted partition: owned cells max - min" "$((${owned_max:-0} - ${owned_min:-0}))" ">" 0
  imbalance=$(awk -v a="${owned_min:-0}" -v b="${owned_max:-0}" -v c="${front_min:-0}" -v d="${front_max:-0}" \
    'BEGIN { x = a + d; y = b + c; if (x + y == 0) { print 1; exit } printf "%.3g\n", (x > y ? x - y : y - x) / ((x + y) / 2) }')
  cf_check "2 ranks, weighted partition: relative difference of the ranks' weights (cells + front cells; $owned_min + $front_max and $owned_max + $front_min)" "$imbalance" "<=" 0.02
fi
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
