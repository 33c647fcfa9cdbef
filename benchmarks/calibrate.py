#!/usr/bin/python3
"""Calibrate the 2D detachment model's free parameters against the numbers
the source paper states (issue 8).

A parameter set is evaluated by running every target scene with it (a scene
of prm/paper/ plus overrides: the parameters, the mesh level, an end time,
no field output), reading t_c and the attached/rolling state from each run's
stdout and cells.csv, and summing one penalty per target. The search is a
coarse grid over the parameters, then SciPy's Nelder-Mead (bounded, on
coordinates scaled to [0, 1], N_mv rounded) started at the best grid point,
then a one-at-a-time sensitivity around the best set.

    benchmarks/calibrate.sh [-o OUT] [-j JOBS] [--ranks N] [--level L] [--grid SPEC ...]
                            [--max-evals N] [--optimize NAMES]
                            [--targets NAMES] [--sensitivity NAMES]
                            [--dry-run] [--exe CELLFRONT]

  -o OUT          results folder (default results/calibration)
  -j JOBS         runs at once, under nice -n 19 (default 2)
  --ranks N       MPI ranks per run (mpirun -np N; default 1): JOBS x N
                  cores in all. A run's t_c does not depend on N (to the
                  solver tolerance), so the cache is shared across N.
  --level L       finest mesh level of the front band (default 4, the scenes'
                  own); the markers scale with it, 192 * 2^(L - 4)
  --grid SPEC     replace a parameter's grid values, e.g. --grid N_mv=40,80
                  --grid d=3,6 (parameters not named keep their table grid)
  --max-evals N   parameter sets the local optimizer may evaluate (default
                  40; 0: no local search)
  --optimize NAMES  comma-separated numeric parameters the optimizer varies
                  (default: all numeric ones)
  --targets NAMES comma-separated target names (default: all); only their
                  scenes run
  --sensitivity NAMES  comma-separated parameters stepped one at a time
                  around the best set (default: all; '': none)
  --with-cached   also evaluate every set whose runs OUT/runs.csv holds in
                  full at this level (at no cost: earlier calls' grids and
                  optimizer steps join this call's tables and its best set)
  --dry-run       print the runs and each scene's parameter file; run nothing

Outputs in OUT: runs.csv (one row per finished run, keyed by parameter set,
level and scene: a killed calibration resumes without repeating them; a
failed run is repeated by the next call),
runs/SET/SCENE/ (case.prm, log, cells.csv of each run), summary.md (the
target table: target, achieved with the best set and with the uncalibrated
defaults; the best set of each modulus convention; every evaluated set's
penalties; the sensitivity table; the cost).

The objective is the sum of the targets' penalties. One currency for all of
them: e = ln(a / b) / ln(1.1), a log-ratio error counted in units of the
paper's 10 % tolerance, squared, so that a 10 % miss costs 1 wherever it is
and the optimizer sees a slope inside the tolerance band too. Weights:
  * each of the five statements of the paper counts once: Fig. 8a's three
    contact times are averaged (weight 1/3 each), not summed, so that the one
    statement with three numbers does not outweigh the others;
  * a run that stays attached where the paper's cell detaches is censored at
    its end time (t_c taken as the end time, a lower bound) and costs 1 more,
    a 10 % miss, since the truth may be anywhere above;
  * orderings ("t_c decreasing", "t_c increasing") ask for a step of at least
    5 % between neighbours, the resolution uncertainty of t_c
    (doc/detachment.md), with the shortfall in the same units, squared;
  * "log t_c near linear in tau_w": the root-mean-square residual of a
    straight-line fit of ln t_c, in the same units, squared (weight 1: a 10 %
    scatter about the line costs as much as a 10 % miss);
  * "rolling" (16:4:1 at 1.6 Pa): the contact must have moved forward by at
    least 1 um at both edges; the shortfall over 1 um, squared, at most 1;
  * a failed run (non-zero exit) costs 100: such a set is never best.
"""

import argparse
import csv
import hashlib
import itertools
import math
import os
import re
import shlex
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.optimize import minimize

ROOT = Path(__file__).resolve().parent.parent
PAPER_SCENES = ROOT / "prm" / "paper"
PAPER_EH = 250.0  # uN/m: the Eh of every target scene (Fig. 5's)
REFERENCE_MARKERS = 192  # markers at the scenes' level 4


# --------------------------------------------------------------------------
# The free parameters: one table. Numeric ones have bounds (the optimizer's
# box), a step (the sensitivity step and the optimizer's initial simplex) and
# a coarse grid; 'modulus' is a choice of convention, searched by the grid
# only. 'default' is the uncalibrated default (before 2026-12-15: 60
# microvilli, d = 5 um, Eq. 12); prm/detachment.prm now holds the calibrated set.
# --------------------------------------------------------------------------
@dataclass(frozen=True)
class Parameter:
    name: str
    entry: str  # the .prm entry, "subsection/name"
    default: object
    grid: tuple
    lower: float = None
    upper: float = None
    step: float = None
    integer: bool = False
    log_scale: bool = False  # optimizer coordinate ln(value)
    meaning: str = ""

    @property
    def numeric(self):
        return self.lower is not None


