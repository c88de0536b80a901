//! Sampling code shared by the Monte Carlo and quasi-Monte Carlo estimators: the per-collision integrand of the
//! weak form of the reduced Enskog operator (eq. 17), its Sonine weights (eq. 23), the bookkeeping of the
//! twelve Appendix coefficients, and streaming moment accumulators.
//!
//! For a pair of species (i, j) the weak form is
//! `∫dc1 ψ(c1) J*_ij = g_ij x_j (σ_ij/σ12)^{d-1} ∫dc1 dc2 φ_i(c1) φ_j(c2) ∫dσ̂ Θ(σ̂·g)(σ̂·g)[ψ(c1'') − ψ(c1)]`
//! with `g = c1 − c2`, `c1'' = c1 − μ_ji(1+α_ij)(σ̂·g)σ̂`. Writing `φ_i = φ_M,i (1 + λ_i S_i)` with
//! `S_i = ¼[θ_i² c⁴ − (d+2)θ_i c² + d(d+2)/4]` (eq. 23), the product `φ_i φ_j` splits into Maxwellian-weighted
//! integrals of `1, S_i, S_j, S_i S_j`: the constant, λ_i, λ_j and λ_iλ_j parts, all estimated from the
//! same collision samples, together with the full (non-linearised) product at the requested λ.

use crate::mixture::CollisionParameters;
use crate::mixture::gamma_half;

/// Number of tallied quantities per pair: 2 slots (the species of particle 1 and 2) × 2 test functions
/// (ψ = c², c⁴) × 5 factors.
pub(crate) const Q: usize = 20;

/// Factor index: the Maxwellian part (coefficient ζ_i0, Σ_i0).
pub(crate) const F_CONST: usize = 0;
/// Factor index: coefficient of λ of the slot's own species.
pub(crate) const F_SELF: usize = 1;
/// Factor index: coefficient of λ of the other species (cross pairs only).
pub(crate) const F_OTHER: usize = 2;
/// Factor index: quadratic term (λ_i² for like pairs, λ_iλ_j for cross pairs), dropped by the Appendix.
pub(crate) const F_QUAD: usize = 3;
/// Factor index: the full first-Sonine product at the requested λ (not linearised).
pub(crate) const F_FULL: usize = 4;

/// Index of a tallied quantity.
#[inline]
pub(crate) const fn qi(slot: usize, psi: usize, factor: usize) -> usize {
    slot * 10 + psi * 5 + factor
}

/// The three collision integrals: (1,1), (2,2) and (1,2); the last feeds both species.
pub(crate) const PAIRS: [(usize, usize); 3] = [(0, 0), (1, 1), (0, 1)];

pub use super::variant::Variant;

/// Scale of the relative-velocity deviate in [`Variant::Widened`] (tuned on the report's reference point).
pub const WIDEN_G: f64 = 1.15;
/// Scale of the centre-of-mass deviate in [`Variant::Widened`].
pub const WIDEN_Z: f64 = 1.2;

impl Variant {
    /// Standard normal deviates consumed per collision sample in d dimensions.
    pub fn normals(self, d: usize) -> usize {
        match self {
            Variant::Plain => 3 * d,
            Variant::Hemisphere => 2 * d,
            Variant::Importance | Variant::Antithetic | Variant::Control | Variant::Widened => 2 * d + IMPORTANCE_POWER,
        }
    }

    /// Integrand evaluations per collision sample (2 for the antithetic pair).
    pub fn evaluations(self) -> usize {
        if matches!(self, Variant::Antithetic | Variant::Control | Variant::Widened) { 2 } else { 1 }
    }
}

/// Power k of the importance density ∝ g^k e^{-g²/2V} of the relative velocity (k = 3 matches the g³ growth
/// of the energy-loss integrand).
pub(crate) const IMPORTANCE_POWER: usize = 3;

