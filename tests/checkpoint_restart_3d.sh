#!/usr/bin/env bash
# Checkpoint and restart of a 3D scene with cells and bonds: the checks of
# checkpoint_restart.sh (resumed = uninterrupted to 1e-10 on one rank and on
# two, cells.csv identical; two ranks resumed on one to the solver
# tolerance; the resumed report identical on one rank) on the 3D
# detachment onset (tests/detachment_3d_onset), whose scene weighs the
# front's cells twice in the partition (tests/checkpoint/scene_3d.prm).
#   checkpoint_restart_3d.sh CELLFRONT SOURCE_DIR
SCENE=3d exec bash "$(dirname "$0")/checkpoint_restart.sh" "$@"
