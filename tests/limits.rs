//! Known limits of the steady-state theory, as property tests.

mod common;

use common::{Composition, SceneSpec};
use enskog::model::Model;
use enskog::moments::closed;
use enskog::pair_correlation::{self, ContactModel};
use enskog::steady::{self, Approximation, System};
use nalgebra::SVector;
use proptest::prelude::*;

/// A binary scene from numbers (mole fractions, dilute or default contact model), through the shared builder.
#[allow(clippy::too_many_arguments)]
fn scene_text(
    d: usize,
    phi: f64,
    m: [f64; 2],
    sigma: [f64; 2],
    x1: f64,
    alpha: [f64; 3],
    bath: Option<[f64; 4]>,
    contact: Option<&'static str>,
) -> String {
    SceneSpec {
        dimension: d,
        volume_fraction: phi,
        mass: m,
        diameter: sigma,
        composition: Composition::MoleFraction(x1),
        alpha,
        bath,
        contact,
    }
    .toml()
}

fn model(text: &str) -> Model {
    common::model_from_toml(text)
}

/// van Noije & Ernst (1998): a2 of the one-component HCS.
fn a2_hcs(d: f64, a: f64) -> f64 {
    16.0 * (1.0 - a) * (1.0 - 2.0 * a * a) / (9.0 + 24.0 * d - a * (41.0 - 8.0 * d) + 30.0 * a * a * (1.0 - a))
}

/// van Noije & Ernst (1998): a2 of the one-component gas heated by white noise.
fn a2_white_noise(d: f64, a: f64) -> f64 {
    16.0 * (1.0 - a) * (1.0 - 2.0 * a * a) / (73.0 + 56.0 * d - 3.0 * a * (35.0 + 8.0 * d) + 30.0 * a * a * (1.0 - a))
}

