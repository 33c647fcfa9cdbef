#!/usr/bin/env bash
# The parameter sweep of the source paper's Figs. 6-8 (and of the adhesion
# model's own free parameters) from one base scene: every case is the base
# .prm plus a few changed values, the cases run two at a time (one core
# each), and their summary numbers (contact time t_c, bonds, deformation,
# cell velocity, cost) are collected into one table.
#
#   benchmarks/detachment_sweep.sh [-b BASE.prm] [-o OUT] [-j JOBS]
#                                  [-e END_TIME_S] [-c CASE_FILTER] [-d] [BUILD]
#
# Defaults: BASE = prm/detachment.prm, OUT = results/detachment_sweep,
# JOBS = 2, END_TIME = 6e-3 s, every case. Each case writes OUT/LABEL/
# (cells.csv, membrane-*.csv, log); the table goes to OUT/summary.csv and
# OUT/summary.md, and tools/plot_detachment.py (with Debian's
# python3-matplotlib and python3-h5py) draws the figures into OUT/figures.
# -d also copies the table and the figures into doc/ (detachment_sweep.csv,
# figures/), as doc/detachment.md shows them.
#
# A case is "LABEL key=value ..."; keys: tau (wall shear stress [Pa]),
# Eh [uN/m], mu1, mu2 (viscosities over mu0; mu2 adds a nucleus), Hc (channel
# height over R), ramp (flow acceleration: the inflow rises from 0 to full
# over this time [s]; 0, the default: full inflow from t = 0), N
# (microvilli), d (depth spacing [um]), dt [s], T (end time [s], default
# END_TIME).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
base=$here/prm/detachment.prm
out=$here/results/detachment_sweep
jobs=2
end=6e-3
filter=.
document=no
# The base scene's microvillus count and depth spacing, for the table's
# columns of the cases that do not change them (the calibrated defaults of
# prm/detachment.prm; set these when the base is another scene).
default_N=${DEFAULT_N:-100}
default_d=${DEFAULT_D:-11}
# Steps between field and membrane-profile outputs: with `time step = auto`
# they fall at step counts, not times; Fig. 7d needs a profile near 1 ms, so
# its cases are run with OUTPUT_INTERVAL=10 (doc/detachment.md).
output_interval=${OUTPUT_INTERVAL:-250}
while getopts "b:o:j:e:c:d" opt; do
  case $opt in
    b) base=$(realpath "$OPTARG") ;;
    o) out=$OPTARG ;;
    j) jobs=$OPTARG ;;
    e) end=$OPTARG ;;
    c) filter=$OPTARG ;;
    d) document=yes ;;
    *) exit 2 ;;
  esac
done
shift $((OPTIND - 1))
exe=$(cd "${1:-$here/build}" && pwd)/cellfront
mkdir -p "$out"
out=$(cd "$out" && pwd)

# The paper's cases (Figs. 6a, 6d, 7a, 8a) and the adhesion model's free
# parameters (microvillus count N, depth spacing d).
cases() {
  for tau in 0.4 0.8 1.6 2.4 3.2; do
    echo "tau${tau} tau=$tau"
    echo "tau${tau}_ramped tau=$tau ramp=1e-3"
  done
  echo "Eh25 Eh=25"
  echo "Eh2500 Eh=2500"
  echo "mu1-1-1 mu1=1"
  echo "mu2-1-1 mu1=1 mu2=2"
  echo "mu8-4-1 mu1=4 mu2=8"
  echo "mu16-4-1 mu1=4 mu2=16"
  for Hc in 3 4 6 9 12; do echo "Hc${Hc}R_tau1.0 tau=1.0 Hc=$Hc T=12e-3"; done
  for N in 30 120; do echo "N$N N=$N"; done
  for d in 2.5 10 20; do echo "d$d d=$d"; done
}

run_case() { # LABEL key=value ...
  local label=${1:?a case needs a label}
  shift
  local tau=1.6 Eh=250 mu1=2 mu2= Hc=6 ramp=0 N= d= dt= T=$end
  for kv in "$@"; do local "${kv?}"; done
  local R=6.5 mu0=0.8e-3
  local k height
  k=$(awk -v t="$tau" -v m="$mu0" 'BEGIN{printf "%.10g", t/m}')
  height=$(awk -v h="$Hc" -v r="$R" 'BEGIN{printf "%.10g", h*r}')
  local dir=$out/$label
  mkdir -p "$dir"
  {
    echo "include $base"
    echo "subsection units"
    echo "  set shear rate = $k"
    echo "end"
    echo "subsection mesh"
    echo "  set channel height = $height"
    echo "end"
    echo "subsection cells"
    echo "  set membrane stiffness  = $Eh"
    echo "  set cytoplasm viscosity = $(awk -v a="$mu1" -v m="$mu0" 'BEGIN{printf "%.10g", a*m}')"
    if [ -n "$mu2" ]; then
      echo "  set nucleus           = true"
      echo "  set nucleus density   = 1080"
      echo "  set nucleus viscosity = $(awk -v a="$mu2" -v m="$mu0" 'BEGIN{printf "%.10g", a*m}')"
    fi
    echo "end"
    echo "subsection boundary conditions"
    echo "  set inflow ramp time = $ramp"
    echo "end"
    echo "subsection adhesion"
    [ -n "$N" ] && echo "  set number of microvilli = $N"
    [ -n "$d" ] && echo "  set depth spacing = $d"
    echo "end"
    echo "subsection simulation control"
    [ -n "$dt" ] && echo "  set time step = $dt"
    echo "  set end time              = $T"
    echo "  set stop after detachment = 0.25e-3"
    echo "  set progress interval     = 500"
    echo "  set output interval       = $output_interval"
    echo "  set output directory      = $dir"
    echo "end"
  } > "$dir/case.prm"
  local t0=$SECONDS
  local status=ok
  (cd "$dir" && OMP_NUM_THREADS=1 DEAL_II_NUM_THREADS=1 "$exe" case.prm > log 2>&1) || status=failed
  echo "wall $((SECONDS - t0)) $status" > "$dir/wall"
  echo "$label: $status ($((SECONDS - t0)) s)"
}
export -f run_case
export out base end exe output_interval

