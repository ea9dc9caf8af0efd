"""The sections of the report as document blocks (document.py writes them as Markdown and
HTML): the introduction with the rules the numbers follow, the checks, each world's tables, the
figures, the replays and the record."""
import datetime
import math
import os
from collections import Counter

import stats
import units
from document import Figure, Heading, Para, Table, Text, Video

DAGGER = "†"


def fmt_num(v, d):
    return "–" if v is None or math.isnan(v) else f"{v:.{d}f}"


def fmt_p(p):
    if p is None or math.isnan(p):
        return "–"
    return f"{p:.1e}" if p < 1e-3 else f"{p:.3f}"


def mean_pm(mean, std, d):
    return "–" if math.isnan(mean) else f"{mean:.{d}f} ± {std:.{d}f}"


def significance(p_t, p_w, n):
    """The cell of one paired comparison: its stars (of the larger p), a dagger when n is too
    small for the Wilcoxon test to reach p < 0.05, both p-values and n."""
    mark = stats.stars(stats.combined_p(p_t, p_w))
    if n < stats.min_pairs(stats.LEVELS[0][0]):
        mark += DAGGER
    return f"{mark} (t {fmt_p(p_t)} / W {fmt_p(p_w)}, n = {n})".strip()


def comparison_sizes(summary, relay):
    """n (pairs) of every paired comparison the report shows."""
    sizes = [s[k] for s in summary for k in s if k.startswith("n_vs_")]
    return sizes + [c["both_ok"] for c in relay if "reduction" in c]


def intro(meta, summary, worlds, methods, relay):
    n = max((s["n"] for s in summary), default=0)
    level = stats.LEVELS[0][0]
    need = {lv: stats.min_pairs(lv) for lv, _ in stats.LEVELS}
    blocks = [Heading(1, f"Report: {meta.get('name', 'batch')}"),
              Para(f"{len(worlds)} worlds, {len(methods)} method entries, up to {n} paired trials "
                   "each (trial t of a world is one scenario solved by every method). Data in this "
                   "folder: `results.csv` (every run), `summary.csv` (the tables below), and "
                   "beside each bar chart in `figures/` the CSV of what it plots."),
              Para("**Which plans count.** A plan is **ok** when its status is `ok`, it serves and "
                   "delivers every package, has no static violation and, when simulated, passed "
                   "its plan-vs-sim check. Only ok plans are ranked: the means in the tables, the "
                   "bars of the figures and every comparison use ok plans only, and only trials "
                   "where both plans are ok are paired. A plan that is not ok (infeasible, "
                   "timeout, partial, or failed its check) is no solution of its scenario: it has "
                   "no gap to the lower bound (empty in results.csv), is counted in the column "
                   "`ok / n`, and appears only hollow in the scatter plots."),
              Para("**Statistics.** Mean ± std over the ok plans of each method. A comparison "
                   "pairs the fleet distances of two methods on the trials where both are ok "
                   "(n pairs) and runs two two-sided tests on them: the paired t-test (t) and "
                   "the Wilcoxon signed-rank test (W). The stars are those of the **larger** of "
                   "the two p-values, so a difference is starred only when both tests reach the "
                   "level: `*` p < 0.05, `**` p < 0.01, `***` p < 0.001, n.s. otherwise. The "
                   "Wilcoxon test on n pairs cannot give a p-value below 2 / 2^n, so a star "
                   f"needs at least {need[0.05]} pairs, `**` at least {need[0.01]} and `***` at "
                   f"least {need[0.001]}; {DAGGER} marks a comparison with fewer than "
                   f"{need[0.05]}.")]
    sizes = comparison_sizes(summary, relay)
    small = [k for k in sizes if k < need[level]]
    if small:
        low = min(small)
        blocks.append(Para(
            f"**Warning: too few pairs for any significant result.** {len(small)} of the "
            f"{len(sizes)} comparisons have fewer than {need[level]} pairs (the smallest n = "
            f"{low}): with n = {low} the smallest p-value the Wilcoxon signed-rank test can give "
            f"is {stats.wilcoxon_min_p(low):.4g}, so these comparisons cannot reach p < {level} "
            "whatever the data, and their \"n.s.\" says nothing about the methods: more trials "
            "(with both plans ok) are needed for a test that can decide."))
    return blocks


