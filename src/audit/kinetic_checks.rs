//! Checks of Sec. III: balance equations, scaling, reduced equations (16)-(29), steady equations, contact values.
//!
//! The reduced equations (15), (18), (21), (28) and (omega) are checked on the lines the solvers run: the rates of
//! `kinetics` (the steady solver's fixed point and the transient solver's time map), evaluated with arbitrary
//! collision integrals and compared with the physical moment equations of eq. (11) [eq:11].

use num_dual::{Dual64, DualNum, first_derivative};

use super::Finding;
use super::bath_checks::judge;
use super::toolkit::{Sonine, Stream, radial_integral, relative};
use crate::bath::{Bath, thermal_speed};
use crate::kinetics::{self, Drive, FirstSonineLinear, Rates};
use crate::mixture::{Composition, Mixture, Species, appendix_prefactor};
use crate::model::Model;
use crate::pair_correlation::{self, ContactModel};
use crate::steady::{self, Approximation};

/// A random binary mixture with a bath.
fn random_model(rng: &mut Stream, d: usize) -> Model {
    let species = [
        Species { mass: rng.uniform(0.2, 5.0), diameter: rng.uniform(0.5, 2.0) },
        Species { mass: rng.uniform(0.2, 5.0), diameter: rng.uniform(0.5, 2.0) },
    ];
    let x1 = rng.uniform(0.1, 0.9);
    let a = [[rng.uniform(0.5, 1.0), 0.8], [0.8, rng.uniform(0.5, 1.0)]];
    let mixture = Mixture::new(d, species, Composition::MoleFraction([x1, 1.0 - x1]), 0.05, a);
    let bath = Bath {
        gamma_b: rng.uniform(0.05, 1.0),
        xi_b2: rng.uniform(0.05, 1.0),
        beta: rng.uniform(0.0, 2.0),
        lambda: rng.uniform(0.0, 3.0),
    };
    Model::new(mixture, ContactModel::Dilute, Some(bath)).expect("valid random model")
}

/// A random physical state: partial temperatures, and collision rates zeta_i (any values: the balance
/// equations hold for any collision integrals).
struct State {
    t: [f64; 2],
    zeta: [f64; 2],
}

fn random_state(rng: &mut Stream) -> State {
    State { t: [rng.uniform(0.2, 3.0), rng.uniform(0.2, 3.0)], zeta: [rng.uniform(-0.5, 2.0), rng.uniform(-0.5, 2.0)] }
}

/// Eq. [balancei]: dT_i/dt = -2 T_i gamma_b/m_i^beta + xi_b^2/m_i^{lambda-1} - zeta_i T_i, from the v^2 moment of
/// eq. (11) [eq:11] with the identities (29.1)-(29.2) at p = 1 (checked numerically on Sonine distributions).
pub fn partial_temperature_balance() -> Finding {
    let mut worst = 0.0f64;
    for d in 2..=5 {
        for (theta, lambda) in [(0.7, 0.2), (2.0, -0.1)] {
            let s = Sonine { d, theta, lambda };
            let df = d as f64;
            let v2 = s.moment(2);
            // int c^2 div(c phi) = int c^2 (d phi + c phi') and int c^2 lap phi = int c^2 (phi'' + (d-1) phi'/c).
            let drift = radial_integral(d, s.r_max(), |c| c * c * (df * s.value(c) + c * s.derivative(c)));
            let diffusion = radial_integral(d, s.r_max(), |c| {
                c * c * (s.second_derivative(c) + if c > 0.0 { (df - 1.0) * s.derivative(c) / c } else { 0.0 })
            });
            worst = worst.max(relative(drift, -2.0 * v2)).max(relative(diffusion, 2.0 * df));
        }
    }
    judge(
        worst < 1e-9,
        false,
        format!(
            "int v^2 div(v f) = -2 n<v^2> and int v^2 lap f = 2 d n on Sonine f, d = 2..5: max relative error {worst:.1e}"
        ),
    )
}

/// Eqs. [balance], [zeta]: the sum x_1 (balancei)_1 + x_2 (balancei)_2 is eq. [balance] with zeta from eq. [zeta].
pub fn temperature_balance() -> Finding {
    let mut rng = Stream::new(11);
    let mut worst = 0.0f64;
    for _ in 0..100 {
        let model = random_model(&mut rng, 3);
        let (m, b) = (&model.mixture, model.bath.unwrap());
        let s = random_state(&mut rng);
        let x = m.mole_fraction;
        let dti = |i: usize| {
            -2.0 * s.t[i] * b.gamma_b / m.mass(i).powf(b.beta) + b.xi_b2 / m.mass(i).powf(b.lambda - 1.0)
                - s.zeta[i] * s.t[i]
        };
        let lhs = x[0] * dti(0) + x[1] * dti(1);
        let temperature = x[0] * s.t[0] + x[1] * s.t[1];
        let zeta = (x[0] * s.t[0] * s.zeta[0] + x[1] * s.t[1] * s.zeta[1]) / temperature;
        let n = m.number_density;
        let rho = [m.mass(0) * m.partial_density(0), m.mass(1) * m.partial_density(1)];
        let rhs = -2.0 * b.gamma_b * (0..2).map(|i| x[i] * s.t[i] / m.mass(i).powf(b.beta)).sum::<f64>()
            + b.xi_b2 / n * (0..2).map(|i| rho[i] / m.mass(i).powf(b.lambda)).sum::<f64>()
            - zeta * temperature;
        worst = worst.max((lhs - rhs).abs() / (lhs.abs() + 1.0));
    }
    judge(worst < 1e-13, false, format!("100 random states: max |sum_i x_i dT_i/dt - eq. (balance)| = {worst:.1e}"))
}

