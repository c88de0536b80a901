//! The pair integrals of the Sonine series to any order K: the weak form of J*_ij (eq. (17) [eq:17]) with
//! psi = c^{2p} (p = 1..K) and the gradings S_a of species i and S_b of species j, a, b in {0, 2, ..., K}
//! (S_0 = 1, S_k = L_k^{(d/2-1)}, docs/beyond-sonine.md, "The Sonine series to order K").
//!
//! # Reduction
//! With X = sqrt(theta_i) c1, Y = sqrt(theta_j) c2 the two Maxwellians are one standard Gaussian in
//! (X, Y); in the rotated pair R = u X + v Y, G = v X - u Y (u^2 = theta_i/(theta_i+theta_j), v^2 = 1 - u^2,
//! sigma = e_1) the collision c1'' = c1 - kappa (sigma.g) sigma reads
//! X''^2 = X^2 + G L, L = -2 k1 u R_1 + (k1^2 - 2 k1 v) G_1, k1 = kappa/v, and
//!
//!   int c^{2p} J*_ij |_(a,b) = common 2 w_ij B_ij^{-1/2} theta_i^{-p} Q_pab(s, kappa),   s = v^2,
//!   Q_pab = << G_1 S_a(X^2) S_b(Y^2) [(X''^2)^p - (X^2)^p] >>,
//!
//! common = pi^{(d-1)/2}/Gamma(d/2), B_ij = theta_i theta_j/(theta_i+theta_j), << >> the standard Gaussian
//! with G_1 > 0 on an unnormalised half line. The perpendicular parts |X_perp|^2, |Y_perp|^2 are independent
//! Gamma((d-1)/2) variables and are integrated first (one-dimensional polynomials in X_1^2, Y_1^2 with
//! rational coefficients); what remains is a polynomial in (R_1, G_1) whose coefficients are polynomials in
//! (u, v, k1), with the moments E[R_1^{2n}] = (1/2)_n and int_0^inf G^{2n+1} e^{-G^2} dG = n!/2. Every step
//! uses the four field operations on rationals, so over an exact type the tables are exact.
//!
//! Q_pab is a polynomial in (v, k1) with rational coefficients that depend on d only ([`PairTables`], built
//! once per (d, K) and cached); with kappa of one pair it collapses to a Laurent polynomial in s = v^2 =
//! theta_j/(theta_i+theta_j) ([`Laurent`]), so a state costs one Horner sum per integral.

use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

use super::double_double::DoubleDouble;
use super::ring::{Lift, Scalar};

/// The largest Sonine order K the tables are built for.
pub const MAX_ORDER: usize = 8;

/// n choose k as an integer (n <= 64).
pub fn binomial(n: usize, k: usize) -> i64 {
    if k > n {
        return 0;
    }
    let mut r: i128 = 1;
    for i in 0..k {
        r = r * (n - i) as i128 / (i + 1) as i128;
    }
    r as i64
}

/// The Pochhammer symbol (x)_n.
fn pochhammer<T: Scalar>(x: &T, n: usize) -> T {
    let mut r = T::int(1);
    for k in 0..n {
        r = r * (x.clone() + T::int(k as i64));
    }
    r
}

/// The coefficients (in powers of x) of S_a(x) = L_a^{(d/2-1)}(x), S_0 = 1:
/// l_am = (-1)^m (d/2 + m)_{a-m} / ((a-m)! m!).
pub fn sonine_polynomial<T: Scalar>(d: usize, a: usize) -> Vec<T> {
    let alpha = T::ratio(d as i64 - 2, 2);
    (0..=a)
        .map(|m| {
            let mut c = T::int(if m % 2 == 0 { 1 } else { -1 });
            for r in 1..=(a - m) {
                c = c * (alpha.clone() + T::int((m + r) as i64)) * T::ratio(1, r as i64);
            }
            for r in 1..=m {
                c = c * T::ratio(1, r as i64);
            }
            c
        })
        .collect()
}

