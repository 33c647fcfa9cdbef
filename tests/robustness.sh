#!/usr/bin/env bash
# The robustness command (benchmarks/robustness.py) on the tiny 2D detachment
# scene of tests/ensemble.sh (the cell lets go at about 0.3 ms) over two
# placements, two runs at once. The varied parameter is the bonds' reverse
# rate, given three ways: its own value (the variant must repeat the base bit
# for bit: no change, within the limit) and four times it (the bonds break
# sooner: the first rupture and half broken earlier, t_c not later). Every change in the table
# must equal the one recomputed here from the variants' members.csv. A
# parameter the program does not have is refused before anything runs; a
# resumed finished study runs nothing and writes the same table.
#   robustness.sh CELLFRONT SOURCE_DIR
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cf_setup "$@"
cd "$work"

cf_scene tiny prm/detachment.prm <<PRM
include $src/tests/tiny_detachment.prm
PRM
robustness=(/usr/bin/python3 "$src/benchmarks/robustness.py")

# A misspelt parameter: refused, naming it, before a folder is made.
rc=0
"${robustness[@]}" tiny.prm -o bad --rotations 0 --vary 'adhesion/reverse rat=1' --exe "$exe" > bad.log 2>&1 || rc=$?
cat bad.log
cf_check "exit status for 'adhesion/reverse rat'" "$rc" "==" 1
cf_check "the message names it and the near one (ok: 1)" \
  "$(grep -c "no parameter 'adhesion/reverse rat' (did you mean 'adhesion/reverse rate'" bad.log)" "==" 1
cf_check "folders made for it (ok: 0)" "$([ -e bad ] && echo 1 || echo 0)" "==" 0

"${robustness[@]}" tiny.prm -o study --rotations 0,6 --vary 'adhesion/reverse rate=40000,160000' -j 2 \
  --exe "$exe" > study.log 2>&1 || { echo "FAILED: the study"; cat study.log; exit 1; }
grep -v '^ensemble: ' study.log

same=study/reverse_rate=40000
faster=study/reverse_rate=160000
cf_check "variant rows of robustness.csv (base and two)" "$(($(wc -l < study/robustness.csv) - 1))" "==" 3
cf_check "members done" "$(cat study/*/member-*/status.json | grep -c '"state": "done"')" "==" 6
different=0
for m in 00 01; do
  cmp -s study/base/member-$m/output/cells.csv $same/member-$m/output/cells.csv || different=$((different + 1))
done
cf_check "placements at which the variant at the base's own value differs from the base" "$different" "==" 0

# The changes, recomputed from the members' tables: mean over the
# placements of variant - base, and relative to the base's mean.
recompute() { # VARIANT MEASURE -> change [ms] and relative [%]
  paste -d' ' <(cf_column study/base/members.csv "$2"_ms) <(cf_column "$1"/members.csv "$2"_ms) \
    | awk '$1 != "" && $2 != "" { d += $2 - $1; b += $1; n++ } END { printf "%.10g %.10g\n", d / n, 100 * d / b }'
}
table() { # VARIANT MEASURE -> change [ms] and relative [%] of robustness.csv
  local v=${1#study/}
  echo "$(cf_column study/robustness.csv "$2"_change_ms "f[\"variant\"] == \"$v\"")" \
    "$(cf_column study/robustness.csv "$2"_change_percent "f[\"variant\"] == \"$v\"")"
}
worst=0
for v in $same $faster; do
  for measure in t_c first_rupture half_broken; do
    ours=$(recompute "$v" $measure)
    theirs=$(table "$v" $measure)
    echo "${v#study/} $measure (change [ms], relative [%]): table $theirs; recomputed $ours"
    worst=$(awk -v a="$ours" -v b="$theirs" -v w="$worst" 'BEGIN {
      split(a, x, " "); split(b, y, " ")
      for (i = 1; i <= 2; i++) { d = x[i] - y[i]; d = d < 0 ? -d : d; s = x[i] < 0 ? -x[i] : x[i]
        r = s > 0 ? d / s : d; if (r > w) w = r }
      printf "%.3g\n", w }')
  done
done
# The table has 6 digits.
cf_check "changes against the recomputed: largest relative difference" "$worst" "<=" 1e-5
cf_check "t_c change at the base's own value [ms]" "$(table $same t_c | cut -d' ' -f1)" "==" 0
cf_check "within the limit at the base's own value (yes: 1)" \
  "$(cf_column study/robustness.csv within_limit 'f["variant"] == "reverse_rate=40000"' | grep -c '^yes$')" "==" 1
cf_check "t_c change at four times the reverse rate [ms]" "$(table $faster t_c | cut -d' ' -f1)" "<=" 0
for measure in first_rupture half_broken; do
  cf_check "$measure change at four times the reverse rate [ms]" "$(table $faster $measure | cut -d' ' -f1)" "<" 0
done

# Resumed when finished: nothing runs, the same table.
md5sum study/robustness.csv > table.md5
"${robustness[@]}" --resume study -j 2 > resume.log 2>&1 || { echo "FAILED: resume"; cat resume.log; exit 1; }
cf_check "members run by the resume" "$(sed -n 's/^robustness: .* \([0-9]*\) to run .*/\1/p' resume.log)" "==" 0
cf_check "robustness.csv changed by the resume (ok: 0)" "$(md5sum -c table.md5 > /dev/null 2>&1; echo $?)" "==" 0
# A variant added to the finished study: only its members run.
md5sum study/*/member-*/log study/*/member-*/output/cells.csv > members.md5
"${robustness[@]}" --resume study --vary 'adhesion/reverse rate=20000' -j 2 > added.log 2>&1 \
  || { echo "FAILED: adding a variant"; cat added.log; exit 1; }
cf_check "members run for the added variant" "$(sed -n 's/^robustness: .* \([0-9]*\) to run .*/\1/p' added.log)" "==" 2
cf_check "variant rows of robustness.csv after it" "$(($(wc -l < study/robustness.csv) - 1))" "==" 4
cf_check "files of the earlier members changed by it" \
  "$(md5sum -c members.md5 2> /dev/null | grep -vc ': OK$' || true)" "==" 0
# Each variant is an ensemble of benchmarks/ensemble.py.
rc=0
/usr/bin/python3 "$src/benchmarks/ensemble.py" --report $faster > report.log 2>&1 || rc=$?
cf_check "ensemble.py --report on a variant: exit status" "$rc" "==" 0

echo "--- the table:"
cat study/robustness.md
cf_finish "robustness checks: OK"
