#!/usr/bin/env python3
"""Summarise a merged reproduction for the verdicts of docs/reproduction.md.

    scripts/reproduce-verdicts.py DIR      (DIR holds fig3.csv, fig4.csv, fig5.csv from `enskog merge`)

Per figure, phi and alpha and quantity: the mean over the simulated abscissae of theory - MD (the paper's
comparison), Sonine error = theory - DSMC(exact) and Enskog error = DSMC(kick) - MD, each as mean ± one
standard error of the mean (errors of the points combined in quadrature / n), and chi2/n of theory - MD.
"""
import csv, math, sys, collections

def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))

def main(d):
    print("| fig | phi | alpha | quantity | n | theory - MD | chi2/n (theory vs MD) | Sonine (theory - DSMC exact) | Enskog (DSMC - MD) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for fig in ["fig3", "fig4", "fig5"]:
        try:
            rs = rows(f"{d}/{fig}.csv")
        except FileNotFoundError:
            continue
        by = collections.defaultdict(dict)
        for r in rs:
            by[(r["phi"], r["alpha"], r["x"])][r["method"]] = r
        groups = collections.defaultdict(list)
        for (phi, alpha, x), m in by.items():
            if all(k in m for k in ("theory", "dsmc", "dsmc-exact", "md")):
                groups[(phi, alpha)].append(m)
        for (phi, alpha) in sorted(groups, key=lambda k: (float(k[0]), float(k[1]))):
            for q, label in [("temperature_ratio", "T1/T2"), ("lambda1", "lambda1"), ("lambda2", "lambda2")]:
                ms = groups[(phi, alpha)]
                def diff(a, b):
                    vals, errs = [], []
                    for m in ms:
                        va, vb = float(m[a][q]), float(m[b][q])
                        ea = float(m[a][q + "_err"] or 0); eb = float(m[b][q + "_err"] or 0)
                        vals.append(va - vb); errs.append(math.hypot(ea, eb))
                    n = len(vals)
                    mean = sum(vals) / n
                    se = math.sqrt(sum(e * e for e in errs)) / n
                    chi2 = sum((v / e) ** 2 for v, e in zip(vals, errs) if e > 0) / n
                    return mean, se, chi2, n
                tm = diff("theory", "md"); so = diff("theory", "dsmc-exact"); en = diff("dsmc", "md")
                print(f"| {fig} | {phi} | {alpha} | {label} | {tm[3]} | {tm[0]:+.4f} ± {tm[1]:.4f} | {tm[2]:.1f} | "
                      f"{so[0]:+.4f} ± {so[1]:.4f} | {en[0]:+.4f} ± {en[1]:.4f} |")

if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
