#!/usr/bin/python3
"""Statistics, figures and the written report of a relayfleet batch (docs/batch.md, "The report").

Called by `relayfleet report` with the merged results table; usable on its own:
    /usr/bin/python3 tools/report/report.py REPORT/results.csv --batch OUT/batch.json -o REPORT
Uses Debian's python3-numpy, python3-scipy and python3-matplotlib (call /usr/bin/python3).
The modules beside this file: stats (which plans count, comparisons, tests), figures, sections
and claims (the report's blocks), document (the blocks as report.md and report.html), replays.
"""
import sys

sys.dont_write_bytecode = True  # the script may be installed read-only: no __pycache__ beside it

import argparse  # noqa: E402
import json  # noqa: E402
import os  # noqa: E402
import re  # noqa: E402

import claims  # noqa: E402
import document  # noqa: E402
import figures  # noqa: E402
import replays  # noqa: E402
import sections  # noqa: E402
import stats  # noqa: E402


def slug(text):
    return re.sub(r"[^A-Za-z0-9._-]+", "_", text).strip("_") or "world"


def draw_figures(rows, summary, worlds, methods, fig_dir):
    """The figures of the section Figures, as (title, name) in order."""
    figures.setup()
    out = [("Fleet distance by world (ok plans)", "distance"),
           ("Packages per km (ok plans)", "packages_per_km"),
           ("Gap to the lower bound (ok plans)", "gap")]
    figures.bar_chart(summary, worlds, methods, "fleet_distance", "fleet distance (km)",
                      os.path.join(fig_dir, "distance"))
    figures.bar_chart(summary, worlds, methods, "packages_per_km", "packages per km",
                      os.path.join(fig_dir, "packages_per_km"))
    figures.bar_chart(summary, worlds, methods, "gap", "gap to lower bound (%)",
                      os.path.join(fig_dir, "gap"))
    if figures.ablation_chart(rows, worlds, methods, os.path.join(fig_dir, "ablation")):
        out.append(("Ablation: relay design (vcst-rcp) vs partition adaptation (gmm-lloyd)",
                    "ablation"))
    figures.scatter_chart(rows, worlds, methods, os.path.join(fig_dir, "distance_vs_makespan"))
    out.append(("Fleet distance versus makespan, every trial (hollow: not ok)",
                "distance_vs_makespan"))
    return out


def limits_extra(rows, worlds, methods, out_dir):
    """The limits and relay sections' data and per-world scatter figures, or None when the
    rows show no limit and no relay entry."""
    relays = stats.relay_labels(rows, methods)
    if not stats.has_limits(rows) and not relays:
        return None
    extra = {"limits": stats.limits_summary(rows, worlds, methods),
             "relay": stats.relay_comparisons(rows, worlds, methods, relays), "scatter": {}}
    for w in worlds:
        name = "distance_vs_makespan_" + slug(w)
        while name in extra["scatter"].values():
            name += "_"
        extra["scatter"][w] = name
        figures.world_scatter(rows, w, methods, os.path.join(out_dir, "figures", name))
    stats.write_csv(extra["limits"], os.path.join(out_dir, "limits.csv"))
    if extra["relay"]:
        stats.write_csv(extra["relay"], os.path.join(out_dir, "relay.csv"))
    return extra


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", help="merged results.csv")
    ap.add_argument("--batch", help="batch.json of the study (order and names)")
    ap.add_argument("--sources", nargs="*", default=[], help="batch output folders (for replays)")
    ap.add_argument("-o", "--out", required=True)
    a = ap.parse_args()
    rows = stats.load_rows(a.results)
    meta = json.load(open(a.batch)) if a.batch else {}
    worlds = meta.get("worlds") or list(dict.fromkeys(r["world"] for r in rows))
    methods = ([m["label"] for m in meta.get("methods", [])]
               or list(dict.fromkeys(r["method"] for r in rows)))
    worlds = [w for w in worlds if any(r["world"] == w for r in rows)]
    methods = [m for m in methods if any(r["method"] == m for r in rows)]
    os.makedirs(os.path.join(a.out, "figures"), exist_ok=True)

    summary = stats.summarise(rows, worlds, methods)
    stats.write_csv(summary, os.path.join(a.out, "summary.csv"))
    figs = draw_figures(rows, summary, worlds, methods, os.path.join(a.out, "figures"))
    extra = limits_extra(rows, worlds, methods, a.out)
    counts = stats.check_counts(rows, methods)
    kinds = stats.kind_summary(rows, worlds, methods)
    if kinds:
        stats.write_csv(kinds, os.path.join(a.out, "kinds.csv"))

    blocks = sections.intro(meta, summary, worlds, methods, extra["relay"] if extra else [])
    if extra or any(c["failed"] for c in counts):
        blocks += sections.checks_blocks(counts)
    for w in worlds:
        blocks += sections.world_blocks(w, summary, rows, methods, extra, kinds)
    blocks += claims.claims(rows, worlds, methods)
    blocks += sections.figure_blocks(figs)
    blocks += sections.replay_blocks(replays.collect(a.sources, worlds, methods, a.out), rows)
    blocks += sections.record_blocks(a.batch)
    with open(os.path.join(a.out, "report.md"), "w") as f:
        f.write(document.markdown(blocks))
    with open(os.path.join(a.out, "report.html"), "w") as f:
        f.write(document.html_page(f"relayfleet report: {meta.get('name', 'batch')}", blocks))
    failed = sum(c["failed"] for c in counts)
    not_ok = sum(1 for r in rows if not r["ok"])
    # The folder is not named: `relayfleet report` builds it under a temporary name and prints
    # where it ends up.
    print(f"report: {len(rows)} rows, {len(worlds)} worlds, {len(methods)} methods; {not_ok} "
          f"plans not ok (not ranked); {failed} of {len(rows)} runs failed their check")
    return 0


if __name__ == "__main__":
    sys.exit(main())