# Modulus conventions: the membrane law and cells/stiffness convention, with
# the paper's Eh as cells/membrane stiffness.
# eq12: Eq. 12 literally, neo-Hookean with Eh (small-strain modulus 3 Eh).
# bp: small-strain modulus Eh (the law parameter Eh/3), which the paper's
# claimed 4.6 % agreement with Breyiannis & Pozrikidis implies (issue
# "Capsule validation"). Sets run before this parameter existed set the
# stiffness to 83.3333 instead: the same law to 4e-7.
MODULUS_CONVENTIONS = {"eq12": ("neo-Hookean", "law parameter"),
                       "bp": ("neo-Hookean", "small-strain modulus")}

PARAMETERS = [
    Parameter("N_mv", "adhesion/number of microvilli", 60, (40, 60, 90),
              lower=20, upper=160, step=10, integer=True, log_scale=True,
              meaning="microvilli per cell"),
    Parameter("d", "adhesion/depth spacing", 5.0, (3.0, 5.0, 8.0),
              lower=1.0, upper=20.0, step=1.0, log_scale=True,
              meaning="depth spacing of the microvilli [um]"),
    Parameter("modulus", "cells/membrane stiffness", "eq12", ("eq12", "bp"),
              meaning="membrane modulus convention (" + ", ".join(
                  f"{k}: {law}, Eh the {c}" for k, (law, c)
                  in MODULUS_CONVENTIONS.items()) + ")"),
    Parameter("chord", "cells/contact chord", 6.5, (6.5,),
              lower=3.25, upper=9.75, step=0.65,
              meaning="initial contact chord l0 [um] (R = 6.5 um)"),
    Parameter("tolerance", "adhesion/formation tolerance", 0.0, (0.0,),
              lower=0.0, upper=1.0, step=0.1,
              meaning="bond-length tolerance: bonds form within (1 + it) l_b0"),
]
PARAMETER_BY_NAME = {p.name: p for p in PARAMETERS}
DEFAULTS = {p.name: p.default for p in PARAMETERS}


def normalized(values):
    """The set with integers rounded and reals to 4 significant digits, so
    that the cache key of a point the optimizer revisits is the same."""
    out = {}
    for p in PARAMETERS:
        v = values[p.name]
        if p.integer:
            v = int(round(v))
        elif p.numeric:
            v = float(f"{v:.4g}")
        out[p.name] = v
    return out


def set_key(values):
    return ";".join(f"{p.name}={values[p.name]}" for p in PARAMETERS)


def parameter_overrides(values, level):
    law, convention = MODULUS_CONVENTIONS[values["modulus"]]
    overrides = {
        "adhesion/number of microvilli": values["N_mv"],
        "adhesion/depth spacing": values["d"],
        "adhesion/formation tolerance": values["tolerance"],
        "cells/contact chord": values["chord"],
        "cells/membrane law": law,
        "cells/membrane stiffness": f"{PAPER_EH:.6g}",
        "cells/stiffness convention": convention,
        "mesh adaptation/maximum level": level,
        "cells/number of markers": int(round(REFERENCE_MARKERS * 2.0 ** (level - 4))),
    }
    return overrides


# --------------------------------------------------------------------------
# Scenes and targets (issue 8). A scene is a prm/paper/ file and the end time
# of its calibration run [s].
# --------------------------------------------------------------------------
SCENE_END_TIME = {
    "fig7a_tau0.4": 6e-3,
    "fig6d_mu16-4-1": 6e-3,
    "fig8a_Hc4R": 9e-3,
    "fig8a_Hc9R": 9e-3,
    "fig8a_Hc12R": 9e-3,
    "fig7a_tau0.8": 9e-3,
    "fig7a_tau1.6": 9e-3,
    "fig7a_tau2.4": 9e-3,
    "fig7a_tau3.2": 9e-3,
    "fig6d_mu1-1-1": 9e-3,
    "fig6d_mu2-1-1": 9e-3,
    "fig6d_mu8-4-1": 9e-3,
}
STOP_AFTER_DETACHMENT = 0.25e-3  # s: a cluster re-forming later undoes t_c
TOLERANCE = math.log(1.1)  # the paper's 10 %, the unit of every penalty
STEP_MARGIN = math.log(1.05) / TOLERANCE  # 5 %: the resolution of t_c
FAILED_PENALTY = 100.0
ROLL_DISTANCE_UM = 1.0


