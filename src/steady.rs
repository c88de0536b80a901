//! Homogeneous steady state (Sec. III.B): chi_1, lambda_1, lambda_2 and xi* from Lambda_1* = Lambda_2* = 0
//! (eq. (18) [eq:18]) and the steady cumulant equations derived from eq. (28) [eq:28], solved by Newton's method with the
//! Jacobian from `num-dual`. Also the undriven homogeneous cooling state (HCS) and the pure-noise bath.
//!
//! The steady cumulant equation used here (derivation in `proofs/eq-lambda1.md`): with Lambda_i* = 0, eq. (28) [eq:28]
//! reduces exactly to
//! `zeta_i* - gamma* lambda_i / M_i^beta + 2 theta_i^2 Sigma_i / (d(d+2)) = 0`, which is linear in lambda once
//! zeta_i* and Sigma_i are (eqs. (31) [eq:31], (31.1) [eq:31.1]). The printed eqs. [lambda1]-[lambda2] differ; they are reachable
//! as [`Approximation::Printed`]. In the HCS (no bath), eq. (28) [eq:28] with xi* = gamma* = 0 linearised in lambda
//! gives `zeta_i0 (1 + lambda_i/2) + zeta_ii lambda_i + zeta_ij lambda_j + 2 theta_i^2 Sigma_i / (d(d+2)) = 0`.
//!
//! Beyond the first Sonine approximation (issue 12, docs/beyond-sonine.md): [`Approximation::SonineNonlinear`]
//! solves the same equations with zeta_i*, Sigma_i quadratic in lambda (and the HCS product kept whole);
//! [`Approximation::Sonine2`] adds the unknowns a3_1, a3_2 and the sixth-degree moment equations
//! (`kinetics::Sixth::steady_sixth` on Lambda_i* = 0, `Sixth::hcs_sixth` without a bath), so Newton runs on 6
//! unknowns (ln tau, lambda_1, lambda_2, ln xi*, a3_1, a3_2) driven and 5 in the HCS, Jacobian from num-dual.

use nalgebra::SVector;
use num_dual::{DualNum, jacobian};
use serde::Serialize;

use crate::bath::Bath;
use crate::error::{Error, Result};
use crate::kinetics::{Closure, Drive, Kinetics};
use crate::model::{CollisionParameters, Model};
use crate::moments::{Coefficients, closed};
use crate::newton::{self, NewtonOptions, NewtonReport};

/// Which approximation to the scaled distributions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Approximation {
    /// lambda_i = 0: Maxwellians at the partial temperatures.
    Maxwellian,
    /// First Sonine approximation, linear in lambda (eqs. (31) [eq:31], (31.1) [eq:31.1]), with the audited equations.
    Sonine,
    /// The paper's printed eqs. [lambda1], [lambda2], [Lambda1=0] (drag term without chi_i) with the printed
    /// Appendix: kept to show the difference the audit makes.
    Printed,
    /// First Sonine without linearisation in lambda (`kinetics::Closure::FirstSonineNonlinear`): the same
    /// equations with zeta_i*, Sigma_i quadratic in lambda; the HCS keeps the product zeta_i*(1 + lambda_i/2)
    /// whole.
    SonineNonlinear,
    /// Second Sonine (`kinetics::Closure::SecondSonine`): unknowns a3_1, a3_2 in addition, with the
    /// sixth-degree moment equations (`kinetics::Sixth::steady_sixth`, HCS: `Sixth::hcs_sixth` linearised).
    Sonine2,
}

impl Approximation {
    /// The collision-moment closure of the approximation.
    pub fn closure(self) -> Closure {
        match self {
            Approximation::Maxwellian => Closure::Maxwellian,
            Approximation::Sonine | Approximation::Printed => Closure::FirstSonineLinear,
            Approximation::SonineNonlinear => Closure::FirstSonineNonlinear,
            Approximation::Sonine2 => Closure::SecondSonine,
        }
    }
}

impl std::str::FromStr for Approximation {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s {
            "maxwellian" => Ok(Approximation::Maxwellian),
            "sonine" => Ok(Approximation::Sonine),
            "printed" => Ok(Approximation::Printed),
            "sonine-nonlinear" => Ok(Approximation::SonineNonlinear),
            "sonine2" => Ok(Approximation::Sonine2),
            other => Err(format!(
                "unknown approximation `{other}` (maxwellian | sonine | printed | sonine-nonlinear | sonine2)"
            )),
        }
    }
}

