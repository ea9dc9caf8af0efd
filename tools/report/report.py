#!/usr/bin/python3
"""Statistics, figures and the written report of a relayfleet batch (docs/design.md §7).

Called by `relayfleet report` with the merged results table; usable on its own:
    /usr/bin/python3 tools/report/report.py REPORT/results.csv --batch OUT/batch.json -o REPORT
Uses Debian's python3-numpy, python3-scipy and python3-matplotlib (call /usr/bin/python3).
"""
import argparse
import csv
import datetime
import html
import json
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy import stats  # noqa: E402

BASELINES = ["hungarian", "hungarian-batched", "cvrp"]
ABLATION = ["vcst-geo", "gmm-lloyd", "vcst-rcp"]
METRICS = [  # column, label, scale, decimals
    ("fleet_distance", "fleet distance (km)", 1e-3, 2),
    ("packages_per_km", "packages per km", 1.0, 2),
    ("makespan", "makespan (h)", 1 / 3600, 2),
    ("gap", "gap to lower bound (%)", 100.0, 1),
    ("planner_seconds", "planner time (s)", 1.0, 3),
]
# Okabe-Ito, a colour-blind-safe palette.
PALETTE = ["#0072B2", "#E69F00", "#009E73", "#D55E00", "#CC79A7", "#56B4E9", "#F0E442", "#000000"]


def stars(p):
    if p is None or math.isnan(p):
        return ""
    return "***" if p < 1e-3 else "**" if p < 1e-2 else "*" if p < 0.05 else "n.s."


def fmt_p(p):
    if p is None or math.isnan(p):
        return "–"
    return f"{p:.1e}" if p < 1e-3 else f"{p:.3f}"


