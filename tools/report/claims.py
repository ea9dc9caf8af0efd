"""The paper's headline claims next to what a study measured (docs/results-intro.md), as
document blocks. Every figure pairs only trials where both plans are ok (stats.paired)."""
import math

import numpy as np

from document import Heading, Para, Table
from sections import fmt_p
from stats import combined_p, paired, paired_ratio, tests

# The paper's claims against its "Hungarian assignment" (docs/results-intro.md). The paper does
# not say whether a trip carries one package or up to C, so each is measured against both.
DIRECT = ["hungarian", "hungarian-batched"]


def claim_verdict(value, lo, hi=math.inf):
    """Verdict of a measured figure against the paper's range [lo, hi] (larger is better)."""
    if math.isnan(value) or value < lo:
        return "**not reproduced**"
    return "exceeded" if value > hi else "reproduced"


def claims(rows, worlds, methods):
    """The paper's headline claims next to what this study measured (blocks; none unless
    the study has the methods they compare)."""
    need = {"vcst-rcp", "vcst-geo", "gmm-lloyd"}
    bases = [b for b in DIRECT if b in methods]
    if not need <= set(methods) or not bases:
        return []
    # The claims are about ok plans: a study whose vcst-rcp planned nothing (its worlds are of a
    # form it does not plan, or no plan was ok) has nothing to hold against them.
    if not any(r["ok"] and r["method"] == "vcst-rcp" for r in rows):
        return [Heading(2, "Against the paper's claims"), Para(
            "Not measured: `vcst-rcp` has no ok plan in this study (its rows are unsupported or "
            "not ok), so none of the paper's claims can be held against it here.")]

    def reduction(method, base, w):
        x, y = paired(rows, w, method, base)
        return float(np.mean(1.0 - x / y)) if len(x) else float("nan")

    def ppk_gain(base, w):
        x, y = paired_ratio(rows, w, "vcst-rcp", base, "packages_per_km")
        return float(np.mean(x / y - 1.0)) if len(x) else float("nan")

    blocks = [Heading(2, "Against the paper's claims"), Para(
        "The paper compares with \"Hungarian assignment\" without saying whether a trip carries "
        "one package or up to C, so each of those claims is measured against `hungarian` (one "
        "package per trip) and against `hungarian-batched` (up to C per trip). A claim counts as "
        "reproduced when the measured figure lies within the paper's stated range, as exceeded "
        "when it is better than that range and as not reproduced when it is worse. Where the "
        "paper gives only a value (the ablation), the range is that value ± 5 percentage points. "
        "Reductions are means over worlds of the per-world mean paired reduction "
        "1 - D_method / D_base over the trials where both plans are ok; the smallest and largest "
        "world follow in parentheses. A p-value here is the larger of the t-test's and the "
        "Wilcoxon test's, as for the stars.")]
    direct = Table(["claim (paper)", "paper's range"] +
                   [h for b in bases for h in (f"measured vs `{b}`", "verdict")])

    def direct_row(claim, rng, cells):
        direct.rows.append([claim, rng] + [x for cell in cells for x in cell])

    cells = []
    for b in bases:
        red = [100 * reduction("vcst-rcp", b, w) for w in worlds]
        m = float(np.mean(red))
        cells.append((f"{m:.1f} % ({min(red):.1f} to {max(red):.1f} %)", claim_verdict(m, 18, 50)))
    direct_row("vcst-rcp reduces fleet distance by 31 % on average, 18 % to nearly 50 % by "
               "scenario",
               "18 to 50 %", cells)
    cells = []
    for b in bases:
        g = [100 * ppk_gain(b, w) for w in worlds]
        m = float(np.mean(g))
        cells.append((f"{m:+.1f} % ({min(g):+.1f} to {max(g):+.1f} %)", claim_verdict(m, 50)))
    direct_row("over 50 % more packages per km", "over +50 %", cells)
    cells = []
    for b in bases:
        res = [(reduction("vcst-rcp", b, w), larger_p(rows, w, "vcst-rcp", b)) for w in worlds]
        good = sum(1 for r, p in res if r > 0 and p < 1e-3)
        ps = [p for _, p in res]
        pmax = float("nan") if any(math.isnan(p) for p in ps) else max(ps)
        cells.append((f"shorter at p < 1e-3 in {good} of {len(worlds)} worlds; largest p "
                      f"(t-test, Wilcoxon) {fmt_p(pmax)}",
                      "reproduced" if good == len(worlds) else "**not reproduced**"))
    direct_row("improvements statistically significant, p < 1e-3", "p < 1e-3 in every world", cells)
    blocks.append(direct)

    # Claims whose reference is not a direct baseline: the ablation and the CVRP comparison.
    other = Table(["claim (paper)", "paper's range", "measured", "verdict"])
    relay = [100 * reduction("vcst-rcp", "vcst-geo", w) for w in worlds]
    part = [100 * reduction("gmm-lloyd", "vcst-geo", w) for w in worlds]
    mr, mpart = float(np.mean(relay)), float(np.mean(part))
    other.rows.append(["ablation: relay design (vcst-rcp) improves fleet distance over vcst-geo "
                       "by +19.5 %", "+14.5 to +24.5 %",
                       f"{mr:+.1f} % ({min(relay):+.1f} to {max(relay):+.1f} %)",
                       claim_verdict(mr, 14.5, 24.5)])
    other.rows.append(["ablation: partition adaptation (gmm-lloyd) improves it by +12.6 %",
                       "+7.6 to +17.6 %",
                       f"{mpart:+.1f} % ({min(part):+.1f} to {max(part):+.1f} %)",
                       claim_verdict(mpart, 7.6, 17.6)])
    other.rows.append(["ablation: both improve on vcst-geo, relay design more",
                       "relay > partition > 0", f"relay {mr:+.1f} %, partition {mpart:+.1f} %",
                       "reproduced" if mr > mpart > 0 else "**not reproduced**"])
    for base in ("cvrp", "cvrp-all"):
        if base not in methods:
            continue
        r = [reduction("vcst-rcp", base, w) for w in worlds]
        ps = [larger_p(rows, w, "vcst-rcp", base) for w in worlds]
        better = sum(1 for x, p in zip(r, ps) if x > 0 and p < 0.05)
        other.rows.append([f"significantly outperforms OR-Tools CVRP (here: our HGS-based "
                           f"`{base}`)",
                           "shorter, p < 0.05, in every world",
                           f"vcst-rcp {100 * np.mean(r):+.1f} % on average; significantly shorter "
                           f"in {better} of {len(worlds)} worlds",
                           "reproduced" if better == len(worlds) else "**not reproduced**"])
    return blocks + [other]


def larger_p(rows, w, method, base):
    """The larger of the t-test's and the Wilcoxon test's p-values (nan without two pairs)."""
    return combined_p(*tests(*paired(rows, w, method, base)))