/// The steady (or HCS) state and how it was found.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SteadyState {
    pub approximation: Approximation,
    /// T1/T2.
    pub temperature_ratio: f64,
    /// chi_i = T_i / T.
    pub chi: [f64; 2],
    /// Fourth cumulants lambda_i (eq. (26) [eq:26]).
    pub lambda: [f64; 2],
    /// Sixth-degree Sonine coefficients a3_i (second Sonine only; `None` and absent from JSON otherwise).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub a3: Option<[f64; 2]>,
    /// Reduced noise xi* (eq. (15) [eq:15]); `None` for the HCS.
    pub xi_star: Option<f64>,
    /// Reduced drag omega* (eq. omega); `None` for the HCS.
    pub omega_star: Option<f64>,
    /// Steady granular temperature T in T0; `None` for the HCS (it decays by Haff's law).
    pub temperature: Option<f64>,
    /// Reduced partial cooling rates zeta_i* (eq. [zetaired]) at the state, from the approximation's closure.
    pub zeta: [f64; 2],
    /// Total reduced cooling rate zeta* = sum_i x_i chi_i zeta_i* (eq. zeta).
    pub cooling_rate: f64,
    /// The twelve Appendix coefficients at the state.
    #[serde(skip)]
    pub coefficients: Coefficients<f64>,
    pub iterations: usize,
    pub evaluations: usize,
    /// Max-norm of the (relative) residual at the solution.
    pub residual: f64,
}

/// Solve the steady state of the model (the HCS when the model has no bath).
pub fn solve(model: &Model, approximation: Approximation) -> Result<SteadyState> {
    solve_with(model, approximation, &NewtonOptions::default())
}