def load_rows(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for k in ("fleet_distance", "makespan", "packages_per_km", "lower_bound", "gap",
                  "planner_seconds", "sim_fleet_distance", "sim_makespan"):
            r[k] = float(r[k])
        r["trial"] = int(r["trial"])
    return rows


def paired_ratio(rows, world, method, base, col, ok_only=False):
    """Per-trial values of col for method and base on the same scenarios (with ok_only, only
    the trials where both plans have status ok)."""
    def values(m):
        return {r["trial"]: r[col] for r in rows if r["world"] == world and r["method"] == m
                and (not ok_only or r.get("status", "ok") == "ok")}
    a, b = values(method), values(base)
    trials = sorted(set(a) & set(b))
    return np.array([a[t] for t in trials]), np.array([b[t] for t in trials])


def paired(rows, world, method, base, ok_only=False):
    """Per-trial fleet distances of method and base on the same scenarios (with ok_only, only
    the trials where both plans have status ok)."""
    return paired_ratio(rows, world, method, base, "fleet_distance", ok_only)


def tests(x, y):
    """Paired t-test and Wilcoxon signed-rank p-values (two-sided) of x versus y."""
    if len(x) < 2:
        return float("nan"), float("nan")
    d = x - y
    if np.allclose(d, 0.0):
        return 1.0, 1.0
    t = stats.ttest_rel(x, y).pvalue
    try:
        w = stats.wilcoxon(x, y).pvalue
    except ValueError:
        w = float("nan")
    return float(t), float(w)


def compare(x, y):
    """Paired comparison of fleet distances x (a method) and y (its reference), one pair per
    trial: the mean reduction mean(1 - x / y), its 95 % t confidence interval (nan below two
    pairs) and the p-values of tests(x, y)."""
    red = 1.0 - x / y
    mean = float(np.mean(red))
    if len(red) > 1:
        half = float(stats.t.ppf(0.975, len(red) - 1) * np.std(red, ddof=1) / math.sqrt(len(red)))
    else:
        half = float("nan")
    p_t, p_w = tests(x, y)
    return {"n": len(red), "reduction": mean, "ci_low": mean - half, "ci_high": mean + half,
            "p_t": p_t, "p_w": p_w}


def summarise(rows, worlds, methods):
    out = []
    for w in worlds:
        for m in methods:
            sel = [r for r in rows if r["world"] == w and r["method"] == m]
            if not sel:
                continue
            rec = {"world": w, "method": m, "n": len(sel)}
            for col, _, scale, _ in METRICS:
                v = np.array([r[col] for r in sel]) * scale
                rec[col + "_mean"] = float(v.mean())
                rec[col + "_std"] = float(v.std(ddof=1)) if len(v) > 1 else 0.0
            rec["checks_failed"] = sum(1 for r in sel if r["check"] == "fail")
            rec["violations"] = sum(int(r["violations"]) for r in sel)
            for base in BASELINES:
                if base == m or base not in methods:
                    continue
                x, y = paired(rows, w, m, base, ok_only=True)
                if len(x) == 0:
                    continue
                c = compare(x, y)
                rec[f"reduction_vs_{base}"] = c["reduction"]
                rec[f"p_t_vs_{base}"], rec[f"p_w_vs_{base}"] = c["p_t"], c["p_w"]
            out.append(rec)
    return out


# Operating limits and the relay planner (docs/design.md §9, §10). These sections appear only
# when the rows carry limit information (a plan that is not ok, a range in use, a package not
# delivered) or a `relay` method entry, so a study without either reports exactly as before.
RELAY = "relay"


def has_limits(rows):
    """True when some row shows an operating limit at work."""
    return any(r.get("status", "ok") != "ok" or float(r.get("range_use") or 0) > 0
               or int(r.get("delivered") or r.get("packages") or 0) < int(r.get("packages") or 0)
               for r in rows)


def relay_labels(rows, methods):
    """The method entries (labels) that run the relay planner."""
    return [m for m in methods if any(r["method"] == m and r.get("method_name", m) == RELAY
                                      for r in rows)]


def mean_std(values):
    v = np.array(values, dtype=float)
    if len(v) == 0:
        return float("nan"), float("nan")
    return float(v.mean()), float(v.std(ddof=1)) if len(v) > 1 else 0.0


def limits_summary(rows, worlds, methods):
    """Per world and method: plans ok and not ok, the delivered share (delivered / packages,
    mean over trials), range use (the largest robot's planned distance over its range: mean and
    largest over all plans, mean over ok plans; nan without ranges) and fleet distance and
    makespan over ok plans."""
    out = []
    for w in worlds:
        for m in methods:
            sel = [r for r in rows if r["world"] == w and r["method"] == m]
            if not sel:
                continue
            ok = [r for r in sel if r["status"] == "ok"]
            share = [int(r["delivered"]) / int(r["packages"]) if int(r["packages"]) else 1.0
                     for r in sel]
            use = [float(r["range_use"]) for r in sel if float(r["range_use"]) > 0]
            use_ok = [float(r["range_use"]) for r in ok if float(r["range_use"]) > 0]
            dist = mean_std([r["fleet_distance"] / 1000 for r in ok])
            span = mean_std([r["makespan"] / 3600 for r in ok])
            out.append({"world": w, "method": m, "n": len(sel), "ok": len(ok),
                        "infeasible": len(sel) - len(ok),
                        "delivered_share_mean": float(np.mean(share)),
                        "range_use_mean": float(np.mean(use)) if use else float("nan"),
                        "range_use_max": float(max(use)) if use else float("nan"),
                        "ok_range_use_mean": float(np.mean(use_ok)) if use_ok else float("nan"),
                        "ok_fleet_distance_mean": dist[0], "ok_fleet_distance_std": dist[1],
                        "ok_makespan_mean": span[0], "ok_makespan_std": span[1]})
    return out


def relay_comparisons(rows, worlds, methods, relays):
    """Per world, each relay entry against every other method entry: trials where both plans
    are ok (the paired comparison of compare() on them), only the relay's, only the other's."""
    out = []
    for w in worlds:
        status = {(r["method"], r["trial"]): r["status"] == "ok" for r in rows if r["world"] == w}
        trials = sorted({t for _, t in status})
        for rl in relays:
            for m in methods:
                if m in relays:
                    continue
                both = [t for t in trials if status.get((rl, t)) and status.get((m, t))]
                rec = {"world": w, "relay": rl, "method": m, "both_ok": len(both),
                       "only_relay_ok": sum(1 for t in trials if status.get((rl, t))
                                            and status.get((m, t)) is False),
                       "only_method_ok": sum(1 for t in trials if status.get((m, t))
                                             and status.get((rl, t)) is False)}
                x, y = paired(rows, w, rl, m, ok_only=True)
                if len(x):
                    rec.update({k: v for k, v in compare(x, y).items() if k != "n"})
                out.append(rec)
    return out


def check_counts(rows, methods):
    """Per method entry: simulated runs, failed checks, and of those the ones on ok plans and
    the ones whose plan has static violations (the `check` column is `fail` for either)."""
    out = []
    for m in methods:
        sel = [r for r in rows if r["method"] == m]
        sim = [r for r in sel if r.get("simulated", "true") == "true"]
        failed = [r for r in sel if r["check"] == "fail"]
        out.append({"method": m, "runs": len(sel), "simulated": len(sim), "failed": len(failed),
                    "failed_ok": sum(1 for r in failed if r["status"] == "ok"),
                    "failed_plan_violations": sum(1 for r in failed if int(r["plan_violations"]) > 0)})
    return out


def slug(text):
    return re.sub(r"[^A-Za-z0-9._-]+", "_", text).strip("_") or "world"


def world_scatter(rows, world, methods, path):
    """Fleet distance against makespan in one world: one point per trial, one colour per
    method; ok plans filled, others hollow; the mean over ok plans as a large cross."""
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    for i, m in enumerate(methods):
        colour = PALETTE[i % len(PALETTE)]
        sel = [r for r in rows if r["world"] == world and r["method"] == m]
        ok = [r for r in sel if r["status"] == "ok"]
        bad = [r for r in sel if r["status"] != "ok"]
        if ok:
            ax.scatter([r["makespan"] / 3600 for r in ok], [r["fleet_distance"] / 1000 for r in ok],
                       s=14, alpha=0.7, color=colour, label=m)
        if bad:
            ax.scatter([r["makespan"] / 3600 for r in bad], [r["fleet_distance"] / 1000 for r in bad],
                       s=14, alpha=0.7, facecolors="none", edgecolors=colour,
                       label=None if ok else m)
        if ok:
            ax.scatter([np.mean([r["makespan"] / 3600 for r in ok])],
                       [np.mean([r["fleet_distance"] / 1000 for r in ok])],
                       s=160, marker="X", color=colour, edgecolors="black", linewidths=1.0, zorder=5)
    ax.set_title(f"{world}: every trial (hollow: not ok; X: mean of ok plans)", fontsize=9)
    ax.set_xlabel("makespan (h)")
    ax.set_ylabel("fleet distance (km)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, path)


def fmt_num(v, d):
    return "–" if v is None or math.isnan(v) else f"{v:.{d}f}"


def limits_lines(lim, comps, w):
    """Markdown of one world's limits table and relay comparisons."""
    lines = ["Operating limits: plans ok and not ok (infeasible or timeout) out of the trials, the "
             "delivered share (delivered packages / packages, mean over trials; simulated when "
             "simulated), range use (the largest of the robots' planned distance over range: mean "
             "and largest over all plans, mean over ok plans) and fleet distance and makespan over "
             "ok plans only.", "",
             "| method | n | ok | not ok | delivered share | range use: mean / max | range use, "
             "ok plans | fleet distance, ok plans (km) | makespan, ok plans (h) |", "|" + "---|" * 9]
    for s in (s for s in lim if s["world"] == w):
        use = ("– | –" if math.isnan(s["range_use_mean"]) else
               f"{s['range_use_mean']:.3f} / {s['range_use_max']:.3f} | "
               f"{fmt_num(s['ok_range_use_mean'], 3)}")
        dist = ("–" if not s["ok"] else
                f"{s['ok_fleet_distance_mean']:.2f} ± {s['ok_fleet_distance_std']:.2f}")
        span = "–" if not s["ok"] else f"{s['ok_makespan_mean']:.2f} ± {s['ok_makespan_std']:.2f}"
        lines.append(f"| {s['method']} | {s['n']} | {s['ok']} | {s['infeasible']} | "
                     f"{s['delivered_share_mean']:.3f} | {use} | {dist} | {span} |")
    lines.append("")
    sel = [c for c in comps if c["world"] == w]
    if sel:
        lines += ["Relay planner against each method, over the trials where both plans are ok: the "
                  "mean reduction 1 - D_relay / D_method with its 95 % confidence interval, and the "
                  "paired tests on fleet distance (t-test / Wilcoxon).", "",
                  "| relay vs | both ok | only relay ok | only method ok | reduction (95 % CI) | "
                  "p (t / W) |", "|" + "---|" * 6]
        for c in sel:
            if "reduction" in c:
                red = (f"{100 * c['reduction']:+.1f}% ({fmt_num(100 * c['ci_low'], 1)} to "
                       f"{fmt_num(100 * c['ci_high'], 1)} %)")
                p = f"{stars(max(c['p_t'], c['p_w']))} ({fmt_p(c['p_t'])} / {fmt_p(c['p_w'])})"
            else:
                red, p = "–", "–"
            label = c["method"] if c["relay"] == RELAY else f"{c['relay']} vs {c['method']}"
            lines.append(f"| {label} | {c['both_ok']} | {c['only_relay_ok']} | "
                         f"{c['only_method_ok']} | {red} | {p} |")
        lines.append("")
    return lines


def checks_lines(counts):
    """Markdown of the check outcomes: one sentence, and per method when a check failed."""
    sim = sum(c["simulated"] for c in counts)
    failed = sum(c["failed"] for c in counts)
    runs = sum(c["runs"] for c in counts)
    lines = ["## Checks", ""]
    if failed == 0:
        lines += [f"Every run passed its check: {runs} runs, {sim} of them simulated.", ""]
        return lines
    lines += [f"**{failed} of {runs} runs failed their check** ({sim} simulated). The `check` "
              "column is `fail` when the plan-vs-sim check fails or the plan has static violations "
              "(an infeasible plan that breaks a limit has them).", "",
              "| method | runs | simulated | failed checks | of them ok plans | of them with plan violations |",
              "|" + "---|" * 6]
    for c in counts:
        lines.append(f"| {c['method']} | {c['runs']} | {c['simulated']} | {c['failed']} | "
                     f"{c['failed_ok']} | {c['failed_plan_violations']} |")
    return lines + [""]


def bar_chart(summary, worlds, methods, col, label, path):
    fig, ax = plt.subplots(figsize=(max(8, 1.3 * len(worlds)), 4.5))
    width = 0.8 / max(1, len(methods))
    for i, m in enumerate(methods):
        means, errs = [], []
        for w in worlds:
            rec = next((s for s in summary if s["world"] == w and s["method"] == m), None)
            means.append(rec[col + "_mean"] if rec else np.nan)
            errs.append(rec[col + "_std"] if rec else 0.0)
        xs = np.arange(len(worlds)) + (i - (len(methods) - 1) / 2) * width
        ax.bar(xs, means, width, yerr=errs, capsize=2, label=m, color=PALETTE[i % len(PALETTE)])
    ax.set_xticks(np.arange(len(worlds)))
    ax.set_xticklabels(worlds, rotation=20, ha="right")
    ax.set_ylabel(label + " (mean ± std)")
    ax.legend(fontsize=8, ncol=min(4, len(methods)))
    ax.grid(axis="y", alpha=0.3)
    save(fig, path)


def ablation_chart(rows, worlds, methods, path):
    present = [m for m in ABLATION if m in methods]
    if "vcst-geo" not in present or len(present) < 2:
        return False
    fig, ax = plt.subplots(figsize=(max(8, 1.3 * len(worlds)), 4.5))
    others = [m for m in present if m != "vcst-geo"]
    width = 0.8 / len(others)
    for i, m in enumerate(others):
        vals = []
        for w in worlds:
            x, y = paired(rows, w, m, "vcst-geo")
            vals.append(100.0 * float(np.mean(1.0 - x / y)) if len(x) else np.nan)
        xs = np.arange(len(worlds)) + (i - (len(others) - 1) / 2) * width
        ax.bar(xs, vals, width, label=f"{m} vs vcst-geo", color=PALETTE[(i + 1) % len(PALETTE)])
    ax.axhline(0, color="black", linewidth=0.8)
    ax.set_xticks(np.arange(len(worlds)))
    ax.set_xticklabels(worlds, rotation=20, ha="right")
    ax.set_ylabel("fleet-distance reduction over vcst-geo (%)")
    ax.legend(fontsize=8)
    ax.grid(axis="y", alpha=0.3)
    save(fig, path)
    return True


def scatter_chart(rows, worlds, methods, path):
    cols = min(4, len(worlds))
    nrows = math.ceil(len(worlds) / cols)
    fig, axes = plt.subplots(nrows, cols, figsize=(4.2 * cols, 3.6 * nrows), squeeze=False)
    for k, w in enumerate(worlds):
        ax = axes[k // cols][k % cols]
        for i, m in enumerate(methods):
            sel = [r for r in rows if r["world"] == w and r["method"] == m]
            ax.scatter([r["makespan"] / 3600 for r in sel], [r["fleet_distance"] / 1000 for r in sel],
                       s=10, alpha=0.7, label=m, color=PALETTE[i % len(PALETTE)])
        ax.set_title(w, fontsize=10)
        ax.set_xlabel("makespan (h)")
        ax.set_ylabel("fleet distance (km)")
        ax.grid(alpha=0.3)
    for k in range(len(worlds), nrows * cols):
        axes[k // cols][k % cols].axis("off")
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=min(7, len(methods)), fontsize=8)
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    save(fig, path)


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path + ".png", dpi=120, metadata={"Software": None})
    fig.savefig(path + ".svg", metadata={"Date": None, "Creator": None})
    plt.close(fig)


def write_summary_csv(summary, path):
    keys = []
    for s in summary:
        for k in s:
            if k not in keys:
                keys.append(k)
    with open(path, "w", newline="") as f:
        wr = csv.DictWriter(f, fieldnames=keys, lineterminator="\n")
        wr.writeheader()
        for s in summary:
            wr.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in s.items()})


