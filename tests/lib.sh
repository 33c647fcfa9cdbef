# Shell functions shared by the script tests (tests/*.sh). Source it as
#   source "$(dirname "$0")/lib.sh"; cf_setup "$@"
# A script test is `bash SCRIPT CELLFRONT SOURCE_DIR` (tests/CMakeLists.txt,
# cellfront_script_test) and passes when it prints its OK line and no
# "FAILED". Every check prints the value it checked, the bound and the
# verdict, so that a failing run says by how much.

# cf_setup CELLFRONT SOURCE_DIR: sets exe and src (absolute paths) and a
# scratch folder work, removed when the script ends (kept with KEEP=1).
cf_setup() {
  exe=$(realpath "$1")
  src=$(realpath "$2")
  work=$(mktemp -d)
  cf_failures=0
  cf_pids=()
  cf_exit_commands=()
  trap cf_cleanup EXIT
}

# cf_track PID...: processes to kill (SIGKILL) when the script ends, e.g. a
# run started in the background.
cf_track() {
  cf_pids+=("$@")
}

# cf_at_exit COMMAND: a command to run when the script ends, before the
# scratch folder is removed (e.g. an umount).
cf_at_exit() {
  cf_exit_commands+=("$1")
}

cf_cleanup() {
  local p c
  for p in "${cf_pids[@]}"; do kill -9 "$p" 2> /dev/null || true; done
  for c in "${cf_exit_commands[@]}"; do eval "$c" 2> /dev/null || true; done
  [ -n "${KEEP:-}" ] || rm -rf "$work"
}

# cf_mpi_environment: Open MPI as root (CI runs as root), a singleton start
# without its daemon (about 20% faster), and cf_mpirun, the mpirun command
# line to start ranks with: "${cf_mpirun[@]}" -np 2 "$exe" SCENE.prm.
# Such singletons all take job family 0, so two at once would share, and
# remove under each other, Open MPI's run-time folder
# /tmp/ompi.HOST.UID/jf.0: each script has its own (cf_mpi_tmpdir gives a
# run started beside another of the same script its own as well).
cf_mpi_environment() {
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  export OMPI_MCA_ess_singleton_isolated=1
  cf_mpi_tmpdir "$work/mpi"
  cf_mpirun=(mpirun --allow-run-as-root --oversubscribe)
}

# cf_mpi_tmpdir FOLDER: Open MPI's run-time files of the runs started from
# here on go below FOLDER (created).
cf_mpi_tmpdir() {
  mkdir -p "$1"
  export OMPI_MCA_orte_tmpdir_base=$1
}

# cf_scene NAME BASE: writes $work/NAME.prm that includes the scene BASE
# (a path below the source folder), then tests/quiet_run.prm, then the
# overrides read from standard input.
cf_scene() {
  {
    echo "include $src/$2"
    echo "include $src/tests/quiet_run.prm"
    cat
  } > "$work/$1.prm"
}

# cf_run NAME [ARGS...]: runs cellfront on $work/NAME.prm from $work and
# prints its standard output; fails the script if cellfront fails.
cf_run() {
  local name=$1
  shift
  (cd "$work" && "$exe" "$@" "$name.prm")
}

# cf_checkpoint_scene DIM OUTPUT_DIR EVERY [END]: the parameters of the
# short detachment scene of the checkpoint tests (tests/checkpoint/,
# DIM 2d or 3d) with a checkpoint every EVERY steps, flow and fronts every 10
# steps, a progress line every step and the final state printed; END [s]
# defaults to 0.3 ms in 2D (dt 5 us) and 0.1 ms in 3D (dt 2.5 us).
cf_checkpoint_scene() {
  local dt end
  if [ "$1" = 3d ]; then
    dt=2.5e-6 end=0.1e-3
  else
    dt=5e-6 end=0.3e-3
  fi
  cat << PRM
include $src/tests/checkpoint/scene_$1.prm
subsection simulation control
  set time step             = $dt
  set end time              = ${4:-$end}
  set stop after detachment = 0.02e-3
  set output interval       = 10
  set progress interval     = 1
  set verbosity             = normal
  set output directory      = $2
end
subsection checkpoint
  set step interval     = $3
  set print final state = true
end
PRM
}

# cf_report LOG: what a resumed run must repeat: the report at the end (the
# cells, the detachment, the energy balance, the final state), without the
# lines of the start and of the wall clock.
cf_report() {
  grep -E "^(cell|detached|not detached|membrane energy|final)" "$1" | grep -v "at the start" || true
}

# cf_wait_for_rows CSV ROWS PID: waits until the file CSV (cells.csv) has
# ROWS lines (0: until it exists); fails (status 1) if the process PID ends
# first.
cf_wait_for_rows() {
  while ! [ -f "$1" ] || [ "$(wc -l < "$1")" -lt "$2" ]; do
    kill -0 "$3" 2> /dev/null || return 1
    sleep 0.02
  done
}