@dataclass
class RunResult:
    status: str  # ok or failed
    detached: bool = False
    t_c_ms: float = math.nan
    end_ms: float = math.nan
    bonded_start: int = 0
    bonded_end: int = 0
    formed: int = 0
    ruptures: int = 0
    trailing_advance_um: float = math.nan
    leading_advance_um: float = math.nan
    wall_s: float = 0.0
    cpu_s: float = 0.0

    def contact_time(self):
        """t_c, or the end time (a lower bound) if the cell stayed attached."""
        return self.t_c_ms if self.detached else self.end_ms

    def describe(self):
        if self.status != "ok":
            return "failed"
        return f"{self.t_c_ms:.3g} ms" if self.detached else f"> {self.end_ms:.3g} (attached)"


def error_units(a, b):
    """ln(a / b) in units of the 10 % tolerance."""
    return math.log(a / b) / TOLERANCE


@dataclass
class Evaluation:
    penalty: float
    achieved: str
    met: bool


@dataclass
class Target:
    name: str
    statement: str
    scenes: tuple
    judge: object  # function: {scene: RunResult} -> Evaluation

    def evaluate(self, results):
        if any(results[s].status != "ok" for s in self.scenes):
            return Evaluation(FAILED_PENALTY, "a run failed", False)
        return self.judge(results)


def judge_held(scene, minimum_ms):
    def judge(results):
        r = results[scene]
        if not r.detached:
            return Evaluation(0.0, f"attached at {r.end_ms:.3g} ms", True)
        return Evaluation(max(0.0, error_units(minimum_ms, r.t_c_ms)) ** 2,
                          f"detached at {r.t_c_ms:.3g} ms", False)
    return judge


def judge_contact_times(expected_ms):
    def judge(results):
        penalty, parts, met = 0.0, [], True
        for scene, t_ms in expected_ms.items():
            r = results[scene]
            t = r.contact_time()
            penalty += (error_units(t, t_ms) ** 2 + (0.0 if r.detached else 1.0)) / len(expected_ms)
            met &= r.detached and abs(t / t_ms - 1.0) <= 0.1
            parts.append(f"{scene.split('_')[1]} {r.describe()}")
        return Evaluation(penalty, ", ".join(parts), met)
    return judge


def judge_rolling(scene, minimum_ms):
    def judge(results):
        r = results[scene]
        if r.detached:
            return Evaluation(max(0.0, error_units(minimum_ms, r.t_c_ms)) ** 2 + 1.0,
                              f"detached at {r.t_c_ms:.3g} ms", False)
        advance = min(r.trailing_advance_um, r.leading_advance_um)
        if math.isnan(advance):
            advance = 0.0
        shortfall = min(1.0, max(0.0, 1.0 - advance / ROLL_DISTANCE_UM))
        return Evaluation(shortfall ** 2,
                          f"attached at {r.end_ms:.3g} ms, contact moved {advance:.2f} um "
                          f"({r.ruptures} broken, {r.formed} formed)",
                          advance >= ROLL_DISTANCE_UM)
    return judge


def ordering_penalty(results, scenes, sign):
    """Penalty and met flag for t_c strictly ordered along 'scenes' (sign -1:
    decreasing, +1: increasing), by steps of at least STEP_MARGIN."""
    penalty, met = 0.0, True
    for r in (results[s] for s in scenes):
        if not r.detached:
            penalty, met = penalty + 1.0, False
    times = [results[s].contact_time() for s in scenes]
    for a, b in zip(times, times[1:]):
        step = sign * error_units(b, a)
        penalty += max(0.0, STEP_MARGIN - step) ** 2
        met &= step >= STEP_MARGIN
    return penalty, met, times


def judge_shear_trend(scenes, stresses):
    def judge(results):
        penalty, met, times = ordering_penalty(results, scenes, -1)
        logs = np.log(times)
        slope, intercept = np.polyfit(stresses, logs, 1)
        rms = float(np.sqrt(np.mean((logs - (slope * np.asarray(stresses) + intercept)) ** 2)))
        penalty += (rms / TOLERANCE) ** 2
        met &= rms <= TOLERANCE
        achieved = ", ".join(f"{s:g} Pa {results[c].describe()}" for s, c in zip(stresses, scenes))
        return Evaluation(penalty, f"{achieved}; ln t_c rms off a line {100 * rms:.1f} %", met)
    return judge


def judge_increasing(scenes, labels):
    def judge(results):
        penalty, met, _ = ordering_penalty(results, scenes, +1)
        achieved = ", ".join(f"{l} {results[s].describe()}" for l, s in zip(labels, scenes))
        return Evaluation(penalty, achieved, met)
    return judge