/// The core's rates (`kinetics::Rates`) at a physical state with arbitrary collision moments: chi_i = T_i/T,
/// theta_i, xi*(T), the drag and noise rates of `kinetics::Drive`, and zeta_i*, Sigma_i as given (reduced by
/// n sigma12^{d-1} v0). The Appendix coefficients are unused by these rates and left zero.
fn core_rates(model: &Model, t_i: [f64; 2], lambda: [f64; 2], zeta_star: [f64; 2], sigma: [f64; 2]) -> Rates<f64> {
    let m = &model.mixture;
    let drive = Drive::new(model.bath.as_ref().expect("driven model"), m);
    let x = m.mole_fraction;
    let temperature = x[0] * t_i[0] + x[1] * t_i[1];
    let chi = [t_i[0] / temperature, t_i[1] / temperature];
    let big_m = [m.reduced_mass_ratio(0), m.reduced_mass_ratio(1)];
    let (drag, noise) = drive.rates(drive.xi_star_at(temperature.ln()));
    Rates {
        dimension: m.dimension,
        x,
        chi,
        theta: kinetics::thetas(big_m, chi),
        lambda,
        moments: kinetics::ClosureMoments { zeta: zeta_star, sigma, coefficients: Default::default() },
        drag,
        noise,
    }
}

/// Reduced rates at a physical state: chi_i, xi*, Lambda_i* (eq. (18) [eq:18]) from the core, and the clock n sigma12^{d-1} v0.
struct Reduced {
    chi: [f64; 2],
    xi: f64,
    lambda_i: [f64; 2],
    big_lambda: f64,
    rate: f64,
    /// The core's time map (d ln T/d tau, d ln(T1/T2)/d tau, ...) at the state (the lambda rates at lambda = 0, Sigma = 0).
    map: [f64; 4],
}

fn reduced(model: &Model, s: &State) -> Reduced {
    let m = &model.mixture;
    let x = m.mole_fraction;
    let temperature = x[0] * s.t[0] + x[1] * s.t[1];
    let rate = m.collision_density() * thermal_speed(m, temperature); // n sigma12^{d-1} v0
    let r = core_rates(model, s.t, [0.0; 2], [s.zeta[0] / rate, s.zeta[1] / rate], [0.0; 2]);
    let xi = model.bath.unwrap().xi_star(m, temperature);
    let lambda_i = [r.energy_rate(0), r.energy_rate(1)];
    Reduced { chi: r.chi, xi, lambda_i, big_lambda: x[0] * lambda_i[0] + x[1] * lambda_i[1], rate, map: r.time_map() }
}

/// Eq. (18) [eq:18]: d ln T_i / dt = -n sigma12^{d-1} v0 Lambda_i*/chi_i, with eq. [balancei] as the physical input; the
/// core's Lambda_i* (`kinetics::energy_rate`) and the first component of its time map, d ln T/d tau = -Lambda*.
pub fn reduced_partial_rates() -> Finding {
    let mut rng = Stream::new(18);
    let mut worst = 0.0f64;
    let mut worst_map = 0.0f64;
    for d in [2, 3, 4] {
        for _ in 0..50 {
            let model = random_model(&mut rng, d);
            let (m, b) = (&model.mixture, model.bath.unwrap());
            let s = random_state(&mut rng);
            let r = reduced(&model, &s);
            let x = m.mole_fraction;
            let mut dlnt = 0.0;
            for (i, x_i) in x.iter().enumerate() {
                let dti = -2.0 * s.t[i] * b.gamma_b / m.mass(i).powf(b.beta) + b.xi_b2 / m.mass(i).powf(b.lambda - 1.0)
                    - s.zeta[i] * s.t[i];
                dlnt += x_i * dti;
                let predicted = -r.rate * r.lambda_i[i] / r.chi[i];
                worst = worst.max((dti / s.t[i] - predicted).abs() / (predicted.abs() + 1e-3));
            }
            let temperature = x[0] * s.t[0] + x[1] * s.t[1];
            let physical = dlnt / temperature / r.rate;
            worst_map = worst_map.max((physical - r.map[0]).abs() / (physical.abs() + 1e-3));
        }
    }
    judge(
        worst < 1e-12 && worst_map < 1e-12,
        false,
        format!(
            "150 random states, d = 2..4: max relative error {worst:.1e}; the time map's d ln T/d tau = -Lambda* vs eq. \
             (balance): {worst_map:.1e}"
        ),
    )
}

