//! Convergence of the Sonine series in the order K (docs/beyond-sonine.md, Sec. 11): a_k against K for the
//! Fig. 1 state, the Figs. 3-5 states of the quick preset (`reproduce::figure::scene`), the HCS in d = 2 and 3,
//! and alpha from 1 down to where the series stops converging. Prints Markdown tables; with `--plot DIR`
//! writes the figures (SVG and PNG). Run:
//! `cargo run --release --example sonine_convergence -- --plot docs/figures/beyond-sonine`.

use std::path::PathBuf;

use enskog::newton::NewtonOptions;
use enskog::report::plot::{Chart, Series, Style, write_chart};
use enskog::reproduce::figure::{Figure, Preset, PresetName, points, scene};
use enskog::scene::Scene;
use enskog::steady::{self, Approximation, SteadyState};
use enskog::sweep::Parameter;

const TOP: usize = 8;

fn solve(scene: &Scene, order: usize) -> enskog::Result<SteadyState> {
    let model = scene.to_model()?;
    steady::solve_order(&model, Approximation::SonineN, Some(order), &NewtonOptions::default())
}

/// (T1/T2, lambda_1, lambda_2, a3_1, a3_2) of a state (a3 = 0 at K = 2).
fn observables(s: &SteadyState) -> [f64; 5] {
    let a3 = s.a3.unwrap_or([0.0; 2]);
    [s.temperature_ratio, s.lambda[0], s.lambda[1], a3[0], a3[1]]
}

/// The states of orders 2..=TOP (None where Newton fails).
fn ladder(scene: &Scene) -> Vec<Option<SteadyState>> {
    (2..=TOP).map(|k| solve(scene, k).ok()).collect()
}

fn fmt(x: f64) -> String {
    format!("{x:.6}")
}

fn state_table(title: &str, states: &[Option<SteadyState>]) -> String {
    let mut out = format!(
        "\n**{title}**\n\n| K | T1/T2 | λ_1 | λ_2 | a3_1 | a3_2 | a_K^(1) | a_K^(2) | Newton it. |\n|---|---|---|---|---|---|---|---|---|\n"
    );
    for (k, s) in (2..).zip(states) {
        match s {
            Some(s) => {
                let o = observables(s);
                let a = s.sonine_coefficients.as_ref().expect("sonine-n");
                out += &format!(
                    "| {k} | {} | {} | {} | {} | {} | {:.3e} | {:.3e} | {} |\n",
                    fmt(o[0]),
                    fmt(o[1]),
                    fmt(o[2]),
                    fmt(o[3]),
                    fmt(o[4]),
                    a[0][k - 2],
                    a[1][k - 2],
                    s.iterations
                );
            }
            None => out += &format!("| {k} | no convergence | | | | | | | |\n"),
        }
    }
    out
}

/// max over states and the five observables of |q_K - q_TOP| for each K (None if a state fails at K or TOP).
fn distance_to_top(all: &[Vec<Option<SteadyState>>]) -> Vec<Option<f64>> {
    (2..=TOP)
        .map(|k| {
            let mut worst: f64 = 0.0;
            for states in all {
                let (Some(a), Some(b)) = (&states[k - 2], &states[TOP - 2]) else { return None };
                let (qa, qb) = (observables(a), observables(b));
                for n in 0..5 {
                    worst = worst.max((qa[n] - qb[n]).abs());
                }
            }
            Some(worst)
        })
        .collect()
}

fn hcs(dimension: usize) -> Scene {
    let mut s = Scene::default_scene();
    s.bath = None;
    s.dimension = dimension as i64;
    s.contact = None;
    s
}