SHEAR_SCENES = ("fig7a_tau0.8", "fig7a_tau1.6", "fig7a_tau2.4", "fig7a_tau3.2")
VISCOSITY_SCENES = ("fig6d_mu1-1-1", "fig6d_mu2-1-1", "fig6d_mu8-4-1")
FIG8A_MS = {"fig8a_Hc4R": 4.5, "fig8a_Hc9R": 6.0, "fig8a_Hc12R": 5.5}
TARGETS = [
    Target("held_0.4Pa", "0.4 Pa, Hc = 6R: attached for at least 6 ms (Fig. 7a text)",
           ("fig7a_tau0.4",), judge_held("fig7a_tau0.4", 6.0)),
    Target("fig8a_tc", "1.0 Pa: t_c = 4.5, 6.0, 5.5 ms at Hc = 4R, 9R, 12R, each within 10 % (Fig. 8a text)",
           tuple(FIG8A_MS), judge_contact_times(FIG8A_MS)),
    Target("rolling_16-4-1", "1.6 Pa, 16:4:1: not detached within 6 ms, rolling (Fig. 6d text)",
           ("fig6d_mu16-4-1",), judge_rolling("fig6d_mu16-4-1", 6.0)),
    Target("shear_trend", "t_c strictly decreasing over 0.8-3.2 Pa, ln t_c near linear (Fig. 7a)",
           SHEAR_SCENES, judge_shear_trend(SHEAR_SCENES, [0.8, 1.6, 2.4, 3.2])),
    Target("viscosity_order", "t_c increasing 1:1:1 < 2:1:1 < 8:4:1 at 1.6 Pa (Fig. 6d)",
           VISCOSITY_SCENES, judge_increasing(VISCOSITY_SCENES, ["1:1:1", "2:1:1", "8:4:1"])),
]


# --------------------------------------------------------------------------
# Running one scene with one parameter set.
# --------------------------------------------------------------------------
def prm_text(scene, values, level, run_dir):
    overrides = parameter_overrides(values, level)
    overrides.update({
        "simulation control/end time": f"{SCENE_END_TIME[scene]:g}",
        "simulation control/stop after detachment": f"{STOP_AFTER_DETACHMENT:g}",
        "simulation control/output interval": 0,
        "simulation control/progress interval": 0,
        "simulation control/output directory": str(run_dir),
    })
    lines = [f"# calibration run: {scene} with {set_key(values)}, level {level}",
             f"include {PAPER_SCENES / (scene + '.prm')}"]
    sections = {}
    for entry, value in overrides.items():
        section, name = entry.rsplit("/", 1)
        sections.setdefault(section, []).append(f"  set {name} = {value}")
    for section, entries in sections.items():
        lines += [f"subsection {section}"] + entries + ["end"]
    return "\n".join(lines) + "\n"


def parse_run(log_text, cells_csv, wall_s, cpu_s, exit_status):
    r = RunResult(status="ok" if exit_status == 0 else "failed", wall_s=wall_s, cpu_s=cpu_s)
    if m := re.search(r"cell 0: (\d+) bonded microvilli at the start", log_text):
        r.bonded_start = int(m.group(1))
    if m := re.search(r"cell 0: (\d+) bonded microvilli at the end; (\d+) clusters formed "
                      r"after the start, (\d+) broken", log_text):
        r.bonded_end, r.formed, r.ruptures = map(int, m.groups())
    elif r.status == "ok":
        r.status = "failed"  # no adhesion summary: the run did not finish
    if m := re.search(r"^detached: contact time t_c = \S+ \[1/k\] = (\S+) ms", log_text, re.M):
        r.detached, r.t_c_ms = True, float(m.group(1))
    rows = []
    if cells_csv.exists():
        with open(cells_csv) as f:
            rows = [row for row in csv.DictReader(line for line in f if not line.startswith("#"))
                    if row["cell"] == "0" and row["front"] == "membrane"]
    if rows:
        r.end_ms = float(rows[-1]["time"])
        edges = [(float(row["trailing_edge"]), float(row["leading_edge"]))
                 for row in rows if row["trailing_edge"]]
        if edges and rows[-1]["trailing_edge"]:
            r.trailing_advance_um = edges[-1][0] - edges[0][0]
            r.leading_advance_um = edges[-1][1] - edges[0][1]
    return r


RUN_FIELDS = ["set", "level", "scene", "status", "detached", "t_c_ms", "end_ms", "bonded_start",
              "bonded_end", "formed", "ruptures", "trailing_advance_um", "leading_advance_um",
              "wall_s", "cpu_s"]


