//! The `shearband` command: run one band from a configuration, or write its mesh.

use std::io::BufWriter;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::{Parser, Subcommand};
use shearband::config::Config;
use shearband::output::{Summary, TimeSeries, write_atomically};
use shearband::run::Run;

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
        Command::Run { config, out, sets } => report(run(config.as_deref(), &out, &sets)),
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

fn run(config: Option<&Path>, out: &Path, sets: &[String]) -> Result<()> {
    let config = load_config(config, sets)?;
    if out.join("timeseries.csv").exists() {
        bail!(
            "{} already holds a run; choose another --out",
            out.display()
        );
    }
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let text = config
        .to_toml_string()
        .context("writing the configuration")?;
    write_atomically(&out.join("config.toml"), text.as_bytes()).context("writing config.toml")?;
    let started = Instant::now();
    let mut run = Run::new(&config)?;
    let file =
        std::fs::File::create(out.join("timeseries.csv")).context("creating timeseries.csv")?;
    let mut series = TimeSeries::new(BufWriter::new(file)).context("writing timeseries.csv")?;
    let mut summary = Summary::new(&config);
    let every = config.output.sample_every_steps.max(1);
    let mut last_log = Instant::now();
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
        }
        if last_log.elapsed().as_secs_f64() >= 2.0 {
            last_log = Instant::now();
            let wall = started.elapsed().as_secs_f64();
            eprintln!(
                "{:>8} t = {:.4} s  step {steps}  {:.0} steps/s  {}",
                run.phase().name(),
                run.state().time_s(),
                steps as f64 / wall,
                run.water().map_or_else(String::new, |w| format!(
                    "p = {:.4e} Pa  T = {:.3} K",
                    w.state().p(),
                    w.state().t()
                )),
            );
        }
    };
    let sample = run.sample();
    summary.observe(&sample, &run);
    series.write(&sample).context("writing timeseries.csv")?;
    summary.finish(&run, started.elapsed().as_secs_f64());
    let json = serde_json::to_string_pretty(&summary).context("the summary")?;
    write_atomically(&out.join("summary.json"), json.as_bytes()).context("writing summary.json")?;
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
