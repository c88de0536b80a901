//! Small deterministic tools shared by the audit checks: a seeded parameter stream, d-dimensional radial
//! quadrature of isotropic functions, and the first-Sonine distribution of eq. (23) [eq:23].

use crate::mixture::gamma_half;

/// SplitMix64: a tiny deterministic stream for drawing audit parameter points (no feature needed).
#[derive(Debug, Clone)]
pub struct Stream(u64);

impl Stream {
    pub fn new(seed: u64) -> Self {
        Stream(seed)
    }

    /// Uniform in [0, 1).
    pub fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [a, b).
    pub fn uniform(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next_f64()
    }

    /// A vector with components uniform in [-1, 1).
    pub fn vector(&mut self, d: usize) -> Vec<f64> {
        (0..d).map(|_| self.uniform(-1.0, 1.0)).collect()
    }
}

/// Surface area of the unit sphere in d dimensions, 2 pi^{d/2} / Gamma(d/2).
pub fn sphere_area(d: usize) -> f64 {
    2.0 * std::f64::consts::PI.powf(d as f64 / 2.0) / gamma_half(d)
}

/// integral over R^d of an isotropic function F(|c|) = S_d int_0^inf r^{d-1} F(r) dr, by composite Simpson on
/// [0, r_max] with 6000 panels (F must decay like a Gaussian by r_max; error below 1e-13 relative here).
pub fn radial_integral(d: usize, r_max: f64, f: impl Fn(f64) -> f64) -> f64 {
    let n = 6000;
    let h = r_max / n as f64;
    let g = |r: f64| r.powi(d as i32 - 1) * f(r);
    let mut s = g(0.0) + g(r_max);
    for k in 1..n {
        let w = if k % 2 == 1 { 4.0 } else { 2.0 };
        s += w * g(k as f64 * h);
    }
    sphere_area(d) * s * h / 3.0
}

/// The first-Sonine distribution of eq. (23) [eq:23] with its Maxwellian of eq. (24) [eq:24], as a function of |c|.
#[derive(Debug, Clone, Copy)]
pub struct Sonine {
    pub d: usize,
    pub theta: f64,
    pub lambda: f64,
}

impl Sonine {
    /// phi(c) = pi^{-d/2} theta^{d/2} e^{-theta c^2} {1 + lambda/4 [theta^2 c^4 - (d+2) theta c^2 + d(d+2)/4]}.
    pub fn value(&self, c: f64) -> f64 {
        let (d, t) = (self.d as f64, self.theta);
        let x = t * c * c;
        let maxwellian = (t / std::f64::consts::PI).powf(d / 2.0) * (-x).exp();
        maxwellian * (1.0 + self.lambda / 4.0 * (x * x - (d + 2.0) * x + d * (d + 2.0) / 4.0))
    }

    /// d phi / d c.
    pub fn derivative(&self, c: f64) -> f64 {
        let (d, t) = (self.d as f64, self.theta);
        let x = t * c * c;
        let m = (t / std::f64::consts::PI).powf(d / 2.0) * (-x).exp();
        let poly = 1.0 + self.lambda / 4.0 * (x * x - (d + 2.0) * x + d * (d + 2.0) / 4.0);
        let dpoly_dx = self.lambda / 4.0 * (2.0 * x - (d + 2.0));
        // dx/dc = 2 theta c; dm/dc = -2 theta c m.
        m * (2.0 * t * c) * (dpoly_dx - poly)
    }

    /// d^2 phi / d c^2.
    pub fn second_derivative(&self, c: f64) -> f64 {
        let (d, t) = (self.d as f64, self.theta);
        let x = t * c * c;
        let m = (t / std::f64::consts::PI).powf(d / 2.0) * (-x).exp();
        let poly = 1.0 + self.lambda / 4.0 * (x * x - (d + 2.0) * x + d * (d + 2.0) / 4.0);
        let p1 = self.lambda / 4.0 * (2.0 * x - (d + 2.0));
        let p2 = self.lambda / 2.0;
        // phi = m(x) P(x), x = t c^2: phi' = 2tc m (P' - P); phi'' = 2t m (P' - P) + (2tc)^2 m (P'' - 2P' + P).
        2.0 * t * m * (p1 - poly) + (2.0 * t * c).powi(2) * m * (p2 - 2.0 * p1 + poly)
    }

    /// A radius beyond which phi is negligible (e^{-60}).
    pub fn r_max(&self) -> f64 {
        (60.0 / self.theta).sqrt()
    }

    /// <c^k> of eq. (27) [eq:27], by radial quadrature.
    pub fn moment(&self, k: i32) -> f64 {
        radial_integral(self.d, self.r_max(), |c| c.powi(k) * self.value(c))
    }
}

/// Relative difference |a - b| / max(|a|, |b|, tiny).
pub fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs()).max(1e-300)
}
