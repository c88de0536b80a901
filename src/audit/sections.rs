//! The registry of checks of Secs. II-IV, in paper order. Each entry's write-up is `proofs/<id>.md`.

use super::bath_checks as bath;
use super::kinetic_checks as kin;
use super::simulation_checks as sim;
use super::{Check, Finding};

macro_rules! check {
    ($id:literal, $eq:literal, $claim:literal, $run:expr) => {
        Check { id: $id, equation: $eq, claim: $claim, proof: concat!("proofs/", $id, ".md"), run: $run }
    };
}

fn steady_cumulant_1() -> Finding {
    kin::steady_cumulant_equations(0)
}
fn steady_cumulant_2() -> Finding {
    kin::steady_cumulant_equations(1)
}
fn linear_zeta() -> Finding {
    kin::linear_forms(false)
}
fn linear_sigma() -> Finding {
    kin::linear_forms(true)
}
fn moment_divergence() -> Finding {
    kin::moment_identities(false)
}
fn moment_laplacian() -> Finding {
    kin::moment_identities(true)
}
fn sonine_23() -> Finding {
    kin::sonine_form("eq. (23): normalisation and <c^2> of the first-Sonine form")
}
fn maxwellian_24() -> Finding {
    kin::sonine_form("eq. (24): the Maxwellian (lambda = 0 rows)")
}
fn cumulant_26() -> Finding {
    kin::sonine_form("eq. (26): the cumulant of the Sonine form")
}
fn moments_27() -> Finding {
    kin::sonine_form("eq. (27) and <c^2>_i = (d/2) theta_i^{-1} used below eq. (29)")
}

