//! Bad or extreme input never panics and never yields a silent NaN (quickcheck over arbitrary numbers,
//! including NaN, infinities and negatives).

mod common;

use enskog::scene::{BathRecord, RestitutionRecord, Scene, SpeciesRecord};
use enskog::steady::{self, Approximation};
use quickcheck::{QuickCheck, TestResult};

#[allow(clippy::too_many_arguments)]
fn scene(phi: f64, m1: f64, m2: f64, s1: f64, x1: f64, alpha: f64, gamma_b: f64, xi_b2: f64, driven: bool) -> Scene {
    Scene {
        dimension: 3,
        volume_fraction: phi,
        species: vec![
            SpeciesRecord { mass: m1, diameter: s1, volume_share: None, mole_fraction: Some(x1) },
            SpeciesRecord { mass: m2, diameter: 1.0, volume_share: None, mole_fraction: Some(1.0 - x1) },
        ],
        restitution: RestitutionRecord { alpha: Some(alpha), a11: None, a22: None, a12: None },
        bath: driven.then_some(BathRecord { gamma_b, xi_b2, beta: 1.0, lambda: 2.0 }),
        contact: None,
        md: None,
        dsmc: None,
    }
}

/// Arbitrary f64 (quickcheck mixes in NaN, +-inf, 0, extremes) for every numeric field.
#[allow(clippy::too_many_arguments)]
fn never_panics_nor_nan(
    phi: f64,
    m1: f64,
    m2: f64,
    s1: f64,
    x1: f64,
    alpha: f64,
    gamma_b: f64,
    xi_b2: f64,
    driven: bool,
) -> TestResult {
    let s = scene(phi, m1, m2, s1, x1, alpha, gamma_b, xi_b2, driven);
    let outcome = std::panic::catch_unwind(|| match s.to_model() {
        Err(e) => {
            // A validation error names a field.
            let msg = e.to_string();
            msg.contains('`') || msg.contains("scene")
        }
        Ok(model) => match steady::solve(&model, Approximation::Sonine) {
            Ok(st) => {
                st.temperature_ratio.is_finite()
                    && st.lambda.iter().all(|l| l.is_finite())
                    && st.xi_star.is_none_or(f64::is_finite)
                    && st.temperature.is_none_or(f64::is_finite)
            }
            Err(e) => !e.to_string().contains("NaN"),
        },
    });
    match outcome {
        Ok(ok) => TestResult::from_bool(ok),
        Err(_) => TestResult::error("panicked"),
    }
}

#[test]
fn arbitrary_scenes_never_panic_nor_return_nan() {
    fn prop(state: (f64, f64, f64, f64), rest: (f64, f64, f64, f64), driven: bool) -> TestResult {
        never_panics_nor_nan(state.0, state.1, state.2, state.3, rest.0, rest.1, rest.2, rest.3, driven)
    }
    QuickCheck::new()
        .tests(2000)
        .quickcheck(prop as fn((f64, f64, f64, f64), (f64, f64, f64, f64), bool) -> TestResult);
}

/// Physically valid but extreme numbers (scaled into range) also never give NaN.
#[test]
fn valid_extreme_scenes_never_return_nan() {
    fn prop(a: u16, b: u16, c: u16, e: u16, f: u16, driven: bool) -> TestResult {
        let u = |v: u16| v as f64 / u16::MAX as f64;
        let phi = 0.5 * u(a);
        let m1 = 10f64.powf(-4.0 + 8.0 * u(b));
        let s1 = 10f64.powf(-1.5 + 3.0 * u(c));
        let x1 = 1e-7 + (1.0 - 2e-7) * u(e);
        let alpha = 1e-3 + (1.0 - 1e-3) * u(f);
        never_panics_nor_nan(phi, m1, 1.0, s1, x1, alpha, 0.1, 0.2, driven)
    }
    QuickCheck::new().tests(3000).quickcheck(prop as fn(u16, u16, u16, u16, u16, bool) -> TestResult);
}

/// A scene past the fluid range of its contact closure runs, with a warning that names the closure and its range
/// (phi = 0.74 gives g_ij ~ 36 from BMCSL); a fluid scene has none.
#[test]
fn dense_scenes_warn_that_the_contact_closure_is_extrapolated() {
    use enskog::model::Warning;
    let fig1 = common::scene("fig1");
    assert!(fig1.to_model().unwrap().warnings().is_empty());
    for (phi, past_rcp) in [(0.5, false), (0.74, true)] {
        let model = Scene { volume_fraction: phi, ..fig1.clone() }.to_model().unwrap();
        let warnings = model.warnings();
        assert_eq!(warnings.len(), 1, "phi = {phi}: {warnings:?}");
        let Warning::BeyondFluidRange { closure, range, .. } = &warnings[0];
        assert_eq!(closure.name(), "bmcsl");
        assert_eq!(range.freezing, 0.494);
        let text = warnings[0].to_string();
        assert!(text.contains("\"bmcsl\"") && text.contains("0.494") && text.contains("Hoover"), "{text}");
        assert_eq!(text.contains("also past random close packing"), past_rcp, "{text}");
        // The model still solves: a warning, not an error.
        assert!(steady::solve(&model, Approximation::Sonine).is_ok());
    }
    // Just below freezing: no warning.
    let below = Scene { volume_fraction: 0.49, ..fig1.clone() }.to_model().unwrap();
    assert!(below.warnings().is_empty());
    // Disks freeze later (0.70): 0.6 is a fluid, 0.75 is not.
    let disks =
        |phi: f64| Scene { dimension: 2, volume_fraction: phi, contact: None, ..fig1.clone() }.to_model().unwrap();
    assert!(disks(0.6).warnings().is_empty());
    let w = disks(0.75).warnings();
    assert_eq!(w.len(), 1);
    assert!(w[0].to_string().contains("\"disks\"") && w[0].to_string().contains("0.7"), "{}", w[0]);
}
