#!/usr/bin/env bash
# Cost of the momentum solve of the default detachment scene
# (prm/detachment.prm), shortened to its first millisecond, at a fixed time
# step: finest front-band level 3, 4, 5 (markers in proportion to 1/h: 96,
# 192, 384) at the scene's viscosity ratio 2 (cases L3 L4 L5, dt = 2 us,
# TIME_STEP_LEVELS: 4 us tangles the membrane at level 5), and
# cytoplasm/plasma viscosity ratios 1, 2, 16, 100 at level 4 (cases R1 R2
# R16 R100, dt = 4 us, TIME_STEP; plasma 0.8 mPa s). The scene's own time
# step is `auto`; a fixed one keeps the steps comparable between binaries.
# One run at a time, one thread.
#
#   benchmarks/momentum_solver.sh [cellfront binary (build/cellfront)] [case ...]
#
# Default: all seven cases. Prints one table row per run: DoFs at the end,
# steps, momentum iterations per step (mean and maximum over the progress
# lines, printed every step here; they count the last solve of a step, and
# "+fail" adds FAILED_TRY_ITERATIONS = 100, the iteration budget of a reused
# AMG, for every failed first try), AMG builds and how many of them followed
# a failed solve, the TimerOutput wall times of "solve momentum", "build
# momentum AMG" and "assemble momentum" (which contains the builds of
# assembly steps), user CPU and wall time of the process (/usr/bin/time),
# wall per DoF and step, and the cell's final D and theta/pi (runs that
# differ only in the solver must agree on them).
# EXTRA_PRM (a file) is appended to every run's parameter file, e.g. to set
# `subsection flow solver` options.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
exe=$(realpath "${1:-$here/build/cellfront}")
shift || true
cases=("$@")
[ ${#cases[@]} -gt 0 ] || cases=(L3 L4 L5 R1 R2 R16 R100)
failed_try=${FAILED_TRY_ITERATIONS:-100}
dt_levels=${TIME_STEP_LEVELS:-2e-6}
dt_ratios=${TIME_STEP:-4e-6}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
plasma=0.8e-3

run() { # label level markers cytoplasm-viscosity ratio dt
  local label=$1 level=$2 markers=$3 mu1=$4 ratio=$5 dt=$6
  {
    cat <<PRM
include $here/prm/detachment.prm
subsection mesh adaptation
  set maximum level = $level
end
subsection cells
  set number of markers   = $markers
  set cytoplasm viscosity = $mu1
end
subsection simulation control
  set time step         = $dt
  set end time          = 1e-3
  set output interval   = 0
  set progress interval = 1
  set output directory  = $work/$label
end
PRM
    [ -z "${EXTRA_PRM:-}" ] || cat "$EXTRA_PRM"
  } > "$work/$label.prm"
  local out
  out=$(cd "$work" && DEAL_II_NUM_THREADS=1 /usr/bin/time -f "TIME %U %e" \
        "$exe" "$label.prm" 2>&1) || {
    echo "| $label | $level | $ratio | $dt | run failed: $(grep -m1 "error" <<< "$out" | cut -c1-150) |"
    return
  }
  local cycle dofs steps builds retries
  cycle=$(grep -E "^Cycle 0: [0-9]+ steps" <<< "$out")
  steps=$(sed -E 's/^Cycle 0: ([0-9]+) steps.*/\1/' <<< "$cycle")
  dofs=$(sed -E 's/.* steps.*, ([0-9]+) dofs.*/\1/' <<< "$cycle")
  builds=$(sed -E 's/.* ([0-9]+) AMG builds.*/\1/' <<< "$cycle")
  retries=$(sed -E 's/.*AMG builds \(([0-9]+) after.*/\1/' <<< "$cycle")
  timer() { # section name -> seconds
    grep -E "^\| $1 +\|" <<< "$out" | awk -F'|' '{print $4}' \
      | sed -E 's/ //g; s/s$//' | awk '{print ($0 == "" ? 0 : $0)}'
  }
  local solve amg assemble user wall D theta
  solve=$(timer "solve momentum")
  amg=$(timer "build momentum AMG")
  assemble=$(timer "assemble momentum")
  read -r user wall < <(grep "^TIME" <<< "$out" | awk '{print $2, $3}')
  D=$(grep "^step" <<< "$out" | tail -1 | sed -E 's/.* D = ([0-9.e+-]+) .*/\1/')
  theta=$(grep -o "theta/pi = [0-9.e+-]*" <<< "$out" | tail -1 | awk '{print $3}')
  grep "^step" <<< "$out" | sed -E 's/.*iterations u\/p = ([0-9]+)\/.*/\1/' \
    | awk -v s="$steps" -v r="$retries" -v f="$failed_try" \
        -v l="$label" -v lv="$level" -v ra="$ratio" -v dt="$dt" -v d="$dofs" \
        -v b="$builds" -v so="$solve" -v am="$amg" -v as="$assemble" \
        -v u="$user" -v w="$wall" -v D="$D" -v th="$theta" '
      { sum += $1; if ($1 > max) max = $1; n++ }
      END {
        printf "| %s | %d | %g | %s | %d | %d | %.1f | %.1f | %d | %d | %d | %.2f | %.2f | %.2f | %.1f | %.1f | %.2f | %s | %s |\n",
          l, lv, ra, dt, d, s, sum / n, (sum + r * f) / n, max, b, r, so, am, as,
          u, w, w * 1e6 / (d * s), D, th
      }'
}

echo "| case | level | mu ratio | dt [s] | DoFs | steps | it/step | +fail | max it | AMG builds | after fail | solve mom. [s] | build AMG [s] | assemble mom. [s] | user [s] | wall [s] | wall/(DoF step) [us] | D | theta/pi |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
for c in "${cases[@]}"; do
  case $c in
    L3) run L3 3 96 1.6e-3 2 "$dt_levels" ;;
    L4) run L4 4 192 1.6e-3 2 "$dt_levels" ;;
    L5) run L5 5 384 1.6e-3 2 "$dt_levels" ;;
    R1) run R1 4 192 $plasma 1 "$dt_ratios" ;;
    R2) run R2 4 192 1.6e-3 2 "$dt_ratios" ;;
    R16) run R16 4 192 12.8e-3 16 "$dt_ratios" ;;
    R100) run R100 4 192 80e-3 100 "$dt_ratios" ;;
    *) echo "unknown case $c (L3 L4 L5 R1 R2 R16 R100)" >&2; exit 1 ;;
  esac
done