/// The Sonine degree of grading index g: 0 for the Maxwellian factor, g + 1 for a_{g+1} (g = 1..K-1).
pub fn grading_degree(g: usize) -> usize {
    if g == 0 { 0 } else { g + 1 }
}

/// E_P[S_a(x + P) (x + P)^q] as a polynomial in x, P ~ Gamma(n_half) (E[P^r] = (n_half)_r).
fn perpendicular_average<T: Scalar>(sonine: &[T], q: usize, n_half: &T) -> Vec<T> {
    let top = sonine.len() - 1 + q;
    let mut out = vec![T::int(0); top + 1];
    for (m, l) in sonine.iter().enumerate() {
        let n = m + q;
        for (k, o) in out.iter_mut().enumerate().take(n + 1) {
            *o = o.clone() + l.clone() * T::int(binomial(n, k)) * pochhammer(n_half, n - k);
        }
    }
    out
}

/// A dense polynomial sum_{ev, ek} c[ev][ek] v^ev k1^ek.
#[derive(Debug, Clone, PartialEq)]
pub struct Dense<T> {
    pub nk: usize,
    /// Row-major: c[ev * (nk + 1) + ek].
    pub c: Vec<T>,
}

impl<T: Scalar> Dense<T> {
    fn zero(nv: usize, nk: usize) -> Self {
        Dense { nk, c: vec![T::int(0); (nv + 1) * (nk + 1)] }
    }

    fn nv(&self) -> usize {
        self.c.len() / (self.nk + 1) - 1
    }

    /// self += f other (other's ranges within self's).
    fn add_scaled(&mut self, other: &Dense<T>, f: &T) {
        let w = self.nk + 1;
        for ev in 0..=other.nv() {
            for ek in 0..=other.nk {
                let x = &other.c[ev * (other.nk + 1) + ek];
                let slot = &mut self.c[ev * w + ek];
                *slot = slot.clone() + x.clone() * f.clone();
            }
        }
    }

    /// With kappa of one pair (k1 = kappa/v): the Laurent polynomial in s = v^2, v^ev k1^ek = kappa^ek s^{(ev-ek)/2}.
    /// Terms with ev - ek odd vanish identically (Q is a function of s); they are skipped.
    pub fn collapse<V: Lift<T>>(&self, kappa: &V) -> Laurent<V> {
        let low = self.nk.div_ceil(2);
        let high = self.nv() / 2;
        let mut c: Vec<V> = vec![V::int(0); low + high + 1];
        let mut kp: Vec<V> = vec![V::int(1)];
        for k in 1..=self.nk {
            kp.push(kp[k - 1].clone() * kappa.clone());
        }
        for ev in 0..=self.nv() {
            for ek in 0..=self.nk {
                if (ev + ek) % 2 == 1 {
                    continue;
                }
                let e = (ev as i64 - ek as i64) / 2 + low as i64;
                let x = self.c[ev * (self.nk + 1) + ek].clone();
                let slot = &mut c[e as usize];
                *slot = slot.clone() + kp[ek].clone() * x;
            }
        }
        Laurent { low, c }
    }

    /// The coefficients of v^ev k1^ek with ev - ek odd, which must vanish.
    pub fn odd_part(&self) -> Vec<T> {
        let mut out = Vec::new();
        for ev in 0..=self.nv() {
            for ek in 0..=self.nk {
                if (ev + ek) % 2 == 1 {
                    out.push(self.c[ev * (self.nk + 1) + ek].clone());
                }
            }
        }
        out
    }
}

/// sum_n c[n] s^{n - low}.
#[derive(Debug, Clone, PartialEq)]
pub struct Laurent<V> {
    pub low: usize,
    pub c: Vec<V>,
}

impl<V: Scalar> Laurent<V> {
    /// The value at s (and 1/s = inv_s).
    pub fn eval<W: Lift<V>>(&self, s: &W, inv_s: &W) -> W {
        let n = self.c.len() - 1;
        let mut up = W::from(self.c[n].clone());
        for k in (self.low..n).rev() {
            up = up * s.clone() + self.c[k].clone();
        }
        if self.low == 0 {
            return up;
        }
        let mut down = W::from(self.c[0].clone());
        for k in 1..self.low {
            down = down * inv_s.clone() + self.c[k].clone();
        }
        up + down * inv_s.clone()
    }
}