/// Eq. (21) [eq:21]: (3/2) Lambda* xi* d chi_i / d xi* = chi_i Lambda* - Lambda_i*, from eq. [balancei] and xi* ~ T^{-3/2}.
pub fn chi_evolution() -> Finding {
    let mut rng = Stream::new(21);
    let mut worst = 0.0f64;
    let mut worst_map = 0.0f64;
    for _ in 0..100 {
        let model = random_model(&mut rng, 3);
        let (m, b) = (&model.mixture, model.bath.unwrap());
        let s = random_state(&mut rng);
        let x = m.mole_fraction;
        // Time derivatives along eq. [balancei], by dual numbers in t.
        let traj = |t: Dual64, i: usize| {
            let dti = -2.0 * s.t[i] * b.gamma_b / m.mass(i).powf(b.beta) + b.xi_b2 / m.mass(i).powf(b.lambda - 1.0)
                - s.zeta[i] * s.t[i];
            t * dti + s.t[i]
        };
        let chi1 = |t: Dual64| {
            let (t1, t2) = (traj(t, 0), traj(t, 1));
            t1 / (t1 * x[0] + t2 * x[1])
        };
        let xi = |t: Dual64| {
            let temp = traj(t, 0) * x[0] + traj(t, 1) * x[1];
            // eq. (15) [eq:15]: xi* = xi_b^2 / (n sigma^{d-1} m̄^{lambda-1} T v0), v0 = sqrt(2T/m̄).
            let mbar = m.reduced_mass();
            (temp * (temp * 2.0 / mbar).sqrt() * (m.collision_density() * mbar.powf(b.lambda - 1.0))).recip() * b.xi_b2
        };
        let (_, dchi) = first_derivative(chi1, 0.0);
        let (_, dxi) = first_derivative(xi, 0.0);
        let (_, dln_ratio) = first_derivative(|t: Dual64| (traj(t, 0) / traj(t, 1)).ln(), 0.0);
        let r = reduced(&model, &s);
        let lhs = 1.5 * r.big_lambda * r.xi * dchi / dxi;
        let rhs = r.chi[0] * r.big_lambda - r.lambda_i[0];
        worst = worst.max((lhs - rhs).abs() / (rhs.abs() + 1e-3));
        let physical = dln_ratio / r.rate;
        worst_map = worst_map.max((physical - r.map[1]).abs() / (physical.abs() + 1e-3));
    }
    judge(
        worst < 1e-10 && worst_map < 1e-10,
        false,
        format!(
            "100 random states: max relative error {worst:.1e}; the time map's d ln(T1/T2)/d tau vs eq. (balancei): \
             {worst_map:.1e}"
        ),
    )
}

/// Eq. (28) [eq:28]: the fourth-moment equation of eq. (11) [eq:11] in reduced form, checked against the physical moment
/// equations d<v^2>/dt, d<v^4>/dt with arbitrary collision integrals.
pub fn cumulant_evolution() -> Finding {
    let mut rng = Stream::new(28);
    let mut worst = 0.0f64;
    let mut worst_map = 0.0f64;
    for d in [2, 3, 5] {
        let df = d as f64;
        for _ in 0..50 {
            let model = random_model(&mut rng, d);
            let (m, b) = (&model.mixture, model.bath.unwrap());
            let x = m.mole_fraction;
            let t_i = [rng.uniform(0.3, 2.0), rng.uniform(0.3, 2.0)];
            let lam0 = [rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)];
            // Collision integrals C2_i = (1/n_i) int v^2 sum_j J_ij, C4_i = (1/n_i) int v^4 sum_j J_ij (arbitrary).
            let c2 = [rng.uniform(-2.0, 0.5), rng.uniform(-2.0, 0.5)];
            let c4 = [rng.uniform(-5.0, 1.0), rng.uniform(-5.0, 1.0)];
            let v2_0 = [df * t_i[0] / m.mass(0), df * t_i[1] / m.mass(1)];
            let v4_0 = [0, 1].map(|i| (1.0 + lam0[i] / 2.0) * (df + 2.0) / df * v2_0[i] * v2_0[i]);
            let rate_v2 = |i: usize| {
                -2.0 * b.gamma_b / m.mass(i).powf(b.beta) * v2_0[i] + df * b.xi_b2 / m.mass(i).powf(b.lambda) + c2[i]
            };
            let rate_v4 = |i: usize| {
                -4.0 * b.gamma_b / m.mass(i).powf(b.beta) * v4_0[i]
                    + 2.0 * (df + 2.0) * b.xi_b2 / m.mass(i).powf(b.lambda) * v2_0[i]
                    + c4[i]
            };
            let lambda_of = |t: Dual64, i: usize| {
                let v2 = t * rate_v2(i) + v2_0[i];
                let v4 = t * rate_v4(i) + v4_0[i];
                (v4 * df / ((v2 * v2) * (df + 2.0)) - 1.0) * 2.0
            };
            let temp_of = |t: Dual64| {
                (0..2)
                    .map(|i| (t * rate_v2(i) + v2_0[i]) * (m.mass(i) / df * x[i]))
                    .fold(Dual64::from(0.0), |a, b| a + b)
            };
            let xi_of = |t: Dual64| {
                let temp = temp_of(t);
                let mbar = m.reduced_mass();
                (temp * (temp * 2.0 / mbar).sqrt() * (m.collision_density() * mbar.powf(b.lambda - 1.0))).recip()
                    * b.xi_b2
            };
            let temperature = temp_of(Dual64::from(0.0)).re;
            let v0 = thermal_speed(m, temperature);
            let rate = m.collision_density() * v0;
            let zeta_star = [0, 1].map(|i| -m.mass(i) * c2[i] / (df * t_i[i]) / rate);
            // Sigma_i = (1/n_i) int v^4 J / (n sigma v0^5)
            let sigma = [0, 1].map(|i| c4[i] / (rate * v0.powi(4)));
            let core = core_rates(&model, t_i, lam0, zeta_star, sigma);
            let xi = b.xi_star(m, temperature);
            let lam_i = [core.energy_rate(0), core.energy_rate(1)];
            let map = core.time_map();
            let big_lambda = x[0] * lam_i[0] + x[1] * lam_i[1];
            let (_, dxi) = first_derivative(xi_of, 0.0);
            for i in 0..2 {
                let (_, dlam) = first_derivative(|t| lambda_of(t, i), 0.0);
                let dl_dxi = dlam / dxi;
                let theta = core.theta[i];
                let noise = core.noise[i] / core.chi[i];
                let l = lam0[i];
                // Eq. (28) [eq:28] as printed.
                let lhs = big_lambda * (1.0 + 0.5 * l - 0.375 * xi * dl_dxi)
                    - (big_lambda + noise - zeta_star[i]) * (1.0 + 0.5 * l)
                    + noise;
                let rhs = -2.0 * theta * theta / (df * (df + 2.0)) * sigma[i];
                worst = worst.max((lhs - rhs).abs() / (rhs.abs() + lhs.abs() + 1e-3));
                // The core's time map: d lambda_i/d tau = (d lambda_i/dt) / (n sigma v0).
                let physical = dlam / rate;
                worst_map = worst_map.max((physical - map[2 + i]).abs() / (physical.abs() + 1e-3));
            }
        }
    }
    judge(
        worst < 1e-10 && worst_map < 1e-10,
        false,
        format!(
            "150 random states, d = 2, 3, 5, arbitrary collision integrals: max relative error {worst:.1e}; the time \
             map's d lambda_i/d tau (kinetics::cumulant_rate) vs the moment equations: {worst_map:.1e}"
        ),
    )
}

