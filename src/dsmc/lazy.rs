//! The exact-in-time engine: every particle carries its own clock, and the bath acts on a particle only when
//! it is looked at — when it enters a collision candidate, and at sample times, when every particle is
//! advanced to the sample time. There is no operator splitting and no time step.
//!
//! * `bath_step = "exact"`: the Fokker-Planck operator eq. (10) [eq:10] is the generator of
//!   dv = -r v dt + q^{1/2} dW per component (r = gamma_b / m^beta, q = xi_b^2 / m^lambda). A particle last
//!   touched at t_a is advanced to t by the exact transition v -> a v + s N(0, 1), a = e^{-r tau},
//!   s^2 = q (1 - a^2) / (2 r), tau = t - t_a (the Ornstein-Uhlenbeck kernel of any length; the kernels form
//!   a semigroup, so the path of touches is an exact sample of the process at the touch times).
//! * `bath_step = "kick"`: the kicks of eqs. (v1)-(v2) at the times j dt (j >= 1, the grid of `enskog md`),
//!   v -> A v + s w. A particle that has missed n kicks receives their composition
//!   v -> A^n v + s sum_{l=1}^{n} A^{n-l} w_l: for Gaussian w this is A^n v + s ((1 - A^{2n}) / (1 - A^2))^{1/2} Z,
//!   exact in distribution (one draw); for the uniform noises it is the sum of the n scaled draws (drawn when
//!   the particle is touched). Between kicks only collisions change a velocity, as in MD.
//!
//! Collisions: the pair (a, b) of species (i, j) collides at rate w_ij |g_ab(t)| (module [`super::collide`]),
//! realised by thinning a majorant w_ij (B_a + B_b): sub-process (i, j) picks a of species i with
//! probability B_a / S_i (S_i = sum_a B_a; a uniform proposal accepted with B_a / max B) and a uniform
//! partner b, the candidate is accepted with |g|/(B_a + B_b), both velocities taken at the candidate time.
//!
//! The bound B_a. Between touches a particle's velocity moves by the bath: v(t_a + tau) = e^{-r tau} v_a + X(tau)
//! with X the noise accumulated since t_a (independent of everything before), so |v| <= |v_a| + |X|. X is
//! unbounded: no deterministic bound exists. B_a = |v_a| + c(h) with h the time from t_a to the end of the
//! current bookkeeping window bounds |v| on [t_a, t_a + h] except on an event of probability <= [`EPSILON`]:
//! X(tau) = e^{-r tau} M(tau) with M a martingale (a Brownian motion run at the clock
//! phi(tau) = q (e^{2 r tau} - 1) / (2 r) per component; for the kick a discrete martingale of sub-Gaussian
//! steps), |X| <= |M|, and Doob's maximal inequality for the submartingale e^{theta |M|^2} gives
//! P(sup |M| >= c) <= (1 - 2 theta phi)^{-d/2} e^{-theta c^2}; at the best theta this is
//! (u/d)^{d/2} e^{-(u - d)/2} with u = c^2 / phi(h) ([`miss_quantile`]). Every bound stated is counted; the
//! report gives their number times EPSILON, an upper bound on the probability that any bound of the run
//! failed (on the complement the run is an exact sample of the N-particle process), and counts the touches
//! that found a speed above its bound (none is expected; each would be a detected failure).
//! Windows (`dt` of the exact bath) are bookkeeping only: at each window start every bound is restated for
//! the new window end (no random numbers, no velocity change), which keeps the horizon h, and so c(h),
//! short for particles touched recently.

use rand::{Rng, RngExt};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Exp1};

use super::collide::{Collider, Tally, uniform, unit};
use super::gaussian::Ziggurat;
use super::spec::{BathStep, Spec};
use super::state::{State, norm2};
use crate::bath::NoiseKind;

/// The probability allowed for one stated speed bound to fail (see the module documentation).
pub const EPSILON: f64 = 1e-18;

