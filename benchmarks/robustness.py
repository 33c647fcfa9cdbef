#!/usr/bin/python3
"""How far each numerical parameter moves a detachment scene's predictions.

Each --vary names one parameter of the scene and the values it is to take
(halved and doubled, say). The study runs the scene itself (the base) and
every variant over the same microvillus placements, as ensembles of
benchmarks/ensemble.py, and compares each variant with the base placement by
placement: the mean of the paired differences, its standard error over the
placements, and that mean relative to the base's mean over the same
placements. It does so for t_c, the first rupture and the time by which half
of the initially bonded microvilli have broken (ensemble.py's measures).
Pairing removes the scatter over placements, which is what the mean of one
ensemble carries, so two or three placements already bound a change of a
few per cent.

    benchmarks/robustness.py SCENE.prm -o FOLDER --rotations A,B,.. \\
                             --vary 'SECTION/NAME=V1,V2' [--vary ...] [--limit PERCENT]
                             [-j JOBS] [--ranks R] [--checkpoint-minutes M] [--exe CELLFRONT]
    benchmarks/robustness.py --resume FOLDER [--vary ...] [-j JOBS] [--ranks R] [--exe CELLFRONT]
    benchmarks/robustness.py --report FOLDER      (the table only, nothing run)

--vary takes the parameter's path as the program prints it
(`cellfront --print-parameters 3 short`), checked against that list before
anything runs, and a comma-separated list of values, given as they would be
written in the file. The base value is read from SCENE.prm and its includes,
else from the program's defaults. With --resume, --vary adds variants to the
study (their members join the queue after those left).

Folder: FOLDER/robustness.json (scene, placements, variants, program);
FOLDER/base/ and one folder per variant, each an ensemble of
benchmarks/ensemble.py (`ensemble.py --report FOLDER/VARIANT` prints its
statistics) whose scene.prm includes SCENE.prm and sets the one parameter.
All members of all variants share one queue of JOBS runs at a time, the
base's first; a killed study continues with --resume, each member from its
checkpoint. At the end, FOLDER/robustness.md and robustness.csv.

A variant is within the limit when the mean change of t_c is below --limit
per cent (default 3) of the base's mean t_c over the same placements. Only
placements at which both the base and the variant detach are paired; one
that detaches in only one of them is listed.
"""

import argparse
import csv
import importlib.util
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

STATE_FILE = "robustness.json"
COMPARED = [("t_c", "t_c"), ("first_rupture", "first rupture"), ("half_broken", "half broken")]


