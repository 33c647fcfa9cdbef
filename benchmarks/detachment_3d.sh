#!/usr/bin/env bash
# Cost of the 3D detachment scene (issue 11; doc/detachment_3d.md): runs
# prm/detachment_3d.prm for a short time on 1 and on 2 ranks, one after the
# other (run it on an otherwise idle machine), and prints per run: ranks,
# finest level, surface subdivisions, DoFs at the end, steps, wall time, wall
# per step, the parallel efficiency against one rank, and the results the
# two must share (D12 at the end and the largest cluster force, from
# cells.csv): their difference is the error the parallel run adds.
#   benchmarks/detachment_3d.sh [--build DIR] [--work DIR] [--level L]
#       [--subdivisions S] [--end-time T (s)]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=$here/build work=$here/results/detachment_3d
level=2 subdivisions=3 end_time=0.1e-3
while [ $# -gt 0 ]; do
  case $1 in
    --build) build=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --level) level=$2; shift 2 ;;
    --subdivisions) subdivisions=$2; shift 2 ;;
    --end-time) end_time=$2; shift 2 ;;
    *) echo "unknown option $1" >&2; exit 1 ;;
  esac
done
exe=$(cd "$build" && pwd)/cellfront
mkdir -p "$work"
work=$(cd "$work" && pwd)
source "$here/benchmarks/detachment_3d_scene.sh"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

printf "%-5s %-5s %-4s %-8s %-6s %-9s %-10s %-10s %-8s %-12s\n" ranks level s dofs steps wall[s] wall/step efficiency D12 max_force[pN]
one=""
for np in 1 2; do
  label=np$np-L$level-s$subdivisions-t$end_time
  write_3d_scene "$work/$label.prm" "$level" "$subdivisions" "$end_time" "$work/$label"
  (cd "$work" && mpirun -np $np "$exe" "$label.prm" > "$work/$label.log" 2>&1)
  line=$(grep -m1 "^Cycle 0: [0-9]* steps" "$work/$label.log")
  steps=$(sed 's/^Cycle 0: \([0-9]*\) steps.*/\1/' <<< "$line")
  dofs=$(sed 's/.*), \([0-9]*\) dofs,.*/\1/' <<< "$line")
  wall=$(sed 's/.*wall time \([0-9.]*\) s.*/\1/' <<< "$line")
  last=$(tail -1 "$work/$label/cells.csv")
  header=$(grep -v '^#' "$work/$label/cells.csv" | head -1)
  col() { awk -F, -v h="$header" -v n="$1" 'BEGIN { split(h, a, ","); for (i in a) if (a[i] == n) c = i } { print $c }' <<< "$last"; }
  d12=$(col D12)
  force=$(col max_bond_force)
  [ -n "$one" ] || one=$wall
  awk -v np=$np -v l=$level -v s=$subdivisions -v d=$dofs -v n=$steps -v w=$wall -v w1=$one -v D=$d12 -v F=$force \
    'BEGIN { printf "%-5d %-5d %-4d %-8d %-6d %-9.1f %-10.3f %-10.2f %-8.5f %-12.4f\n", np, l, s, d, n, w, w / n, w1 / (np * w), D, F }'
done