cases | { grep -E -- "$filter" || true; } | xargs -r -P "$jobs" -L 1 bash -c 'run_case "$@"' _

# Collect: one row per case that has run (also in earlier calls with
# another filter), in the order of the case list.
{
  echo "case,tau_w_Pa,Eh_uN_m,mu2:mu1:mu0,Hc_R,ramp_ms,N_mv,depth_um,end_ms,detached,t_c_ms,bonded_start,bonds_start,ruptures,formed,D_max,u_c_mean_um_s,steps,dofs,wall_s"
  cases | while read -r label rest; do
    dir=$out/$label
    [ -f "$dir/log" ] || continue
    tau=1.6 Eh=250 mu1=2 mu2= Hc=6 ramp=0 N=$default_N d=$default_d
    for kv in $rest; do case ${kv%%=*} in dt | T) ;; *) eval "$kv" ;; esac; done
    log=$dir/log
    tc=$(grep -o "t_c = [0-9.e+-]* \[1/k\] = [0-9.e+-]* ms" "$log" | awk '{print $6}' || true)
    detached=$([ -n "$tc" ] && echo yes || echo no)
    start=$(grep -m1 "bonded microvilli at the start" "$log" | sed -E 's/cell 0: ([0-9]+) bonded .*, ([0-9]+) bonds/\1,\2/' || echo ",")
    ends=$(grep -m1 "clusters formed after the start" "$log" | sed -E 's/.*end; ([0-9]+) clusters formed after the start, ([0-9]+) broken.*/\2,\1/' || echo ",")
    steps=$(grep -E "^Cycle 0: [0-9]+ steps" "$log" | sed -E 's/^Cycle 0: ([0-9]+) steps[^,]*, ([0-9]+) dofs.*/\1,\2/' || echo ",")
    if grep -q "error" "$log"; then steps="failed,"; fi
    shape=$(awk -F, '/^[0-9]/ && $4 == "membrane" { if ($11 > D) D = $11; u += $9; n++ }
                     END { printf "%.3f,%.0f", D, n ? u / n : 0 }' "$dir/cells.csv" 2>/dev/null || echo ",")
    wall=$(awk '{print $2}' "$dir/wall" 2>/dev/null || echo "")
    end_ms=$(awk -F= '/set end time/ {printf "%g", $2 * 1e3}' "$dir/case.prm")
    mus=$([ -n "$mu2" ] && echo "$mu2:$mu1:1" || echo "-:$mu1:1")
    echo "$label,$tau,$Eh,$mus,$Hc,$(awk -v r="$ramp" 'BEGIN{print r*1e3}'),$N,$d,$end_ms,$detached,${tc:-},$start,$ends,$shape,$steps,$wall"
  done
} > "$out/summary.csv"

{
  echo "| case | tau_w [Pa] | Eh [uN/m] | mu2:mu1:mu0 | Hc/R | inflow ramp [ms] | N_mv | d [um] | t_c [ms] | bonded at start | ruptures | re-formed | D_max | mean u_c [um/s] | steps | DoFs | wall [s] |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
  tail -n +2 "$out/summary.csv" | awk -F, '{
    tc = $10 == "yes" ? $11 : sprintf("> %s (attached)", $9)
    printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n",
      $1, $2, $3, $4, $5, $6, $7, $8, tc, $12, $14, $15, $16, $17, $18, $19, $20 }'
} > "$out/summary.md"
cat "$out/summary.md"

if /usr/bin/python3 -c "import matplotlib, h5py" 2> /dev/null; then
  /usr/bin/python3 "$here/tools/plot_detachment.py" "$out" "$out/figures"
  if [ "$document" = yes ]; then
    cp "$out/summary.csv" "$here/doc/detachment_sweep.csv"
    cp "$out"/figures/*.png "$here/doc/figures/"
  fi
else
  echo "no figures: apt-get install python3-matplotlib python3-h5py"
fi
