//! `enskog md`: event-driven MD of the scene's `[md]` table next to the Enskog theory of `steady::solve`.

use std::path::PathBuf;
use std::time::Instant;

use clap::Args;
use enskog::Error;
use enskog::edmd::{self, checkpoint};
use enskog::report::md::{MdSummary, table};
use enskog::report::simulation::TheoryColumns;
use enskog::run::Slot;
use enskog::scene::Scene;
use enskog::steady::{self, Approximation};

use super::stochastic::{RunFlags, Watch};

#[derive(Debug, Args)]
pub struct MdArgs {
    /// Scene file (TOML) with an `[md]` table.
    pub scene: PathBuf,
    /// Print one JSON object instead of the table.
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    pub run: RunFlags,
}

pub fn run(args: &MdArgs) -> enskog::Result<()> {
    let scene = Scene::from_path(&args.scene)?;
    let md = scene.md.clone().ok_or_else(|| {
        Error::field("md", format!("table `[md]` is missing in `{}`: `enskog md` needs it", args.scene.display()))
    })?;
    let model = super::model_of(&scene)?;
    let spec = md.to_run(&model)?;
    let sonine = steady::solve(&spec.theory, Approximation::Sonine)?;
    let maxwellian = steady::solve(&spec.theory, Approximation::Maxwellian).ok();
    let resume = match &args.run.resume {
        Some(p) => Some(checkpoint::load(p, &spec)?),
        None => None,
    };
    let windows = spec.plan.total_windows;
    let base = resume.as_ref().map_or(0, |s| s.iter().filter(|s| matches!(s, Slot::Done(_))).count() as u64 * windows);
    let watch =
        Watch::new(&args.run, windows * spec.replicas as u64, base, "windows", args.scene.with_extension("ckpt"));
    let started = Instant::now();
    let outcome = watch.control(|control| edmd::run(&spec, resume, control))?;
    let Some(report) = outcome else {
        let message = watch.stopped_message("md", &args.scene, "windows");
        if super::stochastic::ctrl_c() {
            return Err(Error::Unsupported(message));
        }
        eprintln!("{message}");
        return Ok(());
    };
    watch.finished();
    let wall = started.elapsed().as_secs_f64();
    let name = args.scene.display().to_string();
    if args.json {
        let theory = TheoryColumns::new(Some(&sonine), maxwellian.as_ref(), &spec.theory);
        super::print(&enskog::report::json(&MdSummary::new(&name, &spec, &report, theory, wall, false))?);
    } else {
        super::print(&table(&name, &spec, &report, &sonine, wall));
    }
    Ok(())
}
