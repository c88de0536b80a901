//! Checks of Sec. II: the collision rule (eqs. (2) [eq:2]-(3) [eq:3]) and the bath (eqs. (4) [eq:4]-(11) [eq:11]).

use super::toolkit::{Sonine, Stream, radial_integral, relative};
use super::{Finding, Verdict};

/// Verdict from whether the printed form holds and whether the corrected form holds.
pub fn judge(printed_holds: bool, corrected_holds: bool, detail: String) -> Finding {
    let verdict = match (printed_holds, corrected_holds) {
        (true, _) => Verdict::Verified,
        (false, true) => Verdict::Corrected,
        (false, false) => Verdict::Inconsistent,
    };
    Finding { verdict, detail }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn unit(mut v: Vec<f64>) -> Vec<f64> {
    let n = dot(&v, &v).sqrt();
    v.iter_mut().for_each(|x| *x /= n);
    v
}

/// Direct inelastic collision: v1'' = v1 - mu_ji (1 + a)(s.g) s, v2'' = v2 + mu_ij (1 + a)(s.g) s.
fn collide(v1: &[f64], v2: &[f64], s: &[f64], m: [f64; 2], a: f64) -> (Vec<f64>, Vec<f64>) {
    let g: Vec<f64> = v1.iter().zip(v2).map(|(x, y)| x - y).collect();
    let sg = dot(s, &g);
    let (mu_ji, mu_ij) = (m[1] / (m[0] + m[1]), m[0] / (m[0] + m[1]));
    let w1 = v1.iter().zip(s).map(|(v, e)| v - mu_ji * (1.0 + a) * sg * e).collect();
    let w2 = v2.iter().zip(s).map(|(v, e)| v + mu_ij * (1.0 + a) * sg * e).collect();
    (w1, w2)
}

/// Eq. (3) [eq:3]: the restituting velocities invert the direct collision and conserve momentum.
pub fn restituting_velocities() -> Finding {
    let mut rng = Stream::new(3);
    let mut worst = 0.0f64;
    let mut worst_momentum = 0.0f64;
    for _ in 0..200 {
        let d = 2 + (rng.next_f64() * 5.0) as usize;
        let (v1, v2) = (rng.vector(d), rng.vector(d));
        let s = unit(rng.vector(d));
        let m = [rng.uniform(0.1, 10.0), rng.uniform(0.1, 10.0)];
        let a = rng.uniform(0.05, 1.0);
        // Eq. (3) [eq:3], printed: v1' = v1 - mu_ji (1 + 1/a)(s.g) s, v2' = v2 + mu_ij (1 + 1/a)(s.g) s.
        let (p1, p2) = collide(&v1, &v2, &s, m, 1.0 / a);
        // Colliding (v1', v2') with the direct rule must give back (v1, v2); s.g' = -(s.g)/a < 0 means approach.
        let (b1, b2) = collide(&p1, &p2, &s, m, a);
        for k in 0..d {
            worst = worst.max((b1[k] - v1[k]).abs()).max((b2[k] - v2[k]).abs());
            worst_momentum = worst_momentum.max((m[0] * p1[k] + m[1] * p2[k] - m[0] * v1[k] - m[1] * v2[k]).abs());
        }
    }
    judge(
        worst < 1e-12 && worst_momentum < 1e-12,
        false,
        format!(
            "200 random collisions, d = 2..6: max |direct(restituting(v)) - v| = {worst:.1e}, momentum error {worst_momentum:.1e}"
        ),
    )
}

/// Eq. (2) [eq:2]: the factor alpha^{-2} is the Jacobian 1/alpha of (v1, v2) -> (v1', v2') times the ratio 1/alpha of
/// normal relative speeds.
pub fn gain_term_factor() -> Finding {
    let mut rng = Stream::new(2);
    let mut worst = 0.0f64;
    for _ in 0..50 {
        let d = 2 + (rng.next_f64() * 3.0) as usize;
        let s = unit(rng.vector(d));
        let m = [rng.uniform(0.1, 10.0), rng.uniform(0.1, 10.0)];
        let a = rng.uniform(0.05, 1.0);
        // The map is linear in (v1, v2): build its 2d x 2d matrix column by column.
        let n = 2 * d;
        let mut jac = nalgebra::DMatrix::<f64>::zeros(n, n);
        for col in 0..n {
            let mut x = vec![0.0; n];
            x[col] = 1.0;
            let (p1, p2) = collide(&x[..d], &x[d..], &s, m, 1.0 / a);
            for r in 0..d {
                jac[(r, col)] = p1[r];
                jac[(d + r, col)] = p2[r];
            }
        }
        let det = jac.determinant().abs();
        let (v1, v2) = (rng.vector(d), rng.vector(d));
        let (p1, p2) = collide(&v1, &v2, &s, m, 1.0 / a);
        let g: Vec<f64> = v1.iter().zip(&v2).map(|(x, y)| x - y).collect();
        let gp: Vec<f64> = p1.iter().zip(&p2).map(|(x, y)| x - y).collect();
        let speed_ratio = (dot(&s, &gp) / dot(&s, &g)).abs();
        worst = worst.max(relative(det * speed_ratio, a.powi(-2)));
    }
    judge(
        worst < 1e-12,
        false,
        format!("50 random maps, d = 2..4: max relative |J * |s.g'|/|s.g| - alpha^-2| = {worst:.1e}"),
    )
}

/// Mean square speed after one kick of eqs. [v1]-[v2] on an isotropic state with <v^2> = v2:
/// <v^2>' = (1 - eps)^2 v2 + d s^2 var_w, s^2 = xi_b^2 Delta t / m^lambda.
fn kicked_second_moment(v2: f64, one_minus_eps: f64, s2: f64, d: f64, var_w: f64) -> f64 {
    one_minus_eps.powi(2) * v2 + d * s2 * var_w
}

/// Eq. (5) [eq:5]: with the printed eps_i = exp(-gamma_b Delta t/m^beta) - 1 the "deterministic" factor 1 - eps_i
/// exceeds 1 and accelerates the particles, against the drift of eq. (10) [eq:10]; eps_i = 1 - exp(...) gives the drag.
pub fn drag_factor() -> Finding {
    let (gamma, m, beta, d): (f64, f64, f64, f64) = (0.1, 2.0, 1.0, 3.0);
    let v2 = 3.0;
    let fp_rate = -2.0 * gamma / m.powf(beta) * v2; // eq. (10) [eq:10]: d<v^2>/dt from the drift term
    let rate = |dt: f64, printed: bool| {
        let x: f64 = gamma * dt / m.powf(beta);
        let eps = if printed { x.neg_exp() - 1.0 } else { 1.0 - x.neg_exp() };
        (kicked_second_moment(v2, 1.0 - eps, 0.0, d, 1.0) - v2) / dt
    };
    let dt = 1e-6;
    let (printed, corrected) = (rate(dt, true), rate(dt, false));
    judge(
        relative(printed, fp_rate) < 1e-4,
        relative(corrected, fp_rate) < 1e-4,
        format!(
            "d<v^2>/dt from one kick (Delta t = 1e-6, gamma_b = 0.1, m = 2, <v^2> = 3): printed eps gives {printed:.6}, \
             eps = 1 - exp(-gamma_b Delta t/m^beta) gives {corrected:.6}, eq. (10) gives {fp_rate:.6}"
        ),
    )
}

trait NegExp {
    fn neg_exp(self) -> f64;
}
impl NegExp for f64 {
    fn neg_exp(self) -> f64 {
        (-self).exp()
    }
}

/// Eqs. [v2], (10) [eq:10]: the kick rule converges to the Fokker-Planck operator at O(Delta t) for the second and fourth
/// moments, for any distribution of w with zero mean and unit variance (Gaussian or uniform), not for the paper's
/// uniform w on (-1, 1) (variance 1/3), which gives one third of the noise.
pub fn fokker_planck_limit() -> Finding {
    let (gamma, xi2, m, beta, lam): (f64, f64, f64, f64, f64) = (0.1, 0.2, 2.0, 1.0, 2.0);
    let d = 3.0f64;
    let (v2, v4) = (3.0, 16.0); // moments of the state before the kick
    // Fourth moment of |a + s w| over w and the isotropic state: |a|^4 + 2 s^2 |a|^2 (2 + d) var + s^4 <|w|^4>.
    let kick = |dt: f64, var: f64, w4: f64| {
        let q = (-gamma * dt / m.powf(beta)).exp();
        let s2 = xi2 * dt / m.powf(lam);
        let second = kicked_second_moment(v2, q, s2, d, var);
        let fourth = q.powi(4) * v4 + 2.0 * (d + 2.0) * q * q * v2 * s2 * var + s2 * s2 * w4;
        ((second - v2) / dt, (fourth - v4) / dt)
    };
    // Eq. (10) [eq:10]: d<v^2>/dt = -2 gamma/m^beta <v^2> + d xi^2/m^lambda; d<v^4>/dt = -4 gamma/m^beta <v^4> + 2(d+2) xi^2/m^lambda <v^2>.
    let fp2 = -2.0 * gamma / m.powf(beta) * v2 + d * xi2 / m.powf(lam);
    let fp4 = -4.0 * gamma / m.powf(beta) * v4 + 2.0 * (d + 2.0) * xi2 / m.powf(lam) * v2;
    // <|w|^4> for i.i.d. components: d <w^4> + d(d-1) var^2; Gaussian <w^4> = 3, unit uniform 9/5, (-1, 1): 1/5.
    let w4 = |var: f64, w4c: f64| d * w4c + d * (d - 1.0) * var * var;
    let mut ok = true;
    let mut detail = String::new();
    // Moments of the uniform laws computed from their densities, not entered: unit variance is U(-sqrt3, sqrt3).
    let (unit_var, unit_w4) = uniform_moments(3f64.sqrt());
    for (name, var, w4c) in [("gaussian", 1.0, 3.0), ("uniform, unit variance", unit_var, unit_w4)] {
        let e = |dt: f64| {
            let (r2, r4) = kick(dt, var, w4(var, w4c));
            ((r2 - fp2).abs(), (r4 - fp4).abs())
        };
        let (a, b) = (e(1e-3), e(5e-4));
        let order2 = (a.0 / b.0).log2();
        let order4 = (a.1 / b.1).log2();
        ok &= (order2 - 1.0).abs() < 0.05 && (order4 - 1.0).abs() < 0.05;
        detail += &format!("{name}: error order in Delta t {order2:.3} (v^2), {order4:.3} (v^4); ");
    }
    // The paper's law of Sec. IV.A, uniform on (-1, 1): its moments from its density, then the noise input of the
    // kick relative to eq. (10) [eq:10]'s, against the variance 1/3 of U(-1, 1).
    let (paper_var, paper_w4) = uniform_moments(1.0);
    let (r2, _) = kick(1e-7, paper_var, w4(paper_var, paper_w4));
    let third = (r2 + 2.0 * gamma / m.powf(beta) * v2) / (d * xi2 / m.powf(lam));
    detail += &format!("uniform on (-1, 1): noise input {third:.4} of eq. (10)'s");
    ok &= (third - 1.0 / 3.0).abs() < 1e-6;
    judge(ok, false, detail)
}

/// (<w^2>, <w^4>) of one component uniform on (-a, a), by 3-point Gauss-Legendre quadrature of the density
/// 1/(2a) (exact for polynomials of degree <= 5).
fn uniform_moments(a: f64) -> (f64, f64) {
    let nodes = [(-(0.6f64).sqrt(), 5.0 / 9.0), (0.0, 8.0 / 9.0), ((0.6f64).sqrt(), 5.0 / 9.0)];
    // int_{-a}^{a} f(w) dw/(2a) = (1/2) sum_k weight_k f(a node_k).
    let moment = |p: i32| nodes.iter().map(|(x, w)| 0.5 * w * (a * x).powi(p)).sum::<f64>();
    (moment(2), moment(4))
}

/// Eq. (9) [eq:9]: f((v - v_st)/(1 - eps))(1-eps)^{-d} - f = -v_st.df/dv + ...: the printed first-order term has a "+"
/// sign. It averages to zero over w (zero mean), so eq. (10) [eq:10] is unaffected.
pub fn expansion_sign() -> Finding {
    // One dimension suffices: a Gaussian f, eps = 0, small v_st.
    let f = |v: f64| (-v * v).exp();
    let df = |v: f64| -2.0 * v * (-v * v).exp();
    let d2f = |v: f64| (4.0 * v * v - 2.0) * (-v * v).exp();
    let (v, s) = (0.7, 1e-3);
    let exact = f(v - s) - f(v);
    let printed = s * df(v) + 0.5 * s * s * d2f(v);
    let corrected = -s * df(v) + 0.5 * s * s * d2f(v);
    judge(
        (exact - printed).abs() < 1e-8,
        (exact - corrected).abs() < 1e-8,
        format!(
            "f = exp(-v^2), v = 0.7, v_st = 1e-3: exact change {exact:.6e}; printed expansion {printed:.6e} (error \
             {:.1e}); with -v_st.df/dv {corrected:.6e} (error {:.1e}, O(v_st^3))",
            (exact - printed).abs(),
            (exact - corrected).abs()
        ),
    )
}

/// Eq. [v3]: W(v'|v) = W(v|v') holds only without drag; the transition density of the rule (v1) is
/// W(v'|v) = (1/Delta t) s^{-d} P((v' - (1 - eps) v)/s).
pub fn transition_symmetry() -> Finding {
    let gauss = |w: f64| (-0.5 * w * w).exp() / (2.0 * std::f64::consts::PI).sqrt();
    let (q, s) = ((-0.1f64 * 0.01).exp(), 0.05); // 1 - eps with drag, kick width
    let (v, vp) = (0.4, 0.43);
    let forward = gauss((vp - q * v) / s) / s; // density of v' given v
    let backward = gauss((v - q * vp) / s) / s; // density of v given v'
    let no_drag = (gauss((vp - v) / s) / s, gauss((v - vp) / s) / s);
    judge(
        relative(forward, backward) < 1e-12,
        relative(no_drag.0, no_drag.1) < 1e-12,
        format!(
            "1D, Gaussian P, 1 - eps = {q:.6}, s = {s}: W(v'|v) = {forward:.6}, W(v|v') = {backward:.6} (unequal); \
             without drag both are {:.6}",
            no_drag.0
        ),
    )
}

/// Eqs. [v3bis], (7) [eq:7]: the gain term (1/Delta t) int dw P(w) (1-eps)^{-d} f((v - s w)/(1 - eps)) is the density
/// after one kick: for Gaussian f (variance a^2 per component) and Gaussian w, a Gaussian of variance
/// (1-eps)^2 a^2 + s^2. Checked by Gauss-Hermite-free quadrature (Simpson over w, d = 3 as a product).
pub fn bath_gain_term() -> Finding {
    let d = 3;
    let (q, s, a) = (0.97f64, 0.2f64, 0.8f64);
    let gauss1 = |x: f64, var: f64| (-0.5 * x * x / var).exp() / (2.0 * std::f64::consts::PI * var).sqrt();
    let v = [0.3, -0.5, 0.9];
    // Product over components of int dw P(w) (1/q) f1((v_k - s w)/q).
    let mut lhs = 1.0;
    for vk in v {
        let n = 4000;
        let (lo, hi) = (-12.0, 12.0);
        let h = (hi - lo) / n as f64;
        let g = |w: f64| gauss1(w, 1.0) * gauss1((vk - s * w) / q, a * a) / q;
        let mut sum = g(lo) + g(hi);
        for k in 1..n {
            sum += if k % 2 == 1 { 4.0 } else { 2.0 } * g(lo + k as f64 * h);
        }
        lhs *= sum * h / 3.0;
    }
    let rhs: f64 = v.iter().map(|vk| gauss1(*vk, q * q * a * a + s * s)).product();
    let _ = d;
    judge(
        relative(lhs, rhs) < 1e-10,
        false,
        format!("d = 3, 1-eps = {q}, s = {s}: gain density {lhs:.12e} vs kicked Gaussian {rhs:.12e}"),
    )
}

/// Eq. (4) [eq:4]: the bath term conserves the number of particles, int dv F_i = 0 (gain and loss both 1/Delta t).
pub fn bath_number_conservation() -> Finding {
    // Gain: (1/Delta t) int dv int dw P(w) (1-eps)^{-d} f((v - s w)/(1-eps)) = (1/Delta t) int f; loss: (1/Delta t) int f.
    let s = Sonine { d: 3, theta: 1.3, lambda: 0.2 };
    let q: f64 = 0.9;
    // int dv (1-eps)^{-d} f(v/(1-eps)) for the radial density, i.e. the scaled density's normalisation.
    let scaled = radial_integral(3, s.r_max() * q, |c| q.powi(-3) * s.value(c / q));
    let plain = s.moment(0);
    judge(
        relative(scaled, plain) < 1e-10,
        false,
        format!("int (1-eps)^-d f(v/(1-eps)) dv = {scaled:.12}, int f dv = {plain:.12}"),
    )
}

/// Eqs. (10) [eq:10]-(11) [eq:11]: for an Ornstein-Uhlenbeck Gaussian state the Fokker-Planck terms of eq. (11) [eq:11] equal the exact
/// time derivative of the Gaussian whose variance obeys d a^2/dt = -2 gamma/m^beta a^2 + xi^2/m^lambda.
pub fn kinetic_equation_bath_terms() -> Finding {
    let (gamma, xi2, m, beta, lam): (f64, f64, f64, f64, f64) = (0.3, 0.7, 1.7, 1.0, 2.0);
    let mut worst = 0.0f64;
    for d in 2..=5 {
        let df = d as f64;
        let a2: f64 = 0.6; // variance per component
        let f = |r: f64, a2: f64| (-0.5 * r * r / a2).exp() / (2.0 * std::f64::consts::PI * a2).powf(df / 2.0);
        let da2 = -2.0 * gamma / m.powf(beta) * a2 + xi2 / m.powf(lam);
        for r in [0.1, 0.5, 1.0, 1.7] {
            // d f / d a2 times d a2 / dt.
            let dfda = f(r, a2) * (r * r / (2.0 * a2 * a2) - df / (2.0 * a2));
            let dt_f = dfda * da2;
            // (gamma/m^beta) div(v f) + (xi^2 / 2 m^lambda) lap f, radially: div(v f) = d f + r f', lap f = f'' + (d-1) f'/r.
            let fp = f(r, a2) * (-r / a2);
            let fpp = f(r, a2) * (r * r / (a2 * a2) - 1.0 / a2);
            let rhs = gamma / m.powf(beta) * (df * f(r, a2) + r * fp)
                + xi2 / (2.0 * m.powf(lam)) * (fpp + (df - 1.0) * fp / r);
            worst = worst.max(relative(dt_f, rhs));
        }
    }
    judge(worst < 1e-12, false, format!("d = 2..5, four speeds each: max relative difference {worst:.1e}"))
}
