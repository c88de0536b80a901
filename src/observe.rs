//! The estimators of the N → ∞ kinetic equation that MD and DSMC share: one definition of what a simulation
//! measures, so that theory − DSMC and DSMC − MD compare like with like (derivations in docs/observables.md).
//!
//! * **Frame.** Velocities are peculiar velocities c_i = v_i − V relative to the instantaneous centre of mass
//!   V = Σ_j m_j v_j / M. The bath (kick or Ornstein–Uhlenbeck) does not conserve momentum and collisions do,
//!   so in the laboratory frame the centre-of-mass mode is heated to the bath temperature and never cooled:
//!   an O(T_bath/(N T)) bias. Removing V removes that mode; what is left is the O(1/N) bias of projecting out
//!   one mode, corrected by [`one_particle_moments`].
//! * **Phase.** With a kick bath a sample is the time average of the power sums over one kick cycle, not their
//!   value just before (or after) a kick: between kicks each species cools by collisions, so an instantaneous
//!   moment carries an O(ζ Δt) bias of the phase at which it is read. The pre- and post-kick values are kept
//!   as diagnostics ([`Phases`]).
//! * **Cumulants.** λ_s (eq. 26) and a_3 are ratios of pooled means over all samples of a group (a replica, a
//!   block): no per-sample ratio, so no finite-sample ratio bias beyond O(1/(samples × N_s)).

use serde::Serialize;

use crate::stats::Estimate;

/// Power sums S_k = Σ_{i ∈ s} |c_i|^{2k}, k = 1, 2, 3, of one species.
pub type Sums = [f64; 3];

/// |c|², |c|⁴, |c|⁶ from |c|².
#[inline(always)]
pub fn powers(c2: f64) -> Sums {
    [c2, c2 * c2, c2 * c2 * c2]
}

/// Add `b` to `a` component-wise, scaled by `w`.
#[inline(always)]
pub fn add_scaled(a: &mut Sums, b: &Sums, w: f64) {
    for k in 0..3 {
        a[k] += w * b[k];
    }
}

/// The power sums of one sample of every species, at the three phases of a kick cycle. Without a kick (the
/// exact bath, no bath) the three are the same instant or the same average.
#[derive(Debug, Clone, PartialEq)]
pub struct Phases {
    /// Time average over the kick cycle (the estimator of the kinetic equation).
    pub mean: Vec<Sums>,
    /// Just before the kick that closes the cycle.
    pub pre_kick: Vec<Sums>,
    /// Just after the kick that opened the cycle.
    pub post_kick: Vec<Sums>,
}

impl Phases {
    /// One instant (no kick cycle): every phase the same.
    pub fn instant(sums: Vec<Sums>) -> Phases {
        Phases { mean: sums.clone(), pre_kick: sums.clone(), post_kick: sums }
    }

    /// The cycle average of a process whose collisions are spread uniformly over the cycle: the mean of the
    /// post- and pre-kick sums (the expected time average when each collision's change enters with weight
    /// (Δt − t_c)/Δt, t_c uniform). DSMC, whose collision step has no times inside it, uses this.
    pub fn trapezoid(post_kick: Vec<Sums>, pre_kick: Vec<Sums>) -> Phases {
        let mean = post_kick.iter().zip(&pre_kick).map(|(a, b)| [0, 1, 2].map(|k| 0.5 * (a[k] + b[k]))).collect();
        Phases { mean, pre_kick, post_kick }
    }

    /// The sums of one phase.
    pub fn get(&self, phase: Phase) -> &[Sums] {
        match phase {
            Phase::Mean => &self.mean,
            Phase::PreKick => &self.pre_kick,
            Phase::PostKick => &self.post_kick,
        }
    }
}

/// Which phase of the kick cycle a set of sums belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    Mean,
    PreKick,
    PostKick,
}

