//! Checks of the statements of Sec. IV about how the simulations were set up.

use super::Finding;
use super::bath_checks::judge;
use super::toolkit::relative;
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

/// Eq. (35): xi_b^2 = 0.2 m0^2/sigma0 (T0/m0)^{3/2} and gamma_b = 0.1 m0/sigma0 (T0/m0)^{1/2} carry the units that
/// eq. (10) requires for beta = 1, lambda = 2: gamma_b/m^beta is a rate and xi_b^2/m^lambda a velocity diffusion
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

/// Sec. IV.A: the time unit t0 = sqrt(m0/(2 T0)) sigma0 is sigma0 over the thermal speed v0 = sqrt(2 T0/m0).
pub fn time_unit() -> Finding {
    let t0 = (1.0f64 / 2.0).sqrt();
    let v0 = (2.0f64 * 1.0 / 1.0).sqrt();
    judge(
        relative(t0, 1.0 / v0) < 1e-15,
        false,
        format!("t0 = {t0:.12} sigma0 sqrt(m0/T0) = sigma0 / v0 with v0 = {v0:.12}"),
    )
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
/// quantities {m1/m2, sigma1/sigma2, phi1/phi2, phi, alpha}". With the dimensional bath of eq. (35) fixed, omega*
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
/// (Fig. 1 starts from lambda_i ~= 0.3): a Gaussian has lambda_i = 0 by eq. (26).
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

/// Sec. IV.A: Delta t is the smallest time scale and satisfies Delta t << tau_i^(gamma) = m_i^beta/gamma_b and
/// v_i^(xi) << sqrt(2T/m_i) (Sec. II). At the Fig. 1 steady state both hold for Delta t = 1e-3 t0.
pub fn time_step_conditions() -> Finding {
    let model = Scene::default_scene().to_model().unwrap();
    let s = steady::solve(&model, Approximation::Sonine).unwrap();
    let b = model.bath.unwrap();
    let m = &model.mixture;
    let t = s.temperature.unwrap();
    // Mean collision time of species i: 1/(zeta-free collision frequency) ~ 1/(n sigma^2 v0) (order of magnitude).
    let collision_time = 1.0 / (m.collision_density() * crate::bath::thermal_speed(m, t));
    let dt_code = 1e-3 / std::f64::consts::SQRT_2; // 1e-3 t0 in code time units
    let mut ratios = Vec::new();
    for i in 0..2 {
        let tau_gamma = m.mass(i).powf(b.beta) / b.gamma_b;
        let v_xi = (b.xi_b2 / m.mass(i).powf(b.lambda) * dt_code).sqrt();
        let thermal = (2.0 * s.chi[i] * t / m.mass(i)).sqrt();
        ratios.push((dt_code / tau_gamma, v_xi / thermal));
    }
    let ok = ratios.iter().all(|(a, b)| *a < 1e-2 && *b < 1e-1) && dt_code / collision_time < 1e-2;
    judge(
        ok,
        false,
        format!(
            "Fig. 1 steady state, Delta t = 1e-3 t0: Delta t/tau_gamma = [{:.1e}, {:.1e}], v_xi/v_thermal = [{:.1e}, {:.1e}], \
             Delta t/collision time = {:.1e}",
            ratios[0].0,
            ratios[1].0,
            ratios[0].1,
            ratios[1].1,
            dt_code / collision_time
        ),
    )
}

/// Sec. IV.A: N = 20^3 spheres in a periodic box: for the Fig. 1 mixture the box is large against the diameter and
/// spans several mean free paths.
pub fn simulation_box() -> Finding {
    let model = Scene::default_scene().to_model().unwrap();
    let m = &model.mixture;
    let n_particles = 8000.0;
    let side = (n_particles / m.number_density).cbrt();
    let g = model.contact[0][1];
    let mean_free_path =
        1.0 / (std::f64::consts::SQRT_2 * std::f64::consts::PI * m.number_density * m.sigma(0, 1).powi(2) * g);
    judge(
        side / m.sigma(0, 1) > 20.0 && side / mean_free_path > 1.0,
        false,
        format!(
            "L = {side:.4} sigma0 = {:.1} sigma = {:.2} mean free paths",
            side / m.sigma(0, 1),
            side / mean_free_path
        ),
    )
}
