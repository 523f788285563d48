//! Running the built `pfsph` binary in the end-to-end tests: a small two-phase scene with
//! walls, snapshots, series and checkpoints, fresh folders under the target directory, and
//! byte comparisons of what two runs wrote.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The `pfsph` binary Cargo built for these tests.
pub fn bin() -> PathBuf {
    PathBuf::from(env!("CARGO_BIN_EXE_pfsph"))
}

/// A fresh, empty folder for test `name` (independent of the working directory).
pub fn fresh_dir(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("pfsph-cli-tests")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A half-disc drop of `n` on the lower wall of a 32 × 16 Δx channel (periodic along x), with
/// θ = 60°: two phases, pair-wise forces with the solid, wall extrapolation, snapshots in
/// HDF5 + VTK every 2e-5 s (at times that shorten steps), series rows every 10 steps and
/// checkpoints every 250 steps. About 2.7e-7 s a step.
pub fn scene_text(max_steps: u64) -> String {
    format!(
        r#"version = 1
name = "fault_drop"

[domain]
min = [0.0, 0.0]
max = [3.2e-4, 1.6e-4]
periodic = [true, false]

[resolution]
dx = 1.0e-5

[geometry]
walls = ["y-", "y+"]

[[fluid]]
name = "w"
density = 1000.0
viscosity = 0.0346

[[fluid]]
name = "n"
density = 1000.0
viscosity = 0.0346

[interface]
sigma = 0.03
theta_deg = 60.0

[[region]]
fluid = "n"
shape = "circle"
center = [1.6e-4, 0.0]
radius = 6.0e-5

[time]
end = 1.0
max_steps = {max_steps}

[output]
every = 2.0e-5
formats = ["hdf5", "vtk"]
series_every_steps = 10
checkpoint_every_steps = 250
"#
    )
}

/// Writes the scene into `dir` and returns its path.
pub fn write_scene(dir: &Path, text: &str) -> PathBuf {
    let path = dir.join("scene_in.toml");
    std::fs::write(&path, text).unwrap();
    path
}

/// Runs `pfsph <args>`.
pub fn pfsph(args: &[&str]) -> Output {
    Command::new(bin()).args(args).output().unwrap()
}

/// `s` as a `&str` argument.
pub fn arg(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Stderr of a finished command, as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Every regular file below `dir`, as paths relative to it, sorted.
pub fn files(dir: &Path) -> Vec<PathBuf> {
    fn walk(base: &Path, dir: &Path, out: &mut Vec<PathBuf>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(base, &p, out);
            } else {
                out.push(p.strip_prefix(base).unwrap().to_path_buf());
            }
        }
    }
    let mut v = Vec::new();
    walk(dir, dir, &mut v);
    v.sort();
    v
}

/// Asserts that the files `names` (relative paths, or every file if empty, `summary.json`
/// excepted: it records wall times) are byte-identical in `a` and `b`.
pub fn assert_same_files(a: &Path, b: &Path, names: &[&str]) {
    let list: Vec<PathBuf> = if names.is_empty() {
        let fa: Vec<PathBuf> = files(a)
            .into_iter()
            .filter(|p| p != Path::new("summary.json"))
            .collect();
        let fb: Vec<PathBuf> = files(b)
            .into_iter()
            .filter(|p| p != Path::new("summary.json"))
            .collect();
        assert_eq!(
            fa,
            fb,
            "{} and {} hold different files",
            a.display(),
            b.display()
        );
        fa
    } else {
        names.iter().map(PathBuf::from).collect()
    };
    for name in list {
        let x = std::fs::read(a.join(&name))
            .unwrap_or_else(|e| panic!("{}: {e}", a.join(&name).display()));
        let y = std::fs::read(b.join(&name))
            .unwrap_or_else(|e| panic!("{}: {e}", b.join(&name).display()));
        assert!(
            x == y,
            "{} differs between {} and {}",
            name.display(),
            a.display(),
            b.display()
        );
    }
}

/// (path, bytes) of every file below `dir`.
pub fn snapshot_bytes(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    files(dir)
        .into_iter()
        .map(|p| {
            let bytes = std::fs::read(dir.join(&p)).unwrap();
            (p, bytes)
        })
        .collect()
}

/// Copies every file of `from` into `to` (created).
pub fn copy_dir(from: &Path, to: &Path) {
    let _ = std::fs::remove_dir_all(to);
    for p in files(from) {
        let dst = to.join(&p);
        std::fs::create_dir_all(dst.parent().unwrap()).unwrap();
        std::fs::copy(from.join(&p), dst).unwrap();
    }
}

/// The `status` of `<dir>/summary.json`.
pub fn status(dir: &Path) -> String {
    let text = std::fs::read_to_string(dir.join("summary.json")).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    v["status"].as_str().unwrap().to_string()
}

/// `<dir>/summary.json` parsed.
pub fn summary(dir: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(dir.join("summary.json")).unwrap();
    serde_json::from_str(&text).unwrap()
}

/// Temporary files the atomic writers use (`.<name>.<pid>.<n>.tmp`) or an undo journal left
/// in `dir`: none may survive a finished process.
pub fn leftovers(dir: &Path) -> Vec<PathBuf> {
    files(dir)
        .into_iter()
        .filter(|p| {
            let n = p.file_name().unwrap().to_string_lossy();
            n.ends_with(".tmp") || n.ends_with(".undo")
        })
        .collect()
}
