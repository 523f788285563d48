//! # pfsph-cli
//!
//! The `pfsph` command as a library: every subcommand is an ordinary function that tests call
//! directly ([`driver::run_scene`], [`commands::check`], ...). The binary in `main.rs` only
//! parses arguments and prints.
//!
//! Architecture invariant: this is the only crate that composes all the others and the only
//! one that uses `anyhow`.

// Loops over axes `for a in 0..D` index several arrays at once; they read better than
// iterator chains in dimension-generic code.
#![allow(clippy::needless_range_loop)]

pub mod checks;
pub mod commands;
pub mod drainage;
pub mod driver;
pub mod energy_budget;
pub mod hooks;
pub mod inflow;
pub mod interface;
pub mod pinning;
pub mod setup;

pub use driver::{RunOptions, RunStatus, Summary, run_scene};
