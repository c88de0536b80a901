#!/usr/bin/env python3
"""Error decomposition of one merged figure of `enskog reproduce` (docs/reproduction.md).

    scripts/paper-summary.py docs/figures/reproduce-paper/fig4.csv [--every K]

At every simulated abscissa (every K-th one for the transients of Figs. 1-2) and for T1/T2, lambda1, lambda2:
the theory lines (first Sonine, second Sonine s2, the Sonine series sN), DSMC with the exact bath, DSMC with the
MD kick, MD, and the differences
    Sonine error  = theory - DSMC(exact)   (and s2 - DSMC(exact), sN - DSMC(exact): what is left after the
                                            higher Sonine orders)
    Enskog error  = DSMC(kick) - MD        (same kick, same N, same estimator: only the closure differs)
    kick          = DSMC(kick) - DSMC(exact) (the finite kick interval; steady figures only: in a transient the
                                            kicked samples are stamped dt/2 earlier)
    theory - MD                            (the paper's comparison; = Sonine + kick + Enskog)
    Maxwellian - DSMC(exact)               (T1/T2 only: what neglecting the cumulants costs, Sec. V)
each as value ± one standard error (errors of independent runs added in quadrature).
For the transients (t/t0) T/T0 as well. Then, per (phi, alpha, quantity), the mean of each difference over the abscissae with the standard error of
that mean and chi2/n of the differences against their errors (about 1 if the difference is zero).
"""
import argparse, bisect, csv, math, collections

SIMS = ("dsmc-exact", "dsmc", "md")
QUANTITIES = (("temperature_ratio", "T1/T2"), ("lambda1", "λ1"), ("lambda2", "λ2"))
# (label, minuend, subtrahend)
DIFFS = (
    ("Sonine error", "theory", "dsmc-exact"),
    ("s2 - DSMC", "sonine2", "dsmc-exact"),
    ("sN - DSMC", "sonine-n", "dsmc-exact"),
    ("Enskog error", "dsmc", "md"),
    ("kick", "dsmc", "dsmc-exact"),
    ("theory - MD", "theory", "md"),
    ("Maxwellian - DSMC", "maxwellian", "dsmc-exact"),
)


def value(rows, method, q):
    r = rows.get(method)
    if r is None or r[q] == "":
        return None
    return float(r[q]), float(r[q + "_err"] or 0.0)


def lagrange(xs, ys, x):
    """The cubic through the four samples around x (the theory of a transient at a simulation's sample time)."""
    j = min(max(bisect.bisect_left(xs, x) - 2, 0), len(xs) - 4)
    total = 0.0
    for a in range(j, j + 4):
        w = 1.0
        for b in range(j, j + 4):
            if b != a:
                w *= (x - xs[b]) / (xs[a] - xs[b])
        total += w * ys[a]
    return total


