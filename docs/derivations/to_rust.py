"""Transcribe the pair integrals of beyond_sonine.json into Rust over the `Scalar` trait
(src/moments/ring.rs): each P(theta_i, theta_j, kappa, d) is written as
    P = [prefactor] * numerator / denominator,
with the numerator collected as a polynomial in kappa whose coefficients are factored in (theta_i, theta_j, d),
and s = theta_i + theta_j. Usage: python3 docs/derivations/to_rust.py KEY [KEY...]  (prints Rust).
"""
import json
import sys
from sympy import (symbols, sympify, factor, fraction, Poly, collect, Rational, Integer, Mul, Add, Pow,
                   Symbol, factor_list, expand)

d, kap, ti, tj, s = symbols("d kappa theta_i theta_j s")
NAMES = {d: "d", kap: "kappa", ti: "ti", tj: "tj", s: "s"}


def rs(e):
    """Rust expression for a sympy expression built from +, *, integer powers, rationals and symbols."""
    e = sympify(e)
    if e.is_Symbol:
        return f"{NAMES[e]}.clone()"
    if e.is_Integer:
        return f"T::int({int(e)})"
    if e.is_Rational:
        return f"T::ratio({e.p}, {e.q})"
    if e.is_Add:
        terms = list(e.as_ordered_terms())
        out = rs(terms[0])
        for t in terms[1:]:
            c, rest = t.as_coeff_Mul()
            if c < 0:
                out += " - " + rs_term(-t)
            else:
                out += " + " + rs_term(t)
        return f"({out})"
    if e.is_Mul:
        return rs_term(e)
    if e.is_Pow:
        b, n = e.args
        assert n.is_Integer and n > 0, e
        return f"{rs(b)}.pow({int(n)})"
    raise ValueError(e)


def rs_term(e):
    c, rest = e.as_coeff_Mul()
    if rest == 1:
        return rs(c)
    parts = [rs(f) for f in Mul.make_args(rest)]
    body = " * ".join(parts)
    if c == 1:
        return body
    if c == -1:
        return f"-({body})"
    return f"{rs(c)} * {body}"


def rust_fn(name, key, expr, doc):
    e = sympify(expr, locals={"kappa": kap, "theta_i": ti, "theta_j": tj, "d": d})
    num, den = fraction(factor(e))
    # numerator: polynomial in kappa, coefficients factored in (theta_i, theta_j, d), with s = theta_i + theta_j
    pn = Poly(expand(num), kap)
    coeffs = []
    for (k,), c in sorted(pn.terms()):
        cf = factor(c).subs(ti + tj, s)
        coeffs.append((k, cf))
    den = factor(den).subs(ti + tj, s)
    lines = [f"/// {doc}", "///", f"/// P = {e}".replace("theta_i", "ti").replace("theta_j", "tj").replace("**", "^"),
             f"pub fn {name}<T: Scalar>(v: &Pair<T>) -> T {{",
             None]
    terms = []
    for k, cf in coeffs:
        kpow = "" if k == 0 else (" * kappa.clone()" if k == 1 else f" * kappa.clone().pow({k})")
        terms.append(f"        + {rs(cf)}{kpow}")
    lines.append("    let num = T::int(0)")
    lines += terms
    lines[-1] += ";"
    lines.append(f"    num / ({rs(den)})")
    body = "\n".join(lines[lines.index(None) + 1:])
    used = [n for n in ("ti", "tj", "s", "kappa", "d") if f"{n}.clone()" in body]
    lines[lines.index(None)] = "    let Pair { " + ", ".join(used) + ", .. } = v.clone();"
    lines.append("}")
    return "\n".join(lines)


if __name__ == "__main__":
    data = json.load(open("docs/derivations/beyond_sonine.json"))
    for key in sys.argv[1:]:
        psi, gi, gj = key.split(":")
        name = f"pair_c{psi}_{gi}_{gj}".replace("_1", "_m")
        doc = f"Pair integral `{key}` (psi = c^{psi}; gradings {gi} x {gj}), over common sqrt(B) w_ij."
        print(rust_fn(name, key, data[key], doc))
        print()
