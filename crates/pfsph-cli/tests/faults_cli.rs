//! Faults through the `pfsph` binary (issues 6 and 10): an unwritable output folder is refused
//! before the run starts; a full disk (a real `EFBIG` from a file-size limit, as a full disk
//! gives) mid-run stops the run with a message naming the file, keeps every earlier snapshot
//! and checkpoint readable, leaves no half-written file, and the run resumes from the last
//! checkpoint to the same result; a corrupted, truncated or missing checkpoint and a scene
//! edited since the checkpoint are refused with a clear message and nothing touched; a run
//! that breaks a stability limit exits 1 with the limit, particle and step named and the
//! failed and last good states written.

#[path = "support/cli.rs"]
mod cli;

use cli::{arg, fresh_dir, pfsph, stderr, write_scene};
use pfsph_io::output::{Hdf5Options, Hdf5Series, read_checkpoint};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs `pfsph run scene --out out --quiet` under a file-size limit of `kib` KiB with SIGXFSZ
/// ignored, so that a write past the limit fails with EFBIG ("File too large").
#[cfg(unix)]
fn run_with_file_limit(scene: &Path, out: &Path, kib: u64) -> Output {
    Command::new("bash")
        .arg("-c")
        .arg(format!("trap '' XFSZ; ulimit -f {kib}; exec \"$0\" \"$@\""))
        .arg(cli::bin())
        .args(["run", arg(scene), "--out", arg(out), "--quiet"])
        .output()
        .unwrap()
}

fn bash_available() -> bool {
    Command::new("bash").arg("-c").arg("true").status().is_ok()
}

/// Steps of the snapshot series in `dir`, read back (on a copy: resuming rewrites the XDMF).
fn snapshot_steps(dir: &Path, scratch: &Path) -> Vec<u64> {
    cli::copy_dir(dir, scratch);
    let s = Hdf5Series::<2>::resume(scratch, Hdf5Options::default(), None)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    s.steps().iter().map(|x| x.step).collect()
}

/// Every line of series.csv is complete (11 columns, ends with a line break).
fn assert_series_complete(path: &Path) {
    let text = std::fs::read_to_string(path).unwrap();
    assert!(
        text.ends_with('\n'),
        "{} has a torn last line",
        path.display()
    );
    for (i, line) in text.lines().enumerate() {
        assert_eq!(
            line.split(',').count(),
            11,
            "{} line {}",
            path.display(),
            i + 1
        );
        if i > 0 {
            for v in line.split(',') {
                v.parse::<f64>().unwrap();
            }
        }
    }
}

#[test]
fn unwritable_output_folder_is_refused_before_the_run_starts() {
    let dir = fresh_dir("unwritable");
    let scene = write_scene(&dir, &cli::scene_text(50));
    let blocker = dir.join("a_file");
    std::fs::write(&blocker, b"not a folder").unwrap();
    // (Tests run as root in CI, so permission bits cannot make a folder unwritable: a file in
    // the way, and a folder inside /proc, fail for root too.)
    let mut cases: Vec<(PathBuf, &str)> = vec![
        (blocker.clone(), "it exists and is not a directory"),
        (blocker.join("out"), "cannot create it: "),
    ];
    if Path::new("/proc/self").is_dir() {
        cases.push((PathBuf::from("/proc/pfsph-test-out"), "cannot create it: "));
    }
    for (out, reason) in cases {
        let o = pfsph(&["run", arg(&scene), "--out", arg(&out), "--quiet"]);
        let msg = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{msg}");
        assert!(
            msg.contains(&format!(
                "pfsph: error: output directory {} is not writable: {reason}",
                out.display()
            )),
            "{msg}"
        );
        assert!(!out.join("summary.json").exists());
    }
    assert_eq!(std::fs::read(&blocker).unwrap(), b"not a folder");
}