# cf_column CSV NAME [CONDITION]: the values of the column headed NAME of a
# CSV file whose header is its first line not starting with '#', one per row;
# with CONDITION (an awk expression over the named fields f["..."], e.g.
# 'f["front"] == "membrane"') only the rows for which it holds.
cf_column() {
  awk -F, -v name="$2" "
    /^#/ { next }
    !header { for (i = 1; i <= NF; ++i) col[\$i] = i; header = 1
              if (!(name in col)) { print \"FAILED: no column \" name; exit 1 }
              next }
    { for (k in col) f[k] = \$col[k]; if (${3:-1}) print \$col[name] }" "$1"
}

# cf_last CSV NAME [COND]: the column's last value.
cf_last() {
  cf_column "$@" | tail -n 1
}

# cf_max_abs CSV NAME [COND]: the largest absolute value of the column.
cf_max_abs() {
  cf_column "$@" | awk '{ a = $1 < 0 ? -$1 : $1; if (NR == 1 || a > m) m = a } END { printf "%.6g\n", m }'
}

# cf_json KEY FILE: the value of KEY in the JSON object of FILE (e.g.
# summary.json): a text as it is, a number as written, null as "null";
# empty, with the reason on standard error, if the file or the key is
# missing.
cf_json() {
  /usr/bin/python3 -c '
import json, sys
try:
    value = json.load(open(sys.argv[2]))[sys.argv[1]]
except Exception as e:
    sys.exit("cf_json %s %s: %r" % (sys.argv[1], sys.argv[2], e))
print("null" if value is None else value)' "$1" "$2" || true
}

# cf_vtu_stats VTU ARRAY: of the Float32 data array ARRAY of a VTU file
# (deal.II's: zlib-compressed, base64 header then data), "MAX N NONFINITE":
# the largest absolute finite value, the number of values and of values that
# are not finite; empty, with the reason on standard error, if it cannot be
# read.
cf_vtu_stats() {
  /usr/bin/python3 - "$1" "$2" << 'PY' || true
import base64, math, re, struct, sys, zlib
text = open(sys.argv[1]).read()
m = re.search(r'<DataArray type="Float32" Name="%s"[^>]*>\s*(\S+)\s*</DataArray>' % sys.argv[2], text)
data = m.group(1)
header = struct.unpack('<4I', base64.b64decode(data[:24]))
raw = zlib.decompress(base64.b64decode(data[24:]))
assert len(raw) == header[1], 'a cut array'
values = struct.unpack('<%df' % (len(raw) // 4), raw)
finite = [abs(x) for x in values if math.isfinite(x)]
print('%.9g %d %d' % (max(finite, default=float('nan')), len(values), len(values) - len(finite)))
PY
}

# cf_check WHAT VALUE OP BOUND: prints `check: WHAT = VALUE (OP BOUND): ok`
# or `... FAILED` and counts the failure; OP is an awk comparison (<, <=, >,
# >=, ==, !=). VALUE must be a number; an empty one, or one that is not a
# finite number, fails.
cf_check() {
  local what=$1 value=$2 op=$3 bound=$4 verdict
  value=$(echo $value)
  if [[ "$value" =~ ^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$ ]] \
    && awk -v v="$value" -v b="$bound" "BEGIN { exit !((v + 0) $op (b + 0)) }"; then
    verdict=ok
  else
    verdict=FAILED
    cf_failures=$((cf_failures + 1))
  fi
  echo "check: $what = ${value:-(none)} ($op $bound): $verdict"
}

# cf_check_relative WHAT VALUE REFERENCE TOLERANCE: |VALUE/REFERENCE - 1| <=
# TOLERANCE, printing the value, the reference and the relative difference.
cf_check_relative() {
  local what=$1 value=$2 reference=$3 tolerance=$4 difference
  difference=$(awk -v v="$value" -v r="$reference" 'BEGIN { if (v == "" || r + 0 == 0) exit
    d = v / r - 1; printf "%.3g\n", d < 0 ? -d : d }')
  cf_check "$what = $value against $reference: relative difference" "$difference" "<=" "$tolerance"
}

# cf_check_is WHAT VALUE EXPECTED: VALUE is the text EXPECTED.
cf_check_is() {
  local what=$1 value=$2 expected=$3 verdict=ok
  if [ "$value" != "$expected" ]; then
    verdict=FAILED
    cf_failures=$((cf_failures + 1))
  fi
  echo "check: $what = '$value' (expected '$expected'): $verdict"
}

# cf_check_text WHAT TEXT PATTERN: TEXT holds a line matching the extended
# regular expression PATTERN; prints the matching line (or that none does).
cf_check_text() {
  local what=$1 text=$2 pattern=$3 line
  line=$(grep -E -m1 -- "$pattern" <<< "$text" || true)
  if [ -n "$line" ]; then
    echo "check: $what: '$line': ok"
  else
    echo "check: $what: no line matches '$pattern': FAILED"
    cf_failures=$((cf_failures + 1))
  fi
}

# cf_check_fixed WHAT TEXT STRING: as cf_check_text, for a line holding the
# fixed STRING.
cf_check_fixed() {
  local line
  line=$(grep -F -m1 -- "$3" <<< "$2" || true)
  if [ -n "$line" ]; then
    echo "check: $1: '$line': ok"
  else
    echo "check: $1: no line holds '$3': FAILED"
    cf_failures=$((cf_failures + 1))
  fi
}

# cf_finish OK_LINE: prints OK_LINE when every check passed; exits with the
# number of failed checks (0: passed).
cf_finish() {
  if [ "$cf_failures" = 0 ]; then
    echo "$1"
  else
    echo "FAILED: $cf_failures check(s)"
  fi
  exit "$cf_failures"
}
