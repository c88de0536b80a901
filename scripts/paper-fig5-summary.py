#!/usr/bin/env python3
"""Case III (Fig. 5) of the paper preset: one mechanical species at every composition, so per (phi, alpha) the
three simulated abscissae sample one state. Prints, per (phi, alpha), the inverse-variance mean over the
abscissae of lambda (both species pooled) for theory, Sonine series, DSMC (exact bath, kick) and MD, the
decomposition Sonine error = theory - DSMC(exact), Enskog error = DSMC(kick) - MD, paper comparison
theory - MD; and the calibration of the error bars from the exact symmetries T1/T2 = 1, lambda1 = lambda2.

    scripts/paper-fig5-summary.py docs/figures/reproduce-paper/fig5.csv
"""
import csv, math, sys, collections

rows = list(csv.DictReader(open(sys.argv[1])))
sims = ("dsmc-exact", "dsmc", "md")
by = collections.defaultdict(dict)
for r in rows:
    by[(float(r["phi"]), float(r["alpha"]), float(r["x"]))][r["method"]] = r
def f(r, k):
    return float(r[k]), float(r[k + "_err"] or 0)
def mean(vals):
    w = [1 / e**2 for _, e in vals]
    return sum(v * wi for (v, _), wi in zip(vals, w)) / sum(w), 1 / math.sqrt(sum(w))
print("| phi | alpha | quantity | theory | Sonine series | DSMC exact | DSMC kick | MD | Sonine error | series - DSMC | Enskog error | theory - MD |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|")
calib = collections.defaultdict(list)
for (phi, alpha) in sorted({(k[0], k[1]) for k, m in by.items() if all(s in m for s in sims)}):
    pts = [m for k, m in by.items() if k[0] == phi and k[1] == alpha and all(s in m for s in sims)]
    for s in sims:
        for m in pts:
            t, e = f(m[s], "temperature_ratio"); calib[(s, "T1/T2 - 1")].append((t - 1) / e)
            a, ea = f(m[s], "lambda1"); b, eb = f(m[s], "lambda2"); calib[(s, "lambda1 - lambda2")].append((a - b) / math.hypot(ea, eb))
    est = {}
    for s in sims:
        est[s] = mean([x for m in pts for x in (f(m[s], "lambda1"), f(m[s], "lambda2"))])
    th = float(pts[0]["theory"]["lambda1"]); sn = float(pts[0]["sonine-n"]["lambda1"])
    d = lambda a, b: (a[0] - b[0], math.hypot(a[1], b[1]))
    pm = lambda v: f"{v[0]:+.5f} ± {v[1]:.5f}"
    print(f"| {phi} | {alpha} | λ (pooled) | {th:+.5f} | {sn:+.5f} | {pm(est['dsmc-exact'])} | {pm(est['dsmc'])} | {pm(est['md'])} | "
          f"{pm(d((th, 0), est['dsmc-exact']))} | {pm(d((sn, 0), est['dsmc-exact']))} | {pm(d(est['dsmc'], est['md']))} | {pm(d((th, 0), est['md']))} |")
print()
print("Error-bar calibration from the exact symmetries (z = deviation / quoted s.e.; chi2/n about 1 if calibrated):")
print()
print("| method | symmetry | n | chi2/n | max abs z |")
print("|---|---|---:|---:|---:|")
for (s, q), z in sorted(calib.items()):
    print(f"| {s} | {q} | {len(z)} | {sum(v * v for v in z) / len(z):.2f} | {max(abs(v) for v in z):.2f} |")