/// Q_pab of one dimension d for p = 1..K and grading indices a, b in 0..K ([`grading_degree`]).
#[derive(Debug, Clone, PartialEq)]
pub struct PairTables<T> {
    pub dimension: usize,
    pub order: usize,
    /// Q at index ((p - 1) K + a) K + b.
    pub q: Vec<Dense<T>>,
}

/// Gaussian moments of the reduced pair: e[r] = E[R^r] (zero for odd r), h[s] = int_0^inf G^s e^{-G^2} dG for
/// odd s (even s never occurs: its integrands vanish by parity).
struct LineMoments<T> {
    e: Vec<T>,
    h: Vec<T>,
}

impl<T: Scalar> LineMoments<T> {
    fn new(n: usize) -> Self {
        let mut e = vec![T::int(0); n + 1];
        let mut h = vec![T::int(0); n + 1];
        let mut er = T::int(1);
        let mut hs = T::ratio(1, 2);
        for k in 0..=n / 2 {
            e[2 * k] = er.clone();
            if 2 * k + 1 <= n {
                h[2 * k + 1] = hs.clone();
            }
            er = er * T::ratio(2 * k as i64 + 1, 2);
            hs = hs * T::int(k as i64 + 1);
        }
        LineMoments { e, h }
    }
}

/// E[R^r G^s X_1^{2m} Y_1^{2l}] (X_1 = uR + vG, Y_1 = vR - uG) by powers of u: entry eu is the coefficient of
/// u^eu v^{2m+2l-eu}.
fn line_moment<T: Scalar>(g: &LineMoments<T>, r: usize, s: usize, m: usize, l: usize) -> Vec<T> {
    let n = 2 * m + 2 * l;
    let mut out = vec![T::int(0); n + 1];
    for k in 0..=2 * m {
        for kp in 0..=2 * l {
            if (r + k + kp) % 2 == 1 {
                continue;
            }
            let gs = s + 2 * m - k + 2 * l - kp;
            let sign = if kp % 2 == 1 { -1 } else { 1 };
            let c = T::int(sign * binomial(2 * m, k) * binomial(2 * l, kp)) * g.e[r + k + kp].clone() * g.h[gs].clone();
            let eu = k + 2 * l - kp;
            out[eu] = out[eu].clone() + c;
        }
    }
    out
}

/// W(j, m, l) = E[G^{1+j} L^j X_1^{2m} Y_1^{2l}] as a polynomial in (v, k1), u^2 = 1 - v^2 substituted.
fn collision_moment<T: Scalar>(g: &LineMoments<T>, j: usize, m: usize, l: usize) -> Dense<T> {
    let n = 2 * m + 2 * l;
    let mut w: Dense<T> = Dense::zero(n + j, 2 * j);
    let width = 2 * j + 1;
    for i in 0..=j {
        let line = line_moment(g, i, 1 + 2 * j - i, m, l);
        for c in 0..=(j - i) {
            // (-2 k1 u R)^i ((k1^2 - 2 k1 v) G)^{j-i}: k1^{j+c} u^i v^{j-i-c}
            let coef = binomial(j, i) * binomial(j - i, c) * (-2i64).pow((j - c) as u32);
            for (eu, x) in line.iter().enumerate() {
                if (eu + i) % 2 == 1 {
                    continue;
                }
                let half = (eu + i) / 2;
                let ev0 = n - eu + j - i - c;
                let base = x.clone() * T::int(coef);
                // u^{2 half} = (1 - v^2)^half
                for q in 0..=half {
                    let sign = if q % 2 == 1 { -1 } else { 1 };
                    let slot = &mut w.c[(ev0 + 2 * q) * width + j + c];
                    *slot = slot.clone() + base.clone() * T::int(sign * binomial(half, q));
                }
            }
        }
    }
    w
}