class Runner:
    """Runs (set, scene) pairs in a pool of JOBS processes, caches every
    finished run in OUT/runs.csv and prints a progress line per run."""

    def __init__(self, out, exe, jobs, level, ranks=1):
        self.out, self.exe, self.jobs, self.level, self.ranks = out, exe, jobs, level, ranks
        self.cache_file = out / "runs.csv"
        self.cache = {}
        self.lock = threading.Lock()
        self.started = time.time()
        self.runs_done = 0  # runs executed by this call (not from the cache)
        self.cpu_s = 0.0
        self.best = (math.inf, None)
        if self.cache_file.exists():
            with open(self.cache_file) as f:
                for row in csv.DictReader(f):
                    # A failed run is run again by the next call: its cause
                    # (a parameter file edited under a running calibration,
                    # a killed process) may be gone.
                    if row["status"] != "failed":
                        self.cache[(row["set"], int(row["level"]), row["scene"])] = self.result_from_row(row)

    @staticmethod
    def result_from_row(row):
        return RunResult(status=row["status"], detached=row["detached"] == "True",
                         t_c_ms=float(row["t_c_ms"]), end_ms=float(row["end_ms"]),
                         bonded_start=int(row["bonded_start"]), bonded_end=int(row["bonded_end"]),
                         formed=int(row["formed"]), ruptures=int(row["ruptures"]),
                         trailing_advance_um=float(row["trailing_advance_um"]),
                         leading_advance_um=float(row["leading_advance_um"]),
                         wall_s=float(row["wall_s"]), cpu_s=float(row["cpu_s"]))

    def record(self, key, result):
        with self.lock:
            self.cache[key] = result
            new_file = not self.cache_file.exists()
            with open(self.cache_file, "a", newline="") as f:
                writer = csv.writer(f)
                if new_file:
                    writer.writerow(RUN_FIELDS)
                writer.writerow([key[0], key[1], key[2]] + [getattr(result, name) for name in RUN_FIELDS[3:]])

    def run_dir(self, values, scene):
        digest = hashlib.sha1(f"{set_key(values)};level={self.level}".encode()).hexdigest()[:10]
        return self.out / "runs" / digest / scene

    def run_one(self, values, scene):
        run_dir = self.run_dir(values, scene)
        run_dir.mkdir(parents=True, exist_ok=True)
        (run_dir / "set.txt").write_text(f"{set_key(values)};level={self.level}\n")
        prm = run_dir / "case.prm"
        prm.write_text(prm_text(scene, values, self.level, run_dir))
        log = run_dir / "log"
        env = dict(os.environ, OMP_NUM_THREADS="1", DEAL_II_NUM_THREADS="1")
        flags = os.O_WRONLY | os.O_CREAT | os.O_TRUNC
        start = time.time()
        command = [str(self.exe), str(prm)]
        if self.ranks > 1:
            # Open MPI refuses root without these; harmless otherwise.
            env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
            command = ["mpirun", "-np", str(self.ranks), "--oversubscribe"] + command
        pid = os.posix_spawnp("nice", ["nice", "-n", "19"] + command, env,
                              file_actions=[(os.POSIX_SPAWN_OPEN, 1, str(log), flags, 0o644),
                                            (os.POSIX_SPAWN_DUP2, 1, 2)])
        _, status, usage = os.wait4(pid, 0)
        wall = time.time() - start
        cpu = usage.ru_utime + usage.ru_stime
        return parse_run(log.read_text(errors="replace"), run_dir / "cells.csv",
                         round(wall, 1), round(cpu, 1), os.waitstatus_to_exitcode(status))

    def results(self, values, scenes):
        key = set_key(values)
        return {s: self.cache.get((key, self.level, s)) for s in scenes}

    def run(self, value_sets, scenes, on_set_done):
        """Runs every missing (set, scene); calls on_set_done(values) when all
        of a set's scenes are there."""
        pending = [(v, s) for v in value_sets for s in scenes
                   if (set_key(v), self.level, s) not in self.cache]
        remaining = {set_key(v): sum(1 for w, _ in pending if w is v) for v in value_sets}
        for v in value_sets:
            if remaining[set_key(v)] == 0:
                on_set_done(v)
        if not pending:
            return
        with ThreadPoolExecutor(max_workers=self.jobs) as pool:
            futures = {pool.submit(self.run_one, v, s): (v, s) for v, s in pending}
            for n, future in enumerate(as_completed(futures), 1):
                values, scene = futures[future]
                result = future.result()
                self.record((set_key(values), self.level, scene), result)
                self.runs_done += 1
                self.cpu_s += result.cpu_s
                remaining[set_key(values)] -= 1
                if remaining[set_key(values)] == 0:
                    on_set_done(values)
                elapsed = time.time() - self.started
                best = f"{self.best[0]:.3g}" if self.best[1] else "-"
                print(f"[{n}/{len(pending)} runs] {elapsed / 60:5.1f} min  {scene} "
                      f"({set_key(values)}): {result.describe()}, {result.wall_s:.0f} s;  "
                      f"best objective so far {best}", flush=True)