/// u = c^2 / phi such that (u/d)^{d/2} e^{-(u - d)/2} = eps (u > d): the squared quantile, in units of the
/// per-component variance clock, beyond which the supremum of a d-dimensional (sub-)Gaussian martingale
/// goes with probability at most eps (Doob's inequality on e^{theta |M|^2} at the optimal theta).
pub fn miss_quantile(d: usize, eps: f64) -> f64 {
    let d = d as f64;
    // f(u) = (d/2) ln(u/d) - (u - d)/2 - ln eps is decreasing for u > d, f(d) = -ln eps > 0.
    let f = |u: f64| 0.5 * d * (u / d).ln() - 0.5 * (u - d) - eps.ln();
    let (mut lo, mut hi) = (d, d + 4.0 * (d - eps.ln()) + 100.0);
    debug_assert!(f(hi) < 0.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    hi
}

/// The bath transition a lazy particle receives over its elapsed time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Transition {
    /// The exact Ornstein-Uhlenbeck kernel of eq. (10): per species the rate r and diffusion q.
    OrnsteinUhlenbeck { rate: [f64; 2], diffusion: [f64; 2] },
    /// Kicks of eqs. (v1)-(v2) at the times j * interval: per species the decay A, its exponent
    /// x = -ln A = gamma_b dt / m^beta, and the amplitude s.
    Kick { decay: [f64; 2], exponent: [f64; 2], amplitude: [f64; 2], interval: f64, noise: NoiseKind },
}

impl Transition {
    /// The transition of `spec`'s bath (`None` without a bath or for the split engines).
    pub fn of(spec: &Spec) -> Option<Transition> {
        let bath = spec.bath?;
        match spec.bath_step {
            BathStep::Exact => Some(Transition::OrnsteinUhlenbeck {
                rate: spec.mass.map(|m| bath.gamma_b / m.powf(bath.beta)),
                diffusion: spec.mass.map(|m| bath.xi_b2 / m.powf(bath.lambda)),
            }),
            BathStep::Kick(noise) => {
                let f = spec.mass.map(|m| bath.kick_factors(m, spec.dt));
                Some(Transition::Kick {
                    decay: f.map(|x| x.0),
                    exponent: spec.mass.map(|m| bath.gamma_b * spec.dt / m.powf(bath.beta)),
                    amplitude: f.map(|x| x.1),
                    interval: spec.dt,
                    noise,
                })
            }
            BathStep::Split | BathStep::KickStep(_) => None,
        }
    }

    /// (alpha_s, beta_s) with c(h)^2 <= alpha_s + beta_s h for every horizon 0 <= h <= `longest` (code time):
    /// the allowance of species s with miss probability <= eps per statement.
    ///
    /// OU: phi(h) = q (e^{2 r h} - 1)/(2 r) is convex with phi(0) = 0, so phi(h) <= h phi(H)/H on [0, H].
    /// Kick: at most h/dt + 1 kicks fall in a horizon h, and the clock of M after J kicks is
    /// s^2 <w^2> sum_{l=1}^{J} A^{-2l} <= s^2 <w^2> J A^{-2 Jmax} (the uniform noises are strictly
    /// sub-Gaussian: their moment generating function is bounded by the Gaussian one of the same variance).
    fn allowance(&self, d: usize, longest: f64, eps: f64) -> [(f64, f64); 2] {
        let u = miss_quantile(d, eps);
        match *self {
            Transition::OrnsteinUhlenbeck { rate, diffusion } => [0, 1].map(|s| {
                let x = 2.0 * rate[s] * longest;
                let phi = if x > 1e-12 { diffusion[s] * x.exp_m1() / (2.0 * rate[s]) } else { diffusion[s] * longest };
                (0.0, u * phi / longest)
            }),
            Transition::Kick { exponent, amplitude, interval, noise, .. } => [0, 1].map(|s| {
                let jmax = (longest / interval).ceil() + 1.0;
                let per_kick = amplitude[s] * amplitude[s] * noise.variance() * (2.0 * exponent[s] * jmax).exp();
                (u * per_kick, u * per_kick / interval)
            }),
        }
    }
}

