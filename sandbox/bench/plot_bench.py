#!/usr/bin/env python3
"""Plots of `sandbox bench`: speed against error per scene, and cost against size.

Usage: python3 plot_bench.py DIR   (DIR holds bench.csv and scaling.csv; the plots go
to DIR/plots/). The bench runs this itself after it has measured; run it again to
redraw from the same CSV files. Needs matplotlib (Debian: python3-matplotlib).
"""

import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FLOOR = 1e-16  # errors at round-off are drawn here (a log axis has no 0)

METRIC_LABELS = {
    "max_joint_error_run": "largest joint error over the run (m)",
    "max_joint_error_end": "largest joint error at the end (m)",
    "energy_drift": "largest |E - E0| / E scale over the run",
}

TETHER_MARKERS = "os^vD<>p"
PEER_STYLE = {
    "box2d": ("*", "black"),
    "bullet-si": ("P", "#8c564b"),
    "bullet-mlcp": ("X", "#e377c2"),
    "bullet-multibody": ("h", "#7f7f7f"),
}


def number(text):
    try:
        return float(text)
    except ValueError:
        return math.nan


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def pareto(points):
    """The points no other point beats in both time and error, sorted by time."""
    front, best = [], math.inf
    for t, e, row in sorted(points, key=lambda p: (p[0], p[1])):
        if e < best:
            front.append((t, e, row))
            best = e
    return front


def style_of(contender, tether_index):
    if contender in PEER_STYLE:
        marker, colour = PEER_STYLE[contender]
        return dict(marker=marker, color=colour, linestyle="--")
    colour = plt.get_cmap("tab10")(tether_index % 10)
    return dict(marker=TETHER_MARKERS[tether_index % len(TETHER_MARKERS)], color=colour, linestyle="-")


def save(figure, path):
    temporary = path + ".tmp.png"
    figure.savefig(temporary, dpi=110)
    os.replace(temporary, path)
    plt.close(figure)


def plot_scene(scene, rows, out_dir):
    measured = [r for r in rows if r["status"] in ("ok", "blew_up")]
    if not measured:
        return None
    metric = measured[0]["metric"]
    title = measured[0]["title"]
    figure, axes = plt.subplots(figsize=(10, 6))
    contenders = []
    for r in measured:
        if r["contender"] not in contenders:
            contenders.append(r["contender"])
    everything, blown, top = [], [], 0.0
    tether_index = 0
    for contender in contenders:
        mine = [r for r in measured if r["contender"] == contender]
        style = style_of(contender, tether_index)
        if mine[0]["engine"] == "tether":
            tether_index += 1
        points = []
        for r in mine:
            t = number(r["us_per_step"])
            if r["status"] == "blew_up":
                blown.append((t, style["color"]))
                continue
            e = max(number(r[metric]), FLOOR)
            if math.isfinite(e):
                points.append((t, e, r))
                top = max(top, e)
        everything += points
        label = contender if mine[0]["engine"] == "tether" else f"{contender} ({mine[0]['engine']})"
        if not points:
            axes.plot([], [], label=label + ": blew up", **style)
            continue
        axes.scatter([p[0] for p in points], [p[1] for p in points], s=14, alpha=0.35, color=style["color"],
                     marker=style["marker"])
        front = pareto(points)  # the contender's own best trade-offs, as its line
        axes.plot([p[0] for p in front], [p[1] for p in front], label=label, markersize=6, linewidth=1.6, **style)
    front = pareto(everything)
    if front:
        axes.step([p[0] for p in front], [p[1] for p in front], where="post", color="gold", linewidth=7, alpha=0.45,
                  zorder=0, label="Pareto front (all engines)")
        axes.scatter([p[0] for p in front], [p[1] for p in front], s=120, facecolors="none", edgecolors="darkgoldenrod",
                     linewidths=1.4, zorder=5)
    reference = [r for r in measured if r["contender"] == "box2d" and r["effort"] == "8+3" and r["status"] == "ok"]
    if reference:
        t, e = number(reference[0]["us_per_step"]), max(number(reference[0][metric]), FLOOR)
        axes.annotate("Box2D 8+3", (t, e), textcoords="offset points", xytext=(8, -14), fontsize=9)
    if blown:
        ceiling = max(top * 10.0, 1.0)
        axes.scatter([b[0] for b in blown], [ceiling] * len(blown), marker="x", s=40, color=[b[1] for b in blown],
                     label="blew up (drawn at the top)")
    axes.set_xscale("log")
    axes.set_yscale("log")
    axes.set_xlabel("time per step (µs, median of runs, one core)")
    axes.set_ylabel(METRIC_LABELS.get(metric, metric))
    axes.set_title(f"{title}: speed against error (lower left is better)")
    axes.grid(True, which="major", alpha=0.3)
    axes.grid(True, which="minor", alpha=0.08)
    axes.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize=8.5, frameon=False)
    figure.tight_layout()
    path = os.path.join(out_dir, f"{scene}.png")
    save(figure, path)
    return path


def fitted_exponent(points):
    xs = [math.log(p[0]) for p in points]
    ys = [math.log(p[1]) for p in points]
    n = len(xs)
    if n < 2:
        return math.nan
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx > 0 else math.nan


def plot_scaling(rows, out_dir):
    measured = [r for r in rows if r["status"] == "ok"]
    if not measured:
        return None
    figure, axes = plt.subplots(figsize=(10, 6))
    contenders = []
    for r in measured:
        if r["contender"] not in contenders:
            contenders.append(r["contender"])
    tether_index = 0
    for contender in contenders:
        mine = sorted((number(r["links"]), number(r["us_per_step"]), r) for r in measured if r["contender"] == contender)
        style = style_of(contender, tether_index)
        if mine[0][2]["engine"] == "tether":
            tether_index += 1
        exponent = fitted_exponent([(m[0], m[1]) for m in mine])
        fit = f"N^{exponent:.2f}" if math.isfinite(exponent) else f"only at {int(mine[0][0])} links"
        label = f"{contender} ({mine[0][2]['effort']}): {fit}"
        axes.plot([m[0] for m in mine], [m[1] for m in mine], label=label, **style)
    axes.set_xscale("log")
    axes.set_yscale("log")
    axes.set_xlabel("links in the chain (N)")
    axes.set_ylabel("time per step (µs)")
    axes.set_title("Cost against size: a chain of N pinned links, each at its everyday effort")
    axes.grid(True, which="major", alpha=0.3)
    axes.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize=8.5, frameon=False)
    figure.tight_layout()
    path = os.path.join(out_dir, "scaling.png")
    save(figure, path)
    return path


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    folder = sys.argv[1]
    out_dir = os.path.join(folder, "plots")
    os.makedirs(out_dir, exist_ok=True)
    rows = read_rows(os.path.join(folder, "bench.csv"))
    scenes = []
    for r in rows:
        if r["scene"] not in scenes:
            scenes.append(r["scene"])
    written = [plot_scene(s, [r for r in rows if r["scene"] == s], out_dir) for s in scenes]
    scaling = os.path.join(folder, "scaling.csv")
    if os.path.exists(scaling):
        written.append(plot_scaling(read_rows(scaling), out_dir))
    for path in written:
        if path:
            print(path)


if __name__ == "__main__":
    main()