# --------------------------------------------------------------------------
# Objective and search.
# --------------------------------------------------------------------------
class Calibration:
    def __init__(self, runner, targets):
        self.runner = runner
        self.targets = targets
        self.scenes = sorted({s for t in targets for s in t.scenes}, key=list(SCENE_END_TIME).index)
        self.evaluated = {}  # set key -> (values, objective, {target: Evaluation})

    def score(self, values):
        results = self.runner.results(values, self.scenes)
        evaluations = {t.name: t.evaluate(results) for t in self.targets}
        objective = sum(e.penalty for e in evaluations.values())
        self.evaluated[set_key(values)] = (values, objective, evaluations)
        if objective < self.runner.best[0]:
            self.runner.best = (objective, values)
        return objective

    def evaluate(self, value_sets):
        value_sets = [normalized(v) for v in value_sets]
        unique = list({set_key(v): v for v in value_sets}.values())
        self.runner.run(unique, self.scenes, self.score)
        return [self.evaluated[set_key(v)][1] for v in value_sets]

    def best(self, predicate=lambda values: True):
        candidates = [e for e in self.evaluated.values() if predicate(e[0])]
        return min(candidates, key=lambda e: e[1]) if candidates else None


def values_from_key(key):
    """The parameter set of a cache key (set_key's inverse)."""
    values = {}
    for item in key.split(";"):
        name, _, text = item.partition("=")
        p = PARAMETER_BY_NAME[name]
        values[name] = int(text) if p.integer else float(text) if p.numeric else text
    return values


def complete_cached_sets(cache, level, scenes):
    """Every set with all the scenes' runs in the cache at this level."""
    keys = {k for k, lvl, _ in cache if lvl == level}
    return [values_from_key(k) for k in sorted(keys)
            if all((k, level, s) in cache for s in scenes)]


def grid_sets(grid):
    names = [p.name for p in PARAMETERS]
    return [dict(zip(names, combo)) for combo in itertools.product(*(grid[n] for n in names))]


def to_unit(p, v):
    if p.log_scale:
        return (math.log(v) - math.log(p.lower)) / (math.log(p.upper) - math.log(p.lower))
    return (v - p.lower) / (p.upper - p.lower)


def from_unit(p, u):
    u = min(1.0, max(0.0, u))
    if p.log_scale:
        return math.exp(math.log(p.lower) + u * (math.log(p.upper) - math.log(p.lower)))
    return p.lower + u * (p.upper - p.lower)


def local_search(calibration, start, names, max_evals):
    """Nelder-Mead in [0, 1]^n from 'start', the simplex one parameter step
    along each axis; the other parameters stay as in 'start'."""
    params = [PARAMETER_BY_NAME[n] for n in names]
    x0 = np.array([to_unit(p, start[p.name]) for p in params])
    simplex = [x0]
    for i, p in enumerate(params):
        x = x0.copy()
        step = to_unit(p, min(p.upper, start[p.name] + p.step)) - x0[i]
        if step <= 1e-9:
            step = to_unit(p, max(p.lower, start[p.name] - p.step)) - x0[i]
        x[i] += step
        simplex.append(x)

    def objective(x):
        values = dict(start, **{p.name: from_unit(p, u) for p, u in zip(params, x)})
        return calibration.evaluate([values])[0]

    return minimize(objective, x0, method="Nelder-Mead", bounds=[(0.0, 1.0)] * len(params),
                    options={"maxfev": max_evals, "initial_simplex": np.array(simplex),
                             "xatol": 1e-3, "fatol": 1e-3})


def sensitivity_sets(best_values, names):
    """One step of each named numeric parameter up (down at the upper
    bound), and the other modulus conventions if 'modulus' is named."""
    steps = []
    for p in (PARAMETER_BY_NAME[n] for n in names):
        if p.numeric:
            v = best_values[p.name] + p.step
            if v > p.upper:
                v = best_values[p.name] - p.step
            steps.append((f"{p.name} {best_values[p.name]} -> {normalized(dict(best_values, **{p.name: v}))[p.name]}",
                          dict(best_values, **{p.name: v})))
        else:
            for choice in p.grid:
                if choice != best_values[p.name]:
                    steps.append((f"{p.name} {best_values[p.name]} -> {choice}",
                                  dict(best_values, **{p.name: choice})))
    return steps


# --------------------------------------------------------------------------
# Summary.
# --------------------------------------------------------------------------
def describe_set(values):
    return ", ".join(f"{p.name} = {values[p.name]}" for p in PARAMETERS)


