//! `cargo xtask <task>` (rust-analyzer's xtask pattern; aliased in `.cargo/config.toml`):
//!
//! * `validate [--quick | --full] [--out <dir>] [--jobs N]`: the drainage phase diagram;
//! * `bench [--quick] [--json <file>]`: throughput benchmarks;
//! * `converge [--quick] [--out <dir>] [--only <cases>]`: error against run time over
//!   resolutions, h/Δx and kernels (Poiseuille, static drop σ, sessile drop θ);
//! * `stress [--quick]`: the stability suite.
//!
//! Each task lives in its own module and drives the `pfsph` binary or the workspace crates.

use anyhow::{Context, Result, bail};
use std::path::{Path, PathBuf};
use std::process::Command;

mod bench;
mod converge;
mod converge_capillary;
mod stress;
mod validate;

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(task) = args.first() else {
        bail!("usage: cargo xtask <validate | bench | converge | stress> [options]");
    };
    let rest = &args[1..];
    match task.as_str() {
        "validate" => validate::run(rest),
        "bench" => bench::run(rest),
        "converge" => converge::run(rest),
        "stress" => stress::run(rest),
        other => bail!("unknown task `{other}`: use validate, bench, converge or stress"),
    }
}

/// The workspace root (the parent of this crate).
pub(crate) fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from("."))
}

/// Cargo's target folder: `CARGO_TARGET_DIR` (relative to the root) or `<root>/target`.
pub(crate) fn target_dir(root: &Path) -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .map(|p| if p.is_absolute() { p } else { root.join(p) })
        .unwrap_or_else(|| root.join("target"))
}

/// Build the release `pfsph` binary of the workspace and return its path.
pub(crate) fn build_pfsph(root: &Path) -> Result<PathBuf> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let status = Command::new(cargo)
        .current_dir(root)
        .args([
            "build",
            "--release",
            "--quiet",
            "-p",
            "pfsph-cli",
            "--bin",
            "pfsph",
        ])
        .status()
        .context("running cargo build")?;
    if !status.success() {
        bail!("cargo build of the pfsph binary failed");
    }
    let bin = target_dir(root)
        .join("release")
        .join(format!("pfsph{}", std::env::consts::EXE_SUFFIX));
    if !bin.is_file() {
        bail!("{} was not built", bin.display());
    }
    Ok(bin)
}
