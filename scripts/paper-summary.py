#!/usr/bin/env python3
"""Error decomposition of one merged figure of `enskog reproduce` (docs/reproduction.md).

    scripts/paper-summary.py docs/figures/reproduce-paper/fig4.csv [--every K]

At every simulated abscissa (every K-th one for the transients of Figs. 1-2) and for T1/T2, lambda1, lambda2:
the theory lines (first Sonine, second Sonine s2, the Sonine series sN), DSMC with the exact bath, DSMC with the
MD kick, MD, and the differences
    Sonine error  = theory - DSMC(exact)   (and s2 - DSMC(exact), sN - DSMC(exact): what is left after the
                                            higher Sonine orders)
    Enskog error  = DSMC(kick) - MD        (same kick, same N, same estimator: only the closure differs)
    theory - MD                            (the paper's comparison)
each as value ± one standard error (errors of independent runs added in quadrature).
Then, per (phi, alpha, quantity), the mean of each difference over the abscissae with the standard error of
that mean and chi2/n of the differences against their errors (about 1 if the difference is zero).
"""
import argparse, csv, math, collections

SIMS = ("dsmc-exact", "dsmc", "md")
QUANTITIES = (("temperature_ratio", "T1/T2"), ("lambda1", "λ1"), ("lambda2", "λ2"))
# (label, minuend, subtrahend)
DIFFS = (
    ("Sonine error", "theory", "dsmc-exact"),
    ("s2 - DSMC", "sonine2", "dsmc-exact"),
    ("sN - DSMC", "sonine-n", "dsmc-exact"),
    ("Enskog error", "dsmc", "md"),
    ("theory - MD", "theory", "md"),
)


def value(rows, method, q):
    r = rows.get(method)
    if r is None or r[q] == "":
        return None
    return float(r[q]), float(r[q + "_err"] or 0.0)


def diff(a, b):
    if a is None or b is None:
        return None
    return a[0] - b[0], math.hypot(a[1], b[1])


def pm(v, digits):
    if v is None:
        return "–"
    if v[1] == 0:
        return f"{v[0]:+.{digits}f}"
    return f"{v[0]:+.{digits}f} ± {v[1]:.{digits}f}"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("csv")
    ap.add_argument("--every", type=int, default=1, help="keep every K-th simulated abscissa in the point table")
    args = ap.parse_args()
    with open(args.csv) as f:
        rows = list(csv.DictReader(f))
    by = collections.defaultdict(dict)
    for r in rows:
        by[(float(r["phi"]), float(r["alpha"]), r["case"], float(r["x"]))][r["method"]] = r
    points = sorted(k for k, m in by.items() if all(s in m for s in SIMS))
    if not points:
        raise SystemExit(f"{args.csv}: no abscissa with all of {', '.join(SIMS)}")
    parameter = rows[0]["parameter"]
    digits = 4
    print(f"### Decomposition at the simulated points ({parameter}; ± one standard error)")
    print()
    head = ["phi", "alpha", "case", parameter, "quantity", "theory", "s2", "sN", "DSMC exact", "DSMC kick", "MD"]
    head += [d[0] for d in DIFFS]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    groups = collections.defaultdict(list)
    for i, k in enumerate(points):
        phi, alpha, case, x = k
        m = by[k]
        for q, label in QUANTITIES:
            ds = [diff(value(m, a, q), value(m, b, q)) for _, a, b in DIFFS]
            groups[(phi, alpha, case, label)].append(ds)
            if i % args.every:
                continue
            cells = [f"{phi:g}", f"{alpha:g}", case, f"{x:g}", label]
            cells += [pm(value(m, meth, q), digits) for meth in ("theory", "sonine2", "sonine-n") + SIMS]
            cells += [pm(d, digits) for d in ds]
            print("| " + " | ".join(cells) + " |")
    print()
    print("### Per state: mean difference over the abscissae (± s.e. of the mean) and chi2/n")
    print()
    head = ["phi", "alpha", "case", "quantity", "n"] + [d[0] for d in DIFFS]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for (phi, alpha, case, label), dss in groups.items():
        cells = [f"{phi:g}", f"{alpha:g}", case, label, str(len(dss))]
        for j in range(len(DIFFS)):
            ds = [d[j] for d in dss if d[j] is not None]
            if not ds:
                cells.append("–")
                continue
            n = len(ds)
            mean = sum(v for v, _ in ds) / n
            se = math.sqrt(sum(e * e for _, e in ds)) / n
            chi2 = sum((v / e) ** 2 for v, e in ds if e > 0) / n
            cells.append(f"{mean:+.{digits}f} ± {se:.{digits}f} (χ²/n {chi2:.1f})")
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
