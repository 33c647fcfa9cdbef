#!/bin/bash
# benchmarks/wall_clearance.py, which reads how close a 3D run's membranes
# come to the floor (doc/detachment_3d.md, "The membrane and the wall").
# 1. A two-step 3D run with a membrane file every step: at t = 0 the lowest
#    vertex lies on the cell's flat contact face, at the scene's `flat
#    height` 0.6 um, exactly; no vertex is below the floor.
# 2. A membrane file made by hand, with one bonded vertex at y = -0.25: the
#    script must report it below the floor, bonded, as the run's lowest.
source "$(dirname "$0")/lib.sh"
cf_setup "$@"
clearance="/usr/bin/python3 $src/benchmarks/wall_clearance.py"

cf_scene run tests/output_directory_3d.prm << PRM
subsection simulation control
  set time step       = 2.5e-6
  set end time        = 5e-6
  set output interval = 1
end
PRM
status=0
cf_run run > /dev/null || status=$?
cf_check "the two-step 3D run: exit status" "$status" "==" 0
report=$($clearance "$work/output")
echo "$report"
first=$(awk 'NR == 2 { print $2 }' <<< "$report")
cf_check "y_min at t = 0 against the flat height 0.6 um: |difference|" \
  "$(awk -v y="$first" 'BEGIN { d = y - 0.6; printf "%.1e\n", d < 0 ? -d : d }')" "<=" 1e-4
cf_check "vertices below the floor, largest over the files" \
  "$(awk 'NR > 1 && NF == 5 { if ($4 > m) m = $4 } END { print m + 0 }' <<< "$report")" "==" 0
cf_check "membrane files read" \
  "$(sed -nE 's/.*\(([0-9]+) files\)$/\1/p' <<< "$report")" "==" 3

mkdir -p "$work/made"
cat > "$work/made/membranes.pvd" << 'PVD'
<?xml version="1.0"?>
<VTKFile type="Collection" version="0.1">
<Collection>
    <DataSet timestep="1.5" group="" part="0" file="membrane-0000.vtp"/>
</Collection>
</VTKFile>
PVD
cat > "$work/made/membrane-0000.vtp" << 'VTP'
<?xml version="1.0"?>
<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">
<PolyData>
<Piece NumberOfPoints="3" NumberOfPolys="1">
<PointData Vectors="force">
<DataArray type="Float64" Name="force" NumberOfComponents="3" format="ascii">
0 0 0 0 0 0 0 0 0
</DataArray>
<DataArray type="Float64" Name="adhesion force" NumberOfComponents="3" format="ascii">
0 0 0 0 -2 0 0 0 0
</DataArray>
</PointData>
<Points>
<DataArray type="Float64" NumberOfComponents="3" format="ascii">
1 0.5 0 2 -0.25 0 3 0.1 1
</DataArray>
</Points>
</Piece>
</PolyData>
</VTKFile>
VTP
made=$($clearance "$work/made")
echo "$made"
cf_check_is "the made file's row (time, y_min, vertex, below the floor, bonded)" \
  "$(awk 'NR == 2' <<< "$made")" "1.5  -0.2500  1  1  yes"
cf_check_fixed "the run's lowest vertex" "$made" "lowest vertex of the run: y = -0.2500 at t = 1.5"
cf_finish "wall clearance checks: OK"