/// [`solve`] with explicit solver settings.
pub fn solve_with(model: &Model, approximation: Approximation, options: &NewtonOptions) -> Result<SteadyState> {
    let system = System::new(model, approximation)?;
    let start = system.maxwellian_start();
    // The Maxwellian stage (lambda = a3 = 0) has the same equations with every closure; the closures beyond the
    // first Sonine would evaluate their higher terms there for nothing, so that stage runs on the Maxwellian one.
    let maxwellian_system = match approximation {
        Approximation::SonineNonlinear | Approximation::Sonine2 => Some(System::new(model, Approximation::Maxwellian)?),
        _ => None,
    };
    let stage_system = maxwellian_system.as_ref().unwrap_or(&system);
    match system.driving {
        Some(_) => {
            // As a start for the Sonine stage the Maxwellian state need not be polished.
            let stage = if approximation == Approximation::Maxwellian {
                *options
            } else {
                NewtonOptions { tolerance: options.tolerance.max(1e-6), ..*options }
            };
            let max = newton_2(stage_system, SVector::from([start.0, start.1]), &stage);
            let max = check(max, "Newton (Maxwellian steady state)")?;
            if approximation == Approximation::Maxwellian {
                return Ok(system.state(
                    max.x[0],
                    [0.0; 2],
                    Some(max.x[1]),
                    max.iterations,
                    max.evaluations,
                    max.residual,
                ));
            }
            if approximation == Approximation::Sonine2 {
                let x0 = SVector::from([max.x[0], 0.0, 0.0, max.x[1], 0.0, 0.0]);
                let full = check(newton_6(&system, x0, options), "Newton (second-Sonine steady state)")?;
                return Ok(system.state_a3(
                    full.x[0],
                    [full.x[1], full.x[2]],
                    Some([full.x[4], full.x[5]]),
                    Some(full.x[3]),
                    max.iterations + full.iterations,
                    max.evaluations + full.evaluations,
                    full.residual,
                ));
            }
            let full = newton_4(&system, SVector::from([max.x[0], 0.0, 0.0, max.x[1]]), options);
            let full = check(full, "Newton (Sonine steady state)")?;
            Ok(system.state(
                full.x[0],
                [full.x[1], full.x[2]],
                Some(full.x[3]),
                max.iterations + full.iterations,
                max.evaluations + full.evaluations,
                full.residual,
            ))
        }
        None => {
            let max = newton_1(stage_system, SVector::from([start.0]), options);
            let max = check(max, "Newton (Maxwellian HCS)")?;
            if approximation == Approximation::Maxwellian {
                return Ok(system.state(max.x[0], [0.0; 2], None, max.iterations, max.evaluations, max.residual));
            }
            if approximation == Approximation::Sonine2 {
                // From the first-Sonine HCS (its own fallback included), then the five HCS equations.
                let first = solve_with(model, Approximation::Sonine, options)?;
                let x0 = SVector::from([first.temperature_ratio.ln(), first.lambda[0], first.lambda[1], 0.0, 0.0]);
                let full = check(newton_5(&system, x0, options), "Newton (second-Sonine HCS)")?;
                return Ok(system.state_a3(
                    full.x[0],
                    [full.x[1], full.x[2]],
                    Some([full.x[3], full.x[4]]),
                    None,
                    first.iterations + full.iterations,
                    first.evaluations + full.evaluations,
                    full.residual,
                ));
            }
            let mut full = newton_3(&system, SVector::from([max.x[0], 0.0, 0.0]), options);
            // The scan below reduces the HCS to one equation in ln(T1/T2) by solving the cumulant equations,
            // which is exact only when they are linear in lambda (not for the non-linear closure).
            if !full.converged && approximation == Approximation::SonineNonlinear {
                // Fallback for the non-linear closure: start from the paper's HCS (with its own scan), which
                // differs from this one by the O(lambda^2) terms only.
                let first = solve_with(model, Approximation::Sonine, options)?;
                let x0 = SVector::from([first.temperature_ratio.ln(), first.lambda[0], first.lambda[1]]);
                let again = newton_3(&system, x0, options);
                if !again.converged {
                    // Where the cumulants are of order one the non-linear closure's HCS branch ends in a fold
                    // (docs/beyond-sonine.md, "Where the non-linear closure has no HCS state").
                    return Err(Error::NoConvergence {
                        solver: "Newton (Sonine HCS)",
                        iterations: full.iterations + again.iterations,
                        residual: again.residual,
                        reason: format!(
                            "{}; the non-linear closure probably has no HCS root here: Newton stalls at a positive \
                             residual, as past the fold of its branch, where the linear closure gives lambda = \
                             ({:.3}, {:.3}) (the Sonine expansion has broken down; see docs/beyond-sonine.md)",
                            again.reason, first.lambda[0], first.lambda[1]
                        ),
                    });
                }
                full = NewtonReport { iterations: full.iterations + again.iterations, ..again };
            } else if !full.converged {
                // Fallback: the HCS cumulant equations are linear in lambda, so the problem reduces exactly to one
                // equation in ln(T1/T2); bracket its roots on a scan, then polish each with Newton.
                let (roots, poles) = system.hcs_brackets(max.x[0]);
                let n_roots = roots.len();
                for start in roots.into_iter().chain(poles.iter().copied().take(4)) {
                    let again = newton_3(&system, start, options);
                    full = NewtonReport { iterations: full.iterations + again.iterations, ..again };
                    if full.converged {
                        break;
                    }
                }
                if !full.converged && n_roots == 0 {
                    return Err(Error::NoConvergence {
                        solver: "Newton (Sonine HCS)",
                        iterations: full.iterations,
                        residual: full.residual,
                        reason: format!(
                            "the first-Sonine HCS equations have no root for T1/T2 in [e^-40, e^40] (the reduced \
                             equation in T1/T2 changes sign only through {} poles of lambda(T1/T2)): the Sonine \
                             approximation breaks down here",
                            poles.len()
                        ),
                    });
                }
            }
            let full = check(full, "Newton (Sonine HCS)")?;
            Ok(system.state(
                full.x[0],
                [full.x[1], full.x[2]],
                None,
                max.iterations + full.iterations,
                max.evaluations + full.evaluations,
                full.residual,
            ))
        }
    }
}

fn check<const N: usize>(r: NewtonReport<N>, solver: &'static str) -> Result<NewtonReport<N>> {
    if r.converged {
        Ok(r)
    } else {
        Err(Error::NoConvergence {
            solver,
            iterations: r.iterations,
            residual: r.residual,
            reason: r.reason.to_string(),
        })
    }
}

/// Bath exponents and omega*, the fixed inputs of the driven problem (one struct with the transient's).
pub type Driving = Drive;