/// ∫dσ̂ Θ(σ̂·ĝ)(σ̂·ĝ)^n over the unit sphere in d dimensions: π^{(d-1)/2} Γ((n+1)/2) / Γ((n+d)/2).
pub(crate) fn hemisphere_moment(d: usize, n: usize) -> f64 {
    std::f64::consts::PI.powf((d as f64 - 1.0) / 2.0) * gamma_half(n + 1) / gamma_half(n + d)
}

/// Area of the unit sphere S^{d-1}: 2π^{d/2} / Γ(d/2).
pub(crate) fn sphere_area(d: usize) -> f64 {
    2.0 * std::f64::consts::PI.powf(d as f64 / 2.0) / gamma_half(d)
}

/// Everything needed to evaluate one collision sample of one pair.
#[derive(Debug, Clone)]
pub(crate) struct PairKernel {
    d: usize,
    like: bool,
    variant: Variant,
    /// Per-component standard deviation of particle 1 and 2, (2θ)^{-1/2}.
    sd: [f64; 2],
    theta: [f64; 2],
    /// a_1 = μ_ji(1+α_ij) (particle 1 of species i), a_2 = μ_ij(1+α_ij).
    a: [f64; 2],
    /// g_ij x_j (σ_ij/σ12)^{d-1} for particle 1, g_ij x_i (σ_ij/σ12)^{d-1} for particle 2.
    weight: [f64; 2],
    lambda: [f64; 2],
    k3: f64,
    k5: f64,
    half_sphere: f64,
    /// Importance sampling: c1 = w g + τ z, G = √V |y|, E[G³] under the Maxwellian.
    w: f64,
    tau: f64,
    sqrt_v: f64,
    mean_g3: f64,
    /// Control-variate coefficients ([`Variant::Control`]); zero otherwise.
    beta: [f64; Q],
}

impl PairKernel {
    /// Kernel of pair `(i, j)` at (θ_1, θ_2) and cumulants λ.
    pub(crate) fn new(
        p: &CollisionParameters,
        theta: [f64; 2],
        lambda: [f64; 2],
        pair: (usize, usize),
        v: Variant,
    ) -> Self {
        let (i, j) = pair;
        let d = p.dimension;
        let alpha = p.alpha[i][j];
        let base = p.g[i][j] * p.size_factor[i][j];
        let th = [theta[i], theta[j]];
        let var = [0.5 / th[0], 0.5 / th[1]];
        let vsum = var[0] + var[1];
        let k = IMPORTANCE_POWER;
        PairKernel {
            d,
            like: i == j,
            variant: v,
            sd: [var[0].sqrt(), var[1].sqrt()],
            theta: th,
            a: [p.mu[j][i] * (1.0 + alpha), p.mu[i][j] * (1.0 + alpha)],
            weight: [base * p.x[j], base * p.x[i]],
            lambda: [lambda[i], lambda[j]],
            k3: hemisphere_moment(d, 3),
            k5: hemisphere_moment(d, 5),
            half_sphere: 0.5 * sphere_area(d),
            w: var[0] / vsum,
            tau: (var[0] * var[1] / vsum).sqrt(),
            sqrt_v: vsum.sqrt(),
            mean_g3: (2.0 * vsum).powf(k as f64 / 2.0) * gamma_half(d + k) / gamma_half(d),
            beta: [0.0; Q],
        }
    }

    /// Number of quantities that can be non-zero: 10 for like pairs (slot 0 only), [`Q`] for cross pairs.
    pub(crate) fn live(&self) -> usize {
        if self.like { Q / 2 } else { Q }
    }

    /// Standard normal deviates per sample.
    pub(crate) fn normals(&self) -> usize {
        self.variant.normals(self.d)
    }

    /// Sonine factor S(c²) = ¼[θ²c⁴ − (d+2)θc² + d(d+2)/4] of eq. (23).
    #[inline]
    fn sonine(&self, k: usize, c2: f64) -> f64 {
        let d = self.d as f64;
        let t = self.theta[k] * c2;
        0.25 * (t * t - (d + 2.0) * t + 0.25 * d * (d + 2.0))
    }