/// One-component a2 with drag + noise, derived in `proofs/limit-mechanically-equal.md` from the two results of
/// van Noije & Ernst and the one-component cooling rate mu2^0 = pi^{(d-1)/2}(1-alpha^2)/(sqrt 2 Gamma(d/2)):
/// a2 = a_W / (1 + d gamma' (1 - a_W/a_H) / mu2^0), gamma' the drag rate in one-component reduced units
/// (mu2^0 carries the contact value g).
fn a2_drag_noise(d: usize, a: f64, gamma_one: f64, contact: f64) -> f64 {
    let df = d as f64;
    let mu20 = contact * enskog::mixture::appendix_prefactor(d) * (1.0 - a * a) / std::f64::consts::SQRT_2;
    let (aw, ah) = (a2_white_noise(df, a), a2_hcs(df, a));
    aw / (1.0 + df * gamma_one * (1.0 - aw / ah) / mu20)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// alpha = 1 with beta = 1, lambda = 2: T1 = T2 = xi_b^2/(2 gamma_b), lambda_i = 0, at any density and ratio.
    #[test]
    fn elastic_limit_has_bath_temperature_and_gaussians(
        d in 2usize..=3,
        phi in 0.001f64..0.4,
        log_mass_ratio in -3.0f64..3.0,
        log_size_ratio in -1.0f64..1.0,
        x1 in 0.01f64..0.99,
        gamma_b in 0.01f64..2.0,
        xi_b2 in 0.01f64..2.0,
    ) {
        let m = model(&scene_text(
            d, phi, [10f64.powf(log_mass_ratio), 1.0], [10f64.powf(log_size_ratio), 1.0], x1,
            [1.0; 3], Some([gamma_b, xi_b2, 1.0, 2.0]), None));
        let s = steady::solve(&m, Approximation::Sonine).unwrap();
        let t_bath = xi_b2 / (2.0 * gamma_b);
        prop_assert!((s.temperature_ratio - 1.0).abs() < 1e-10, "T1/T2 = {}", s.temperature_ratio);
        prop_assert!(s.lambda[0].abs() < 1e-10 && s.lambda[1].abs() < 1e-10, "lambda = {:?}", s.lambda);
        prop_assert!((s.temperature.unwrap() / t_bath - 1.0).abs() < 1e-10, "T = {:?} vs {}", s.temperature, t_bath);
    }

    /// Mechanically equal species: chi1 = 1, lambda_1 = lambda_2 = 2 a2 of the one-component theory (HCS,
    /// white noise, drag + noise), in d = 2..5 at any composition and density.
    #[test]
    fn mechanically_equal_species_reduce_to_one_component(
        d in 2usize..=5,
        alpha in 0.05f64..0.99,
        x1 in 0.01f64..0.99,
        phi in 0.0f64..0.2,
        gamma_b in 0.0f64..3.0,
    ) {
        // Stay away from alpha = 1/sqrt 2, where a2 = 0 and relative errors are meaningless.
        prop_assume!((alpha - std::f64::consts::FRAC_1_SQRT_2).abs() > 1e-3);
        let contact = if d <= 3 { None } else { Some("dilute") };
        let phi = if d <= 3 { phi.max(1e-4) } else { 0.01 };
        let base = |bath| scene_text(d, phi, [1.0; 2], [1.0; 2], x1, [alpha; 3], bath, contact);
        let df = d as f64;
        // HCS
        let s = steady::solve(&model(&base(None)), Approximation::Sonine).unwrap();
        prop_assert!((s.temperature_ratio - 1.0).abs() < 1e-10);
        for l in s.lambda {
            prop_assert!((l - 2.0 * a2_hcs(df, alpha)).abs() < 1e-10 * (1.0 + l.abs()), "HCS {l} vs {}", 2.0 * a2_hcs(df, alpha));
        }
        // white noise (gamma_b = 0) and drag + noise
        let driven = model(&base(Some([gamma_b, 1.0, 1.0, 2.0])));
        let s = steady::solve(&driven, Approximation::Sonine).unwrap();
        prop_assert!((s.temperature_ratio - 1.0).abs() < 1e-10);
        // gamma* = omega* xi*^{1/3} in mixture units; one-component units: v0' = v0/sqrt 2, m = 2 m̄ (beta = 1).
        let gamma_mix = s.omega_star.unwrap() * s.xi_star.unwrap().cbrt();
        let gamma_one = gamma_mix * std::f64::consts::SQRT_2 / 2.0;
        let expected = 2.0 * a2_drag_noise(d, alpha, gamma_one, driven.contact[0][0]);
        for l in s.lambda {
            prop_assert!((l - expected).abs() < 1e-10 * (1.0 + l.abs()), "driven {l} vs {expected}");
        }
    }

    /// Relabelling 1 <-> 2 leaves the physics unchanged.
    #[test]
    fn relabelling_species_is_a_symmetry(
        d in 2usize..=3,
        phi in 0.001f64..0.3,
        log_mass_ratio in -2.0f64..2.0,
        log_size_ratio in -0.7f64..0.7,
        x1 in 0.05f64..0.95,
        a in 0.3f64..1.0, b in 0.3f64..1.0, c in 0.3f64..1.0,
        driven in proptest::bool::ANY,
    ) {
        let bath = driven.then_some([0.1, 0.2, 1.0, 2.0]);
        let m = model(&scene_text(d, phi, [10f64.powf(log_mass_ratio), 1.0], [10f64.powf(log_size_ratio), 1.0], x1, [a, b, c], bath, None));
        let s = steady::solve(&m, Approximation::Sonine).unwrap();
        let r = steady::solve(&m.relabelled(), Approximation::Sonine).unwrap();
        prop_assert!((s.temperature_ratio * r.temperature_ratio - 1.0).abs() < 1e-10);
        prop_assert!((s.lambda[0] - r.lambda[1]).abs() < 1e-10 && (s.lambda[1] - r.lambda[0]).abs() < 1e-10);
        if driven {
            prop_assert!((s.xi_star.unwrap() / r.xi_star.unwrap() - 1.0).abs() < 1e-10);
        }
    }

    /// The tracer limit x1 -> 0 is continuous: x1 = 1e-9 and x1 = 1e-7 agree to O(x1).
    #[test]
    fn tracer_limit_is_continuous(
        log_mass_ratio in -2.0f64..2.0,
        log_size_ratio in -0.5f64..0.5,
        alpha in 0.5f64..1.0,
        phi in 0.001f64..0.3,
    ) {
        let at = |x1: f64| {
            let m = model(&scene_text(3, phi, [10f64.powf(log_mass_ratio), 1.0], [10f64.powf(log_size_ratio), 1.0], x1, [alpha; 3], Some([0.1, 0.2, 1.0, 2.0]), None));
            steady::solve(&m, Approximation::Sonine).unwrap()
        };
        let (a, b) = (at(1e-9), at(1e-7));
        // The dependence on x1 is smooth: differences are O(1e-7) times an O(1) sensitivity.
        prop_assert!((a.temperature_ratio / b.temperature_ratio - 1.0).abs() < 1e-5);
        prop_assert!((a.lambda[0] - b.lambda[0]).abs() < 1e-5);
        prop_assert!((a.lambda[1] - b.lambda[1]).abs() < 1e-5);
    }
}

