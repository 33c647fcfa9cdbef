#!/usr/bin/python3
"""Parameter fuzzing: mutants of the shipped scenes (prm/, 2D and 3D), each
with one entry that the scene (or a file it includes) sets changed to a
hostile value: zero, negative, huge, tiny, NaN, inf, empty, text or a list,
and for a number also a million times larger or smaller or negated.
Every scene is shortened first (a few steps, a coarse mesh, no output), and
the mutation is set after that, so it wins. Each mutant must either be
refused (a nonzero exit status and a 'cellfront: error:' line) or run to its
end (status 0, or 2 when its verification checks failed). A crash is a signal, an abort, the time limit, an uncaught
exception (a nonzero status without the 'cellfront: error:' line) or a
deal.II assertion text; a mutant gets 60 s of CPU time. The shortened scenes
themselves must run. Two
mutants at a time; prints one line per crash, then
'fuzz: N mutants, R refused, M ran, C crashed'. Exit status 1 on a crash.

    parameter_fuzz.py CELLFRONT SOURCE_DIR [N_MUTANTS]
"""
import os
import random
import resource
import re
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

exe = os.path.realpath(sys.argv[1])
src = os.path.realpath(sys.argv[2])
n_mutants = int(sys.argv[3]) if len(sys.argv) > 3 else 320
# CPU seconds per mutant (a shortened scene takes at most a few); the wall
# time may be much longer on a loaded machine.
cpu_limit = 60
wall_limit = 600

# Shortened scenes: a few steps on a coarse mesh without output files.
no_output = """
subsection simulation control
  set output interval   = 0
  set progress interval = 0
  set verbosity         = quiet
end
subsection convergence study
  set number of cycles = 1
  set compute errors   = false
end
"""
cells_2d = """
subsection mesh adaptation
  set minimum level = 1
  set maximum level = 2
end
subsection cells
  set number of markers = 64
end
"""
# The 3D onset test's coarse box, without its include and its times.
cells_3d = re.sub(r'(?s)subsection simulation control\n.*?\nend\n', '',
                  re.sub(r'(?m)^(include|#).*\n', '',
                         open(src + '/tests/detachment_3d_onset.prm.in').read()))


def steps(dt, end):
    return ('subsection simulation control\n  set time step = %s\n'
            '  set end time = %s\nend\n' % (dt, end))


scenes = {
    'prm/detachment.prm': cells_2d + steps('5e-6', '10e-6'),
    'prm/paper/fig6d_mu8-4-1.prm': cells_2d + steps('5e-6', '10e-6'),
    'prm/validation/capsule_shear.prm': cells_2d + steps('1e-3', '2e-3'),
    'prm/channel_flow.prm':
        'subsection mesh adaptation\n  set maximum level = 2\nend\n'
        + steps('2e-5', '4e-5'),
    'prm/verification/mms_space.prm': steps('0.01', '0.02'),
    'prm/verification/couette.prm': steps('0.01', '0.02'),
    'prm/detachment_3d.prm': cells_3d + steps('2.5e-6', '5e-6'),
    'prm/paper/fig6d_mu2-1-1_3d.prm': cells_3d + steps('2.5e-6', '5e-6'),
    'prm/verification/channel_3d.prm':
        'subsection mesh\n  set pre-refinement steps = 0\nend\n'
        + steps('0.02', '0.04'),
}

hostile = ['0', '-1', '-1e308', '1e308', '1e-300', '-1e-300', 'nan', 'inf',
           '-inf', '', 'text', '1, 2, 3', 'nan, nan, nan', '1e9', '0, 0',
           '2147483648', '-0']


def entries(path, seen=None):
    """The entries a parameter file sets, with those of its includes:
    (subsection path, name)."""
    seen = seen or set()
    if path in seen:
        return []
    seen.add(path)
    found, sections = [], []
    for line in open(path):
        line = line.split('#', 1)[0].strip()
        words = line.split()
        if not words:
            continue
        if words[0] == 'include':
            included = line[len('include'):].strip()
            found += entries(os.path.join(os.path.dirname(path), included),
                             seen)
        elif words[0] == 'subsection':
            sections.append(line[len('subsection'):].strip())
        elif words[0] == 'end':
            sections.pop()
        elif words[0] == 'set':
            name, _, value = line[len('set'):].partition('=')
            found.append((tuple(sections), name.strip(), value.strip()))
    return found