/// The steady-state equations of one model, ready to be evaluated on any dual type: the fixed point of the
/// reduced kinetics ([`crate::kinetics`]), or, for [`Approximation::Printed`], the paper's printed steady
/// equations ([`printed`]).
#[derive(Debug, Clone)]
pub struct System {
    pub params: CollisionParameters,
    pub driving: Option<Driving>,
    pub approximation: Approximation,
    kinetics: Kinetics,
    bath: Option<(Bath, crate::mixture::Mixture)>,
}

/// Reduced balance quantities at one state, generic over the number type.
#[derive(Debug, Clone, Copy)]
pub struct Balance<D> {
    /// Lambda_i* of eq. (18) [eq:18], each divided by its positive scale xi*/M_i^{lambda-1} + chi_i nu_i.
    pub energy: [D; 2],
    /// The steady cumulant equations, each divided by its rate scale nu_i + gamma*/M_i^beta.
    pub cumulant: [D; 2],
    /// zeta_1* - zeta_2* over its scale (the HCS condition).
    pub hcs: D,
}

/// The paper's printed steady equations, kept to show the difference the audit makes (`proofs/`); the only
/// place where "printed" and "derived" differ.
pub mod printed {
    use num_dual::DualNum;

    use crate::kinetics::Rates;

    /// Eq. [Lambda1=0] as printed: 2 omega* xi*^{1/3}/M_i^beta - xi*/M_i^{lambda-1} + chi_i zeta_i*, the
    /// drag term without the factor chi_i of eq. (18) [eq:18].
    pub fn energy_rate<D: DualNum<Primitive = f64> + Copy>(r: &Rates<D>, i: usize) -> D {
        r.drag[i] * 2.0 - r.noise[i] + r.chi[i] * r.moments.zeta[i]
    }

    /// Eq. [lambda1] (and eq. [lambda2] by 1 <-> 2) as printed, as a residual:
    /// (zeta_i0/2 + q Sigma_ii) lambda_i + q Sigma_ij lambda_j - 2 gamma*/M_i^beta + q Sigma_i0, q = 2 theta_i^2/(d(d+2)).
    pub fn steady_cumulant<D: DualNum<Primitive = f64> + Copy>(r: &Rates<D>, i: usize) -> D {
        let j = 1 - i;
        let dd = r.dimension as f64 * (r.dimension as f64 + 2.0);
        let q = r.theta[i] * r.theta[i] * (2.0 / dd);
        let s = &r.moments.coefficients.species[i];
        (s.zeta0 * 0.5 + q * s.sigma_self) * r.lambda[i] + q * s.sigma_other * r.lambda[j] - r.drag[i] * 2.0
            + q * s.sigma0
    }
}

impl System {
    /// Set up the equations; fails for a driven scene without collisions (phi = 0).
    pub fn new(model: &Model, approximation: Approximation) -> Result<System> {
        if let (Some(b), true) = (model.bath, model.mixture.number_density <= 0.0) {
            return Err(Error::Unsupported(format!(
                "volume_fraction = 0: no collisions, so the reduced variables xi*, omega* are undefined; \
                 each species sits at its bath temperature T_i = xi_b^2 m_i^(1+beta-lambda)/(2 gamma_b) = [{:.6e}, {:.6e}]",
                b.bare_temperature(model.mixture.mass(0)),
                b.bare_temperature(model.mixture.mass(1))
            )));
        }
        let kinetics = model.kinetics(approximation.closure());
        Ok(System {
            params: kinetics.params,
            driving: kinetics.drive,
            approximation,
            kinetics,
            bath: model.bath.map(|b| (b, model.mixture.clone())),
        })
    }

    /// chi_1, chi_2 from ln(T1/T2) ([`crate::kinetics::chis`]).
    pub fn chis<D: DualNum<Primitive = f64> + Copy>(&self, ln_tau: D) -> [D; 2] {
        self.kinetics.chis(ln_tau)
    }

    /// A positive collision-frequency scale of species i at (theta_i, theta_j), used to make residuals relative.
    fn frequency<D: DualNum<Primitive = f64> + Copy>(&self, i: usize, theta: [D; 2]) -> D {
        let p = &self.params;
        let j = 1 - i;
        let own = theta[i].sqrt().recip() * (p.x[i] * p.g[i][i] * p.size_factor[i][i]);
        let cross = ((theta[i] + theta[j]) / (theta[i] * theta[j])).sqrt() * (p.x[j] * p.g[i][j] * p.size_factor[i][j]);
        (own + cross) * p.prefactor
    }