/// The exact time integral of the power sums over one kick window of an event-driven run: velocities change
/// only at collisions, which conserve momentum, so V is constant in the window and
/// ∫₀^Δt S_k dt = S_k(0⁺) Δt + Σ_collisions ΔS_k (Δt − t_c).
#[derive(Debug, Clone, PartialEq)]
pub struct CycleIntegral {
    /// Centre-of-mass velocity of the window.
    pub centre_of_mass: [f64; 3],
    /// Window length Δt.
    pub window: f64,
    /// S_k just after the kick that opened the window.
    pub post_kick: Vec<Sums>,
    /// Σ ΔS_k (Δt − t_c) over the window's collisions so far.
    pub weighted: Vec<Sums>,
}

impl CycleIntegral {
    /// Start a window with centre-of-mass velocity `centre_of_mass` and post-kick sums `post_kick`.
    pub fn begin(centre_of_mass: [f64; 3], window: f64, post_kick: Vec<Sums>) -> CycleIntegral {
        let weighted = vec![[0.0; 3]; post_kick.len()];
        CycleIntegral { centre_of_mass, window, post_kick, weighted }
    }

    /// A collision at window time `now` changed |c|² of one particle of species `s` from `before` to `after`.
    #[inline]
    pub fn collision(&mut self, s: usize, before: f64, after: f64, now: f64) {
        let w = self.window - now;
        let (b, a) = (powers(before), powers(after));
        let acc = &mut self.weighted[s];
        for k in 0..3 {
            acc[k] += w * (a[k] - b[k]);
        }
    }

    /// |v − V|² in the window's frame (the first `d` components).
    #[inline(always)]
    pub fn peculiar2(&self, v: [f64; 3], d: usize) -> f64 {
        (0..d).map(|a| (v[a] - self.centre_of_mass[a]).powi(2)).sum()
    }

    /// Close the window with its pre-kick sums.
    pub fn finish(&self, pre_kick: Vec<Sums>) -> Phases {
        let mean = self
            .post_kick
            .iter()
            .zip(&self.weighted)
            .map(|(p, w)| [0, 1, 2].map(|k| p[k] + w[k] / self.window))
            .collect();
        Phases { mean, pre_kick, post_kick: self.post_kick.clone() }
    }
}

/// The simulated species: mass m_s and number N_s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Species {
    pub mass: f64,
    pub count: usize,
}