    /// σ̂-integrated changes ∫dσ̂ Θ(σ̂·g)(σ̂·g)[ψ(c'') − ψ(c)] for ψ = c², c⁴, with G = |g|, p = c·ĝ the
    /// component of the particle's velocity along its own ĝ (ĝ for particle 1, −ĝ for particle 2), c² its
    /// square, and a its momentum-transfer factor.
    #[inline]
    fn hemisphere_changes(&self, a: f64, big_g: f64, p: f64, c2: f64) -> [f64; 2] {
        let (k3, k5) = (self.k3, self.k5);
        let ag = a * big_g;
        let q2 = (c2 - p * p).max(0.0);
        let d2 = k3 * ag * (ag - 2.0 * p); // ∫Θ t Δ(c²)
        let d4 = 2.0 * c2 * d2 + 4.0 * ag * ag * (p * p * k5 + q2 * (k3 - k5) / (self.d as f64 - 1.0))
            - 4.0 * ag * ag * ag * p * k5
            + ag * ag * ag * ag * k5;
        [big_g * d2, big_g * d4]
    }

    /// Fill `out` with the per-sample values of the [`Q`] tallied quantities from the standard normal
    /// deviates `n` (length [`PairKernel::normals`]); for [`Variant::Control`] the fitted multiples of the
    /// zero-mean controls are subtracted.
    #[inline]
    pub(crate) fn eval(&self, n: &[f64], out: &mut [f64; Q]) {
        let mut ctl = [0.0; Q];
        self.eval_raw(n, out, &mut ctl);
        if self.variant == Variant::Control {
            for k in 0..Q {
                out[k] -= self.beta[k] * ctl[k];
            }
        }
    }

    /// Fit the control-variate coefficients β = Cov(T, C)/Var(C) of every quantity on `n` pilot samples
    /// drawn from `rng` (independent of the main run, so the main estimate stays unbiased).
    pub(crate) fn fit_controls<R: rand::Rng>(&mut self, rng: &mut R, n: u64) {
        use rand_distr::{Distribution, StandardNormal};
        let mut z = vec![0.0; self.normals()];
        let (mut out, mut ctl) = ([0.0; Q], [0.0; Q]);
        // Online means and co-moments (Welford).
        let (mut mt, mut mc, mut ctc, mut cc) = ([0.0; Q], [0.0; Q], [0.0; Q], [0.0; Q]);
        for k in 0..n {
            for v in z.iter_mut() {
                *v = StandardNormal.sample(rng);
            }
            self.eval_raw(&z, &mut out, &mut ctl);
            let kf = (k + 1) as f64;
            for q in 0..Q {
                let dc = ctl[q] - mc[q];
                mt[q] += (out[q] - mt[q]) / kf;
                mc[q] += dc / kf;
                ctc[q] += dc * (out[q] - mt[q]);
                cc[q] += dc * (ctl[q] - mc[q]);
            }
        }
        for q in 0..Q {
            self.beta[q] = if cc[q] > 1e-300 { ctc[q] / cc[q] } else { 0.0 };
        }
    }