/// The per-particle bookkeeping of the lazy engine: clocks, missed kicks, speeds at the last touch, bounds.
#[derive(Debug, Clone, PartialEq)]
pub struct Lazy {
    pub transition: Transition,
    /// Code time of each particle's last touch.
    clock: [Vec<f64>; 2],
    /// Kicks received (kick bath): the particle has had the kicks 1..=kicks.
    kicks: [Vec<u64>; 2],
    /// |v| at the last touch.
    speed: [Vec<f64>; 2],
    /// B_a: the speed bound of particle a until the end of the current window.
    bound: [Vec<f64>; 2],
    /// S_s = sum of the bounds; an upper bound of every bound of species s.
    sum: [f64; 2],
    max: [f64; 2],
    /// c(h)^2 <= alpha + beta h.
    allowance: [(f64, f64); 2],
    /// Bounds stated (window restatements and touches) and touches that found a speed above its bound.
    pub statements: u64,
    pub violations: u64,
}

/// Applies `n` kicks (n >= 1) of species `s` to `v`.
#[inline(always)]
fn compose_kicks<const D: usize>(
    v: &mut [f64; D],
    n: u64,
    decay: f64,
    exponent: f64,
    amplitude: f64,
    noise: NoiseKind,
    rng: &mut ChaCha8Rng,
) {
    match noise {
        NoiseKind::Gaussian => {
            let z = Ziggurat::get();
            if n == 1 {
                for c in v.iter_mut() {
                    *c = decay * *c + amplitude * z.sample(rng);
                }
            } else {
                // A^n and s (sum_{l<n} A^{2l})^{1/2} = s ((1 - A^{2n}) / (1 - A^2))^{1/2}, with expm1 so that
                // small gamma_b dt keeps full precision.
                let an = (-exponent * n as f64).exp();
                let ratio = if exponent > 1e-300 {
                    (-2.0 * exponent * n as f64).exp_m1() / (-2.0 * exponent).exp_m1()
                } else {
                    n as f64
                };
                let sd = amplitude * ratio.sqrt();
                for c in v.iter_mut() {
                    *c = an * *c + sd * z.sample(rng);
                }
            }
        }
        NoiseKind::Uniform => {
            for _ in 0..n {
                for c in v.iter_mut() {
                    *c = decay * *c + amplitude * 3f64.sqrt() * (2.0 * rng.random::<f64>() - 1.0);
                }
            }
        }
        NoiseKind::PaperUniform => {
            for _ in 0..n {
                for c in v.iter_mut() {
                    *c = decay * *c + amplitude * (2.0 * unit(rng.next_u64()) - 1.0);
                }
            }
        }
    }
}

impl Lazy {
    /// Bookkeeping for `state` with every particle at time `time` having received `kicks` kicks.
    pub fn new<const D: usize>(spec: &Spec, transition: Transition, state: &State<D>, time: f64, kicks: u64) -> Lazy {
        let longest = spec.sample_time();
        let mut lazy = Lazy {
            transition,
            clock: spec.counts.map(|n| vec![time; n]),
            kicks: spec.counts.map(|n| vec![kicks; n]),
            speed: [0, 1].map(|s| state.v[s].iter().map(|u| norm2(u).sqrt()).collect()),
            bound: spec.counts.map(|n| vec![0.0; n]),
            sum: [0.0; 2],
            max: [0.0; 2],
            allowance: transition.allowance(D, longest, EPSILON),
            statements: 0,
            violations: 0,
        };
        lazy.restate(time);
        lazy
    }

    /// Restate every bound for the window ending at `end` (no velocity changes).
    fn restate(&mut self, end: f64) {
        for s in 0..2 {
            let (alpha, beta) = self.allowance[s];
            let (mut sum, mut max) = (0.0, 0.0f64);
            for ((b, &v), &t) in self.bound[s].iter_mut().zip(&self.speed[s]).zip(&self.clock[s]) {
                let x = v + (alpha + beta * (end - t)).sqrt();
                *b = x;
                sum += x;
                max = max.max(x);
            }
            self.sum[s] = sum;
            self.max[s] = max;
            self.statements += self.bound[s].len() as u64;
        }
    }