    /// All balance equations at (ln tau, lambda, ln xi*); `ln_xi` is ignored for the HCS (a3 = 0 for
    /// [`Approximation::Sonine2`]).
    pub fn balance<D: DualNum<Primitive = f64> + Copy>(&self, ln_tau: D, lambda: [D; 2], ln_xi: D) -> Balance<D> {
        self.balance_a3(ln_tau, lambda, [ln_tau * 0.0; 2], ln_xi).0
    }

    /// [`System::balance`] at sixth-degree coefficients a3, with the sixth-degree equations of the second
    /// Sonine (each divided by the same rate scale as the cumulant equation; zero-valued for the other
    /// approximations, which have no a3).
    pub fn balance_a3<D: DualNum<Primitive = f64> + Copy>(
        &self,
        ln_tau: D,
        lambda: [D; 2],
        a3: [D; 2],
        ln_xi: D,
    ) -> (Balance<D>, [D; 2]) {
        let driven = self.driving.is_some();
        let (r, six) = self.kinetics.rates_a3(ln_tau, lambda, a3, if driven { ln_xi.exp() } else { ln_xi });
        let zeta = r.moments.zeta;
        let product = self.kinetics.closure.hcs_product();
        let has_a3 = self.kinetics.closure.has_a3();
        let mut energy = [D::from(0.0); 2];
        let mut cumulant = [D::from(0.0); 2];
        let mut sixth = [D::from(0.0); 2];
        let nu = [self.frequency(0, r.theta), self.frequency(1, r.theta)];
        let hcs = (zeta[0] - zeta[1]) / (nu[0] + nu[1]);
        for i in 0..2 {
            if driven {
                let scale = r.noise[i] + r.chi[i] * nu[i];
                let (e, c) = match self.approximation {
                    Approximation::Printed => (printed::energy_rate(&r, i), printed::steady_cumulant(&r, i)),
                    // The fixed point of eqs. (18) [eq:18], (28) [eq:28]: Lambda_i* = 0 and eq. (28) [eq:28] on it.
                    _ => (r.energy_rate(i), r.steady_cumulant(i)),
                };
                energy[i] = e / scale;
                // Scale of the cumulant equation: its collisional and drag rates.
                cumulant[i] = c / (nu[i] + r.drag[i]);
                if has_a3 {
                    sixth[i] = six.steady_sixth(&r, i) / (nu[i] + r.drag[i]);
                }
            } else {
                // The HCS: eq. (28) [eq:28] without the bath, the product as the closure's order asks
                // (linearised for the linear closures).
                cumulant[i] = six.hcs_cumulant(&r, i, product) / nu[i];
                if has_a3 {
                    sixth[i] = six.hcs_sixth(&r, i, product) / nu[i];
                }
            }
        }
        (Balance { energy, cumulant, hcs }, sixth)
    }

    /// lambda(ln tau) from the HCS cumulant equations, which are linear in lambda, and the HCS residual there.
    fn hcs_profile(&self, ln_tau: f64) -> Option<(f64, [f64; 2])> {
        let b0 = self.balance(ln_tau, [0.0; 2], 0.0);
        let b1 = self.balance(ln_tau, [1.0, 0.0], 0.0);
        let b2 = self.balance(ln_tau, [0.0, 1.0], 0.0);
        let a = nalgebra::Matrix2::new(
            b1.cumulant[0] - b0.cumulant[0],
            b2.cumulant[0] - b0.cumulant[0],
            b1.cumulant[1] - b0.cumulant[1],
            b2.cumulant[1] - b0.cumulant[1],
        );
        let l = a.lu().solve(&nalgebra::Vector2::new(-b0.cumulant[0], -b0.cumulant[1]))?;
        let lambda = [l[0], l[1]];
        let h = self.balance(ln_tau, lambda, 0.0).hcs;
        (h.is_finite() && lambda.iter().all(|v| v.is_finite())).then_some((h, lambda))
    }

