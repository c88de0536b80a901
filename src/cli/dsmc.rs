//! `enskog dsmc`: direct simulation Monte Carlo of the homogeneous kinetic equation (the scene's `[dsmc]`
//! table, or its defaults) next to the first-Sonine and Maxwellian theory and the Appendix cooling rates at
//! the measured state (`dsmc::theory`); the report is `enskog::report::dsmc`.

use std::path::PathBuf;
use std::time::Instant;

use clap::Args;
use enskog::dsmc::theory::Theory;
use enskog::dsmc::{self, checkpoint};
use enskog::report::dsmc::{DsmcSummary, table, write_files};
use enskog::run::Slot;
use enskog::scene::Scene;

use super::stochastic::{RunFlags, Watch};

#[derive(Debug, Args)]
pub struct DsmcArgs {
    /// Scene file (TOML); its `[dsmc]` table is optional (defaults: docs/dsmc.md).
    pub scene: PathBuf,
    /// Print one JSON object instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Write the scaled speed distributions (CSV, SVG, PNG; log scale) and the time series (CSV) to DIR.
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
    #[command(flatten)]
    pub run: RunFlags,
}

pub fn run(args: &DsmcArgs) -> enskog::Result<()> {
    let scene = Scene::from_path(&args.scene)?;
    let spec = scene.dsmc_spec()?;
    let mut model = scene.to_model()?;
    model.bath = spec.fokker_planck_bath();
    let resume = match &args.run.resume {
        Some(p) => Some(checkpoint::load(p, &spec)?),
        None => None,
    };
    let samples = spec.total_samples();
    let base = resume.as_ref().map_or(0, |s| s.iter().filter(|s| matches!(s, Slot::Done(_))).count() as u64 * samples);
    let watch =
        Watch::new(&args.run, samples * spec.replicas as u64, base, "samples", args.scene.with_extension("dsmc-ckpt"));
    let started = Instant::now();
    let outcome = watch.control(|control| dsmc::run_with(&spec, resume, control));
    if outcome.is_err() && watch.interrupted() {
        eprintln!("{}", watch.stopped_message("dsmc", &args.scene, "samples"));
    }
    let (report, stopped) = outcome?;
    let wall = started.elapsed().as_secs_f64();
    if stopped {
        eprintln!(
            "{} (reporting the {} steady samples per replica taken so far)",
            watch.stopped_message("dsmc", &args.scene, "samples"),
            report.steady_samples_per_replica
        );
    } else {
        watch.finished();
    }
    let theory = Theory::new(&model, &spec, &report);
    if let Some(dir) = &args.plot {
        write_files(dir, &spec, &report, &theory)?;
    }
    let name = args.scene.display().to_string();
    if args.json {
        super::print(&enskog::report::json(&DsmcSummary::new(&name, &spec, &report, &theory, wall, stopped))?);
    } else {
        super::print(&table(&name, &spec, &report, &theory, wall));
    }
    Ok(())
}