/// The num-dual Jacobian of the steady equations equals central differences (to their O(h^2) error).
#[test]
fn automatic_jacobian_matches_central_differences() {
    let m = common::model("fig1");
    let sys = System::new(&m, Approximation::Sonine).unwrap();
    let f = |v: &SVector<f64, 4>| {
        let mut b = SVector::<f64, 4>::zeros();
        sys.residuals(v[0], &[v[1], v[2]], v[3], b.as_mut_slice());
        b
    };
    let x = SVector::from([-0.3, 0.05, -0.02, -0.4]);
    let (_, jac) = num_dual::jacobian(
        |v| {
            let mut b = v;
            sys.residuals(v[0], &[v[1], v[2]], v[3], b.as_mut_slice());
            b
        },
        &x,
    );
    let h = 1e-5;
    for k in 0..4 {
        let mut e = SVector::<f64, 4>::zeros();
        e[k] = h;
        let col = (f(&(x + e)) - f(&(x - e))) / (2.0 * h);
        for r in 0..4 {
            // Central differences: truncation O(h^2 f''') ~ 1e-10, round-off O(eps/h) ~ 1e-11.
            assert!((col[r] - jac[(r, k)]).abs() < 1e-8, "d F{r}/d x{k}: {} vs {}", col[r], jac[(r, k)]);
        }
    }
}

/// g_ij reduces to Carnahan-Starling (d = 3) and Henderson (d = 2) for one species.
#[test]
fn contact_values_reduce_to_one_component_forms() {
    for phi in [0.01, 0.1, 0.3, 0.45] {
        for (d, model_name, one) in
            [(3, "bmcsl", pair_correlation::carnahan_starling(phi)), (2, "disks", pair_correlation::henderson(phi))]
        {
            let m = model(&scene_text(d, phi, [1.0, 3.0], [0.7, 0.7], 0.3, [0.9; 3], None, Some(model_name)));
            for row in m.contact {
                for g in row {
                    assert!((g / one - 1.0).abs() < 1e-14, "d = {d}, phi = {phi}: {g} vs {one}");
                }
            }
        }
    }
    assert_eq!(ContactModel::default_for(3), Some(ContactModel::Bmcsl));
}

/// The general-d closed forms at d = 3 equal the hard-sphere forms with the numbers substituted
/// (pi^{(d-1)/2}/Gamma(d/2) = 2 sqrt(pi) for d = 3, = sqrt(pi) for d = 2), and at d = 4, 5 the general prefactor
/// equals its explicit value (pi^{3/2}/1 and pi^2/(3 sqrt(pi)/4)).
#[test]
fn general_dimension_prefactors_match_dedicated_values() {
    let pi = std::f64::consts::PI;
    let cases = [(2, pi.sqrt()), (3, 2.0 * pi.sqrt()), (4, pi.powf(1.5)), (5, pi * pi / (0.75 * pi.sqrt()))];
    for (d, value) in cases {
        assert!((enskog::mixture::appendix_prefactor(d) / value - 1.0).abs() < 1e-14, "d = {d}");
    }
    // Hard-sphere zeta10 (d = 3), written out: (2 sqrt(2 pi)/3) x1 g11 theta1^{-1/2} (1 - a11^2)
    // + (8 sqrt(pi)/3) x2 g12 mu21 ((1+theta)/theta)^{1/2} (1 + a12) theta2^{-1/2} [1 - mu21 (1+a12)(1+theta)/2].
    let m = model(&scene_text(3, 0.1, [2.0, 1.0], [1.0, 1.0], 0.4, [0.8, 0.7, 0.6], None, None));
    let p = m.collision_parameters();
    let chi1: f64 = 1.2;
    let c = closed::at_chi1(&p, chi1);
    let th: [f64; 2] = closed::thetas(&p, chi1);
    let t = th[0] / th[1];
    let mu21 = p.mu[1][0];
    let hs = 2.0 * (2.0 * pi).sqrt() / 3.0 * p.x[0] * p.g[0][0] * th[0].powf(-0.5) * (1.0 - 0.64)
        + 8.0 * pi.sqrt() / 3.0
            * p.x[1]
            * p.g[0][1]
            * mu21
            * ((1.0 + t) / t).sqrt()
            * 1.6
            * th[1].powf(-0.5)
            * (1.0 - 0.5 * mu21 * 1.6 * (1.0 + t));
    assert!((c.species[0].zeta0 / hs - 1.0).abs() < 1e-14);
}