impl<T: Scalar> PairTables<T> {
    /// Build the tables of dimension d (>= 2) and order K (2..=[`MAX_ORDER`]).
    pub fn build(d: usize, order: usize) -> Self {
        assert!(d >= 2 && (2..=MAX_ORDER).contains(&order), "d >= 2 and 2 <= K <= MAX_ORDER");
        let kk = order;
        let n_half = T::ratio(d as i64 - 1, 2);
        let sonine: Vec<Vec<T>> = (0..kk).map(|g| sonine_polynomial(d, grading_degree(g))).collect();
        // B_b[l]: the perpendicular average of S_b(Y^2); A_{a,q}[m] of S_a(X^2) X^{2q}.
        let b_poly: Vec<Vec<T>> = sonine.iter().map(|s| perpendicular_average(s, 0, &n_half)).collect();
        let a_poly: Vec<Vec<Vec<T>>> =
            sonine.iter().map(|s| (0..kk).map(|q| perpendicular_average(s, q, &n_half)).collect()).collect();
        let g = LineMoments::new(8 * kk + 2);
        let m_max = 2 * kk - 1;
        // Wb[j][m][b] = sum_l B_b[l] W(j, m, l)
        let mut wb: Vec<Vec<Vec<Dense<T>>>> = Vec::with_capacity(kk + 1);
        for j in 0..=kk {
            let mut per_m = Vec::new();
            for m in 0..=m_max {
                if j == 0 || m + j > 2 * kk {
                    per_m.push(Vec::new());
                    continue;
                }
                let mut per_b: Vec<Dense<T>> =
                    (0..kk).map(|b| Dense::zero(2 * m + 2 * grading_degree(b) + j, 2 * j)).collect();
                for l in 0..=kk {
                    let users: Vec<usize> = (0..kk).filter(|&b| l < b_poly[b].len()).collect();
                    if users.is_empty() {
                        continue;
                    }
                    let w = collision_moment(&g, j, m, l);
                    for b in users {
                        per_b[b].add_scaled(&w, &b_poly[b][l]);
                    }
                }
                per_m.push(per_b);
            }
            wb.push(per_m);
        }
        let mut q = Vec::with_capacity(kk * kk * kk);
        for p in 1..=kk {
            for a in 0..kk {
                for b in 0..kk {
                    let (da, db) = (grading_degree(a), grading_degree(b));
                    let mut acc = Dense::zero(2 * da + 2 * db + 2 * p, 2 * p);
                    for j in 1..=p {
                        let poly = &a_poly[a][p - j];
                        for (m, coef) in poly.iter().enumerate() {
                            let f = coef.clone() * T::int(binomial(p, j));
                            acc.add_scaled(&wb[j][m][b], &f);
                        }
                    }
                    q.push(acc);
                }
            }
        }
        PairTables { dimension: d, order, q }
    }

    /// Q_pab (p = 1..K, grading indices a, b).
    pub fn at(&self, p: usize, a: usize, b: usize) -> &Dense<T> {
        let k = self.order;
        &self.q[((p - 1) * k + a) * k + b]
    }
}

impl PairTables<DoubleDouble> {
    /// The nearest f64 tables.
    pub fn to_f64(&self) -> PairTables<f64> {
        PairTables {
            dimension: self.dimension,
            order: self.order,
            q: self.q.iter().map(|q| Dense { nk: q.nk, c: q.c.iter().map(|x| x.to_f64()).collect() }).collect(),
        }
    }
}

/// The f64 tables of (d, K), built in double-double arithmetic ([`DoubleDouble`]) once per process and shared.
pub fn cached(d: usize, order: usize) -> Arc<PairTables<f64>> {
    static CACHE: OnceLock<Mutex<HashMap<(usize, usize), Arc<PairTables<f64>>>>> = OnceLock::new();
    let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
    if let Some(t) = cache.lock().expect("table cache").get(&(d, order)) {
        return t.clone();
    }
    let t = Arc::new(PairTables::<DoubleDouble>::build(d, order).to_f64());
    cache.lock().expect("table cache").entry((d, order)).or_insert(t).clone()
}
