//! The theories beyond the first Sonine approximation measured against DSMC (docs/beyond-sonine.md,
//! Sec. 8). For the Fig. 1 mixture (`scenes/dsmc-fig1.toml`), the cases of docs/dsmc.md and docs/md.md
//! (`scenes/dsmc-m4.toml`, `scenes/dsmc-dense.toml`) and one Fig. 3 sweep (case I: m1/m2 in {0.5, 2, 4, 10},
//! sigma1 = sigma2, phi1 = phi2, alpha = 0.8, the bath of eq. (35) [eq:35]) at phi = 0.00785 and 0.2, it
//! computes T1/T2, lambda_i (eq. (26) [eq:26]) and a3_i with the Maxwellian, first-Sonine (paper),
//! non-linear first-Sonine and second-Sonine closures (`steady::solve`) and with DSMC of the same kinetic
//! equation (`dsmc::run`, one standard error), and prints a Markdown table with, for each quantity, the share
//! of the first-Sonine error (first Sonine - DSMC) that each higher approximation closes:
//!
//!     share_A = (q_sonine - q_A) / (q_sonine - q_DSMC),   s.e.(share_A) = |share_A| s.e.(q_DSMC) / |q_sonine - q_DSMC|
//!
//! (1 = the approximation lands on DSMC, 0 = no better than the paper, > 1 = overshoot, < 0 = worse). For
//! a3_i the first Sonine has a3 = 0, so the share of the second Sonine is a3_sonine2 / a3_DSMC. A share whose
//! first-Sonine error is below two DSMC standard errors is marked "n.r." (not resolved: the ratio is then
//! dominated by the noise in its denominator).
//!
//! DSMC: exact Ornstein-Uhlenbeck bath step, dt = 0.05 t0, 4 replicas x 10^4 particles, 100 t0 discarded,
//! 1500 t0 sampled per replica (`--quick`: 4 x 4000 particles, 300 t0). Seeds are fixed: the scene files' own
//! seeds for the three named cases, `run::replica_seed(2026, [phi index, mass index])` for the sweep, so every
//! number is reproducible. Each case is printed to stderr as soon as it is done; the process CPU time
//! (getrusage, all threads) is printed at the end.
//!
//! `cargo run --release --example beyond_sonine_vs_dsmc [-- --quick]`

use enskog::Result;
use enskog::dsmc;
use enskog::run::replica_seed;
use enskog::scene::{DsmcRecord, Scene};
use enskog::stats::Estimate;
use enskog::steady::{self, Approximation, SteadyState};

/// One state: its label, its scene (physics and `[dsmc]` table).
struct Case {
    label: String,
    scene: Scene,
}

/// The run size of every DSMC case.
struct Size {
    particles: usize,
    duration: f64,
}

const FULL: Size = Size { particles: 10_000, duration: 1500.0 };
const QUICK: Size = Size { particles: 4000, duration: 300.0 };

/// The DSMC table of a case: the scene's seed (or the given one), exact bath, the run size above.
fn record(seed: u64, size: &Size) -> DsmcRecord {
    DsmcRecord {
        particles: size.particles,
        dt: 0.05,
        equilibration: 100.0,
        duration: size.duration,
        sample_every: 1.0,
        replicas: 4,
        seed,
        ..Default::default()
    }
}

/// A Fig. 3 (case I) state: m1/m2 = `mass_ratio`, equal sizes and volume shares, alpha = 0.8, Fig. 1 bath.
fn sweep_scene(phi: f64, mass_ratio: f64) -> Result<Scene> {
    // Diameters as in the scene files: 0.01 for the dilute gas, 1 for the dense one (only phi enters).
    let diameter = if phi < 0.05 { 0.01 } else { 1.0 };
    Scene::from_toml(&format!(
        "dimension = 3\nvolume_fraction = {phi}\n\
         [[species]]\nmass = {mass_ratio}\ndiameter = {diameter}\nvolume_share = 0.5\n\
         [[species]]\nmass = 1.0\ndiameter = {diameter}\nvolume_share = 0.5\n\
         [restitution]\nalpha = 0.8\n\
         [bath]\ngamma_b = 0.1\nxi_b2 = 0.2\nbeta = 1.0\nlambda = 2.0\n\
         [contact]\nmodel = \"bmcsl\"\n"
    ))
}

fn cases(size: &Size) -> Result<Vec<Case>> {
    let mut out = Vec::new();
    for (label, path) in [
        ("Fig. 1 (m1/m2 = 10, alpha = 0.9, phi = 0.00785)", "scenes/dsmc-fig1.toml"),
        ("dsmc-m4 = md-quick (m1/m2 = 4, alpha = 0.9, phi = 0.00785)", "scenes/dsmc-m4.toml"),
        ("dsmc-dense = md-dense (m1/m2 = 4, alpha = 0.8, phi = 0.2)", "scenes/dsmc-dense.toml"),
    ] {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(path);
        let text = std::fs::read_to_string(&path)
            .map_err(|e| enskog::Error::field("scene", format!("{}: {e}", path.display())))?;
        let mut scene = Scene::from_toml(&text)?;
        let seed = scene.dsmc.as_ref().map_or(1, |d| d.seed);
        scene.dsmc = Some(record(seed, size));
        out.push(Case { label: label.to_string(), scene });
    }
    for (p, phi) in [0.00785, 0.2].into_iter().enumerate() {
        for (k, mass_ratio) in [0.5, 2.0, 4.0, 10.0].into_iter().enumerate() {
            if phi == 0.2 && mass_ratio == 4.0 {
                continue; // the same state as dsmc-dense (above)
            }
            let mut scene = sweep_scene(phi, mass_ratio)?;
            scene.dsmc = Some(record(replica_seed(2026, &[p as u64, k as u64]), size));
            out.push(Case { label: format!("Fig. 3 sweep, phi = {phi}, m1/m2 = {mass_ratio}, alpha = 0.8"), scene });
        }
    }
    Ok(out)
}

