# Sourced by the 3D detachment benchmarks: write_3d_scene FILE LEVEL
# SUBDIVISIONS END_TIME OUTPUT_DIRECTORY [COARSE_CELL_SIZE] writes a .prm
# that runs prm/detachment_3d.prm ($here) with finest level LEVEL, SUBDIVISIONS
# of the membrane and, if given, the coarse cell size [um], to END_TIME [s],
# writing no fields.
write_3d_scene() {
  local coarse=""
  [ $# -lt 6 ] || coarse=$'subsection mesh\n  set coarse cell size = '"$6"$'\nend'
  cat > "$1" <<PRM
include $here/prm/detachment_3d.prm
$coarse
subsection mesh adaptation
  set maximum level = $2
end
subsection cells
  set surface subdivisions = $3
end
subsection simulation control
  set end time          = $4
  set output interval   = 0
  set progress interval = 0
  set output directory  = $5
end
PRM
}
