#!/usr/bin/env bash
# Where the old capsule scene's D excess came from (issue "Capsule
# validation", item 4): the Eq. 12 (neo-Hookean) capsule at G = 0.125 of
# prm/validation/capsule_shear.prm (10R x 10R box, Re = 0.1), run to kt = 4
# with one change at a time: area correction off, mesh level 5, box 20R and
# 40R, Re = 0.01 and 0.001. Prints D at kt = 1..4 and the area change at the
# end; the boundary-integral reference (unbounded Stokes flow) is in
# doc/data/capsule_bim_D.csv. Two runs at a time. Results: doc/capsule_shear.md.
#   benchmarks/capsule_excess_study.sh [build-dir]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
exe=$(cd "${1:-$here/build}" && pwd)/cellfront
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

box() { # side: an L x L box, walls at -L/2 and +L/2, capsule in the middle
  local L=$1 h
  h=$(awk -v l="$L" 'BEGIN{print l / 2}')
  cat <<PRM
subsection mesh
  set channel height            = $L
  set channel length            = $L
  set initial global refinement = 0
end
subsection mesh adaptation
  set minimum level = 0
end
subsection cells
  set centres = $h, $h
end
subsection boundary conditions
  subsection bottom
    subsection velocity
      set Function expression = -$h; 0
    end
  end
  subsection top
    subsection velocity
      set Function expression = $h; 0
    end
  end
end
subsection initial conditions
  subsection velocity
    set Function expression = y - $h; 0
  end
end
PRM
}
reynolds() { # Re
  printf 'subsection material\n  set density = %s\nend\nsubsection cells\n  set cytoplasm density = %s\nend\n' "$1" "$1"
}

key() { tr -c 'A-Za-z0-9.\n' '_' <<< "$1"; }

run() { # label, then the overrides on stdin
  local label=$1 k
  k=$(key "$1")
  { echo "include $here/prm/validation/capsule_shear.prm"; cat
    printf 'subsection simulation control\n  set end time = 4\n  set output interval = 0\n  set progress interval = 0\n  set verbosity = normal\n  set output directory = %s\nend\n' "$work/$k"
  } > "$work/$k.prm"
  local t0=$SECONDS
  (cd "$work" && DEAL_II_NUM_THREADS=1 "$exe" "$k.prm" > "$work/$k.log" 2>&1) || { echo "| $label | failed |" > "$work/$k.row"; return; }
  awk -F, -v label="$label" -v wall=$((SECONDS - t0)) '/^[0-9]/ && $4 == "membrane" {
      for (i = 1; i <= 4; ++i) if (!(i in D) && $1 >= i - 1e-9) D[i] = $11; area = $6 }
    END { printf "| %s |", label; for (i = 1; i <= 4; ++i) printf " %.4f |", D[i]; printf " %.1e | %s |\n", area, wall }' \
    "$work/$k/cells.csv" > "$work/$k.row"
}

cases=(
  "old scene, no area correction|printf 'subsection front coupling\n  set conserve area = false\nend\n'"
  "old scene|true"
  "level 5|printf 'subsection mesh adaptation\n  set maximum level = 5\nend\n'"
  "Re 0.01|reynolds 0.01"
  "length 20R, height 10R|printf 'subsection mesh\n  set channel length = 20\nend\nsubsection cells\n  set centres = 10, 5\nend\n'"
  "box 20R|box 20"
  "box 20R, Re 0.01|box 20; reynolds 0.01"
  "box 20R, Re 0.001|box 20; reynolds 0.001"
  "box 40R, Re 0.01|box 40; reynolds 0.01"
  "box 40R, Re 0.001|box 40; reynolds 0.001"
)
pids=()
for i in "${!cases[@]}"; do
  label=${cases[$i]%%|*}
  (eval "${cases[$i]#*|}") | run "$label" &
  pids+=($!)
  if [ ${#pids[@]} -ge 2 ]; then wait "${pids[0]}"; pids=("${pids[@]:1}"); fi
done
wait
echo "| run | D(kt = 1) | D(2) | D(3) | D(4) | area change at kt = 4 | wall [s] |"
echo "|---|---|---|---|---|---|---|"
for i in "${!cases[@]}"; do cat "$work/$(key "${cases[$i]%%|*}").row"; done
awk -F, '!/^#/ && $1 == "neo-hookean" && $2 + 0 == 0.125 && ($3 == 1 || $3 == 2 || $3 == 3 || $3 == 4) { D[$3] = $4 }
  END { printf "| boundary integrals, unbounded Stokes flow |"; for (i = 1; i <= 4; ++i) printf " %.4f |", D[i]; print " - | - |" }' \
  "$here/doc/data/capsule_bim_D.csv"
