#!/usr/bin/env python3
"""Plots of the accuracy evaluation, from the CSV files of evaluate_accuracy.

    plot_accuracy.py RESULTS_DIR

writes into RESULTS_DIR:
  f1_vs_noise.png         F1 at 2 s against noise, one panel per synthetic
                          shape, one line per method (the shape of the
                          thesis' Figures 4.4 and 4.5);
  junctions_vs_noise.png  junction recall against noise, shapes with junctions;
  abc.png                 mean F1 at 2 s on the labelled ABC clouds, when run.
"""
import csv
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")  # headless
import matplotlib.pyplot as plt  # noqa: E402

STYLE = {  # method key: (label, colour, marker)
    "ellipsoid": ("ellipsoid (default)", "#c0392b", "o"),
    "parametric": ("ellipsoid, fitted parametric curves", "#8e44ad", "D"),
    "ellipsoid_no_t": ("ellipsoid, no T-joining", "#e67e22", "s"),
    "sphere": ("growing sphere", "#2471a3", "^"),
    "sphere_no_t": ("growing sphere, no T-joining", "#5dade2", "v"),
    "vcm": ("CGAL VCM", "#555555", "x"),
}


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(row, key):
    try:
        return float(row[key])
    except (KeyError, ValueError):
        return float("nan")


def series(rows, value):
    """{shape: {method: [(noise, value)]}}, sorted by noise."""
    out = defaultdict(lambda: defaultdict(list))
    for r in rows:
        v = number(r, value)
        if v == v:  # not NaN
            out[r["set"]][r["method"]].append((number(r, "noise_percent"), v))
    for shape in out.values():
        for points in shape.values():
            points.sort()
    return out


def panels(data, ylabel, filename, title):
    shapes = list(data.keys())
    if not shapes:
        return
    columns = min(3, len(shapes))
    rows = (len(shapes) + columns - 1) // columns
    fig, axes = plt.subplots(rows, columns, figsize=(4.2 * columns, 3.3 * rows), squeeze=False)
    for i, shape in enumerate(shapes):
        ax = axes[i // columns][i % columns]
        for method, points in data[shape].items():
            label, colour, marker = STYLE.get(method, (method, None, "."))
            ax.plot([p[0] for p in points], [p[1] for p in points], marker=marker, color=colour, label=label)
        ax.set_title(shape)
        ax.set_xlabel("noise, % of the bounding-box diagonal")
        ax.set_ylabel(ylabel)
        ax.set_ylim(-0.02, 1.02)
        ax.grid(alpha=0.3)
    for j in range(len(shapes), rows * columns):
        axes[j // columns][j % columns].axis("off")
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(labels), fontsize="small")
    fig.suptitle(title)
    fig.tight_layout(rect=(0, 0.06, 1, 0.96))
    fig.savefig(filename, dpi=100)
    plt.close(fig)


def abc_bars(rows, filename):
    means = defaultdict(list)  # (set, method) -> F1 values
    for r in rows:
        means[(r["set"], r["method"])].append(number(r, "f1_2s"))
    sets = sorted({k[0] for k in means})
    methods = [m for m in STYLE if any((s, m) in means for s in sets)]
    if not sets or not methods:
        return
    fig, ax = plt.subplots(figsize=(6, 3.3))
    width = 0.8 / len(methods)
    for j, m in enumerate(methods):
        label, colour, _ = STYLE[m]
        values = [sum(means[(s, m)]) / len(means[(s, m)]) if means[(s, m)] else 0 for s in sets]
        ax.bar([i + j * width for i in range(len(sets))], values, width, label=label, color=colour)
    ax.set_xticks([i + 0.4 - width / 2 for i in range(len(sets))])
    ax.set_xticklabels(sets)
    ax.set_ylabel("mean F1 at 2 s")
    ax.set_ylim(0, 1)
    ax.legend(fontsize="small")
    ax.set_title("Labelled ABC clouds")
    fig.tight_layout()
    fig.savefig(filename, dpi=100)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    synthetic = os.path.join(out, "accuracy_synthetic.csv")
    if not os.path.exists(synthetic):
        sys.exit("plot_accuracy: no " + synthetic)
    rows = read(synthetic)
    panels(series(rows, "f1_2s"), "F1 at 2 s", os.path.join(out, "f1_vs_noise.png"),
           "Curve samples within 2 average spacings of the truth")
    with_junctions = [r for r in rows if number(r, "junctions_truth") > 0 and r["method"] != "vcm"]
    panels(series(with_junctions, "junction_recall"), "junction recall", os.path.join(out, "junctions_vs_noise.png"),
           "Ground-truth junctions with an output junction within 4 s")
    abc = os.path.join(out, "accuracy_abc.csv")
    if os.path.exists(abc):
        abc_bars(read(abc), os.path.join(out, "abc.png"))
    print("plot_accuracy: plots in " + out)


if __name__ == "__main__":
    main()
