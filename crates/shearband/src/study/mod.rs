//! The thickness study and any other (issue 6): a [`Spec`] expanded into runs, run in
//! parallel in-process (one thread per core, a progress bar per run and one overall),
//! the trigger parts' branches started as their tilts finish, then the study folder's
//! tables and figures built from the run folders ([`collect`]). A study folder is
//! resumable: a run with a summary is kept, one with checkpoints is resumed, any other
//! is started again.
//!
//! Runs to be started that differ only in what a run first reads at its tilt
//! ([`Config::until_tilt`]: the heating, the water's closing, the blocks, the slope and
//! tilt rate, the end of the run) are deposited and loaded once: the first leads the
//! others to its tilt, where each is forked into its own folder and carried on by
//! itself ([`folder::run_leading`]). Every file is as the run from the start would have
//! written it, but a follower's `wall_s` and `polygon_steps_per_s` count only its own
//! steps, from the tilt. The default study settles each thickness's seed-1 band once for
//! its three runs.

pub mod cli;
pub mod collect;
pub mod plan;
pub mod spec;

use std::collections::{BTreeMap, VecDeque};
use std::fs;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Condvar, Mutex};
use std::time::Instant;

use anyhow::{Context, Result, anyhow, bail};
use indicatif::{MultiProgress, ProgressBar, ProgressDrawTarget, ProgressStyle};

pub use spec::{Branch, Job, Part, Role, Spec, SpecError};

use crate::config::Config;
use crate::figures::Columns;
use crate::folder::{self, Follower, Fork, Lead, Monitor};
use crate::output::Summary;
use crate::run::Run;

/// The default study: `fixtures/shearband/thickness-study.toml`, built in.
pub const THICKNESS_STUDY: &str =
    include_str!("../../../../fixtures/shearband/thickness-study.toml");

/// How a study runs.
#[derive(Clone, Debug)]
pub struct Options {
    /// The study folder (`runs/` and the tables and figures go in it).
    pub out: PathBuf,
    /// The shortened pipeline of the spec's `[quick]`.
    pub quick: bool,
    /// Runs at once (at least 1).
    pub threads: usize,
    /// Progress bars on stderr (a terminal); otherwise a line per run every 30 s.
    pub bars: bool,
    /// Nothing on stderr but errors (the tests).
    pub quiet: bool,
}

impl Options {
    /// The defaults: `study/`, the full study, one run per core, bars on a terminal.
    #[must_use]
    pub fn new(out: PathBuf) -> Self {
        Self {
            out,
            quick: false,
            threads: std::thread::available_parallelism().map_or(1, usize::from),
            bars: std::io::stderr().is_terminal(),
            quiet: false,
        }
    }
}

/// What became of a study's runs.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Report {
    /// The runs that finished now or before, by folder name.
    pub finished: Vec<String>,
    /// The runs that failed, with their error.
    pub failed: Vec<(String, String)>,
    /// The branches not run, with the reason (a tilt that never gave way).
    pub skipped: Vec<(String, String)>,
}

/// A unit of work for the pool.
#[derive(Debug)]
enum Work {
    /// A run from the start, leading `followers` to its tilt.
    Fresh {
        /// The run.
        job: Box<Job>,
        /// The runs that differ from it only from the tilt on.
        followers: Vec<Job>,
    },
    /// A follower, forked at its leader's tilt.
    Follow {
        /// The run.
        job: Box<Job>,
        /// Its state and folder at the tilt.
        fork: Box<Fork>,
    },
    /// A branch, once its tilt is done.
    Branch {
        /// The tilt's folder name.
        tilt: String,
        /// How far below δ_c.
        margin_deg: f64,
        /// The branch.
        branch: Branch,
    },
}

impl Work {
    fn name(&self) -> &str {
        match self {
            Self::Fresh { job, .. } | Self::Follow { job, .. } => &job.name,
            Self::Branch { branch, .. } => &branch.name,
        }
    }

    /// The run's job, but for a branch.
    fn job(&self) -> Option<&Job> {
        match self {
            Self::Fresh { job, .. } | Self::Follow { job, .. } => Some(job),
            Self::Branch { .. } => None,
        }
    }
}

