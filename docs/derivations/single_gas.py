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
def table():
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

# --- The single-gas steady states in closed form (docs/beyond-sonine.md, Sec. 4) -----------------------
# Mixture units at theta = 2 (both roots 1, the common factor cancels): zeta* = -(2/d) theta int c^2 J*,
# m4 = 1 + a2, m6 = 1 + 3 a2 - a3 (lambda = 2 a2), r4 = 2 theta^2/(d(d+2)), r6 = 8 theta^3/(d(d+2)(d+4)).
# HCS:         zeta* m4 + r4 Sigma4 = 0,      3 zeta* m6 + r6 Sigma6 = 0;
# white noise: zeta* + r4 Sigma4 = 0,         3 zeta* m4 + r6 Sigma6 = 0  (theta n = zeta*).
# "Linear": every product of (a2, a3) with the moments' own (a2, a3) terms dropped.
from sympy import solve, linsolve, Matrix

th = 2


def moment(p):
    """int c^{2p} J* of the single gas to first order, as (const, a2-coefficient, a3-coefficient)."""
    const = P(f"{2*p}:1:1")
    lam = P(f"{2*p}:l:1") + P(f"{2*p}:1:l")
    a3t = P(f"{2*p}:a3:1") + P(f"{2*p}:1:a3")
    return const, 2 * lam, a3t


def linear_solution(state, with_a3=True):
    z = [-(Rational(2) / d) * th * x for x in moment(1)]
    s4 = moment(2)
    s6 = moment(3)
    r4 = Rational(2) * th**2 / (d * (d + 2))
    r6 = Rational(8) * th**3 / (d * (d + 2) * (d + 4))
    A2, A3 = symbols("A2 A3")
    zeta = z[0] + z[1] * A2 + z[2] * A3
    if state == "hcs":
        e4 = z[0] * (1 + A2) + (zeta - z[0]) + r4 * (s4[0] + s4[1] * A2 + s4[2] * A3)
        e6 = 3 * (z[0] * (1 + 3 * A2 - A3) + (zeta - z[0])) + r6 * (s6[0] + s6[1] * A2 + s6[2] * A3)
    else:
        e4 = zeta + r4 * (s4[0] + s4[1] * A2 + s4[2] * A3)
        e6 = 3 * (z[0] * (1 + A2) + (zeta - z[0])) + r6 * (s6[0] + s6[1] * A2 + s6[2] * A3)
    if not with_a3:
        sol = solve(e4.subs(A3, 0), A2, dict=True)[0]
        return factor(simplify(sol[A2])), 0
    sol = solve([e4, e6], [A2, A3], dict=True)[0]
    return factor(simplify(sol[A2])), factor(simplify(sol[A3]))


if __name__ == "__main__":
    table()
    for state in ("hcs", "white-noise"):
        a2_1, _ = linear_solution(state, with_a3=False)
        print(f"\n{state}: first Sonine a2 = {a2_1}")
        a2, a3 = linear_solution(state)
        for dd in (2, 3):
            print(f"  second Sonine (linear), d = {dd}:")
            print(f"    a2 = {factor(a2.subs(d, dd))}")
            print(f"    a3 = {factor(a3.subs(d, dd))}")
