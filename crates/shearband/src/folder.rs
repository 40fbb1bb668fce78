//! A run folder (issue 5, "Outputs of a run"): a run stepped to its end with its files
//! written as it goes — `config.toml`, the streamed `timeseries.csv`, checkpoints and
//! their index, VTK frames, the packing pictures at the start and end of the shearing,
//! then `summary.json` and the figures. A new run, a branch from another run's
//! checkpoint and a resume all end in the same loop; the `shearband` command and the
//! study call them in-process, each with its own [`Monitor`]. A new run can also lead
//! others to its tilt ([`run_leading`]): runs that differ only in what is first read
//! from the tilt on ([`Config::until_tilt`]) are deposited and loaded once, and each is
//! carried on from there in its own folder ([`run_fork`]), every file as its own run
//! from the start would have written it.

use std::collections::BTreeMap;
use std::fs::{self, File};
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result, anyhow, bail};

use crate::config::Config;
use crate::output::{Checkpoint, Summary, TimeSeries, write_atomically};
use crate::run::{Phase, Run};

/// What watches a run from outside: its progress, an interruption, its log.
pub trait Monitor {
    /// Called about four times a second (wall time) with the run and its speed.
    fn show(&mut self, run: &Run, steps_per_s: f64);
    /// Whether the run should stop now, after saving a checkpoint (an interrupt).
    fn interrupted(&self) -> bool {
        false
    }
    /// A line of the run's log: a phase's end with its reason, a warning.
    fn log(&mut self, line: &str);
}

/// A one-line account of a run in progress: phase, simulated time, steps per second,
/// and the water's p and T once closed.
#[must_use]
pub fn progress_message(run: &Run, steps_per_s: f64) -> String {
    let water = run.water().map_or_else(String::new, |w| {
        format!("  p {:.3e} Pa  T {:.3} K", w.state().p(), w.state().t())
    });
    format!(
        "{:>7} t {:.4} s  {steps_per_s:.0} steps/s{water}",
        run.phase().name(),
        run.state().time_s()
    )
}

/// The picture of the packing when the shearing starts (the tilt, or the branch point).
pub const PICTURE_START: &str = "packing_start.svg";
/// The picture of the packing at the run's end.
pub const PICTURE_END: &str = "packing_end.svg";

/// The keys a branch may override: `[water]`, `loading.slope_deg`,
/// `loading.tilt_rate_deg_s`, `[time]` and `[output]`.
#[must_use]
pub fn branchable(key: &str) -> bool {
    let section = key.split('.').next().unwrap_or("");
    matches!(section, "water" | "time" | "output")
        || key == "loading.slope_deg"
        || key == "loading.tilt_rate_deg_s"
}

/// Runs `config` into the new folder `out` (refused if it holds a run already), the
/// summary carrying `labels`.
///
/// # Errors
///
/// A folder that holds a run, an invalid configuration, a file that cannot be written,
/// or the run's own failure (the files so far are kept).
pub fn run_new(
    config: &Config,
    out: &Path,
    labels: BTreeMap<String, String>,
    monitor: &mut dyn Monitor,
) -> Result<Summary> {
    run_leading(config, out, labels, None, monitor)
}

/// A run to be carried on from another's state at the first instant of its tilt, into
/// its own folder (see [`Run::follow`]).
#[derive(Clone, Debug)]
pub struct Follower {
    /// Its configuration: the leader's as far as [`Config::until_tilt`] goes.
    pub config: Config,
    /// Its folder, which must not hold a run.
    pub out: PathBuf,
    /// Its summary's labels.
    pub labels: BTreeMap<String, String>,
}

/// The followers a run leads to its tilt, and what takes each one's [`Fork`] (or the
/// reason there is none) there. Those still in `followers` when the leader ends were
/// not reached: the leader failed or was interrupted before its tilt.
pub struct Lead<'a> {
    /// The followers not yet handed off.
    pub followers: Vec<Follower>,
    /// Takes a follower's fork, or the follower and why it could not be forked.
    pub hand_off: &'a mut dyn FnMut(std::result::Result<Fork, (Follower, anyhow::Error)>),
}

impl std::fmt::Debug for Lead<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Lead")
            .field("followers", &self.followers)
            .finish_non_exhaustive()
    }
}

/// A follower at the first instant of its tilt, its folder written up to there as its
/// own run would have written it: [`run_fork`] carries it on.
#[derive(Debug)]
pub struct Fork {
    out: PathBuf,
    /// The leader's folder.
    from: PathBuf,
    progress: Progress,
}

impl Fork {
    /// The follower's folder.
    #[must_use]
    pub fn out(&self) -> &Path {
        &self.out
    }
}