def checks_blocks(counts):
    sim = sum(c["simulated"] for c in counts)
    failed = sum(c["failed"] for c in counts)
    runs = sum(c["runs"] for c in counts)
    blocks = [Heading(2, "Checks")]
    if failed == 0:
        return blocks + [Para(f"Every run passed its check: {runs} runs, {sim} of them simulated.")]
    blocks.append(Para(f"**{failed} of {runs} runs failed their check** ({sim} simulated). The "
                       "`check` column is `fail` when the plan-vs-sim check fails or the plan has "
                       "static violations (an infeasible plan that breaks a limit has them); such "
                       "a plan is not ok and is not ranked."))
    blocks.append(Table(["method", "runs", "simulated", "failed checks", "of them status ok",
                         "of them with plan violations"],
                        [[c["method"], c["runs"], c["simulated"], c["failed"], c["failed_ok"],
                          c["failed_plan_violations"]] for c in counts]))
    return blocks


def summary_table(summary, rows, w):
    sel = [r for r in rows if r["world"] == w]
    span = units.time_unit([r["makespan"] for r in sel if r["ok"]])
    plan = units.time_unit([r["planner_seconds"] for r in sel])
    header = ["method", "ok / n", "fleet distance (km)", "packages per km",
              f"makespan ({span[0]})", "gap to lower bound (%)",
              f"planner time, all runs ({plan[0]})", "failed checks"]
    table = Table(header)
    for s in (s for s in summary if s["world"] == w):
        if s["ok"]:
            k = 3600 / span[1]
            d = units.time_decimals(span)
            cells = [mean_pm(s["fleet_distance_mean"], s["fleet_distance_std"], 2),
                     mean_pm(s["packages_per_km_mean"], s["packages_per_km_std"], 2),
                     mean_pm(s["makespan_mean"] * k, s["makespan_std"] * k, d),
                     mean_pm(s["gap_mean"], s["gap_std"], 1)]
        elif s["unsupported"] == s["n"]:
            cells = ["unsupported: the method does not plan this world"] + ["–"] * 3
        else:
            cells = ["no ok plan"] + ["–"] * 3
        d = units.time_decimals(plan, fine=True)
        cells.append(mean_pm(s["planner_seconds_mean"] / plan[1],
                             s["planner_seconds_std"] / plan[1], d))
        table.rows.append([s["method"], f"{s['ok']} / {s['n']}"] + cells + [s["checks_failed"]])
    return table


def baseline_table(summary, methods, w):
    bases = [b for b in stats.BASELINES if b in methods]
    if not bases:
        return []
    table = Table(["method"] + [f"vs {b}: reduction, significance (t / W, n pairs)"
                                for b in bases])
    for s in (s for s in summary if s["world"] == w):
        cells = []
        for b in bases:
            if f"reduction_vs_{b}" not in s:
                base = next((t for t in summary if t["world"] == w and t["method"] == b), None)
                unsupported = s["unsupported"] == s["n"] or (
                    base is not None and base["unsupported"] == base["n"])
                cells.append("–" if b == s["method"] else "unsupported" if unsupported
                             else "no ok pair")
                continue
            cells.append(f"{100 * s[f'reduction_vs_{b}']:+.1f}% " +
                         significance(s[f"p_t_vs_{b}"], s[f"p_w_vs_{b}"], s[f"n_vs_{b}"]))
        table.rows.append([s["method"]] + cells)
    return [Para("Mean paired reduction in fleet distance, 1 - D_method / D_base, over the "
                 "trials where both plans are ok."), table]


def not_ok_counts(rows, w, m):
    """Why the plans of one world and method are not ok, as counts (a plan may have several)."""
    c = Counter()
    for r in rows:
        if r["world"] == w and r["method"] == m and not r["ok"]:
            c.update(category for category, _ in stats.not_ok_causes(r))
    return ", ".join(f"{k} {v}" for k, v in sorted(c.items())) or "–"


