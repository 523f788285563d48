//! `cargo xtask <task>` (rust-analyzer's xtask pattern; aliased in `.cargo/config.toml`):
//!
//! * `validate [--quick | --full] [--out <dir>] [--jobs N]`: the drainage phase diagram;
//! * `bench [--quick] [--ablation <text>] [--json <file>]`: throughput benchmarks;
//! * `converge [--quick] [--out <dir>] [--only <cases>]`: error against run time over
//!   resolutions, h/Δx and kernels (Poiseuille, static drop σ, sessile drop θ);
//! * `stress [--quick]`: the stability suite.
//!
//! `cargo xtask help [task]` (or `<task> --help`) prints the tasks and their options.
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

/// Each task with its options, as `cargo xtask help` and `cargo xtask <task> --help` print
/// them (the options are those each task's parser accepts; its module doc says what they do).
const TASKS: [(&str, &str); 4] = [
    (
        "validate",
        "cargo xtask validate [--quick | --full] [--out <dir>] [--jobs N] [--only <substring>[,<substring>…]] [--seed N] [--log-m a,b,…] [--log-ca a,b,…] [--rows N] [--reynolds R] [--fixed-fluids] [--dx X] [--shifting A] [--kappa K] [--repulsive-core C] [--plan] [--merge a.csv,b.csv,…]\n  the drainage phase diagram over (log M, log Ca); --plan prints each point's bound on its cost (particle-steps, from its own set-up) and whether it is resolved, and runs nothing; --merge draws one diagram, table and report from several sweeps' phase_diagram.csv (the last table listed wins a shared point) and runs no point",
    ),
    (
        "bench",
        "cargo xtask bench [--quick] [--ablation <text>] [--json <file>] [--out <dir>]\n  throughput of the step loop (particle-steps/s, memory per particle, ablations; --ablation: only the ablations whose name contains <text>)",
    ),
    (
        "converge",
        "cargo xtask converge [--quick] [--out <dir>] [--only poiseuille,laplace,contact_angle] [--peer <csv>] [--replot]\n  error against run time over resolutions, h/Δx and kernels",
    ),
    (
        "stress",
        "cargo xtask stress [--quick] [--only TEXT] [--no-sweeps] [--out DIR] [--jobs N] [--write-doc]\n  the stability suite",
    ),
];

/// The help text: every task, or the one named.
fn usage(task: Option<&str>) -> String {
    let lines: Vec<&str> = TASKS
        .iter()
        .filter(|(name, _)| task.is_none_or(|t| t == *name))
        .map(|(_, text)| *text)
        .collect();
    lines.join("\n")
}

fn is_help(a: &str) -> bool {
    matches!(a, "help" | "--help" | "-h")
}

/// The tasks' names as an error lists them: "validate, bench, converge or stress".
fn task_names() -> String {
    let names: Vec<&str> = TASKS.iter().map(|(name, _)| *name).collect();
    let (last, rest) = names.split_last().expect("TASKS is not empty");
    format!("{} or {last}", rest.join(", "))
}

fn is_task(name: &str) -> bool {
    TASKS.iter().any(|(n, _)| *n == name)
}

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(task) = args.first() else {
        bail!(
            "no task given; usage:\n{}\n(`cargo xtask help` prints this)",
            usage(None)
        );
    };
    let rest = &args[1..];
    if is_help(task) {
        // `cargo xtask help [task]`.
        let named = rest.first().map(String::as_str);
        if let Some(t) = named
            && !is_task(t)
        {
            bail!("unknown task `{t}`: use {}", task_names());
        }
        println!("{}", usage(named));
        return Ok(());
    }
    if rest.iter().any(|a| a != "help" && is_help(a)) && is_task(task) {
        println!("{}", usage(Some(task)));
        return Ok(());
    }
    match task.as_str() {
        "validate" => validate::run(rest),
        "bench" => bench::run(rest),
        "converge" => converge::run(rest),
        "stress" => stress::run(rest),
        other => bail!(
            "unknown task `{other}`: use {} (`cargo xtask help` lists their options)",
            task_names()
        ),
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_help_lists_every_task_or_the_one_named() {
        let all = usage(None);
        for (name, _) in TASKS {
            assert!(all.contains(&format!("cargo xtask {name} [")), "{all}");
        }
        let one = usage(Some("validate"));
        assert!(
            one.starts_with("cargo xtask validate [--quick | --full]"),
            "{one}"
        );
        assert!(
            one.contains("--plan") && !one.contains("cargo xtask bench"),
            "{one}"
        );
        assert!(is_help("--help") && is_help("-h") && is_help("help") && !is_help("--plan"));
        assert_eq!(task_names(), "validate, bench, converge or stress");
        assert!(is_task("stress") && !is_task("stres"));
    }
}