/// `jobs` as work in their order, each run to be started from scratch (no summary or
/// checkpoint in its folder) leading the later ones whose configurations agree with its
/// own until the tilt. A follower's unfinished folder is cleared now: it will be
/// written by its fork.
fn lead_groups(jobs: Vec<Job>, runs: &Path) -> Result<Vec<Work>> {
    let mut work: Vec<Work> = Vec::new();
    // The index in `work` of each fresh leader, by its configuration until the tilt.
    let mut leaders: Vec<(Config, usize)> = Vec::new();
    for job in jobs {
        let dir = runs.join(&job.name);
        let fresh =
            !dir.join("summary.json").exists() && folder::checkpoint_index(&dir)?.is_empty();
        let key = job.config.until_tilt();
        let leader = leaders
            .iter()
            .find(|(k, _)| fresh && *k == key)
            .map(|&(_, i)| i);
        match leader {
            Some(i) => {
                if dir.exists() {
                    fs::remove_dir_all(&dir)
                        .with_context(|| format!("clearing the unfinished {}", dir.display()))?;
                }
                if let Work::Fresh { followers, .. } = &mut work[i] {
                    followers.push(job);
                }
            }
            None => {
                if fresh {
                    leaders.push((key, work.len()));
                }
                work.push(Work::Fresh {
                    job: Box::new(job),
                    followers: Vec::new(),
                });
            }
        }
    }
    Ok(work)
}

/// The queue the workers share.
#[derive(Debug, Default)]
struct Queue {
    work: VecDeque<Work>,
    /// Work taken and not yet done (it may add branches).
    running: usize,
    report: Report,
}

/// Runs `spec` into `options.out` and builds its tables and figures.
///
/// # Errors
///
/// A spec that does not expand, a study folder that cannot be written, or an interrupt
/// (every running run saves a checkpoint first). Failed runs do not stop the others:
/// they are in the [`Report`], and the tables are built from the runs that finished.
pub fn run(spec: &Spec, options: &Options, interrupted: &AtomicBool) -> Result<Report> {
    let jobs = spec
        .jobs(options.quick)
        .map_err(|e| anyhow!("the study's spec: {e}"))?;
    let runs = options.out.join("runs");
    fs::create_dir_all(&runs).with_context(|| format!("creating {}", runs.display()))?;
    let total: usize = jobs
        .iter()
        .map(|j| match &j.role {
            Role::Run => 1,
            Role::Tilt { branches, .. } => 1 + branches.len(),
        })
        .sum();
    // Tilts first: their branches come after them, and they lead the runs that share
    // their bands.
    let (tilts, others): (Vec<Job>, Vec<Job>) = jobs
        .into_iter()
        .partition(|j| matches!(j.role, Role::Tilt { .. }));
    let work = lead_groups(tilts.into_iter().chain(others).collect(), &runs)?;
    let queue = Mutex::new(Queue {
        work: work.into(),
        ..Queue::default()
    });
    let wake = Condvar::new();
    let multi = MultiProgress::with_draw_target(if options.bars && !options.quiet {
        ProgressDrawTarget::stderr()
    } else {
        ProgressDrawTarget::hidden()
    });
    let overall = multi.add(ProgressBar::new(total as u64));
    overall.set_style(
        ProgressStyle::with_template("study {pos}/{len} runs [{bar:30}] {elapsed_precise} {msg}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let started = Instant::now();
    let threads = options.threads.max(1).min(total.max(1));
    let context = Shared {
        runs: &runs,
        options,
        multi: &multi,
        interrupted,
        queue: &queue,
        wake: &wake,
    };
    std::thread::scope(|scope| {
        for _ in 0..threads {
            scope.spawn(|| worker(&context, &overall));
        }
    });
    overall.finish_and_clear();
    let report = queue
        .into_inner()
        .map_err(|_| anyhow!("a study worker panicked"))?
        .report;
    if interrupted.load(Ordering::Relaxed) {
        bail!(
            "interrupted: the running runs saved checkpoints; run the same command again to \
             go on"
        );
    }
    let built =
        collect::collect(&options.out).context("building the study's tables and figures")?;
    if !options.quiet {
        eprintln!(
            "study: {} runs finished, {} failed, {} branches not run, in {:.0} s; {} rows in {}",
            report.finished.len(),
            report.failed.len(),
            report.skipped.len(),
            started.elapsed().as_secs_f64(),
            built.rows,
            options.out.join("summary.csv").display()
        );
        for (name, error) in &report.failed {
            eprintln!("  failed: {name}: {error}");
        }
        for (name, reason) in &report.skipped {
            eprintln!("  not run: {name}: {reason}");
        }
    }
    Ok(report)
}

/// What every worker reads.
struct Shared<'a> {
    runs: &'a Path,
    options: &'a Options,
    multi: &'a MultiProgress,
    interrupted: &'a AtomicBool,
    queue: &'a Mutex<Queue>,
    wake: &'a Condvar,
}

impl Shared<'_> {
    /// A line of run `name`'s log on stderr, above the bars (none when quiet).
    fn log(&self, name: &str, line: &str) {
        if self.options.quiet {
            return;
        }
        let line = format!("{name}: {}", line.trim_start());
        if self.options.bars {
            self.multi.suspend(|| eprintln!("{line}"));
        } else {
            eprintln!("{line}");
        }
    }

    /// Puts `work` first in the queue (a follower forked, or one whose leader did not
    /// reach its tilt) and wakes a worker for it.
    fn push_front(&self, work: Work) {
        if let Ok(mut q) = self.queue.lock() {
            q.work.push_front(work);
        }
        self.wake.notify_all();
    }
}

