"""Derivation of the collision moments beyond the linear first Sonine approximation (docs/beyond-sonine.md).

Symbolic version of the reduction of docs/exact.md, Sec. 2, with the dimension d kept as a symbol:
for one pair (i, j) with c1 = R + a g, c2 = R - b g, sigma = e1, the weak form of J*_ij (eq. 17) is

    int psi J*_ij = common * sqrt(B) * 2 w_ij < g1 P_i P_j [psi(c1'') - psi(c1)] >,

with <.> the Gaussian functional (M1)-(M3) of docs/exact.md. Here P_i = 1 + (lambda_i/4) S(theta_i c1^2)
+ a3_i S3(theta_i c1^2), S = 2 L_2^{(d/2-1)} (eq. 23) and S3 = L_3^{(d/2-1)} (the third Sonine polynomial,
convention of Brilliantov & Poeschel 2004 and Santos & Montanero 2009), psi = c^2, c^4, c^6.

Run:  python3 docs/derivations/beyond_sonine.py   (sympy >= 1.12; a few minutes)
Prints every requested pair integral P (the part multiplying common * sqrt(B) * w_ij, per grading
"psi:g_i:g_j", g = 1 (Maxwellian), l (lambda/4 S), a3 (a3 S3)) in theta_i, theta_j, kappa = mu_ji (1 + alpha_ij)
and d, and merges it into docs/derivations/beyond_sonine.json. The stored file was made with
  python3 docs/derivations/beyond_sonine.py 2:1:1 2:l:1 2:1:l 2:l:l 2:a3:1 2:1:a3 4:1:1 4:l:1 4:1:l 4:l:l \
      4:a3:1 4:1:a3 6:1:1 6:l:1 6:1:l 6:a3:1 6:1:a3
"""
import json
import sys
from sympy import symbols, Rational, factor, cancel, together, ring, QQ, rf, factorial, simplify, expand, Poly

d, a, b, kap, ti, tj, IA, IB = symbols("d a b kappa theta_i theta_j IA IB")
R1, g1, u, v, w = symbols("R1 g1 u v w")
VARS = (R1, g1, u, v, w)

half = Rational(1, 2)
n = d - 1


def gauss_moment(p, q, al, be, c):
    """<R1^p g1^q u^al v^be w^c> (eqs. M1-M3 of docs/exact.md), IA = 1/A, IB = 1/B."""
    if p % 2 or q % 2 or c % 2:
        return 0
    k = c // 2
    m1 = rf(half, p // 2) * IA ** (p // 2)
    m2 = factorial(q // 2) / 2 * IB ** (q // 2 + 1)
    # (n/2)_{al+k}/(n/2)_k = (n/2 + k)_al
    m3 = rf(n / 2 + k, al) * rf(n / 2, be + k) * rf(half, k) * IA ** (al + k) * IB ** (be + k)
    return expand(m1 * m2 * m3)


_cache = {}


def average(expr):
    """The Gaussian functional of a polynomial in (R1, g1, u, v, w)."""
    P = Poly(expand(expr), *VARS)
    total = 0
    for mon, coef in P.terms():
        if mon not in _cache:
            _cache[mon] = gauss_moment(*mon)
        total += coef * _cache[mon]
    return expand(total)


r2 = R1**2 + u
rg = R1 * g1 + w
gg = g1**2 + v
c1sq = r2 + 2 * a * rg + a**2 * gg
c2sq = r2 - 2 * b * rg + b**2 * gg
delta = -2 * kap * g1 * (R1 + a * g1) + kap**2 * g1**2
psi_diff = {
    2: delta,
    4: 2 * c1sq * delta + delta**2,
    6: 3 * c1sq**2 * delta + 3 * c1sq * delta**2 + delta**3,
}


def sonine2(x):  # S of eq. (23), = 2 L_2^{(d/2-1)}(x); the distribution carries lambda/4 S
    return x**2 - (d + 2) * x + d * (d + 2) / 4


def sonine3(x):  # L_3^{(d/2-1)}(x)
    return -x**3 / 6 + (d + 4) / 4 * x**2 - (d + 2) * (d + 4) / 8 * x + d * (d + 2) * (d + 4) / 48


grading = {
    "1": lambda th, csq: 1,
    "l": lambda th, csq: sonine2(th * csq) / 4,
    "a3": lambda th, csq: sonine3(th * csq),
}


def substitute(expr):
    s = ti + tj
    e = expr.subs({a: tj / s, b: ti / s, IA: 1 / s, IB: s / (ti * tj)})
    return factor(cancel(together(e)))


def pair(psi, gi, gj):
    """<g1 P_i^(gi) P_j^(gj) [psi(c1'') - psi(c1)]> times 2 (w_ij, common sqrt(B) left out)."""
    integrand = 2 * psi_diff[psi] * grading[gi](ti, c1sq) * grading[gj](tj, c2sq)
    return substitute(average(integrand))


def main():
    wanted = [(psi, gi, gj) for psi in (2, 4, 6) for gi in ("1", "l", "a3") for gj in ("1", "l", "a3")]
    if len(sys.argv) > 1:
        wanted = [x for x in wanted if f"{x[0]}:{x[1]}:{x[2]}" in sys.argv[1:]]
    path = "docs/derivations/beyond_sonine.json"
    try:
        out = json.load(open(path))
    except FileNotFoundError:
        out = {}
    for psi, gi, gj in wanted:
        r = pair(psi, gi, gj)
        key = f"{psi}:{gi}:{gj}"
        out[key] = str(r)
        print(key, "=", r, flush=True)
        with open(path, "w") as f:
            json.dump(dict(sorted(out.items())), f, indent=1)


if __name__ == "__main__":
    main()
