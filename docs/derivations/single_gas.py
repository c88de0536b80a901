"""Single-gas reductions of the pair integrals (docs/beyond-sonine.md, Sec. 4): the collisional moments
mu_2p = -int dc_th c_th^{2p} J[f, f] in thermal units (n = sigma = 1, c_th = v/sqrt(2T/m)), to first order
in (a2, a3), from docs/derivations/beyond_sonine.json. Mixture units: theta = 2, kappa = (1+alpha)/2,
total weight 1, and int c^{2p} J* = -2^{-(1+2p)/2} mu_2p (docs/exact.md, Sec. 7); lambda = 2 a2.
Run: python3 docs/derivations/single_gas.py
"""
import json
from sympy import symbols, sympify, sqrt, pi, gamma, simplify, factor, Rational, collect, expand

d, kap, ti, tj, al, a2, a3 = symbols("d kappa theta_i theta_j alpha a2 a3")
data = {k: sympify(v, locals={"kappa": kap, "theta_i": ti, "theta_j": tj, "d": d})
        for k, v in json.load(open("docs/derivations/beyond_sonine.json")).items()}
at = {ti: 2, tj: 2, kap: (1 + al) / 2}


def P(key):
    return data[key].subs(at)


common = pi ** ((d - 1) / 2) / gamma(d / 2)
for p in (1, 2, 3):
    lam = P(f"{2*p}:l:1") + P(f"{2*p}:1:l")
    a3t = P(f"{2*p}:a3:1") + P(f"{2*p}:1:a3")
    const = P(f"{2*p}:1:1") if f"{2*p}:1:1" in data else None
    scale = -(2 ** Rational(1 + 2 * p, 2))
    out = []
    if const is not None:
        out.append(("1", factor(simplify(scale * const))))
    out.append(("a2", factor(simplify(scale * 2 * lam))))
    out.append(("a3", factor(simplify(scale * a3t))))
    print(f"mu_{2*p} / [pi^((d-1)/2)/Gamma(d/2)]:")
    for name, v in out:
        print(f"   {name:3}: {v}")
    for dd in (2, 3):
        vals = [(n, simplify(v.subs(d, dd))) for n, v in out]
        print(f"   d={dd}: " + "; ".join(f"{n}: {factor(v)}" for n, v in vals))
