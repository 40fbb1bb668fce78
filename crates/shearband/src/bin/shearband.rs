//! The `shearband` command: run one band from a configuration, or write its mesh.

use std::io::{BufWriter, IsTerminal};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::{Parser, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use shearband::config::Config;
use shearband::output::{Checkpoint, Summary, TimeSeries, write_atomically};
use shearband::run::{Phase, Run};

/// A tilted shear band of Voronoi grains whose pore water is heated by their friction.
#[derive(Debug, Parser)]
#[command(
    version,
    after_help = "Examples:\n  shearband run --out runs/paper\n  shearband run --config my.toml --out runs/thin --set packing.layers=6 --set water.heating=false\n  shearband mesh --out mesh --layers 10 --columns 30 --seed 1"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Runs one band: deposit, load, close the water, tilt, shear.
    Run {
        /// The configuration (TOML); the paper's Table 1 where it is silent.
        #[arg(long)]
        config: Option<PathBuf>,
        /// The run's folder (created; it must not hold a run already).
        #[arg(long)]
        out: PathBuf,
        /// Overrides a field, `section.key=value`; repeatable.
        #[arg(long = "set", value_name = "KEY=VALUE")]
        sets: Vec<String>,
        /// Continues the run in `--out` from its last checkpoint (the time series is cut
        /// back to the checkpoint; the configuration is the folder's own).
        #[arg(long, conflicts_with_all = ["config", "from"])]
        resume: bool,
        /// Branches a new run into `--out` from another run's checkpoint; only `[water]`,
        /// `loading.slope_deg`, `loading.tilt_rate_deg_s`, `[time]` and `[output]` may be
        /// overridden.
        #[arg(long, value_name = "CHECKPOINT", conflicts_with = "config")]
        from: Option<PathBuf>,
    },
    /// Redraws the figures of a run folder from its time series.
    Plot {
        /// The run's folder.
        dir: PathBuf,
    },
    /// Writes the tessellation of a packing (`tessellation.json` and an SVG), face rows
    /// included, before shrinking.
    Mesh {
        /// The folder to write to.
        #[arg(long)]
        out: PathBuf,
        /// Layers of grains (the strip has two more rows, the faces).
        #[arg(long)]
        layers: Option<usize>,
        /// Columns.
        #[arg(long)]
        columns: Option<usize>,
        /// The seed of the jittered lattice.
        #[arg(long)]
        seed: Option<u64>,
        /// The cell size (m).
        #[arg(long = "cell-size")]
        cell_size: Option<f64>,
        /// The jitter, in [0, 1).
        #[arg(long)]
        jitter: Option<f64>,
    },
}

fn main() -> ExitCode {
    match Cli::parse().command {
        Command::Run {
            config,
            out,
            sets,
            resume,
            from,
        } => report(if resume {
            resume_run(&out)
        } else if let Some(from) = from {
            branch_run(&from, &out, &sets)
        } else {
            run(config.as_deref(), &out, &sets)
        }),
        Command::Plot { dir } => report(plot(&dir)),
        Command::Mesh {
            out,
            layers,
            columns,
            seed,
            cell_size,
            jitter,
        } => report(mesh(&out, layers, columns, seed, cell_size, jitter)),
    }
}

