#!/usr/bin/env bash
# Calibrate the 2D detachment model's free parameters (N_mv, depth spacing d,
# membrane modulus convention, contact chord, bond-length tolerance) against
# the numbers the source paper states (issue 8): a coarse grid, then SciPy's
# Nelder-Mead from its best point, then a one-at-a-time sensitivity.
# Resumable: every finished run is cached in OUT/runs.csv.
#
#   benchmarks/calibrate.sh [-o OUT] [-j JOBS] [--ranks N] [--level L] [--grid NAME=V1,V2 ...]
#                           [--max-evals N] [--optimize NAMES] [--targets NAMES]
#                           [--sensitivity NAMES] [--dry-run] [--exe CELLFRONT]
#
# Outputs: OUT/runs.csv, OUT/runs/SET/SCENE/, OUT/summary.md (default OUT:
# results/calibration). The parameter table, the targets and the objective
# are documented at the top of benchmarks/calibrate.py (run with Debian's
# python3-scipy and python3-numpy).
set -euo pipefail
exec /usr/bin/python3 "$(dirname "$0")/calibrate.py" "$@"
