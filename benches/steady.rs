//! Closed forms in f64 and in the dual type, and cold-start steady solves (the second-Sonine target is
//! `steady_cold_start_sonine2` <= 20 us). Run: `cargo bench --bench steady`.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use enskog::moments::closed;
use enskog::scene::Scene;
use enskog::steady::{self, Approximation};
use num_dual::DualSVec64;

fn benches(c: &mut Criterion) {
    let model = Scene::default_scene().to_model().unwrap();
    let p = model.collision_parameters();
    c.bench_function("closed_form_f64", |b| b.iter(|| closed::at_chi1(black_box(&p), black_box(0.96))));
    let chi1 = DualSVec64::<4>::from_re(0.96).derivative(0);
    c.bench_function("closed_form_dual4", |b| b.iter(|| closed::at_chi1(black_box(&p), black_box(chi1))));
    c.bench_function("steady_cold_start_sonine", |b| {
        b.iter(|| steady::solve(black_box(&model), Approximation::Sonine).unwrap())
    });
    // The closures beyond the first Sonine, cold start (System built, closure tables included).
    c.bench_function("steady_cold_start_sonine_nonlinear", |b| {
        b.iter(|| steady::solve(black_box(&model), Approximation::SonineNonlinear).unwrap())
    });
    c.bench_function("steady_cold_start_sonine2", |b| {
        b.iter(|| steady::solve(black_box(&model), Approximation::Sonine2).unwrap())
    });
    c.bench_function("steady_cold_start_maxwellian", |b| {
        b.iter(|| steady::solve(black_box(&model), Approximation::Maxwellian).unwrap())
    });
    let hcs = {
        let mut s = Scene::default_scene();
        s.bath = None;
        s.to_model().unwrap()
    };
    c.bench_function("hcs_cold_start_sonine", |b| {
        b.iter(|| steady::solve(black_box(&hcs), Approximation::Sonine).unwrap())
    });
    c.bench_function("hcs_cold_start_sonine2", |b| {
        b.iter(|| steady::solve(black_box(&hcs), Approximation::Sonine2).unwrap())
    });
}

criterion_group!(group, benches);
criterion_main!(group);
