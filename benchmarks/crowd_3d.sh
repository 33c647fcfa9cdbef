#!/usr/bin/env bash
# Cost of a 3D scene with many membranes (issue 11, "Markers"; doc/
# detachment_3d.md, "Cost"): six cells with nuclei (twelve membranes, 2562
# vertices each at the default 4 subdivisions) in the 3D detachment scene's
# Poiseuille channel, no adhesion, run for a few fixed steps on 1 and on 2
# ranks, one after the other (run it on an otherwise idle machine). Prints
# per run: ranks, DoFs, vertices, steps, wall time and wall per step, the
# parallel efficiency against one rank, the TimerOutput sections "fronts"
# (coupling weights, interpolation, indicator) and "membrane forces" (the
# per-element membrane work), and D12 of cell 0 at the end; then the largest
# difference between the two runs' cells at the end (cells.csv), relative to
# each column's largest value.
#   benchmarks/crowd_3d.sh [--build DIR] [--work DIR] [--subdivisions S]
#       [--steps N]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=$here/build work=$here/results/crowd_3d
subdivisions=4 steps=10
while [ $# -gt 0 ]; do
  case $1 in
    --build) build=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --subdivisions) subdivisions=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    *) echo "unknown option $1" >&2; exit 1 ;;
  esac
done
exe=$(cd "$build" && pwd)/cellfront
mkdir -p "$work"
work=$(cd "$work" && pwd)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

write_scene() {
  cat > "$1" <<PRM
# Six cells of radius 5 um with nuclei, three below and three above the
# channel's mid-plane, in prm/detachment_3d.prm's channel and plasma.
include $here/prm/detachment_3d.prm
subsection cells
  set shape                = sphere
  set centres              = 13, 13, 10; 32.5, 13, 10; 52, 13, 10; 13, 26, 29; 32.5, 26, 29; 52, 26, 29
  set radius               = 5
  set surface subdivisions = $subdivisions
  set nucleus              = true
end
subsection adhesion
  set ligand wall = none
end
subsection simulation control
  set time step             = 2e-6
  set end time              = $(awk -v n="$steps" 'BEGIN { print n * 2e-6 }')
  set stop after detachment = 0
  set output interval       = 0
  set progress interval     = 0
  set output directory      = $2
end
PRM
}

section() { grep -m1 "^| $1 " "$2" | awk -F'|' '{ gsub(/[ s]/, "", $4); print $4 }'; }
printf "%-5s %-8s %-8s %-6s %-8s %-10s %-10s %-10s %-12s %-10s\n" ranks dofs vertices steps wall[s] wall/step efficiency fronts[s] membrane[s] D12
one=""
for np in 1 2; do
  label=np$np-s$subdivisions-n$steps
  write_scene "$work/$label.prm" "$work/$label"
  (cd "$work" && mpirun -np $np "$exe" "$label.prm" > "$work/$label.log" 2>&1)
  line=$(grep -m1 "^Cycle 0: [0-9]* steps" "$work/$label.log")
  n=$(sed 's/^Cycle 0: \([0-9]*\) steps.*/\1/' <<< "$line")
  dofs=$(sed 's/.*), \([0-9]*\) dofs,.*/\1/' <<< "$line")
  wall=$(sed 's/.*wall time \([0-9.]*\) s.*/\1/' <<< "$line")
  fronts=$(section "fronts" "$work/$label.log")
  membrane=$(section "membrane forces" "$work/$label.log")
  vertices=$(awk -v s="$subdivisions" 'BEGIN { print 12 * (10 * 4 ^ s + 2) }')
  d12=$(awk -F, '/^#/ { next } !h { for (i = 1; i <= NF; ++i) c[$i] = i; h = 1; next } $c["cell"] == 0 { d = $c["D12"] } END { print d }' "$work/$label/cells.csv")
  [ -n "$one" ] || one=$wall
  awk -v np=$np -v d=$dofs -v v=$vertices -v n=$n -v w=$wall -v w1=$one -v f=$fronts -v m=$membrane -v D=$d12 \
    'BEGIN { printf "%-5d %-8d %-8d %-6d %-8.1f %-10.3f %-10.2f %-10.3g %-12.3g %-10.6g\n", np, d, v, n, w, w / n, w1 / (np * w), f, m, D }'
done
# The cells at the end (at the start, D12 ~ 1e-15 leaves theta undefined).
last() { (grep -v '^#' "$1" | head -1; tail -n 6 "$1"); }
paste -d'|' <(last "$work/np1-s$subdivisions-n$steps/cells.csv") <(last "$work/np2-s$subdivisions-n$steps/cells.csv") \
  | awk -F'|' '
    !h { k = split($1, names, ","); h = 1; next }
    { split($1, a, ","); split($2, b, ",")
      for (i = 1; i <= k; ++i) { d = a[i] - b[i]; d = d < 0 ? -d : d; s = a[i] < 0 ? -a[i] : a[i]
        if (d > diff[i]) diff[i] = d; if (s > scale[i]) scale[i] = s } }
    END { for (i = 1; i <= k; ++i) if (names[i] !~ /volume_change/ && scale[i] > 0 && diff[i] / scale[i] > worst) { worst = diff[i] / scale[i]; which = names[i] }
      printf "one rank against two: largest difference %.1e of its column (%s; the volume changes, at round-off, left out)\n", worst, which }'
