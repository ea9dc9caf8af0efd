"""The report's figures (PNG and SVG), each with the data it plots beside it as CSV. Only ok
plans (stats.is_ok) enter a bar or a reduction; the scatter plots draw the others hollow."""
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import stats  # noqa: E402
import units  # noqa: E402

ABLATION = ["vcst-geo", "gmm-lloyd", "vcst-rcp"]
# Okabe-Ito, a colour-blind-safe palette.
PALETTE = ["#0072B2", "#E69F00", "#009E73", "#D55E00", "#CC79A7", "#56B4E9", "#F0E442", "#000000"]


def setup():
    plt.rcParams["svg.hashsalt"] = "relayfleet"


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path + ".png", dpi=120, metadata={"Software": None})
    fig.savefig(path + ".svg", metadata={"Date": None, "Creator": None})
    plt.close(fig)


def bar_chart(summary, worlds, methods, col, label, path):
    """Mean ± std over the ok plans of each world and method; a method without an ok plan in a
    world has no bar but a note, and a bar over fewer ok plans than trials says how many."""
    fig, ax = plt.subplots(figsize=(max(8, 1.3 * len(worlds)), 4.5))
    width = 0.8 / max(1, len(methods))
    data = []
    top = max([s[col + "_mean"] + s[col + "_std"] for s in summary if s["ok"]] + [0.0])
    for i, m in enumerate(methods):
        xs = np.arange(len(worlds)) + (i - (len(methods) - 1) / 2) * width
        for x, w in zip(xs, worlds):
            rec = next((s for s in summary if s["world"] == w and s["method"] == m), None)
            if rec is None:
                continue
            if not rec["ok"]:
                ax.text(x, 0.01 * top, f"{m}: no ok plan", rotation=90, ha="center", va="bottom",
                        fontsize=7, color=PALETTE[i % len(PALETTE)])
                continue
            mean, std = rec[col + "_mean"], rec[col + "_std"]
            ax.bar([x], [mean], width, yerr=[std], capsize=2, color=PALETTE[i % len(PALETTE)],
                   label=m if not any(d["method"] == m for d in data) else None)
            if rec["ok"] < rec["n"]:
                ax.text(x, mean + std, f"{rec['ok']}/{rec['n']}", ha="center", va="bottom",
                        fontsize=7)
            data.append({"world": w, "method": m, "n": rec["n"], "ok": rec["ok"], "mean": mean,
                         "std": std})
    ax.set_xticks(np.arange(len(worlds)))
    ax.set_xticklabels(worlds, rotation=20, ha="right")
    ax.set_xlim(-0.5, len(worlds) - 0.5)  # the notes of missing bars inside the axes too
    ax.set_ylabel(label + " (mean ± std, ok plans)")
    if data:
        ax.legend(fontsize=8, ncol=min(4, len(methods)))
    ax.set_title("ok plans only; k/n above a bar: k of n trials ok", fontsize=9)
    ax.grid(axis="y", alpha=0.3)
    save(fig, path)
    data.sort(key=lambda d: (worlds.index(d["world"]), methods.index(d["method"])))
    stats.write_csv(data, path + ".csv")


def ablation_chart(rows, worlds, methods, path):
    present = [m for m in ABLATION if m in methods]
    if "vcst-geo" not in present or len(present) < 2:
        return False
    fig, ax = plt.subplots(figsize=(max(8, 1.3 * len(worlds)), 4.5))
    others = [m for m in present if m != "vcst-geo"]
    width = 0.8 / len(others)
    data = []
    for i, m in enumerate(others):
        vals = []
        for w in worlds:
            x, y = stats.paired(rows, w, m, "vcst-geo")
            vals.append(100.0 * float(np.mean(1.0 - x / y)) if len(x) else np.nan)
            data.append({"world": w, "method": m, "pairs": len(x), "reduction_pct": vals[-1]})
        xs = np.arange(len(worlds)) + (i - (len(others) - 1) / 2) * width
        ax.bar(xs, vals, width, label=f"{m} vs vcst-geo", color=PALETTE[(i + 1) % len(PALETTE)])
    ax.axhline(0, color="black", linewidth=0.8)
    ax.set_xticks(np.arange(len(worlds)))
    ax.set_xticklabels(worlds, rotation=20, ha="right")
    ax.set_ylabel("fleet-distance reduction over vcst-geo (%)")
    ax.set_title("trials where both plans are ok", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(axis="y", alpha=0.3)
    save(fig, path)
    stats.write_csv(data, path + ".csv")
    return True


def draw_scatter(ax, rows, world, methods, title, means=False):
    """One world's fleet distance against makespan on ax: one point per trial and colour per
    method, ok plans filled, others hollow (with means, the mean of the ok plans as a cross);
    the time axis in s, min or h by the makespans' magnitude."""
    sel_world = [r for r in rows if r["world"] == world]
    unit = units.time_unit([r["makespan"] for r in sel_world])
    for i, m in enumerate(methods):
        colour = PALETTE[i % len(PALETTE)]
        sel = [r for r in sel_world if r["method"] == m]
        ok = [r for r in sel if r["ok"]]
        bad = [r for r in sel if not r["ok"]]
        if ok:
            ax.scatter([r["makespan"] / unit[1] for r in ok],
                       [r["fleet_distance"] / 1000 for r in ok], s=14, alpha=0.7, color=colour,
                       label=m)
        if bad:
            ax.scatter([r["makespan"] / unit[1] for r in bad],
                       [r["fleet_distance"] / 1000 for r in bad], s=14, alpha=0.9,
                       facecolors="none", edgecolors=colour, label=f"{m} (not ok)")
        if ok and means:
            ax.scatter([np.mean([r["makespan"] / unit[1] for r in ok])],
                       [np.mean([r["fleet_distance"] / 1000 for r in ok])],
                       s=160, marker="X", color=colour, edgecolors="black", linewidths=1.0,
                       zorder=5)
    ax.set_title(title, fontsize=9)
    ax.set_xlabel(f"makespan ({unit[0]})")
    ax.set_ylabel("fleet distance (km)")
    ax.grid(alpha=0.3)


def world_scatter(rows, world, methods, path):
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    draw_scatter(ax, rows, world, methods,
                 f"{world}: every trial (hollow: not ok, not a solution; X: mean of ok plans)",
                 means=True)
    ax.legend(fontsize=8)
    save(fig, path)


def scatter_chart(rows, worlds, methods, path):
    cols = min(4, len(worlds))
    nrows = math.ceil(len(worlds) / cols)
    fig, axes = plt.subplots(nrows, cols, figsize=(4.2 * cols, 3.6 * nrows + 0.6), squeeze=False)
    for k, w in enumerate(worlds):
        draw_scatter(axes[k // cols][k % cols], rows, w, methods, w)
    for k in range(len(worlds), nrows * cols):
        axes[k // cols][k % cols].axis("off")
    handles = {}
    for ax in axes.flat:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            handles.setdefault(lab, h)
    labels = [lab for m in methods for lab in (m, f"{m} (not ok)") if lab in handles]
    fig.legend([handles[lab] for lab in labels], labels, loc="lower center",
               ncol=min(6, len(labels)), fontsize=8)
    fig.tight_layout(rect=(0, 0.1 if len(labels) > 6 else 0.07, 1, 1))
    fig.savefig(path + ".png", dpi=120, metadata={"Software": None})
    fig.savefig(path + ".svg", metadata={"Date": None, "Creator": None})
    plt.close(fig)
