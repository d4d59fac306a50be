#!/usr/bin/env python3
"""Draws the pictures of one run folder from its own outputs (metrics.json, timeseries.csv,
figure_data.json); tillage_run and soil_dem_node call it when a run ends.

    tools/plot_run.py RUN_DIR

Writes into RUN_DIR, as they apply to the run:
  loads.png    a tillage pass: draft, vertical and lateral force and the depth against time, the
               steady window the metrics average over shaded, each mean drawn across it
  surface.png  surface metrics: the profile across the travel at each station before and after
               the pass, the worked strip's edges and the ridge's band marked
  bonds.png    a bonded bed: where the pass broke bonds along the travel, and the crushing rate of
               slabs of the work zone against the run's crushing_rate_pct
  heap.png     the repose rig: the heap's surface at each azimuth and its fitted flank
  history.png  a scene without a pass: kinetic energy and mean height against time
Pictures of an earlier run that this one does not draw are removed. Exit 1 when an input is
missing or unreadable.
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from atomic_write import save_figure_atomically  # noqa: E402

PICTURES = ("loads.png", "surface.png", "bonds.png", "heap.png", "history.png")
FORCES = (("draft_N", "draft", "draft_force_N_mean"), ("vertical_N", "vertical", "vertical_force_N_mean"),
          ("lateral_N", "lateral", "lateral_force_N_mean"))


def read_series(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in (rows[0].keys() if rows else [])}


def title(fig, data, what):
    fig.suptitle(f"{data['scenario']} ({data['profile']}): {what}", fontsize=11)


def save(fig, run_dir, name):
    save_figure_atomically(fig, os.path.join(run_dir, name), dpi=110)
    plt.close(fig)


def loads(run_dir, data, metrics, series):
    t0 = data["run_start_s"]
    t = [x - t0 for x in series["time_s"]]
    fig, (ax, ad) = plt.subplots(2, 1, figsize=(8, 6), sharex=True, gridspec_kw={"height_ratios": [3, 1]})
    window = data.get("load_window_s")
    for column, label, mean_key in FORCES:
        line, = ax.plot(t, series[column], lw=1, label=label)
        if window and mean_key in metrics:
            ax.hlines(metrics[mean_key], window[0], window[1], colors=line.get_color(), linestyles="--", lw=1.5)
    if window:
        for a in (ax, ad):
            a.axvspan(window[0], window[1], color="0.85", zorder=0)
        ax.text(window[0], ax.get_ylim()[1], " steady window (means dashed)", va="top", fontsize=8)
    ax.axhline(0, color="0.5", lw=0.5)
    ax.set_ylabel("soil on the implement (N)")
    ax.legend(loc="upper left", fontsize=8)
    ad.plot(t, [1000 * d for d in series["depth_m"]], color="k", lw=1)
    ad.set_ylabel("depth (mm)")
    ad.set_xlabel("time since the pass started (s)")
    title(fig, data, f"loads; draft {metrics.get('draft_force_N_mean', float('nan')):.0f} N over the window")
    save(fig, run_dir, "loads.png")


def mm(values, surface):
    return [1000 * (v - surface) if v is not None else math.nan for v in values]


def surface(run_dir, data, metrics):
    sp = data["surface_profiles"]
    y = [1000 * v for v in sp["y"]]
    stations = sp["stations"]
    fig, axes = plt.subplots(len(stations), 1, figsize=(8, 1.6 * len(stations) + 1), sharex=True, squeeze=False)
    flat = sp["flatness_y"]
    for ax, st in zip(axes[:, 0], stations):
        ax.plot(y, mm(st["before"], data["surface_height"]), color="0.6", lw=2.5, alpha=0.7, label="before")
        ax.plot(y, mm(st["after"], data["surface_height"]), color="saddlebrown", lw=1.2, label="after")
        if flat[1] > flat[0]:
            ax.axvspan(1000 * flat[0], 1000 * flat[1], color="0.93", zorder=0)
        if st["strip"]:
            for edge in st["strip"]:
                ax.axvline(1000 * edge, color="tab:blue", ls="--", lw=1)
        if "ridge" in data:
            ax.axvspan(1000 * data["ridge"]["y"][0], 1000 * data["ridge"]["y"][1], color="tab:orange", alpha=0.2, zorder=0)
        ax.axhline(0, color="0.5", lw=0.5)
        ax.set_ylabel(f"x {1000 * st['x']:.0f} mm", fontsize=8)
    axes[0, 0].legend(loc="upper right", fontsize=8)
    axes[-1, 0].set_xlabel("y across the travel (mm); height above the prepared surface (mm)")
    notes = []
    if "strip_width_mm" in metrics:
        notes.append(f"strip {metrics['strip_width_mm']:.0f} mm (edges dashed)")
    if "surface_flatness_mm" in metrics:
        notes.append(f"flatness {metrics['surface_flatness_mm']:.1f} mm (grey band)")
    if "ridge_height_mm" in metrics:
        notes.append(f"ridge {metrics['ridge_height_mm']:.0f} mm (orange band)")
    title(fig, data, "surface before and after; " + ", ".join(notes))
    save(fig, run_dir, "surface.png")


def bonds(run_dir, data, metrics):
    b = data["bonds"]
    fig, (ax, ar) = plt.subplots(2, 1, figsize=(8, 5.5), sharex=True)
    edges = [1000 * x for x in b["break_x"]]
    ax.stairs(b["breaks"], edges, fill=True, color="tab:red", alpha=0.7)
    ax.set_ylabel("bonds broken")
    for a in (ax, ar):
        a.axvspan(1000 * b["zone_x"][0], 1000 * b["zone_x"][1], color="0.9", zorder=0)
    rates = [r if r is not None else math.nan for r in b["slab_crushing_rate_pct"]]
    ar.stairs(rates, [1000 * x for x in b["slab_x"]], color="k", lw=1.5, label="slabs of the work zone")
    if "crushing_rate_pct" in metrics:
        ar.axhline(metrics["crushing_rate_pct"], color="tab:red", ls="--", lw=1, label="crushing_rate_pct")
    ar.set_ylim(0, 105)
    ar.set_ylabel("bonds broken (%)")
    ar.set_xlabel("x along the travel (mm), where the bond broke / where its grains started")
    ar.legend(loc="lower right", fontsize=8)
    title(fig, data, f"{b['broken_in_pass']} bonds broken along the travel (work zone grey)")
    save(fig, run_dir, "bonds.png")


def heap(run_dir, data, metrics):
    h = data["heap"]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    lo, hi = h["fit_r"]
    for a in h["azimuths"]:
        r = [1000 * v for v in a["r"]]
        z = [1000 * v if v is not None else math.nan for v in a["z"]]
        dots = ax.plot(r, z, ".", ms=4, label=f"{a['azimuth_deg']:.0f} deg: "
                       f"{math.degrees(math.atan(abs(a['slope']))):.1f} deg")[0]
        ax.plot([1000 * lo, 1000 * hi], [1000 * (a["intercept"] + a["slope"] * x) for x in (lo, hi)],
                color=dots.get_color(), lw=2)
    ax.axvspan(1000 * lo, 1000 * hi, color="0.92", zorder=0)
    ax.axvline(1000 * h["foot_radius"], color="0.5", ls=":", lw=1)
    ax.set_xlabel("distance from the funnel's axis (mm); fit range grey, foot dotted")
    ax.set_ylabel("surface above the base (mm)")
    ax.set_xlim(0, 1000 * 1.3 * h["foot_radius"])
    ax.set_ylim(bottom=0)
    ax.legend(fontsize=8)
    title(fig, data, f"heap, angle of repose {h['angle_deg']:.1f} deg (fitted flanks)")
    save(fig, run_dir, "heap.png")


def history(run_dir, data, series):
    fig, (ak, az) = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
    ak.semilogy(series["time_s"], [max(e, 1e-15) for e in series["kinetic_energy_J"]], lw=1)
    ak.set_ylabel("kinetic energy (J)")
    az.plot(series["time_s"], [1000 * z for z in series["mean_height_m"]], lw=1)
    az.set_ylabel("mean height (mm)")
    az.set_xlabel("time (s)")
    title(fig, data, "kinetic energy and mean height")
    save(fig, run_dir, "history.png")


def main(run_dir):
    try:
        with open(os.path.join(run_dir, "figure_data.json")) as f:
            data = json.load(f)
        with open(os.path.join(run_dir, "metrics.json")) as f:
            metrics = json.load(f)["metrics"]
        series = read_series(os.path.join(run_dir, "timeseries.csv"))
    except (OSError, ValueError, KeyError) as e:
        print(f"plot_run: {run_dir}: {e}", file=sys.stderr)
        return 1
    drawn = []
    if data["kind"] == "tillage":
        loads(run_dir, data, metrics, series)
        drawn.append("loads.png")
        if "surface_profiles" in data:
            surface(run_dir, data, metrics)
            drawn.append("surface.png")
        if "bonds" in data:
            bonds(run_dir, data, metrics)
            drawn.append("bonds.png")
    else:
        history(run_dir, data, series)
        drawn.append("history.png")
    if data.get("heap"):
        heap(run_dir, data, metrics)
        drawn.append("heap.png")
    for name in PICTURES:
        if name not in drawn and os.path.exists(os.path.join(run_dir, name)):
            os.remove(os.path.join(run_dir, name))
    print("plot_run: " + ", ".join(os.path.join(run_dir, n) for n in drawn))
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