/// A run, its summary so far, the time-series rows and the checkpoints its folder holds.
#[derive(Debug)]
struct Progress {
    run: Run,
    summary: Summary,
    rows: u64,
    index: Vec<String>,
}

impl Progress {
    /// A run and its summary before their first step's files.
    fn start(run: Run, summary: Summary) -> Self {
        Self {
            run,
            summary,
            rows: 0,
            index: Vec::new(),
        }
    }
}

/// [`run_new`], leading `lead`'s followers (if any) to its tilt and handing each its
/// [`Fork`] there, before the leader's own sample of that step.
///
/// # Errors
///
/// As [`run_new`]; a follower that cannot be forked goes to `hand_off` with the reason
/// and does not stop the leader.
pub fn run_leading(
    config: &Config,
    out: &Path,
    labels: BTreeMap<String, String>,
    lead: Option<&mut Lead<'_>>,
    monitor: &mut dyn Monitor,
) -> Result<Summary> {
    let run = Run::new(config)?;
    let series = start_folder(out, config)?;
    let mut summary = Summary::new(config);
    summary.labels = labels;
    drive(
        out,
        Progress::start(run, summary),
        series,
        false,
        lead,
        monitor,
    )
}

/// Carries `fork` on to its run's end in its folder.
///
/// # Errors
///
/// A file that cannot be written or the run's own failure.
pub fn run_fork(fork: Fork, monitor: &mut dyn Monitor) -> Result<Summary> {
    let series = append_series(&fork.out)?;
    monitor.log(&format!(
        "carried on from {} at its tilt (step {}): deposited and loaded once for both",
        fork.from.display(),
        fork.progress.run.state().steps()
    ));
    drive(&fork.out, fork.progress, series, true, None, monitor)
}

/// `follower`'s fork from the leader's run, summary, rows and checkpoint index at the
/// first instant of its tilt, the leader's folder `from` holding everything up to there: the follower's folder gets its
/// own `config.toml`, the same time series and frames, and each checkpoint with the
/// follower's configuration and labels in place of the leader's (its state is the same
/// bits).
fn fork_folder(
    from: &Path,
    (run, summary, rows, index): (&Run, &Summary, u64, &[String]),
    follower: &Follower,
) -> Result<Fork> {
    let run = run.follow(&follower.config)?;
    let relabel = |summary: &Summary| {
        let mut summary = summary.clone();
        summary.config = follower.config.clone();
        summary.labels = follower.labels.clone();
        summary
    };
    let out = &follower.out;
    prepare_folder(out, &follower.config)?;
    fs::copy(from.join("timeseries.csv"), out.join("timeseries.csv"))
        .context("copying the leader's timeseries.csv")?;
    for line in index {
        let file = line.rsplit(',').next().context("a malformed index line")?;
        let path = from.join("checkpoints").join(file);
        let bytes = fs::read(&path).with_context(|| format!("reading {}", path.display()))?;
        let mut checkpoint =
            Checkpoint::from_bytes(&bytes).map_err(|e| anyhow!("{}: {e}", path.display()))?;
        checkpoint.run.relabel(&follower.config);
        checkpoint.summary = relabel(&checkpoint.summary);
        let bytes = checkpoint.to_bytes().map_err(|e| anyhow!(e))?;
        write_atomically(&out.join("checkpoints").join(file), &bytes)
            .context("writing a checkpoint")?;
    }
    let index_file = from.join("checkpoints").join("index.csv");
    if index_file.exists() {
        fs::copy(&index_file, out.join("checkpoints").join("index.csv"))
            .context("copying the checkpoint index")?;
    }
    let frames = from.join("frames");
    if frames.exists() {
        fs::create_dir_all(out.join("frames")).context("creating frames/")?;
        for entry in fs::read_dir(&frames).context("reading frames/")? {
            let entry = entry.context("reading frames/")?;
            fs::copy(entry.path(), out.join("frames").join(entry.file_name()))
                .context("copying a frame")?;
        }
        fs::copy(from.join("frames.pvd"), out.join("frames.pvd")).context("copying frames.pvd")?;
    }
    Ok(Fork {
        out: out.clone(),
        from: from.to_path_buf(),
        progress: Progress {
            run,
            summary: relabel(summary),
            rows,
            index: index.to_vec(),
        },
    })
}