def record_lines(batch_path):
    """The section "Record": when this report was written, from which batch folder, and the
    batch's own record of who ran it, when and on which machine (machine.md beside batch.json,
    appended by tools/machine_stamp.sh each time a study script runs the batch)."""
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M:%S UTC")
    folder = os.path.dirname(batch_path) if batch_path else None
    lines = ["## Record", ""]
    lines += [f"This report was written {now} by `relayfleet report`"
              + (f" from the batch in `{folder}`." if folder else "."), ""]
    machine = os.path.join(folder, "machine.md") if folder else None
    if machine and os.path.isfile(machine):
        with open(machine) as f:
            lines += [f.read().rstrip("\n"), ""]
    else:
        lines += ["The batch folder has no machine.md, so the machine its planner times were "
                  "taken on is not recorded (tools/paper.sh and tools/relays.sh write it).", ""]
    return lines


def markdown(summary, worlds, methods, figures, meta, claims_lines=(), checks=(), extra=None,
             record=()):
    """report.md. checks: check_counts(), shown in limits and relay studies and whenever a check
    failed; extra (limits and relay studies): the limits summary, relay comparisons and the
    per-world scatter figure names."""
    lines = [f"# Report: {meta.get('name', 'batch')}", ""]
    n = max((s["n"] for s in summary), default=0)
    lines += [f"{len(worlds)} worlds, {len(methods)} method entries, up to {n} paired trials each "
              f"(trial t of a world is one scenario solved by every method). Mean ± std over trials; "
              f"p-values from paired tests on fleet distance: t-test / Wilcoxon signed-rank, "
              f"stars * p < 0.05, ** p < 0.01, *** p < 0.001.", ""]
    if extra:
        lines += ["Under operating limits a plan may be infeasible (status not ok); it is still "
                  "simulated and its row counts in the first table of each world, with the distance "
                  "of what it serves. Reductions against the baselines pair only trials where both "
                  "plans are ok.", ""]
    if extra or any(c["failed"] for c in checks):
        lines += checks_lines(checks)
    for w in worlds:
        lines += [f"## {w}", "", "| method | n | " + " | ".join(m[1] for m in METRICS) +
                  " | failed checks |", "|" + "---|" * (len(METRICS) + 3)]
        for s in (s for s in summary if s["world"] == w):
            cells = [f"{s[c + '_mean']:.{d}f} ± {s[c + '_std']:.{d}f}" for c, _, _, d in METRICS]
            lines.append(f"| {s['method']} | {s['n']} | " + " | ".join(cells) + f" | {s['checks_failed']} |")
        lines.append("")
        bases = [b for b in BASELINES if b in methods]
        if bases:
            lines += ["| method | " + " | ".join(f"vs {b}: reduction, p (t / W)" for b in bases) + " |",
                      "|" + "---|" * (len(bases) + 1)]
            for s in (s for s in summary if s["world"] == w):
                cells = []
                for b in bases:
                    if f"reduction_vs_{b}" not in s:
                        cells.append("–")
                        continue
                    pt, pw = s[f"p_t_vs_{b}"], s[f"p_w_vs_{b}"]
                    cells.append(f"{100 * s[f'reduction_vs_{b}']:+.1f}% {stars(max(pt, pw))} "
                                 f"({fmt_p(pt)} / {fmt_p(pw)})")
                lines.append(f"| {s['method']} | " + " | ".join(cells) + " |")
            lines.append("")
        if extra:
            lines += limits_lines(extra["limits"], extra["relay"], w)
            title = f"Fleet distance versus makespan: {w}"
            lines += [f"![{title}](figures/{extra['scatter'][w]}.png)", ""]
    lines += claims_lines
    lines += ["## Figures", ""]
    for title, name in figures:
        lines += [f"**{title}**", "", f"![{title}](figures/{name}.png)", ""]
    lines += record
    return "\n".join(lines) + "\n"


