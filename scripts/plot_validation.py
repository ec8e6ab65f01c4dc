#!/usr/bin/python3
"""Plots the rows of a `velum validate` run: one PNG per case with each checked row's error
against its tolerance (log scale), pass in green, fail in red; bounds (at-least / at-most) as
the margin to the bound; reported rows in grey, labelled "reported" (no verdict).
Usage: plot_validation.py DIR quick|full [CASE ...]   (written by `velum validate`; reads
DIR/<case>[-quick]-rows.csv and writes DIR/<case>[-quick]-checks.png)."""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def number(text):
    try:
        return float(text)
    except ValueError:
        return math.nan


def plot(path, png, title):
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return
    fig, ax = plt.subplots(figsize=(9, 0.45 * len(rows) + 1.2))
    labels = []
    for k, r in enumerate(rows):
        kind, verdict = r["kind"], r["verdict"]
        ref, val, err, tol = (number(r[c]) for c in ("reference", "value", "error", "tolerance"))
        label = r["quantity"]
        if kind in ("at-least", "at-most"):
            # Distance to the bound in decades; the bound is the black tick at 1.
            # at-least: value/bound, at-most: bound/value; > 1 holds. A zero bound or value
            # has no ratio: shown as 1e3 (holds) or 1e-3 (fails).
            if kind == "at-least" and ref > 0:
                bar = val / ref
            elif kind == "at-most" and ref > 0 and val > 0:
                bar = ref / val
            else:
                bar = 1e3 if verdict == "pass" else 1e-3
            tick = 1.0
            label += f" ({'≥' if kind == 'at-least' else '≤'} {ref:.3g})"
        else:
            bar, tick = err, tol
        bar = max(bar, 1e-16) if math.isfinite(bar) else math.nan
        color = {"pass": "tab:green", "FAIL": "tab:red"}.get(verdict, "grey")
        ax.barh(k, bar, color=color)
        if verdict == "reported":
            label += " [reported]"
        elif math.isfinite(tick) and tick > 0:
            ax.plot([tick, tick], [k - 0.4, k + 0.4], color="black", lw=2)
        labels.append(label)
    ax.set_yticks(range(len(rows)))
    ax.set_yticklabels(labels, fontsize=7)
    ax.invert_yaxis()
    ax.set_xscale("log")
    ax.set_xlabel("error (bar) and tolerance (black tick); bounds: value/bound ratio vs 1; "
                  "grey: reported, no verdict", fontsize=7)
    ax.set_title(title)
    ax.grid(True, axis="x", alpha=0.3)
    fig.tight_layout()
    fig.savefig(png, dpi=90)
    plt.close(fig)
    print(f"wrote {png}")


def main():
    if len(sys.argv) < 3 or sys.argv[2] not in ("quick", "full"):
        print(__doc__)
        return 2
    folder, quick, wanted = sys.argv[1], sys.argv[2] == "quick", sys.argv[3:]
    suffix = "-quick" if quick else ""
    if not wanted:
        end = f"{suffix}-rows.csv"
        wanted = sorted(n[: -len(end)] for n in os.listdir(folder)
                        if n.endswith(end) and (quick or not n.endswith("-quick-rows.csv")))
    for case in wanted:
        path = os.path.join(folder, f"{case}{suffix}-rows.csv")
        if os.path.exists(path):
            plot(path, os.path.join(folder, f"{case}{suffix}-checks.png"),
                 f"{case}{' (quick)' if quick else ''}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
