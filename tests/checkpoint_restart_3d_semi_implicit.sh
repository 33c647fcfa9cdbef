#!/usr/bin/env bash
# checkpoint_restart_3d.sh with the semi-implicit membrane force and the
# bonds' springs: a step's linearized force uses the force spread in the
# step before (F_last), so the resumed run repeats the uninterrupted one
# only if the checkpoint carries it.
#   checkpoint_restart_3d_semi_implicit.sh CELLFRONT SOURCE_DIR
SCENE=3d FORCE=semi-implicit exec bash "$(dirname "$0")/checkpoint_restart.sh" "$@"