    /// The tallied quantities `out` and their zero-mean controls `ctl`.
    #[inline]
    fn eval_raw(&self, n: &[f64], out: &mut [f64; Q], ctl: &mut [f64; Q]) {
        let d = self.d;
        match self.variant {
            Variant::Plain => {
                let (z1, rest) = n.split_at(d);
                let (z2, z3) = rest.split_at(d);
                let (s1, s2) = (self.sd[0], self.sd[1]);
                let (mut c1c1, mut c2c2, mut e2, mut ec1, mut ec2) = (0.0, 0.0, 0.0, 0.0, 0.0);
                for k in 0..d {
                    let (a, b, e) = (s1 * z1[k], s2 * z2[k], z3[k]);
                    c1c1 += a * a;
                    c2c2 += b * b;
                    e2 += e * e;
                    ec1 += e * a;
                    ec2 += e * b;
                }
                let inv = e2.sqrt().recip();
                let (mut ec1, mut ec2) = (ec1 * inv, ec2 * inv);
                // σ̂ → −σ̂ when σ̂·g < 0: uniform on the hemisphere σ̂·g > 0 (branch-free).
                let sign = (ec1 - ec2).signum();
                ec1 *= sign;
                ec2 *= sign;
                let s = ec1 - ec2;
                let [a1, a2] = self.a;
                let n1 = c1c1 - 2.0 * a1 * s * ec1 + a1 * a1 * s * s;
                let n2 = c2c2 + 2.0 * a2 * s * ec2 + a2 * a2 * s * s;
                let h = self.half_sphere * s;
                let ch1 = [h * (n1 - c1c1), h * (n1 * n1 - c1c1 * c1c1)];
                let ch2 = [h * (n2 - c2c2), h * (n2 * n2 - c2c2 * c2c2)];
                self.tally(c1c1, c2c2, ch1, ch2, 1.0, out, ctl);
            }
            Variant::Hemisphere => {
                let (z1, z2) = n.split_at(d);
                let (s1, s2) = (self.sd[0], self.sd[1]);
                let (mut c1c1, mut c2c2, mut c1c2) = (0.0, 0.0, 0.0);
                for k in 0..d {
                    let (a, b) = (s1 * z1[k], s2 * z2[k]);
                    c1c1 += a * a;
                    c2c2 += b * b;
                    c1c2 += a * b;
                }
                let g2 = c1c1 + c2c2 - 2.0 * c1c2;
                if g2 <= 0.0 {
                    *out = [0.0; Q];
                    *ctl = [0.0; Q];
                    return;
                }
                let big_g = g2.sqrt();
                let p1 = (c1c1 - c1c2) / big_g;
                let p2 = (c2c2 - c1c2) / big_g;
                let ch1 = self.hemisphere_changes(self.a[0], big_g, p1, c1c1);
                let ch2 = self.hemisphere_changes(self.a[1], big_g, p2, c2c2);
                self.tally(c1c1, c2c2, ch1, ch2, 1.0, out, ctl);
            }
            Variant::Importance | Variant::Antithetic | Variant::Control | Variant::Widened => {
                let k = IMPORTANCE_POWER;
                let (y, z) = n.split_at(d + k);
                let (mut yd2, mut ytail2, mut yz, mut z2) = (0.0, 0.0, 0.0, 0.0);
                for m in 0..d {
                    yd2 += y[m] * y[m];
                    yz += y[m] * z[m];
                    z2 += z[m] * z[m];
                }
                for v in &y[d..d + k] {
                    ytail2 += v * v;
                }
                if yd2 <= 0.0 {
                    *out = [0.0; Q];
                    *ctl = [0.0; Q];
                    return;
                }
                let (kg, kz) = if self.variant == Variant::Widened { (WIDEN_G, WIDEN_Z) } else { (1.0, 1.0) };
                let (yd2, ytail2, yz, z2) = (yd2 * kg * kg, ytail2 * kg * kg, yz * kg * kz, z2 * kz * kz);
                let big_g = self.sqrt_v * (yd2 + ytail2).sqrt();
                let gz = yz / yd2.sqrt(); // ĝ·z
                let mut iw = self.mean_g3 / (big_g * big_g * big_g);
                if self.variant == Variant::Widened {
                    // Likelihood ratios N(0, 1)/N(0, k²) of the scaled deviates.
                    iw *= (kg.powi((d + k) as i32) * kz.powi(d as i32))
                        * (-0.5 * ((yd2 + ytail2) * (1.0 - 1.0 / (kg * kg)) + z2 * (1.0 - 1.0 / (kz * kz)))).exp();
                }
                let one = |gz: f64, out: &mut [f64; Q], ctl: &mut [f64; Q]| {
                    let (w, t) = (self.w, self.tau);
                    let t2z2 = t * t * z2;
                    let c1c1 = w * w * big_g * big_g + 2.0 * w * t * big_g * gz + t2z2;
                    let wm = w - 1.0;
                    let c2c2 = wm * wm * big_g * big_g + 2.0 * wm * t * big_g * gz + t2z2;
                    let p1 = w * big_g + t * gz;
                    let p2 = -(wm * big_g + t * gz);
                    let ch1 = self.hemisphere_changes(self.a[0], big_g, p1, c1c1);
                    let ch2 = self.hemisphere_changes(self.a[1], big_g, p2, c2c2);
                    self.tally(c1c1, c2c2, ch1, ch2, iw, out, ctl);
                };
                if matches!(self.variant, Variant::Antithetic | Variant::Control | Variant::Widened) {
                    let (mut other, mut other_ctl) = ([0.0; Q], [0.0; Q]);
                    one(gz, out, ctl);
                    one(-gz, &mut other, &mut other_ctl);
                    for k in 0..Q {
                        out[k] = 0.5 * (out[k] + other[k]);
                        ctl[k] = 0.5 * (ctl[k] + other_ctl[k]);
                    }
                } else {
                    one(gz, out, ctl);
                }
            }
        }
    }