def load_ensemble_module():
    path = Path(__file__).resolve().parent / "ensemble.py"
    spec = importlib.util.spec_from_file_location("cellfront_ensemble", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


ensemble = load_ensemble_module()


def fail(message):
    sys.exit(f"robustness: error: {message}")


def program_defaults(exe, dimension):
    """{'section/.../entry': default} of the program, for a scene of this
    dimension."""
    try:
        text = subprocess.run([exe, "--print-parameters", dimension, "short"], check=True,
                              capture_output=True, text=True).stdout
    except (OSError, subprocess.CalledProcessError) as e:
        fail(f"--exe = '{exe}': cannot print its parameters ({e})")
    with tempfile.NamedTemporaryFile("w", suffix=".prm", delete=False) as f:
        f.write(text)
    try:
        return ensemble.scene_entries(f.name)
    finally:
        os.unlink(f.name)


def parse_variation(text, defaults, dimension):
    path, sep, values = text.partition("=")
    path = "/".join(" ".join(part.split()) for part in path.split("/"))
    values = [v.strip() for v in values.split(",") if v.strip()]
    if not sep or not values:
        fail(f"--vary = '{text}': 'SECTION/NAME=V1,V2,...'")
    if path not in defaults:
        entry = path.rsplit("/", 1)[-1]
        near = [p for p in defaults if entry in p.rsplit("/", 1)[-1]][:4]
        fail(f"--vary = '{text}': the program has no parameter '{path}'"
             + (f" (did you mean {', '.join(repr(p) for p in near)}?)" if near else "")
             + f"; `cellfront --print-parameters {dimension} short` lists them")
    return path, values


def variant_name(path, value):
    entry = re.sub(r"[^A-Za-z0-9.+-]+", "_", path.rsplit("/", 1)[-1]).strip("_")
    return f"{entry}={re.sub(r'[^A-Za-z0-9.+-]+', '_', value)}"


def variant_prm(scene, path, value):
    sections = path.split("/")
    lines = [f"include {scene}"]
    for depth, section in enumerate(sections[:-1]):
        lines.append("  " * depth + f"subsection {section}")
    lines.append("  " * (len(sections) - 1) + f"set {sections[-1]} = {value}")
    for depth in reversed(range(len(sections) - 1)):
        lines.append("  " * depth + "end")
    return "\n".join(lines) + "\n"


def add_variants(folder, study, texts, exe):
    """Appends the variants of the --vary texts to the study and makes their
    folders (an ensemble each, ensemble.py's layout)."""
    scene = Path(study["scene"])
    entries = ensemble.scene_entries(scene)
    dimension = entries.get("dimension", "2")
    defaults = program_defaults(exe, dimension)
    added = []
    for text in texts:
        path, values = parse_variation(text, defaults, dimension)
        base_value = entries.get(path, defaults[path])
        for value in values:
            name = variant_name(path, value)
            if any(v["name"] == name for v in study["variants"] + added):
                fail(f"--vary: '{path} = {value}' is in the study already")
            added.append({"name": name, "parameter": path, "value": value, "base_value": base_value})
    if not study["variants"]:
        added.insert(0, {"name": "base", "parameter": None, "value": None})
    for v in added:
        sub = folder / v["name"]
        sub.mkdir(parents=True, exist_ok=True)
        variant_scene = sub / "scene.prm"
        variant_scene.write_text(variant_prm(scene, v["parameter"], v["value"]) if v["parameter"]
                                 else f"include {scene}\n")
        state = {"scene": str(variant_scene), "rotations": study["rotations"], "period_deg": 360.0, "exe": exe,
                 "members": study["members"], "contact_time": study["contact_time"],
                 "created": time.strftime("%Y-%m-%d %H:%M:%S")}
        for name, angle in zip(study["members"], study["rotations"]):
            member = sub / name
            member.mkdir(exist_ok=True)
            (member / "member.prm").write_text(ensemble.member_prm(variant_scene, angle, member / "output", 0,
                                                                   study.get("checkpoint_minutes", 5)))
            ensemble.write_status(member, {"rotation_deg": angle, "state": "new"})
        (sub / ensemble.STATE_FILE).write_text(json.dumps(state, indent=1) + "\n")
        study["variants"].append(v)
    (folder / STATE_FILE).write_text(json.dumps(study, indent=1) + "\n")


def create(a, default_exe):
    scene = Path(a.scene).resolve()
    if not scene.is_file():
        fail(f"SCENE = '{a.scene}': no such file")
    folder = Path(a.output).resolve()
    if (folder / STATE_FILE).exists():
        fail(f"-o = '{a.output}': already holds a study; continue it with --resume {a.output}")
    if not a.rotations:
        fail("a new study needs --rotations A,B,.. (the same placements for every variant)")
    try:
        rotations = [float(x) for x in a.rotations.split(",")]
    except ValueError:
        fail(f"--rotations = '{a.rotations}': comma-separated angles in degrees")
    if any(not -360 <= r <= 360 for r in rotations):
        fail("--rotations: angles in [-360, 360] deg (adhesion/microvillus lattice rotation)")
    if not a.vary:
        fail("a new study needs at least one --vary 'SECTION/NAME=V1,V2'")
    if not 0 < a.limit < 100:
        fail(f"--limit = '{a.limit}': a percentage in (0, 100)")
    if a.checkpoint_minutes <= 0:
        fail(f"--checkpoint-minutes = '{a.checkpoint_minutes}': positive (members resume from their checkpoints)")
    exe = str(Path(a.exe or default_exe).resolve())
    if not os.access(exe, os.X_OK):
        fail(f"--exe = '{exe}': not an executable program")
    width = max(2, len(str(len(rotations) - 1)))
    study = {"scene": str(scene), "rotations": rotations,
             "members": [f"member-{k:0{width}d}" for k in range(len(rotations))], "variants": [], "exe": exe,
             "limit_percent": a.limit, "contact_time": a.contact_time, "checkpoint_minutes": a.checkpoint_minutes,
             "created": time.strftime("%Y-%m-%d %H:%M:%S")}
    # add_variants() checks every --vary before it makes a folder.
    add_variants(folder, study, a.vary, exe)
    return folder, study, exe


def run(folder, study, exe, jobs, ranks, retry_failed):
    queue = []
    for v in study["variants"]:
        for m in study["members"]:
            member = folder / v["name"] / m
            pid = ensemble.alive_elsewhere(member)
            if pid:
                fail(f"{v['name']}/{m} is still running as process {pid} (from an earlier call)")
            st = ensemble.read_status(member).get("state")
            if not (st == "done" or (st == "failed" and not retry_failed)):
                queue.append(f"{v['name']}/{m}")
    total = len(study["variants"]) * len(study["members"])
    print(f"robustness: {folder}: {len(study['variants'])} variants x {len(study['members'])} placements, "
          f"{total - len(queue)} members kept, {len(queue)} to run ({jobs} at once); program {exe}", flush=True)
    runner = ensemble.Ensemble(folder, {"members": [f"{v['name']}/{m}" for v in study["variants"]
                                                    for m in study["members"]]}, jobs, ranks, exe, 60)
    runner.run(queue)


def measures(folder, study):
    """{variant: [member measures or None per placement]}; writes each
    variant's ensemble tables."""
    result = {}
    for v in study["variants"]:
        sub = folder / v["name"]
        state = json.loads((sub / ensemble.STATE_FILE).read_text())
        per_member = {}
        for m in study["members"]:
            if ensemble.read_status(sub / m).get("state") == "done":
                try:
                    per_member[m] = ensemble.member_measures(sub / m, state["contact_time"])
                except (OSError, ValueError, KeyError, IndexError) as e:
                    print(f"robustness: {v['name']}/{m}: cannot read its results ({e})", flush=True)
                    per_member[m] = None
        ensemble.write_tables(sub, state, per_member)
        result[v["name"]] = [per_member.get(m) for m in study["members"]]
    return result


def paired(base, variant, key):
    """(n, mean difference, its standard error, base mean over the pairs)."""
    pairs = [(b[key], w[key]) for b, w in zip(base, variant)
             if b and w and b[key] is not None and w[key] is not None]
    n = len(pairs)
    if n == 0:
        return 0, None, None, None
    d = [w - b for b, w in pairs]
    mean = sum(d) / n
    se = math.sqrt(sum((x - mean) ** 2 for x in d) / (n - 1) / n) if n > 1 else None
    return n, mean, se, sum(b for b, _ in pairs) / n


def report(folder, study):
    results = measures(folder, study)
    base = results["base"]
    limit = study["limit_percent"]
    fmt = lambda x, digits=4: "-" if x is None else f"{x:.{digits}g}"
    rows, md = [], []
    md.append(f"Robustness of `{study['scene']}` over {len(study['rotations'])} placements "
              f"(`adhesion/microvillus lattice rotation` {', '.join(f'{r:g}' for r in study['rotations'])} deg), "
              f"program `{study['exe']}`. Change = the variant minus the base at the same placement, mean "
              f"+- standard error over the placements, and relative to the base's mean; "
              f"'within' = |mean change of t_c| < {limit:g}% of the base's.")
    md.append("")
    head = ["parameter", "value (base)", "done", "t_c [ms]"]
    for _, label in COMPARED:
        head += [f"{label}: change [ms]", "relative"]
    head.append("within")
    md.append("| " + " | ".join(head) + " |")
    md.append("|" + "---|" * len(head))
    for v in study["variants"]:
        ms = results[v["name"]]
        done = sum(1 for m in ms if m)
        t_c = ensemble.statistics([m["t_c"] for m in ms if m and m["t_c"] is not None])
        t_c_text = (f"{t_c['mean']:.4g} +- {fmt(t_c['se'] if not math.isnan(t_c['se']) else None, 2)}"
                    if t_c["n"] else "-")
        cells = [v["parameter"] or "(the scene)", f"{v['value']} ({v['base_value']})" if v["parameter"] else "",
                 f"{done}/{len(ms)}", t_c_text]
        row = {"variant": v["name"], "parameter": v["parameter"] or "", "value": v["value"] or "",
               "base_value": v.get("base_value", ""), "done": done, "t_c_mean_ms": fmt(t_c.get("mean"), 6)}
        verdict = ""
        for key, _ in COMPARED:
            if not v["parameter"]:
                cells += ["", ""]
                continue
            n, mean, se, base_mean = paired(base, ms, key)
            rel = 100 * mean / base_mean if n else None
            cells.append("-" if not n else f"{mean:+.4g}" + (f" +- {se:.2g}" if se is not None else "") + f" (n = {n})")
            cells.append("-" if rel is None else f"{rel:+.2f}%")
            row.update({f"{key}_pairs": n, f"{key}_change_ms": fmt(mean, 6), f"{key}_change_se_ms": fmt(se, 6),
                        f"{key}_change_percent": fmt(rel, 6)})
            if key == "t_c" and n:
                verdict = "yes" if abs(rel) < limit else "no"
        if v["parameter"]:
            unpaired = [r for r, b, w in zip(study["rotations"], base, ms)
                        if b and w and (b["t_c"] is None) != (w["t_c"] is None)]
            if unpaired:
                verdict += f" (detached in only one at {', '.join(f'{r:g}' for r in unpaired)} deg)"
            failed = [m for m in study["members"]
                      if ensemble.read_status(folder / v["name"] / m).get("state") == "failed"]
            if failed:
                verdict += f" ({len(failed)} failed: see {v['name']}/{failed[0]}/log)"
            elif done < len(ms) or sum(1 for m in base if m) < len(base):
                verdict += " (incomplete)"
        cells.append(verdict.strip())
        row["within_limit"] = verdict.strip()
        rows.append(row)
        md.append("| " + " | ".join(cells) + " |")
    text = "\n".join(md) + "\n"
    (folder / "robustness.md").write_text(text)
    fields = ["variant", "parameter", "value", "base_value", "done", "t_c_mean_ms"]
    for key, _ in COMPARED:
        fields += [f"{key}_pairs", f"{key}_change_ms", f"{key}_change_se_ms", f"{key}_change_percent"]
    fields.append("within_limit")
    with open(folder / "robustness.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields, restval="", lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
    print(text, end="")
    print(f"robustness: tables in {folder}/robustness.md and robustness.csv")
    return all(all(results[v["name"]]) for v in study["variants"])


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("scene", nargs="?", help="the scene's parameter file (a new study)")
    p.add_argument("-o", "--output", help="the study's folder (a new study)")
    p.add_argument("--resume", metavar="FOLDER", help="continue the study in FOLDER")
    p.add_argument("--report", metavar="FOLDER", help="write and print the table of FOLDER; run nothing")
    p.add_argument("--rotations", help="comma-separated placements [deg], the same for every variant")
    p.add_argument("--vary", action="append", metavar="'SECTION/NAME=V1,V2'", help="a parameter and its values")
    p.add_argument("--limit", type=float, default=3.0, help="per cent of the base's t_c (default 3)")
    p.add_argument("-j", "--jobs", type=int, default=1, help="members at once (default 1)")
    p.add_argument("--ranks", type=int, default=1, help="MPI ranks per member (default 1)")
    p.add_argument("--checkpoint-minutes", type=float, default=5, help="checkpoint every M minutes (default 5)")
    p.add_argument("--contact-time", type=float, default=1.0, help="ensemble.py's --contact-time [ms]")
    p.add_argument("--retry-failed", action="store_true", help="with --resume: rerun failed members too")
    p.add_argument("--exe", help="the cellfront program (default: build/cellfront beside benchmarks/)")
    a = p.parse_args()
    default_exe = str(Path(__file__).resolve().parent.parent / "build" / "cellfront")
    if sum(x is not None for x in (a.scene, a.resume, a.report)) != 1:
        fail("give one of SCENE.prm (with -o FOLDER), --resume FOLDER or --report FOLDER")
    if a.jobs < 1:
        fail(f"-j = '{a.jobs}': at least 1")
    if a.ranks < 1:
        fail(f"--ranks = '{a.ranks}': at least 1")
    if a.scene:
        if not a.output:
            fail("a new study needs -o FOLDER")
        folder, study, exe = create(a, default_exe)
    else:
        folder = Path(a.resume or a.report).resolve()
        try:
            study = json.loads((folder / STATE_FILE).read_text())
        except (OSError, ValueError):
            fail(f"'{a.resume or a.report}': no study there ({STATE_FILE} missing or unreadable)")
        exe = str(Path(a.exe or study["exe"]).resolve())
        if a.resume and exe != study["exe"]:
            print(f"robustness: --exe {exe} is not the program the study was made with ({study['exe']}); "
                  f"the members run from here on use it", flush=True)
        if a.vary:
            if not a.resume:
                fail("--vary adds variants to a study with --resume, not with --report")
            add_variants(folder, study, a.vary, exe)
    if not a.report:
        if not os.access(exe, os.X_OK):
            fail(f"--exe = '{exe}': not an executable program")
        run(folder, study, exe, a.jobs, a.ranks, a.retry_failed)
    return 0 if report(folder, study) else 1


if __name__ == "__main__":
    sys.exit(main())
