#!/bin/bash
# Hostile inputs: every case of input_validation/cases.txt ("NAME | REGEX")
# runs `cellfront input_validation/NAME.prm` from an empty temporary working
# directory and must stop before any work: a nonzero exit status (not a
# signal or the time limit), a line "cellfront: error: ..." that matches
# REGEX (grep -E; it names the entry and the allowed range or the reason),
# no mesh built ("Cycle 0:" is printed once the mesh exists), within
# LIMIT seconds. Prints one line per case and "input validation: all N
# cases refused before any work" when every case passed.
source "$(dirname "$0")/lib.sh"
cf_setup "$@"
cf_mpi_environment
limit=${LIMIT:-10}
dir=$src/tests/input_validation
table=$dir/cases.txt

run_case() { # name regex
  local name=$1 regex=$2 case_dir=$work/$1
  mkdir -p "$case_dir"
  local start end status out
  start=$(date +%s.%N)
  out=$(cd "$case_dir" && cf_mpi_tmpdir "$case_dir/mpi" \
    && timeout 30 "$exe" "$dir/$name.prm" 2>&1)
  status=$?
  end=$(date +%s.%N)
  local seconds
  seconds=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.1f", b - a }')
  local message
  message=$(grep -m1 "^cellfront: error: " <<< "$out")
  local problem=""
  if [ ! -f "$dir/$name.prm" ]; then
    problem="no file $name.prm"
  elif [ $status -eq 0 ]; then
    problem="exit status 0 (the scene ran)"
  elif [ $status -ge 124 ]; then
    problem="exit status $status (a signal or the 30 s timeout)"
  elif [ -z "$message" ]; then
    problem="no 'cellfront: error:' line"
  elif ! grep -Eq -- "$regex" <<< "$message"; then
    problem="message does not match /$regex/"
  elif grep -q "^Cycle 0:" <<< "$out"; then
    problem="refused only after the mesh was built"
  elif awk -v s="$seconds" -v l="$limit" 'BEGIN { exit !(s > l) }'; then
    problem="took $seconds s (limit $limit s)"
  fi
  {
    if [ -z "$problem" ]; then
      echo "case $name: OK ($seconds s, status $status): ${message#cellfront: error: }"
    else
      echo "case $name: FAILED: $problem"
      echo "  output: $(head -c 2000 <<< "$out")"
    fi
  } > "$work/$name.result"
}
export -f run_case cf_mpi_tmpdir
export exe dir work limit

n=0
cases=()
while IFS= read -r line; do
  [[ "$line" =~ ^[[:space:]]*(#|$) ]] && continue
  name=$(sed 's/[[:space:]]*|.*//' <<< "$line")
  regex=$(sed 's/^[^|]*|[[:space:]]*//' <<< "$line")
  cases+=("$name" "$regex")
  n=$((n + 1))
done < "$table"

# Two cases at a time: each is mostly the program's start-up.
printf '%s\0' "${cases[@]}" | xargs -0 -n 2 -P 2 bash -c 'run_case "$0" "$1"'
results=$(for ((i = 0; i < ${#cases[@]}; i += 2)); do
  cat "$work/${cases[i]}.result" 2>/dev/null || echo "case ${cases[i]}: FAILED: not run"
done)
# The failures first, whole (a long log is cut in its middle), then the rest.
awk '/^case / { failed = / FAILED: / } failed' <<< "$results"
awk '/^case / { failed = / FAILED: / } !failed' <<< "$results"
failed=$(grep -c "^case .*: FAILED" <<< "$results")
passed=$(grep -c "^case .*: OK" <<< "$results")
# Every .prm in the folder is a case of the table.
for f in "$dir"/*.prm; do
  name=$(basename "$f" .prm)
  grep -Eq "^$name[[:space:]]*\|" "$table" || { echo "file $name.prm: FAILED: not in cases.txt"; failed=$((failed + 1)); }
done
cf_check "cases that failed" "$failed" "==" 0
cf_check "cases refused before any work (of $n)" "$passed" "==" "$n"
cf_finish "input validation: all $n cases refused before any work"