    /// Per-sample values from the squared speeds, the σ̂-integrated changes of both particles and the
    /// importance weight, and the zero-mean controls (the same for ψ = c² and c⁴).
    #[inline]
    #[allow(clippy::too_many_arguments)]
    fn tally(
        &self,
        c1c1: f64,
        c2c2: f64,
        ch1: [f64; 2],
        ch2: [f64; 2],
        iw: f64,
        out: &mut [f64; Q],
        ctl: &mut [f64; Q],
    ) {
        let sa = self.sonine(0, c1c1);
        let sb = self.sonine(1, c2c2);
        let full = (1.0 + self.lambda[0] * sa) * (1.0 + self.lambda[1] * sb);
        let quad = sa * sb;
        // Controls only where they are used (they cost a fifth of the tally).
        for psi in 0..if self.variant == Variant::Control { 2 } else { 0 } {
            for slot in 0..2 {
                let (own, other) = if slot == 0 { (sa, sb) } else { (sb, sa) };
                ctl[qi(slot, psi, F_CONST)] = iw - 1.0;
                ctl[qi(slot, psi, F_SELF)] = iw * if self.like { sa + sb } else { own };
                ctl[qi(slot, psi, F_OTHER)] = if self.like { 0.0 } else { iw * other };
                ctl[qi(slot, psi, F_QUAD)] = iw * quad;
                ctl[qi(slot, psi, F_FULL)] = iw * (full - 1.0);
            }
        }
        if self.like {
            // Both particles are species i: average their (equal-in-mean) changes.
            let w = 0.5 * self.weight[0] * iw;
            let selfs = sa + sb;
            for psi in 0..2 {
                let b = w * (ch1[psi] + ch2[psi]);
                out[qi(0, psi, F_CONST)] = b;
                out[qi(0, psi, F_SELF)] = b * selfs;
                out[qi(0, psi, F_OTHER)] = 0.0;
                out[qi(0, psi, F_QUAD)] = b * quad;
                out[qi(0, psi, F_FULL)] = b * full;
                for f in 0..5 {
                    out[qi(1, psi, f)] = 0.0;
                }
            }
        } else {
            let (w1, w2) = (self.weight[0] * iw, self.weight[1] * iw);
            for psi in 0..2 {
                let b = w1 * ch1[psi];
                out[qi(0, psi, F_CONST)] = b;
                out[qi(0, psi, F_SELF)] = b * sa;
                out[qi(0, psi, F_OTHER)] = b * sb;
                out[qi(0, psi, F_QUAD)] = b * quad;
                out[qi(0, psi, F_FULL)] = b * full;
                let b = w2 * ch2[psi];
                out[qi(1, psi, F_CONST)] = b;
                out[qi(1, psi, F_SELF)] = b * sb;
                out[qi(1, psi, F_OTHER)] = b * sa;
                out[qi(1, psi, F_QUAD)] = b * quad;
                out[qi(1, psi, F_FULL)] = b * full;
            }
        }
    }
}