def write_summary(path, calibration, defaults, best, per_convention, sensitivity, cost, args):
    targets = calibration.targets
    overall = calibration.best()
    lines = [f"# Calibration summary (level {args.level})", "",
             f"Command: `benchmarks/calibrate.sh {shlex.join(sys.argv[1:])}`", "",
             f"Best set of the grid and the local search: {describe_set(best[0])}; objective {best[1]:.3g} "
             "(the target table and the sensitivity are about it).",
             f"Best of every evaluated set, the sensitivity's included: {describe_set(overall[0])}; "
             f"objective {overall[1]:.3g}.",
             f"The uncalibrated defaults (before 2026-12-15): {describe_set(defaults[0])}; objective {defaults[1]:.3g}.", "",
             "## Targets", "",
             "| target | paper | achieved with the best set | penalty | met | achieved with the uncalibrated defaults | penalty | met |",
             "|---|---|---|---|---|---|---|---|"]
    for t in targets:
        b, d = best[2][t.name], defaults[2][t.name]
        lines.append(f"| {t.name} | {t.statement} | {b.achieved} | {b.penalty:.3g} | {'yes' if b.met else 'no'} "
                     f"| {d.achieved} | {d.penalty:.3g} | {'yes' if d.met else 'no'} |")
    lines += ["", "## The best set of each modulus convention", "",
              "| convention | best set | objective | targets met |", "|---|---|---|---|"]
    for convention, entry in per_convention.items():
        if entry:
            met = ", ".join(t.name for t in targets if entry[2][t.name].met) or "none"
            lines.append(f"| {convention} | {describe_set(entry[0])} | {entry[1]:.3g} | {met} |")
    lines += ["", "## Every evaluated set (penalty per target)", "",
              "| set | " + " | ".join(t.name for t in targets) + " | objective |",
              "|---|" + "---|" * (len(targets) + 1)]
    for values, objective, evaluations in sorted(calibration.evaluated.values(), key=lambda e: e[1]):
        lines.append(f"| {describe_set(values)} | "
                     + " | ".join(f"{evaluations[t.name].penalty:.3g}" for t in targets)
                     + f" | {objective:.3g} |")
    if sensitivity:
        lines += ["", "## Sensitivity around the best set (one parameter step at a time)", "",
                  "Change of each target's penalty, and t_c of each scene [ms] (\">\": attached at the end "
                  "time, a lower bound).", "",
                  "| step | " + " | ".join(f"d penalty {t.name}" for t in targets) + " | d objective |",
                  "|---|" + "---|" * (len(targets) + 1)]
        for label, values in sensitivity:
            entry = calibration.evaluated[set_key(normalized(values))]
            lines.append(f"| {label} | " + " | ".join(
                f"{entry[2][t.name].penalty - best[2][t.name].penalty:+.3g}" for t in targets)
                + f" | {entry[1] - best[1]:+.3g} |")
        scenes = calibration.scenes
        lines += ["", "| set | " + " | ".join(scenes) + " |", "|---|" + "---|" * len(scenes)]
        rows = [("best", best[0])] + [(label, normalized(v)) for label, v in sensitivity]
        for label, values in rows:
            results = calibration.runner.results(values, scenes)
            lines.append(f"| {label} | " + " | ".join(results[s].describe() for s in scenes) + " |")
    lines += ["", "## Cost", ""] + cost
    path.write_text("\n".join(lines) + "\n")


def parse_arguments():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("-o", "--out", default=str(ROOT / "results" / "calibration"))
    parser.add_argument("-j", "--jobs", type=int, default=2)
    parser.add_argument("--ranks", type=int, default=1)
    parser.add_argument("--level", type=int, default=4)
    parser.add_argument("--grid", action="append", default=[], metavar="NAME=V1,V2")
    parser.add_argument("--max-evals", type=int, default=40)
    parser.add_argument("--optimize", default=",".join(p.name for p in PARAMETERS if p.numeric))
    parser.add_argument("--targets", default=",".join(t.name for t in TARGETS))
    parser.add_argument("--sensitivity", default=",".join(p.name for p in PARAMETERS))
    parser.add_argument("--with-cached", action="store_true")
    parser.add_argument("--dry-run", action="store_true")
    parser.add_argument("--exe", default=str(ROOT / "build" / "cellfront"))
    args = parser.parse_args()
    grid = {p.name: p.grid for p in PARAMETERS}
    for spec in args.grid:
        name, _, values = spec.partition("=")
        p = PARAMETER_BY_NAME.get(name)
        if p is None or not values:
            parser.error(f"--grid {spec}: expected NAME=V1,V2 with NAME one of {', '.join(PARAMETER_BY_NAME)}")
        grid[name] = tuple(int(v) if p.integer else float(v) if p.numeric else v for v in values.split(","))
        if not p.numeric and not set(grid[name]) <= set(MODULUS_CONVENTIONS):
            parser.error(f"--grid {spec}: conventions are {', '.join(MODULUS_CONVENTIONS)}")
    args.grid = grid
    names = {t.name for t in TARGETS}
    args.targets = [t.strip() for t in args.targets.split(",") if t.strip()]
    if not args.targets or not set(args.targets) <= names:
        parser.error(f"--targets: choose from {', '.join(sorted(names))}")
    args.sensitivity = [n.strip() for n in args.sensitivity.split(",") if n.strip()]
    for n in args.sensitivity:
        if n not in PARAMETER_BY_NAME:
            parser.error(f"--sensitivity {n}: not a parameter")
    args.optimize = [n.strip() for n in args.optimize.split(",") if n.strip()]
    for n in args.optimize:
        if n not in PARAMETER_BY_NAME or not PARAMETER_BY_NAME[n].numeric:
            parser.error(f"--optimize {n}: not a numeric parameter")
    return args