def limits_blocks(lim, comps, rows, w):
    """One world's limits table and relay comparisons."""
    sel = [s for s in lim if s["world"] == w]
    span = units.time_unit([r["makespan"] for r in rows if r["world"] == w and r["ok"]])
    d = units.time_decimals(span)
    blocks = [Para("Operating limits: plans ok and not ok out of the trials and why they are "
                   "not ok (counts; a plan may have several reasons), the delivered share "
                   "(delivered packages / packages, mean over trials; simulated when "
                   "simulated), range use (the largest of the robots' planned distance over "
                   "range: mean and largest over all plans, mean over ok plans) and fleet "
                   "distance and makespan over ok plans only.")]
    table = Table(["method", "n", "ok", "not ok", "why not ok", "delivered share",
                   "range use: mean / max", "range use, ok plans",
                   "fleet distance, ok plans (km)", f"makespan, ok plans ({span[0]})"])
    for s in sel:
        use = (["–", "–"] if math.isnan(s["range_use_mean"]) else
               [f"{s['range_use_mean']:.3f} / {s['range_use_max']:.3f}",
                fmt_num(s["ok_range_use_mean"], 3)])
        k = 3600 / span[1]
        table.rows.append([s["method"], s["n"], s["ok"], s["not_ok"],
                           not_ok_counts(rows, w, s["method"]),
                           f"{s['delivered_share_mean']:.3f}"] + use +
                          [mean_pm(s["ok_fleet_distance_mean"], s["ok_fleet_distance_std"], 2),
                           mean_pm(s["ok_makespan_mean"] * k, s["ok_makespan_std"] * k, d)])
    blocks.append(table)
    comp = [c for c in comps if c["world"] == w]
    if comp:
        blocks.append(Para("Relay planner against each method, over the trials where both plans "
                           "are ok: the mean reduction 1 - D_relay / D_method with its 95 % "
                           "t confidence interval, and the paired tests on fleet distance."))
        table = Table(["relay vs", "n pairs (both ok)", "only relay ok", "only method ok",
                       "reduction (95 % CI)", "significance (t / W, n pairs)"])
        for c in comp:
            if "reduction" in c:
                red = (f"{100 * c['reduction']:+.1f}% ({fmt_num(100 * c['ci_low'], 1)} to "
                       f"{fmt_num(100 * c['ci_high'], 1)} %)")
                p = significance(c["p_t"], c["p_w"], c["both_ok"])
            else:
                red, p = "–", "no ok pair"
            label = c["method"] if c["relay"] == stats.RELAY else f"{c['relay']} vs {c['method']}"
            table.rows.append([label, c["both_ok"], c["only_relay_ok"], c["only_method_ok"],
                               red, p])
        blocks.append(table)
    return blocks


def kind_name(name):
    """'20@2' as 'capacity 20, 2 m/s'."""
    capacity, speed = name.split("@")
    return f"capacity {capacity}, {speed} m/s"


def kinds_blocks(kinds, w):
    """A mixed-fleet world's table of what each robot kind does, or nothing."""
    sel = [k for k in kinds if k["world"] == w]
    if not sel:
        return []
    table = Table(["method", "robot kind", "ok plans", "share of fleet distance (%)",
                   "share of deliveries (%)", "distance (km)"])
    for k in sel:
        table.rows.append([k["method"], kind_name(k["kind"]), k["ok"],
                           f"{k['distance_share_mean']:.1f}", f"{k['delivered_share_mean']:.1f}",
                           f"{k['distance_km_mean']:.2f}"])
    return [Para("Mixed fleet: what each robot kind does, mean over the ok plans (planned "
                 "distances and deliveries)."), table]


def world_blocks(w, summary, rows, methods, extra, kinds=()):
    blocks = [Heading(2, w), summary_table(summary, rows, w)]
    blocks += baseline_table(summary, methods, w)
    blocks += kinds_blocks(kinds, w)
    if extra:
        blocks += limits_blocks(extra["limits"], extra["relay"], rows, w)
        blocks.append(Figure(f"Fleet distance versus makespan: {w}",
                             f"figures/{extra['scatter'][w]}.png", caption=False))
    return blocks


def figure_blocks(figures):
    return [Heading(2, "Figures")] + [Figure(t, f"figures/{name}.png") for t, name in figures]


def replay_blocks(replays, rows):
    """The replays (trial 0 of each world and method), each titled with whether its plan is ok."""
    if not replays:
        return []
    blocks = [Heading(2, "Replays (trial 0)"),
              Para("Trial 0 of each world and method as the batch rendered it; click to play. "
                   "The files are in `replays/` of this folder.")]
    for rp in replays:
        row = next((r for r in rows if r["world"] == rp["world"] and r["method"] == rp["method"]
                    and r["trial"] == 0), None)
        title = f"{rp['world']} / {rp['method']}"
        if row is not None and not row["ok"]:
            title += f" (not ok: {stats.not_ok_reason(row)})"
        blocks.append(Video(title, rp["video"], rp["poster"]))
    return blocks


def record_blocks(batch_path):
    """The section "Record": when this report was written, from which batch folder, and the
    batch's own record of who ran it, when and on which machine (machine.md beside batch.json,
    appended by tools/machine_stamp.sh each time a study script runs the batch)."""
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M:%S UTC")
    folder = os.path.dirname(batch_path) if batch_path else None
    blocks = [Heading(2, "Record"),
              Para(f"This report was written {now} by `relayfleet report`"
                   + (f" from the batch in `{folder}`." if folder else "."))]
    machine = os.path.join(folder, "machine.md") if folder else None
    if machine and os.path.isfile(machine):
        with open(machine) as f:
            blocks.append(Text(f.read()))
    else:
        blocks.append(Para("The batch folder has no machine.md, so the machine its planner times "
                           "were taken on is not recorded (tools/paper.sh and tools/relays.sh "
                           "write it)."))
    return blocks
