#!/usr/bin/python3
"""Draw the source paper's Figs. 3c, 5, 6a/6d, 7a, 7d and 8a from cellfront output.

    /usr/bin/python3 tools/plot_detachment.py [SWEEP_DIR] [FIGURE_DIR]

SWEEP_DIR is the output of benchmarks/detachment_sweep.sh (default
results/detachment_sweep); its case tau1.6 is the scene of Fig. 5. Figures
go to FIGURE_DIR (default doc/figures) as PNG. Uses Debian's
python3-matplotlib, -numpy and -h5py (run with /usr/bin/python3).
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sweep = sys.argv[1] if len(sys.argv) > 1 else "results/detachment_sweep"
figures = sys.argv[2] if len(sys.argv) > 2 else "doc/figures"
os.makedirs(figures, exist_ok=True)


def summary():
    with open(os.path.join(sweep, "summary.csv")) as f:
        return {row["case"]: row for row in csv.DictReader(f)}


def contact_time(row, end_ms=None):
    """t_c [ms] and True, or the run's end time and False if the cell stayed
    attached."""
    if row["detached"] == "yes":
        return float(row["t_c_ms"]), True
    return float(row.get("end_ms") or end_ms), False


def time_series(case):
    """cells.csv of a case: the membrane rows as columns of floats."""
    rows = []
    with open(os.path.join(sweep, case, "cells.csv")) as f:
        lines = [line for line in f if not line.startswith("#")]
    for row in csv.DictReader(lines):
        if row["front"] == "membrane":
            rows.append(row)
    columns = {}
    for key in rows[0]:
        if key in ("front",):
            continue
        columns[key] = np.array(
            [float(r[key]) if r[key] not in ("", "nan") else math.nan for r in rows]
        )
    return columns


def profiles(case, index):
    """membrane-NNNNN.csv of a case: (time label, columns of the membrane)."""
    name = os.path.join(sweep, case, "membrane-%05d.csv" % index)
    with open(name) as f:
        header = f.readline().strip("# \n")
        lines = [line for line in f if not line.startswith(("#", ";"))]
    rows = [r for r in csv.DictReader(lines) if r["front"].endswith("membrane")]
    columns = {
        key: np.array([float(r[key]) for r in rows]) for key in rows[0] if key != "front"
    }
    return header.split(";")[0], columns


def save(fig, name):
    fig.tight_layout()
    fig.savefig(os.path.join(figures, name), dpi=120)
    plt.close(fig)
    print("wrote", os.path.join(figures, name))


# Fig. 3c: equilibrium bond density and force of one microvillus against the
# base-to-wall distance, for the separate springs of the paper (eq. 16) and
# the single microvillus-bond spring k_s = k_b k_mv / (k_b + k_mv) of
# Khismatullin and Truskey. Table 1 values, SI units.
def figure_3c():
    N_l, N_r = 1e4 * 1e12, 1e3 * 1e12
    k_f0, k_r0 = 1e-11, 1.0
    k_b, k_ts, k_mv = 5300e-6, 100e-6, 210e-6
    r_mv, l_mv0, l_b0 = 0.1e-6, 0.5e-6, 0.1e-6
    kT = 1.4e-23 * 310.0

    def equilibrium(strain, sigma):
        kf = k_f0 * math.exp(-k_ts * strain**2 / (2 * kT))
        kr = k_r0 * math.exp(min(700.0, (sigma - k_ts) * strain**2 / (2 * kT)))
        b = kf * (N_l + N_r) + kr
        c = kf * N_l * N_r
        if b > 1e150:  # the smaller root, without overflow
            return c / b
        # the smaller root in the form that does not cancel
        return 2 * c / (b + math.sqrt(b * b - 4 * kf * c))

    l_x = np.linspace(0.45e-6, 1.0e-6, 400)
    separate_N, separate_F, single_N, single_F = [], [], [], []
    k_s = k_b * k_mv / (k_b + k_mv)
    for lx in l_x:
        l_b = (k_mv * (lx - l_mv0) + k_b * l_b0) / (k_mv + k_b)
        N = equilibrium(l_b - l_b0, k_b)
        separate_N.append(N)
        separate_F.append(N * math.pi * r_mv**2 * k_b * (l_b - l_b0))
        x = lx - l_mv0 - l_b0  # the single spring's extension
        N = equilibrium(x, k_s)
        single_N.append(N)
        single_F.append(N * math.pi * r_mv**2 * k_s * x)
    fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.6))
    a.plot(l_x * 1e6, np.array(separate_N) * 1e-12, label="separate springs (paper)")
    a.plot(l_x * 1e6, np.array(single_N) * 1e-12, "--", label="microvillus-bond spring")
    a.set_xlabel("l_x [um]")
    a.set_ylabel("equilibrium N_b [1/um^2]")
    a.legend()
    b.plot(l_x * 1e6, np.array(separate_F) * 1e12, label="separate springs (paper)")
    b.plot(l_x * 1e6, np.array(single_F) * 1e12, "--", label="microvillus-bond spring")
    b.set_xlabel("l_x [um]")
    b.set_ylabel("force on one microvillus [pN]")
    b.legend()
    save(fig, "fig3c_equilibrium_bonds.png")


# Fig. 5: the base scene: shapes over time, D_c and theta_c, u_c and the
# contact length, and the elastic and adhesion forces along the membrane.
def figure_5(case="tau1.6"):
    try:
        import h5py
    except ImportError:
        h5py = None
    ts = time_series(case)
    fig, axes = plt.subplots(2, 2, figsize=(10, 7))
    a = axes[0][0]
    if h5py is not None:
        with h5py.File(os.path.join(sweep, case, "fronts.h5"), "r") as f:
            groups = sorted(f.keys())
            for g in groups[:: max(1, len(groups) // 6)]:
                x = f[g]["cell_0_membrane"][()]
                x = np.vstack([x, x[:1]])
                a.plot(x[:, 0], x[:, 1], label="%.2f ms" % f[g].attrs["time"])
    a.axhline(0, color="k", lw=2)
    a.set_aspect("equal")
    a.set_xlabel("x [um]")
    a.set_ylabel("y [um]")
    a.legend(fontsize=7)
    a.set_title("(a) cell shape")
    a = axes[0][1]
    a.plot(ts["time"], ts["D"], label="D_c")
    a.plot(ts["time"], ts["theta"] / math.pi, label="theta_c / pi")
    a.set_xlabel("t [ms]")
    a.legend()
    a.set_title("(d) deformation")
    a = axes[1][0]
    a.plot(ts["time"], ts["u_c"] * 1e-3, label="u_c [mm/s]")
    a.plot(ts["time"], ts["contact_length"], label="contact length [um]")
    a.plot(ts["time"], ts["bonded_microvilli"], label="bonded microvilli")
    a.set_xlabel("t [ms]")
    a.legend()
    a.set_title("(e) cell velocity and adhesion")
    a = axes[1][1]
    # The last output at which the cell still adheres.
    index, chosen = 0, None
    while os.path.exists(os.path.join(sweep, case, "membrane-%05d.csv" % index)):
        label, p = profiles(case, index)
        if "f_adhesion_x" in p and np.any(p["f_adhesion_x"] ** 2 + p["f_adhesion_y"] ** 2 > 0):
            chosen = (label, p)
        index += 1
    label, p = chosen if chosen else profiles(case, index - 1)
    elastic = np.hypot(p["f_x"], p["f_y"])
    a.plot(p["s"], elastic, label="|elastic force|")
    if "f_adhesion_x" in p:
        a.plot(p["s"], np.hypot(p["f_adhesion_x"], p["f_adhesion_y"]), label="|adhesion force|")
    a.set_xlabel("arc length s [um] (counter-clockwise)")
    a.set_ylabel("force per marker and depth [uN/m]")
    a.legend()
    a.set_title("(c) forces along the membrane, " + label)
    save(fig, "fig5_detachment.png")


def bar_contact_times(ax, cases, labels, rows):
    values, attached = [], []
    for c in cases:
        t, detached = contact_time(rows[c]) if c in rows else (math.nan, True)
        values.append(t)
        attached.append(not detached)
    bars = ax.bar(range(len(cases)), values, color=["C1" if a else "C0" for a in attached])
    for b, a in zip(bars, attached):
        if a:
            ax.text(b.get_x() + b.get_width() / 2, b.get_height(), "attached (> %g ms)" % b.get_height(),
                    ha="center", va="bottom", fontsize=8)
    ax.set_xticks(range(len(cases)))
    ax.set_xticklabels(labels)
    ax.set_ylabel("contact time t_c [ms]")


def figure_6(rows):
    fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.6))
    bar_contact_times(a, ["Eh25", "tau1.6", "Eh2500"], ["25", "250", "2500"], rows)
    a.set_xlabel("Eh [uN/m]")
    a.set_title("(a) membrane stiffness, 1.6 Pa")
    bar_contact_times(
        b,
        ["mu1-1-1", "mu2-1-1", "tau1.6", "mu8-4-1", "mu16-4-1"],
        ["1:1:1", "2:1:1\n(nucleus)", "-:2:1", "8:4:1", "16:4:1"],
        rows,
    )
    b.set_xlabel("mu2 : mu1 : mu0")
    b.set_title("(d) viscosities, 1.6 Pa")
    save(fig, "fig6_cell_properties.png")


def figure_7a(rows):
    fig, a = plt.subplots(figsize=(5, 3.6))
    taus = [0.4, 0.8, 1.6, 2.4, 3.2]
    for suffix, label, marker in (("", "full inflow from t = 0", "o"), ("_ramped", "inflow ramped up over 1 ms", "s")):
        t, det = [], []
        for tau in taus:
            c = "tau%s%s" % (tau, suffix)
            if c in rows:
                v, d = contact_time(rows[c])
                t.append(v)
                det.append(d)
            else:
                t.append(math.nan)
                det.append(True)
        line = a.semilogy(taus, t, marker + "-", label=label)[0]
        for x, v, d in zip(taus, t, det):
            if not d:
                a.annotate("attached\n(> %g ms)" % v, (x, v), fontsize=7,
                           color=line.get_color(), textcoords="offset points", xytext=(4, -18 if suffix else 4))
    a.set_xlabel("wall shear stress tau_w [Pa]")
    a.set_ylabel("contact time t_c [ms]")
    a.legend()
    save(fig, "fig7a_shear_stress.png")


# Fig. 7d: the fluid's tangential stress along the membrane near t = 1 ms for
# each wall shear stress (full inflow from t = 0).
def figure_7d(rows):
    fig, a = plt.subplots(figsize=(6, 3.6))
    for tau in [0.4, 0.8, 1.6, 2.4, 3.2]:
        case = "tau%s" % tau
        if case not in rows:
            continue
        # The output nearest to 1 ms (outputs fall at step counts), its
        # time in the legend.
        nearest = None
        index = 0
        while os.path.exists(os.path.join(sweep, case, "membrane-%05d.csv" % index)):
            label, p = profiles(case, index)
            t = float(label.split("=")[1].split()[0])
            if nearest is None or abs(t - 1.0) < abs(nearest[0] - 1.0):
                nearest = (t, p)
            index += 1
        if nearest is not None:
            t, p = nearest
            a.plot(p["s"], p["fluid_tangential_stress"], label="%s Pa (t = %.2f ms)" % (tau, t))
    a.set_xlabel("arc length s [um] (counter-clockwise from marker 0)")
    a.set_ylabel("fluid tangential stress [Pa]")
    a.set_title("along the membrane near t = 1 ms")
    a.legend(fontsize=8)
    save(fig, "fig7d_membrane_shear_stress.png")


def figure_8a(rows):
    fig, a = plt.subplots(figsize=(5, 3.6))
    H, t, det = [], [], []
    for h in [3, 4, 6, 9, 12]:
        c = "Hc%dR_tau1.0" % h
        if c in rows:
            v, d = contact_time(rows[c])
            H.append(h)
            t.append(v)
            det.append(d)
    a.plot(H, t, "-", color="C0")
    a.plot([h for h, d in zip(H, det) if d], [v for v, d in zip(t, det) if d], "o", color="C0", label="detached")
    a.plot([h for h, d in zip(H, det) if not d], [v for v, d in zip(t, det) if not d], "^", color="C1",
           label="attached at the end of the run")
    a.set_xlabel("channel height Hc / R")
    a.set_ylabel("contact time t_c [ms]")
    a.set_title("tau_w = 1.0 Pa")
    a.legend()
    save(fig, "fig8a_channel_height.png")


figure_3c()
if os.path.exists(os.path.join(sweep, "summary.csv")):
    rows = summary()
    if "tau1.6" in rows:
        figure_5()
    figure_6(rows)
    figure_7a(rows)
    figure_7d(rows)
    figure_8a(rows)