/// Power sums Σy, Σy², Σy³, Σy⁴ of y = x − x_first (shifted by the chunk's first sample, so that the
/// central moments stay accurate when the spread is small against the mean) of the [`Q`] quantities.
#[derive(Debug, Clone)]
pub(crate) struct PowerSums {
    pub n: u64,
    pub shift: [f64; Q],
    pub s: [[f64; Q]; 4],
}

impl PowerSums {
    pub(crate) fn new() -> Self {
        PowerSums { n: 0, shift: [0.0; Q], s: [[0.0; Q]; 4] }
    }

    /// Add one sample; only the first `len` quantities are tallied (10 for like pairs, whose second slot
    /// is identically zero).
    #[inline]
    #[allow(clippy::needless_range_loop)] // five parallel arrays indexed together
    pub(crate) fn add(&mut self, x: &[f64; Q], len: usize) {
        if self.n == 0 {
            self.shift = *x;
        }
        self.n += 1;
        for k in 0..len.min(Q) {
            let v = x[k] - self.shift[k];
            let v2 = v * v;
            self.s[0][k] += v;
            self.s[1][k] += v2;
            self.s[2][k] += v2 * v;
            self.s[3][k] += v2 * v2;
        }
    }

    /// Central moment sums of each quantity.
    pub(crate) fn central(&self) -> [Central; Q] {
        let n = self.n as f64;
        std::array::from_fn(|k| {
            let mean = self.s[0][k] / n;
            let (s2, s3, s4) = (self.s[1][k], self.s[2][k], self.s[3][k]);
            let m2 = (s2 - n * mean * mean).max(0.0);
            let m3 = s3 - 3.0 * mean * s2 + 2.0 * n * mean * mean * mean;
            let m4 = (s4 - 4.0 * mean * s3 + 6.0 * mean * mean * s2 - 3.0 * n * mean.powi(4)).max(0.0);
            Central { n, mean: mean + self.shift[k], m2, m3, m4 }
        })
    }
}

/// Count, mean and central moment sums M_k = Σ(x − mean)^k, k = 2, 3, 4, mergeable (Pébay's pairwise
/// formulas), so that chunks combine in a fixed order whatever the thread count.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct Central {
    pub n: f64,
    pub mean: f64,
    pub m2: f64,
    pub m3: f64,
    pub m4: f64,
}

impl Central {
    /// Merge `b` into `self`.
    pub(crate) fn merge(&mut self, b: &Central) {
        if b.n == 0.0 {
            return;
        }
        if self.n == 0.0 {
            *self = *b;
            return;
        }
        let (na, nb) = (self.n, b.n);
        let n = na + nb;
        let delta = b.mean - self.mean;
        let d2 = delta * delta;
        let mean = self.mean + delta * nb / n;
        let m2 = self.m2 + b.m2 + d2 * na * nb / n;
        let m3 =
            self.m3 + b.m3 + d2 * delta * na * nb * (na - nb) / (n * n) + 3.0 * delta * (na * b.m2 - nb * self.m2) / n;
        let m4 = self.m4
            + b.m4
            + d2 * d2 * na * nb * (na * na - na * nb + nb * nb) / (n * n * n)
            + 6.0 * d2 * (na * na * b.m2 + nb * nb * self.m2) / (n * n)
            + 4.0 * delta * (na * b.m3 - nb * self.m3) / n;
        *self = Central { n, mean, m2, m3, m4 };
    }

    /// Unbiased sample variance of one value.
    pub(crate) fn variance(&self) -> f64 {
        if self.n > 1.0 { self.m2 / (self.n - 1.0) } else { 0.0 }
    }

    /// Sample kurtosis m4/m2² (3 for a Gaussian); 0 for a constant.
    pub(crate) fn kurtosis(&self) -> f64 {
        if self.m2 > 0.0 { self.n * self.m4 / (self.m2 * self.m2) } else { 0.0 }
    }