/// Takes work from the queue until it is empty and nothing running can add to it.
fn worker(context: &Shared<'_>, overall: &ProgressBar) {
    let (queue, wake) = (context.queue, context.wake);
    loop {
        let work = {
            let Ok(mut q) = queue.lock() else { return };
            loop {
                if context.interrupted.load(Ordering::Relaxed) {
                    return;
                }
                if let Some(work) = q.work.pop_front() {
                    q.running += 1;
                    break work;
                }
                if q.running == 0 {
                    return;
                }
                q = match wake.wait(q) {
                    Ok(q) => q,
                    Err(_) => return,
                };
            }
        };
        let name = work.name().to_owned();
        // A failed tilt's branches are not run.
        let branches: Vec<String> = match work.job().map(|j| &j.role) {
            Some(Role::Tilt { branches, .. }) => branches.iter().map(|b| b.name.clone()).collect(),
            _ => Vec::new(),
        };
        let outcome = execute(work, context);
        let Ok(mut q) = queue.lock() else { return };
        q.running -= 1;
        match outcome {
            Ok(branches) => {
                q.report.finished.push(name);
                // A tilt's branches go first: they are the longest runs left.
                for b in branches.into_iter().rev() {
                    match b {
                        Ok(work) => q.work.push_front(work),
                        Err((branch, reason)) => {
                            overall.inc(1);
                            q.report.skipped.push((branch, reason));
                        }
                    }
                }
            }
            Err(e) => {
                for b in branches {
                    overall.inc(1);
                    q.report
                        .skipped
                        .push((b, format!("its tilt {name} failed")));
                }
                q.report.failed.push((name, format!("{e:#}")));
            }
        }
        overall.inc(1);
        drop(q);
        wake.notify_all();
    }
}

/// A branch ready to run, or the branch's name and why it is not run.
type BranchWork = std::result::Result<Work, (String, String)>;