/// The one-particle moments ⟨|v|^{2k}⟩_s of the kinetic equation from the per-particle centre-of-mass-frame
/// means C_k,s = ⟨|c|^{2k}⟩_s of N = Σ N_s particles in d dimensions (derivation in docs/observables.md).
///
/// Model: the internal velocities are those of N independent particles drawn from the one-particle
/// distributions with their centre of mass removed. For a particle of species s, c = a − b with
/// a = (1 − μ_s) v (μ_s = m_s/M) and b = Σ_{j≠i} μ_j v_j independent, isotropic and of zero mean, so with
/// B_s = E|b|², E_4 = E|b|⁴, E_6 = E|b|⁶:
/// * C_1,s = (1 − μ_s)² ⟨v²⟩ + B_s;
/// * C_2,s = (1 − μ_s)⁴ ⟨v⁴⟩ + (2 + 4/d)(1 − μ_s)² ⟨v²⟩ B_s + E_4;
/// * C_3,s = (1 − μ_s)⁶ ⟨v⁶⟩ + 3 (1 + 4/d) [(1 − μ_s)⁴ ⟨v⁴⟩ B_s + (1 − μ_s)² ⟨v²⟩ E_4] + E_6,
///
/// with B_s = Σ_{j≠i} μ_j² ⟨v²⟩_j, E_4 = Σ_{j≠i} μ_j⁴ ⟨v⁴⟩_j + (1 + 2/d)(B_s² − Σ_{j≠i} μ_j⁴ ⟨v²⟩_j²) and
/// E_6 taken Gaussian, (1 + 2/d)(1 + 4/d) B_s³ (its non-Gaussian part is O(N⁻⁴)). The first line is linear in
/// ⟨v²⟩ and solved exactly; the others are then linear in ⟨v⁴⟩ and ⟨v⁶⟩ (the O(N⁻³) term Σ μ_j⁴ ⟨v⁴⟩_j by
/// fixed-point iteration). A single species of Gaussians gets back the factors (N − 1)/N per order exactly.
pub fn one_particle_moments(d: usize, species: &[Species], frame: &[Sums]) -> Vec<Sums> {
    let total: f64 = species.iter().map(|s| s.mass * s.count as f64).sum();
    let mu: Vec<f64> = species.iter().map(|s| s.mass / total).collect();
    let n: Vec<f64> = species.iter().map(|s| s.count as f64).collect();
    let df = d as f64;
    let (g4, g6) = (1.0 + 2.0 / df, (1.0 + 2.0 / df) * (1.0 + 4.0 / df));
    // C_1,s = (1 − 2μ_s) ⟨v²⟩_s + B with B = Σ_r N_r μ_r² ⟨v²⟩_r (B_s = B − μ_s² ⟨v²⟩_s):
    // B (1 + Σ_r N_r μ_r² / (1 − 2μ_r)) = Σ_r N_r μ_r² C_1,r / (1 − 2μ_r).
    let (mut num, mut den) = (0.0, 1.0);
    for ((&m, &nr), c) in mu.iter().zip(&n).zip(frame) {
        let w = nr * m * m / (1.0 - 2.0 * m);
        num += w * c[0];
        den += w;
    }
    let b = num / den;
    let m2: Vec<f64> = mu.iter().zip(frame).map(|(&m, c)| (c[0] - b) / (1.0 - 2.0 * m)).collect();
    // Sums over the other particles j ≠ i of a particle of species s: Σ_r (N_r − δ_rs) f_r.
    let others = |s: usize, f: &dyn Fn(usize) -> f64| -> f64 {
        (0..mu.len()).map(|r| (n[r] - if r == s { 1.0 } else { 0.0 }) * f(r)).sum()
    };
    let bs: Vec<f64> = (0..mu.len()).map(|s| others(s, &|r| mu[r].powi(2) * m2[r])).collect();
    let p4: Vec<f64> = (0..mu.len()).map(|s| others(s, &|r| mu[r].powi(4) * m2[r] * m2[r])).collect();
    let mut m4: Vec<f64> = frame.iter().map(|c| c[1]).collect();
    let mut e4 = vec![0.0; mu.len()];
    for _ in 0..4 {
        let q4: Vec<f64> = (0..mu.len()).map(|s| others(s, &|r| mu[r].powi(4) * m4[r])).collect();
        for s in 0..mu.len() {
            let a = 1.0 - mu[s];
            e4[s] = q4[s] + g4 * (bs[s] * bs[s] - p4[s]);
            m4[s] = (frame[s][1] - (2.0 + 4.0 / df) * a * a * m2[s] * bs[s] - e4[s]) / a.powi(4);
        }
    }
    (0..mu.len())
        .map(|s| {
            let a = 1.0 - mu[s];
            let e6 = g6 * bs[s].powi(3);
            let m6 = (frame[s][2] - 3.0 * (1.0 + 4.0 / df) * (a.powi(4) * m4[s] * bs[s] + a * a * m2[s] * e4[s]) - e6)
                / a.powi(6);
            [m2[s], m4[s], m6]
        })
        .collect()
}

/// T_s, λ_s and a_3 of one species from its one-particle moments ⟨v²⟩, ⟨v⁴⟩, ⟨v⁶⟩ in d dimensions:
/// T_s = m_s ⟨v²⟩/d (eq. tempi); λ_s = 2 [d ⟨v⁴⟩/((d + 2) ⟨v²⟩²) − 1] (eq. 26); with S_p the Laguerre
/// polynomials L_p^{(d/2−1)}, ⟨c⁶⟩/⟨c⁶⟩_M = 1 + 3 a_2 − a_3, so a_3 = 1 + 3 a_2 − d² ⟨v⁶⟩/((d + 2)(d + 4) ⟨v²⟩³)
/// with a_2 = λ/2 (T. P. C. van Noije and M. H. Ernst, Granular Matter 1, 57 (1998)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cumulants {
    pub temperature: f64,
    pub lambda: f64,
    pub a3: f64,
}

