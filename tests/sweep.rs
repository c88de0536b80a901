//! Parameter sweeps (theory lines of Figs. 3-5).

mod common;

use enskog::steady::Approximation;
use enskog::sweep::{self, Parameter};

#[test]
fn mass_ratio_sweep_passes_through_equal_species() {
    let scene = common::scene("fig1");
    let values = sweep::values(0.5, 2.0, 3, true).unwrap();
    assert!((values[1] - 1.0).abs() < 1e-15);
    let points = sweep::run(&scene, Parameter::MassRatio, &values, Approximation::Sonine).unwrap();
    // m1 = m2, same size and alpha: mechanically equal species have T1 = T2 and lambda1 = lambda2.
    assert!((points[1].temperature_ratio.unwrap() - 1.0).abs() < 1e-12);
    assert!((points[1].lambda1.unwrap() - points[1].lambda2.unwrap()).abs() < 1e-12);
    // With beta = 1, lambda = 2 the lighter species is the hotter one (the drag acts as gamma_b/m_i).
    assert!(points[0].temperature_ratio.unwrap() > 1.0 && points[2].temperature_ratio.unwrap() < 1.0);
}

#[test]
fn sweep_points_equal_single_solves() {
    let scene = common::scene("fig1");
    let points = sweep::run(&scene, Parameter::Alpha, &[0.8, 0.95], Approximation::Sonine).unwrap();
    let mut s = scene.clone();
    s.restitution.alpha = Some(0.8);
    let direct = enskog::steady::solve(&s.to_model().unwrap(), Approximation::Sonine).unwrap();
    assert_eq!(points[0].temperature_ratio, Some(direct.temperature_ratio));
}

#[test]
fn invalid_sweep_values_name_the_field() {
    let scene = common::scene("fig1");
    let err = sweep::run(&scene, Parameter::Alpha, &[1.2], Approximation::Sonine).unwrap_err();
    assert!(err.to_string().contains("restitution.alpha"), "{err}");
    assert!(sweep::values(0.0, 1.0, 5, true).is_err());
    assert!(sweep::values(0.1, 1.0, 1, false).is_err());
}