# The paper's claims against its "Hungarian assignment" (docs/results-intro.md). The paper does
# not say whether a trip carries one package or up to C, so each is measured against both.
DIRECT = ["hungarian", "hungarian-batched"]


def claim_verdict(value, lo, hi=math.inf):
    """Verdict of a measured figure against the paper's range [lo, hi] (larger is better)."""
    if math.isnan(value) or value < lo:
        return "**not reproduced**"
    return "exceeded" if value > hi else "reproduced"


def claims(rows, worlds, methods):
    """The paper's headline claims next to what this study measured (markdown lines)."""
    need = {"vcst-rcp", "vcst-geo", "gmm-lloyd"}
    bases = [b for b in DIRECT if b in methods]
    if not need <= set(methods) or not bases:
        return []

    def reduction(method, base, w):
        x, y = paired(rows, w, method, base)
        return float(np.mean(1.0 - x / y)) if len(x) else float("nan")

    def ppk_gain(base, w):
        x, y = paired_ratio(rows, w, "vcst-rcp", base, "packages_per_km")
        return float(np.mean(x / y - 1.0)) if len(x) else float("nan")

    out = ["## Against the paper's claims", "",
           "The paper compares with \"Hungarian assignment\" without saying whether a trip carries one "
           "package or up to C, so each of those claims is measured against `hungarian` (one package "
           "per trip) and against `hungarian-batched` (up to C per trip). A claim counts as reproduced "
           "when the measured figure lies within the paper's stated range, as exceeded when it is "
           "better than that range and as not reproduced when it is worse. Where the paper gives only "
           "a value (the ablation), the range is that value ± 5 percentage points. Reductions are means "
           "over worlds of the per-world mean paired reduction 1 - D_method / D_base; the smallest and "
           "largest world follow in parentheses.", "",
           "| claim (paper) | paper's range | " +
           " | ".join(f"measured vs `{b}` | verdict" for b in bases) + " |",
           "|" + "---|" * (2 + 2 * len(bases))]

    def direct_row(claim, rng, cells):
        out.append(f"| {claim} | {rng} | " + " | ".join(f"{m} | {v}" for m, v in cells) + " |")

    cells = []
    for b in bases:
        red = [100 * reduction("vcst-rcp", b, w) for w in worlds]
        m = float(np.mean(red))
        cells.append((f"{m:.1f} % ({min(red):.1f} to {max(red):.1f} %)", claim_verdict(m, 18, 50)))
    direct_row("vcst-rcp reduces fleet distance by 31 % on average, 18 % to nearly 50 % by scenario",
               "18 to 50 %", cells)
    cells = []
    for b in bases:
        g = [100 * ppk_gain(b, w) for w in worlds]
        m = float(np.mean(g))
        cells.append((f"{m:+.1f} % ({min(g):+.1f} to {max(g):+.1f} %)", claim_verdict(m, 50)))
    direct_row("over 50 % more packages per km", "over +50 %", cells)
    cells = []
    for b in bases:
        res = [(reduction("vcst-rcp", b, w), max(tests(*paired(rows, w, "vcst-rcp", b))))
               for w in worlds]
        good = sum(1 for r, p in res if r > 0 and p < 1e-3)
        pmax = max(p for _, p in res)
        cells.append((f"shorter at p < 1e-3 in {good} of {len(worlds)} worlds; largest p "
                      f"(t-test, Wilcoxon) {fmt_p(pmax)}",
                      "reproduced" if good == len(worlds) else "**not reproduced**"))
    direct_row("improvements statistically significant, p < 1e-3", "p < 1e-3 in every world", cells)
    out.append("")

    # Claims whose reference is not a direct baseline: the ablation and the CVRP comparison.
    out += ["| claim (paper) | paper's range | measured | verdict |", "|---|---|---|---|"]
    relay = [100 * reduction("vcst-rcp", "vcst-geo", w) for w in worlds]
    part = [100 * reduction("gmm-lloyd", "vcst-geo", w) for w in worlds]
    mr, mpart = float(np.mean(relay)), float(np.mean(part))
    out.append(f"| ablation: relay design (vcst-rcp) improves fleet distance over vcst-geo by +19.5 % | "
               f"+14.5 to +24.5 % | {mr:+.1f} % ({min(relay):+.1f} to {max(relay):+.1f} %) | "
               f"{claim_verdict(mr, 14.5, 24.5)} |")
    out.append(f"| ablation: partition adaptation (gmm-lloyd) improves it by +12.6 % | "
               f"+7.6 to +17.6 % | {mpart:+.1f} % ({min(part):+.1f} to {max(part):+.1f} %) | "
               f"{claim_verdict(mpart, 7.6, 17.6)} |")
    out.append(f"| ablation: both improve on vcst-geo, relay design more | relay > partition > 0 | "
               f"relay {mr:+.1f} %, partition {mpart:+.1f} % | "
               f"{'reproduced' if mr > mpart > 0 else '**not reproduced**'} |")
    for base in ("cvrp", "cvrp-all"):
        if base not in methods:
            continue
        r = [reduction("vcst-rcp", base, w) for w in worlds]
        ps = [max(tests(*paired(rows, w, "vcst-rcp", base))) for w in worlds]
        better = sum(1 for x, p in zip(r, ps) if x > 0 and p < 0.05)
        ok = better == len(worlds)
        out.append(f"| significantly outperforms OR-Tools CVRP (here: our HGS-based `{base}`) | "
                   f"shorter, p < 0.05, in every world | vcst-rcp {100 * np.mean(r):+.1f} % on average; "
                   f"significantly shorter in {better} of {len(worlds)} worlds | "
                   f"{'reproduced' if ok else '**not reproduced**'} |")
    return out + [""]