/// Runs one piece of work to its end (or keeps it, if it is done); a tilt returns its
/// branches.
fn execute(work: Work, context: &Shared<'_>) -> Result<Vec<BranchWork>> {
    let dir = context.runs.join(work.name());
    let mut monitor = StudyMonitor::new(work.name(), context);
    let (summary, job) = match work {
        Work::Follow { job, fork } => (folder::run_fork(*fork, &mut monitor)?, Some(job)),
        Work::Fresh { job, followers } => {
            let summary = match kept(&dir, || Ok(job.config.clone()), &mut monitor)? {
                Some(summary) => {
                    for follower in followers {
                        context.push_front(alone(follower));
                    }
                    summary
                }
                None => lead(&job, followers, context, &mut monitor)?,
            };
            (summary, Some(job))
        }
        Work::Branch {
            tilt,
            margin_deg,
            branch,
        } => {
            let expected = || expected_branch_config(context, &tilt, margin_deg, &branch);
            let summary = match kept(&dir, expected, &mut monitor)? {
                Some(summary) => summary,
                None => {
                    let (checkpoint, sets) = branch_sets(context, &tilt, margin_deg, &branch)?;
                    folder::run_branch(
                        &checkpoint,
                        &dir,
                        &sets,
                        branch.labels.clone(),
                        &mut monitor,
                    )?
                }
            };
            (summary, None)
        }
    };
    monitor.done(&summary);
    let Some(job) = job else {
        return Ok(Vec::new());
    };
    let Role::Tilt {
        margin_deg,
        branches,
    } = &job.role
    else {
        return Ok(Vec::new());
    };
    let name = &job.name;
    let point = branch_point(&dir, *margin_deg)?;
    Ok(branches
        .iter()
        .map(|b| match &point {
            Some(_) => Ok(Work::Branch {
                tilt: name.clone(),
                margin_deg: *margin_deg,
                branch: b.clone(),
            }),
            None => Err((
                b.name.clone(),
                match summary.critical_slope_deg {
                    None => format!(
                        "{name} did not give way up to {}°",
                        summary.config.loading.slope_deg
                    ),
                    Some(c) => {
                        format!("{name} has no checkpoint at or below {c:.2}° − {margin_deg}°")
                    }
                },
            )),
        })
        .collect())
}

/// The summary of the run in `dir` if it is done, or done now by resuming it from its
/// last checkpoint; `None` (the folder cleared) if it is to be started. A folder kept or
/// resumed must hold the `expected` configuration.
fn kept(
    dir: &Path,
    expected: impl FnOnce() -> Result<Config>,
    monitor: &mut StudyMonitor<'_>,
) -> Result<Option<Summary>> {
    let resumable = !folder::checkpoint_index(dir)?.is_empty();
    if resumable || dir.join("summary.json").exists() {
        same_configuration(dir, &expected()?)?;
    }
    if let Some(summary) = finished(dir)? {
        monitor.log("already done: kept");
        Ok(Some(summary))
    } else if resumable {
        folder::run_resume(dir, monitor).map(Some)
    } else {
        if dir.exists() {
            fs::remove_dir_all(dir)
                .with_context(|| format!("clearing the unfinished {}", dir.display()))?;
        }
        Ok(None)
    }
}

/// `job` to run by itself, from the start.
fn alone(job: Job) -> Work {
    Work::Fresh {
        job: Box::new(job),
        followers: Vec::new(),
    }
}

/// Runs `job` from the start, leading `followers` to its tilt: each fork goes to the
/// front of the queue; a follower that could not be forked, or that the leader did not
/// lead as far (it failed or was interrupted before its tilt), is queued to run alone.
fn lead(
    job: &Job,
    followers: Vec<Job>,
    context: &Shared<'_>,
    monitor: &mut StudyMonitor<'_>,
) -> Result<Summary> {
    let folders: Vec<Follower> = followers
        .iter()
        .map(|j| Follower {
            config: j.config.clone(),
            out: context.runs.join(&j.name),
            labels: j.labels.clone(),
        })
        .collect();
    let mut waiting: BTreeMap<PathBuf, Job> = followers
        .into_iter()
        .map(|j| (context.runs.join(&j.name), j))
        .collect();
    let result = {
        let mut hand_off = |fork: std::result::Result<Fork, (Follower, anyhow::Error)>| {
            let (out, work) = match fork {
                Ok(fork) => (fork.out().to_path_buf(), Ok(fork)),
                Err((follower, e)) => (follower.out, Err(e)),
            };
            let Some(job) = waiting.remove(&out) else {
                return;
            };
            context.push_front(match work {
                Ok(fork) => Work::Follow {
                    job: Box::new(job),
                    fork: Box::new(fork),
                },
                Err(e) => {
                    context.log(&job.name, &format!("not forked, run alone: {e:#}"));
                    alone(job)
                }
            });
        };
        let mut lead = Lead {
            followers: folders,
            hand_off: &mut hand_off,
        };
        let dir = context.runs.join(&job.name);
        folder::run_leading(
            &job.config,
            &dir,
            job.labels.clone(),
            Some(&mut lead),
            monitor,
        )
    };
    for job in waiting.into_values() {
        context.push_front(alone(job));
    }
    result
}

