#!/usr/bin/env python3
"""Mean and standard deviation of every Table 2 entry over several analyses (pack seeds, pack sizes).

    scripts/table2_spread.py [--table table2_paper|table2] A/analyze/analysis.json B/analyze/analysis.json ...

Prints one Markdown table: per geometry and f_r, mean +- sample standard deviation over the
analyses (n = number of analyses that have the entry), and the paper's value where analysis.json
holds a paper_comparison. Needs python3 only.
"""
import json
import math
import sys

QUANTITIES = [("xi_late", "xi late"), ("H0_kJ_per_mol", "H_0 (kJ/mol)"), ("n0", "n_0"),
              ("H_inf_kJ_per_mol", "H_inf (kJ/mol)"), ("n_inf", "n_inf")]


def main(argv):
    table = "table2_paper"
    if len(argv) > 1 and argv[0] == "--table":
        table, argv = argv[1], argv[2:]
    if not argv:
        sys.exit(__doc__)
    values, paper = {}, {}
    for path in argv:
        with open(path) as f:
            a = json.load(f)
        for t in a[table]:
            for q, _ in QUANTITIES:
                if t.get(q) is not None:
                    values.setdefault((t["geometry"], t["film_retardation"], q), []).append(t[q])
        for e in a.get("paper_comparison", {}).get("table2", []):
            paper[(e["geometry"], e["film_retardation"], e["quantity"])] = e["paper"]
    groups = sorted({(g, fr) for g, fr, _ in values}, key=lambda k: (k[0] != "3d", k[0], -k[1]))
    print("| geometry | f_r | " + " | ".join(name for _, name in QUANTITIES) + " |")
    print("|---|---|" + "---|" * len(QUANTITIES))
    for g, fr in groups:
        cells = []
        for q, _ in QUANTITIES:
            v = values.get((g, fr, q), [])
            if not v:
                cells.append("n/a")
                continue
            mean = sum(v) / len(v)
            std = math.sqrt(sum((x - mean) ** 2 for x in v) / (len(v) - 1)) if len(v) > 1 else float("nan")
            p = paper.get((g, fr, q))
            cells.append("%.3g +- %.2g (n=%d)%s" % (mean, std, len(v), "; paper %g" % p if p is not None else ""))
        print("| %s | %g | %s |" % (g, fr, " | ".join(cells)))


if __name__ == "__main__":
    main(sys.argv[1:])