/// Eqs. (29.1) [eq:29.1]-(29.2) [eq:29.2]: int c^{2p} div(c phi) = -2p <c^{2p}> and int c^{2p} lap phi = 2p(2p+d-2) <c^{2p-2}>.
pub fn moment_identities(laplacian: bool) -> Finding {
    let mut worst = 0.0f64;
    for d in 2..=6 {
        let df = d as f64;
        for p in 1..=3 {
            let s = Sonine { d, theta: 1.4, lambda: 0.25 };
            let k: i32 = 2 * p;
            let (lhs, rhs) = if laplacian {
                (
                    radial_integral(d, s.r_max(), |c| {
                        c.powi(k)
                            * (s.second_derivative(c) + if c > 0.0 { (df - 1.0) * s.derivative(c) / c } else { 0.0 })
                    }),
                    (k as f64) * (k as f64 + df - 2.0) * s.moment(k - 2),
                )
            } else {
                (
                    radial_integral(d, s.r_max(), |c| c.powi(k) * (df * s.value(c) + c * s.derivative(c))),
                    -(k as f64) * s.moment(k),
                )
            };
            worst = worst.max(relative(lhs, rhs));
        }
    }
    judge(
        worst < 1e-9,
        false,
        format!("Sonine phi (theta = 1.4, lambda = 0.25), p = 1..3, d = 2..6: max relative error {worst:.1e}"),
    )
}

/// Eqs. (23) [eq:23], (24) [eq:24], (26) [eq:26], (27) [eq:27]: the Sonine form is normalised, keeps <c^2> = d/(2 theta) (so T_i = chi_i T, eq.
/// tempi), and its cumulant by eq. (26) [eq:26] is lambda; eq. (26) [eq:26] equals 2[d<v^4>/((d+2)<v^2>^2) - 1].
pub fn sonine_form(which: &str) -> Finding {
    let mut worst = [0.0f64; 4];
    for d in 2..=6 {
        let df = d as f64;
        for (theta, lambda) in [(0.5, 0.3), (2.0, -0.2), (1.0, 0.0)] {
            let s = Sonine { d, theta, lambda };
            worst[0] = worst[0].max((s.moment(0) - 1.0).abs());
            worst[1] = worst[1].max(relative(s.moment(2), df / (2.0 * theta)));
            let cumulant = 2.0 * (4.0 / (df * (df + 2.0)) * theta * theta * s.moment(4) - 1.0);
            worst[2] = worst[2].max((cumulant - lambda).abs());
            let physical = 2.0 * (df * s.moment(4) / ((df + 2.0) * s.moment(2).powi(2)) - 1.0);
            worst[3] = worst[3].max((physical - cumulant).abs());
        }
    }
    let ok = worst.iter().all(|w| *w < 1e-9);
    judge(
        ok,
        false,
        format!(
            "{which}; d = 2..6: |<1> - 1| <= {:.1e}, <c^2> vs d/(2 theta) {:.1e}, eq. (26) vs lambda {:.1e}, eq. (26) vs \
             2[d<v^4>/((d+2)<v^2>^2) - 1] {:.1e}",
            worst[0], worst[1], worst[2], worst[3]
        ),
    )
}