def main():
    args = parse_arguments()
    out = Path(args.out).resolve()
    targets = [t for t in TARGETS if t.name in args.targets]
    grid = [normalized(v) for v in grid_sets(args.grid)]
    defaults = normalized(DEFAULTS)
    sets = grid + ([defaults] if set_key(defaults) not in {set_key(v) for v in grid} else [])
    runner = Runner(out, Path(args.exe).resolve(), args.jobs, args.level, args.ranks)
    calibration = Calibration(runner, targets)
    if args.with_cached:
        known = {set_key(v) for v in sets}
        cached = [v for v in complete_cached_sets(runner.cache, args.level, calibration.scenes)
                  if set_key(normalized(v)) not in known]
        sets += [normalized(v) for v in cached]

    print(f"{len(PARAMETERS)} parameters, {len(targets)} targets, {len(calibration.scenes)} scenes per set, "
          f"level {args.level}; grid of {len(grid)} sets (+ the uncalibrated defaults)")
    if args.dry_run:
        for v in sets:
            for s in calibration.scenes:
                cached = (set_key(v), args.level, s) in runner.cache
                print(f"run {s} with {set_key(v)}{' (cached)' if cached else ''}")
        for s in calibration.scenes:
            print(f"\n--- {s}: parameter file of the first set ---")
            print(prm_text(s, sets[0], args.level, runner.run_dir(sets[0], s)), end="")
        return
    if not runner.exe.exists():
        sys.exit(f"no executable {runner.exe}: build it (cmake --build build --target cellfront)")
    out.mkdir(parents=True, exist_ok=True)

    print("== grid", flush=True)
    calibration.evaluate(sets)
    start = calibration.best()
    print(f"best grid point: {describe_set(start[0])}, objective {start[1]:.3g}", flush=True)

    if args.max_evals > 0 and args.optimize:
        print(f"== Nelder-Mead over {', '.join(args.optimize)}, at most {args.max_evals} sets", flush=True)
        result = local_search(calibration, start[0], args.optimize, args.max_evals)
        print(f"optimizer: {result.message} ({result.nfev} sets asked)", flush=True)
    best = calibration.best()
    print(f"best set: {describe_set(best[0])}, objective {best[1]:.3g}", flush=True)

    sensitivity = []
    if args.sensitivity:
        print("== sensitivity", flush=True)
        sensitivity = sensitivity_sets(best[0], args.sensitivity)
        calibration.evaluate([v for _, v in sensitivity])

    per_convention = {c: calibration.best(lambda v, c=c: v["modulus"] == c) for c in MODULUS_CONVENTIONS}
    rows = [calibration.runner.cache[(set_key(v), args.level, s)]
            for v, _, _ in calibration.evaluated.values() for s in calibration.scenes]
    wall = time.time() - runner.started
    cost = [f"* This call: {runner.runs_done} runs executed ({len(rows) - runner.runs_done} "
            f"from the cache), {runner.cpu_s:.0f} CPU s, {wall:.0f} s wall, {args.jobs} jobs.",
            f"* All {len(calibration.evaluated)} evaluated sets: {len(rows)} runs, "
            f"{sum(r.cpu_s for r in rows):.0f} CPU s; per run {np.mean([r.wall_s for r in rows]):.1f} s wall, "
            f"{np.mean([r.cpu_s for r in rows]):.1f} CPU s (mean); per set "
            f"{sum(r.cpu_s for r in rows) / len(calibration.evaluated):.0f} CPU s."]
    for s in calibration.scenes:
        scene_rows = [calibration.runner.cache[(set_key(v), args.level, s)] for v, _, _ in calibration.evaluated.values()]
        cost.append(f"* {s}: {np.mean([r.cpu_s for r in scene_rows]):.1f} CPU s per run (mean of {len(scene_rows)})")
    write_summary(out / "summary.md", calibration, calibration.evaluated[set_key(defaults)], best,
                  per_convention, sensitivity, cost, args)
    print("\n".join(cost))
    print(f"summary: {out / 'summary.md'}")


if __name__ == "__main__":
    main()