/// The printed eqs. [lambda1]-[lambda2] fail the white-noise limit of van Noije & Ernst (finding, proofs/eq-lambda1.md).
#[test]
fn printed_cumulant_equations_fail_the_white_noise_limit() {
    let m = model(&scene_text(3, 0.01, [1.0; 2], [1.0; 2], 0.5, [0.8; 3], Some([0.0, 1.0, 1.0, 2.0]), None));
    let printed = steady::solve(&m, Approximation::Printed).unwrap();
    let audited = steady::solve(&m, Approximation::Sonine).unwrap();
    let expected = 2.0 * a2_white_noise(3.0, 0.8);
    assert!((audited.lambda[0] - expected).abs() < 1e-12);
    assert!((printed.lambda[0] - expected).abs() > 0.5, "printed lambda1 = {}", printed.lambda[0]);
}

// ---- The approximations beyond the first Sonine: the same limits through `steady::solve`. ----

const BEYOND: [Approximation; 2] = [Approximation::SonineNonlinear, Approximation::Sonine2];

/// The single-gas HCS of the linear second Sonine in closed form (docs/beyond-sonine.md Sec. 4, derived by
/// `docs/derivations/single_gas.py` from the same pair integrals; d = 2, 3): (a2, a3).
fn second_sonine_hcs(d: usize, a: f64) -> (f64, f64) {
    let pw = |k: i32| a.powi(k);
    let (n2, n3, den) = match d {
        3 => (
            1623.0 - 311.0 * a - 1206.0 * pw(2) - 842.0 * pw(3) - 4352.0 * pw(4) + 3072.0 * pw(5) - 240.0 * pw(6)
                + 240.0 * pw(7),
            -217.0 + 169.0 * a + 838.0 * pw(2) - 710.0 * pw(3) - 864.0 * pw(4) + 736.0 * pw(5) - 80.0 * pw(6)
                + 80.0 * pw(7),
            214357.0 - 172458.0 * a + 112155.0 * pw(2) + 25716.0 * pw(3) - 4410.0 * pw(4) - 84480.0 * pw(5)
                + 34800.0 * pw(6)
                - 5600.0 * pw(7)
                + 2800.0 * pw(8),
        ),
        2 => (
            849.0 - 321.0 * a - 30.0 * pw(2) - 738.0 * pw(3) - 3520.0 * pw(4) + 2880.0 * pw(5) - 240.0 * pw(6)
                + 240.0 * pw(7),
            -183.0 + 159.0 * a + 702.0 * pw(2) - 638.0 * pw(3) - 704.0 * pw(4) + 640.0 * pw(5) - 80.0 * pw(6)
                + 80.0 * pw(7),
            102195.0 - 128358.0 * a + 70017.0 * pw(2) + 9060.0 * pw(3) + 15950.0 * pw(4) - 74240.0 * pw(5)
                + 34800.0 * pw(6)
                - 5600.0 * pw(7)
                + 2800.0 * pw(8),
        ),
        _ => unreachable!("closed forms for d = 2, 3 only"),
    };
    (16.0 * (1.0 - a) * n2 / den, 128.0 * (1.0 - a) * n3 / den)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    /// Elastic limit for both closures: T1 = T2 = T_bath, lambda_i = 0 and a3_i = 0.
    #[test]
    fn beyond_sonine_elastic_limit(
        d in 2usize..=3,
        phi in 0.001f64..0.4,
        log_mass_ratio in -3.0f64..3.0,
        log_size_ratio in -1.0f64..1.0,
        x1 in 0.01f64..0.99,
        gamma_b in 0.01f64..2.0,
        xi_b2 in 0.01f64..2.0,
    ) {
        let m = model(&scene_text(
            d, phi, [10f64.powf(log_mass_ratio), 1.0], [10f64.powf(log_size_ratio), 1.0], x1,
            [1.0; 3], Some([gamma_b, xi_b2, 1.0, 2.0]), None));
        let t_bath = xi_b2 / (2.0 * gamma_b);
        for approximation in BEYOND {
            let s = steady::solve(&m, approximation).unwrap();
            prop_assert!((s.temperature_ratio - 1.0).abs() < 1e-10, "{approximation:?}: T1/T2 = {}", s.temperature_ratio);
            prop_assert!(s.lambda[0].abs() < 1e-10 && s.lambda[1].abs() < 1e-10, "{approximation:?}: {:?}", s.lambda);
            let a3 = s.a3.unwrap_or([0.0; 2]);
            prop_assert!(a3[0].abs() < 1e-10 && a3[1].abs() < 1e-10, "{approximation:?}: a3 = {a3:?}");
            prop_assert!((s.temperature.unwrap() / t_bath - 1.0).abs() < 1e-10);
        }
    }

    /// Mechanically equal species are one gas for both closures, in d = 2..5, undriven (HCS), pure noise
    /// (gamma_b = 0) and drag + noise: chi_1 = 1, lambda_1 = lambda_2, a3_1 = a3_2, independent of the
    /// composition (against x1 = 1/2). In the HCS, d = 2, 3, the second Sonine equals the closed-form
    /// single-gas solution, which is density independent.
    #[test]
    fn beyond_sonine_equal_species_are_one_gas(
        d in 2usize..=5,
        alpha in 0.3f64..0.99,
        x1 in 0.01f64..0.99,
        phi in 0.0f64..0.2,
        gamma_b in prop_oneof![Just(0.0), 0.0f64..3.0],
        driven in proptest::bool::ANY,
    ) {
        let contact = if d <= 3 { None } else { Some("dilute") };
        let phi = if d <= 3 { phi.max(1e-4) } else { 0.01 };
        let bath = driven.then_some([gamma_b, 1.0, 1.0, 2.0]);
        let at = |x1: f64, approximation| {
            steady::solve(&model(&scene_text(d, phi, [1.0; 2], [1.0; 2], x1, [alpha; 3], bath, contact)), approximation)
                .unwrap()
        };
        for approximation in BEYOND {
            let (s, half) = (at(x1, approximation), at(0.5, approximation));
            let a3 = s.a3.unwrap_or([0.0; 2]);
            prop_assert!((s.temperature_ratio - 1.0).abs() < 1e-10, "{approximation:?}: {}", s.temperature_ratio);
            prop_assert!((s.lambda[0] - s.lambda[1]).abs() < 1e-10, "{approximation:?}: {:?}", s.lambda);
            prop_assert!((a3[0] - a3[1]).abs() < 1e-10, "{approximation:?}: {a3:?}");
            prop_assert!((s.lambda[0] - half.lambda[0]).abs() < 1e-10, "{approximation:?}: {:?} vs {:?}", s.lambda, half.lambda);
            prop_assert!((a3[0] - half.a3.unwrap_or([0.0; 2])[0]).abs() < 1e-10);
            if approximation == Approximation::Sonine2 && !driven && d <= 3 {
                let (a2, a3_ref) = second_sonine_hcs(d, alpha);
                prop_assert!((s.lambda[0] / 2.0 - a2).abs() < 1e-10, "d={d} alpha={alpha}: a2 {} vs {a2}", s.lambda[0] / 2.0);
                prop_assert!((a3[0] - a3_ref).abs() < 1e-10, "d={d} alpha={alpha}: a3 {} vs {a3_ref}", a3[0]);
            }
        }
    }

    /// Relabelling 1 <-> 2 for both closures (a3 swaps with lambda), outcome included: both labellings are
    /// solved, or neither. Neither only for the non-linear closure in the HCS where the linear one has
    /// max |lambda_i| > 0.5: its branch ends in a fold there (docs/beyond-sonine.md; in 20 000 random cases of
    /// this domain 8 such, all at max |lambda_i| >= 0.63; the case saved in limits.proptest-regressions is one).
    #[test]
    fn beyond_sonine_relabelling_is_a_symmetry(
        d in 2usize..=3,
        phi in 0.001f64..0.3,
        log_mass_ratio in -1.5f64..1.5,
        log_size_ratio in -0.7f64..0.7,
        x1 in 0.05f64..0.95,
        a in 0.5f64..1.0, b in 0.5f64..1.0, c in 0.5f64..1.0,
        driven in proptest::bool::ANY,
    ) {
        let bath = driven.then_some([0.1, 0.2, 1.0, 2.0]);
        let m = model(&scene_text(d, phi, [10f64.powf(log_mass_ratio), 1.0], [10f64.powf(log_size_ratio), 1.0], x1, [a, b, c], bath, None));
        for approximation in BEYOND {
            let (s, r) = match (steady::solve(&m, approximation), steady::solve(&m.relabelled(), approximation)) {
                (Ok(s), Ok(r)) => (s, r),
                (Err(e), Err(_)) => {
                    let linear = steady::solve(&m, Approximation::Sonine).unwrap();
                    let big = linear.lambda[0].abs().max(linear.lambda[1].abs());
                    prop_assert!(approximation == Approximation::SonineNonlinear && !driven && big > 0.5,
                        "{approximation:?} (driven {driven}) failed at linear max |lambda| = {big}: {e}");
                    continue;
                }
                (s, r) => return Err(TestCaseError::fail(format!("{approximation:?}: one labelling solved: {:?} vs {:?}",
                    s.map(|s| s.temperature_ratio), r.map(|r| r.temperature_ratio)))),
            };
            prop_assert!((s.temperature_ratio * r.temperature_ratio - 1.0).abs() < 1e-10);
            prop_assert!((s.lambda[0] - r.lambda[1]).abs() < 1e-10 && (s.lambda[1] - r.lambda[0]).abs() < 1e-10);
            let (sa, ra) = (s.a3.unwrap_or([0.0; 2]), r.a3.unwrap_or([0.0; 2]));
            prop_assert!((sa[0] - ra[1]).abs() < 1e-10 && (sa[1] - ra[0]).abs() < 1e-10, "{sa:?} vs {ra:?}");
            if driven {
                prop_assert!((s.xi_star.unwrap() / r.xi_star.unwrap() - 1.0).abs() < 1e-10);
            }
        }
    }

    /// The tracer limit is continuous for both closures: x1 = 1e-9 and 1e-7 agree to O(x1).
    #[test]
    fn beyond_sonine_tracer_limit_is_continuous(
        log_mass_ratio in -2.0f64..2.0,
        log_size_ratio in -0.5f64..0.5,
        alpha in 0.5f64..1.0,
        phi in 0.001f64..0.3,
    ) {
        for approximation in BEYOND {
            let at = |x1: f64| {
                let m = model(&scene_text(3, phi, [10f64.powf(log_mass_ratio), 1.0], [10f64.powf(log_size_ratio), 1.0], x1, [alpha; 3], Some([0.1, 0.2, 1.0, 2.0]), None));
                steady::solve(&m, approximation).unwrap()
            };
            let (a, b) = (at(1e-9), at(1e-7));
            prop_assert!((a.temperature_ratio / b.temperature_ratio - 1.0).abs() < 1e-5);
            prop_assert!((a.lambda[0] - b.lambda[0]).abs() < 1e-5 && (a.lambda[1] - b.lambda[1]).abs() < 1e-5);
            let (aa, ba) = (a.a3.unwrap_or([0.0; 2]), b.a3.unwrap_or([0.0; 2]));
            prop_assert!((aa[0] - ba[0]).abs() < 1e-5 && (aa[1] - ba[1]).abs() < 1e-5);
        }
    }
}