/// The four theories at one state, in the order Maxwellian, first Sonine, non-linear, second Sonine.
fn theories(scene: &Scene) -> Result<[SteadyState; 4]> {
    let model = scene.to_model()?;
    Ok([
        steady::solve(&model, Approximation::Maxwellian)?,
        steady::solve(&model, Approximation::Sonine)?,
        steady::solve(&model, Approximation::SonineNonlinear)?,
        steady::solve(&model, Approximation::Sonine2)?,
    ])
}

/// The five quantities compared: name, theory value, DSMC estimate.
fn quantities(th: &SteadyState, r: &dsmc::Report) -> [(&'static str, f64, Estimate); 5] {
    let a3 = th.a3.unwrap_or([0.0; 2]);
    [
        ("T1/T2", th.temperature_ratio, r.temperature_ratio),
        ("λ1", th.lambda[0], r.lambda[0]),
        ("λ2", th.lambda[1], r.lambda[1]),
        ("a3_1", a3[0], r.sixth_cumulant[0]),
        ("a3_2", a3[1], r.sixth_cumulant[1]),
    ]
}

/// Share of the first-Sonine error closed by an approximation with value `q`, with its standard error.
fn share(sonine: f64, q: f64, dsmc: &Estimate) -> Estimate {
    let error = sonine - dsmc.value;
    let value = (sonine - q) / error;
    Estimate { value, err: value.abs() * dsmc.err / error.abs(), dof: dsmc.dof }
}

fn cpu_seconds() -> f64 {
    // SAFETY: getrusage writes into the zeroed struct we own; RUSAGE_SELF covers every thread of the process.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    if unsafe { libc::getrusage(libc::RUSAGE_SELF, &mut usage) } != 0 {
        return f64::NAN;
    }
    let t = |v: libc::timeval| v.tv_sec as f64 + 1e-6 * v.tv_usec as f64;
    t(usage.ru_utime) + t(usage.ru_stime)
}

fn main() -> std::process::ExitCode {
    match report() {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::ExitCode::from(2)
        }
    }
}

fn report() -> Result<()> {
    let quick = std::env::args().any(|a| a == "--quick");
    let size = if quick { QUICK } else { FULL };
    let mut rows = Vec::new();
    let mut collisions = 0u64;
    for case in cases(&size)? {
        let th = theories(&case.scene)?;
        let r = dsmc::run(&case.scene.dsmc_spec()?)?;
        collisions += r.collisions;
        let per = th.each_ref().map(|t| quantities(t, &r));
        let mut lines = Vec::new();
        for (k, &(name, _, d)) in per[0].iter().enumerate() {
            let [m, s, n, s2] = [per[0][k].1, per[1][k].1, per[2][k].1, per[3][k].1];
            let error = s - d.value;
            let resolved = error.abs() >= 2.0 * d.err;
            let fmt_share = |q: f64| {
                let e = share(s, q, &d);
                let mark = if resolved { "" } else { " n.r." };
                format!("{:.2} ± {:.2}{mark}", e.value, e.err)
            };
            let (share_nl, share_s2) = if k >= 3 {
                // a3: the first Sonine (and its non-linear form) have a3 = 0; the share of sonine2 is a3/a3_DSMC.
                ("–".to_string(), fmt_share(s2))
            } else {
                (fmt_share(n), fmt_share(s2))
            };
            lines.push(format!(
                "| {} | {name} | {:.5} ± {:.5} | {m:.5} | {s:.5} | {n:.5} | {s2:.5} | {error:+.5} ({:+.1} σ) | {share_nl} | {share_s2} |",
                case.label,
                d.value,
                d.err,
                error / d.err
            ));
        }
        for l in &lines {
            eprintln!("{l}");
        }
        rows.extend(lines);
    }
    println!(
        "DSMC: 4 replicas x {} particles, dt = 0.05 t0, exact OU bath, 100 t0 discarded, {} t0 sampled per replica; {collisions} collisions.\n",
        size.particles, size.duration
    );
    println!(
        "| state | q | DSMC (± 1 s.e.) | Maxwellian | first Sonine (paper) | non-linear | second Sonine | Sonine − DSMC | share closed, non-linear | share closed, second Sonine |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|");
    for r in rows {
        println!("{r}");
    }
    println!(
        "\nShare = (q_Sonine − q_A)/(q_Sonine − q_DSMC) ± 1 s.e. (DSMC error propagated); for a3 the share of the second \
         Sonine is a3_sonine2/a3_DSMC. n.r.: |Sonine − DSMC| < 2 s.e."
    );
    println!("\nCPU time: {:.1} s (process, all threads)", cpu_seconds());
    Ok(())
}