    /// Scan ln(T1/T2) in [-40, 40] for sign changes of the reduced HCS equation and bisect each, nearest to the
    /// Maxwellian root `ln_tau_max` first. Returns (roots, poles): a sign change through a pole of lambda(tau) is
    /// not a root, but Newton may still find a root pair next to it that the scan stepped over.
    fn hcs_brackets(&self, ln_tau_max: f64) -> (Vec<SVector<f64, 3>>, Vec<SVector<f64, 3>>) {
        let grid: Vec<(f64, f64)> =
            (-160..=160).filter_map(|k| self.hcs_profile(k as f64 * 0.25).map(|(h, _)| (k as f64 * 0.25, h))).collect();
        let mut brackets: Vec<(f64, f64, f64)> =
            grid.windows(2).filter(|w| w[0].1.signum() != w[1].1.signum()).map(|w| (w[0].0, w[1].0, w[0].1)).collect();
        brackets.sort_by(|a, b| (a.0 - ln_tau_max).abs().total_cmp(&(b.0 - ln_tau_max).abs()));
        let (mut roots, mut poles) = (Vec::new(), Vec::new());
        for (mut lo, mut hi, mut f_lo) in brackets {
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                match self.hcs_profile(mid) {
                    Some((f, _)) if f.signum() == f_lo.signum() => {
                        lo = mid;
                        f_lo = f;
                    }
                    Some(_) => hi = mid,
                    None => break,
                }
                if hi - lo < 1e-15 * (1.0 + lo.abs()) {
                    break;
                }
            }
            let ln_tau = 0.5 * (lo + hi);
            match self.hcs_profile(ln_tau) {
                Some((h, lambda)) if h.abs() < 1e-9 => roots.push(SVector::from([ln_tau, lambda[0], lambda[1]])),
                Some((_, lambda)) => poles.push(SVector::from([ln_tau, lambda[0], lambda[1]])),
                None => {}
            }
        }
        (roots, poles)
    }

    /// Maxwellian start: tau = 1 and xi* from Lambda* = 0 at chi = 1, lambda = 0 (a cubic in xi*^{1/3}).
    /// Returns (ln tau, ln xi*) (ln xi* = 0 for the HCS).
    pub fn maxwellian_start(&self) -> (f64, f64) {
        let Some(dr) = self.driving else { return (0.0, 0.0) };
        let p = &self.params;
        let c = closed::at_theta(p, [p.big_m[0], p.big_m[1]]);
        // sum_i x_i (2 omega* u / M_i^beta - u^3 / M_i^{lambda-1} + zeta_i0) = a u - b u^3 + c0 = 0.
        let a: f64 = (0..2).map(|i| p.x[i] * 2.0 * dr.omega_star / p.big_m[i].powf(dr.beta)).sum();
        let b: f64 = (0..2).map(|i| p.x[i] / p.big_m[i].powf(dr.lambda - 1.0)).sum();
        let c0: f64 = (0..2).map(|i| p.x[i] * c.species[i].zeta0).sum::<f64>().max(0.0);
        // f(u) = a u - b u^3 + c0 is concave for u > 0 and decreasing beyond sqrt(a/(3b)): Newton from the right.
        let mut u = 2.0 * (a / b).sqrt().max((c0 / b).cbrt()).max(1e-300);
        for _ in 0..200 {
            let f = a * u - b * u.powi(3) + c0;
            let df = a - 3.0 * b * u * u;
            let next = u - f / df;
            if !(next.is_finite() && next > 0.0) || (next - u).abs() <= 1e-15 * u {
                break;
            }
            u = next;
        }
        (0.0, 3.0 * u.ln())
    }

    /// Assemble the reported state.
    fn state(
        &self,
        ln_tau: f64,
        lambda: [f64; 2],
        ln_xi: Option<f64>,
        iterations: usize,
        evaluations: usize,
        residual: f64,
    ) -> SteadyState {
        self.state_a3(ln_tau, lambda, None, ln_xi, iterations, evaluations, residual)
    }

    /// Assemble the reported state, with the a3_i of the second Sonine.
    #[allow(clippy::too_many_arguments)]
    fn state_a3(
        &self,
        ln_tau: f64,
        lambda: [f64; 2],
        a3: Option<[f64; 2]>,
        ln_xi: Option<f64>,
        iterations: usize,
        evaluations: usize,
        residual: f64,
    ) -> SteadyState {
        let chi = self.chis(ln_tau);
        let c = closed::at_chi1(&self.params, chi[0]);
        let zeta = match self.approximation {
            // As before the closures beyond first Sonine: the linear forms at chi_1 (eq. (31) [eq:31]).
            Approximation::Maxwellian | Approximation::Sonine | Approximation::Printed => {
                [c.zeta(0, lambda), c.zeta(1, lambda)]
            }
            _ => self.kinetics.rates_a3(ln_tau, lambda, a3.unwrap_or([0.0; 2]), 1.0).0.moments.zeta,
        };
        let xi_star = ln_xi.map(f64::exp);
        let temperature = match (&self.bath, xi_star) {
            (Some((b, m)), Some(xi)) => Some(b.temperature(m, xi)),
            _ => None,
        };
        SteadyState {
            approximation: self.approximation,
            temperature_ratio: ln_tau.exp(),
            chi,
            lambda,
            a3,
            xi_star,
            omega_star: self.driving.map(|d| d.omega_star),
            temperature,
            zeta,
            cooling_rate: self.params.x[0] * chi[0] * zeta[0] + self.params.x[1] * chi[1] * zeta[1],
            coefficients: c,
            iterations,
            evaluations,
            residual,
        }
    }
}

