#!/usr/bin/env bash
# The last good state after a failure that cannot be retried: the detachment
# onset scene at a time step of 60 us, about ten times its membrane's
# stability limit, with simulation control/maximum retries = 0. The markers
# tangle at step 6; the run must stop with status 1 and write the state
# before that step, the last that passed the checks: flow-last-good (VTU)
# and the fronts (membrane-last-good.csv, fronts-last-good.vtp and .h5),
# with no NaN, and a velocity that is not blown up (below 1.5 times the
# inflow's centre velocity kH/4 = 19500 um/s) and equal to the one the
# message reports.
#   last_good_state.sh CELLFRONT SOURCE_DIR
set -euo pipefail
exe=$(realpath "$1")
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sed "s#@CMAKE_SOURCE_DIR@#$src#" "$src/tests/detachment_onset.prm.in" > "$work/run.prm"
cat >> "$work/run.prm" << PRM
subsection simulation control
  set time step        = 6e-5
  set end time         = 3e-3
  set maximum retries  = 0
  set output directory = $work/output
end
PRM
status=0
(cd "$work" && "$exe" run.prm > out.txt 2>&1) || status=$?
cat "$work/out.txt" | grep -v "^$" | grep -v "TimerOutput\|screen by\|Since an\|synchronization\|to avoid\|^---"
fail=0
[ $status = 1 ] || { echo "FAILED: exit status $status, not 1"; fail=1; }
grep -q "the run stopped at step" "$work/out.txt" || { echo "FAILED: no failure message"; fail=1; }
u_message=$(sed -n 's/.*max |u_i| = \([0-9.e+-]*\) um\/s.*/\1/p' "$work/out.txt")
out=$work/output
for f in flow-last-good_00000.pvtu flow-last-good_00000.0.vtu membrane-last-good.csv \
  fronts-last-good.vtp fronts-last-good.h5; do
  [ -s "$out/$f" ] || { echo "FAILED: $f missing"; fail=1; }
done
if grep -qi "nan\|inf" "$out/membrane-last-good.csv" "$out/fronts-last-good.vtp"; then
  echo "FAILED: NaN or inf in the last good fronts"
  fail=1
fi
# Decode the VTU (deal.II: zlib-compressed, base64 header then data).
python3 - "$out/flow-last-good_00000.0.vtu" "${u_message:-0}" << 'PY' || fail=1
import base64, math, re, struct, sys, zlib
text = open(sys.argv[1]).read()
def array(name):
    m = re.search(r'<DataArray type="Float32" Name="%s"[^>]*>\s*(\S+)\s*</DataArray>' % name, text)
    data = m.group(1)
    header = struct.unpack('<4I', base64.b64decode(data[:24]))
    raw = zlib.decompress(base64.b64decode(data[24:]))
    assert len(raw) == header[1]
    return struct.unpack('<%df' % (len(raw) // 4), raw)
u = array('velocity_um_per_s')
p = array('pressure_Pa')
bad = [x for x in u + p if not math.isfinite(x)]
u_max = max(abs(x) for x in u)
print('last good VTU: %d velocity values, max |u_i| = %.6g um/s (message: %s), '
      '%d non-finite values' % (len(u), u_max, sys.argv[2], len(bad)))
ok = not bad and u_max < 1.5 * 19500 \
     and abs(u_max - float(sys.argv[2])) <= 1e-5 * u_max
if not ok:
    print('FAILED: the last good velocity is not finite, blown up, or not the '
          'one reported')
# The fronts written are those of the last accepted step: the centroid of
# membrane-last-good.csv is that of the last row of cells.csv.
directory = sys.argv[1].rsplit('/', 1)[0]
xy = [tuple(map(float, l.split(',')[3:5]))
      for l in open(directory + '/membrane-last-good.csv')
      if l.startswith('cell_0_membrane')]
a = cx = cy = 0.
for (px, py), (qx, qy) in zip(xy, xy[1:] + xy[:1]):
    w = px * qy - qx * py
    a += w; cx += (px + qx) * w; cy += (py + qy) * w
centroid = (cx / (3 * a), cy / (3 * a))
last = open(directory + '/cells.csv').read().splitlines()[-1].split(',')
row = (float(last[6]), float(last[7]))
print('last good membrane centroid (%.6g, %.6g) um, last row of cells.csv at '
      't = %s ms: (%.6g, %.6g) um' % (centroid + (last[1],) + row))
if max(abs(c - r) for c, r in zip(centroid, row)) > 1e-4 * abs(row[0]):
    print('FAILED: the last good fronts are not those of the last accepted step')
    ok = False
sys.exit(0 if ok else 1)
PY
[ $fail = 0 ] && echo "last good checks: OK"
exit $fail