    /// Advance particle k of species s to time t with `kick_to` kicks (kick bath) received.
    #[inline(always)]
    fn advance<const D: usize>(
        &mut self,
        s: usize,
        k: usize,
        v: &mut [f64; D],
        t: f64,
        kick_to: u64,
        rng: &mut ChaCha8Rng,
    ) {
        match self.transition {
            Transition::OrnsteinUhlenbeck { rate, diffusion } => {
                let tau = t - self.clock[s][k];
                if tau > 0.0 {
                    let r = rate[s];
                    // a - 1 = expm1(-r tau); 1 - a^2 = -(a - 1)(2 + (a - 1)).
                    let em = (-r * tau).exp_m1();
                    let var = if r * tau > 1e-300 {
                        diffusion[s] * (-em) * (2.0 + em) / (2.0 * r)
                    } else {
                        diffusion[s] * tau
                    };
                    let a = 1.0 + em;
                    let sd = var.sqrt();
                    let z = Ziggurat::get();
                    for c in v.iter_mut() {
                        *c = a * *c + sd * z.sample(rng);
                    }
                }
            }
            Transition::Kick { decay, exponent, amplitude, noise, .. } => {
                let have = self.kicks[s][k];
                if kick_to > have {
                    compose_kicks(v, kick_to - have, decay[s], exponent[s], amplitude[s], noise, rng);
                    self.kicks[s][k] = kick_to;
                }
            }
        }
        self.clock[s][k] = t;
    }

    /// Particle k of species s was touched at t with |v|^2 = v2: its new bound until the window end `end`.
    #[inline(always)]
    fn rebound(&mut self, s: usize, k: usize, v2: f64, t: f64, end: f64) {
        let (alpha, beta) = self.allowance[s];
        let speed = v2.sqrt();
        let b = speed + (alpha + beta * (end - t)).sqrt();
        self.speed[s][k] = speed;
        self.sum[s] += b - self.bound[s][k];
        self.bound[s][k] = b;
        self.max[s] = self.max[s].max(b);
        self.statements += 1;
    }

    /// Advance every particle to time t with `kick_to` kicks received; the state's speed bounds become exact.
    pub fn sweep<const D: usize>(&mut self, state: &mut State<D>, t: f64, kick_to: u64, rng: &mut ChaCha8Rng) {
        for s in 0..2 {
            let mut vmax2 = 0.0f64;
            for k in 0..state.v[s].len() {
                let mut u = state.v[s][k];
                self.advance(s, k, &mut u, t, kick_to, rng);
                state.v[s][k] = u;
                let v2 = norm2(&u);
                self.speed[s][k] = v2.sqrt();
                vmax2 = vmax2.max(v2);
            }
            state.vmax2[s] = vmax2;
        }
    }

    /// A particle of species s with probability B_a / S_s: a uniform proposal accepted with B_a / max B.
    #[inline(always)]
    fn pick(&self, s: usize, rng: &mut ChaCha8Rng) -> usize {
        let n = self.bound[s].len();
        loop {
            let x = unit(rng.next_u64()) * n as f64;
            let k = (x as usize).min(n - 1);
            if (x - k as f64) * self.max[s] < self.bound[s][k] {
                return k;
            }
        }
    }

