//! Helpers for the end-to-end tests: paths independent of the working directory.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

/// Repository root (where the root Cargo.toml lives).
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A scene from `configs/`.
pub fn config(name: &str) -> PathBuf {
    root().join("configs").join(name)
}

/// A fresh, empty output directory under the target directory.
pub fn out_dir(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// Options of a run into `out` without progress output (add `resume` or
/// `interrupt_after_steps` with `..quiet(out)`).
pub fn quiet(out: &Path) -> pfsph::cli::RunOptions {
    pfsph::cli::RunOptions {
        out: out.to_path_buf(),
        quiet: true,
        ..Default::default()
    }
}
