#!/usr/bin/env bash
# Capsule-in-shear validation (the source paper's Fig. 4):
#  1. Hookean law against Breyiannis & Pozrikidis (2000): runs
#     prm/validation/bp2000_G{0.04,0.125,0.4}.prm to kt = 7 and tabulates D at
#     t = 1..7 against doc/data/bp2000-capsule-shear-D.csv, with the relative
#     discrepancy at each t and the largest over t >= 1.
#  2. The paper's Eq. 12 (neo-Hookean) law in the same unbounded-flow setup,
#     against the boundary-integral reference doc/data/capsule_bim_D.csv
#     (tools/capsule_bim.cc, doc/capsule_bim.md).
# Two runs at a time, one core each; a run whose results are in the work
# folder already is not repeated (delete the folder to start afresh).
# Results: doc/capsule_shear.md.
#   benchmarks/capsule_shear_validation.sh [build-dir] [work-dir]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
exe=$(cd "${1:-$here/build}" && pwd)/cellfront
work=${2:-$here/results/capsule_shear_validation}
mkdir -p "$work"
work=$(cd "$work" && pwd)

run() { # label G law
  local label=$1 G=$2 law=$3
  [ -f "$work/$label.wall" ] && return
  rm -f "$work/$label.failed"
  cat > "$work/$label.prm" <<PRM
include $here/prm/validation/bp2000_G$G.prm
subsection cells
  set membrane law = $law
end
subsection simulation control
  set output interval   = 0
  set progress interval = 0
  set verbosity         = normal
  set output directory  = $work/$label
end
PRM
  local t0=$SECONDS
  (cd "$work" && DEAL_II_NUM_THREADS=1 "$exe" "$label.prm" > "$work/$label.log" 2>&1) \
    || echo "failed: $(grep -m1 error "$work/$label.log")" > "$work/$label.failed"
  echo $((SECONDS - t0)) > "$work/$label.wall"
}

# D and theta/pi of the membrane at t = 1..7 from cells.csv: "t,D,theta".
samples() {
  awk -F, '/^[0-9]/ && $4 == "membrane" {
    for (i = 1; i <= 7; ++i) if (!(i in D) && $1 >= i - 1e-9) { D[i] = $11; th[i] = $12 / 3.14159265358979 } }
    END { for (i = 1; i <= 7; ++i) print i "," D[i] "," th[i] }' "$1/cells.csv"
}

table() { # law reference-file reference-law-column-filter
  local law=$1 ref=$2 refname=$3
  echo "| G | quantity | t = 1 | 2 | 3 | 4 | 5 | 6 | 7 | largest abs(D - D_ref)/D_ref, t >= 1 | wall [s] | DoFs |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
  for G in 0.04 0.125 0.4; do
    local label=${law}_$G
    if [ -f "$work/$label.failed" ]; then echo "| $G | $(cat "$work/$label.failed") |"; continue; fi
    local dofs
    dofs=$(sed -nE 's/^Cycle 0: [0-9]+ cells, ([0-9]+) dofs.*/\1/p' "$work/$label.log")
    samples "$work/$label" > "$work/$label.samples"
    awk -F, -v G="$G" -v law="$refname" 'NR == FNR { if (/^#/ || $1 == "G" || $1 == "law") next
        if (law == "bp2000" && $1 + 0 == G + 0) ref[$2 + 0] = $3
        if (law != "bp2000" && $1 == law && $2 + 0 == G + 0) ref[$3 + 0] = $4
        next }
      { D[$1 + 0] = $2; th[$1 + 0] = $3 }
      END {
        line1 = "| " G " | D cellfront |"; line2 = "| | D " law " |"; line3 = "| | discrepancy |"; line4 = "| | theta/pi |"
        worst = 0
        for (i = 1; i <= 7; ++i) {
          line1 = line1 sprintf(" %.4f |", D[i]); line4 = line4 sprintf(" %.4f |", th[i])
          if (i in ref) { e = (D[i] - ref[i]) / ref[i]; line2 = line2 sprintf(" %.4f |", ref[i]); line3 = line3 sprintf(" %+.1f%% |", 100 * e)
                          if (e < 0) e = -e; if (e > worst) worst = e }
          else { line2 = line2 " - |"; line3 = line3 " - |" } }
        print line1 sprintf(" %.1f%% | WALL | DOFS |", 100 * worst); print line2 " | | |"; print line3 " | | |"; print line4 " | | |" }' \
      "$ref" "$work/$label.samples" | sed "s/WALL/$(cat "$work/$label.wall")/; s/DOFS/$dofs/"
  done
}

jobs=()
for law in Hookean neo-Hookean; do
  for G in 0.04 0.125 0.4; do
    run "${law}_$G" "$G" "$law" &
    jobs+=($!)
    if [ ${#jobs[@]} -ge 2 ]; then wait "${jobs[0]}"; jobs=("${jobs[@]:1}"); fi
  done
done
wait

echo "Hookean law against Breyiannis & Pozrikidis (2000), digitized (+-0.005):"
echo
table Hookean "$here/doc/data/bp2000-capsule-shear-D.csv" bp2000
echo
echo "Eq. 12 (neo-Hookean) law against the boundary-integral reference (tools/capsule_bim.cc):"
echo
table neo-Hookean "$here/doc/data/capsule_bim_D.csv" neo-hookean
