//! Checks of the statements of Sec. IV about how the simulations were set up.

use super::bath_checks::judge;
use super::toolkit::relative;
use super::{Finding, Verdict};
use crate::bath::Bath;
use crate::mixture::{Composition, Mixture, Species};
use crate::model::Model;
use crate::pair_correlation::ContactModel;
use crate::scene::Scene;
use crate::steady::{self, Approximation};

/// Exponents of (mass, length, temperature) of a quantity.
type Units = [f64; 3];

fn times(a: Units, b: Units) -> Units {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn power(a: Units, p: f64) -> Units {
    [a[0] * p, a[1] * p, a[2] * p]
}

/// Eq. (35) [eq:35]: xi_b^2 = 0.2 m0^2/sigma0 (T0/m0)^{3/2} and gamma_b = 0.1 m0/sigma0 (T0/m0)^{1/2} carry the units that
/// eq. (10) [eq:10] requires for beta = 1, lambda = 2: gamma_b/m^beta is a rate and xi_b^2/m^lambda a velocity diffusion
/// coefficient (velocity^2 / time).
pub fn bath_units() -> Finding {
    let mass: Units = [1.0, 0.0, 0.0];
    let temperature: Units = [0.0, 0.0, 1.0];
    let length: Units = [0.0, 1.0, 0.0];
    let velocity = power(times(temperature, power(mass, -1.0)), 0.5);
    let time = times(length, power(velocity, -1.0));
    let xi_b2 = times(times(power(mass, 2.0), power(length, -1.0)), power(times(temperature, power(mass, -1.0)), 1.5));
    let gamma_b = times(times(mass, power(length, -1.0)), power(times(temperature, power(mass, -1.0)), 0.5));
    let drift = times(gamma_b, power(mass, -1.0)); // beta = 1
    let diffusion = times(xi_b2, power(mass, -2.0)); // lambda = 2
    let rate = power(time, -1.0);
    let velocity_diffusion = times(power(velocity, 2.0), rate);
    let ok = (0..3).all(|k| (drift[k] - rate[k]).abs() < 1e-15 && (diffusion[k] - velocity_diffusion[k]).abs() < 1e-15);
    judge(
        ok,
        false,
        format!(
            "unit exponents (m, sigma, T): gamma_b/m = {drift:?} vs 1/time {rate:?}; xi_b^2/m^2 = {diffusion:?} vs v^2/time {velocity_diffusion:?}"
        ),
    )
}

/// Sec. IV.A: "the unit of time t0 is t0 = sqrt(m0/(2 T0)) sigma0". A definition of the unit: no other statement
/// of the paper constrains it, so nothing can be computed to check it. The toolkit adopts it (code time unit
/// sigma0 sqrt(m0/T0), t/t0 = sqrt(2) t_code, `transient::T0_PER_CODE_TIME`).
pub fn time_unit() -> Finding {
    Finding {
        verdict: Verdict::Unverifiable,
        detail: "a definition of the time unit, constrained by no other statement of the paper; adopted as t/t0 = \
                 sqrt(2) t_code (code unit sigma0 sqrt(m0/T0))"
            .to_string(),
    }
}

/// Sec. IV.A says w is uniform on (-1, 1); Sec. II requires unit variance. The uniform law on (-1, 1) has variance
/// 1/3: taken literally the noise is xi_b^2/3, and the stated initial xi* ~= 0.1 of Fig. 1 fits unit variance only.
pub fn noise_distribution() -> Finding {
    let n = 100_000;
    let variance: f64 = (0..n).map(|k| (-1.0 + (k as f64 + 0.5) * 2.0 / n as f64).powi(2)).sum::<f64>() / n as f64;
    let model = Scene::default_scene().to_model().unwrap();
    let b = model.bath.unwrap();
    let literal = Bath { xi_b2: b.xi_b2 * variance, ..b };
    let xi_unit = b.xi_star(&model.mixture, 1.0);
    let xi_literal = literal.xi_star(&model.mixture, 1.0);
    let steady_unit = steady::solve(&model, Approximation::Sonine).ok().and_then(|s| s.temperature).unwrap_or(f64::NAN);
    let steady_literal = steady::solve(&Model { bath: Some(literal), ..model.clone() }, Approximation::Sonine)
        .ok()
        .and_then(|s| s.temperature)
        .unwrap_or(f64::NAN);
    let unit_variance = (variance - 1.0).abs() < 1e-6;
    judge(
        unit_variance,
        false,
        format!(
            "Var(w) of U(-1, 1) = {variance:.6} (not 1): xi*(T0) = {xi_literal:.4} taken literally vs {xi_unit:.4} with unit \
             variance (the text says ~0.1); steady T/T0 = {steady_literal:.4} vs {steady_unit:.4}"
        ),
    )
}

fn case_model(sigma: f64, phi: f64) -> Model {
    let mixture = Mixture::new(
        3,
        [Species { mass: 4.0, diameter: sigma }, Species { mass: 1.0, diameter: sigma }],
        Composition::VolumeShare([0.5, 0.5]),
        phi,
        [[0.9; 2]; 2],
    );
    Model::new(mixture, ContactModel::Bmcsl, Some(Bath::PAPER_MD)).unwrap()
}

/// Sec. IV.C: "once the driven parameters are fixed, the parameter space is reduced to five dimensionless
/// quantities {m1/m2, sigma1/sigma2, phi1/phi2, phi, alpha}". With the dimensional bath of eq. (35) [eq:35] fixed, omega*
/// depends on (n sigma12^{d-1})^{-2/3}, i.e. on sigma/sigma0 at fixed phi: a sixth parameter.
pub fn parameter_space() -> Finding {
    let ratio = |sigma: f64| {
        steady::solve(&case_model(sigma, 0.1), Approximation::Sonine).map(|s| s.temperature_ratio).unwrap_or(f64::NAN)
    };
    let (a, b) = (ratio(0.01), ratio(0.05));
    let omega = |sigma: f64| Bath::PAPER_MD.omega_star(&case_model(sigma, 0.1).mixture);
    let five_suffice = relative(a, b) < 1e-6;
    judge(
        five_suffice,
        relative(a, b) > 1e-4,
        format!(
            "m1/m2 = 4, sigma1 = sigma2, phi1 = phi2, phi = 0.1, alpha = 0.9: T1/T2 = {a:.6} at sigma = 0.01 sigma0 \
             (omega* = {:.4}) vs {b:.6} at sigma = 0.05 sigma0 (omega* = {:.4}); the sixth parameter is sigma/sigma0",
            omega(0.01),
            omega(0.05)
        ),
    )
}

/// Sec. IV.A ("the initial state is ... Gaussian velocity distributions with temperature T0") against Sec. IV.B
/// (Fig. 1 starts from lambda_i ~= 0.3): a Gaussian has lambda_i = 0 by eq. (26) [eq:26].
pub fn initial_state() -> Finding {
    let s = super::toolkit::Sonine { d: 3, theta: 1.0, lambda: 0.0 };
    let df = 3.0;
    let lambda = 2.0 * (4.0 / (df * (df + 2.0)) * s.moment(4) - 1.0);
    judge(
        (lambda - 0.3).abs() < 0.05,
        false,
        format!(
            "a Gaussian start has lambda = {lambda:.2e} by eq. (26), not the ~0.3 of Fig. 1: the Fig. 1 runs cannot have started Gaussian"
        ),
    )
}

/// Sec. IV.A: "Delta t has been selected in all cases to ensure that it is the smallest time scale in the problem
/// and fulfils the inequalities of Sec. II" (Delta t << tau_i^(gamma) = m_i^beta/gamma_b, v_i^(xi) << sqrt(2T/m_i)).
/// The paper never gives Delta t, so the claim cannot be checked; the detail reports the bounds the inequalities
/// put on Delta t at the Fig. 1 steady state, in t0.
pub fn time_step_conditions() -> Finding {
    let model = Scene::default_scene().to_model().unwrap();
    let s = steady::solve(&model, Approximation::Sonine).unwrap();
    let b = model.bath.unwrap();
    let m = &model.mixture;
    let t = s.temperature.unwrap();
    // Code time sigma0 sqrt(m0/T0) = sqrt(2) t0.
    let in_t0 = std::f64::consts::SQRT_2;
    // The collision time scale 1/(n sigma12^{d-1} v0) of the reduced equations.
    let collision_time = in_t0 / (m.collision_density() * crate::bath::thermal_speed(m, t));
    let mut bounds = Vec::new();
    for i in 0..2 {
        let tau_gamma = m.mass(i).powf(b.beta) / b.gamma_b * in_t0;
        // v_i^(xi) = (xi_b^2 Delta t/m_i^lambda)^{1/2} << sqrt(2 T_i/m_i)  <=>  Delta t << 2 T_i m_i^{lambda-1}/xi_b^2.
        let noise_time = 2.0 * s.chi[i] * t * m.mass(i).powf(b.lambda - 1.0) / b.xi_b2 * in_t0;
        bounds.push((tau_gamma, noise_time));
    }
    Finding {
        verdict: Verdict::Unverifiable,
        detail: format!(
            "the paper gives no value of Delta t; at the Fig. 1 steady state the inequalities require Delta t << \
             tau_gamma = [{:.3e}, {:.3e}] t0 and Delta t << 2 T_i m_i^(lambda-1)/xi_b^2 = [{:.3e}, {:.3e}] t0; the \
             collision time is {collision_time:.3e} t0",
            bounds[0].0, bounds[1].0, bounds[0].1, bounds[1].1
        ),
    }
}

/// Sec. IV.A: "N = 20^3 inelastic hard spheres ... inside a box of size L ... periodic boundary conditions". The
/// paper states neither L nor a criterion it should meet, so there is nothing to check: L follows from N and
/// the density, L = (N/n)^{1/3}, reported for the Fig. 1 mixture.
pub fn simulation_box() -> Finding {
    let model = Scene::default_scene().to_model().unwrap();
    let m = &model.mixture;
    let n_particles = 8000.0;
    let side = (n_particles / m.number_density).cbrt();
    let g = model.contact[0][1];
    let mean_free_path =
        1.0 / (std::f64::consts::SQRT_2 * std::f64::consts::PI * m.number_density * m.sigma(0, 1).powi(2) * g);
    Finding {
        verdict: Verdict::Unverifiable,
        detail: format!(
            "the paper gives no L and no criterion for it; for the Fig. 1 mixture L = (N/n)^(1/3) = {side:.4} sigma0 = \
             {:.1} sigma = {:.2} mean free paths",
            side / m.sigma(0, 1),
            side / mean_free_path
        ),
    }
}

/// Fig. 5 caption (case III): T1/T2, lambda_1, lambda_2 "as a function of the composition phi1/phi2 for
/// m1/m2 = sigma1/sigma2 = 1" with a common alpha, while Sec. IV.C says its trends "are quite similar to those of
/// Figs. 3 and 4". With equal masses, sizes and restitution the two species are one gas: the kinetic equation is
/// symmetric under relabelling, so T1/T2 = 1 and lambda_1 = lambda_2 at every composition. The check solves the
/// steady state at phi1/phi2 = 1/4, 1, 4 (phi = 0.1, alpha = 0.8 and 0.9) and measures how far it is from flat.
pub fn fig5_case_iii() -> Finding {
    let mut worst: f64 = 0.0;
    let mut detail = Vec::new();
    for alpha in [0.8, 0.9] {
        for share in [0.2, 0.5, 0.8] {
            let mixture = Mixture::new(
                3,
                [Species { mass: 1.0, diameter: 0.01 }, Species { mass: 1.0, diameter: 0.01 }],
                Composition::VolumeShare([share, 1.0 - share]),
                0.1,
                [[alpha; 2]; 2],
            );
            let model = Model::new(mixture, ContactModel::Bmcsl, Some(Bath::PAPER_MD)).unwrap();
            let Ok(s) = steady::solve(&model, Approximation::Sonine) else {
                return Finding { verdict: Verdict::Unverifiable, detail: "steady solve failed".into() };
            };
            worst = worst.max((s.temperature_ratio - 1.0).abs()).max((s.lambda[0] - s.lambda[1]).abs());
            if share == 0.2 {
                detail.push(format!(
                    "alpha = {alpha}: T1/T2 = {:.15}, lambda = ({:.6}, {:.6})",
                    s.temperature_ratio, s.lambda[0], s.lambda[1]
                ));
            }
        }
    }
    // Flat to rounding: the caption's parameters cannot show any dependence on composition.
    let flat = worst < 1e-12;
    Finding {
        verdict: if flat { Verdict::Inconsistent } else { Verdict::Verified },
        detail: format!(
            "m1/m2 = sigma1/sigma2 = 1, common alpha, phi1/phi2 = 1/4, 1, 4 at phi = 0.1: max |T1/T2 - 1|, |lambda_1 - lambda_2| = {worst:.1e} \
             (identical species); {}; the curves of Fig. 5 as captioned are flat, not 'similar to Figs. 3 and 4'",
            detail.join("; ")
        ),
    }
}
