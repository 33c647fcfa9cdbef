#!/usr/bin/env bash
# The ensemble command (benchmarks/ensemble.py) on a tiny 2D detachment
# scene (10 times the default shear, 30 microvilli, 128 markers, the bonds'
# reverse rate 4e4 1/s so that the cell lets go at about 0.3 ms, and a bond
# may re-form after the first detachment; ends at 0.32 ms) over four
# placements, two at once, a checkpoint every 4 steps. The ensemble is killed
# with SIGKILL (it and its runs) once a member has finished and a running one
# has a checkpoint, then resumed: the finished members must be kept as they
# were (not rerun), the killed ones resumed from their checkpoints. The
# tables must have a row per member, and every statistic must equal the one
# recomputed here, by awk, from the members' cells.csv (columns by name) and
# logs.
#   ensemble.sh CELLFRONT SOURCE_DIR
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cf_setup "$@"
exe=$(realpath "$exe")
src=$(realpath "$src")
group=
# The ensemble and its runs, if the script ends while they run.
trap '[ -n "$group" ] && kill -9 -- "-$group" 2> /dev/null; rm -rf "$work"' EXIT
cd "$work"

cf_scene tiny prm/detachment.prm <<PRM
include $src/tests/tiny_detachment.prm
PRM
ensemble=(/usr/bin/python3 "$src/benchmarks/ensemble.py")
contact_time=0.1
members=4

# The first call in a process group of its own, to kill it with its runs.
setsid "${ensemble[@]}" tiny.prm -o ens --placements $members -j 2 --checkpoint-steps 4 \
  --contact-time $contact_time --progress 5 --exe "$exe" > first.log 2>&1 &
leader=$!
group=$leader
state() { sed -n 's/.*"state": "\([a-z]*\)".*/\1/p' "$1/status.json" 2> /dev/null; }
# A member done, and a running one with a checkpoint, 4 steps past it and
# 24 before its end.
ready() {
  local m done=0 resumable=0 rows step
  for m in ens/member-*; do
    case $(state "$m") in
      done) done=1 ;;
      running)
        if [ -f "$m/output/checkpoint/info.txt" ]; then
          step=$(sed -n 's/^step //p' "$m/output/checkpoint/info.txt")
          rows=$(grep -vc '^#' "$m/output/cells.csv" || true)
          [ -n "$step" ] && [ "$rows" -ge $((step + 4)) ] && [ "$rows" -le 40 ] && resumable=1
        fi ;;
    esac
  done
  [ $done = 1 ] && [ $resumable = 1 ]
}
until ready; do
  kill -0 "$leader" 2> /dev/null || { echo "FAILED: the ensemble ended before it was killed"; cat first.log; exit 1; }
  sleep 0.1
done
kill -9 -- "-$group"
wait "$leader" 2> /dev/null || true
group=
finished=() killed=()
for m in ens/member-*; do
  if [ "$(state "$m")" = done ]; then
    finished+=("$m")
    md5sum "$m/output/cells.csv" "$m/log" "$m/status.json" >> finished.md5
  elif [ "$(state "$m")" = running ] \
    && { [ -f "$m/output/checkpoint/state.bin" ] || [ -f "$m/output/checkpoint.previous/state.bin" ]; }; then
    killed+=("$m")
  fi
done
echo "killed with ${#finished[@]} member(s) done: ${finished[*]}; with a checkpoint: ${killed[*]}"
grep '^ensemble: ' first.log | tail -2

# Without --exe: the program ensemble.json recorded.
"${ensemble[@]}" --resume ens -j 2 > resume.log 2>&1 || { echo "FAILED: resume"; cat resume.log; exit 1; }
grep '^ensemble: .*kept' resume.log
recorded=$(/usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["exe"])' ens/ensemble.json)
cf_check "the program ensemble.json records ($recorded) is the one given (ok: 1)" \
  "$([ "$recorded" = "$exe" ] && echo 1 || echo 0)" "==" 1
cf_check "the resume names that program (ok: 1)" \
  "$(grep -c "^ensemble: .* to run .*; program $exe\$" resume.log)" "==" 1

# Finished members kept as they were, killed ones resumed from a checkpoint.
cf_check "finished members at the kill" "${#finished[@]}" ">=" 1
changed=$(md5sum -c finished.md5 2> /dev/null | grep -vc ': OK$' || true)
cf_check "their files (cells.csv, log, status.json) changed by --resume" "$changed" "==" 0
cf_check "killed members with a checkpoint" "${#killed[@]}" ">=" 1
not_resumed=0
for m in "${killed[@]}"; do
  grep -q "^resumed from $work/$m/output/checkpoint" "$m/log" || not_resumed=$((not_resumed + 1))