/// Branches a new run into `out` from the checkpoint file `from`, with the overrides
/// `sets` (`section.key=value`, only [`branchable`] keys); the summary records the parent
/// as its folder's name and step.
///
/// # Errors
///
/// An unreadable or damaged checkpoint, a key a branch may not change (named), an
/// invalid value, a folder that holds a run, or the run's own failure.
pub fn run_branch(
    from: &Path,
    out: &Path,
    sets: &[String],
    labels: BTreeMap<String, String>,
    monitor: &mut dyn Monitor,
) -> Result<Summary> {
    let bytes = fs::read(from).with_context(|| format!("reading {}", from.display()))?;
    let checkpoint =
        Checkpoint::from_bytes(&bytes).map_err(|e| anyhow!("{}: {e}", from.display()))?;
    let mut config = checkpoint.run.config().clone();
    for set in sets {
        let key = set.split('=').next().unwrap_or("").trim();
        if !branchable(key) {
            bail!(
                "--set {set}: a branch may override only [water], loading.slope_deg, \
                 loading.tilt_rate_deg_s, [time] and [output], not {key}"
            );
        }
        config.set(set).with_context(|| format!("--set {set}"))?;
    }
    let run = checkpoint.run.branch(&config)?;
    let series = start_folder(out, run.config())?;
    let mut summary = Summary::new(run.config());
    summary.labels = labels;
    // The parent as its run folder's name (the checkpoint sits in its `checkpoints/`).
    let parent = from
        .parent()
        .and_then(Path::parent)
        .and_then(Path::file_name)
        .map_or_else(|| "?".to_owned(), |n| n.to_string_lossy().into_owned());
    summary.parent = Some((parent, run.state().steps()));
    drive(
        out,
        Progress::start(run, summary),
        series,
        false,
        None,
        monitor,
    )
}

/// The checkpoints listed in `dir/checkpoints/index.csv`, as its lines without the
/// header (`step,t_s,phase,slope_deg,file`); empty if there is no index.
///
/// # Errors
///
/// An index that exists but cannot be read.
pub fn checkpoint_index(dir: &Path) -> Result<Vec<String>> {
    let path = dir.join("checkpoints").join("index.csv");
    match fs::read_to_string(&path) {
        Ok(text) => Ok(text.lines().skip(1).map(str::to_owned).collect()),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(Vec::new()),
        Err(e) => Err(e).with_context(|| format!("reading {}", path.display())),
    }
}

/// Continues the run in `out` from the last checkpoint of its index: the time series
/// is cut back to the rows the checkpoint had seen, and the run goes on to its end.
///
/// # Errors
///
/// No checkpoint, a damaged one, a time series shorter than the checkpoint's, or the
/// run's own failure.
pub fn run_resume(out: &Path, monitor: &mut dyn Monitor) -> Result<Summary> {
    let lines = checkpoint_index(out)?;
    let last = lines
        .last()
        .with_context(|| format!("{} has no checkpoint to resume from", out.display()))?;
    let file = last.rsplit(',').next().context("a malformed index line")?;
    let path = out.join("checkpoints").join(file);
    let bytes = fs::read(&path).with_context(|| format!("reading {}", path.display()))?;
    let checkpoint =
        Checkpoint::from_bytes(&bytes).map_err(|e| anyhow!("{}: {e}", path.display()))?;
    let series_path = out.join("timeseries.csv");
    let text = fs::read_to_string(&series_path)
        .with_context(|| format!("reading {}", series_path.display()))?;
    let keep = 1 + usize::try_from(checkpoint.rows).context("row count")?;
    let kept: Vec<&str> = text.lines().take(keep).collect();
    if kept.len() < keep {
        bail!(
            "{} has {} rows, fewer than its checkpoint's {}",
            series_path.display(),
            kept.len().saturating_sub(1),
            checkpoint.rows
        );
    }
    let mut cut = kept.join("\n");
    cut.push('\n');
    write_atomically(&series_path, cut.as_bytes()).context("cutting timeseries.csv back")?;
    let series = append_series(out)?;
    monitor.log(&format!(
        "resuming from {} (step {})",
        path.display(),
        checkpoint.run.state().steps()
    ));
    let progress = Progress {
        run: checkpoint.run,
        summary: checkpoint.summary,
        rows: checkpoint.rows,
        index: lines,
    };
    drive(out, progress, series, false, None, monitor)
}

/// The time series in `out`, reopened to append.
fn append_series(out: &Path) -> Result<TimeSeries<BufWriter<File>>> {
    let file = fs::OpenOptions::new()
        .append(true)
        .open(out.join("timeseries.csv"))
        .context("reopening timeseries.csv")?;
    Ok(TimeSeries::append(BufWriter::new(file)))
}