def hostile_values(original):
    """The fixed hostile values, and for a number also a million times
    larger and smaller and its negative."""
    try:
        x = float(original)
    except ValueError:
        return hostile
    return hostile + ['%g' % (x * 1e6), '%g' % (x * 1e-6), '%g' % -x]


def mutant_text(scene, sections, name, value):
    text = 'include %s/%s\n%s%s' % (src, scene, scenes[scene], no_output)
    for s in sections:
        text += 'subsection %s\n' % s
    text += 'set %s = %s\n' % (name, value)
    text += 'end\n' * len(sections)
    return text


# deal.II's text of a failed assertion (only acceptable below the
# cellfront error line, which then carries the reason).
crash_text = re.compile(r'An error occurred|Additional information|'
                        r'terminate called|Aborted|Segmentation|'
                        r'MPI_ABORT|core dumped|what\(\):')


def run(job):
    label, text = job
    with tempfile.TemporaryDirectory() as work:
        with open(os.path.join(work, 'mutant.prm'), 'w') as f:
            f.write(text)
        # A singleton without its daemon starts faster; such singletons all
        # take job family 0, so each mutant keeps Open MPI's run-time files
        # in its own folder (two at once would remove each other's).
        try:
            p = subprocess.run(
                [exe, 'mutant.prm'], cwd=work, stdout=subprocess.PIPE,
                stderr=subprocess.STDOUT, timeout=wall_limit,
                preexec_fn=lambda: resource.setrlimit(
                    resource.RLIMIT_CPU, (cpu_limit, cpu_limit)),
                env=dict(os.environ, OMPI_MCA_ess_singleton_isolated='1',
                         OMPI_MCA_orte_tmpdir_base=work))
        except subprocess.TimeoutExpired:
            return label, 'crashed', 'no end within %d s' % wall_limit
        out = p.stdout.decode(errors='replace')
    error = next((l for l in out.splitlines()
                  if l.startswith('cellfront: error: ')), None)
    if p.returncode < 0 or p.returncode >= 128:
        return label, 'crashed', 'signal/status %d: %s' % (
            p.returncode, out[-600:])
    # 2: the run ended, its verification checks failed.
    if p.returncode in (0, 2) and error is None:
        if crash_text.search(out):
            return label, 'crashed', 'status 0 with: ' + out[-600:]
        return label, 'ran', ''
    if error is None:
        return label, 'crashed', 'status %d without a cellfront error: %s' % (
            p.returncode, out[-600:])
    before = out[:out.index(error)]
    if crash_text.search(before):
        return label, 'crashed', 'assertion text before the error line: ' \
            + before[-600:]
    return label, 'refused', error


rng = random.Random(33)
candidates = [(scene, e) for scene in sorted(scenes)
              for e in sorted(set(entries(os.path.join(src, scene))))]
# Every entry of every scene once, then at random, all with a fixed seed.
picks = list(candidates)
while len(picks) < n_mutants:
    picks.append(rng.choice(candidates))
jobs = [('%s (shortened, unmutated)' % scene, mutant_text(scene, (), 'dimension', '3' if '3d' in scene else '2'))
        for scene in sorted(scenes)]
for scene, (sections, name, original) in picks[:n_mutants]:
    value = rng.choice(hostile_values(original))
    label = '%s: %s = %r' % (scene, '/'.join(sections + (name,)), value)
    jobs.append((label, mutant_text(scene, sections, name, value)))

with ThreadPoolExecutor(max_workers=int(os.environ.get('JOBS', '2'))) as pool:
    results = list(pool.map(run, jobs))

counts = {'refused': 0, 'ran': 0, 'crashed': 0}
baseline_failed = 0
for i, (label, outcome, detail) in enumerate(results):
    if i < len(scenes):
        if outcome != 'ran':
            baseline_failed += 1
            print('FAILED: %s did not run: %s' % (label, detail[:600]))
        continue
    counts[outcome] += 1
    if outcome == 'crashed':
        print('crash: %s: %s' % (label, detail))
    elif os.environ.get('VERBOSE'):
        print('%s: %s %s' % (label, outcome, detail))
print('fuzz: %d mutants, %d refused, %d ran, %d crashed'
      % (len(results) - len(scenes), counts['refused'], counts['ran'],
         counts['crashed']))
if counts['crashed'] or baseline_failed:
    print('FAILED')
    sys.exit(1)