/// Eqs. (eq:12), (tempi): with f_i = n_i v0^{-d} phi_i(c), theta_i = M_i/chi_i gives T_i = chi_i T.
pub fn scaling_temperatures() -> Finding {
    let mut rng = Stream::new(12);
    let mut worst = 0.0f64;
    for d in 2..=4 {
        let model = random_model(&mut rng, d);
        let m = &model.mixture;
        let temperature = rng.uniform(0.2, 3.0);
        let chi1 = rng.uniform(0.3, 1.0 / m.mole_fraction[0] - 0.1);
        let chi = [chi1, (1.0 - m.mole_fraction[0] * chi1) / m.mole_fraction[1]];
        let v0 = thermal_speed(m, temperature);
        // theta_i = M_i/chi_i as the solvers compute it (eq. (24) [eq:24]).
        let theta = kinetics::thetas([m.reduced_mass_ratio(0), m.reduced_mass_ratio(1)], chi);
        for (i, theta) in theta.into_iter().enumerate() {
            let s = Sonine { d, theta, lambda: 0.1 };
            // T_i = (m_i/d) <v^2> = (m_i/d) v0^2 <c^2>.
            let t_i = m.mass(i) / d as f64 * v0 * v0 * s.moment(2);
            worst = worst.max(relative(t_i, chi[i] * temperature));
        }
    }
    judge(worst < 1e-9, false, format!("random mixtures, d = 2..4: max relative |T_i - chi_i T| = {worst:.1e}"))
}

/// Eqs. (15) [eq:15], [gamma], [omega]: gamma* = omega* xi*^{1/3} holds with n (total density) in eq. [gamma]; the printed
/// n_s is not defined in the paper.
pub fn drag_parameter() -> Finding {
    let mut rng = Stream::new(15);
    let (mut worst_n, mut worst_ni) = (0.0f64, f64::INFINITY);
    for d in 2..=4 {
        let model = random_model(&mut rng, d);
        let (m, b) = (&model.mixture, model.bath.unwrap());
        for _ in 0..20 {
            let t = rng.uniform(0.05, 5.0);
            let v0 = thermal_speed(m, t);
            let xi = b.xi_star(m, t);
            let from_omega = Drive::new(&b, m).gamma_star(xi);
            let s = m.sigma(0, 1).powi(d as i32 - 1);
            let with_n = b.gamma_b / (m.number_density * s * m.reduced_mass().powf(b.beta) * v0);
            let with_n1 = b.gamma_b / (m.partial_density(0) * s * m.reduced_mass().powf(b.beta) * v0);
            worst_n = worst_n.max(relative(with_n, from_omega));
            worst_ni = worst_ni.min(relative(with_n1, from_omega));
        }
    }
    judge(
        false,
        worst_n < 1e-12 && worst_ni > 1e-3,
        format!(
            "gamma* = omega* xi*^(1/3) holds with n to {worst_n:.1e}; reading n_s as n_1 breaks it by >= {worst_ni:.2}"
        ),
    )
}

/// Eq. [omega]: gamma* = omega* xi*^{1/3} with omega* constant (n fixed) and eq. (15) [eq:15]: xi* ~ T^{-3/2}.
pub fn omega_relation() -> Finding {
    let mut rng = Stream::new(16);
    let mut worst = 0.0f64;
    for d in 2..=4 {
        let model = random_model(&mut rng, d);
        let (m, b) = (&model.mixture, model.bath.unwrap());
        for _ in 0..20 {
            let t = rng.uniform(0.05, 5.0);
            let xi = b.xi_star(m, t);
            let drive = Drive::new(&b, m);
            worst = worst.max(relative(b.xi_star(m, 2.0 * t), xi * 2f64.powf(-1.5)));
            worst = worst.max(relative(b.temperature(m, xi), t));
            // The core's xi*(T) (the transient's), against eq. (15) [eq:15].
            worst = worst.max(relative(drive.xi_star_at(t.ln()), xi));
            let gamma = b.gamma_b / (m.collision_density() * m.reduced_mass().powf(b.beta) * thermal_speed(m, t));
            worst = worst.max(relative(gamma, drive.gamma_star(xi)));
        }
    }
    judge(worst < 1e-12, false, format!("random mixtures and temperatures, d = 2..4: max relative error {worst:.1e}"))
}

/// Eqs. [zetaired], (17) [eq:17]: zeta_i* is zeta_i/(n sigma12^{d-1} v0) with the total density n. For mechanically equal
/// species the Appendix (checked exactly elsewhere) then gives the textbook one-component cooling rate
/// zeta = sqrt(2) pi^{(d-1)/2} (1 - alpha^2) g n sigma^{d-1} sqrt(2T/m) / (d Gamma(d/2)) at every composition; the
/// printed n_i would make it depend on x_i.
pub fn reduced_cooling_rate_normalisation() -> Finding {
    let (worst_n, best_ni) = cooling_rate_normalisations();
    judge(
        false,
        worst_n < 1e-13 && best_ni > 1e-2,
        format!(
            "with n: max relative error {worst_n:.1e} (d = 2..5, x1 = 0.2, 0.5, 0.8); with n_i: off by >= {best_ni:.2}"
        ),
    )
}

/// Eq. (17) [eq:17]: J_ij = n_i n sigma_12^{d-1} v0^{1-d} J*_ij, the normalisation under which the reduced cooling rate
/// reproduces the one-component cooling rate (see [`reduced_cooling_rate_normalisation`]).
pub fn reduced_operator_normalisation() -> Finding {
    let (worst_n, _) = cooling_rate_normalisations();
    judge(
        worst_n < 1e-13,
        false,
        format!(
            "normalisation by n sigma_12^(d-1) v0: max relative error {worst_n:.1e} vs the one-component cooling rate"
        ),
    )
}