impl Cumulants {
    pub fn new(d: usize, mass: f64, m: Sums) -> Cumulants {
        let df = d as f64;
        let lambda = 2.0 * (df * m[1] / ((df + 2.0) * m[0] * m[0]) - 1.0);
        let a3 = 1.0 + 1.5 * lambda - df * df * m[2] / ((df + 2.0) * (df + 4.0) * m[0].powi(3));
        Cumulants { temperature: mass * m[0] / df, lambda, a3 }
    }
}

/// The kinetic-equation quantities of one group of samples (a replica, a block, one instant).
#[derive(Debug, Clone, PartialEq)]
pub struct MixtureEstimate {
    pub species: Vec<Cumulants>,
    /// T = Σ_s x_s T_s (eq. temp), x_s = N_s/N.
    pub temperature: f64,
}

impl MixtureEstimate {
    /// From the power sums of `samples` sample sets (each entry of `pooled` the sum over the group's samples
    /// of S_k of that species): per-particle means, the finite-N correction, then the cumulants.
    pub fn from_pooled(d: usize, species: &[Species], pooled: &[Sums], samples: usize) -> MixtureEstimate {
        let frame: Vec<Sums> =
            pooled.iter().zip(species).map(|(p, s)| p.map(|x| x / (samples as f64 * s.count as f64))).collect();
        let moments = one_particle_moments(d, species, &frame);
        let cumulants: Vec<Cumulants> =
            moments.iter().zip(species).map(|(m, s)| Cumulants::new(d, s.mass, *m)).collect();
        let n: f64 = species.iter().map(|s| s.count as f64).sum();
        let temperature = cumulants.iter().zip(species).map(|(c, s)| s.count as f64 / n * c.temperature).sum();
        MixtureEstimate { species: cumulants, temperature }
    }

    /// Pool sets of per-species sums (one set per sample) and estimate.
    pub fn from_sum_sets<'a>(
        d: usize,
        species: &[Species],
        sets: impl IntoIterator<Item = &'a [Sums]>,
    ) -> MixtureEstimate {
        let mut pooled = vec![[0.0; 3]; species.len()];
        let mut n = 0;
        for set in sets {
            for (acc, s) in pooled.iter_mut().zip(set) {
                add_scaled(acc, s, 1.0);
            }
            n += 1;
        }
        MixtureEstimate::from_pooled(d, species, &pooled, n.max(1))
    }

    /// Pool the sums of `phase` over a group of samples and estimate.
    pub fn from_samples<'a>(
        d: usize,
        species: &[Species],
        phase: Phase,
        samples: impl IntoIterator<Item = &'a Phases>,
    ) -> MixtureEstimate {
        MixtureEstimate::from_sum_sets(d, species, samples.into_iter().map(|p| p.get(phase)))
    }

    /// T_1/T_2 (1 with a single species).
    pub fn temperature_ratio(&self) -> f64 {
        if self.species.len() >= 2 { self.species[0].temperature / self.species[1].temperature } else { 1.0 }
    }

    /// χ_1 = T_1/T.
    pub fn chi1(&self) -> f64 {
        self.species[0].temperature / self.temperature
    }
}

/// The estimators at one phase of the kick cycle (diagnostics; one standard error each).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PhaseEstimates {
    pub temperature_ratio: Estimate,
    /// T / T0.
    pub temperature: Estimate,
    pub lambda: Vec<Estimate>,
}