/// The configuration a branch runs: its tilt's with the branch's overrides and the held
/// slope.
fn expected_branch_config(
    context: &Shared<'_>,
    tilt: &str,
    margin_deg: f64,
    branch: &Branch,
) -> Result<Config> {
    let mut config = read_config(&context.runs.join(tilt))?;
    for set in branch_sets(context, tilt, margin_deg, branch)?.1 {
        config.set(&set).with_context(|| set.clone())?;
    }
    Ok(config)
}

/// A branch's checkpoint in its tilt's folder and its overrides: the branch's own, then
/// the slope of that checkpoint, held.
fn branch_sets(
    context: &Shared<'_>,
    tilt: &str,
    margin_deg: f64,
    branch: &Branch,
) -> Result<(PathBuf, Vec<String>)> {
    let (checkpoint, slope) = branch_point(&context.runs.join(tilt), margin_deg)?
        .ok_or_else(|| anyhow!("{tilt} has no branch point"))?;
    let mut sets = branch.sets.clone();
    sets.push(format!("loading.slope_deg={slope}"));
    Ok((checkpoint, sets))
}

/// The configuration a run folder records.
fn read_config(dir: &Path) -> Result<Config> {
    let path = dir.join("config.toml");
    let text = fs::read_to_string(&path).with_context(|| format!("reading {}", path.display()))?;
    Config::from_toml_str(&text).map_err(|e| anyhow!("{}: {e}", path.display()))
}

/// Refuses to keep or resume the run in `dir` if it ran another configuration than
/// `expected` (a study folder reused for another spec, or `--quick` into a full study's
/// folder), naming the first difference.
fn same_configuration(dir: &Path, expected: &Config) -> Result<()> {
    let found = read_config(dir)?;
    if &found == expected {
        return Ok(());
    }
    let (a, b) = (
        found.to_toml_string().unwrap_or_default(),
        expected.to_toml_string().unwrap_or_default(),
    );
    let difference = a
        .lines()
        .zip(b.lines())
        .find(|(x, y)| x != y)
        .map_or_else(String::new, |(x, y)| {
            format!(" (it has `{x}`, the study `{y}`)")
        });
    bail!(
        "{} holds a run of another configuration{difference}: choose another --out, or \
         delete it",
        dir.display()
    )
}

/// The summary of a finished run in `dir` (one with `summary.json` and no error).
fn finished(dir: &Path) -> Result<Option<Summary>> {
    let path = dir.join("summary.json");
    let Ok(text) = fs::read_to_string(&path) else {
        return Ok(None);
    };
    let summary: Summary =
        serde_json::from_str(&text).with_context(|| format!("reading {}", path.display()))?;
    if let Some(error) = &summary.error {
        bail!(
            "it failed before: {error} (delete {} to run it again)",
            dir.display()
        );
    }
    Ok(Some(summary))
}

/// The slope (degrees) from which on a tilt's block stayed above 1 % of the runaway
/// speed until it ran away: where the band gave way, read from the tilt's time series
/// in `dir` (`None` if the block never moved that fast).
///
/// The summary's `critical_slope_deg` is the slope at the runaway itself; during a
/// tilt at 20°/s the block takes some 0.5 s from giving way to the runaway speed, while
/// the tilt goes on by some 10°.
///
/// # Errors
///
/// A time series that does not read.
pub fn onset_slope_deg(dir: &Path, summary: &Summary) -> Result<Option<f64>> {
    let series = Columns::read(dir).map_err(|e| anyhow!(e))?;
    let index = |name: &str| {
        series
            .index(name)
            .map_err(|e| anyhow!("{}/timeseries.csv: {e}", dir.display()))
    };
    let (phase, slope, speed) = (index("phase")?, index("slope_deg")?, index("block_vx_m_s")?);
    let threshold = 0.01 * summary.config.time.runaway_speed_m_s;
    let mut onset = None;
    for fields in series.rows.iter().filter(|r| r[phase] == "tilt") {
        let (Ok(s), Ok(v)) = (fields[slope].parse::<f64>(), fields[speed].parse::<f64>()) else {
            continue;
        };
        if v <= threshold {
            onset = None;
        } else if onset.is_none() {
            onset = Some(s);
        }
    }
    Ok(onset)
}