/// (max error with n, min error with n_i) of the reduced cooling rate against the one-component cooling rate.
fn cooling_rate_normalisations() -> (f64, f64) {
    let (mut worst_n, mut best_ni) = (0.0f64, f64::INFINITY);
    for d in 2..=5 {
        for x1 in [0.2, 0.5, 0.8] {
            let alpha = 0.8;
            let mixture = Mixture::new(
                d,
                [Species { mass: 1.3, diameter: 1.0 }; 2],
                Composition::MoleFraction([x1, 1.0 - x1]),
                0.01,
                [[alpha; 2]; 2],
            );
            let model = Model::new(mixture, ContactModel::Dilute, None).unwrap();
            let p = model.collision_parameters();
            let c = crate::moments::closed::at_chi1(&p, 1.0);
            let m = &model.mixture;
            let t = 0.7;
            let scale = m.collision_density() * thermal_speed(m, t);
            let textbook = std::f64::consts::SQRT_2 * appendix_prefactor(d) * (1.0 - alpha * alpha) / d as f64
                * m.collision_density()
                * (2.0 * t / 1.3).sqrt();
            worst_n = worst_n.max(relative(c.species[0].zeta0 * scale, textbook));
            best_ni = best_ni.min(relative(
                c.species[0].zeta0 * m.partial_density(0) * m.sigma(0, 1).powi(d as i32 - 1) * thermal_speed(m, t),
                textbook,
            ));
        }
    }
    (worst_n, best_ni)
}

/// Eqs. [lambda1]-[lambda2]: the printed steady cumulant equations versus the form derived from eq. (28) [eq:28] with
/// Lambda_i* = 0; judged on van Noije & Ernst's white-noise limit for mechanically equal species, on the cumulant
/// lambda_i of species `i` (0 for eq. [lambda1], 1 for eq. [lambda2]).
pub fn steady_cumulant_equations(i: usize) -> Finding {
    let mut detail = String::new();
    let (mut printed_ok, mut corrected_ok) = (true, true);
    for (d, alpha) in [(2usize, 0.8), (3, 0.8), (3, 0.5)] {
        let df = d as f64;
        let a2 = 16.0 * (1.0 - alpha) * (1.0 - 2.0 * alpha * alpha)
            / (73.0 + 56.0 * df - 3.0 * alpha * (35.0 + 8.0 * df) + 30.0 * alpha * alpha * (1.0 - alpha));
        let mixture = Mixture::new(
            d,
            [Species { mass: 1.0, diameter: 1.0 }; 2],
            Composition::MoleFraction([0.5, 0.5]),
            0.01,
            [[alpha; 2]; 2],
        );
        let bath = Bath { gamma_b: 0.0, xi_b2: 1.0, beta: 1.0, lambda: 2.0 };
        let model = Model::new(mixture, ContactModel::Dilute, Some(bath)).unwrap();
        let corrected = steady::solve(&model, Approximation::Sonine).map(|s| s.lambda[i]).unwrap_or(f64::NAN);
        let printed = steady::solve(&model, Approximation::Printed).map(|s| s.lambda[i]).unwrap_or(f64::NAN);
        printed_ok &= (printed - 2.0 * a2).abs() < 1e-10;
        corrected_ok &= (corrected - 2.0 * a2).abs() < 1e-10;
        detail += &format!(
            "d = {d}, alpha = {alpha}: 2 a2 = {:.6}, printed {printed:.6}, corrected {corrected:.6}; ",
            2.0 * a2
        );
    }
    judge(printed_ok, corrected_ok, detail)
}

/// Eq. [Lambda1=0] and the statement Lambda* = Lambda_1* = Lambda_2* = 0 of Sec. III.B, at the solver's steady state
/// (Fig. 1 scene). The printed drag term 2 omega* xi*^{1/3}/M_1^beta (`steady::printed::energy_rate`) lacks the
/// factor chi_1 of eq. (18) [eq:18] (`kinetics::energy_rate`). The corrected statement also requires the steady state to
/// be a fixed point of the transient time map (`kinetics::Kinetics::time_map`) and to zero the solver's own
/// residuals (`steady::System::residuals`).
pub fn steady_energy_condition() -> Finding {
    let scene = crate::scene::Scene::default_scene();
    let model = scene.to_model().expect("default scene");
    let s = steady::solve(&model, Approximation::Sonine).expect("default scene converges");
    let xi = s.xi_star.unwrap();
    let k = model.kinetics(FirstSonineLinear);
    let ln_tau = s.temperature_ratio.ln();
    let r = k.rates(ln_tau, &s.lambda, xi);
    let (mut printed, mut corrected) = (0.0f64, 0.0f64);
    for i in 0..2 {
        let scale = r.noise[i]; // xi*/M_i^(lambda-1)
        printed = printed.max(steady::printed::energy_rate(&r, i).abs() / scale);
        corrected = corrected.max(r.energy_rate(i).abs() / scale);
    }
    let mut map = [0.0; 4];
    k.time_map(&[s.temperature.unwrap().ln(), ln_tau, s.lambda[0], s.lambda[1]], &mut map);
    let fixed = map.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let system = steady::System::new(&model, Approximation::Sonine).expect("driven model");
    let mut bal = [0.0; 4];
    system.residuals(ln_tau, &s.lambda, xi.ln(), &mut bal);
    let residual = bal.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    judge(
        printed < 1e-12,
        corrected < 1e-12 && fixed < 1e-12 && residual < 1e-12,
        format!(
            "Fig. 1 steady state (chi1 = {:.6}): printed form leaves |Lambda_i*|/(xi*/M_i^(lambda-1)) = {printed:.1e}; with \
             the factor chi_i of eq. (18) on the drag term: {corrected:.1e}; max |time map| there {fixed:.1e}, max \
             |steady::System::residuals| {residual:.1e}",
            s.chi[0]
        ),
    )
}

