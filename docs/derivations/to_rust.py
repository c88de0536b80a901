"""Transcribe the pair integrals of beyond_sonine.json into Rust (the generated src/moments/pair_integrals.rs,
used by src/moments/nonlinear.rs and sonine2.rs).

Each P(theta_i, theta_j, kappa, d) is homogeneous in (theta_i, theta_j); with t = theta_i/theta_j it is

    P = theta_j^h * t^(-a) * (1 + t)^(-b) * sum_n c_n(kappa, d) t^n,

and the Rust builds exactly that (`ring::PairPoly`, evaluated by `PairPoly::eval`): the coefficients c_n are polynomials in kappa and d
(plain numbers for the solvers: kappa and d carry no derivative), the t-polynomial is a Horner sum, so a dual
number pays one dual product per power of t. Usage:
    python3 docs/derivations/to_rust.py KEY [KEY...]   (prints Rust; KEY like 4:l:l)
"""
import json
import sys
from sympy import symbols, sympify, factor, fraction, Poly, cancel, expand, Mul, degree, factor_list

d, kap, ti, tj, t = symbols("d kappa theta_i theta_j t")
NAMES = {d: "d", kap: "kappa"}


def rs(e):
    """Rust expression (over T) for a polynomial expression in kappa and d with rational coefficients."""
    e = sympify(e)
    if e.is_Symbol:
        return f"{NAMES[e]}.clone()"
    if e.is_Integer:
        return f"T::int({int(e)})"
    if e.is_Rational:
        return f"T::ratio({e.p}, {e.q})"
    if e.is_Add:
        terms = list(e.as_ordered_terms())
        out = rs_term(terms[0])
        for term in terms[1:]:
            c, _ = term.as_coeff_Mul()
            out += (" - " + rs_term(-term)) if c < 0 else (" + " + rs_term(term))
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
    body = " * ".join(rs(f) for f in Mul.make_args(rest))
    if c == 1:
        return body
    if c == -1:
        return f"-({body})"
    return f"{rs(c)} * {body}"


def homogeneous_form(expr):
    e = sympify(expr, locals={"kappa": kap, "theta_i": ti, "theta_j": tj, "d": d})
    e2 = cancel(e.subs(ti, t * tj))
    num, den = fraction(e2)
    h = degree(num, tj) - degree(den, tj)
    r = cancel(e2 / tj**h)
    assert not r.has(tj), r
    num, den = fraction(factor(r))
    const, facs = factor_list(den)
    a = b = 0
    for f, m in facs:
        if f == t:
            a = m
        elif expand(f - (t + 1)) == 0:
            b = m
        else:
            raise ValueError(f"unexpected denominator factor {f}")
    pn = Poly(expand(num / const), t)
    coeffs = [factor(pn.coeff_monomial(t**n)) for n in range(pn.degree() + 1)]
    return e, h, a, b, coeffs


def rust_fn(name, key, expr, doc):
    e, h, a, b, coeffs = homogeneous_form(expr)
    # check the transcription symbolically
    back = tj**h * t**(-a) * (1 + t) ** (-b) * sum(c * t**n for n, c in enumerate(coeffs))
    assert cancel(back.subs(t, ti / tj) - e) == 0
    lines = [
        f"/// {doc}",
        "///",
        f"/// P = {factor(e)}".replace("theta_i", "ti").replace("theta_j", "tj").replace("**", "^"),
        "///",
        f"/// = tj^{h} t^{-a} (1+t)^{-b} sum_n c_n t^n, t = ti/tj.",
        f"pub fn {name}<T: Scalar>(kappa: &T, d: &T) -> PairPoly<T> {{",
    ]
    body = ",\n".join(f"        {rs(c)}" for c in coeffs)
    if "d.clone()" not in body:
        lines.append("    let _ = d;")
    if "kappa.clone()" not in body:
        lines.append("    let _ = kappa;")
    lines.append("    let c = vec![")
    lines.append(body + ",")
    lines.append("    ];")
    lines.append(f"    PairPoly {{ c, h: {h}, a: {a}, b: {b} }}")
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
