//! Polynomials in the five rotational invariants of a binary collision with the impact direction fixed
//! to sigma = e1 (docs/exact.md, Sec. 2): R1, g1, u = |R_perp|^2, v = |g_perp|^2, w = R_perp . g_perp,
//! and their Gaussian moments.

use super::field::Field;

/// Exponents of (R1, g1, u, v, w).
pub type Exp = [u8; 5];

/// A sparse polynomial; terms are kept sorted by exponent and merged.
#[derive(Debug, Clone)]
pub struct Poly<T> {
    pub terms: Vec<(Exp, T)>,
}

impl<T: Field> Poly<T> {
    pub fn constant(c: T) -> Self {
        Poly { terms: vec![([0; 5], c)] }
    }

    pub fn monomial(e: Exp, c: T) -> Self {
        Poly { terms: vec![(e, c)] }
    }

    fn normalise(mut terms: Vec<(Exp, T)>) -> Self {
        terms.sort_unstable_by_key(|t| t.0);
        let mut out: Vec<(Exp, T)> = Vec::with_capacity(terms.len());
        for (e, c) in terms {
            match out.last_mut() {
                Some((le, lc)) if *le == e => *lc = lc.add(&c),
                _ => out.push((e, c)),
            }
        }
        out.retain(|t| !t.1.is_zero());
        Poly { terms: out }
    }

    pub fn add(&self, o: &Self) -> Self {
        let mut t = self.terms.clone();
        t.extend(o.terms.iter().cloned());
        Self::normalise(t)
    }

    pub fn scale(&self, c: &T) -> Self {
        Self::normalise(self.terms.iter().map(|(e, x)| (*e, x.mul(c))).collect())
    }

    pub fn mul(&self, o: &Self) -> Self {
        let mut t = Vec::with_capacity(self.terms.len() * o.terms.len());
        for (e1, c1) in &self.terms {
            for (e2, c2) in &o.terms {
                t.push((add_exp(e1, e2), c1.mul(c2)));
            }
        }
        Self::normalise(t)
    }
}

fn add_exp(a: &Exp, b: &Exp) -> Exp {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3], a[4] + b[4]]
}

/// Largest exponent of R1 or g1 in any integrand (velocity degree 12), and of u, v, w (6).
const MAX_LINE: usize = 16;
const MAX_PERP: usize = 8;
/// Largest half velocity degree of a stored moment: p/2 + q/2 + al + be + c for R1^p g1^q u^al v^be w^c
/// (the integrands have velocity degree <= 12).
const MAX_PERP_DEGREE: usize = 6;

/// Gaussian moments for the weight exp(-A R^2 - B g^2) restricted to g1 > 0 and multiplied by g1:
/// R normalised over R^d, g_perp normalised over R^{d-1}, and the g1 half-line left unnormalised
/// (docs/exact.md, eq. (M1)-(M3)). Odd moments that vanish by symmetry are stored as zero.
pub struct GaussianMoments<T> {
    /// <R1^p g1^q u^al v^be w^c> at index [p/2][q/2][al][be][c/2], for velocity degree <= 12.
    table: Vec<T>,
}

/// Table bounds: p/2, q/2, al, be <= 6 and c/2 <= 3.
const H: usize = MAX_PERP_DEGREE + 1;
const K: usize = MAX_PERP_DEGREE / 2 + 1;

fn index(p: usize, q: usize, al: usize, be: usize, k: usize) -> usize {
    (((p * H + q) * H + al) * H + be) * K + k
}