/// Eq. [gij]: the BMCSL contact values; one species gives Carnahan-Starling (the paper's name for the form).
pub fn contact_values() -> Finding {
    let mut worst = 0.0f64;
    for phi in [0.05, 0.2, 0.4] {
        for ratio in [0.5, 1.0, 3.0] {
            let mixture = Mixture::new(
                3,
                [Species { mass: 1.0, diameter: ratio }, Species { mass: 1.0, diameter: 1.0 }],
                Composition::MoleFraction([0.3, 0.7]),
                phi,
                [[1.0; 2]; 2],
            );
            // Independent BMCSL: g_ij = 1/(1-xi3) + 3 xi2 s_ij/(1-xi3)^2 + 2 xi2^2 s_ij^2/(1-xi3)^3,
            // s_ij = sigma_i sigma_j/(sigma_i + sigma_j), xi_k = (pi/6) sum n_l sigma_l^k.
            let xi_k = |k: i32| {
                (0..2)
                    .map(|l| std::f64::consts::PI / 6.0 * mixture.partial_density(l) * mixture.diameter(l).powi(k))
                    .sum::<f64>()
            };
            let (xi2, xi3) = (xi_k(2), xi_k(3));
            for (i, j) in [(0, 0), (0, 1), (1, 1)] {
                let sij = mixture.diameter(i) * mixture.diameter(j) / (mixture.diameter(i) + mixture.diameter(j));
                let q = 1.0 - xi3;
                let reference = 1.0 / q + 3.0 * xi2 * sij / (q * q) + 2.0 * xi2 * xi2 * sij * sij / (q * q * q);
                worst = worst.max(relative(pair_correlation::bmcsl(&mixture, i, j), reference));
            }
        }
        worst = worst.max(relative(
            pair_correlation::bmcsl(
                &Mixture::new(
                    3,
                    [Species { mass: 1.0, diameter: 1.0 }; 2],
                    Composition::MoleFraction([0.5, 0.5]),
                    phi,
                    [[1.0; 2]; 2],
                ),
                0,
                1,
            ),
            pair_correlation::carnahan_starling(phi),
        ));
    }
    judge(
        worst < 1e-13,
        false,
        format!("phi = 0.05..0.4, size ratios 0.5..3: max relative error vs BMCSL / CS {worst:.1e}"),
    )
}

/// Eq. (36) [eq:36]: phi_i = (1/6) n_i phi sigma_i^3 as printed makes phi_i depend on phi twice; phi_i = (pi/6) n_i sigma_i^3.
pub fn species_volume_fraction() -> Finding {
    let mixture = Mixture::new(
        3,
        [Species { mass: 1.0, diameter: 0.01 }, Species { mass: 1.0, diameter: 0.01 }],
        Composition::VolumeShare([0.5, 0.5]),
        0.00785,
        [[0.9; 2]; 2],
    );
    let n1 = mixture.partial_density(0);
    let printed = n1 * mixture.volume_fraction * 0.01f64.powi(3) / 6.0;
    let corrected = std::f64::consts::PI / 6.0 * n1 * 0.01f64.powi(3);
    let target = 0.5 * mixture.volume_fraction;
    judge(
        relative(printed, target) < 1e-12,
        relative(corrected, target) < 1e-12,
        format!(
            "Fig. 1 mixture (phi1 = phi/2 = {target}): printed gives {printed:.3e}, (pi/6) n1 sigma1^3 gives {corrected:.6e}"
        ),
    )
}