done
cf_check "killed members not resumed from their checkpoint" "$not_resumed" "==" 0
# A resumed member's cells.csv: one row per step (time_k steps of 0.1), none
# missing or repeated.
gaps=0
for m in "${killed[@]}"; do
  n=$(cf_column "$m/output/cells.csv" time_k 'f["front"] == "membrane"' | awk '
    NR > 1 && ($1 - t > 0.10001 || $1 <= t) { g++ } { t = $1 } END { print g + 0 }')
  gaps=$((gaps + n))
done
cf_check "steps missing or repeated in the resumed members' cells.csv" "$gaps" "==" 0

# The members' measures, recomputed from cells.csv by column name: member,
# t_c (- if attached at the end), end time, first detachment, first rupture,
# half broken, contact length at T.
for m in ens/member-*; do
  paste -d' ' <(cf_column "$m/output/cells.csv" time 'f["front"] == "membrane"') \
    <(cf_column "$m/output/cells.csv" bonded_microvilli 'f["front"] == "membrane"') \
    <(cf_column "$m/output/cells.csv" contact_length 'f["front"] == "membrane"') \
    | awk -v T=$contact_time -v name="$(basename "$m")" '
    {
      t = $1; b = $2; c = $3
      if (n == 0) b0 = b
      if (n > 0 && b < bprev && rupture == "") rupture = t
      if (2 * b <= b0 && half == "") half = t
      if (b == 0 && first0 == "") first0 = t
      if (n > 0 && tprev <= T && T <= t && contact == "") contact = cprev + (T - tprev) / (t - tprev) * (c - cprev)
      if (b > 0) last_bonded = n
      time[n++] = t; bprev = b; tprev = t; cprev = c
    }
    END {
      tc = last_bonded + 1 < n ? time[last_bonded + 1] : ""
      print name, (tc == "" ? "-" : tc), time[n - 1], (first0 == "" ? "-" : first0), (rupture == "" ? "-" : rupture),
        (half == "" ? "-" : half), (contact == "" ? "-" : sprintf("%.10g", contact))
    }'
done > recomputed.txt
cat recomputed.txt

# The tables: one row per member.
cf_check "rows of members.csv" "$(($(wc -l < ens/members.csv) - 1))" "==" $members
cf_check "member rows of ensemble.md" "$(grep -c '^| member-' ens/ensemble.md)" "==" $members
cf_check "members done" "$(cat ens/member-*/status.json | grep -c '"state": "done"')" "==" $members
# The detached members of cells.csv and of the reports.
detached=$(awk '$2 != "-"' recomputed.txt | wc -l)
reported=$(grep -l '^detached: contact time' ens/member-*/log | wc -l)
cf_check "detached members (cells.csv)" "$detached" ">=" 2
cf_check "detached members (reports)" "$reported" "==" "$detached"

# Statistics: mean, standard error, quantiles at (n - 1) p, linearly.
stats() { # column of recomputed.txt -> n mean se min q25 median q75 max
  awk -v k="$1" '$k != "-" { print $k }' recomputed.txt | sort -g | awk '
    { v[n++] = $1; s += $1 }
    function q(p,   x, i) {
      x = (n - 1) * p; i = int(x)
      return i + 1 < n ? v[i] + (x - i) * (v[i + 1] - v[i]) : v[n - 1]
    }
    END {
      m = s / n; for (i = 0; i < n; i++) ss += (v[i] - m) ^ 2
      printf "%d %.10g %.10g %.10g %.10g %.10g %.10g %.10g\n", n, m, (n > 1 ? sqrt(ss / (n - 1) / n) : 0), v[0],
        q(0.25), q(0.5), q(0.75), v[n - 1]
    }'
}
table() { # measure -> n mean se min q25 median q75 max of statistics.csv, by column name
  local c
  for c in n mean standard_error min q25 median q75 max; do
    cf_column ens/statistics.csv "$c" "f[\"measure\"] == \"$1\""
  done | paste -sd' '
}
largest_difference() { # two lists of 8 numbers -> the largest relative difference
  paste -d' ' <(tr ' ' '\n' <<< "$1") <(tr ' ' '\n' <<< "$2") | awk '
    { d = $1 - $2; d = d < 0 ? -d : d; s = $1 < 0 ? -$1 : $1; r = s > 0 ? d / s : d; if (r > w) w = r; k++ }
    END { printf "%.3g\n", k == 8 ? w : 1 }'
}
for spec in t_c:2 first_detachment:4 first_rupture:5 half_broken:6 contact:7; do
  measure=${spec%:*}
  ours=$(stats "${spec#*:}")
  theirs=$(table "$measure")
  echo "$measure (n mean se min q25 median q75 max): table $theirs; recomputed $ours"
  # The table has 6 digits.
  cf_check "$measure statistics against the recomputed: largest relative difference" \
    "$(largest_difference "$ours" "$theirs")" "<=" 1e-5
done

# Kaplan-Meier: the attached fraction after the last event, recomputed.
km_ours=$(awk '{ if ($2 != "-") print $2, 1; else print $3, 0 }' recomputed.txt | sort -g | awk '
  { t[NR - 1] = $1; e[NR - 1] = $2 } END { n = NR; s = 1; for (i = 0; i < n; i++) if (e[i]) { r = 0; d = 0
      for (j = 0; j < n; j++) { if (t[j] >= t[i]) r++; if (e[j] && t[j] == t[i]) d++ }
      if (t[i] != last) s *= 1 - d / r; last = t[i] } printf "%.6g\n", s }')
km_theirs=$(cf_last ens/survival.csv attached_fraction)
cf_check "attached fraction after the last detachment (recomputed: $km_ours)" "$km_theirs" "==" "$km_ours"
distinct=$(awk '$2 != "-" { print $2 }' recomputed.txt | sort -u | wc -l)
cf_check "rows of survival.csv (1 + distinct detachment times: $((distinct + 1)))" \
  "$(($(wc -l < ens/survival.csv) - 1))" "==" $((distinct + 1))

echo "--- the ensemble's table:"
sed -n '1,/^| member |/p' ens/ensemble.md | head -24
cf_finish "ensemble checks: OK"
