#!/usr/bin/env bash
# Work against precision for the capsule validation (Hookean law, G = 0.4):
#  (a) coupling: regularized delta against point evaluation, front-band mesh
#      at finest levels 3, 4, 5, in the setup of prm/validation/bp2000_G0.4.prm
#      (40R box, Re = 1e-3), error of D at kt = 3 against the boundary-integral
#      reference of doc/data/capsule_bim_D.csv (unbounded Stokes flow);
#  (b) mesh: front band against uniform refinement at the same finest cell,
#      in the 10R x 10R box of prm/validation/capsule_shear.prm (uniform
#      meshes of the 40R box are out of reach here), error of D at kt = 2
#      against the finest front-band run of that box (point evaluation,
#      level 5).
# Prints one table row per run (wall time, DoFs, steps, D, error) and writes
# doc/data/capsule_work_precision.csv; tools/plot_work_precision.py plots it.
# Two runs at a time, one core each; runs already in the work folder are not
# repeated (delete it to start afresh).
#   benchmarks/capsule_work_precision.sh [build-dir] [work-dir]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
exe=$(cd "${1:-$here/build}" && pwd)/cellfront
work=${2:-$here/results/capsule_work_precision}
mkdir -p "$work"
work=$(cd "$work" && pwd)

run() { # label scene end method mesh level
  local label=$1 scene=$2 end=$3 method=$4 mesh=$5 level=$6
  [ -s "$work/$label.row" ] && ! grep -q failed "$work/$label.row" && return
  local adapt
  if [ "$mesh" = band ]; then
    adapt="subsection mesh adaptation
  set maximum level = $level
end"
  else
    adapt="subsection mesh adaptation
  set type = none
end
subsection mesh
  set coarse cell size          = 1
  set initial global refinement = $level
end"
  fi
  cat > "$work/$label.prm" <<PRM
include $here/prm/validation/$scene
subsection cells
  set membrane law       = Hookean
  set membrane stiffness = 2.5
end
subsection front coupling
  set method = $method
end
$adapt
subsection simulation control
  set time step         = 4e-3
  set end time          = $end
  set output interval   = 0
  set progress interval = 0
  set verbosity         = normal
  set output directory  = $work/$label
end
PRM
  local t0
  t0=$(date +%s.%N)
  (cd "$work" && DEAL_II_NUM_THREADS=1 "$exe" "$label.prm" > "$work/$label.log" 2>&1) || { echo "$label failed" > "$work/$label.row"; return; }
  local wall dofs steps
  wall=$(echo "$(date +%s.%N) - $t0" | bc)
  dofs=$(sed -nE 's/^Cycle 0: ([0-9]+) steps, ([0-9]+) dofs.*/\2/p' "$work/$label.log")
  steps=$(sed -nE 's/^Cycle 0: ([0-9]+) steps, .*/\1/p' "$work/$label.log")
  awk -F, -v end="$end" '/^[0-9]/ && $4 == "membrane" && !done && $1 >= end - 1e-9 { printf "%.6f\n", $11; done = 1 }' \
    "$work/$label/cells.csv" > "$work/$label.D"
  printf '%s,%s,%s,%s,%.1f,%s,%s,%s\n' "$label" "$method" "$mesh" "$level" "$wall" "$dofs" "$steps" "$(cat "$work/$label.D")" > "$work/$label.row"
}

cases=()
for method in "regularized delta" "point evaluation"; do
  for level in 3 4 5; do
    cases+=("a_${method// /_}_band$level|bp2000_G0.4.prm|3|$method|band|$level")
  done
done
cases+=("b_reference|capsule_shear.prm|2|point evaluation|band|5")
for level in 3 4; do cases+=("b_band$level|capsule_shear.prm|2|regularized delta|band|$level"); done
for level in 2 3; do cases+=("b_uniform$level|capsule_shear.prm|2|regularized delta|uniform|$level"); done

pids=()
for c in "${cases[@]}"; do
  IFS='|' read -r label scene end method mesh level <<< "$c"
  run "$label" "$scene" "$end" "$method" "$mesh" "$level" &
  pids+=($!)
  if [ ${#pids[@]} -ge 2 ]; then wait "${pids[0]}"; pids=("${pids[@]:1}"); fi
done
wait

bim=$(awk -F, '!/^#/ && $1 == "hookean" && $2 + 0 == 0.4 && $3 + 0 == 3 { print $4 }' "$here/doc/data/capsule_bim_D.csv")
ref=$(cut -d, -f8 "$work/b_reference.row")
out=$here/doc/data/capsule_work_precision.csv
{
  echo "# benchmarks/capsule_work_precision.sh, $(date -u +%Y-%m-%d), $(nproc) cores, one per run; (a) error against D_BIM(kt=3) = $bim, (b) against D(kt=2) = $ref of b_reference"
  echo "study,run,method,mesh,level,wall_s,dofs,steps,D,error"
  for c in "${cases[@]}"; do
    IFS='|' read -r label _ <<< "$c"
    [ "$label" = b_reference ] && continue
    awk -F, -v bim="$bim" -v ref="$ref" '{ r = substr($1, 1, 1) == "a" ? bim : ref; e = $8 - r; if (e < 0) e = -e
      printf "%s,%s,%s,%s,%s,%s,%s,%s,%s,%.2e\n", substr($1, 1, 1), $1, $2, $3, $4, $5, $6, $7, $8, e }' "$work/$label.row"
  done
} > "$out"
echo "| study | run | method | mesh | finest level | wall [s] | DoFs | steps | D | abs error |"
echo "|---|---|---|---|---|---|---|---|---|---|"
tail -n +3 "$out" | awk -F, '{ printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $6, $7, $8, $9, $10 }'
