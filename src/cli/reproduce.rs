//! `enskog reproduce FIG` and `enskog merge DIR...`: parse flags, run the jobs of a shard point by point,
//! merge point files into the report of `enskog::report::reproduce`.

use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};

use clap::Args;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use enskog::reproduce::figure::{self, Figure, Method, Preset, PresetName, parse_shard};
use enskog::reproduce::store::{self, PointFile};

#[derive(Debug, Args)]
pub struct ReproduceArgs {
    /// fig1 | fig2 | fig3 | fig4 | fig5 | all.
    pub figure: String,
    /// Named settings: quick (all figures in minutes), paper (N = 8000, long runs), tiny (tests).
    #[arg(long, default_value_t = PresetName::Quick)]
    pub preset: PresetName,
    /// Comma-separated (theory: the paper's first Sonine; sonine-nonlinear, sonine2: docs/beyond-sonine.md,
    /// microseconds per steady point, so in the default; dsmc: the MD kick; dsmc-exact: the exact
    /// Fokker-Planck step).
    #[arg(long, value_delimiter = ',', default_values_t = Method::ALL)]
    pub methods: Vec<Method>,
    /// Directory of the point files (and, unsharded, of the merged report). Default: reproduce-PRESET.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// I/N: compute only the jobs k (0-based, in the fixed job order) with k mod N == I - 1.
    #[arg(long, default_value = "1/1")]
    pub shard: String,
    /// Do not merge at the end of an unsharded run.
    #[arg(long)]
    pub no_merge: bool,
}

#[derive(Debug, Args)]
pub struct MergeArgs {
    /// Directories of point files (e.g. one per shard).
    #[arg(required = true)]
    pub dirs: Vec<PathBuf>,
    /// Where the CSV, JSON, Markdown and figures go (default: the first DIR).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

static INTERRUPTED: AtomicBool = AtomicBool::new(false);

pub fn run(args: &ReproduceArgs) -> enskog::Result<()> {
    let figures = Figure::parse_list(&args.figure)?;
    let preset = Preset::of(args.preset);
    let methods = Method::request(&args.methods);
    let shard = parse_shard(&args.shard).map_err(|e| super::flag_names(e, &[("shard", "--shard")]))?;
    let dir = args.out.clone().unwrap_or_else(|| PathBuf::from(format!("reproduce-{}", preset.name)));
    let jobs = enskog::reproduce::shard(figure::jobs(&figures, &methods, &preset), shard);
    let mut todo = Vec::new();
    for job in jobs.iter() {
        if !store::is_done(&dir, job, &preset).map_err(|e| super::flag_names(e, &[("out", "--out")]))? {
            todo.push(job.clone());
        }
    }
    eprintln!(
        "enskog reproduce {}: preset {} (fingerprint {}), shard {}/{}: {} jobs, {} already done, {} to do -> {}",
        args.figure,
        preset.name,
        preset.fingerprint(),
        shard.0,
        shard.1,
        jobs.len(),
        jobs.len() - todo.len(),
        todo.len(),
        dir.display()
    );
    let bar = ProgressBar::with_draw_target(Some(todo.len() as u64), ProgressDrawTarget::stderr());
    bar.set_style(
        ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {pos} points done, {msg}, eta {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let _ = ctrlc::set_handler(|| INTERRUPTED.store(true, Ordering::SeqCst));
    let interrupted = || INTERRUPTED.load(Ordering::SeqCst);
    for (k, job) in todo.iter().enumerate() {
        bar.set_message(format!("{} left (now {})", todo.len() - k, job.stem()));
        if interrupted() {
            break;
        }
        let (rows, failure) = match enskog::reproduce::compute::compute(job, &preset, &interrupted) {
            Ok(Some(rows)) => (rows, None),
            Ok(None) => break,
            // A method that cannot deliver at this point (e.g. an MD start beyond the growth stage's reach):
            // recorded in the point file and in the report, never silent.
            Err(e) => {
                bar.suspend(|| eprintln!("warning: {} could not be computed: {e}", job.stem()));
                (Vec::new(), Some(e.to_string()))
            }
        };
        store::write(
            &dir,
            &PointFile {
                fingerprint: preset.fingerprint(),
                preset: preset.name,
                job: job.clone(),
                request: store::Request { figures: figures.clone(), methods: methods.clone() },
                rows,
                failure,
            },
        )?;
        bar.inc(1);
    }
    bar.finish_and_clear();
    if interrupted() {
        eprintln!("interrupted: finished points are saved in {}; run the same command again to go on", dir.display());
        return Err(enskog::Error::Unsupported("interrupted".into()));
    }
    if shard.1 == 1 && !args.no_merge {
        return merge(&MergeArgs { dirs: vec![dir.clone()], out: None });
    }
    Ok(())
}

pub fn merge(args: &MergeArgs) -> enskog::Result<()> {
    let merged = store::merge(&args.dirs)?;
    let out = args.out.clone().unwrap_or_else(|| args.dirs[0].clone());
    let mut text = String::new();
    for fig in &merged.figures {
        for p in enskog::report::reproduce::write_figure(fig, &merged.preset, &out)? {
            eprintln!("wrote {}", p.display());
        }
        text.push_str(&enskog::report::reproduce::markdown(fig));
        text.push('\n');
    }
    super::print(&text);
    Ok(())
}