/// A tilt's branch point: the last checkpoint of the tilt in `dir` whose slope is at
/// or below δ − `margin_deg`, and that slope (degrees), where δ is the slope at which
/// the band gave way ([`onset_slope_deg`]; the slope at the runaway if the block never
/// passed 1 % of the runaway speed before it); `None` if the tilt did not run away or
/// has no such checkpoint.
///
/// (Measured from the runaway slope δ_c instead, the branch point of a 20°/s tilt finds
/// the block already sliding at 0.65 m/s: the 8-layer band of the default study.)
///
/// # Errors
///
/// An unreadable summary, time series or index.
pub fn branch_point(dir: &Path, margin_deg: f64) -> Result<Option<(PathBuf, f64)>> {
    let path = dir.join("summary.json");
    let text = fs::read_to_string(&path).with_context(|| format!("reading {}", path.display()))?;
    let summary: Summary =
        serde_json::from_str(&text).with_context(|| format!("reading {}", path.display()))?;
    let Some(critical) = summary.critical_slope_deg else {
        return Ok(None);
    };
    let gave_way = onset_slope_deg(dir, &summary)?.unwrap_or(critical);
    let limit = gave_way - margin_deg;
    let mut best = None;
    for line in folder::checkpoint_index(dir)? {
        let fields: Vec<&str> = line.split(',').collect();
        let [_, _, phase, slope, file] = fields[..] else {
            bail!(
                "a malformed line in {}'s checkpoint index: {line}",
                dir.display()
            );
        };
        let slope: f64 = slope
            .parse()
            .with_context(|| format!("a slope in {}'s checkpoint index: {line}", dir.display()))?;
        if phase == "tilt" && slope <= limit {
            best = Some((dir.join("checkpoints").join(file), slope));
        }
    }
    Ok(best)
}

/// A run's progress in the study: its bar, and its log lines prefixed with its name.
struct StudyMonitor<'a> {
    name: String,
    bar: ProgressBar,
    context: &'a Shared<'a>,
    last_line: Option<Instant>,
    t_max_s: f64,
}

impl<'a> StudyMonitor<'a> {
    fn new(name: &str, context: &'a Shared<'a>) -> Self {
        let bar = context.multi.add(ProgressBar::new(1000));
        bar.set_style(
            ProgressStyle::with_template("{prefix:32} [{bar:20}] {percent:>3}% {msg}")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        bar.set_prefix(name.to_owned());
        Self {
            name: name.to_owned(),
            bar,
            context,
            last_line: None,
            t_max_s: 0.0,
        }
    }

    fn done(&mut self, summary: &Summary) {
        let end = summary.t_runaway_s.map_or_else(
            || "no runaway".to_owned(),
            |t| format!("runaway {t:.4} s after the tilt"),
        );
        self.log(&format!(
            "done: {end}, ΔT_max {} K, {} steps",
            summary
                .dt_max_k
                .map_or_else(|| "–".to_owned(), |d| format!("{d:.3}")),
            summary.steps
        ));
        self.bar.finish_and_clear();
    }
}

impl Monitor for StudyMonitor<'_> {
    fn show(&mut self, run: &Run, steps_per_s: f64) {
        if self.t_max_s == 0.0 {
            self.t_max_s = run.config().time.t_max_s;
        }
        let sheared = run.time_since_tilt_s().unwrap_or(0.0);
        let message = folder::progress_message(run, steps_per_s);
        self.bar
            .set_position((1000.0 * (sheared / self.t_max_s).clamp(0.0, 1.0)) as u64);
        self.bar.set_message(message.clone());
        let quiet = self.context.options.quiet;
        if !self.context.options.bars
            && !quiet
            && self
                .last_line
                .is_none_or(|t| t.elapsed().as_secs_f64() >= 30.0)
        {
            self.last_line = Some(Instant::now());
            eprintln!("{}: {message}", self.name);
        }
    }

    fn interrupted(&self) -> bool {
        self.context.interrupted.load(Ordering::Relaxed)
    }

    fn log(&mut self, line: &str) {
        self.context.log(&self.name, line);
    }
}