    /// Estimated relative standard error of the variance estimate, √((κ − 1)/n): how far the error bar
    /// itself can be trusted.
    /// A quantity whose spread is at the rounding level of its mean (relative standard deviation below
    /// 1e-10, e.g. a zero-variance estimator) counts as exact: its fourth moment is rounding noise.
    pub(crate) fn variance_precision(&self) -> f64 {
        let var = self.m2 / self.n;
        if var <= (1e-10 * self.mean).powi(2) {
            return 0.0;
        }
        ((self.kurtosis() - 1.0).max(0.0) / self.n).sqrt()
    }
}

/// Horner evaluation of c[0] + c[1] r + ... .
#[inline]
fn horner(c: &[f64; 8], r: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &k| acc * r + k)
}

/// Inverse of the standard normal CDF, Wichura's algorithm AS 241 (PPND16), relative accuracy about 1e-16.
/// `p` must lie in (0, 1). The coefficients are Wichura's, digit for digit.
#[allow(clippy::excessive_precision)]
pub fn inverse_normal_cdf(p: f64) -> f64 {
    const A: [f64; 8] = [
        3.387132872796366608,
        133.14166789178437745,
        1971.5909503065514427,
        13731.693765509461125,
        45921.953931549871457,
        67265.770927008700853,
        33430.575583588128105,
        2509.0809287301226727,
    ];
    const B: [f64; 8] = [
        1.0,
        42.313330701600911252,
        687.1870074920579083,
        5394.1960214247511077,
        21213.794301586595867,
        39307.89580009271061,
        28729.085735721942674,
        5226.495278852545925,
    ];
    const C: [f64; 8] = [
        1.42343711074968357734,
        4.6303378461565452959,
        5.7694972214606914055,
        3.64784832476320460504,
        1.27045825245236838258,
        0.24178072517745061177,
        0.0227238449892691845833,
        7.7454501427834140764e-4,
    ];
    const D: [f64; 8] = [
        1.0,
        2.05319162663775882187,
        1.6763848301838038494,
        0.68976733498510000455,
        0.14810397642748007459,
        0.0151986665636164571966,
        5.475938084995344946e-4,
        1.05075007164441684324e-9,
    ];
    const E: [f64; 8] = [
        6.6579046435011037772,
        5.4637849111641143699,
        1.7848265399172913358,
        0.29656057182850489123,
        0.026532189526576123093,
        0.0012426609473880784386,
        2.71155556874348757815e-5,
        2.01033439929228813265e-7,
    ];
    const F: [f64; 8] = [
        1.0,
        0.59983220655588793769,
        0.13692988092273580531,
        0.0148753612908506148525,
        7.868691311456132591e-4,
        1.8463183175100546818e-5,
        1.4215117583164458887e-7,
        2.04426310338993978564e-15,
    ];
    let q = p - 0.5;
    if q.abs() <= 0.425 {
        let r = 0.180625 - q * q;
        return q * horner(&A, r) / horner(&B, r);
    }
    let r = (-(if q < 0.0 { p } else { 1.0 - p }).ln()).sqrt();
    let val = if r <= 5.0 {
        let r = r - 1.6;
        horner(&C, r) / horner(&D, r)
    } else {
        let r = r - 5.0;
        horner(&E, r) / horner(&F, r)
    };
    if q < 0.0 { -val } else { val }
}

/// A 32-byte ChaCha key from a user seed and a domain tag (so MC, QMC jitter and scrambles never share a
/// stream); the chunk or randomisation index is the ChaCha stream number.
pub(crate) fn chacha_key(seed: u64, domain: u64) -> [u8; 32] {
    let mut key = [0u8; 32];
    key[..8].copy_from_slice(&seed.to_le_bytes());
    key[8..16].copy_from_slice(&domain.to_le_bytes());
    key[16..24].copy_from_slice(&0x656e_736b_6f67_u64.to_le_bytes()); // "enskog"
    key
}

