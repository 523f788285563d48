//! `cargo xtask <task>` (rust-analyzer's xtask pattern; aliased in `.cargo/config.toml`):
//!
//! * `validate [--quick | --full] [--out <dir>] [--jobs N]`: the drainage phase diagram;
//! * `bench [--quick] [--json <file>]`: throughput benchmarks;
//! * `converge [--quick] [--out <dir>] [--only <cases>]`: error against run time over
//!   resolutions, h/Δx and kernels (Poiseuille, static drop σ, sessile drop θ);
//! * `stress [--quick]`: the stability suite.
//!
//! Each task lives in its own module and drives the `pfsph` binary or the workspace crates.

use anyhow::{Result, bail};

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