impl<T: Field> GaussianMoments<T> {
    /// Tables for dimension d and the Gaussian parameters A, B (> 0).
    pub fn new(d: usize, a: &T, b: &T) -> Self {
        let n = T::int(d as i64 - 1); // dimension of the perpendicular space
        let half = T::ratio(1, 2);
        let ia = T::one().div(a);
        let ib = T::one().div(b);
        // E[R1^{2k}] = (1/2)_k A^{-k}
        let mut r1 = vec![T::zero(); MAX_LINE + 1];
        // int_0^inf g1^{2k+1} e^{-B g1^2} dg1 = k! / (2 B^{k+1})
        let mut g1 = vec![T::zero(); MAX_LINE + 1];
        let mut pr = T::one();
        let mut pg = half.mul(&ib);
        for k in 0..=MAX_LINE / 2 {
            r1[2 * k] = pr.clone();
            g1[2 * k] = pg.clone();
            pr = pr.mul(&T::int(2 * k as i64 + 1).mul(&half)).mul(&ia);
            pg = pg.mul(&T::int(k as i64 + 1)).mul(&ib);
        }
        // (n/2)_k
        let nh = n.mul(&half);
        let mut poch_n = vec![T::one(); 2 * MAX_PERP + 1];
        let mut poch_h = vec![T::one(); 2 * MAX_PERP + 1];
        for k in 1..=2 * MAX_PERP {
            poch_n[k] = poch_n[k - 1].mul(&nh.add(&T::int(k as i64 - 1)));
            poch_h[k] = poch_h[k - 1].mul(&half.add(&T::int(k as i64 - 1)));
        }
        let m = MAX_PERP + 1;
        let mut pa = vec![T::one(); 2 * MAX_PERP + 1];
        let mut pb = vec![T::one(); 2 * MAX_PERP + 1];
        for k in 1..=2 * MAX_PERP {
            pa[k] = pa[k - 1].mul(&ia);
            pb[k] = pb[k - 1].mul(&ib);
        }
        let mut perp = vec![T::zero(); m * m * m];
        for al in 0..m {
            for be in 0..m {
                for k in 0..=(MAX_PERP / 2) {
                    // u, v, w are of velocity degree 2 and the integrands of degree <= 12 (docs/exact.md)
                    if al + be + 2 * k > MAX_PERP_DEGREE {
                        continue;
                    }
                    // E[u^al v^be w^{2k}] = (n/2)_{al+k} (n/2)_{be+k} (1/2)_k / (n/2)_k A^{-(al+k)} B^{-(be+k)}
                    let v = poch_n[al + k]
                        .mul(&poch_n[be + k])
                        .mul(&poch_h[k].div(&poch_n[k]))
                        .mul(&pa[al + k].mul(&pb[be + k]));
                    perp[(al * m + be) * m + 2 * k] = v;
                }
            }
        }
        let mut table = vec![T::zero(); H * H * H * H * K];
        for p in 0..H {
            for q in 0..H {
                for al in 0..H {
                    for be in 0..H {
                        for k in 0..K {
                            if p + q + al + be + 2 * k > MAX_PERP_DEGREE {
                                continue;
                            }
                            let x = r1[2 * p].mul(&g1[2 * q]).mul(&perp[(al * m + be) * m + 2 * k]);
                            table[index(p, q, al, be, k)] = x;
                        }
                    }
                }
            }
        }
        GaussianMoments { table }
    }

    fn of(&self, e: &Exp) -> Option<&T> {
        if e[0] % 2 == 1 || e[1] % 2 == 1 || e[4] % 2 == 1 {
            return None;
        }
        let (p, q, al, be, k) = (e[0] as usize / 2, e[1] as usize / 2, e[2] as usize, e[3] as usize, e[4] as usize / 2);
        debug_assert!(p + q + al + be + 2 * k <= MAX_PERP_DEGREE, "integrand beyond velocity degree 12");
        Some(&self.table[index(p, q, al, be, k)])
    }

    /// <P>: the moment of a polynomial.
    pub fn of_poly(&self, p: &Poly<T>) -> T {
        let mut s = T::zero();
        for (e, c) in &p.terms {
            if let Some(m) = self.of(e) {
                s = s.add(&c.mul(m));
            }
        }
        s
    }

    /// <P Q> without forming the product.
    pub fn of_product(&self, p: &Poly<T>, q: &Poly<T>) -> T {
        let mut s = T::zero();
        for (e1, c1) in &p.terms {
            let mut inner = T::zero();
            for (e2, c2) in &q.terms {
                if let Some(m) = self.of(&add_exp(e1, e2)) {
                    inner = inner.add(&c2.mul(m));
                }
            }
            s = s.add(&c1.mul(&inner));
        }
        s
    }
}
