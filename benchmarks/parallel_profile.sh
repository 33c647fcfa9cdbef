#!/usr/bin/env bash
# Why two ranks do not give two times (issue 9; doc/benchmarks/time_step.md,
# "Two ranks and this machine's cores"). For one scene it measures, one run
# at a time:
#   1. the scene on one rank pinned to each core (taskset): are the cores
#      equally fast for this code right now?
#   2. the scene on two ranks (mpirun -np 2, one rank per core);
#   3. with perf (if installed), one rank and two ranks again, sampled: per
#      rank, the share of samples in Open MPI (waiting: its polling loop) and
#      the samples of real work, against half the one-rank run's.
# It prints the cycle wall times the runs report and, per rank, the work
# and wait samples, and the code's own two-rank speed-up estimated from the
# work samples: S_code = (one-rank samples) / (largest rank's work samples),
# what two equally fast cores would give without waiting for each other.
#   benchmarks/parallel_profile.sh SCENE.prm [--build DIR] [--work DIR]
#       [--repeat N]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=$here/build work=$here/results/parallel_profile repeat=2
scene=${1:?usage: parallel_profile.sh SCENE.prm [--build DIR] [--work DIR] [--repeat N]}
shift
while [ $# -gt 0 ]; do
  case $1 in
    --build) build=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --repeat) repeat=$2; shift 2 ;;
    *) echo "unknown option $1" >&2; exit 1 ;;
  esac
done
scene=$(cd "$(dirname "$scene")" && pwd)/$(basename "$scene")
mkdir -p "$work"
work=$(cd "$work" && pwd)
exe=$work/cellfront
cp "$build/cellfront" "$exe" # a rebuild during the runs must not change them
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cd "$work"
wall() { grep -o 'wall time [0-9.]* s' "$1" | head -1 | awk '{print $3}'; }

for r in $(seq "$repeat"); do
  for core in 0 1; do
    taskset -c "$core" "$exe" "$scene" > "core$core-$r.log" 2>&1
    echo "repetition $r: one rank on core $core: $(wall "core$core-$r.log") s"
  done
  mpirun -np 2 "$exe" "$scene" > "two-$r.log" 2>&1
  echo "repetition $r: two ranks: $(wall "two-$r.log") s"
done

command -v perf > /dev/null || { echo "perf not installed: no sampled profile"; exit 0; }
cat > record.sh << 'EOF'
#!/usr/bin/env bash
exec perf record -F 999 -o "perf.${OMPI_COMM_WORLD_RANK:-one}" "$@" 2> /dev/null
EOF
chmod +x record.sh
taskset -c 0 ./record.sh "$exe" "$scene" > perf-one.log 2>&1
mpirun -np 2 ./record.sh "$exe" "$scene" > perf-two.log 2>&1
echo "sampled: one rank (core 0) $(wall perf-one.log) s, two ranks $(wall perf-two.log) s"
for f in one 0 1; do
  perf report -i "perf.$f" --sort dso --stdio -n 2> /dev/null \
    | awk '/^ +[0-9.]+%/ {print $2, $3}' > "dso.$f"
done
/usr/bin/python3 - << 'PY'
def read(name):
    samples = {}
    for line in open(name):
        n, dso = line.split()
        samples[dso] = samples.get(dso, 0) + int(n)
    return samples
def mpi(dso):
    return dso.startswith(("mca_", "libopen-pal", "libopen-rte", "libmpi"))
one = read("dso.one")
total_one = sum(one.values())
work = []
for rank in (0, 1):
    d = read(f"dso.{rank}")
    wait = sum(n for k, n in d.items() if mpi(k))
    total = sum(d.values())
    work.append(total - wait)
    print(f"rank {rank}: {total} samples, {wait} in Open MPI ({100. * wait / total:.1f}%), "
          f"work {total - wait} = {2. * (total - wait) / total_one:.3f} of half the one-rank run's {total_one}")
print(f"the code's two-rank speed-up from the work samples: {total_one / max(work):.2f} "
      f"(the less loaded rank: {total_one / min(work):.2f})")
PY