#[cfg(unix)]
#[test]
fn full_disk_mid_run_keeps_earlier_output_and_resumes() {
    if !bash_available() {
        eprintln!("SKIP: bash is not available to set a file-size limit");
        return;
    }
    let dir = fresh_dir("full_disk");
    let steps = 900;
    let scene = write_scene(&dir, &cli::scene_text(steps));
    // The reference, without a limit.
    let reference = dir.join("reference");
    let o = pfsph(&["run", arg(&scene), "--out", arg(&reference), "--quiet"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let all_steps = snapshot_steps(&reference, &dir.join("scratch_ref"));
    let checkpoint_len = std::fs::metadata(reference.join("checkpoint.bin"))
        .unwrap()
        .len();
    let h5_len = std::fs::metadata(reference.join("snapshots.h5"))
        .unwrap()
        .len();
    // A limit the checkpoint fits under but the snapshot file outgrows half way.
    let kib = (checkpoint_len.max(h5_len / 2)) / 1024 + 8;
    assert!(
        kib * 1024 < h5_len,
        "the snapshot file must outgrow the limit"
    );

    let out = dir.join("out");
    let o = run_with_file_limit(&scene, &out, kib);
    let msg = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{msg}");
    assert!(
        msg.contains(&format!(
            "pfsph: error: writing the HDF5 snapshot: {}",
            out.join("snapshots.h5").display()
        )) && msg.contains("File too large"),
        "{msg}"
    );
    assert!(
        !msg.contains("corrupt"),
        "no message may call the rolled-back file corrupt: {msg}"
    );
    assert!(
        cli::leftovers(&out).is_empty(),
        "{:?}",
        cli::leftovers(&out)
    );
    // Every snapshot written before is readable and is the reference's.
    let kept = snapshot_steps(&out, &dir.join("scratch_out"));
    assert!(kept.len() >= 2 && kept.len() < all_steps.len(), "{kept:?}");
    assert_eq!(kept[..], all_steps[..kept.len()]);
    // The last checkpoint is complete and the series has no torn row.
    let ck = read_checkpoint(&out.join("checkpoint.bin")).unwrap();
    assert!(ck.header.step >= 250 && ck.header.step <= *kept.last().unwrap() + 250);
    assert_series_complete(&out.join("series.csv"));
    // Room again: resume from the checkpoint and end exactly where the reference ended.
    let o = pfsph(&["run", "--resume", arg(&out), "--quiet"]);
    assert!(o.status.success(), "{}", stderr(&o));
    cli::assert_same_files(
        &reference,
        &out,
        &["final.csv", "series.csv", "checkpoint.bin"],
    );
    assert_eq!(snapshot_steps(&out, &dir.join("scratch_out2")), all_steps);
}

#[cfg(unix)]
#[test]
fn failed_checkpoint_write_keeps_the_previous_checkpoint() {
    if !bash_available() {
        eprintln!("SKIP: bash is not available to set a file-size limit");
        return;
    }
    let dir = fresh_dir("checkpoint_full");
    // No snapshot formats, checkpoints every 50 steps: the checkpoint is the largest file
    // written before the end (final.csv only comes at the end).
    let text = cli::scene_text(120)
        .replace("formats = [\"hdf5\", \"vtk\"]", "formats = []")
        .replace(
            "checkpoint_every_steps = 250",
            "checkpoint_every_steps = 50",
        );
    let scene = write_scene(&dir, &text);
    let reference = dir.join("reference");
    let o = pfsph(&["run", arg(&scene), "--out", arg(&reference), "--quiet"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let ck_len = std::fs::metadata(reference.join("checkpoint.bin"))
        .unwrap()
        .len();

    // A run stopped at step 60 leaves a good checkpoint...
    let out = dir.join("out");
    let o = pfsph(&[
        "run",
        arg(&scene),
        "--out",
        arg(&out),
        "--quiet",
        "--interrupt-after-steps",
        "60",
    ]);
    assert_eq!(o.status.code(), Some(130), "{}", stderr(&o));
    let ck_path = out.join("checkpoint.bin");
    let good = std::fs::read(&ck_path).unwrap();
    assert_eq!(read_checkpoint(&ck_path).unwrap().header.step, 60);
    for f in cli::files(&out)
        .into_iter()
        .filter(|f| f != Path::new("checkpoint.bin"))
    {
        let len = std::fs::metadata(out.join(&f)).unwrap().len();
        assert!(
            len < ck_len,
            "{} is not smaller than the checkpoint",
            f.display()
        );
    }
    // ... which a resumed run that cannot write its step-100 checkpoint (a file-size limit just
    // below the checkpoint's size) keeps untouched.
    let kib = ck_len / 1024 - 2;
    let o = Command::new("bash")
        .arg("-c")
        .arg(format!("trap '' XFSZ; ulimit -f {kib}; exec \"$0\" \"$@\""))
        .arg(cli::bin())
        .args(["run", "--resume", arg(&out), "--quiet"])
        .output()
        .unwrap();
    let msg = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{msg}");
    assert!(
        msg.contains(&format!(
            "pfsph: error: writing the checkpoint: {}",
            ck_path.display()
        )) && msg.contains("File too large"),
        "{msg}"
    );
    assert_eq!(
        std::fs::read(&ck_path).unwrap(),
        good,
        "the step-60 checkpoint was touched"
    );
    assert!(
        cli::leftovers(&out).is_empty(),
        "{:?}",
        cli::leftovers(&out)
    );
    assert!(!out.join("final.csv").exists());
    assert_series_complete(&out.join("series.csv"));
    // Room again: resuming from the kept checkpoint ends exactly where the reference ended.
    let o = pfsph(&["run", "--resume", arg(&out), "--quiet"]);
    assert!(o.status.success(), "{}", stderr(&o));
    cli::assert_same_files(
        &reference,
        &out,
        &["final.csv", "series.csv", "checkpoint.bin"],
    );

    // Without any checkpoint, resuming says so.
    std::fs::remove_file(&ck_path).unwrap();
    let o = pfsph(&["run", "--resume", arg(&out), "--quiet"]);
    let msg = stderr(&o);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        msg.contains(&format!(
            "{}: could not read the checkpoint",
            ck_path.display()
        )),
        "{msg}"
    );
}

/// An interrupted run to damage.
fn interrupted_run(name: &str) -> (PathBuf, PathBuf) {
    let dir = fresh_dir(name);
    let scene = write_scene(&dir, &cli::scene_text(400));
    let out = dir.join("out");
    let o = pfsph(&[
        "run",
        arg(&scene),
        "--out",
        arg(&out),
        "--quiet",
        "--interrupt-after-steps",
        "300",
    ]);
    assert_eq!(o.status.code(), Some(130), "{}", stderr(&o));
    (scene, out)
}

/// Resumes `out` (with `scene` if given), expects a refusal containing `expected`, and checks
/// that no file in `out` changed.
fn refused(out: &Path, scene: Option<&Path>, expected: &str) {
    let before = cli::snapshot_bytes(out);
    let mut args = vec!["run"];
    if let Some(s) = scene {
        args.push(arg(s));
    }
    args.extend(["--resume", arg(out), "--quiet"]);
    let o = pfsph(&args);
    let msg = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{msg}");
    assert!(
        msg.starts_with("pfsph: error: ") && msg.contains(expected),
        "{msg}"
    );
    assert!(
        cli::snapshot_bytes(out) == before,
        "a refused resume changed files"
    );
}

#[test]
fn corrupted_or_truncated_checkpoints_are_refused() {
    let (_, out) = interrupted_run("corrupt");
    let ck = out.join("checkpoint.bin");
    let good = std::fs::read(&ck).unwrap();
    let path = ck.display().to_string();

    let mut flipped = good.clone();
    let mid = flipped.len() / 2;
    flipped[mid] ^= 0x10;
    std::fs::write(&ck, &flipped).unwrap();
    refused(&out, None, &format!("{path}: checksum mismatch"));
    refused(&out, None, "the checkpoint is corrupted");

    std::fs::write(&ck, &good[..good.len() / 3]).unwrap();
    refused(
        &out,
        None,
        &format!(
            "{path}: truncated at byte {} (the header says the file is {} bytes)",
            good.len() / 3,
            good.len()
        ),
    );
    std::fs::write(&ck, &good[..11]).unwrap();
    refused(
        &out,
        None,
        &format!("{path}: truncated at byte 11, inside the 20-byte fixed header"),
    );
    std::fs::write(&ck, b"").unwrap();
    refused(&out, None, &format!("{path}: truncated at byte 0"));
    std::fs::write(&ck, b"PK\x03\x04 not a checkpoint at all").unwrap();
    refused(
        &out,
        None,
        &format!("{path}: not a pfsph checkpoint (bad magic bytes)"),
    );
    let mut long = good.clone();
    long.extend_from_slice(b"junk");
    std::fs::write(&ck, &long).unwrap();
    refused(
        &out,
        None,
        &format!("{path}: 4 unexpected bytes after the end"),
    );
    std::fs::remove_file(&ck).unwrap();
    refused(
        &out,
        None,
        &format!("{path}: could not read the checkpoint"),
    );

    // Put it back: the run resumes.
    std::fs::write(&ck, &good).unwrap();
    let o = pfsph(&["run", "--resume", arg(&out), "--quiet"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(cli::status(&out), "completed");
}

#[test]
fn a_scene_edited_since_the_checkpoint_is_refused() {
    let (scene, out) = interrupted_run("edited");
    let edited = cli::scene_text(400).replace("theta_deg = 60.0", "theta_deg = 61.0");
    // The scene given on the command line...
    let other = scene.with_file_name("edited.toml");
    std::fs::write(&other, &edited).unwrap();
    refused(
        &out,
        Some(&other),
        "the scene was edited after this checkpoint was written",
    );
    // ... or the copy in the output folder, edited (a comment is an edit too).
    let copy = out.join("scene.toml");
    let original = std::fs::read_to_string(&copy).unwrap();
    std::fs::write(&copy, format!("{original}# edited\n")).unwrap();
    refused(
        &out,
        None,
        "resume with the original scene or start a new run",
    );
    std::fs::write(&copy, &original).unwrap();
    // The original scene file resumes.
    let o = pfsph(&["run", arg(&scene), "--resume", arg(&out), "--quiet"]);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn a_broken_stability_limit_stops_the_run_cleanly() {
    let dir = fresh_dir("guard");
    // A fixed Δt 40 times the acoustic limit.
    let text = cli::scene_text(2000).replace("[output]", "[time_step]\nfixed = 1.0e-5\n\n[output]");
    let scene = write_scene(&dir, &text);
    let out = dir.join("out");
    let o = pfsph(&["run", arg(&scene), "--out", arg(&out), "--quiet"]);
    let msg = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{msg}");
    let s = cli::summary(&out);
    assert_eq!(s["status"], "failed");
    let error = s["error"].as_str().unwrap();
    assert!(msg.contains(&format!("pfsph: error: {error}")), "{msg}");
    let step = s["steps"].as_u64().unwrap();
    assert!(step > 0 && step < 2000);
    assert!(
        [
            "density excursion",
            "non-finite",
            "entered a solid",
            "speed excursion"
        ]
        .iter()
        .any(|k| error.contains(k)),
        "the limit: {error}"
    );
    assert!(
        error.contains(&format!("at step {step} ")),
        "the step: {error}"
    );
    assert!(error.contains("particle id "), "the particle: {error}");
    assert!(
        error.contains("failed_state.csv") && error.contains("last_good_state.csv"),
        "{error}"
    );
    let n = s["particles"]["fluid"].as_u64().unwrap() + s["particles"]["solid"].as_u64().unwrap();
    for f in ["failed_state.csv", "last_good_state.csv"] {
        let text = std::fs::read_to_string(out.join(f)).unwrap();
        assert_eq!(text.lines().count() as u64, n + 1, "{f}");
    }
    let good = std::fs::read_to_string(out.join("last_good_state.csv")).unwrap();
    for line in good.lines().skip(1) {
        for v in line.split(',') {
            assert!(
                v.parse::<f64>().unwrap().is_finite(),
                "last good state: {line}"
            );
        }
    }
    assert!(!out.join("final.csv").exists());
    // Snapshots and series written before the failure stay readable.
    assert!(cli::leftovers(&out).is_empty());
    let steps = snapshot_steps(&out, &dir.join("scratch"));
    assert_eq!(steps.first(), Some(&0));
}
