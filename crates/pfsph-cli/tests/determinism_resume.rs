//! Determinism and restarts through the `pfsph` binary (issues 6 and 10): the same scene gives
//! byte-identical output files with 1 and 2 threads, and a run interrupted after k steps
//! (`--interrupt-after-steps`), by SIGINT or by SIGTERM at an arbitrary moment, then resumed,
//! writes exactly the files of the uninterrupted run: final.csv, series.csv, the checkpoint,
//! snapshots.h5 + .xmf and every VTK piece.

#[path = "support/cli.rs"]
mod cli;

use cli::{arg, assert_same_files, fresh_dir, pfsph, stderr, write_scene};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

const STEPS: u64 = 900;

/// The uninterrupted run on 2 threads, made once per test binary.
fn reference() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = fresh_dir("reference");
        let scene = write_scene(&dir, &cli::scene_text(STEPS));
        let out = dir.join("out");
        let o = pfsph(&[
            "--threads",
            "2",
            "run",
            arg(&scene),
            "--out",
            arg(&out),
            "--quiet",
        ]);
        assert!(o.status.success(), "reference run: {}", stderr(&o));
        assert_eq!(cli::status(&out), "completed");
        assert_eq!(cli::summary(&out)["steps"].as_u64(), Some(STEPS));
        out
    })
}

#[test]
fn one_and_two_threads_write_identical_files() {
    let dir = fresh_dir("threads1");
    let scene = write_scene(&dir, &cli::scene_text(STEPS));
    let out = dir.join("out");
    let o = pfsph(&[
        "--threads",
        "1",
        "run",
        arg(&scene),
        "--out",
        arg(&out),
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(cli::summary(&out)["threads"].as_u64(), Some(1));
    assert_eq!(cli::summary(reference())["threads"].as_u64(), Some(2));
    // Everything but summary.json (wall times, thread count) and the scene copy's name.
    assert_same_files(reference(), &out, &[]);
}

#[test]
fn interrupted_after_k_steps_and_resumed_is_bit_identical() {
    for k in [1u64, 250, 333] {
        let dir = fresh_dir(&format!("interrupt_{k}"));
        let scene = write_scene(&dir, &cli::scene_text(STEPS));
        let out = dir.join("out");
        let o = pfsph(&[
            "run",
            arg(&scene),
            "--out",
            arg(&out),
            "--interrupt-after-steps",
            &k.to_string(),
        ]);
        assert_eq!(o.status.code(), Some(130), "{}", stderr(&o));
        let msg = stderr(&o);
        assert!(
            msg.contains(&format!(
                "step {k}; resume with `pfsph run --resume {}`",
                out.display()
            )),
            "{msg}"
        );
        assert_eq!(cli::status(&out), "interrupted");
        let ck = pfsph_io::output::read_checkpoint(&out.join("checkpoint.bin")).unwrap();
        assert_eq!(ck.header.step, k);
        // Resume (the scene copy in the folder is used) and compare with the reference.
        let o = pfsph(&["run", "--resume", arg(&out), "--quiet"]);
        assert!(o.status.success(), "resume after {k}: {}", stderr(&o));
        assert_eq!(cli::status(&out), "completed");
        assert_same_files(reference(), &out, &[]);
    }
}

/// Starts a run, waits until it is stepping (series rows appear), sends `signal`, and checks
/// that it stops at a step boundary with a checkpoint, then resumes it to the end.
fn signal_then_resume(signal: &str) {
    let dir = fresh_dir(&format!("signal_{signal}"));
    let scene = write_scene(&dir, &cli::scene_text(STEPS));
    let out = dir.join("out");
    let mut child = Command::new(cli::bin())
        .args(["run", arg(&scene), "--out", arg(&out)])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let t0 = Instant::now();
    loop {
        let rows = std::fs::read_to_string(out.join("series.csv"))
            .map(|t| t.lines().count())
            .unwrap_or(0);
        if rows >= 4 {
            break;
        }
        assert!(
            t0.elapsed() < Duration::from_secs(120),
            "the run never started stepping"
        );
        assert!(child.try_wait().unwrap().is_none(), "the run ended early");
        std::thread::sleep(Duration::from_millis(5));
    }
    let kill = Command::new("kill")
        .args([&format!("-{signal}"), &child.id().to_string()])
        .status()
        .unwrap();
    assert!(kill.success());
    let o = child.wait_with_output().unwrap();
    let msg = stderr(&o);
    assert_eq!(o.status.code(), Some(130), "SIG{signal}: {msg}");
    assert_eq!(cli::status(&out), "interrupted", "{msg}");
    let ck = pfsph_io::output::read_checkpoint(&out.join("checkpoint.bin")).unwrap();
    assert!(
        ck.header.step > 0 && ck.header.step < STEPS,
        "step {}",
        ck.header.step
    );
    assert!(
        msg.contains(&format!("step {}; resume with", ck.header.step)),
        "{msg}"
    );
    assert_eq!(
        cli::summary(&out)["steps"].as_u64(),
        Some(ck.header.step),
        "the checkpoint is the state the run stopped at"
    );
    assert!(
        cli::leftovers(&out).is_empty(),
        "{:?}",
        cli::leftovers(&out)
    );
    let o = pfsph(&["run", "--resume", arg(&out), "--quiet"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_same_files(reference(), &out, &[]);
}

#[cfg(unix)]
#[test]
fn sigterm_mid_run_checkpoints_and_resumes_bit_identically() {
    signal_then_resume("TERM");
}

#[cfg(unix)]
#[test]
fn sigint_mid_run_checkpoints_and_resumes_bit_identically() {
    signal_then_resume("INT");
}