fn report(result: Result<()>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

/// The configuration from `path` (or Table 1) with the overrides applied and validated.
fn load_config(path: Option<&Path>, sets: &[String]) -> Result<Config> {
    let mut config = match path {
        Some(path) => {
            let text = std::fs::read_to_string(path)
                .with_context(|| format!("reading {}", path.display()))?;
            Config::from_toml_str(&text)
                .map_err(|e| anyhow::anyhow!("{e}"))
                .with_context(|| format!("in {}", path.display()))?
        }
        None => Config::default(),
    };
    for set in sets {
        config.set(set).with_context(|| format!("--set {set}"))?;
    }
    config
        .validate()
        .map_err(|e| anyhow::anyhow!("invalid configuration:\n{e}"))?;
    Ok(config)
}

/// Prepares a new run folder: refuses one that holds a run, writes the configuration
/// and starts the time series.
fn start_folder(out: &Path, config: &Config) -> Result<TimeSeries<BufWriter<std::fs::File>>> {
    if out.join("timeseries.csv").exists() {
        bail!(
            "{} already holds a run; choose another --out, or --resume it",
            out.display()
        );
    }
    std::fs::create_dir_all(out.join("checkpoints"))
        .with_context(|| format!("creating {}", out.display()))?;
    let text = config
        .to_toml_string()
        .context("writing the configuration")?;
    write_atomically(&out.join("config.toml"), text.as_bytes()).context("writing config.toml")?;
    let file =
        std::fs::File::create(out.join("timeseries.csv")).context("creating timeseries.csv")?;
    TimeSeries::new(BufWriter::new(file)).context("writing timeseries.csv")
}

fn run(config: Option<&Path>, out: &Path, sets: &[String]) -> Result<()> {
    let config = load_config(config, sets)?;
    let series = start_folder(out, &config)?;
    let run = Run::new(&config)?;
    drive(out, run, Summary::new(&config), series, 0, Vec::new())
}

/// The keys a branch may override.
fn branchable(key: &str) -> bool {
    let section = key.split('.').next().unwrap_or("");
    matches!(section, "water" | "time" | "output")
        || key == "loading.slope_deg"
        || key == "loading.tilt_rate_deg_s"
}

/// A new run in `out` branched from the checkpoint `from` with the overrides `sets`.
fn branch_run(from: &Path, out: &Path, sets: &[String]) -> Result<()> {
    let bytes = std::fs::read(from).with_context(|| format!("reading {}", from.display()))?;
    let checkpoint =
        Checkpoint::from_bytes(&bytes).map_err(|e| anyhow::anyhow!("{}: {e}", from.display()))?;
    let mut config = checkpoint.run.config().clone();
    for set in sets {
        let key = set.split('=').next().unwrap_or("").trim();
        if !branchable(key) {
            bail!(
                "--set {set}: a branch may override only [water], loading.slope_deg, loading.tilt_rate_deg_s, [time] and [output], not {key}"
            );
        }
        config.set(set).with_context(|| format!("--set {set}"))?;
    }
    let run = checkpoint.run.branch(&config)?;
    let series = start_folder(out, run.config())?;
    let mut summary = Summary::new(run.config());
    // The parent as its run folder's name (the checkpoint sits in its `checkpoints/`).
    let parent = from
        .parent()
        .and_then(Path::parent)
        .and_then(Path::file_name)
        .map_or_else(|| "?".to_owned(), |n| n.to_string_lossy().into_owned());
    summary.parent = Some((parent, run.state().steps()));
    drive(out, run, summary, series, 0, Vec::new())
}

/// Continues the run in `out` from the last checkpoint of its index.
fn resume_run(out: &Path) -> Result<()> {
    let index_path = out.join("checkpoints").join("index.csv");
    let index = std::fs::read_to_string(&index_path)
        .with_context(|| format!("reading {}", index_path.display()))?;
    let lines: Vec<String> = index.lines().skip(1).map(str::to_owned).collect();
    let last = lines
        .last()
        .with_context(|| format!("{} lists no checkpoint", index_path.display()))?;
    let file = last.rsplit(',').next().context("a malformed index line")?;
    let path = out.join("checkpoints").join(file);
    let bytes = std::fs::read(&path).with_context(|| format!("reading {}", path.display()))?;
    let checkpoint =
        Checkpoint::from_bytes(&bytes).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
    // Cut the time series back to the rows the checkpoint had seen.
    let series_path = out.join("timeseries.csv");
    let text = std::fs::read_to_string(&series_path)
        .with_context(|| format!("reading {}", series_path.display()))?;
    let keep = 1 + usize::try_from(checkpoint.rows).context("row count")?;
    let kept: Vec<&str> = text.lines().take(keep).collect();
    if kept.len() < keep {
        bail!(
            "{} has {} rows, fewer than its checkpoint's {}",
            series_path.display(),
            kept.len() - 1,
            checkpoint.rows
        );
    }
    let mut cut = kept.join("\n");
    cut.push('\n');
    write_atomically(&series_path, cut.as_bytes()).context("cutting timeseries.csv back")?;
    let file = std::fs::OpenOptions::new()
        .append(true)
        .open(&series_path)
        .context("reopening timeseries.csv")?;
    let series = TimeSeries::append(BufWriter::new(file));
    eprintln!(
        "resuming from {} (step {})",
        path.display(),
        checkpoint.run.state().steps()
    );
    drive(
        out,
        checkpoint.run,
        checkpoint.summary,
        series,
        checkpoint.rows,
        lines,
    )
}

/// Progress on stderr: a bar on a terminal (phase, simulated time, steps per second, the
/// shearing's share of `t_max_s` and its ETA), plain lines every 2 s otherwise.
struct Progress {
    bar: Option<ProgressBar>,
    t_max_s: f64,
    last_line: std::cell::Cell<Option<Instant>>,
}

impl Progress {
    fn new(t_max_s: f64) -> Self {
        let bar = std::io::stderr().is_terminal().then(|| {
            let bar = ProgressBar::new(1000);
            let style =
                ProgressStyle::with_template("{spinner} {msg} [{bar:30}] {percent:>3}% ETA {eta}")
                    .unwrap_or_else(|_| ProgressStyle::default_bar());
            bar.set_style(style);
            bar
        });
        Self {
            bar,
            t_max_s,
            last_line: std::cell::Cell::new(None),
        }
    }

    fn show(&self, run: &Run, started: Instant, steps_at_start: u64) {
        let steps = run.state().steps();
        let rate = (steps - steps_at_start) as f64 / started.elapsed().as_secs_f64().max(1e-9);
        let water = run.water().map_or_else(String::new, |w| {
            format!("  p {:.3e} Pa  T {:.3} K", w.state().p(), w.state().t())
        });
        let message = format!(
            "{:>7} t {:.4} s  {rate:.0} steps/s{water}",
            run.phase().name(),
            run.state().time_s()
        );
        match &self.bar {
            Some(bar) => {
                let sheared = run.time_since_tilt_s().unwrap_or(0.0);
                bar.set_position((1000.0 * (sheared / self.t_max_s).clamp(0.0, 1.0)) as u64);
                bar.set_message(message);
            }
            None => {
                let due = self
                    .last_line
                    .get()
                    .is_none_or(|t| t.elapsed().as_secs_f64() >= 2.0);
                if due {
                    self.last_line.set(Some(Instant::now()));
                    eprintln!("{message}  step {steps}");
                }
            }
        }
    }

    fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}

/// Set by SIGINT: the run saves a checkpoint and stops.
static INTERRUPTED: AtomicBool = AtomicBool::new(false);

/// Writes a checkpoint of `run` and lists it in the index, both atomically.
fn save_checkpoint(
    out: &Path,
    run: &Run,
    summary: &Summary,
    rows: u64,
    index: &mut Vec<String>,
) -> Result<()> {
    let steps = run.state().steps();
    let checkpoint = Checkpoint {
        run: run.clone(),
        summary: summary.clone(),
        rows,
    };
    let bytes = checkpoint.to_bytes().map_err(|e| anyhow::anyhow!(e))?;
    let name = format!("step-{steps:010}.bin");
    write_atomically(&out.join("checkpoints").join(&name), &bytes)
        .context("writing a checkpoint")?;
    if index.last().is_some_and(|line| line.ends_with(&name)) {
        return Ok(());
    }
    index.push(format!(
        "{steps},{},{},{},{name}",
        run.state().time_s(),
        run.phase().name(),
        run.slope_deg()
    ));
    let text = format!("step,t_s,phase,slope_deg,file\n{}\n", index.join("\n"));
    write_atomically(&out.join("checkpoints").join("index.csv"), text.as_bytes())
        .context("writing the checkpoint index")
}

/// Steps `run` to its end, writing the time series, the checkpoints and the summary.
fn drive(
    out: &Path,
    mut run: Run,
    mut summary: Summary,
    mut series: TimeSeries<BufWriter<std::fs::File>>,
    mut rows: u64,
    mut index: Vec<String>,
) -> Result<()> {
    let config = summary.config.clone();
    let started = Instant::now();
    let steps_at_start = run.state().steps();
    let every = config.output.sample_every_steps.max(1);
    let checkpoint_every = config.output.checkpoint_every_steps;
    let mut last_log = Instant::now();
    let progress = Progress::new(config.time.t_max_s);
    let frame_every = config.output.frame_every_steps;
    let mut frames = shearband::frames::Frames::resume(out, run.state().time_s());
    let mut sampled_at = None;
    let mut last_slope = 0.0;
    // A first Ctrl-C asks for a checkpoint and a clean stop; the handler only sets a flag.
    ctrlc::set_handler(|| INTERRUPTED.store(true, Ordering::Relaxed))
        .context("installing the interrupt handler")?;
    let result = loop {
        if run.is_finished() {
            break Ok(());
        }
        if let Err(e) = run.step() {
            break Err(e);
        }
        let steps = run.state().steps();
        if steps % every == 0 {
            let sample = run.sample();
            summary.observe(&sample, &run);
            series.write(&sample).context("writing timeseries.csv")?;
            rows += 1;
            sampled_at = Some(steps);
        }
        if frame_every > 0 && steps % frame_every == 0 {
            frames
                .write(out, run.state())
                .context("writing a VTK frame")?;
        }
        let interrupted = INTERRUPTED.load(Ordering::Relaxed);
        let slope = run.slope_deg();
        let by_steps = checkpoint_every > 0 && steps % checkpoint_every == 0;
        let by_slope = run.phase() == Phase::Tilt
            && config.output.checkpoint_every_deg > 0.0
            && slope >= last_slope + config.output.checkpoint_every_deg;
        if (by_steps || by_slope || interrupted) && !run.is_finished() {
            save_checkpoint(out, &run, &summary, rows, &mut index)?;
            if by_slope {
                last_slope = slope;
            }
        }
        if interrupted {
            bail!(
                "interrupted at step {steps} (t = {} s); the checkpoint is saved: continue with --resume",
                run.state().time_s()
            );
        }
        if last_log.elapsed().as_secs_f64() >= 0.25 {
            last_log = Instant::now();
            progress.show(&run, started, steps_at_start);
        }
    };
    progress.finish();
    if sampled_at != Some(run.state().steps()) {
        let sample = run.sample();
        summary.observe(&sample, &run);
        series.write(&sample).context("writing timeseries.csv")?;
    }
    summary.finish(
        &run,
        started.elapsed().as_secs_f64(),
        run.state().steps() - steps_at_start,
    );
    let json = serde_json::to_string_pretty(&summary).context("the summary")?;
    write_atomically(&out.join("summary.json"), json.as_bytes()).context("writing summary.json")?;
    shearband::figures::draw(out, config.loading.slope_deg).map_err(|e| anyhow::anyhow!(e))?;
    for event in run.events() {
        eprintln!(
            "{:>8} ended at t = {:.6} s: {}",
            event.phase.name(),
            event.t_s,
            event.reason
        );
    }
    for warning in run.warnings() {
        eprintln!("warning: {warning}");
    }
    result.map_err(anyhow::Error::from)
}

fn plot(dir: &Path) -> Result<()> {
    let text = std::fs::read_to_string(dir.join("config.toml"))
        .with_context(|| format!("reading {}/config.toml", dir.display()))?;
    let config = Config::from_toml_str(&text).map_err(|e| anyhow::anyhow!("{e}"))?;
    shearband::figures::draw(dir, config.loading.slope_deg).map_err(|e| anyhow::anyhow!(e))?;
    eprintln!("figures written to {}", dir.display());
    Ok(())
}

fn mesh(
    out: &Path,
    layers: Option<usize>,
    columns: Option<usize>,
    seed: Option<u64>,
    cell_size: Option<f64>,
    jitter: Option<f64>,
) -> Result<()> {
    let mut config = Config::default();
    let sets = [
        layers.map(|v| format!("packing.layers={v}")),
        columns.map(|v| format!("packing.columns={v}")),
        seed.map(|v| format!("packing.seed={v}")),
        cell_size.map(|v| format!("packing.cell_size_m={v:e}")),
        jitter.map(|v| format!("packing.jitter={v:e}")),
    ];
    for set in sets.iter().flatten() {
        config.set(set).with_context(|| set.clone())?;
    }
    config
        .validate()
        .map_err(|e| anyhow::anyhow!("invalid configuration:\n{e}"))?;
    let tessellation =
        voronoi::tessellate(&config.tessellation_config()).context("the tessellation")?;
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let json = serde_json::to_string(&tessellation).context("the tessellation's JSON")?;
    write_atomically(&out.join("tessellation.json"), json.as_bytes())
        .context("writing tessellation.json")?;
    write_atomically(
        &out.join("tessellation.svg"),
        tessellation.to_svg().as_bytes(),
    )
    .context("writing tessellation.svg")?;
    eprintln!("{} cells written to {}", tessellation.len(), out.display());
    Ok(())
}