/// The registry of the checks of Secs. II-IV: one row per audited statement, in the order of the paper.
pub const CHECKS: &[Check] = &[
    check!(
        "eq-1-kinetic-equation",
        "eq:1",
        "d_t f_i = sum_j J_ij[f_i, f_j] + F_i[f_i]: the bath term conserves particle number",
        bath::bath_number_conservation
    ),
    check!(
        "eq-2-enskog-operator",
        "eq:2",
        "J_ij = g_ij sigma_ij^{d-1} int dv2 dsigma Theta(s.v12)(s.v12)[alpha_ij^{-2} f_i(v1') f_j(v2') - f_i f_j]",
        bath::gain_term_factor
    ),
    check!(
        "eq-3-restituting-velocities",
        "eq:3",
        "v1' = v1 - mu_ji (1 + alpha_ij^{-1})(s.g12) s, v2' = v2 + mu_ij (1 + alpha_ij^{-1})(s.g12) s",
        bath::restituting_velocities
    ),
    check!(
        "eq-4-bath-master-equation",
        "eq:4",
        "F_i = int dv' [W(v|v') f_i(v') - W(v'|v) f_i(v)]",
        bath::bath_gain_term
    ),
    check!("eq-v1-kick-rule", "v1", "v = v^det + v^st", bath::fokker_planck_limit),
    check!(
        "eq-5-drag-factor",
        "eq:5",
        "v^det = v (1 - eps_i), eps_i = exp(-gamma_b Delta t / m_i^beta) - 1",
        bath::drag_factor
    ),
    check!(
        "eq-v2-noise",
        "v2",
        "v^st = (xi_b^2 Delta t / m_i^lambda)^{1/2} w, w of zero mean and unit variance",
        bath::fokker_planck_limit
    ),
    check!(
        "eq-v3-transition-probability",
        "v3",
        "W(v'|v) = W(v|v') = (1/Delta t)(xi_b^2 Delta t/m_i^lambda)^{-d/2} P(w)",
        bath::transition_symmetry
    ),
    check!(
        "eq-v3bis-change-of-variables",
        "v3bis",
        "f_i(v') dv' = (1 - eps_i)^{-d} f_i((v - v^st)/(1 - eps_i)) dv",
        bath::bath_gain_term
    ),
    check!(
        "eq-7-bath-operator",
        "eq:7",
        "F_i = (1/Delta t) int dw P(w) [(1-eps_i)^{-d} f_i((v - v^st)/(1-eps_i)) - f_i(v)]",
        bath::bath_gain_term
    ),
    check!(
        "eq-9-small-step-expansion",
        "eq:9",
        "(1-eps)^{-d} f((v - v^st)/(1-eps)) - f = v^st . df/dv + (gamma_b/m^beta) d/dv.(v f) Delta t + (1/2) v^st v^st : d^2 f/dv dv + O(Delta t^{3/2})",
        bath::expansion_sign
    ),
    check!(
        "eq-10-fokker-planck",
        "eq:10",
        "F_i = (gamma_b/m_i^beta) d/dv.(v f_i) + (xi_b^2/(2 m_i^lambda)) d^2 f_i/dv^2, independent of P(w)",
        bath::fokker_planck_limit
    ),
    check!(
        "eq-11-enskog-fokker-planck",
        "eq:11",
        "d_t f_i - (gamma_b/m_i^beta) d/dv.(v f_i) - (xi_b^2/(2 m_i^lambda)) d^2 f_i/dv^2 = sum_j J_ij",
        bath::kinetic_equation_bath_terms
    ),
    check!("eq-13-densities", "eq:13", "n_i = int dv f_i; with eq. (12), int dc phi_i = 1", sonine_23),
    check!(
        "eq-temp-granular-temperature",
        "temp",
        "T = (1/n) sum_i (m_i/d) int dv v^2 f_i = sum_i x_i T_i",
        kin::temperature_balance
    ),
    check!(
        "eq-tempi-partial-temperatures",
        "tempi",
        "T_i = (m_i/(d n_i)) int dv v^2 f_i; with eqs. (12), (24): T_i = chi_i T for theta_i = M_i/chi_i",
        kin::scaling_temperatures
    ),
    check!(
        "eq-balance-temperature",
        "balance",
        "d_t T = -2 gamma_b sum_i x_i T_i/m_i^beta + (xi_b^2/n) sum_i rho_i/m_i^lambda - zeta T",
        kin::temperature_balance
    ),
    check!("eq-zeta-total-cooling-rate", "zeta", "zeta = T^{-1} sum_i x_i T_i zeta_i", kin::temperature_balance),
    check!(
        "eq-zetai-partial-cooling-rate",
        "zetai",
        "zeta_i = -(m_i/(d n_i T_i)) sum_j int dv v^2 J_ij",
        kin::partial_temperature_balance
    ),
    check!(
        "eq-balancei-partial-temperature",
        "balancei",
        "d_t T_i = -2 T_i gamma_b/m_i^beta + xi_b^2/m_i^{lambda-1} - zeta_i T_i",
        kin::partial_temperature_balance
    ),
    check!(
        "eq-12-scaling-form",
        "eq:12",
        "f_i = n_i v0^{-d} phi_i(c, gamma*, xi*), v0 = sqrt(2T/m̄)",
        kin::scaling_temperatures
    ),
    check!(
        "eq-15-noise-strength",
        "eq:15",
        "c = v/v0, xi* = xi_b^2/(n sigma_12^{d-1} m̄^{lambda-1} T v0); xi* ~ T^{-3/2}",
        kin::omega_relation
    ),
    check!("eq-gamma-drag-strength", "gamma", "gamma* = gamma_b/(n_s sigma_12^{d-1} m̄^beta v0)", kin::drag_parameter),
    check!(
        "eq-omega-drag-noise-relation",
        "omega",
        "gamma* = omega* xi*^{1/3}, omega* = (gamma_b/m̄^beta)(m̄^lambda/(2 xi_b^2))^{1/3}(n sigma_12^{d-1})^{-2/3}",
        kin::omega_relation
    ),
    check!(
        "eq-16-scaled-kinetic-equation",
        "eq:16",
        "Lambda*[(1/2) d/dc.(c phi_i) + (3/2) xi* d phi_i/d xi*] - (omega* xi*^{1/3}/M_i^beta) d/dc.(c phi_i) - (1/4)(xi*/M_i^lambda) d^2 phi_i/dc^2 = sum_j J*_ij",
        kin::scaled_kinetic_equation
    ),
    check!(
        "eq-18-reduced-rates",
        "eq:18",
        "Lambda_i* = 2 omega* xi*^{1/3} chi_i/M_i^beta - xi*/M_i^{lambda-1} + chi_i zeta_i*",
        kin::reduced_partial_rates
    ),
    check!(
        "eq-zetaired-reduced-cooling-rate",
        "zetaired",
        "zeta_i* = zeta_i/(n_i sigma_12^{d-1} v0) = -(2/d)(M_i/chi_i) sum_j int dc c^2 J*_ij",
        kin::reduced_cooling_rate_normalisation
    ),
    check!(
        "eq-17-reduced-operator",
        "eq:17",
        "J*_ij = g_ij x_j (sigma_ij/sigma_12)^{d-1} int dc2 dsigma Theta(s.v12*)(s.v12*)[alpha^{-2} phi_i(c1') phi_j(c2') - phi_i phi_j]",
        kin::reduced_operator_normalisation
    ),
    check!(
        "eq-21-temperature-ratio",
        "eq:21",
        "(3/2) Lambda* xi* d chi_i/d xi* = chi_i Lambda* - Lambda_i*",
        kin::chi_evolution
    ),
    check!(
        "eq-23-first-sonine",
        "eq:23",
        "phi_i = phi_iM {1 + (lambda_i/4)[theta_i^2 c^4 - (d+2) theta_i c^2 + d(d+2)/4]}",
        sonine_23
    ),
    check!(
        "eq-24-maxwellian",
        "eq:24",
        "phi_iM = pi^{-d/2} theta_i^{d/2} exp(-theta_i c^2), theta_i = M_i/chi_i",
        maxwellian_24
    ),
    check!("eq-26-cumulants", "eq:26", "lambda_i = 2[(4/(d(d+2))) theta_i^2 <c^4>_i - 1]", cumulant_26),
    check!("eq-27-velocity-moments", "eq:27", "<c^k>_i = int dc c^k phi_i; <c^2>_i = (d/2) theta_i^{-1}", moments_27),
    check!(
        "eq-28-cumulant-equation",
        "eq:28",
        "Lambda*(1 + lambda_i/2 - (3/8) xi* d lambda_i/d xi*) - (Lambda* + xi*/(M_i^{lambda-1} chi_i) - zeta_i*)(1 + lambda_i/2) + xi*/(M_i^{lambda-1} chi_i) = -(2 theta_i^2/(d(d+2))) Sigma_i",
        kin::cumulant_evolution
    ),
    check!(
        "eq-29-fourth-moment",
        "eq:29",
        "Sigma_i = sum_j int dc c^4 J*_ij (the normalisation entering eq. 28)",
        kin::cumulant_evolution
    ),
    check!("eq-29-1-drift-moments", "eq:29.1", "int dc c^{2p} d/dc.(c phi) = -2p <c^{2p}>", moment_divergence),
    check!(
        "eq-29-2-diffusion-moments",
        "eq:29.2",
        "int dc c^{2p} d^2 phi/dc^2 = 2p(2p+d-2) <c^{2p-2}>",
        moment_laplacian
    ),
    check!(
        "eq-31-linear-cooling-rate",
        "eq:31",
        "zeta_1* = zeta_10 + zeta_11 lambda_1 + zeta_12 lambda_2",
        linear_zeta
    ),
    check!(
        "eq-31-1-linear-fourth-moment",
        "eq:31.1",
        "Sigma_1 = Sigma_10 + Sigma_11 lambda_1 + Sigma_12 lambda_2",
        linear_sigma
    ),
    check!(
        "eq-lambda1-steady-cumulant-1",
        "lambda1",
        "(zeta_10/2 + 2 theta_1^2 Sigma_11/(d(d+2))) lambda_1 + 2 theta_1^2 Sigma_12 lambda_2/(d(d+2)) = 2 omega* xi*^{1/3}/M_1^beta - 2 theta_1^2 Sigma_10/(d(d+2))",
        steady_cumulant_1
    ),
    check!("eq-lambda2-steady-cumulant-2", "lambda2", "eq. (lambda1) with 1 <-> 2", steady_cumulant_2),
    check!(
        "eq-Lambda1-0-steady-condition",
        "Lambda1=0",
        "2 omega* xi*^{1/3}/M_1^beta - xi*/M_1^{lambda-1} + chi_1(zeta_10 + zeta_11 lambda_1 + zeta_12 lambda_2) = 0; Lambda* = Lambda_1* = Lambda_2* = 0 in the steady state",
        kin::steady_energy_condition
    ),
    check!(
        "eq-gij-contact-values",
        "gij",
        "g_ij = 1/(1-phi) + (3/2) eta/(1-phi)^2 sigma_i sigma_j/sigma_ij + (1/2) eta^2/(1-phi)^3 (sigma_i sigma_j/sigma_ij)^2, eta = pi(n_1 sigma_1^2 + n_2 sigma_2^2)/6 (\"Carnahan-Starling form\")",
        kin::contact_values
    ),
    check!("eq-36-species-volume-fraction", "eq:36", "phi_i = (1/6) n_i phi sigma_i^3", kin::species_volume_fraction),
    check!(
        "sec4-bath-parameters",
        "eq:35",
        "beta = 1, lambda = 2, xi_b^2 = 0.2 m0^2/sigma0 (T0/m0)^{3/2}, gamma_b = 0.1 (m0/sigma0)(T0/m0)^{1/2}",
        sim::bath_units
    ),
    check!("sec4-time-unit", "eq:35", "t0 = sqrt(m0/(2 T0)) sigma0", sim::time_unit),
    check!(
        "sec4-noise-distribution",
        "eq:35",
        "the random variable w is uniformly distributed in the interval (-1, 1)",
        sim::noise_distribution
    ),
    check!(
        "sec4-time-step",
        "eq:35",
        "Delta t is the smallest time scale and fulfils the inequalities of Sec. II",
        sim::time_step_conditions
    ),
    check!(
        "sec4-simulation-box",
        "eq:35",
        "N = 20^3 inelastic hard spheres in a periodic box of side L",
        sim::simulation_box
    ),
    check!(
        "sec4-initial-state",
        "fig1",
        "the initial state is Gaussian at T0 for almost all simulations; Fig. 1 starts from xi* ~= 0.1, chi_1 = 1, lambda_i ~= 0.3",
        sim::initial_state
    ),
    check!(
        "sec4-fig1-initial-noise",
        "fig1",
        "for the Fig. 1 mixture initially xi* ~= 0.1 (at T = T0); xi* ~ T(t)^{-3/2}",
        kin::initial_noise_strength
    ),
    check!(
        "sec4-parameter-space",
        "fig3",
        "once the driven parameters are fixed, the parameter space is reduced to five dimensionless quantities {m1/m2, sigma1/sigma2, phi1/phi2, phi, alpha}",
        sim::parameter_space
    ),
    check!(
        "sec4-fig5-case-iii",
        "fig5",
        "Fig. 5 (case III): T1/T2, lambda_1, lambda_2 as functions of phi1/phi2 for m1/m2 = sigma1/sigma2 = 1; the trends are quite similar to those of Figs. 3 and 4",
        sim::fig5_case_iii
    ),
];

/// The checks of Secs. II-IV, in the order of the paper.
pub fn checks() -> Vec<Check> {
    CHECKS.to_vec()
}
