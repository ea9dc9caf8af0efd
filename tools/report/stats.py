"""The statistics of a relayfleet report (docs/batch.md, "The report"): which plans count, the
per-world summaries and the paired comparisons with their tests."""
import csv
import math
import warnings

import numpy as np
from scipy import stats

BASELINES = ["hungarian", "hungarian-batched", "cvrp"]
RELAY = "relay"
# Significance levels and their stars, strictest last.
LEVELS = [(0.05, "*"), (0.01, "**"), (0.001, "***")]
FLOATS = ("fleet_distance", "makespan", "packages_per_km", "lower_bound", "planner_seconds",
          "sim_fleet_distance", "sim_makespan", "range_use")
INTS = ("trial", "packages", "robots", "handoffs", "plan_violations", "violations", "delivered",
        "unserved")


def load_rows(path):
    """The rows of a results.csv, numbers parsed; an empty `gap` (a plan that is not ok) is
    None."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for k in FLOATS:
            r[k] = float(r.get(k) or 0)
        for k in INTS:
            r[k] = int(r.get(k) or 0)
        r["gap"] = float(r["gap"]) if r.get("gap") not in (None, "") else None
        r.setdefault("status", "ok")
        r.setdefault("check", "")
        r["ok"] = is_ok(r)
    return rows


def is_ok(r):
    """The rule by which plans are ranked (the same as is_ok_run in tools/study/pipeline.cpp,
    which leaves the gap of every other row empty): status ok, every package served and
    delivered, no static violation, and a check that did not fail."""
    return (r["status"] == "ok" and r["unserved"] == 0 and r["delivered"] == r["packages"]
            and r["plan_violations"] == 0 and r["check"] != "fail")


def is_unsupported(r):
    """A run whose method does not plan the scenario (status unsupported): never ok, and
    counted apart from the runs that are not ok (the same rule as is_unsupported_row in
    tools/study/results.cpp)."""
    return r["status"] == "unsupported"


def not_ok_causes(r):
    """What makes a row not ok, each cause as (its category, for counting; its words, with the
    row's own numbers); empty when the row is ok."""
    if is_unsupported(r):
        # The method does not plan the scenario: nothing else about the row is a finding.
        return [("unsupported", "unsupported: " + (r.get("reason") or "no reason given"))]
    causes = []
    if r["status"] != "ok":
        kind = r.get("reason_kind") or ""
        causes.append((f"{r['status']} ({kind})" if kind else r["status"], r["status"]))
    if r["unserved"] or r["delivered"] < r["packages"]:
        causes.append(("not all delivered",
                       f"{r['packages'] - r['delivered']} of {r['packages']} packages not "
                       "delivered"))
    if r["plan_violations"]:
        causes.append(("plan violations", f"{r['plan_violations']} plan violations"))
    if r["check"] == "fail":
        causes.append(("failed check", "failed its check"))
    return causes


def not_ok_reason(r):
    """Why a row is not ok, in a few words ("" when it is)."""
    return ", ".join(words for _, words in not_ok_causes(r))


def paired_ratio(rows, world, method, base, col):
    """Per-trial values of col for method and base on the same scenarios, over the trials where
    both plans are ok (the only pairs any comparison uses)."""
    def values(m):
        return {r["trial"]: r[col] for r in rows
                if r["world"] == world and r["method"] == m and r["ok"]}
    a, b = values(method), values(base)
    trials = sorted(set(a) & set(b))
    return np.array([a[t] for t in trials]), np.array([b[t] for t in trials])


def paired(rows, world, method, base):
    """Per-trial fleet distances of method and base where both plans are ok."""
    return paired_ratio(rows, world, method, base, "fleet_distance")


def tests(x, y):
    """Paired t-test and Wilcoxon signed-rank p-values (two-sided) of x versus y."""
    if len(x) < 2:
        return float("nan"), float("nan")
    d = x - y
    if np.allclose(d, 0.0):
        return 1.0, 1.0
    with warnings.catch_warnings():  # scipy's notes on ties and small samples: n is reported
        warnings.simplefilter("ignore")
        t = stats.ttest_rel(x, y).pvalue
        try:
            w = stats.wilcoxon(x, y).pvalue
        except ValueError:
            w = float("nan")
    return float(t), float(w)


def combined_p(p_t, p_w):
    """The p-value the stars use: the larger of the two, so a difference is starred at a level
    only when both tests reach it."""
    if any(p is None or math.isnan(p) for p in (p_t, p_w)):
        return float("nan")
    return max(p_t, p_w)


def stars(p):
    if p is None or math.isnan(p):
        return ""
    mark = "n.s."
    for level, s in LEVELS:
        if p < level:
            mark = s
    return mark


def wilcoxon_min_p(n):
    """The smallest two-sided p-value the exact Wilcoxon signed-rank test can give on n pairs
    (every difference of one sign): 2 / 2^n."""
    return 2.0 / 2.0 ** n if n > 0 else 1.0


def min_pairs(level):
    """The fewest pairs with which the Wilcoxon test can reach p < level."""
    n = 1
    while wilcoxon_min_p(n) >= level:
        n += 1
    return n


def compare(x, y):
    """Paired comparison of fleet distances x (a method) and y (its reference), one pair per
    trial: n, the mean reduction mean(1 - x / y), its 95 % t confidence interval (nan below two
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


def mean_std(values):
    v = np.array(values, dtype=float)
    if len(v) == 0:
        return float("nan"), float("nan")
    return float(v.mean()), float(v.std(ddof=1)) if len(v) > 1 else 0.0


# Summary columns: row key, scale to the unit of summary.csv (km, 1/km, h, %; fixed, whatever
# unit a table of the report shows them in).
SUMMARY = [("fleet_distance", 1e-3), ("packages_per_km", 1.0), ("makespan", 1 / 3600),
           ("gap", 100.0)]


def groups(rows, worlds, methods):
    """Per world and method in the study's order, with at least one row: (world, method, its
    rows, its ok rows)."""
    for w in worlds:
        for m in methods:
            sel = [r for r in rows if r["world"] == w and r["method"] == m]
            if sel:
                yield w, m, sel, [r for r in sel if r["ok"]]


def summarise(rows, worlds, methods):
    """Per world and method: n, ok plans, mean and std over the ok plans of fleet distance (km),
    packages per km, makespan (h) and gap (%), planner time (s) over all runs, failed checks,
    violations, and against each baseline the paired comparison over trials where both are ok."""
    out = []
    for w, m, sel, ok in groups(rows, worlds, methods):
        rec = {"world": w, "method": m, "n": len(sel), "ok": len(ok),
               "unsupported": sum(1 for r in sel if is_unsupported(r))}
        for col, scale in SUMMARY:
            rec[col + "_mean"], rec[col + "_std"] = mean_std(
                [r[col] * scale for r in ok if r[col] is not None])
        rec["planner_seconds_mean"], rec["planner_seconds_std"] = mean_std(
            [r["planner_seconds"] for r in sel])
        rec["checks_failed"] = sum(1 for r in sel if r["check"] == "fail")
        rec["violations"] = sum(r["violations"] for r in sel)
        for base in BASELINES:
            if base == m or base not in methods:
                continue
            x, y = paired(rows, w, m, base)
            if len(x) == 0:
                continue
            c = compare(x, y)
            rec[f"n_vs_{base}"] = c["n"]
            rec[f"reduction_vs_{base}"] = c["reduction"]
            rec[f"p_t_vs_{base}"], rec[f"p_w_vs_{base}"] = c["p_t"], c["p_w"]
        out.append(rec)
    return out


def has_limits(rows):
    """True when some row shows an operating limit at work, or a plan that is not ok (an
    unsupported row is neither: its method did not plan the scenario)."""
    return any((not r["ok"] and not is_unsupported(r)) or r["range_use"] > 0 for r in rows)


def relay_labels(rows, methods):
    """The method entries (labels) that run the relay planner."""
    return [m for m in methods if any(r["method"] == m and r.get("method_name", m) == RELAY
                                      and not is_unsupported(r) for r in rows)]


def limits_summary(rows, worlds, methods):
    """Per world and method: plans ok and not ok, the delivered share (delivered / packages,
    mean over trials), range use (the largest robot's planned distance over its range: mean and
    largest over all plans, mean over ok plans; nan without ranges) and fleet distance (km) and
    makespan (h) over ok plans."""
    out = []
    for w, m, sel, ok in groups(rows, worlds, methods):
        share = [r["delivered"] / r["packages"] if r["packages"] else 1.0 for r in sel]
        use = [r["range_use"] for r in sel if r["range_use"] > 0]
        use_ok = [r["range_use"] for r in ok if r["range_use"] > 0]
        dist = mean_std([r["fleet_distance"] / 1000 for r in ok])
        span = mean_std([r["makespan"] / 3600 for r in ok])
        out.append({"world": w, "method": m, "n": len(sel), "ok": len(ok),
                    "not_ok": len(sel) - len(ok),
                    "status_not_ok": sum(1 for r in sel if r["status"] != "ok"),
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
        ok = {(r["method"], r["trial"]): r["ok"] for r in rows if r["world"] == w}
        trials = sorted({t for _, t in ok})
        for rl in relays:
            for m in methods:
                if m in relays:
                    continue
                rec = {"world": w, "relay": rl, "method": m,
                       "both_ok": sum(1 for t in trials if ok.get((rl, t)) and ok.get((m, t))),
                       "only_relay_ok": sum(1 for t in trials if ok.get((rl, t))
                                            and ok.get((m, t)) is False),
                       "only_method_ok": sum(1 for t in trials if ok.get((m, t))
                                             and ok.get((rl, t)) is False)}
                x, y = paired(rows, w, rl, m)
                if len(x):
                    rec.update({k: v for k, v in compare(x, y).items() if k != "n"})
                out.append(rec)
    return out


def kinds_of(r):
    """A mixed-fleet row's robot kinds as (name, distance in m, packages delivered), by
    increasing capacity; empty for a fleet of one kind (docs/batch.md, "Robot kinds")."""
    if not r.get("robot_kinds"):
        return []
    names = r["robot_kinds"].split(";")
    dist = [float(v) for v in r["kind_distance"].split(";")]
    done = [int(v) for v in r["kind_delivered"].split(";")]
    return list(zip(names, dist, done))


def kind_summary(rows, worlds, methods):
    """Per mixed-fleet world, method and robot kind, over the ok plans: the kind's share of the
    fleet distance and of the deliveries (%, mean over trials) and its distance (km, mean)."""
    out = []
    for w, m, _, ok in groups(rows, worlds, methods):
        per = {}
        for r in ok:
            total_d = sum(d for _, d, _ in kinds_of(r))
            total_n = sum(n for _, _, n in kinds_of(r))
            for name, d, n in kinds_of(r):
                per.setdefault(name, []).append(
                    (100 * d / total_d if total_d else 0.0, 100 * n / total_n if total_n else 0.0,
                     d / 1000))
        for name, v in per.items():
            a = np.array(v)
            out.append({"world": w, "method": m, "kind": name, "ok": len(v),
                        "distance_share_mean": float(a[:, 0].mean()),
                        "delivered_share_mean": float(a[:, 1].mean()),
                        "distance_km_mean": float(a[:, 2].mean())})
    return out


def check_counts(rows, methods):
    """Per method entry: simulated runs, failed checks, and of those the ones whose status is ok
    and the ones whose plan has static violations (the `check` column is `fail` for either)."""
    out = []
    for m in methods:
        sel = [r for r in rows if r["method"] == m]
        sim = [r for r in sel if r.get("simulated", "true") == "true"]
        failed = [r for r in sel if r["check"] == "fail"]
        out.append({"method": m, "runs": len(sel), "simulated": len(sim), "failed": len(failed),
                    "failed_ok": sum(1 for r in failed if r["status"] == "ok"),
                    "failed_plan_violations": sum(1 for r in failed if r["plan_violations"] > 0)})
    return out


def write_csv(records, path):
    """Records (dicts) as CSV, the union of their keys as columns; floats with 6 digits."""
    keys = []
    for s in records:
        for k in s:
            if k not in keys:
                keys.append(k)
    with open(path, "w", newline="") as f:
        wr = csv.DictWriter(f, fieldnames=keys, lineterminator="\n")
        wr.writeheader()
        for s in records:
            wr.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in s.items()})