def html_page(md_summary, figures, replays, meta):
    parts = ["<!doctype html><html><head><meta charset='utf-8'>",
             f"<title>relayfleet report: {html.escape(meta.get('name', 'batch'))}</title>",
             "<style>body{font-family:sans-serif;max-width:1200px;margin:auto;padding:1em}"
             "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px;font-size:13px}"
             "img,video{max-width:100%}</style></head><body>",
             f"<h1>relayfleet report: {html.escape(meta.get('name', 'batch'))}</h1>",
             "<p>Full tables: <a href='report.md'>report.md</a>, <a href='summary.csv'>summary.csv</a>, "
             "<a href='results.csv'>results.csv</a>.</p>"]
    for title, name in figures:
        parts.append(f"<h2>{html.escape(title)}</h2><img src='figures/{name}.png' alt='{html.escape(title)}'>")
    if replays:
        parts.append("<h2>Replays (first trial)</h2>")
        for label, mp4, still in replays:
            parts.append(f"<h3>{html.escape(label)}</h3>")
            if still:
                parts.append(f"<img src='{html.escape(still)}' alt='still' style='max-width:48%'>")
            parts.append(f"<video controls preload='none' src='{html.escape(mp4)}' style='max-width:48%'></video>")
    parts.append("</body></html>")
    return "\n".join(parts) + "\n"


