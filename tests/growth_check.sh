#!/usr/bin/env bash
# A flow that grows without tangling a front: the default scene
# prm/detachment.prm with a membrane ten times stiffer (Eh = 25000 uN/m) and
# the cytoplasm as viscous as the plasma, at a fixed step of 4 us, far above
# what 'time step = auto' takes there. The semi-implicit membrane stays
# untangled for 13 steps while max |u_i|
# grows far beyond the inflow's centre velocity kH/4 = 19500 um/s. Two runs:
# - growth check/velocity factor = 1e6 (the check out of the way): the run
#   goes on until the markers tangle, and its last good state holds more
#   than 3 times 19500 um/s (what the check is for);
# - the default factor 3: the run stops with status 1 and a message naming
#   the growth and the scale (19500 um/s), after the retries at half the
#   step, with a last good state (flow-last-good) whose largest velocity is
#   finite, within 3 times the scale, and the one the message reports.
#   growth_check.sh CELLFRONT SOURCE_DIR
set -uo pipefail
source "$(dirname "$0")/lib.sh"
cf_setup "$@"
cf_mpi_environment
scale=19500

run() { # name factor
  mkdir -p "$work/$1"
  cat > "$work/$1/run.prm" << PRM
include $src/prm/detachment.prm
subsection cells
  set membrane stiffness  = 25000
  set cytoplasm viscosity = 0.8e-3
end
subsection growth check
  set velocity factor = $2
end
subsection simulation control
  set time step         = 4e-6
  set end time          = 0.3e-3
  set output interval   = 0
  set progress interval = 0
  set output directory  = $work/$1/output
end
PRM
  local status=0
  (cd "$work/$1" && cf_mpi_tmpdir "$work/$1/mpi" \
    && "$exe" run.prm > out.txt 2>&1) || status=$?
  echo "$status" > "$work/$1/status"
}

run off 1e6 &
run on 3
wait
for name in off on; do
  message=$(grep "^cellfront: error:" "$work/$name/out.txt" | cut -c1-400)
  last=$(grep -m1 "^The last good state" "$work/$name/out.txt")
  u_message=$(sed -n 's/.*max |u_i| = \([0-9.e+-]*\) um\/s).*/\1/p' <<< "$last")
  read -r u_file n_u nonfinite <<< "$(cf_vtu_stats "$work/$name/output/flow-last-good_00000.0.vtu" velocity_um_per_s)"
  echo "factor $name: ${message#cellfront: error: }"
  cf_check "factor $name: exit status" "$(cat "$work/$name/status")" "==" 1
  cf_check "factor $name: last good state: non-finite velocities" "${nonfinite:-}" "==" 0
  cf_check_relative "factor $name: last good state max |u_i| [um/s] (the message's)" "$u_file" "${u_message:-0}" 1e-5
  ratio=$(awk -v u="$u_file" -v s=$scale 'BEGIN { if (u != "") printf "%.3g", u / s }')
  if [ "$name" = off ]; then
    cf_check_text "factor off: the run ends at a tangled front" "$message" "crossed itself|folded"
    cf_check "factor off: last good max |u_i| / $scale um/s (the case shows growth)" "$ratio" ">" 3
  else
    cf_check_text "factor 3: the message names the growth and the scale" "$message" \
      "the flow grew without bound: max \|u_i\| = .* more than growth check/velocity factor = 3 times the scene's velocity scale $scale um/s"
    cf_check "factor 3: last good max |u_i| / $scale um/s" "$ratio" "<=" 3
  fi
done
cf_finish "growth checks: OK"