    /// The collision process over the window (start, end) (code times), every touched particle first
    /// advanced by the bath to the candidate time (`kick_to` kicks received). Bounds are restated for `end`
    /// first.
    pub fn collide<const D: usize>(
        &mut self,
        collider: &Collider,
        state: &mut State<D>,
        rng: &mut ChaCha8Rng,
        start: f64,
        end: f64,
        kick_to: u64,
    ) -> Tally {
        let mut tally = Tally::default();
        self.restate(end);
        if !(self.sum[0].is_finite() && self.sum[1].is_finite()) {
            // A non-finite velocity: reported by the caller's finiteness check.
            return tally;
        }
        let coef = collider.coef;
        let mut t = start;
        loop {
            let total = coef[0] * self.sum[0] + coef[1] * self.sum[0] + coef[2] * self.sum[1] + coef[3] * self.sum[1];
            if total.is_nan() || total <= 0.0 {
                break;
            }
            let e: f64 = Exp1.sample(rng);
            t += e / total;
            if t >= end {
                break;
            }
            tally.candidates += 1;
            let u = unit(rng.next_u64()) * total;
            let c0 = coef[0] * self.sum[0];
            let c1 = c0 + coef[1] * self.sum[0];
            let c2 = c1 + coef[2] * self.sum[1];
            let p = if u < c0 {
                0
            } else if u < c1 {
                1
            } else if u < c2 {
                2
            } else {
                3
            };
            // Sub-process p: the weighted particle is of species p / 2, its partner like (p even) or unlike.
            let i = p >> 1;
            let j = if p & 1 == 0 { i } else { 1 - i };
            let a = self.pick(i, rng);
            let b = if i == j {
                let mut b = uniform(rng, collider.counts[i] - 1);
                if b >= a {
                    b += 1;
                }
                b
            } else {
                uniform(rng, collider.counts[j])
            };
            let bound = self.bound[i][a] + self.bound[j][b];
            let mut va = state.v[i][a];
            let mut vb = state.v[j][b];
            self.advance(i, a, &mut va, t, kick_to, rng);
            self.advance(j, b, &mut vb, t, kick_to, rng);
            let mut g = [0.0; D];
            for k in 0..D {
                g[k] = va[k] - vb[k];
            }
            let g2 = norm2(&g);
            let (mut ea, mut eb) = (norm2(&va), norm2(&vb));
            let (ba, bb) = (self.bound[i][a], self.bound[j][b]);
            if ea > ba * ba || eb > bb * bb {
                self.violations += 1;
            }
            let w = unit(rng.next_u64()) * bound;
            if w * w < g2 {
                collider.scatter(i, j, &g, g2, &mut va, &mut vb, rng);
                let (na, nb) = (norm2(&va), norm2(&vb));
                tally.energy[i] += na - ea;
                tally.energy[j] += nb - eb;
                ea = na;
                eb = nb;
                tally.collisions += 1;
            }
            state.v[i][a] = va;
            state.v[j][b] = vb;
            self.rebound(i, a, ea, t, end);
            self.rebound(j, b, eb, t, end);
        }
        tally
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    /// Sample mean, variance and fourth cumulant of `x` with their standard errors (i.i.d. draws).
    fn moments(x: &[f64]) -> [(f64, f64); 3] {
        let n = x.len() as f64;
        let m = x.iter().sum::<f64>() / n;
        let c = |p: i32| x.iter().map(|v| (v - m).powi(p)).sum::<f64>() / n;
        let (m2, m4, m6, m8) = (c(2), c(4), c(6), c(8));
        let k4 = m4 - 3.0 * m2 * m2;
        // Delta-method errors: var(m2) = (m4 - m2^2)/n; var(k4) ~ (m8 - m4^2 - 8 m6 m2 + ... )/n, bounded here
        // by the variance of (x - m)^4 - 6 m2 (x - m)^2 (the leading terms).
        let e4 = x.iter().map(|v| (v - m).powi(4) - 6.0 * m2 * (v - m).powi(2)).collect::<Vec<_>>();
        let me4 = e4.iter().sum::<f64>() / n;
        let ve4 = e4.iter().map(|v| (v - me4).powi(2)).sum::<f64>() / n;
        let _ = (m6, m8);
        [(m, (m2 / n).sqrt()), (m2, ((m4 - m2 * m2) / n).sqrt()), (k4, (ve4 / n).sqrt())]
    }

    /// The lazy composition of n kicks equals n explicit kicks v -> A v + s w in distribution: from a fixed v
    /// the composed transition has mean A^n v, variance s^2 <w^2> sum_{l<n} A^{2l} and fourth cumulant
    /// s^4 k4(w) sum_{l<n} A^{4l} (k4 = 0 Gaussian, -6/5 <w^2>^2 uniform) per component. 2 * 10^5 draws,
    /// A = 0.8, n = 7, threshold 5 s.e.: the variance is resolved to 1.6 % relative, far below the 62 % by
    /// which s^2 n (kicks without their decay) would differ; the uniform fourth cumulant (-0.43 s^4) is
    /// resolved to ~0.03 s^4, so replacing the uniform sum by one Gaussian draw (k4 = 0) fails.
    #[test]
    fn composed_kicks_have_the_moments_of_explicit_kicks() {
        let (n, draws) = (7u64, 200_000);
        let x = 0.8f64.ln().abs();
        let (a, s) = (0.8f64, 0.3f64);
        let v0 = [1.0, -0.5, 0.2];
        for noise in [NoiseKind::Gaussian, NoiseKind::Uniform, NoiseKind::PaperUniform] {
            let mut rng = ChaCha8Rng::seed_from_u64(77);
            let mut comp = Vec::with_capacity(draws);
            for _ in 0..draws {
                let mut v = v0;
                compose_kicks(&mut v, n, a, x, s, noise, &mut rng);
                comp.push(v[0]);
            }
            let var_w = noise.variance();
            let k4_w = match noise {
                NoiseKind::Gaussian => 0.0,
                _ => -1.2 * var_w * var_w,
            };
            let sum2: f64 = (0..n).map(|l| a.powi(2 * l as i32)).sum();
            let sum4: f64 = (0..n).map(|l| a.powi(4 * l as i32)).sum();
            let exact = [a.powi(n as i32) * v0[0], s * s * var_w * sum2, s.powi(4) * k4_w * sum4];
            let got = moments(&comp);
            for k in 0..3 {
                let z = (got[k].0 - exact[k]) / got[k].1;
                assert!(z.abs() < 5.0, "{noise:?} moment {k}: {:?} vs {}", got[k], exact[k]);
            }
            // Negative controls: the undecayed variance s^2 n is 5 s.e. off; for the uniform noises a
            // Gaussian composition (k4 = 0) is too.
            assert!(((got[1].0 - s * s * var_w * n as f64) / got[1].1).abs() > 5.0);
            if noise != NoiseKind::Gaussian {
                assert!((got[2].0 / got[2].1).abs() > 5.0, "{noise:?}: k4 not resolved");
            }
            // The uniform noises are composed as the explicit kicks themselves: n kicks at once equal n
            // single kicks bit for bit, from the same stream.
            if noise != NoiseKind::Gaussian {
                let (mut r1, mut r2) = (ChaCha8Rng::seed_from_u64(5), ChaCha8Rng::seed_from_u64(5));
                let (mut v1, mut v2) = (v0, v0);
                compose_kicks(&mut v1, n, a, x, s, noise, &mut r1);
                for _ in 0..n {
                    compose_kicks(&mut v2, 1, a, x, s, noise, &mut r2);
                }
                assert_eq!(v1, v2);
            }
        }
    }

    /// The quantile solves its equation, and the Doob bound it inverts is not below the exact Gaussian tail
    /// of |M(h)|^2 / phi ~ chi^2_d at the end point alone (d = 3: P(chi^2_3 > u) = erfc(sqrt(u/2)) +
    /// sqrt(2u/pi) e^{-u/2}), as a bound on the supremum must be.
    #[test]
    fn miss_quantile_inverts_the_doob_bound() {
        for d in [2usize, 3, 8] {
            for eps in [1e-6, 1e-18] {
                let u = miss_quantile(d, eps);
                let df = d as f64;
                let bound = (0.5 * df * (u / df).ln() - 0.5 * (u - df)).exp();
                assert!((bound / eps - 1.0).abs() < 1e-9, "d = {d}: {bound} vs {eps}");
            }
        }
        let u = miss_quantile(3, 1e-6);
        let tail =
            statrs::function::erf::erfc((u / 2.0).sqrt()) + (2.0 * u / std::f64::consts::PI).sqrt() * (-u / 2.0).exp();
        assert!(tail < 1e-6 && tail > 1e-8, "{tail}");
    }
}
