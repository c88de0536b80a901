//! Cost against accuracy of the steady solver: for each Newton tolerance, the error of (T1/T2, lambda1, lambda2,
//! xi*) against the default 1e-13 solve, the iterations and the median time of a cold start. Prints a Markdown
//! table (docs/performance.md).
//!
//! `cargo run --release --example steady_cost`

use std::time::Instant;

use enskog::newton::NewtonOptions;
use enskog::scene::Scene;
use enskog::steady::{self, Approximation};

fn main() {
    let model = Scene::default_scene().to_model().unwrap();
    let reference = steady::solve(&model, Approximation::Sonine).unwrap();
    println!("| tolerance | iterations | evaluations | max error (T1/T2, lambda_i, ln xi*) | median time (us) |");
    println!("|---|---:|---:|---:|---:|");
    for tolerance in [1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-13] {
        let options = NewtonOptions { tolerance, ..NewtonOptions::default() };
        let s = steady::solve_with(&model, Approximation::Sonine, &options).unwrap();
        let error = [
            (s.temperature_ratio - reference.temperature_ratio).abs(),
            (s.lambda[0] - reference.lambda[0]).abs(),
            (s.lambda[1] - reference.lambda[1]).abs(),
            (s.xi_star.unwrap() / reference.xi_star.unwrap()).ln().abs(),
        ]
        .into_iter()
        .fold(0.0f64, f64::max);
        let mut times: Vec<f64> = (0..2001)
            .map(|_| {
                let start = Instant::now();
                std::hint::black_box(
                    steady::solve_with(std::hint::black_box(&model), Approximation::Sonine, &options).unwrap(),
                );
                start.elapsed().as_secs_f64() * 1e6
            })
            .collect();
        times.sort_by(f64::total_cmp);
        println!(
            "| {tolerance:.0e} | {} | {} | {error:.1e} | {:.2} |",
            s.iterations,
            s.evaluations,
            times[times.len() / 2]
        );
    }
}