/// The closed-form reference of the single-gas test above can fail: it is not the first-Sonine value
/// (van Noije & Ernst), from which the second Sonine differs by more than the tolerance at alpha = 0.5.
#[test]
fn second_sonine_single_gas_reference_is_not_the_first_sonine() {
    let m = model(&scene_text(3, 0.01, [1.0; 2], [1.0; 2], 0.5, [0.5; 3], None, None));
    let s = steady::solve(&m, Approximation::Sonine2).unwrap();
    let (a2, _) = second_sonine_hcs(3, 0.5);
    assert!((s.lambda[0] / 2.0 - a2).abs() < 1e-10);
    assert!((a2 - a2_hcs(3.0, 0.5)).abs() > 1e-3, "{a2} vs {}", a2_hcs(3.0, 0.5));
}

/// The num-dual Jacobians of the second-Sonine steady systems (driven: 6 equations in ln tau, lambda, ln xi*,
/// a3; HCS: 5) and of the non-linear closure equal central differences.
#[test]
fn beyond_sonine_jacobians_match_central_differences() {
    fn check<const N: usize>(f: impl Fn(&[num_dual::Dual64; N]) -> [num_dual::Dual64; N], x: [f64; N]) {
        let value = |v: [f64; N]| f(&v.map(num_dual::Dual64::from)).map(|d| d.re);
        let h = 1e-5;
        for k in 0..N {
            let mut seeded = x.map(num_dual::Dual64::from);
            seeded[k].eps = 1.0;
            let ad = f(&seeded);
            let (mut up, mut dn) = (x, x);
            up[k] += h;
            dn[k] -= h;
            let (fu, fd) = (value(up), value(dn));
            for r in 0..N {
                let cd = (fu[r] - fd[r]) / (2.0 * h);
                assert!((cd - ad[r].eps).abs() < 1e-8 * (1.0 + cd.abs()), "dF{r}/dx{k}: {cd} vs {}", ad[r].eps);
            }
        }
        let any = (0..N).any(|k| {
            let mut seeded = x.map(num_dual::Dual64::from);
            seeded[k].eps = 1.0;
            f(&seeded).iter().filter(|d| d.eps.abs() > 1e-6).count() >= N / 2
        });
        assert!(any);
    }
    let driven = common::model("fig1");
    let sys = System::new(&driven, Approximation::Sonine2).unwrap();
    check(
        |v: &[num_dual::Dual64; 6]| {
            let mut f = *v;
            sys.residuals(v[0], &[v[1], v[2], v[4], v[5]], v[3], &mut f);
            f
        },
        [-0.3, 0.05, -0.02, -0.4, 0.01, -0.03],
    );
    let mut scene = common::scene("fig1");
    scene.bath = None;
    let hcs = scene.to_model().unwrap();
    let sys = System::new(&hcs, Approximation::Sonine2).unwrap();
    check(
        |v: &[num_dual::Dual64; 5]| {
            let mut f = *v;
            sys.residuals(v[0], &[v[1], v[2], v[3], v[4]], v[0] * 0.0, &mut f);
            f
        },
        [-0.3, 0.05, -0.02, 0.01, -0.03],
    );
    let sys = System::new(&driven, Approximation::SonineNonlinear).unwrap();
    check(
        |v: &[num_dual::Dual64; 4]| {
            let mut f = *v;
            sys.residuals(v[0], &[v[1], v[2]], v[3], &mut f);
            f
        },
        [-0.3, 0.05, -0.02, -0.4],
    );
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    /// Physically valid but extreme scenes (as tests/robustness.rs for the paper's closure) never panic nor
    /// return NaN with the closures beyond the first Sonine: a finite state or a typed error.
    #[test]
    fn beyond_sonine_extreme_scenes_never_return_nan(
        phi in 0.0f64..0.5,
        log_m1 in -4.0f64..4.0,
        log_s1 in -1.5f64..1.5,
        x1 in 1e-7f64..(1.0 - 1e-7),
        alpha in 1e-3f64..1.0,
        driven in proptest::bool::ANY,
    ) {
        let bath = driven.then_some([0.1, 0.2, 1.0, 2.0]);
        let text = scene_text(3, phi.max(1e-6), [10f64.powf(log_m1), 1.0], [10f64.powf(log_s1), 1.0], x1, [alpha; 3], bath, None);
        let Ok(scene) = enskog::scene::Scene::from_toml(&text) else { return Ok(()) };
        let Ok(m) = scene.to_model() else { return Ok(()) };
        for approximation in BEYOND {
            let outcome = std::panic::catch_unwind(|| steady::solve(&m, approximation));
            prop_assert!(outcome.is_ok(), "{approximation:?} panicked on {text}");
            match outcome.unwrap() {
                Ok(s) => {
                    let finite = s.temperature_ratio.is_finite()
                        && s.lambda.iter().all(|l| l.is_finite())
                        && s.a3.is_none_or(|a| a.iter().all(|v| v.is_finite()))
                        && s.xi_star.is_none_or(f64::is_finite);
                    prop_assert!(finite, "{approximation:?}: non-finite state {s:?}");
                }
                Err(e) => prop_assert!(!e.to_string().contains("NaN"), "{approximation:?}: {e}"),
            }
        }
    }
}