def find_replays(sources, out_dir):
    found = []
    for src in sources:
        root = os.path.join(src, "replays")
        if not os.path.isdir(root):
            continue
        for world in sorted(os.listdir(root)):
            for method in sorted(os.listdir(os.path.join(root, world))):
                d = os.path.join(root, world, method)
                mp4 = os.path.join(d, "replay.mp4")
                still = os.path.join(d, "still.png")
                if os.path.exists(mp4):
                    found.append((f"{world} / {method}", os.path.relpath(mp4, out_dir),
                                  os.path.relpath(still, out_dir) if os.path.exists(still) else None))
    return found


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", help="merged results.csv")
    ap.add_argument("--batch", help="batch.json of the study (order and names)")
    ap.add_argument("--sources", nargs="*", default=[], help="batch output folders (for replays)")
    ap.add_argument("-o", "--out", required=True)
    a = ap.parse_args()
    rows = load_rows(a.results)
    meta = json.load(open(a.batch)) if a.batch else {}
    worlds = meta.get("worlds") or list(dict.fromkeys(r["world"] for r in rows))
    methods = [m["label"] for m in meta.get("methods", [])] or list(dict.fromkeys(r["method"] for r in rows))
    worlds = [w for w in worlds if any(r["world"] == w for r in rows)]
    methods = [m for m in methods if any(r["method"] == m for r in rows)]
    os.makedirs(os.path.join(a.out, "figures"), exist_ok=True)
    plt.rcParams["svg.hashsalt"] = "relayfleet"
    summary = summarise(rows, worlds, methods)
    write_summary_csv(summary, os.path.join(a.out, "summary.csv"))
    fig_dir = os.path.join(a.out, "figures")
    figures = [("Fleet distance by world", "distance"), ("Packages per km", "packages_per_km"),
               ("Gap to the lower bound", "gap")]
    bar_chart(summary, worlds, methods, "fleet_distance", "fleet distance (km)", os.path.join(fig_dir, "distance"))
    bar_chart(summary, worlds, methods, "packages_per_km", "packages per km", os.path.join(fig_dir, "packages_per_km"))
    bar_chart(summary, worlds, methods, "gap", "gap to lower bound (%)", os.path.join(fig_dir, "gap"))
    if ablation_chart(rows, worlds, methods, os.path.join(fig_dir, "ablation")):
        figures.append(("Ablation: relay design (vcst-rcp) vs partition adaptation (gmm-lloyd)", "ablation"))
    scatter_chart(rows, worlds, methods, os.path.join(fig_dir, "distance_vs_makespan"))
    figures.append(("Fleet distance versus makespan, every trial", "distance_vs_makespan"))
    counts = check_counts(rows, methods)
    extra, page_figures = None, list(figures)
    relays = relay_labels(rows, methods)
    if has_limits(rows) or relays:
        extra = {"limits": limits_summary(rows, worlds, methods),
                 "relay": relay_comparisons(rows, worlds, methods, relays), "scatter": {}}
        for w in worlds:
            name = "distance_vs_makespan_" + slug(w)
            while name in extra["scatter"].values():
                name += "_"
            extra["scatter"][w] = name
            world_scatter(rows, w, methods, os.path.join(fig_dir, name))
            page_figures.append((f"Fleet distance versus makespan: {w}", name))
        write_summary_csv(extra["limits"], os.path.join(a.out, "limits.csv"))
        if extra["relay"]:
            write_summary_csv(extra["relay"], os.path.join(a.out, "relay.csv"))
    md = markdown(summary, worlds, methods, figures, meta, claims(rows, worlds, methods), counts, extra,
                  record_lines(a.batch))
    with open(os.path.join(a.out, "report.md"), "w") as f:
        f.write(md)
    with open(os.path.join(a.out, "report.html"), "w") as f:
        f.write(html_page(md, page_figures, find_replays(a.sources, a.out), meta))
    failed = sum(c["failed"] for c in counts)
    print(f"report: {len(rows)} rows, {len(worlds)} worlds, {len(methods)} methods -> {a.out}/report.md; "
          f"{failed} of {len(rows)} runs failed their check")
    return 0


if __name__ == "__main__":
    sys.exit(main())