/// The estimators read just before and just after the kicks, next to the cycle average a run reports.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct KickPhases {
    pub pre_kick: PhaseEstimates,
    pub post_kick: PhaseEstimates,
}

/// [`PhaseEstimates`] as JSON keys (`_err`: one standard error).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PhaseRow {
    pub temperature_ratio: f64,
    pub temperature_ratio_err: f64,
    pub temperature: f64,
    pub temperature_err: f64,
    pub lambda1: f64,
    pub lambda1_err: f64,
    pub lambda2: f64,
    pub lambda2_err: f64,
}

impl From<&PhaseEstimates> for PhaseRow {
    fn from(p: &PhaseEstimates) -> PhaseRow {
        let l = |s: usize| p.lambda.get(s).copied().unwrap_or(Estimate::exact(f64::NAN));
        PhaseRow {
            temperature_ratio: p.temperature_ratio.value,
            temperature_ratio_err: p.temperature_ratio.err,
            temperature: p.temperature.value,
            temperature_err: p.temperature.err,
            lambda1: l(0).value,
            lambda1_err: l(0).err,
            lambda2: l(1).value,
            lambda2_err: l(1).err,
        }
    }
}

/// The `kick_phases` key of a report: the estimators just before and just after the kicks.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct KickPhaseRows {
    pub pre_kick: PhaseRow,
    pub post_kick: PhaseRow,
}

impl From<&KickPhases> for KickPhaseRows {
    fn from(k: &KickPhases) -> KickPhaseRows {
        KickPhaseRows { pre_kick: (&k.pre_kick).into(), post_kick: (&k.post_kick).into() }
    }
}