/// Eq. (16) [eq:16]: the scaled equation, checked pointwise: with f = n_i v0^{-d} phi(c, xi*), the exact time derivative
/// (dual numbers along a temperature path) minus the bath terms of eq. (11) [eq:11], divided by n_i v0^{-d} n sigma v0,
/// equals the left side of eq. (16) [eq:16].
pub fn scaled_kinetic_equation() -> Finding {
    let mut rng = Stream::new(160);
    let mut worst = 0.0f64;
    for d in 2..=4 {
        let df = d as f64;
        let model = random_model(&mut rng, d);
        let (m, b) = (&model.mixture, model.bath.unwrap());
        let i = 0;
        let big_m = m.reduced_mass_ratio(i);
        let (t0, big_lambda) = (rng.uniform(0.3, 2.0), rng.uniform(-0.5, 0.5));
        let rate0 = m.collision_density() * thermal_speed(m, t0);
        // A temperature path with d ln T/dt = -n sigma v0 Lambda* at t = 0.
        let temp_of = |t: Dual64| (t * (-rate0 * big_lambda)).exp() * t0;
        // A test scaling function phi(c, xi*) = Sonine with theta(xi) = 1 + 0.3 xi, lambda(xi) = 0.1 xi.
        let phi = |c: Dual64, xi: Dual64| {
            let theta = xi * 0.3 + 1.0;
            let lam = xi * 0.1;
            let x = theta * c * c;
            (theta / std::f64::consts::PI).powf(df / 2.0)
                * (-x).exp()
                * ((x * x - x * (df + 2.0) + df * (df + 2.0) / 4.0) * lam * 0.25 + 1.0)
        };
        let mbar = m.reduced_mass();
        let xi_of = |temp: Dual64| {
            (temp * (temp * 2.0 / mbar).sqrt() * (m.collision_density() * mbar.powf(b.lambda - 1.0))).recip() * b.xi_b2
        };
        for speed in [0.3, 0.8, 1.5] {
            // f(v, t) at fixed |v| = speed.
            let f_of = |t: Dual64| {
                let temp = temp_of(t);
                let v0 = (temp * 2.0 / mbar).sqrt();
                v0.powf(-df) * phi(v0.recip() * speed, xi_of(temp))
            };
            let (_, dfdt) = first_derivative(f_of, 0.0);
            let v0 = thermal_speed(m, t0);
            let xi = b.xi_star(m, t0);
            let c = speed / v0;
            let s = Sonine { d, theta: 1.0 + 0.3 * xi, lambda: 0.1 * xi };
            let div = df * s.value(c) + c * s.derivative(c);
            let lap = s.second_derivative(c) + (df - 1.0) * s.derivative(c) / c;
            // Physical right side: [df/dt - (gamma_b/m^beta) div_v(v f) - (xi_b^2/2m^lambda) lap_v f] / (v0^{-d} n sigma v0).
            let mi = m.mass(i);
            let physical = (dfdt * v0.powf(df)
                - b.gamma_b / mi.powf(b.beta) * div
                - b.xi_b2 / (2.0 * mi.powf(b.lambda) * v0 * v0) * lap)
                / rate0;
            // Eq. (16) [eq:16], left side, with J* = 0.
            let (_, dphi_dxi) = first_derivative(|x: Dual64| phi(Dual64::from(c), x), xi);
            let gamma = b.omega_star(m) * xi.cbrt();
            let scaled = big_lambda * (0.5 * div + 1.5 * xi * dphi_dxi)
                - gamma / big_m.powf(b.beta) * div
                - 0.25 * xi / big_m.powf(b.lambda) * lap;
            worst = worst.max((physical - scaled).abs() / (scaled.abs() + 1e-6));
        }
    }
    judge(worst < 1e-9, false, format!("d = 2..4, three speeds, random bath and path: max relative error {worst:.1e}"))
}

/// Eqs. (eq:31), (eq:31.1): zeta_i* and Sigma_i of the Sonine distributions (23) are quadratic in lambda; the
/// linear forms keep the constant and linear terms. Checked against the exact engine (independent of the
/// Appendix): the closed-form coefficients are the exact linear terms, and the dropped quadratic terms are reported.
#[cfg(feature = "exact")]
pub fn linear_forms(sigma: bool) -> Finding {
    use crate::moments::exact;
    let model = crate::scene::Scene::default_scene().to_model().unwrap();
    let p = model.collision_parameters();
    let chi1 = 0.9;
    let closed = crate::moments::closed::at_chi1(&p, chi1);
    let exact_c = exact::coefficients(&p, chi1);
    let worst = closed.values().iter().zip(exact_c.values()).map(|(a, b)| relative(*a, b)).fold(0.0f64, f64::max);
    let lambda = [0.1, -0.05];
    let full = exact::moments(&p, chi1, lambda);
    let (name, linear, nonlinear) = if sigma {
        ("Sigma_1", closed.sigma(0, lambda), full.sigma[0])
    } else {
        ("zeta_1*", closed.zeta(0, lambda), full.zeta[0])
    };
    judge(
        worst < 1e-10,
        false,
        format!(
            "Fig. 1 mixture, chi1 = 0.9: closed-form coefficients = exact linear terms to {worst:.1e}; at lambda = \
             (0.1, -0.05) {name} = {nonlinear:.10} with the quadratic terms, {linear:.10} linearised (relative \
             {:.1e})",
            relative(linear, nonlinear)
        ),
    )
}

/// Without the exact engine: the linear forms are linear (a weaker check).
#[cfg(not(feature = "exact"))]
pub fn linear_forms(_sigma: bool) -> Finding {
    let model = crate::scene::Scene::default_scene().to_model().unwrap();
    let p = model.collision_parameters();
    let c = crate::moments::closed::at_chi1(&p, 0.9f64);
    let l: [f64; 2] = [0.13, -0.07];
    let z = c.zeta(0, l);
    let expected = c.species[0].zeta0 + c.species[0].zeta_self * l[0] + c.species[0].zeta_other * l[1];
    judge((z - expected).abs() < 1e-15, false, format!("built without `exact`: zeta_1* linear in lambda ({z:.15})"))
}

/// The Fig. 1 caption and Sec. IV.B: xi* ~ T^{-3/2}; initially xi* ~= 0.1 at T = T0 for the Fig. 1 mixture with
/// the bath of eq. (35) [eq:35] (unit-variance noise).
pub fn initial_noise_strength() -> Finding {
    let model = crate::scene::Scene::default_scene().to_model().unwrap();
    let xi = model.bath.unwrap().xi_star(&model.mixture, 1.0);
    judge((xi - 0.1).abs() < 0.005, false, format!("xi*(T = T0) = {xi:.5} for the Fig. 1 mixture and eq. (35) bath"))
}
