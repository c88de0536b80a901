//! Cost against accuracy of the steady solver with the closures beyond the first Sonine: for each
//! Newton tolerance, the error of (T1/T2, lambda_i, ln xi*, a3_i) against the default 1e-13 solve, the
//! iterations and evaluations (Maxwellian stage included) and the median wall time of 2001 cold starts
//! (`steady::solve_with`, System and closure tables built each time), for the paper's, the non-linear and the
//! second-Sonine closures at the Fig. 1 mixture. Prints Markdown tables (docs/performance.md).
//!
//! `cargo run --release --example beyond_sonine_cost`

use std::time::Instant;

use enskog::newton::NewtonOptions;
use enskog::scene::Scene;
use enskog::steady::{self, Approximation};

fn main() {
    let model = Scene::default_scene().to_model().unwrap();
    for approximation in [Approximation::Sonine, Approximation::SonineNonlinear, Approximation::Sonine2] {
        let reference = steady::solve(&model, approximation).unwrap();
        println!("\n{approximation:?}\n");
        println!(
            "| tolerance | iterations | evaluations | max error (T1/T2, lambda_i, ln xi*, a3_i) | median time (us) |"
        );
        println!("|---|---:|---:|---:|---:|");
        for tolerance in [1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-13] {
            let options = NewtonOptions { tolerance, ..NewtonOptions::default() };
            let s = steady::solve_with(&model, approximation, &options).unwrap();
            let (a3, a3_ref) = (s.a3.unwrap_or([0.0; 2]), reference.a3.unwrap_or([0.0; 2]));
            let error = [
                (s.temperature_ratio - reference.temperature_ratio).abs(),
                (s.lambda[0] - reference.lambda[0]).abs(),
                (s.lambda[1] - reference.lambda[1]).abs(),
                (s.xi_star.unwrap() / reference.xi_star.unwrap()).ln().abs(),
                (a3[0] - a3_ref[0]).abs(),
                (a3[1] - a3_ref[1]).abs(),
            ]
            .into_iter()
            .fold(0.0f64, f64::max);
            let mut times: Vec<f64> = (0..2001)
                .map(|_| {
                    let start = Instant::now();
                    std::hint::black_box(
                        steady::solve_with(std::hint::black_box(&model), approximation, &options).unwrap(),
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
}
