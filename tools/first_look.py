#!/usr/bin/env python3
"""A first look at a run without ParaView: one frame of its ParaView series (tillage_run --vtk)
drawn with matplotlib - the bin's soil coloured by layer with the implement where it is, and a
slice across the travel behind the implement, where an inverted layer shows.

    tools/first_look.py RUN_DIR [--time T] [--out PNG]

T: the frame nearest T s (default: the last). PNG: RUN_DIR/first_look.png by default.
`make demo` draws it for the plough pass; docs/figures/first_look.png is one such picture.
"""
import argparse
import json
import os
import sys
import xml.etree.ElementTree as ET

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402
import numpy as np  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader  # noqa: E402

from atomic_write import save_figure_atomically  # noqa: E402

# Tag 0: a grain whose centre was above the prepared surface (no layer); 1, 2, ...: bed.layers.
LAYER_COLOURS = {0: "#9a9a9a", 1: "#6b4226", 2: "#b5835a", 3: "#e0c9a6", 4: "#7a8c5a"}


def frames(run_dir):
    root = ET.parse(os.path.join(run_dir, "run.pvd")).getroot()
    out = {}
    for d in root.iter("DataSet"):
        out.setdefault(float(d.get("timestep")), {})[d.get("name")] = os.path.join(run_dir, d.get("file"))
    return out


def read(path):
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def points(data):
    return vtk_to_numpy(data.GetPoints().GetData()) if data.GetNumberOfPoints() else np.zeros((0, 3))


def triangles(data):
    polys = vtk_to_numpy(data.GetPolys().GetConnectivityArray()) if data.GetNumberOfPolys() else np.zeros(0, int)
    return polys.reshape(-1, 3)


def draw(run_dir, time, out):
    series = frames(run_dir)
    t = min(series, key=lambda s: abs(s - time)) if time is not None else max(series)
    parts = series[t]
    soil = read(parts["particles"])
    x = points(soil)
    layer = vtk_to_numpy(soil.GetPointData().GetArray("layer")).astype(int)
    tools = read(parts["tools"])
    tx, tri = points(tools), triangles(tools)
    colours = np.array([LAYER_COLOURS.get(k, "#888888") for k in layer])

    fig = plt.figure(figsize=(12, 4.4))
    # Seen from above: the grains drawn lowest first, so each place shows the layer on top; the
    # implement's parts in or near the soil over them (frames and masts higher up are left out).
    ax = fig.add_subplot(1, 2, 1)
    lo, hi = x.min(axis=0), x.max(axis=0)
    order = np.argsort(x[:, 2])
    radius = vtk_to_numpy(soil.GetPointData().GetArray("radius"))
    points_per_m = 72.0 * 5.0 / max(hi[0] - lo[0], 1e-9)
    ax.scatter(x[order, 0], x[order, 1], c=colours[order], s=(2.0 * radius[order] * points_per_m) ** 2, linewidths=0)
    if len(tri):
        corners = tx[tri]
        near = (corners[:, :, 2].max(axis=1) < hi[2] + 0.1) & (corners[:, :, 0].min(axis=1) > lo[0] - 0.05)
        ax.add_collection(PolyCollection(corners[near][:, :, :2], facecolor="#4f6d8f", edgecolor="none", alpha=0.35))
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    ax.set_xlabel("x along the travel (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"t = {t:.2f} s from above: the layer on top, the implement (blue)", fontsize=10)

    # A slice across the travel 0.1 m behind the implement's rearmost point.
    ax2 = fig.add_subplot(1, 2, 2)
    x_cut = (tx[:, 0].min() - 0.1) if len(tx) else 0.5 * (x[:, 0].min() + x[:, 0].max())
    band = np.abs(x[:, 0] - x_cut) < 0.02
    scale = 72.0 / fig.dpi * (ax2.get_window_extent().width / max(np.ptp(x[:, 1]), 1e-9))
    ax2.scatter(x[band, 1], x[band, 2], c=colours[band], s=(radius[band] * scale) ** 2 * 3.0, linewidths=0)
    ax2.set_aspect("equal")
    ax2.set_xlabel("y across the travel (m)")
    ax2.set_ylabel("z (m)")
    ax2.set_title(f"slice at x = {x_cut:.2f} m, behind the implement", fontsize=10)
    ax.axvline(x_cut, color="k", ls="--", lw=0.8)
    with open(os.path.join(run_dir, "figure_data.json")) as f:
        names = json.load(f).get("layers", [])
    handles = [plt.Line2D([], [], ls="", marker="o", color=LAYER_COLOURS.get(k + 1, "#888888"), label=n)
               for k, n in enumerate(names)]
    if (layer == 0).any():
        handles.append(plt.Line2D([], [], ls="", marker="o", color=LAYER_COLOURS[0], label="above the prepared surface"))
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    if handles:
        fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=9, frameon=False)
    save_figure_atomically(fig, out, dpi=100)
    print(f"first_look: {out} (frame at t = {t:.3f} s)")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir")
    ap.add_argument("--time", type=float, default=None)
    ap.add_argument("--out", default=None)
    a = ap.parse_args()
    if not os.path.exists(os.path.join(a.run_dir, "run.pvd")):
        print(f"first_look: {a.run_dir}/run.pvd missing: run tillage_run with --vtk", file=sys.stderr)
        return 1
    draw(a.run_dir, a.time, a.out or os.path.join(a.run_dir, "first_look.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