fn alpha_scan(base: &Scene, label: &str, alphas: &[f64], charts: &mut Vec<(String, Chart)>) -> String {
    let mut out = format!(
        "\n**α scan, {label}**: λ_2 at K = 2, 3, 4, 6, 8 and abs a_8^(2) at K = 8 (– : Newton fails)\n\n| α | K = 2 | 3 | 4 | 6 | 8 | abs a_8^(2) | abs(λ_2(8) − λ_2(6)) |\n|---|---|---|---|---|---|---|---|\n"
    );
    let mut series = Vec::new();
    for &alpha in alphas {
        let scene = Parameter::Alpha.apply(base, alpha).expect("valid alpha");
        let states = ladder(&scene);
        let l2 = |k: usize| states[k - 2].as_ref().map(|s| s.lambda[1]);
        let cell = |k: usize| l2(k).map_or("–".to_string(), fmt);
        let last = states[TOP - 2].as_ref().map(|s| s.sonine_coefficients.as_ref().unwrap()[1][TOP - 2].abs());
        let step = match (l2(TOP), l2(TOP - 2)) {
            (Some(a), Some(b)) => format!("{:.1e}", (a - b).abs()),
            _ => "–".into(),
        };
        out += &format!(
            "| {alpha} | {} | {} | {} | {} | {} | {} | {step} |\n",
            cell(2),
            cell(3),
            cell(4),
            cell(6),
            cell(8),
            last.map_or("–".into(), |x| format!("{x:.2e}"))
        );
        if let Some(s) = &states[TOP - 2] {
            let a = &s.sonine_coefficients.as_ref().unwrap()[1];
            series.push(Series {
                label: format!("α = {alpha}"),
                points: a
                    .iter()
                    .enumerate()
                    .filter(|(_, x)| x.abs() > 0.0)
                    .map(|(k, x)| ((k + 2) as f64, x.abs()))
                    .collect(),
                style: Style::Line,
            });
        }
    }
    charts.push((
        format!(
            "sonine_n_coefficients_{}",
            label.chars().filter(|c| c.is_ascii_alphanumeric()).collect::<String>().to_lowercase()
        ),
        Chart {
            title: format!("|a_k| of species 2 at K = 8, {label}"),
            x_label: "k".into(),
            y_label: "|a_k^(2)|".into(),
            log_x: false,
            log_y: true,
            series,
        },
    ));
    out
}

fn main() -> enskog::Result<()> {
    let args: Vec<String> = std::env::args().collect();
    let plot = args.iter().position(|a| a == "--plot").map(|i| PathBuf::from(&args[i + 1]));
    let started = std::time::Instant::now();
    let mut charts = Vec::new();
    let fig1 = Scene::default_scene();
    let fig1_states = ladder(&fig1);
    println!("{}", state_table("Fig. 1 state (m1/m2 = 10, α = 0.9, φ = 0.00785, driven)", &fig1_states));
    let mut hcs_states = Vec::new();
    for d in [3, 2] {
        let states = ladder(&hcs(d));
        println!("{}", state_table(&format!("HCS, d = {d} (the Fig. 1 mixture without a bath)"), &states));
        hcs_states.push(states);
    }
    let preset = Preset::of(PresetName::Quick);
    let mut figure_states = Vec::new();
    let mut n_points = 0;
    for figure in [Figure::Fig3, Figure::Fig4, Figure::Fig5] {
        for point in points(figure, &preset).iter().filter(|p| p.simulated) {
            figure_states.push(ladder(&scene(point, &preset)?));
            n_points += 1;
        }
    }
    let mut all = vec![fig1_states.clone()];
    all.extend(hcs_states.iter().cloned());
    all.extend(figure_states.iter().cloned());
    println!(
        "\n**Distance to K = {TOP}**: max over the Fig. 1 state, the two HCS and the {n_points} simulated points of Figs. 3–5 (quick preset) of abs(q_K − q_{TOP}), q ∈ {{T1/T2, λ_1, λ_2, a3_1, a3_2}}\n\n| K | max abs(q_K − q_{TOP}) |\n|---|---|"
    );
    let distances = distance_to_top(&all);
    for (k, d) in (2..).zip(&distances) {
        println!("| {k} | {} |", d.map_or("a state failed".into(), |x| format!("{x:.2e}")));
    }
    let driven = alpha_scan(&fig1, "Fig. 1 mixture, driven", &[1.0, 0.9, 0.7, 0.5, 0.3, 0.2, 0.1], &mut charts);
    println!("{driven}");
    let undriven = alpha_scan(&hcs(3), "HCS, d = 3", &[0.9, 0.7, 0.5, 0.3, 0.2, 0.1], &mut charts);
    println!("{undriven}");
    let undriven2 = alpha_scan(&hcs(2), "HCS, d = 2", &[0.9, 0.7, 0.5, 0.3, 0.2, 0.1], &mut charts);
    println!("{undriven2}");
    let conv = Chart {
        title: "Distance of the order-K state to K = 8 (all states)".into(),
        x_label: "K".into(),
        y_label: "max |q_K − q_8|".into(),
        log_x: false,
        log_y: true,
        series: vec![Series {
            label: "T1/T2, λ_i, a3_i".into(),
            points: (2..).zip(&distances).filter_map(|(k, d)| d.filter(|x| *x > 0.0).map(|x| (k as f64, x))).collect(),
            style: Style::Line,
        }],
    };
    charts.push(("sonine_n_distance_to_top".into(), conv));
    if let Some(dir) = plot {
        std::fs::create_dir_all(&dir)
            .map_err(|e| enskog::Error::Write { path: dir.display().to_string(), source: e })?;
        for (name, chart) in &charts {
            for path in write_chart(chart, &dir.join(name))? {
                eprintln!("wrote {}", path.display());
            }
        }
    }
    eprintln!("wall time {:.1} s", started.elapsed().as_secs_f64());
    Ok(())
}