type Jac<const N: usize> = Option<(SVector<f64, N>, nalgebra::SMatrix<f64, N, N>)>;

fn newton_1(s: &System, x0: SVector<f64, 1>, o: &NewtonOptions) -> NewtonReport<1> {
    let eval = |x: &SVector<f64, 1>| -> Jac<1> {
        Some(jacobian(|v| SVector::from([s.balance(v[0], [v[0] * 0.0; 2], v[0] * 0.0).hcs]), x))
    };
    newton::solve(eval, x0, o)
}

fn newton_3(s: &System, x0: SVector<f64, 3>, o: &NewtonOptions) -> NewtonReport<3> {
    let eval = |x: &SVector<f64, 3>| -> Jac<3> {
        Some(jacobian(
            |v| {
                let b = s.balance(v[0], [v[1], v[2]], v[0] * 0.0);
                SVector::from([b.hcs, b.cumulant[0], b.cumulant[1]])
            },
            x,
        ))
    };
    newton::solve(eval, x0, o)
}

fn newton_2(s: &System, x0: SVector<f64, 2>, o: &NewtonOptions) -> NewtonReport<2> {
    let eval = |x: &SVector<f64, 2>| -> Jac<2> {
        Some(jacobian(
            |v| {
                let b = s.balance(v[0], [v[0] * 0.0; 2], v[1]);
                SVector::from(b.energy)
            },
            x,
        ))
    };
    newton::solve(eval, x0, o)
}

fn newton_4(s: &System, x0: SVector<f64, 4>, o: &NewtonOptions) -> NewtonReport<4> {
    let eval = |x: &SVector<f64, 4>| -> Jac<4> {
        Some(jacobian(
            |v| {
                let b = s.balance(v[0], [v[1], v[2]], v[3]);
                SVector::from([b.energy[0], b.energy[1], b.cumulant[0], b.cumulant[1]])
            },
            x,
        ))
    };
    newton::solve(eval, x0, o)
}

fn newton_5(s: &System, x0: SVector<f64, 5>, o: &NewtonOptions) -> NewtonReport<5> {
    let eval = |x: &SVector<f64, 5>| -> Jac<5> {
        Some(jacobian(
            |v| {
                let (b, six) = s.balance_a3(v[0], [v[1], v[2]], [v[3], v[4]], v[0] * 0.0);
                SVector::from([b.hcs, b.cumulant[0], b.cumulant[1], six[0], six[1]])
            },
            x,
        ))
    };
    newton::solve(eval, x0, o)
}

/// The driven second-Sonine system, x = (ln tau, lambda_1, lambda_2, ln xi*, a3_1, a3_2).
fn newton_6(s: &System, x0: SVector<f64, 6>, o: &NewtonOptions) -> NewtonReport<6> {
    let eval = |x: &SVector<f64, 6>| -> Jac<6> {
        Some(jacobian(
            |v| {
                let (b, six) = s.balance_a3(v[0], [v[1], v[2]], [v[4], v[5]], v[3]);
                SVector::from([b.energy[0], b.energy[1], b.cumulant[0], b.cumulant[1], six[0], six[1]])
            },
            x,
        ))
    };
    newton::solve(eval, x0, o)
}