/// Summary of one tallied quantity of one pair, as the estimators deliver it.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct QuantityStat {
    pub mean: f64,
    /// Standard error of `mean`.
    pub se: f64,
    /// Relative standard error of the variance estimate (see [`Central::variance_precision`]).
    pub precision: f64,
    /// Largest share of the total sum of squares held by one chunk (MC) or one randomisation (QMC).
    pub dominance: f64,
    /// Number of chunks or randomisations behind `dominance`.
    pub groups: usize,
}

/// Above this relative uncertainty of the variance estimate (the standard error then uncertain by about
/// 25 %) an error bar is flagged as unreliable.
pub const PRECISION_LIMIT: f64 = 0.5;
/// Above this share of the sum of squares in one chunk/randomisation (with at least
/// [`DOMINANCE_MIN_GROUPS`] groups) the variance is flagged as dominated by rare events.
pub const DOMINANCE_LIMIT: f64 = 0.5;
/// Minimum number of groups for the dominance test.
pub const DOMINANCE_MIN_GROUPS: usize = 16;

impl QuantityStat {
    /// Error bars at the rounding level of the mean (zero-variance estimators) are never flagged: their
    /// diagnostics measure rounding noise.
    pub(crate) fn flagged(&self) -> bool {
        if self.se <= 1e-9 * self.mean.abs() {
            return false;
        }
        self.precision > PRECISION_LIMIT || (self.groups >= DOMINANCE_MIN_GROUPS && self.dominance > DOMINANCE_LIMIT)
    }
}

/// One output assembled from tallied quantities: value, standard error, worst diagnostics, flagged.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Assembled {
    pub value: f64,
    pub error: f64,
    pub precision: f64,
    pub dominance: f64,
    pub flagged: bool,
}

/// Which (pair, slot) feed species `s`: its like pair (slot 0) and the cross pair (slot s).
const fn sources(s: usize) -> [(usize, usize); 2] {
    [(s, 0), (2, s)]
}

/// Combine the per-pair statistics into the outputs of species `s` for test function `psi` (0: c², scaled
/// by −(2/d)θ_s as in eq. zetaired; 1: c⁴, eq. 29): [constant, self, other, quad self, quad cross, full].
pub(crate) fn assemble(
    stats: &[[QuantityStat; Q]; 3],
    d: usize,
    theta: [f64; 2],
    s: usize,
    psi: usize,
) -> [Assembled; 6] {
    let scale = if psi == 0 { -2.0 / d as f64 * theta[s] } else { 1.0 };
    let [(like, ls), (cross, cs)] = sources(s);
    let pick = |terms: &[(usize, usize, usize)]| {
        let mut a = Assembled::default();
        let mut var = 0.0;
        for &(pair, slot, factor) in terms {
            let q = &stats[pair][qi(slot, psi, factor)];
            a.value += scale * q.mean;
            var += (scale * q.se).powi(2);
            a.precision = a.precision.max(q.precision);
            a.dominance = a.dominance.max(q.dominance);
            a.flagged |= q.flagged();
        }
        a.error = var.sqrt();
        a
    };
    [
        pick(&[(like, ls, F_CONST), (cross, cs, F_CONST)]),
        pick(&[(like, ls, F_SELF), (cross, cs, F_SELF)]),
        pick(&[(cross, cs, F_OTHER)]),
        pick(&[(like, ls, F_QUAD)]),
        pick(&[(cross, cs, F_QUAD)]),
        pick(&[(like, ls, F_FULL), (cross, cs, F_FULL)]),
    ]
}

/// A u32 scramble seed from (seed, group, pair) by SplitMix64 finalisation.
pub(crate) fn mix_seed(seed: u64, group: u64, pair: u64) -> u32 {
    let mut z = seed ^ group.wrapping_mul(0x9e37_79b9_7f4a_7c15) ^ pair.wrapping_mul(0xd1b5_4a32_d192_ed03);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^= z >> 31;
    (z ^ (z >> 32)) as u32
}