#[cfg(all(test, feature = "dsmc"))]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;
    use rand_distr::{Distribution, StandardNormal};

    /// Independent velocities of two species at different temperatures, each component a Gaussian scale
    /// mixture (non-Gaussian: λ ≠ 0), centre of mass removed: the corrected moments give back the drawn
    /// one-particle T_s and λ_s, while the plain centre-of-mass-frame moments are off by O(1/N), a deviation
    /// the test resolves (it fails when the correction is dropped).
    #[test]
    #[allow(clippy::needless_range_loop)] // parallel per-species arrays
    fn finite_n_correction_recovers_the_one_particle_moments() {
        let d = 3;
        let species = [Species { mass: 10.0, count: 20 }, Species { mass: 1.0, count: 20 }];
        let temps = [0.8, 1.0];
        let draws = 40_000;
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let mut pooled = [[0.0; 3]; 2];
        let mut exact_pooled = [[0.0; 3]; 2];
        let mut v: Vec<(usize, [f64; 3])> = Vec::new();
        for _ in 0..draws {
            v.clear();
            for (s, sp) in species.iter().enumerate() {
                for _ in 0..sp.count {
                    // Scale mixture: variance factor 0.5 or 1.5 with equal odds (mean 1, kurtosis > 3).
                    let f: f64 = if rand::RngExt::random::<bool>(&mut rng) { 0.5 } else { 1.5 };
                    let sd = (temps[s] / sp.mass * f).sqrt();
                    let u = [0, 1, 2].map(|_| {
                        let z: f64 = StandardNormal.sample(&mut rng);
                        sd * z
                    });
                    v.push((s, u));
                }
            }
            let total: f64 = species.iter().map(|s| s.mass * s.count as f64).sum();
            let mut vcm = [0.0; 3];
            for (s, u) in &v {
                for a in 0..3 {
                    vcm[a] += species[*s].mass * u[a] / total;
                }
            }
            for (s, u) in &v {
                let c2: f64 = (0..3).map(|a| (u[a] - vcm[a]).powi(2)).sum();
                add_scaled(&mut pooled[*s], &powers(c2), 1.0);
                let v2: f64 = u.iter().map(|x| x * x).sum();
                add_scaled(&mut exact_pooled[*s], &powers(v2), 1.0);
            }
        }
        let corrected = MixtureEstimate::from_pooled(d, &species, &pooled, draws);
        let uncorrected = |sums: &[Sums; 2]| -> Vec<Cumulants> {
            (0..2)
                .map(|s| {
                    let m = sums[s].map(|x| x / (draws * species[s].count) as f64);
                    Cumulants::new(d, species[s].mass, m)
                })
                .collect()
        };
        // The one-particle moments of the draws themselves (laboratory frame: no centre of mass removed).
        let truth = uncorrected(&exact_pooled);
        let plain = uncorrected(&pooled);
        // The lab-frame draws give the one-particle moments (sampling error about 1e-3 relative on T_s over
        // 8e5 particle draws); the same draws with the centre of mass removed, corrected, must agree far
        // better than the uncorrected bias, which is 2 mu_s - ... ~ 2-5 % for N = 40 at a mass ratio of 10.
        let ratio = |e: &[Cumulants]| e[0].temperature / e[1].temperature;
        let truth_ratio = ratio(&truth);
        assert!((corrected.temperature_ratio() - truth_ratio).abs() < 2e-3, "{corrected:?} vs {truth:?}");
        assert!((ratio(&plain) - truth_ratio).abs() > 1e-2, "the plain frame moments must be visibly biased");
        assert!((plain[0].temperature / truth[0].temperature - 1.0).abs() > 1e-2, "plain T_1 unbiased?");
        for s in 0..2 {
            let (c, t) = (corrected.species[s], truth[s]);
            assert!((c.temperature / t.temperature - 1.0).abs() < 2e-3, "T_{s}: {c:?} vs {t:?}");
            assert!((c.lambda - t.lambda).abs() < 1e-2, "lambda_{s}: {c:?} vs {t:?}");
        }
    }

    /// A single species of Gaussians, centre of mass removed: exact expectations (N − 1)/N per moment order.
    #[test]
    fn single_gaussian_species_gets_the_n_minus_one_factors_back() {
        let n = 50;
        let species = [Species { mass: 2.0, count: n }];
        let d = 2;
        let m2 = 1.3;
        let g = 1.0 - 1.0 / n as f64;
        // Gaussian in d: <v^4> = (1 + 2/d) m2^2, <v^6> = (1 + 2/d)(1 + 4/d) m2^3.
        let df = d as f64;
        let frame = [[
            g * m2,
            g * g * (1.0 + 2.0 / df) * m2 * m2,
            g.powi(3) * (1.0 + 2.0 / df) * (1.0 + 4.0 / df) * m2.powi(3),
        ]];
        let m = one_particle_moments(d, &species, &frame)[0];
        assert!((m[0] / m2 - 1.0).abs() < 1e-14, "{m:?}");
        let c = Cumulants::new(d, 2.0, m);
        assert!(c.lambda.abs() < 1e-12 && c.a3.abs() < 1e-12, "{c:?}");
    }

    /// The exact window integral against its definition for a piecewise-constant S(t).
    #[test]
    fn cycle_integral_weights_each_change_by_the_time_left() {
        let mut c = CycleIntegral::begin([0.0; 3], 2.0, vec![[4.0, 16.0, 64.0]]);
        // |c|^2 of one particle goes 1 -> 0.5 at t = 0.5 and 0.5 -> 0.25 at t = 1.5.
        c.collision(0, 1.0, 0.5, 0.5);
        c.collision(0, 0.5, 0.25, 1.5);
        let p = c.finish(vec![[3.25, 0.0, 0.0]]);
        // S_1(t) = 4 on [0, 0.5), 3.5 on [0.5, 1.5), 3.25 on [1.5, 2): mean (2 + 3.5 + 1.625)/2.
        assert!((p.mean[0][0] - 3.5625).abs() < 1e-14, "{p:?}");
        let t = Phases::trapezoid(vec![[4.0, 0.0, 0.0]], vec![[3.0, 0.0, 0.0]]);
        assert_eq!(t.mean[0][0], 3.5);
    }
}