def transient_points(rows):
    """Transients: the k-th sample of every simulation is one point. The kicked methods stamp a cycle average at
    the cycle's midpoint (t - dt/2), the exact bath and the theory at t, so each theory value in a difference is
    taken at the time of the simulation it is compared with (cubic interpolation of the theory samples)."""
    series = collections.defaultdict(list)
    for r in rows:
        series[r["method"]].append(r)
    for v in series.values():
        v.sort(key=lambda r: float(r["x"]))
    n = min(len(series[s]) for s in SIMS)
    points = []
    for k in range(n):
        first = series[SIMS[0]][k]
        m = {s: series[s][k] for s in SIMS}
        key = (float(first["phi"]), float(first["alpha"]), first["case"], float(first["x"]))
        points.append((key, m, series))
    return points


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
    parameter = rows[0]["parameter"]
    if parameter == "t/t0":
        points = transient_points(rows)
    else:
        by = collections.defaultdict(dict)
        for r in rows:
            by[(float(r["phi"]), float(r["alpha"]), r["case"], float(r["x"]))][r["method"]] = r
        points = [(k, by[k], None) for k in sorted(k for k, m in by.items() if all(s in m for s in SIMS))]
    if not points:
        raise SystemExit(f"{args.csv}: no abscissa with all of {', '.join(SIMS)}")
    quantities = QUANTITIES + ((("temperature", "T/T0"),) if parameter == "t/t0" else ())
    digits = 4
    print(f"### Decomposition at the simulated points ({parameter}; ± one standard error)")
    print()
    head = ["phi", "alpha", "case", parameter, "quantity", "theory", "s2", "sN", "DSMC exact", "DSMC kick", "MD"]
    head += [d[0] for d in DIFFS]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    groups = collections.defaultdict(list)
    for i, (k, m, series) in enumerate(points):
        phi, alpha, case, x = k

        def at(method, q, other):
            """A method's value; a theory line of a transient at the sample time of the simulation `other`."""
            if series is None:
                return value(m, method, q)
            if method in SIMS:
                # The kicked methods are stamped dt/2 before the exact bath: no difference of the two is formed.
                kicked = {method, other} == {"dsmc", "dsmc-exact"}
                return None if kicked else value(m, method, q)
            if method not in series:
                return None
            xs = [float(r["x"]) for r in series[method]]
            return lagrange(xs, [float(r[q]) for r in series[method]], float(m[other]["x"])), 0.0

        for q, label in quantities:
            # The Maxwellian has lambda_i = 0 by construction: only its T1/T2 is a prediction.
            ds = [
                diff(at(a, q, b), at(b, q, a)) if a != "maxwellian" or q == "temperature_ratio" else None
                for _, a, b in DIFFS
            ]
            for window in windows(series is not None, x):
                groups[(phi, alpha, case, window, label)].append(ds)
            if i % args.every:
                continue
            cells = [f"{phi:g}", f"{alpha:g}", case, f"{x:g}", label]
            cells += [pm(at(meth, q, "dsmc-exact"), digits) for meth in ("theory", "sonine2", "sonine-n") + SIMS]
            cells += [pm(d, digits) for d in ds]
            print("| " + " | ".join(cells) + " |")
    print()
    print("### Per state: mean difference over the abscissae (± s.e. of the mean) and chi2/n")
    print()
    if series is not None:
        print("Transient: the samples of one run are correlated in time, so the s.e. of a mean over at least")
        print(f"{5 * BATCHES} sample times is that of {BATCHES} batch means of consecutive samples (t quantiles with")
        print(f"{BATCHES - 1} degrees of freedom apply); over fewer (the relaxation, where the values change from sample")
        print("to sample) it is the errors combined as if independent, a lower bound. chi2/n compares each sample's")
        print("difference with its own error.")
        print()
    head = ["phi", "alpha", "case", "window", "quantity", "n"] + [d[0] for d in DIFFS]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for (phi, alpha, case, window, label), dss in groups.items():
        cells = [f"{phi:g}", f"{alpha:g}", case, window, label, str(len(dss))]
        for j in range(len(DIFFS)):
            ds = [d[j] for d in dss if d[j] is not None]
            if not ds:
                cells.append("–")
                continue
            n = len(ds)
            mean = sum(v for v, _ in ds) / n
            batched = series is not None and n >= 5 * BATCHES
            se = batch_se([v for v, _ in ds]) if batched else math.sqrt(sum(e * e for _, e in ds)) / n
            chi2 = sum((v / e) ** 2 for v, e in ds if e > 0) / n
            cells.append(f"{mean:+.{digits}f} ± {se:.{digits}f} (χ²/n {chi2:.1f})")
        print("| " + " | ".join(cells) + " |")


BATCHES = 8


def windows(transient, x):
    """The summary windows of a point: one for a steady figure; for a transient all samples, the relaxation
    (t <= 15 t0) and the steady tail (t >= 20 t0)."""
    if not transient:
        return ["all"]
    return ["all"] + (["t ≤ 15"] if x <= 15.0 else []) + (["t ≥ 20"] if x >= 20.0 else [])


def batch_se(values):
    """The standard error of the mean of correlated consecutive values from BATCHES batch means."""
    n = len(values) // BATCHES
    means = [sum(values[b * n:(b + 1) * n]) / n for b in range(BATCHES)]
    mu = sum(means) / BATCHES
    return math.sqrt(sum((m - mu) ** 2 for m in means) / (BATCHES - 1) / BATCHES)


if __name__ == "__main__":
    main()
