//! The speed distribution of the Sonine series against DSMC's speed histogram (docs/beyond-sonine.md, Sec. 11):
//! P_i(x) = (2/Gamma(d/2)) x^{d-1} e^{-x^2} [1 + sum_k a_k^(i) S_k(x^2)], x = |v| (m_i/2T_i)^{1/2}, at the orders
//! K = 2, 3, 6 of `steady::solve_order`, with the histogram of `enskog dsmc SCENE --plot DIR` (`dsmc-speed.csv`),
//! as P_i(x) on a log scale and as P_i/P_Maxwell. Run:
//! `cargo run --release --example sonine_speed_vs_dsmc -- SCENE DIR/dsmc-speed.csv OUT_STEM`.

use enskog::moments::pair_tables::sonine_polynomial;
use enskog::newton::NewtonOptions;
use enskog::report::plot::{Chart, Series, Style, write_chart};
use enskog::scene::Scene;
use enskog::steady::{self, Approximation};

fn density(d: usize, x: f64, a: &[f64]) -> f64 {
    let norm = 2.0 / statrs::function::gamma::gamma(d as f64 / 2.0);
    let y = x * x;
    let correction: f64 = a
        .iter()
        .enumerate()
        .map(|(n, ak)| ak * sonine_polynomial::<f64>(d, n + 2).iter().rev().fold(0.0, |acc, c| acc * y + c))
        .sum();
    norm * x.powi(d as i32 - 1) * (-y).exp() * (1.0 + correction)
}

fn main() -> enskog::Result<()> {
    let args: Vec<String> = std::env::args().collect();
    let (scene_path, csv, stem) = (&args[1], &args[2], std::path::PathBuf::from(&args[3]));
    let scene = Scene::from_path(std::path::Path::new(scene_path))?;
    let model = scene.to_model()?;
    let d = model.mixture.dimension;
    let text = std::fs::read_to_string(csv).map_err(|e| enskog::Error::Read { path: csv.clone(), source: e })?;
    let rows: Vec<Vec<f64>> =
        text.lines().skip(1).map(|l| l.split(',').map(|v| v.parse().unwrap_or(f64::NAN)).collect()).collect();
    let orders = [2usize, 3, 6];
    let states: Vec<_> = orders
        .iter()
        .map(|&k| steady::solve_order(&model, Approximation::SonineN, Some(k), &NewtonOptions::default()))
        .collect::<enskog::Result<_>>()?;
    for i in 0..2 {
        let (mut log_series, mut ratio_series) = (Vec::new(), Vec::new());
        let (mut dsmc, mut bars, mut ratio, mut ratio_bars) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        for r in &rows {
            let (x, p, e) = (r[0], r[1 + 2 * i], r[2 + 2 * i]);
            let pm = density(d, x, &[]);
            if p > 0.0 {
                dsmc.push((x, p));
                bars.extend([(x, (p - e).max(p * 1e-3)), (x, p + e)]);
                // the ratio panel keeps the bins resolved to better than 50 %
                if x <= 4.5 && e < 0.5 * p {
                    ratio.push((x, p / pm));
                    ratio_bars.extend([(x, (p - e) / pm), (x, (p + e) / pm)]);
                }
            }
        }
        log_series.push(Series { label: format!("DSMC, species {}", i + 1), points: dsmc, style: Style::Points });
        log_series.push(Series { label: String::new(), points: bars, style: Style::Bars });
        ratio_series.push(Series { label: format!("DSMC, species {}", i + 1), points: ratio, style: Style::Points });
        ratio_series.push(Series { label: String::new(), points: ratio_bars, style: Style::Bars });
        for (k, s) in orders.iter().zip(&states) {
            let a = &s.sonine_coefficients.as_ref().expect("sonine-n")[i];
            let xs: Vec<f64> = (1..=140).map(|n| n as f64 * 0.05).collect();
            let style = if *k == 6 { Style::Line } else { Style::Dashed };
            log_series.push(Series {
                label: format!("series K = {k}"),
                points: xs.iter().map(|&x| (x, density(d, x, a))).collect(),
                style,
            });
            ratio_series.push(Series {
                label: format!("series K = {k}"),
                points: xs.iter().filter(|&&x| x <= 4.5).map(|&x| (x, density(d, x, a) / density(d, x, &[]))).collect(),
                style,
            });
            println!("species {} K = {k}: a = {a:?}", i + 1);
        }
        let name = stem.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_default();
        let log_chart = Chart {
            title: format!("{name}: speed distribution of species {}", i + 1),
            x_label: "x = |v| (m_i/2T_i)^1/2".into(),
            y_label: "P_i(x)".into(),
            log_x: false,
            log_y: true,
            series: log_series,
        };
        let ratio_chart = Chart {
            title: format!("{name}: P_i/P_Maxwell, species {}", i + 1),
            x_label: "x = |v| (m_i/2T_i)^1/2".into(),
            y_label: "P_i(x)/P_M(x)".into(),
            log_x: false,
            log_y: false,
            series: ratio_series,
        };
        let base = stem.to_string_lossy();
        for (chart, suffix) in [(log_chart, "log"), (ratio_chart, "ratio")] {
            for p in write_chart(&chart, std::path::Path::new(&format!("{base}_species{}_{suffix}", i + 1)))? {
                eprintln!("wrote {}", p.display());
            }
        }
    }
    Ok(())
}
