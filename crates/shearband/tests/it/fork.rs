//! A study's runs that differ only from the tilt on share one deposit and loading: the
//! leader forks each follower at its tilt ([`folder::run_leading`]), and the follower's
//! folder ends up holding the files its own run from the start writes, byte for byte
//! (the summary's wall time and speed aside, which a follower counts from the fork).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde_json::Value;
use shearband::config::Config;
use shearband::folder::{self, Follower, Fork, Lead, Monitor};
use shearband::run::Run;

/// A monitor that shows nothing.
struct Quiet;

impl Monitor for Quiet {
    fn show(&mut self, _: &Run, _: f64) {}
    fn log(&mut self, _: &str) {}
}

/// A 3 × 12 band with checkpoints and frames before the tilt, and `sets`.
fn config(sets: &[&str]) -> Config {
    let mut config = Config::default();
    let base = [
        "packing.layers=3",
        "packing.columns=12",
        "time.t_max_s=0.004",
        "output.checkpoint_every_steps=20000",
        "output.frame_every_steps=40000",
    ];
    for set in base.iter().chain(sets) {
        config.set(set).expect("an override");
    }
    config
}

/// Every file under `dir`, by its path relative to `dir`.
fn files(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut out = BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).expect("a folder") {
            let path = entry.expect("an entry").path();
            if path.is_dir() {
                stack.push(path);
            } else {
                let bytes = std::fs::read(&path).expect("a file");
                out.insert(path.strip_prefix(dir).expect("inside").to_path_buf(), bytes);
            }
        }
    }
    out
}

/// A summary without the fields that measure the run rather than describe it.
fn described(bytes: &[u8]) -> Value {
    let mut value: Value = serde_json::from_slice(bytes).expect("summary.json");
    let fields = value.as_object_mut().expect("an object");
    for measured in ["wall_s", "polygon_steps_per_s"] {
        assert!(fields.remove(measured).is_some(), "{measured}");
    }
    value
}

#[test]
fn a_follower_writes_the_folder_its_own_run_would() {
    let root = std::env::temp_dir().join(format!("shearband-fork-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    let runs = [
        ("heated", config(&[])),
        ("control", config(&["water.heating=false"])),
        (
            "tilted",
            config(&[
                "water.close=after-tilt",
                "loading.slope_deg=35",
                "loading.tilt_rate_deg_s=2000",
                "output.checkpoint_every_deg=5",
                "time.t_max_s=0.006",
                "blocks.every_steps=20",
            ]),
        ),
    ];
    let labels = |name: &str| BTreeMap::from([("run".to_owned(), name.to_owned())]);
    for (name, config) in &runs {
        folder::run_new(
            config,
            &root.join("alone").join(name),
            labels(name),
            &mut Quiet,
        )
        .expect("a run alone");
    }

    // The heated run leads the others, and one that differs before the tilt.
    let shared = root.join("shared");
    let mut followers: Vec<Follower> = runs[1..]
        .iter()
        .map(|(name, config)| Follower {
            config: config.clone(),
            out: shared.join(name),
            labels: labels(name),
        })
        .collect();
    followers.push(Follower {
        config: config(&["material.friction=0.4"]),
        out: shared.join("other"),
        labels: labels("other"),
    });
    let (mut forks, mut refused): (Vec<Fork>, Vec<String>) = (Vec::new(), Vec::new());
    let mut hand_off = |fork: Result<Fork, (Follower, anyhow::Error)>| match fork {
        Ok(fork) => forks.push(fork),
        Err((follower, e)) => refused.push(format!("{}: {e:#}", follower.out.display())),
    };
    let mut lead = Lead {
        followers,
        hand_off: &mut hand_off,
    };
    folder::run_leading(
        &runs[0].1,
        &shared.join("heated"),
        labels("heated"),
        Some(&mut lead),
        &mut Quiet,
    )
    .expect("the leader");
    assert!(lead.followers.is_empty(), "every follower handed off");
    assert_eq!(refused.len(), 1, "{refused:?}");
    assert!(
        refused[0].contains("other") && refused[0].contains("differ before the tilt"),
        "{refused:?}"
    );
    assert_eq!(forks.len(), 2);
    for fork in forks {
        folder::run_fork(fork, &mut Quiet).expect("a follower");
    }

    for (name, _) in &runs {
        let (alone, forked) = (
            files(&root.join("alone").join(name)),
            files(&shared.join(name)),
        );
        assert_eq!(
            alone.keys().collect::<Vec<_>>(),
            forked.keys().collect::<Vec<_>>(),
            "{name}"
        );
        // The checkpoints and frames before the tilt are among them.
        let before_tilt = |prefix: &str| alone.keys().filter(|p| p.starts_with(prefix)).count();
        assert!(
            before_tilt("checkpoints") >= 4 && before_tilt("frames") >= 2,
            "{name}"
        );
        for (path, bytes) in &alone {
            if path == Path::new("summary.json") {
                assert_eq!(described(bytes), described(&forked[path]), "{name}");
            } else {
                assert!(bytes == &forked[path], "{name}: {} differs", path.display());
            }
        }
    }
    std::fs::remove_dir_all(&root).expect("clean up");
}