/// Prepares a new run folder: refuses one that holds a run, writes the configuration
/// and starts the time series.
fn start_folder(out: &Path, config: &Config) -> Result<TimeSeries<BufWriter<File>>> {
    prepare_folder(out, config)?;
    let file = File::create(out.join("timeseries.csv")).context("creating timeseries.csv")?;
    TimeSeries::new(BufWriter::new(file)).context("writing timeseries.csv")
}

/// Refuses a folder that holds a run; creates it with its `checkpoints/` and writes the
/// configuration.
fn prepare_folder(out: &Path, config: &Config) -> Result<()> {
    if out.join("timeseries.csv").exists() {
        bail!(
            "{} already holds a run; choose another --out, or --resume it",
            out.display()
        );
    }
    fs::create_dir_all(out.join("checkpoints"))
        .with_context(|| format!("creating {}", out.display()))?;
    let text = config
        .to_toml_string()
        .context("writing the configuration")?;
    write_atomically(&out.join("config.toml"), text.as_bytes()).context("writing config.toml")
}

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
    let bytes = checkpoint.to_bytes().map_err(|e| anyhow!(e))?;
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

/// Writes the picture of the packing `name` in `out`.
fn picture(out: &Path, run: &Run, name: &str, title: &str) -> Result<()> {
    let svg = crate::pictures::speed_picture(run.state(), title, None);
    write_atomically(&out.join(name), svg.as_bytes()).with_context(|| format!("writing {name}"))
}

/// Steps `progress`'s run to its end, writing the time series, the checkpoints, the
/// frames, the pictures, the summary and the figures; returns the summary. With
/// `mid_step`, the run has just taken a step whose sample and files are still to be
/// written (a fork). A `lead`'s followers are forked at the first step that starts the
/// tilt, before its sample.
fn drive(
    out: &Path,
    progress: Progress,
    mut series: TimeSeries<BufWriter<File>>,
    mid_step: bool,
    mut lead: Option<&mut Lead<'_>>,
    monitor: &mut dyn Monitor,
) -> Result<Summary> {
    let Progress {
        mut run,
        mut summary,
        mut rows,
        mut index,
    } = progress;
    let config = summary.config.clone();
    let started = Instant::now();
    let steps_at_start = run.state().steps();
    let every = config.output.sample_every_steps.max(1);
    let checkpoint_every = config.output.checkpoint_every_steps;
    let frame_every = config.output.frame_every_steps;
    let mut frames = crate::frames::Frames::resume(out, run.state().time_s());
    let mut last_show = Instant::now();
    let mut sampled_at = None;
    let mut last_slope = run.slope_deg();
    let mut pictured = out.join(PICTURE_START).exists();
    let mut stepped = mid_step;
    let result = loop {
        if !stepped {
            if run.is_finished() {
                break Ok(());
            }
            if let Err(e) = run.step() {
                break Err(e);
            }
        }
        stepped = false;
        if let Some(lead) = lead.as_deref_mut() {
            if !lead.followers.is_empty() && run.phase() >= Phase::Tilt {
                let leader = (&run, &summary, rows, index.as_slice());
                for follower in std::mem::take(&mut lead.followers) {
                    let fork = fork_folder(out, leader, &follower).map_err(|e| (follower, e));
                    (lead.hand_off)(fork);
                }
            }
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
        if !pictured && run.phase() >= Phase::Tilt {
            let title = format!("t = {:.4} s, start of the shearing", run.state().time_s());
            picture(out, &run, PICTURE_START, &title)?;
            pictured = true;
        }
        let interrupted = monitor.interrupted();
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
                "interrupted at step {steps} (t = {} s); the checkpoint is saved: continue \
                 with --resume",
                run.state().time_s()
            );
        }
        if last_show.elapsed().as_secs_f64() >= 0.25 {
            last_show = Instant::now();
            let rate = (steps - steps_at_start) as f64 / started.elapsed().as_secs_f64().max(1e-9);
            monitor.show(&run, rate);
        }
    };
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
    if let Err(e) = &result {
        summary.error = Some(e.to_string());
    }
    let json = serde_json::to_string_pretty(&summary).context("the summary")?;
    write_atomically(&out.join("summary.json"), json.as_bytes()).context("writing summary.json")?;
    crate::figures::draw(out, config.loading.slope_deg).map_err(|e| anyhow!(e))?;
    let title = format!("t = {:.4} s, end of the run", run.state().time_s());
    picture(out, &run, PICTURE_END, &title)?;
    for event in run.events() {
        monitor.log(&format!(
            "{:>8} ended at t = {:.6} s: {}",
            event.phase.name(),
            event.t_s,
            event.reason
        ));
    }
    for warning in run.warnings() {
        monitor.log(&format!("warning: {warning}"));
    }
    result?;
    Ok(summary)
}
