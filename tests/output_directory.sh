#!/bin/bash
# The output directory policy (README.md, "Output directory"): a run first
# removes the files that this program writes which an earlier run left in
# its output directory, says so in one line, and keeps every other file.
# And a write failure during the run (the directory removed) stops it with
# a message naming the file and the cause and a nonzero exit status.
exe=$1
src=$2
work=$(mktemp -d)
trap 'kill $pid 2>/dev/null; rm -rf "$work"' EXIT
fail() { echo "FAILED: $*"; exit 1; }

# 1. Clearing: a short Couette run (no cells, no output files of its own).
mkdir -p "$work/out"
stale="flow.pvd flow_00007.pvtu flow_00007.0003.vtu flow-last-good_00000.pvtu
       cells.csv membrane-00012.csv fronts.h5 fronts.pvd fronts-00003.vtp"
kept="notes.txt other_00001.vtu other.pvd flow.txt cells.csv.bak"
for f in $stale $kept; do echo old > "$work/out/$f"; done
cat > "$work/clear.prm" <<PRM
include $src/prm/verification/couette.prm
subsection simulation control
  set end time               = 0.02
  set steady state tolerance = 0
  set output directory       = out
  set output name            = flow
  set output interval        = 1000
  set verbosity              = normal
end
subsection convergence study
  set compute errors = false
end
PRM
out=$(cd "$work" && "$exe" clear.prm 2>&1) || fail "the short run failed: $out"
line=$(grep "^Output directory" <<< "$out")
echo "$line"
grep -q "^Output directory out: removed 9 files of an earlier run" <<< "$line" \
  || fail "no line saying that 9 files were removed"
# (The run writes flow.pvd and flow_0000N anew.)
for f in $stale; do
  [ -e "$work/out/$f" ] && grep -qx old "$work/out/$f" && fail "$f was not removed"
done
for f in $kept; do grep -qx old "$work/out/$f" || fail "$f was removed"; done
echo "clearing: OK"

# 2. The output directory removed during a run with cells: cells.csv gets a
# row every step, and the next one finds it gone.
cat > "$work/removed.prm" <<PRM
include $src/prm/validation/capsule_shear.prm
subsection mesh adaptation
  set maximum level = 3
end
subsection simulation control
  set time step         = 2e-3
  set end time          = 100
  set output interval   = 0
  set progress interval = 0
  set verbosity         = quiet
  set output directory  = doomed
end
PRM
(cd "$work" && exec "$exe" removed.prm > "$work/removed.log" 2>&1) &
pid=$!
for i in $(seq 1 600); do
  [ -f "$work/doomed/cells.csv" ] && [ "$(wc -l < "$work/doomed/cells.csv")" -ge 5 ] && break
  sleep 0.1
done
rm -rf "$work/doomed"
for i in $(seq 1 300); do kill -0 $pid 2>/dev/null || break; sleep 0.1; done
kill -0 $pid 2>/dev/null && fail "still running 30 s after its directory was removed"
wait $pid
status=$?
message=$(grep "^cellfront: error:" "$work/removed.log")
echo "status $status: $message"
[ $status -ne 0 ] && [ $status -lt 128 ] || fail "exit status $status"
grep -q "cannot write 'doomed/cells.csv' (the file (or its directory) was removed during the run)" <<< "$message" \
  || fail "the message does not name the file and the cause"
echo "write failure: OK"
echo "output directory checks: OK"
