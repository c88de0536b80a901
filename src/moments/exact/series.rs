//! An independent exact engine for the pair integrals of the Sonine series to any order (the check of
//! `moments::pair_tables`): the reduction of docs/exact.md, Sec. 2 in the original variables (centre of mass
//! R, relative velocity g, sigma = e_1, the five invariants R_1, g_1, |R_perp|^2, |g_perp|^2, R_perp.g_perp),
//! with the Gaussian moments (M1)-(M3) of docs/exact.md evaluated for any degree, and
//! S_k = L_k^{(d/2-1)} (S_0 = 1) expanded in the invariants. Slow (sparse polynomials over the field), exact
//! over `BigRational`.

use super::field::Field;
use super::kinematics::{Kinematics, kinematics};
use super::poly::{Exp, Poly};

/// E[R_1^p g_1^q u^al v^be w^c] for the weight exp(-A R^2 - B g^2) restricted to g_1 > 0 and multiplied by
/// g_1 (R normalised over R^d, g_perp over R^{d-1}, the g_1 half line unnormalised); zero for odd p, q, c.
fn moment<T: Field>(d: usize, a: &T, b: &T, e: &Exp) -> T {
    if e[0] % 2 == 1 || e[1] % 2 == 1 || e[4] % 2 == 1 {
        return T::zero();
    }
    let (p, q, al, be, k) = (e[0] as usize / 2, e[1] as usize / 2, e[2] as usize, e[3] as usize, e[4] as usize / 2);
    let half = T::ratio(1, 2);
    let nh = T::ratio(d as i64 - 1, 2);
    let poch = |x: &T, n: usize| (0..n).fold(T::one(), |acc, r| acc.mul(&x.add(&T::int(r as i64))));
    let ia = T::one().div(a);
    let ib = T::one().div(b);
    let r1 = poch(&half, p).mul(&ia.powi(p as u32));
    let fact = (1..=q).fold(T::one(), |acc, r| acc.mul(&T::int(r as i64)));
    let g1 = fact.mul(&half).mul(&ib.powi(q as u32 + 1));
    let perp = poch(&nh, al + k)
        .mul(&poch(&nh, be + k))
        .mul(&poch(&half, k).div(&poch(&nh, k)))
        .mul(&ia.powi((al + k) as u32).mul(&ib.powi((be + k) as u32)));
    r1.mul(&g1).mul(&perp)
}

/// <P Q> term by term.
fn average<T: Field>(d: usize, a: &T, b: &T, p: &Poly<T>, q: &Poly<T>) -> T {
    let mut s = T::zero();
    for (e1, c1) in &p.terms {
        for (e2, c2) in &q.terms {
            let e = [e1[0] + e2[0], e1[1] + e2[1], e1[2] + e2[2], e1[3] + e2[3], e1[4] + e2[4]];
            let m = moment(d, a, b, &e);
            if !m.is_zero() {
                s = s.add(&c1.mul(c2).mul(&m));
            }
        }
    }
    s
}

/// S_k(x) = L_k^{(d/2-1)}(x) at x = theta c^2 (`csq` the polynomial c^2), S_0 = 1.
fn sonine<T: Field>(d: usize, k: usize, theta: &T, csq: &Poly<T>) -> Poly<T> {
    let alpha = T::ratio(d as i64 - 2, 2);
    let y = csq.scale(theta);
    let mut out = Poly::constant(T::zero());
    let mut power = Poly::constant(T::one());
    for m in 0..=k {
        let mut c = T::int(if m % 2 == 0 { 1 } else { -1 });
        for r in 1..=(k - m) {
            c = c.mul(&alpha.add(&T::int((m + r) as i64))).div(&T::int(r as i64));
        }
        for r in 1..=m {
            c = c.div(&T::int(r as i64));
        }
        out = out.add(&power.scale(&c));
        power = power.mul(&y);
    }
    out
}

/// int c^{2p} J*_ij with the gradings S_a (species i) and S_b (species j), divided by common sqrt(B_ij)
/// (the form of `exact::pair_integrals`, weight w_ij included), for every p in `powers` and (a, b) in
/// `gradings` (Sonine degrees, 0 = Maxwellian): entry [p index][grading index].
pub fn pair_integrals<T: Field>(
    d: usize,
    theta: [&T; 2],
    kappa: &T,
    weight: &T,
    powers: &[usize],
    gradings: &[(usize, usize)],
) -> Vec<Vec<T>> {
    let (ti, tj) = (theta[0], theta[1]);
    let s = ti.add(tj);
    let (a, b) = (tj.div(&s), ti.div(&s));
    let big_b = ti.mul(tj).div(&s);
    let Kinematics { c1sq, c2sq, delta } = kinematics(&a, &b, kappa);
    let two = T::int(2);
    let after = c1sq.add(&delta);
    let factor = two.mul(weight);
    let pow = |x: &Poly<T>, n: usize| (0..n).fold(Poly::constant(T::one()), |acc, _| acc.mul(x));
    powers
        .iter()
        .map(|&p| {
            let psi = pow(&after, p).add(&pow(&c1sq, p).scale(&T::int(-1)));
            gradings
                .iter()
                .map(|&(ga, gb)| {
                    let left = psi.mul(&sonine(d, ga, ti, &c1sq));
                    average(d, &s, &big_b, &left, &sonine(d, gb, tj, &c2sq)).mul(&factor)
                })
                .collect()
        })
        .collect()
}
