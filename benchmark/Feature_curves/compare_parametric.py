#!/usr/bin/env python3
"""The fitted parametric curves against the polylines they came from, F1 at 2 s.

    compare_parametric.py [--abc ABC_DIR] DRAW_DIR [DRAW_DIR ...]

Each DRAW_DIR is an output folder of evaluate_accuracy run with a different
--draw (its accuracy_synthetic.csv): one sample per draw of the noise of each
synthetic run.  ABC_DIR holds an accuracy_abc.csv: one sample per labelled
ABC model.  For each run the script prints the mean F1 of the polylines, the
mean difference parametric - polylines with its standard error (paired: the
two come from the same detection), the smallest difference and how many
samples are below zero.  One draw decides a single shape's F1 by a few
hundredths, so a difference within about two standard errors of zero is not
a finding.

Only the standard library: it runs with any python3.
"""
import csv
import math
import os
import sys
from collections import defaultdict


def read(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def paired(rows, key):
    """{run: [(polylines F1, parametric F1), ...]} from rows keyed by `key`."""
    f1 = {}
    for r in rows:
        if r["method"] in ("ellipsoid", "parametric") and r["f1_2s"] != "":
            f1[key(r) + (r["method"],)] = float(r["f1_2s"])
    runs = defaultdict(list)
    for k, polylines in f1.items():
        if k[-1] != "ellipsoid" or k[:-1] + ("parametric",) not in f1:
            continue
        *run, sample, _ = k
        runs[tuple(run)].append((polylines, f1[k[:-1] + ("parametric",)]))
    return runs


def summary(pairs):
    d = [p - q for q, p in pairs]
    n = len(d)
    mean = sum(d) / n
    se = math.sqrt(sum((x - mean) ** 2 for x in d) / (n - 1) / n) if n > 1 else float("nan")
    polylines = sum(q for q, _ in pairs) / n
    return polylines, mean, se, min(d), sum(x < 0 for x in d), n


def main(args):
    abc = []
    if args[:1] == ["--abc"] and len(args) >= 2:
        abc = read(os.path.join(args[1], "accuracy_abc.csv"))
        if not abc:
            sys.exit("compare_parametric: no accuracy_abc.csv in " + args[1])
        args = args[2:]
    synthetic = []
    for i, d in enumerate(args):
        rows = read(os.path.join(d, "accuracy_synthetic.csv"))
        if not rows:
            sys.exit("compare_parametric: no accuracy_synthetic.csv in " + d)
        for r in rows:
            r["sample"] = str(i)
        synthetic += rows
    runs = paired(synthetic, lambda r: (r["set"], r["noise_percent"], r["sample"]))
    runs.update(paired(abc, lambda r: (r["set"] + " (mean of models)", "", r["model"])))
    print("| run | samples | polylines (mean) | parametric - polylines | smallest | below zero |")
    print("|---|---|---|---|---|---|")
    for run in sorted(runs):
        polylines, mean, se, low, below, n = summary(runs[run])
        name = run[0] + (" " + run[1] + "%" if run[1] else "")
        print(f"| {name} | {n} | {polylines:.4f} | {mean:+.4f} ± {se:.4f} | {low:+.4f} | {below} |")


if __name__ == "__main__":
    if len(sys.argv) < 2 or sys.argv[1] in ("-h", "--help"):
        sys.exit(__doc__)
    main(sys.argv[1:])
