//! `cargo xtask validate [--quick | --full] [--out <dir>] [--jobs N] [--only <substring>[,<substring>…]] [--seed N] [--log-m a,b,…] [--log-ca a,b,…] [--rows N] [--reynolds R] [--fixed-fluids] [--dx X] [--shifting A] [--kappa K] [--repulsive-core C] [--plan] [--merge a.csv,b.csv,…]`:
//! the drainage phase diagram.
//!
//! Every point of a (log M, log Ca) grid is a drainage run of `configs/drainage.toml` (quick
//! tier) or `configs/drainage_full.toml` (full tier) with the invading fluid's capillary
//! number and viscosity ratio set, and the viscosities chosen so that the Reynolds number on
//! the narrowest throat, Re = ρ v w/μ_min with v = Ca σ/μ_n, equals the tier's target: the
//! smallest viscosity (hence the cheapest run) the inertia bound allows (DESIGN §5, "what a
//! point costs"), raised where needed so that neither fluid's Ohnesorge number μ/√(ρσh)
//! falls below the tier's floor (a stability bound, measured). The points run as separate `pfsph run` processes, `--jobs` at a time; a
//! point whose run directory holds a completed `summary.json` for the same scene is skipped,
//! and one whose run was interrupted (Ctrl-C, a signal, the process killed) continues from
//! its checkpoint with `pfsph run --resume`, bit for bit the run it would have been, so an
//! interrupted sweep resumes without redoing any point's finished steps but those since the
//! last checkpoint. A SIGINT or SIGTERM sent to the sweep alone is passed on to its running
//! points, which checkpoint, and no new point starts; a point's folder is locked while a sweep
//! runs it (`validate/interrupt.rs`). Every 5 minutes each running point prints a progress
//! line (`validate/progress.rs`). The results go to `<out>`: `phase_diagram.{png,svg,csv,json}`,
//! `saturation_profiles.png`, `patterns.png`, `report.md` and `baselines.csv` (the
//! statistical models grown on the same medium, which the report's fractal dimensions are
//! compared with; `validate/baselines.rs`).
//! `--plan` prints each point's bound on its cost and runs nothing (`validate/plan.rs`). `--seed N` replaces the
//! seed of the template's micromodel disorder (`geometry.medium.seed`), for the diagram of
//! another realisation of the same medium; its default output folder ends in `_seedN`.
//! `--log-m` and `--log-ca` replace the tier's grid (comma-separated log10 values) on the
//! same micromodel; `--rows N` widens the micromodel to N whole posts across (N + 1
//! channels); `--reynolds R` replaces the tier's target Reynolds number (the viscosities
//! scale as 1/√R where the Reynolds bound sets them); `--fixed-fluids` holds the fluids of
//! each viscosity ratio fixed across the rates, as an experiment does: the viscosities are
//! those of the sweep's highest Ca, so there Re is the target and at a rate Ca it is
//! Re · Ca/Ca_max (the inertia the experimental protocol carries with the rate; without it
//! every point runs at the target Re); `--dx X` replaces the particle spacing
//! (m), for a resolution study of the same micromodel; `--shifting A` sets the coefficient of
//! particle shifting during the run at every point (`[shifting] coefficient = A`, Lind et
//! al. 2012; default [`DEFAULT_SHIFTING`], `--shifting 0` turns it off, which reproduces the
//! records made before it was the default); `--kappa K` sets the like/cross cohesion convention
//! of the pair-wise forces at every point (`[interface] kappa = K`, s_nw = κ s; below 1, default
//! the template's, which is the calibration's 0.5): a smaller κ gives the same σ and θ with a
//! weaker like-phase cohesion, hence a weaker yield (docs/validation.md, "The resistance of the
//! pair-wise-force fluid"), and uses the uncorrected lattice-sum map; `--repulsive-core C`
//! adds the phase-blind repulsion inside h/3 of C σ/Λ at every point (`[interface]
//! repulsive_core = C`, ≥ 0; pfsph-core `physics::repulsive_core`), which gives back the
//! nearest-neighbour repulsion a negative κ takes away and leaves σ and θ. A point the density guard stops is rerun
//! ([`Tier::retries`]) with both viscosities doubled; one that ran without shifting is
//! first rerun at the same viscosities with shifting ([`RETRY_SHIFTING`]). The report
//! marks it. `--merge a.csv,b.csv,…` runs no point: it draws the diagram, tables and report
//! of the points in several sweeps' `phase_diagram.csv` together (a full tier run in pieces;
//! `validate/merge.rs`).

use anyhow::{Context, Result, bail};
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::{Arc, Mutex};
use std::time::Instant;

mod baselines;
mod interrupt;
mod merge;
mod plan;
mod plots;
mod progress;

/// An empty scratch folder for a test, `pfsph_<tag>_<pid>` under the system's temp folder.
#[cfg(test)]
pub(crate) fn test_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("pfsph_{tag}_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A sweep tier.
#[derive(Debug, Clone)]
pub struct Tier {
    /// Name.
    pub name: &'static str,
    /// Template scene, relative to the workspace root.
    pub template: &'static str,
    /// log10 M values (M = μ_invading/μ_resident).
    pub log_m: Vec<f64>,
    /// log10 Ca values.
    pub log_ca: Vec<f64>,
    /// Target Reynolds number on the narrowest throat.
    pub reynolds: f64,
    /// Smallest Ohnesorge number μ/√(ρσh) either fluid may have: below it the lightly damped
    /// fluid is not stable in the outlet manifold (measured: Oh = 0.008 and 0.014 stop with a
    /// density excursion at M = 10, Oh = 0.025 runs), so the viscosities are raised to it and
    /// the Reynolds number falls below the target there.
    pub ohnesorge_min: f64,
    /// How many times a point whose run stopped on the density guard is rerun (the ladder
    /// of [`attempt_plan`]): with both viscosities doubled (Ca and M kept; the Reynolds
    /// number falls 4-fold, the steps double), and where the first attempt ran without
    /// shifting (`--shifting 0`), first at the same viscosities with particle shifting.
    /// Measured (docs/validation.md): on the third disorder seed
    /// the lightly damped water behind the last posts grows a velocity noise of 15-20 × the
    /// injection velocity and stops 5 of 12 quick points, at particle-scale acoustic Reynolds
    /// numbers ρch/μ_w = 690-1410; with the viscosities doubled they run, and with shifting
    /// at the same viscosities (docs/stability.md, "Particle shifting during the run").
    pub retries: u32,
    /// Shifting coefficient A of every point's first attempt (0: none; `--shifting A`).
    pub shifting: f64,
    /// `--fixed-fluids`: the viscosities of a row of M are set at the row's highest Ca and
    /// kept at every rate (Re ∝ Ca), instead of chosen per point for the target Re.
    pub fixed_fluids: bool,
}

/// Shifting coefficient of every point's first attempt unless `--shifting` says otherwise
/// (the `[shifting]` of both tiers' templates; docs/validation.md, "Shifting by default").
pub const DEFAULT_SHIFTING: f64 = 1.0;

/// Shifting coefficient of a retry when the first attempt had none.
pub const RETRY_SHIFTING: f64 = 1.0;

/// The (viscosity factor, shifting coefficient) of each attempt of a point: the first at
/// ×1 with `shifting`; if that is 0, a retry at ×1 with [`RETRY_SHIFTING`]; then ×2, ×4, …
/// with shifting; `retries + 1` attempts in all.
fn attempt_plan(retries: u32, shifting: f64) -> Vec<(f64, f64)> {
    let mut plan = vec![(1.0, shifting)];
    let a = if shifting > 0.0 {
        shifting
    } else {
        plan.push((1.0, RETRY_SHIFTING));
        RETRY_SHIFTING
    };
    let mut f = 2.0;
    while plan.len() <= retries as usize {
        plan.push((f, a));
        f *= 2.0;
    }
    plan.truncate(retries as usize + 1);
    plan
}

/// One attempt at a point.
#[derive(Debug, Clone)]
pub struct Attempt {
    /// Its scene (TOML text).
    pub scene: String,
    /// Factor on both viscosities.
    pub viscosity: f64,
    /// Shifting coefficient A (0: none).
    pub shifting: f64,
}

impl Attempt {
    /// Folder a failed attempt is kept in: `run_failed_mu<factor>`, with `_shift<A>` if
    /// it shifted.
    fn failed_dir(&self) -> String {
        if self.shifting > 0.0 {
            format!("run_failed_mu{}_shift{}", self.viscosity, self.shifting)
        } else {
            format!("run_failed_mu{}", self.viscosity)
        }
    }
}

fn quick() -> Tier {
    Tier {
        name: "quick",
        template: "configs/drainage.toml",
        log_m: vec![-1.0, 0.0, 1.0],
        log_ca: vec![-2.5, -2.0, -1.5, -1.0],
        reynolds: 5.0,
        ohnesorge_min: 0.025,
        retries: 2,
        shifting: DEFAULT_SHIFTING,
        fixed_fluids: false,
    }
}

fn full() -> Tier {
    Tier {
        name: "full",
        template: "configs/drainage_full.toml",
        log_m: vec![-2.0, -1.0, 0.0, 1.0, 2.0],
        log_ca: vec![-3.0, -2.5, -2.0, -1.5, -1.0],
        reynolds: 2.0,
        ohnesorge_min: 0.025,
        retries: 2,
        shifting: DEFAULT_SHIFTING,
        fixed_fluids: false,
    }
}

/// One point of the diagram, as written to `phase_diagram.json`.
#[derive(Debug, Clone, Default, Serialize)]
pub struct PointResult {
    /// Name of the point (its folder).
    pub name: String,
    /// Requested log10 Ca.
    pub log_ca: f64,
    /// Requested log10 M.
    pub log_m: f64,
    /// Requested Ca.
    pub ca: f64,
    /// M.
    pub m: f64,
    /// Measured log10 Ca.
    pub log_ca_measured: f64,
    /// Measured Ca.
    pub ca_measured: f64,
    /// Regime at breakthrough: viscous_fingering, capillary_fingering, stable, crossover.
    pub regime: String,
    /// Invading saturation of the porous region at breakthrough.
    pub saturation_breakthrough: f64,
    /// Fractal dimension at breakthrough (box counting, pore-normalised), NaN if too small.
    pub fractal_dimension: f64,
    /// Estimator of the fractal dimension.
    pub fractal_estimator: String,
    /// Trapped defending fraction of the pore area at breakthrough.
    pub trapped_fraction: f64,
    /// Front width at breakthrough (m).
    pub front_width: f64,
    /// Fingers crossing the mid section at breakthrough.
    pub fingers: f64,
    /// Invading fraction of the pore space near the invader at breakthrough (1 − t/r for a
    /// finger with films of thickness t in a channel of half-width r), NaN if not measured.
    pub film_fill: f64,
    /// Share of the pore space within half a pore size of the invader at breakthrough
    /// (saturation = reach × fill), NaN if not measured.
    pub film_reach: f64,
    /// Breakthrough time (s), NaN if not reached.
    pub breakthrough_time: f64,
    /// Reynolds number on the throat.
    pub reynolds: f64,
    /// Particle Weber number ρ v² Δx/σ (NaN in summaries written before it was added).
    pub weber_particle: f64,
    /// Particle capillary number μ_max v Δx/(σ w) on the narrowest throat (NaN in summaries
    /// written before it was added).
    pub capillary_particle: f64,
    /// Share of the invader at breakthrough in detached fragments of one or two cells
    /// (particles): droplets below the resolution (NaN if not measured).
    pub unresolved_fraction: f64,
    /// Factor on both viscosities of the attempt reported: 1, 2, 4, ….
    pub viscosity_factor: f64,
    /// Shifting coefficient A of the attempt reported (0: no shifting during the run).
    pub shifting: f64,
    /// Runs it took: 1, or more where the density guard stopped an attempt and the point was
    /// rerun by the ladder of `attempt_plan` (the failed attempts are kept in
    /// `points/<name>/run_failed_mu<factor>[_shift<A>]/`).
    pub attempts: u32,
    /// Steps taken.
    pub steps: u64,
    /// Particles.
    pub particles: u64,
    /// Wall time of the run's stepping (s), summed over the invocations of a run continued
    /// from its checkpoint (the run's `summary.json` counts its last invocation only).
    pub wall_seconds: f64,
    /// Run status (completed, failed, ...), with the error if any.
    pub status: String,
    /// Saturation profile at breakthrough: (position from the inlet edge (m), saturation).
    pub profile: Vec<(f64, f64)>,
    /// The pattern image.
    pub pattern: Option<PathBuf>,
}

fn arg_value<'a>(args: &'a [String], key: &str) -> Option<&'a str> {
    args.iter()
        .position(|a| a == key)
        .and_then(|i| args.get(i + 1))
        .map(|s| s.as_str())
}

/// A comma-separated list of log10 values for `key`: finite, within ±4, at least one.
fn parse_list(key: &str, list: &str) -> Result<Vec<f64>> {
    list.split(',')
        .map(|v| {
            v.trim()
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite() && x.abs() <= 4.0)
                .with_context(|| {
                    format!("{key} `{list}`: `{v}` is not a log10 value between -4 and 4")
                })
        })
        .collect()
}

/// The value `s` of option `key` as a finite number that satisfies `ok`; `expected` names it.
fn checked_number(key: &str, s: &str, ok: impl Fn(f64) -> bool, expected: &str) -> Result<f64> {
    s.trim()
        .parse::<f64>()
        .ok()
        .filter(|&v| v.is_finite() && ok(v))
        .with_context(|| format!("{key} `{s}`: expected {expected}"))
}

/// The target Reynolds number of `--reynolds`: finite, in (0, 100].
fn parse_reynolds(s: &str) -> Result<f64> {
    checked_number(
        "--reynolds",
        s,
        |r| r > 0.0 && r <= 100.0,
        "a Reynolds number in (0, 100]",
    )
}

/// The shifting coefficient of `--shifting`: finite, in [0, `MAX_SHIFTING`] (the solver's
/// bound).
fn parse_shifting(s: &str) -> Result<f64> {
    let max = pfsph_core::solver::MAX_SHIFTING;
    checked_number(
        "--shifting",
        s,
        |a| (0.0..=max).contains(&a),
        &format!("a shifting coefficient in [0, {max}]"),
    )
}

/// The template named in the report, with the `[interface] kappa` that `--kappa` set (the
/// calibration's default 0.5 otherwise) and the `repulsive_core` of `--repulsive-core`.
fn template_label(template: &toml::Table, tier: &Tier) -> String {
    let mut label = match get_f64(template, &["interface", "kappa"]) {
        Ok(k) => format!(
            "`{}` with `[interface] kappa = {k}` (`--kappa`: s_nw = κ s, the like-phase cohesion s = σ/(2Λ(1 − κ)) at the same σ; the recorded σ correction applies only at κ = 0.5, the uncorrected lattice-sum map at any other)",
            tier.template
        ),
        Err(_) => format!("`{}`", tier.template),
    };
    if let Ok(c) = get_f64(template, &["interface", "repulsive_core"]) {
        label.push_str(&format!(
            " and `[interface] repulsive_core = {c}` (`--repulsive-core`: a phase-blind repulsion inside h/3 of {c} σ/Λ on every fluid particle from every neighbour, which leaves σ and θ)"
        ));
    }
    label
}

/// The cohesion convention κ = s_nw/s of `--kappa`: finite and below 1 (immiscibility, as
/// the calibration requires).
fn parse_kappa(s: &str) -> Result<f64> {
    checked_number(
        "--kappa",
        s,
        |k| k < 1.0,
        "a finite κ = s_nw/s below 1 (the fluids are miscible at κ ≥ 1)",
    )
}

/// The strength of `--repulsive-core` (units of σ/Λ): finite and not negative.
fn parse_repulsive_core(s: &str) -> Result<f64> {
    checked_number(
        "--repulsive-core",
        s,
        |c| c >= 0.0,
        "a finite, non-negative core strength in units of σ/Λ (0: none)",
    )
}

/// The particle spacing of `--dx` (m): finite, positive, and at most half the throat (a
/// throat needs two particles across to be open at all).
fn parse_dx(s: &str, throat: f64) -> Result<f64> {
    checked_number(
        "--dx",
        s,
        |dx| dx > 0.0 && dx <= 0.5 * throat,
        &format!("a particle spacing in metres, > 0 and ≤ half the throat ({throat:e} m)"),
    )
}

/// The value of option `key` as a whole number ≥ `min`, if given; `expected` names it.
fn whole_number(args: &[String], key: &str, min: u32, expected: &str) -> Result<Option<i64>> {
    arg_value(args, key)
        .map(|s| {
            s.parse::<u32>()
                .ok()
                .filter(|&v| v >= min)
                .map(i64::from)
                .with_context(|| format!("{key} `{s}`: expected {expected}"))
        })
        .transpose()
}

/// The scenes of a point's attempts (the ladder of [`attempt_plan`]) and the first
/// attempt's cost. Viscosities × f: μ ∝ 1/√Re on the Reynolds bound, ∝ Oh on the floor, so
/// an attempt at f runs at Re/f² and Oh_min·f; its shifting coefficient A replaces the
/// template's `[shifting]` (A = 0 removes it). With [`Tier::fixed_fluids`] the Reynolds
/// bound is taken at the grid's highest Ca, so every rate of a row has the same fluids.
fn attempt_scenes(
    template: &toml::Table,
    tier: &Tier,
    log_m: f64,
    log_ca: f64,
) -> Result<Vec<Attempt>> {
    let mut attempts = Vec::new();
    let log_ca_fluids = if tier.fixed_fluids {
        tier.log_ca.iter().copied().fold(log_ca, f64::max)
    } else {
        log_ca
    };
    for (f, a) in attempt_plan(tier.retries, tier.shifting) {
        let mut t = template.clone();
        if a > 0.0 {
            let mut table = toml::Table::new();
            table.insert("coefficient".into(), toml::Value::Float(a));
            t.insert("shifting".into(), toml::Value::Table(table));
        } else {
            t.remove("shifting");
        }
        let scene = point_scene(
            &t,
            log_m,
            log_ca,
            log_ca_fluids,
            tier.reynolds / (f * f),
            tier.ohnesorge_min * f,
        )?;
        attempts.push(Attempt {
            scene,
            viscosity: f,
            shifting: a,
        });
    }
    Ok(attempts)
}

/// Entry point.
pub fn run(args: &[String]) -> Result<()> {
    let mut tier = if args.iter().any(|a| a == "--full") {
        full()
    } else {
        quick()
    };
    // `--log-m a,b` / `--log-ca a,b,c`: another grid on the tier's micromodel.
    for (key, values) in [("--log-m", &mut tier.log_m), ("--log-ca", &mut tier.log_ca)] {
        if let Some(list) = arg_value(args, key) {
            *values = parse_list(key, list)?;
        }
    }
    // `--reynolds R`: another target Reynolds number on the throat (a study of inertia).
    if let Some(r) = arg_value(args, "--reynolds") {
        tier.reynolds = parse_reynolds(r)?;
    }
    // `--fixed-fluids`: one pair of fluids per row of M at every rate (Re ∝ Ca).
    tier.fixed_fluids = args.iter().any(|a| a == "--fixed-fluids");
    // `--shifting A`: particle shifting during the run at every point (0: none).
    if let Some(a) = arg_value(args, "--shifting") {
        tier.shifting = parse_shifting(a)?;
    }
    let seed = whole_number(args, "--seed", 0, "a non-negative integer")?;
    // `--kappa K`: the pair-wise forces' cohesion convention at every point, parsed once.
    let kappa = arg_value(args, "--kappa").map(parse_kappa).transpose()?;
    // `--repulsive-core C`: the phase-blind core at every point (σ/Λ), parsed once.
    let core = arg_value(args, "--repulsive-core")
        .map(parse_repulsive_core)
        .transpose()?;
    // `--merge a.csv,b.csv,…`: the tables of sweeps already run, on the tier named.
    let merging = match args.iter().any(|a| a == "--merge") {
        false => None,
        true => {
            let Some(tables) = arg_value(args, "--merge").filter(|v| !v.starts_with("--")) else {
                bail!(
                    "--merge needs a comma-separated list of phase_diagram.csv tables: --merge a.csv,b.csv,…"
                );
            };
            if !args.iter().any(|a| a == "--quick" || a == "--full") {
                bail!(
                    "--merge needs --quick or --full: the tier whose micromodel, reference schematic and statistical models the tables' points were run on"
                );
            }
            Some(tables)
        }
    };
    let out = arg_value(args, "--out")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            let mut suffix = seed.map_or(String::new(), |s| format!("_seed{s}"));
            // Another cohesion convention is another sweep: its own folder.
            if let Some(k) = kappa {
                suffix.push_str(&format!("_kappa{k}"));
            }
            if let Some(c) = core {
                suffix.push_str(&format!("_core{c}"));
            }
            // A merge does not write over the sweep's own folder.
            let merged = if merging.is_some() { "_merged" } else { "" };
            crate::root()
                .join("runs")
                .join(format!("validate_{}{suffix}{merged}", tier.name))
        });
    let jobs: usize = arg_value(args, "--jobs")
        .map(|s| s.parse())
        .transpose()?
        .unwrap_or(2)
        .max(1);
    let only = arg_value(args, "--only").map(str::to_string);
    for a in args {
        if a.starts_with("--")
            && ![
                "--quick",
                "--full",
                "--out",
                "--jobs",
                "--only",
                "--seed",
                "--plan",
                "--log-m",
                "--log-ca",
                "--rows",
                "--reynolds",
                "--fixed-fluids",
                "--dx",
                "--shifting",
                "--kappa",
                "--repulsive-core",
                "--merge",
            ]
            .contains(&a.as_str())
        {
            bail!(
                "unknown option `{a}`: use --quick | --full, --out <dir>, --jobs N, --only <substring>[,<substring>…], --seed N, --log-m a,b,… --log-ca a,b,…, --rows N, --reynolds R, --fixed-fluids, --dx X, --shifting A, --kappa K, --repulsive-core C, --plan, --merge a.csv,b.csv,…"
            );
        }
    }
    let template_path = crate::root().join(tier.template);
    let template = std::fs::read_to_string(&template_path)
        .with_context(|| format!("reading {}", template_path.display()))?;
    let mut template: toml::Table = toml::from_str(&template)
        .with_context(|| format!("parsing {}", template_path.display()))?;
    // `--dx X`: another particle spacing (m), for a resolution study at fixed geometry.
    if let Some(dx) = arg_value(args, "--dx") {
        let throat = get_f64(&template, &["geometry", "medium", "throat"])?;
        let dx = parse_dx(dx, throat)?;
        template
            .get_mut("resolution")
            .and_then(|r| r.as_table_mut())
            .with_context(|| format!("--dx: {} has no [resolution]", template_path.display()))?
            .insert("dx".into(), toml::Value::Float(dx));
    }
    // `--kappa K` and `--repulsive-core C` set keys of the template's `[interface]`.
    for (option, key, value) in [
        ("--kappa", "kappa", kappa),
        ("--repulsive-core", "repulsive_core", core),
    ] {
        let Some(value) = value else { continue };
        template
            .get_mut("interface")
            .and_then(|r| r.as_table_mut())
            .with_context(|| format!("{option}: {} has no [interface]", template_path.display()))?
            .insert(key.into(), toml::Value::Float(value));
    }
    let rows = whole_number(args, "--rows", 1, "a whole number of post rows ≥ 1")?;
    // `--rows N` and `--seed N` set keys of the template's `[geometry.medium]`.
    for (option, key, value) in [("--rows", "rows", rows), ("--seed", "seed", seed)] {
        let Some(value) = value else { continue };
        template
            .get_mut("geometry")
            .and_then(|g| g.get_mut("medium"))
            .and_then(|m| m.as_table_mut())
            .with_context(|| {
                format!(
                    "{option}: {} has no [geometry.medium] to set `{key}` in",
                    template_path.display()
                )
            })?
            .insert(key.into(), toml::Value::Integer(value));
    }

    if let Some(tables) = merging {
        return merge_tables(args, tables, &tier, &template, out, only.as_deref());
    }

    // The points, listed most expensive first; the workers take them in that order
    // ([`pop_order`]) so the pool finishes together.
    let mut points = Vec::new();
    for &lm in &tier.log_m {
        for &lc in &tier.log_ca {
            let name = point_name(lm, lc);
            if !only_matches(only.as_deref(), &name) {
                continue;
            }
            let attempts = attempt_scenes(&template, &tier, lm, lc)?;
            points.push((name, lm, lc, attempts));
        }
    }
    // Each point's bound on its cost, from its own set-up (`validate/plan.rs`), of its
    // first attempt (the ladder's later ones run only if it fails). A point whose set-up
    // fails keeps its place, first in the queue (its run reports the error as a failed
    // point, as before there was a plan), and adds nothing to the total.
    let plans: Vec<Result<plan::Plan, String>> = {
        use rayon::prelude::*;
        points
            .par_iter()
            .map(|(name, _, _, attempts)| {
                plan::plan(
                    &attempts[0].scene,
                    &out.join("points").join(name).join("scene.toml"),
                )
                .map_err(|e| format!("{e:#}"))
            })
            .collect()
    };
    let cost = |p: &(_, _, _, _, Result<plan::Plan, String>)| {
        p.4.as_ref().map_or(f64::INFINITY, |p| p.particle_steps)
    };
    let mut points: Vec<_> = points
        .into_iter()
        .zip(plans)
        .map(|((name, lm, lc, attempts), p)| (name, lm, lc, attempts, p))
        .collect();
    for (name, .., p) in &points {
        if let Err(e) = p {
            eprintln!("xtask validate: {name}: no bound on its cost: {e}");
        }
    }
    points.sort_by(|a, b| cost(b).total_cmp(&cost(a)));
    let total_cost: f64 = points.iter().map(cost).filter(|c| c.is_finite()).sum();
    if args.iter().any(|a| a == "--plan") {
        // The bound only, at the throughput measured on the 2-core machine (1e6
        // particle-steps/s per core, docs/benchmarks.md).
        println!(
            "point,particles,dt_initial_s,simulated_time_bound_s,particle_steps_bound,core_seconds_bound,resolved"
        );
        for (name, .., p) in &points {
            let Ok(p) = p else {
                println!("{name},,,,,,error");
                continue;
            };
            println!(
                "{name},{},{:.4e},{:.4e},{:.3e},{:.0},{}",
                p.particles,
                p.dt,
                p.time,
                p.particle_steps,
                p.particle_steps / 1.0e6,
                if p.warnings.is_empty() { "yes" } else { "no" }
            );
        }
        println!(
            "total,,,,{total_cost:.3e},{:.0} (at most about {:.1} h on {jobs} cores),",
            total_cost / 1.0e6,
            total_cost / 1.0e6 / 3600.0 / jobs as f64
        );
        for (name, .., p) in &points {
            for w in p.iter().flat_map(|p| &p.warnings) {
                eprintln!("{name}: {w}");
            }
        }
        return Ok(());
    }
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    eprintln!("xtask validate: building pfsph (release)");
    let pfsph = crate::build_pfsph(&crate::root())?;
    eprintln!(
        "xtask validate: {} tier, {} points, at most about {:.2e} particle-steps in all, {jobs} at a time, into {}",
        tier.name,
        points.len(),
        total_cost,
        out.display()
    );
    let queue = Arc::new(Mutex::new(pop_order(&points, cost)));
    let stop = interrupt::Interrupt::arm()?;
    let threads_per_job =
        (std::thread::available_parallelism().map_or(2, |n| n.get()) / jobs).max(1);
    let started = Instant::now();
    let mut handles = Vec::new();
    for _ in 0..jobs {
        let queue = Arc::clone(&queue);
        let out = out.clone();
        let pfsph = pfsph.clone();
        let stop = stop.clone();
        handles.push(std::thread::spawn(move || -> Result<()> {
            loop {
                if stop.requested() {
                    return Ok(());
                }
                let next = queue
                    .lock()
                    .map_err(|_| anyhow::anyhow!("queue poisoned"))?
                    .pop();
                let Some((name, _, _, attempts, plan)) = next else {
                    return Ok(());
                };
                let bound = plan.as_ref().ok().map(|p| p.time);
                if let Err(e) = run_point(
                    &pfsph,
                    &out,
                    &name,
                    &attempts,
                    threads_per_job,
                    bound,
                    &stop,
                ) {
                    // No further point: the sweep stops once the running ones end.
                    if let Ok(mut q) = queue.lock() {
                        q.clear();
                    }
                    return Err(e);
                }
            }
        }));
    }
    // Every worker is joined before an error is returned: a failed point empties the queue,
    // and the others' running points end (or are interrupted) under the sweep, not orphaned.
    let mut first_error = None;
    for h in handles {
        let r = h
            .join()
            .map_err(|_| anyhow::anyhow!("a worker panicked"))
            .and_then(|r| r);
        if let Err(e) = r {
            first_error.get_or_insert(e);
        }
    }
    let interrupted = stop.requested();
    // The runs have ended: a signal now ends the process at once.
    stop.disarm();
    if let Some(e) = first_error {
        return Err(e);
    }
    if interrupted {
        bail!("interrupted before every point had run; run the same command again to continue");
    }
    let sweep_seconds = started.elapsed().as_secs_f64();

    // Collect.
    let mut results = Vec::new();
    for (name, lm, lc, attempts, ..) in &points {
        results.push(collect(&out, name, *lm, *lc, attempts)?);
    }
    results.sort_by(|a, b| {
        a.log_m
            .total_cmp(&b.log_m)
            .then(a.log_ca.total_cmp(&b.log_ca))
    });
    let shift = write_diagram(&out, &results, &tier, &template)?;
    plots::saturation_profiles(&out.join("saturation_profiles.png"), &results)?;
    plots::patterns(&out.join("patterns.png"), &results, &tier)?;
    // The statistical models on the same pore space, for the fractal dimensions: every point
    // shares the medium, so the first point's scene serves (a few seconds in all).
    let ensembles = match points.first() {
        Some((name, ..)) => {
            let scene = out.join("points").join(name).join("scene.toml");
            let e = baselines::run(&pfsph, &scene, BASELINE_SEEDS)?;
            std::fs::write(out.join("baselines.csv"), baselines::csv(&e))?;
            e
        }
        None => Vec::new(),
    };
    let report = plots::report(
        &results,
        &tier,
        shift,
        Some(sweep_seconds),
        &template_label(&template, &tier),
        &ensembles,
    );
    std::fs::write(out.join("report.md"), report)?;
    eprintln!(
        "xtask validate: done in {sweep_seconds:.0} s; see {}",
        out.join("report.md").display()
    );
    Ok(())
}

/// `phase_diagram.{json,csv,png,svg}` of the points, for the sweep and for `--merge`;
/// returns the reference schematic's shift of the capillary boundary, for the report.
fn write_diagram(
    out: &Path,
    results: &[PointResult],
    tier: &Tier,
    template: &toml::Table,
) -> Result<f64> {
    std::fs::write(
        out.join("phase_diagram.json"),
        serde_json::to_string_pretty(results)?,
    )?;
    write_csv(&out.join("phase_diagram.csv"), results)?;
    let shift = plots::reference_shift(template)?;
    plots::phase_diagram(&out.join("phase_diagram.png"), results, tier, shift)?;
    plots::phase_diagram_svg(&out.join("phase_diagram.svg"), results, tier, shift)?;
    Ok(shift)
}

/// `--merge a.csv,b.csv,…`: the diagram, tables and report of the points of several sweeps'
/// `phase_diagram.csv` (`validate/merge.rs`), nothing run but the statistical models on the
/// tier's medium that the report's fractal dimensions are compared with (a few seconds,
/// after the release build of `pfsph` if it is not up to date). The diagram's axes and the
/// report's rows cover the tier's grid and every merged point, on it or not.
fn merge_tables(
    args: &[String],
    tables: &str,
    tier: &Tier,
    template: &toml::Table,
    out: PathBuf,
    only: Option<&str>,
) -> Result<()> {
    if args.iter().any(|a| a == "--plan") {
        bail!(
            "--merge draws the diagram of points already run and --plan bounds points to run: give one of them"
        );
    }
    let tables: Vec<PathBuf> = tables
        .split(',')
        .filter(|t| !t.trim().is_empty())
        .map(|t| PathBuf::from(t.trim()))
        .collect();
    let merged = merge::merge(&tables, |name| only_matches(only, name))?;
    let Some((first, _)) = merged.first() else {
        bail!("--merge: no point left to draw (the tables are empty or --only matched none)");
    };
    // The folder written must not hold a table being read.
    if let Ok(written) = out.join("phase_diagram.csv").canonicalize()
        && let Some(t) = tables
            .iter()
            .find(|t| t.canonicalize().is_ok_and(|t| t == written))
    {
        bail!(
            "--merge: {} is one of the tables read and would be overwritten: give another --out",
            t.display()
        );
    }
    let mut tier = tier.clone();
    tier.log_m = plots::axis_union(&tier.log_m, merged.iter().map(|(p, _)| p.log_m));
    tier.log_ca = plots::axis_union(&tier.log_ca, merged.iter().map(|(p, _)| p.log_ca));
    let tier = &tier;
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    // The statistical models on the tier's medium, grown from the scene of the first point
    // (every point shares the medium).
    let scene = attempt_scenes(template, tier, first.log_m, first.log_ca)?
        .swap_remove(0)
        .scene;
    let scene_path = out.join("baselines_scene.toml");
    std::fs::write(&scene_path, scene)
        .with_context(|| format!("writing {}", scene_path.display()))?;
    eprintln!("xtask validate --merge: building pfsph (release)");
    let pfsph = crate::build_pfsph(&crate::root())?;
    let ensembles = baselines::run(&pfsph, &scene_path, BASELINE_SEEDS)?;
    std::fs::write(out.join("baselines.csv"), baselines::csv(&ensembles))?;
    let results: Vec<PointResult> = merged.iter().map(|(p, _)| p.clone()).collect();
    let shift = write_diagram(&out, &results, tier, template)?;
    let label = template_label(template, tier);
    let mut report = plots::report(&results, tier, shift, None, &label, &ensembles);
    report.push_str(&merge::sources_section(&merged));
    std::fs::write(out.join("report.md"), report)?;
    eprintln!(
        "xtask validate --merge: {} points from {} tables; see {}",
        results.len(),
        tables.len(),
        out.join("report.md").display()
    );
    Ok(())
}

/// Seeds of each statistical model grown on the sweep's medium (`baselines.rs`).
const BASELINE_SEEDS: u64 = 30;

fn get_f64(t: &toml::Table, path: &[&str]) -> Result<f64> {
    let mut v = t
        .get(path[0])
        .with_context(|| format!("template lacks `{}`", path.join(".")))?;
    for k in &path[1..] {
        v = v
            .get(*k)
            .with_context(|| format!("template lacks `{}`", path.join(".")))?;
    }
    v.as_float()
        .or_else(|| v.as_integer().map(|i| i as f64))
        .with_context(|| format!("template key `{}` is not a number", path.join(".")))
}

/// The scene of one point (its cost: `validate/plan.rs`). The viscosities are
/// those that give the Reynolds number `reynolds` at the capillary number 10^`log_ca_fluids`
/// (the point's own, or the row's highest with fixed fluids), then the Ohnesorge floor.
fn point_scene(
    template: &toml::Table,
    log_m: f64,
    log_ca: f64,
    log_ca_fluids: f64,
    reynolds: f64,
    ohnesorge_min: f64,
) -> Result<String> {
    let mut t = template.clone();
    let dx = get_f64(&t, &["resolution", "dx"])?;
    let h = dx * get_f64(&t, &["resolution", "h_over_dx"]).unwrap_or(4.0);
    let sigma = get_f64(&t, &["interface", "sigma"])?;
    let throat = get_f64(&t, &["geometry", "medium", "throat"])?;
    let fluids = t
        .get("fluid")
        .and_then(|f| f.as_array())
        .context("template lacks [[fluid]]")?
        .clone();
    let rho = fluids
        .iter()
        .filter_map(|f| f.get("density").and_then(|d| d.as_float()))
        .fold(f64::INFINITY, f64::min);
    let (m, ca) = (10f64.powf(log_m), 10f64.powf(log_ca));
    // Re = ρ v w/μ_min with v = Ca σ/μ_n and μ_min = min(μ_n, μ_n/M):
    // μ_n² = ρ Ca σ w max(M, 1)/Re, at Ca_fluids (≥ Ca with fixed fluids, so Re there is
    // the target and here Re · Ca/Ca_fluids).
    // The Ohnesorge floor on the less viscous fluid: μ_min ≥ Oh_min √(ρσh).
    let ca_fluids = 10f64.powf(log_ca_fluids);
    let mu_n_re = (rho * ca_fluids * sigma * throat * m.max(1.0) / reynolds).sqrt();
    let mu_floor = ohnesorge_min * (rho * sigma * h).sqrt();
    let mu_n = mu_n_re.max(mu_floor * m.max(1.0));
    let mu_w = mu_n / m;
    let v = ca * sigma / mu_n;
    let mut fl = fluids;
    fl[0]
        .as_table_mut()
        .context("fluid[0]")?
        .insert("viscosity".into(), toml::Value::Float(mu_w));
    fl[1]
        .as_table_mut()
        .context("fluid[1]")?
        .insert("viscosity_ratio".into(), toml::Value::Float(m));
    t.insert("fluid".into(), toml::Value::Array(fl));
    let inflow = t
        .get_mut("inflow")
        .and_then(|v| v.as_table_mut())
        .context("template lacks [inflow]")?;
    inflow.insert("capillary_number".into(), toml::Value::Float(ca));
    // Time bound: three crossings of the domain at the mean pore velocity.
    let cols = get_f64(&t, &["geometry", "medium", "cols"])?;
    let scale = get_f64(&t, &["geometry", "medium", "scale"]).unwrap_or(1.0);
    let manifold = get_f64(&t, &["geometry", "medium", "manifold"]).unwrap_or(0.0);
    let spacing = 300e-6 * scale + throat;
    let length = cols * spacing + 2.0 * manifold;
    let end = 3.0 * length / v;
    let time = t
        .get_mut("time")
        .and_then(|v| v.as_table_mut())
        .context("template lacks [time]")?;
    time.insert("end".into(), toml::Value::Float(end));
    let output = t
        .get_mut("output")
        .and_then(|v| v.as_table_mut())
        .context("template lacks [output]")?;
    output.insert("every".into(), toml::Value::Float(end / 15.0));
    t.insert(
        "name".into(),
        toml::Value::String(format!("drainage logM{log_m:+.1} logCa{log_ca:+.1}")),
    );
    // The template's own description names its own Ca and M; this point's are its own.
    t.insert(
        "description".into(),
        toml::Value::String(point_description(
            log_m,
            log_ca,
            ca,
            m,
            mu_w,
            mu_n,
            v,
            rho * v * throat / mu_w.min(mu_n),
        )),
    );
    Ok(toml::to_string(&t)?)
}

/// The `description` of one point's scene: its requested Ca and M, the viscosities and
/// injection velocity they were met with, and the Reynolds number ρ v w/μ_min they give on
/// the throat w (the target's, or lower where the Ohnesorge floor raised the viscosities).
#[allow(clippy::too_many_arguments)]
fn point_description(
    log_m: f64,
    log_ca: f64,
    ca: f64,
    m: f64,
    mu_w: f64,
    mu_n: f64,
    v: f64,
    reynolds: f64,
) -> String {
    format!(
        "Drainage point of `cargo xtask validate` (log M = {log_m:+.1}, log Ca = {log_ca:+.1}): Ca = {ca:.4e}, M = {m:.4e}, viscosities {mu_w:.4e} Pa s (wetting) and {mu_n:.4e} Pa s (non-wetting), mean pore velocity {v:.4e} m/s, Re on the throat {reynolds:.4}; medium, fluids and interface from the tier's template"
    )
}

/// Whether two point scenes are the same run: equal text, or equal once parsed with the
/// `description` set aside (it changes no physics; a sweep written before points carried
/// their own description is still recognised, finished or resumable).
fn same_scene(a: &str, b: &str) -> bool {
    if a == b {
        return true;
    }
    let strip = |s: &str| {
        s.parse::<toml::Table>().ok().map(|mut t| {
            t.remove("description");
            t
        })
    };
    matches!((strip(a), strip(b)), (Some(x), Some(y)) if x == y)
}

/// File in a point's folder holding the stepping wall time (s) of the invocations before the
/// last resume, which the run's own `summary.json` (this invocation only) does not count.
const EARLIER_WALL: &str = "wall_seconds_before_resume";

/// The work queue of `items` for workers that `pop()` from its end: sorted by ascending
/// `cost`, so the most expensive item is taken first and the cheap ones fill in around it
/// (longest processing time first: the pool finishes together).
fn pop_order<T: Clone>(items: &[T], cost: impl Fn(&T) -> f64) -> Vec<T> {
    let mut q = items.to_vec();
    q.sort_by(|a, b| cost(a).total_cmp(&cost(b)));
    q
}

/// Exit status of `pfsph run` interrupted by a signal (it wrote a checkpoint).
const INTERRUPTED_EXIT: i32 = 130;

/// Where a point's folder stands when a sweep reaches it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum PointState {
    /// Its `scene.toml` is one of the attempts' and the run completed: skip it.
    Done,
    /// The run of attempt `k` was interrupted (a signal, or the process killed) and left a
    /// checkpoint of that scene: continue it with `pfsph run --resume`.
    Resume(usize),
    /// Nothing usable: start with the first attempt.
    Fresh,
}

/// The state of the point in `dir` (`dir/scene.toml`, `dir/run/`) for these attempts. A run
/// is resumable when the point's scene is attempt `k`'s, the run folder holds a checkpoint
/// and the copy of that same scene the run made, and its `summary.json` is missing (the
/// process was killed: the checkpoint is the last periodic one) or says "interrupted" (the
/// checkpoint is the state at the signal). A failed run is not resumed: its ladder restarts.
fn point_state(dir: &Path, attempts: &[Attempt]) -> PointState {
    let run_dir = dir.join("run");
    let Ok(scene) = std::fs::read_to_string(dir.join("scene.toml")) else {
        return PointState::Fresh;
    };
    let Some(k) = attempts.iter().position(|a| same_scene(&a.scene, &scene)) else {
        return PointState::Fresh;
    };
    let status = run_dir.join("summary.json").is_file().then(|| {
        read_summary(&run_dir)
            .and_then(|s| s["status"].as_str().map(str::to_string))
            .unwrap_or_default()
    });
    match status.as_deref() {
        Some("completed") => PointState::Done,
        None | Some("interrupted")
            if run_dir.join("checkpoint.bin").is_file()
                && std::fs::read_to_string(run_dir.join("scene.toml"))
                    .is_ok_and(|copy| copy == scene) =>
        {
            PointState::Resume(k)
        }
        _ => PointState::Fresh,
    }
}

/// Stepping wall time (s) of the run in `run_dir` so far, for the record of a resumed point:
/// its `summary.json`'s (an interrupted invocation) plus what earlier resumes recorded in
/// [`EARLIER_WALL`]; 0 where the killed invocation left no summary.
fn wall_before_resume(dir: &Path) -> f64 {
    let earlier = read_earlier_wall(dir);
    let this = read_summary(&dir.join("run"))
        .and_then(|s| s["wall_seconds"].as_f64())
        .unwrap_or(0.0);
    earlier + this
}

fn read_earlier_wall(dir: &Path) -> f64 {
    std::fs::read_to_string(dir.join(EARLIER_WALL))
        .ok()
        .and_then(|t| t.trim().parse::<f64>().ok())
        .filter(|w| w.is_finite() && *w >= 0.0)
        .unwrap_or(0.0)
}

/// Run one point: the first attempt's scene, and, while the run stops on the density guard,
/// the next attempt's. A failed attempt's folder is kept as
/// `run_failed_mu<factor>[_shift<A>]`. A point whose `scene.toml` is one of the attempts' and
/// whose run completed is skipped; one whose run was interrupted continues from its
/// checkpoint, bit for bit the run it would have been ([`point_state`]). While it runs, a
/// progress line every [`progress::EVERY`], with `time_bound` (the `--plan` bound on its
/// simulated time, s) for how much wall time is left at most. A signal to the sweep
/// (`stop`) is forwarded to the run, which checkpoints ([`interrupt`]).
#[allow(clippy::too_many_arguments)]
fn run_point(
    pfsph: &Path,
    out: &Path,
    name: &str,
    attempts: &[Attempt],
    threads: usize,
    time_bound: Option<f64>,
    stop: &interrupt::Interrupt,
) -> Result<()> {
    let dir = out.join("points").join(name);
    std::fs::create_dir_all(&dir)?;
    let _lock = interrupt::PointLock::acquire(&dir, name)?;
    let scene_path = dir.join("scene.toml");
    let run_dir = dir.join("run");
    let (first, mut resume) = match point_state(&dir, attempts) {
        PointState::Done => {
            eprintln!("xtask validate: {name}: already done, skipped");
            return Ok(());
        }
        PointState::Resume(k) => {
            let wall = wall_before_resume(&dir);
            std::fs::write(dir.join(EARLIER_WALL), format!("{wall}\n"))?;
            eprintln!(
                "xtask validate: {name}: continuing the interrupted run from its checkpoint ({wall:.0} s of stepping before)"
            );
            (k, true)
        }
        PointState::Fresh => (0, false),
    };
    let mut k = first;
    while let Some(attempt) = attempts.get(k) {
        if k > first {
            let kept = dir.join(attempts[k - 1].failed_dir());
            if kept.exists() {
                std::fs::remove_dir_all(&kept)
                    .with_context(|| format!("removing {}", kept.display()))?;
            }
            std::fs::rename(&run_dir, &kept)
                .with_context(|| format!("keeping the failed attempt as {}", kept.display()))?;
            eprintln!(
                "xtask validate: {name}: the density guard stopped the run with viscosities × {} and shifting A = {}; rerunning with × {} and A = {} (Ca and M kept; failed attempt kept in {})",
                attempts[k - 1].viscosity,
                attempts[k - 1].shifting,
                attempt.viscosity,
                attempt.shifting,
                kept.display()
            );
        }
        let mut cmd = Command::new(pfsph);
        cmd.arg("--threads").arg(threads.to_string()).arg("run");
        let resuming = std::mem::take(&mut resume);
        if resuming {
            // The run folder's own copy of the scene, which its checkpoint was made from.
            cmd.arg("--resume").arg(&run_dir);
        } else {
            // A run from t = 0: the earlier invocations' time is not this run's.
            match std::fs::remove_file(dir.join(EARLIER_WALL)) {
                Ok(()) => {}
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
                Err(e) => return Err(e).context("removing the stale wall-time record"),
            }
            std::fs::write(&scene_path, &attempt.scene)?;
            cmd.arg(&scene_path).arg("--out").arg(&run_dir);
        }
        let t0 = Instant::now();
        let mut child = cmd
            .arg("--quiet")
            .spawn()
            .with_context(|| format!("running {}", pfsph.display()))?;
        // The bound scales with the viscosity factor: at the same Ca the invader is that
        // much slower.
        let bound = time_bound.map(|b| b * attempt.viscosity / attempts[0].viscosity);
        let mut watch = progress::Watch::new(name, &run_dir, bound, resuming);
        let mut forwarded = false;
        let status = loop {
            if stop.requested() && !forwarded {
                // The run checkpoints and exits with INTERRUPTED_EXIT (handled below).
                interrupt::forward(&mut child);
                forwarded = true;
            }
            match child.try_wait() {
                Ok(Some(status)) => break status,
                Ok(None) => {}
                // Polling failed: wait for the run to end instead, never leaving it orphaned.
                Err(_) => {
                    break child
                        .wait()
                        .with_context(|| format!("waiting for {}", pfsph.display()))?;
                }
            }
            std::thread::sleep(std::time::Duration::from_millis(250));
            watch.tick();
        };
        if status.code() == Some(INTERRUPTED_EXIT) {
            // The run wrote its checkpoint; the sweep takes no further point.
            bail!(
                "{name}: interrupted after {:.0} s; the run's checkpoint is in {}: run the same command again to continue it",
                t0.elapsed().as_secs_f64(),
                run_dir.display()
            );
        }
        if resuming && !status.success() && point_state(&dir, attempts) == PointState::Resume(k) {
            // The checkpoint could not be continued (pfsph printed why): this attempt afresh.
            eprintln!(
                "xtask validate: {name}: the interrupted run could not be continued from its checkpoint; starting it afresh"
            );
            continue;
        }
        eprintln!(
            "xtask validate: {name}: {} in {:.0} s",
            if status.success() { "done" } else { "FAILED" },
            t0.elapsed().as_secs_f64()
        );
        if status.success() || !stopped_on_density_guard(&run_dir) {
            break;
        }
        k += 1;
    }
    Ok(())
}

/// The run's `summary.json` in `run_dir`, parsed (None if missing or unreadable).
fn read_summary(run_dir: &Path) -> Option<serde_json::Value> {
    let text = std::fs::read_to_string(run_dir.join("summary.json")).ok()?;
    serde_json::from_str(&text).ok()
}

/// Whether the run in `run_dir` stopped on the density guard (its `summary.json` error).
fn stopped_on_density_guard(run_dir: &Path) -> bool {
    read_summary(run_dir)
        .and_then(|s| s["error"].as_str().map(|e| e.contains("density excursion")))
        .unwrap_or(false)
}

fn num(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or(f64::NAN)
}

/// The particle capillary number μ_max v Δx/(σ w) of a drainage summary; in one written
/// before it was recorded, from its other numbers: We_Δx/Re · μ_max/μ_min, with
/// We_Δx = ρ v² Δx/σ, Re = ρ v w/μ_min and μ_max/μ_min = max(M, 1/M) (NaN without them).
fn capillary_particle(d: &serde_json::Value) -> f64 {
    capillary_particle_or_derived(
        num(&d["capillary_particle"]),
        num(&d["weber_particle"]),
        num(&d["reynolds"]),
        num(&d["m"]),
    )
}

/// The particle capillary number as recorded, or, for a record written before it was
/// (NaN), derived from the particle Weber number, the Reynolds number on the throat and M:
/// Ca_Δx = We_Δx/Re · max(M, 1/M) (the larger viscosity over the one Re is taken with).
pub fn capillary_particle_or_derived(recorded: f64, weber: f64, reynolds: f64, m: f64) -> f64 {
    if recorded.is_finite() {
        return recorded;
    }
    weber / reynolds * m.max(1.0 / m)
}

/// The point's name, its folder under `<out>/points/`.
pub fn point_name(log_m: f64, log_ca: f64) -> String {
    format!("logM{log_m:+.1}_logCa{log_ca:+.1}")
}

/// `--only a,b`: whether the point's name contains any of the comma-separated parts (every
/// point without `--only`).
fn only_matches(only: Option<&str>, name: &str) -> bool {
    only.is_none_or(|o| o.split(',').any(|part| name.contains(part)))
}

fn collect(
    out: &Path,
    name: &str,
    log_m: f64,
    log_ca: f64,
    attempts: &[Attempt],
) -> Result<PointResult> {
    let point_dir = out.join("points").join(name);
    let scene = std::fs::read_to_string(point_dir.join("scene.toml")).unwrap_or_default();
    let attempt = attempts.iter().position(|a| a.scene == scene).unwrap_or(0);
    let dir = point_dir.join("run");
    let s = read_summary(&dir).unwrap_or(serde_json::Value::Null);
    let d = &s["drainage"];
    let at = if d["at_breakthrough"].is_null() {
        &d["at_end"]
    } else {
        &d["at_breakthrough"]
    };
    let status = match (s["status"].as_str(), s["error"].as_str()) {
        (Some(st), Some(e)) => format!("{st}: {e}"),
        (Some(st), None) => st.to_string(),
        _ => "missing".to_string(),
    };
    let regime = if at.is_null() {
        "none".to_string()
    } else {
        at["regime"].as_str().unwrap_or("none").to_string()
    };
    let profile = at["saturation_profile"]["positions"]
        .as_array()
        .zip(at["saturation_profile"]["saturation"].as_array())
        .map(|(p, sat)| {
            p.iter()
                .zip(sat)
                .filter_map(|(x, y)| Some((x.as_f64()?, y.as_f64()?)))
                .collect()
        })
        .unwrap_or_default();
    let pattern = dir.join("pattern.png");
    let particles = &s["particles"];
    Ok(PointResult {
        name: name.to_string(),
        log_ca,
        log_m,
        ca: 10f64.powf(log_ca),
        m: 10f64.powf(log_m),
        log_ca_measured: num(&d["ca_measured"]).log10(),
        ca_measured: num(&d["ca_measured"]),
        regime,
        saturation_breakthrough: num(&at["saturation"]),
        fractal_dimension: num(&at["fractal_dimension"]),
        fractal_estimator: at["fractal_estimator"].as_str().unwrap_or("").to_string(),
        trapped_fraction: num(&at["trapped_fraction"]),
        front_width: num(&at["front_width"]),
        fingers: num(&at["fingers"]),
        film_fill: num(&at["films"]["fill"]),
        film_reach: num(&at["films"]["reach"]),
        breakthrough_time: num(&d["breakthrough_time"]),
        reynolds: num(&d["reynolds"]),
        weber_particle: num(&d["weber_particle"]),
        capillary_particle: capillary_particle(d),
        unresolved_fraction: num(&at["fragments"]["unresolved_fraction"]),
        viscosity_factor: attempts.get(attempt).map_or(f64::NAN, |a| a.viscosity),
        shifting: attempts.get(attempt).map_or(f64::NAN, |a| a.shifting),
        attempts: attempt as u32 + 1,
        steps: s["steps"].as_u64().unwrap_or(0),
        particles: ["fluid", "solid", "buffer"]
            .iter()
            .map(|k| particles[*k].as_u64().unwrap_or(0))
            .sum(),
        wall_seconds: num(&s["wall_seconds"]) + read_earlier_wall(&point_dir),
        status,
        profile,
        pattern: pattern.is_file().then_some(pattern),
    })
}

fn write_csv(path: &Path, results: &[PointResult]) -> Result<()> {
    let mut s = String::from(
        "log_m,log_ca,m,ca,log_ca_measured,ca_measured,regime,saturation_breakthrough,fractal_dimension,trapped_fraction,front_width_m,fingers,film_fill,film_reach,breakthrough_time_s,reynolds,weber_particle,capillary_particle,unresolved_fraction,viscosity_factor,shifting,attempts,steps,particles,wall_seconds,status\n",
    );
    for r in results {
        s.push_str(&format!(
            "{},{},{:e},{:e},{:.4},{:e},{},{:.6},{:.6},{:.6},{:e},{},{:.6},{:.6},{:e},{:.3},{:e},{:e},{:e},{},{},{},{},{},{:.1},\"{}\"\n",
            r.log_m,
            r.log_ca,
            r.m,
            r.ca,
            r.log_ca_measured,
            r.ca_measured,
            r.regime,
            r.saturation_breakthrough,
            r.fractal_dimension,
            r.trapped_fraction,
            r.front_width,
            r.fingers,
            r.film_fill,
            r.film_reach,
            r.breakthrough_time,
            r.reynolds,
            r.weber_particle,
            r.capillary_particle,
            r.unresolved_fraction,
            r.viscosity_factor,
            r.shifting,
            r.attempts,
            r.steps,
            r.particles,
            r.wall_seconds,
            r.status.replace('"', "'").replace(['\n', '\r'], " ")
        ));
    }
    std::fs::write(path, s)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn template() -> toml::Table {
        let path = crate::root().join(quick().template);
        toml::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
    }

    fn viscosity_of(scene: &str) -> (f64, f64, f64) {
        let t: toml::Table = toml::from_str(scene).unwrap();
        let fl = t["fluid"].as_array().unwrap();
        (
            fl[0]["viscosity"].as_float().unwrap(),
            fl[1]["viscosity_ratio"].as_float().unwrap(),
            t["inflow"]["capillary_number"].as_float().unwrap(),
        )
    }

    fn shifting_of(scene: &str) -> Option<f64> {
        let t: toml::Table = toml::from_str(scene).unwrap();
        t.get("shifting")
            .map(|s| s["coefficient"].as_float().unwrap())
    }

    /// The retry ladder: the first retry keeps the viscosities and adds shifting, the second
    /// doubles both viscosities and keeps Ca and M, both where the Reynolds bound sets the
    /// viscosity (M = 10, Ca = 0.1: μ_n = √(ρ Ca σ w M/Re) = 8.944e-3 Pa·s) and where the
    /// Ohnesorge floor does (M = 10, Ca = 10^-2.5: μ_w = 0.025 √(ρσh) = 5.0e-4 Pa·s).
    #[test]
    fn a_retry_shifts_then_doubles_both_viscosities_and_keeps_ca_and_m() {
        assert_eq!(
            attempt_plan(2, 0.0),
            vec![(1.0, 0.0), (1.0, 1.0), (2.0, 1.0)]
        );
        assert_eq!(
            attempt_plan(2, 0.5),
            vec![(1.0, 0.5), (2.0, 0.5), (4.0, 0.5)]
        );
        assert_eq!(attempt_plan(0, 0.0), vec![(1.0, 0.0)]);
        let t = template();
        let tier = Tier {
            shifting: 0.0,
            ..quick()
        };
        // The default: every attempt shifts, the first at the requested viscosities, and
        // the template's own `[shifting]` is what `--shifting 0` removes.
        assert_eq!(quick().shifting, DEFAULT_SHIFTING);
        assert_eq!(
            shifting_of(&toml::to_string(&t).unwrap()),
            Some(DEFAULT_SHIFTING)
        );
        let default = attempt_scenes(&t, &quick(), 1.0, -1.0).unwrap();
        let plan: Vec<_> = default
            .iter()
            .map(|a| (a.viscosity, shifting_of(&a.scene)))
            .collect();
        assert_eq!(
            plan,
            vec![
                (1.0, Some(DEFAULT_SHIFTING)),
                (2.0, Some(DEFAULT_SHIFTING)),
                (4.0, Some(DEFAULT_SHIFTING))
            ]
        );
        for (log_ca, mu_w) in [(-1.0, 8.944_271_9e-4), (-2.5, 5.0e-4)] {
            let attempts = attempt_scenes(&t, &tier, 1.0, log_ca).unwrap();
            assert_eq!(attempts.len(), 3);
            assert_eq!(shifting_of(&attempts[0].scene), None);
            assert_eq!(shifting_of(&attempts[1].scene), Some(RETRY_SHIFTING));
            assert_eq!(shifting_of(&attempts[2].scene), Some(RETRY_SHIFTING));
            assert_eq!(
                viscosity_of(&attempts[0].scene),
                viscosity_of(&attempts[1].scene)
            );
            assert_eq!(attempts[0].failed_dir(), "run_failed_mu1");
            assert_eq!(attempts[1].failed_dir(), "run_failed_mu1_shift1");
            assert_eq!(attempts[2].viscosity, 2.0);
            let (a, b) = (
                viscosity_of(&attempts[0].scene),
                viscosity_of(&attempts[2].scene),
            );
            assert!(
                (a.0 - mu_w).abs() < 1e-7 * mu_w,
                "μ_w {} against {mu_w}",
                a.0
            );
            assert!((b.0 - 2.0 * a.0).abs() < 1e-12 * a.0, "{b:?} against {a:?}");
            assert_eq!((a.1, a.2), (b.1, b.2));
            assert_eq!(a.1, 10.0);
            assert!((a.2 - 10f64.powf(log_ca)).abs() < 1e-15);
        }
    }

    #[test]
    fn grid_lists_are_parsed_and_bad_values_named() {
        assert_eq!(
            parse_list("--log-m", "-0.5, 0,1").unwrap(),
            vec![-0.5, 0.0, 1.0]
        );
        let e = parse_list("--log-ca", "-1,x").unwrap_err().to_string();
        assert_eq!(
            e,
            "--log-ca `-1,x`: `x` is not a log10 value between -4 and 4"
        );
        assert!(parse_list("--log-ca", "-9").is_err());
    }

    /// `--reynolds`, `--shifting`, `--kappa` and `--dx` are parsed with the bad value named, and a 16-fold lower target raises
    /// the viscosities 4-fold where the Reynolds bound sets them (M = 10, Ca = 0.1: μ_w from
    /// 8.944e-4 to 3.578e-3 Pa·s), Ca and M kept.
    #[test]
    fn reynolds_shifting_kappa_and_dx_options_are_checked_and_a_lower_target_raises_the_viscosities()
     {
        assert_eq!(parse_reynolds("0.25").unwrap(), 0.25);
        for bad in ["0", "-1", "nan", "1e3", "x"] {
            assert_eq!(
                parse_reynolds(bad).unwrap_err().to_string(),
                format!("--reynolds `{bad}`: expected a Reynolds number in (0, 100]")
            );
        }
        assert_eq!(parse_shifting("0").unwrap(), 0.0);
        assert_eq!(parse_shifting("10").unwrap(), 10.0);
        for bad in ["-0.5", "10.5", "nan", "inf", "A"] {
            assert_eq!(
                parse_shifting(bad).unwrap_err().to_string(),
                format!("--shifting `{bad}`: expected a shifting coefficient in [0, 10]")
            );
        }
        assert_eq!(parse_dx("2.5e-6", 2e-5).unwrap(), 2.5e-6);
        for bad in ["0", "-1e-6", "1.1e-5", "inf", "dx"] {
            assert_eq!(
                parse_dx(bad, 2e-5).unwrap_err().to_string(),
                format!(
                    "--dx `{bad}`: expected a particle spacing in metres, > 0 and ≤ half the throat (2e-5 m)"
                )
            );
        }
        assert_eq!(parse_kappa("-9").unwrap(), -9.0);
        assert_eq!(parse_repulsive_core("0.8").unwrap(), 0.8);
        for bad in ["-0.1", "inf", "nan", "x"] {
            let m = parse_repulsive_core(bad).unwrap_err().to_string();
            assert!(
                m.starts_with(&format!("--repulsive-core `{bad}`"))
                    && m.contains("a finite, non-negative core strength in units of σ/Λ"),
                "{m}"
            );
        }
        for bad in ["1", "2.5", "nan", "-inf", "k"] {
            assert_eq!(
                parse_kappa(bad).unwrap_err().to_string(),
                format!(
                    "--kappa `{bad}`: expected a finite κ = s_nw/s below 1 (the fluids are miscible at κ ≥ 1)"
                )
            );
        }
        let t = template();
        let mut tier = quick();
        // The report names the κ a sweep ran with, and nothing when the template's is kept.
        assert_eq!(template_label(&t, &tier), "`configs/drainage.toml`");
        let mut tk = t.clone();
        tk["interface"]
            .as_table_mut()
            .unwrap()
            .insert("kappa".into(), toml::Value::Float(-4.0));
        assert!(
            template_label(&tk, &tier)
                .starts_with("`configs/drainage.toml` with `[interface] kappa = -4` (`--kappa`"),
            "{}",
            template_label(&tk, &tier)
        );
        tk["interface"]
            .as_table_mut()
            .unwrap()
            .insert("repulsive_core".into(), toml::Value::Float(0.8));
        assert!(
            template_label(&tk, &tier)
                .ends_with(" and `[interface] repulsive_core = 0.8` (`--repulsive-core`: a phase-blind repulsion inside h/3 of 0.8 σ/Λ on every fluid particle from every neighbour, which leaves σ and θ)"),
            "{}",
            template_label(&tk, &tier)
        );
        let base = attempt_scenes(&t, &tier, 1.0, -1.0).unwrap();
        tier.reynolds /= 16.0;
        let low = attempt_scenes(&t, &tier, 1.0, -1.0).unwrap();
        let (a, b) = (viscosity_of(&base[0].scene), viscosity_of(&low[0].scene));
        assert!((a.0 - 8.944_271_9e-4).abs() < 1e-10, "{a:?}");
        assert!((b.0 - 4.0 * a.0).abs() < 1e-12 * b.0, "{b:?} against {a:?}");
        assert_eq!((a.1, a.2), (b.1, b.2));
    }

    /// `--fixed-fluids`: every rate of a row of M gets the fluids of the row's highest Ca
    /// (there the scene is the per-point one, bitwise), so at M = 0.1 the viscosities at
    /// Ca = 10^−1.5 are 10^0.75 = 5.62 times the per-point choice there and the velocity, with
    /// it Re, falls in proportion to Ca.
    #[test]
    fn fixed_fluids_keep_the_viscosities_of_the_highest_rate_across_a_row() {
        let t = template();
        let mut tier = quick();
        tier.log_ca = vec![-1.5, -0.5, 0.0];
        let per_point = |lc| attempt_scenes(&t, &tier, -1.0, lc).unwrap();
        let (own_low, own_high) = (per_point(-1.5), per_point(0.0));
        tier.fixed_fluids = true;
        let fixed = |lc| attempt_scenes(&t, &tier, -1.0, lc).unwrap();
        let (low, mid, high) = (fixed(-1.5), fixed(-0.5), fixed(0.0));
        assert_eq!(high[0].scene, own_high[0].scene);
        let mu = |a: &[Attempt]| viscosity_of(&a[0].scene);
        assert_eq!(mu(&low).0, mu(&high).0);
        assert_eq!(mu(&mid).0, mu(&high).0);
        assert_eq!((mu(&low).1, mu(&low).2), (mu(&own_low).1, mu(&own_low).2));
        let ratio = mu(&low).0 / mu(&own_low).0;
        assert!((ratio - 10f64.powf(0.75)).abs() < 1e-9, "{ratio}");
        // The retry ladder still doubles the fixed viscosities.
        assert!((viscosity_of(&low[1].scene).0 - 2.0 * mu(&low).0).abs() < 1e-15);
        // An option not listed is named, with the ones that are.
        let e = run(&["--quick".to_string(), "--fixed-fluid".to_string()])
            .unwrap_err()
            .to_string();
        assert_eq!(
            e,
            "unknown option `--fixed-fluid`: use --quick | --full, --out <dir>, --jobs N, --only <substring>[,<substring>…], --seed N, --log-m a,b,… --log-ca a,b,…, --rows N, --reynolds R, --fixed-fluids, --dx X, --shifting A, --kappa K, --repulsive-core C, --plan, --merge a.csv,b.csv,…"
        );
    }

    #[test]
    fn each_point_scene_describes_its_own_capillary_number_and_viscosity_ratio() {
        let t = template();
        let template_text = t["description"].as_str().unwrap().to_string();
        let attempts = attempt_scenes(&t, &quick(), 1.0, -2.5).unwrap();
        let scene: toml::Table = toml::from_str(&attempts[0].scene).unwrap();
        let d = scene["description"].as_str().unwrap();
        assert_ne!(d, template_text);
        assert!(
            d.contains("log M = +1.0, log Ca = -2.5): Ca = 3.1623e-3, M = 1.0000e1"),
            "{d}"
        );
        // The viscosities it names are the scene's: μ_w, and μ_n = M μ_w.
        let (mu_w, m, _) = viscosity_of(&attempts[0].scene);
        assert!(d.contains(&format!("{mu_w:.4e} Pa s (wetting)")), "{d}");
        assert!(
            d.contains(&format!("{:.4e} Pa s (non-wetting)", m * mu_w)),
            "{d}"
        );
        // Its Re is ρ v w/μ_min of the scene's own numbers: v = Ca σ/μ_n.
        let number_after = |key: &str| -> f64 {
            let rest = &d[d.find(key).unwrap() + key.len()..];
            rest.split([' ', ',', ';']).next().unwrap().parse().unwrap()
        };
        let sigma = scene["interface"]["sigma"].as_float().unwrap();
        let throat = scene["geometry"]["medium"]["throat"].as_float().unwrap();
        let rho = scene["fluid"][0]["density"].as_float().unwrap();
        let v = 10f64.powf(-2.5) * sigma / (m * mu_w);
        assert!(
            (number_after("mean pore velocity ") / v - 1.0).abs() < 1e-4,
            "{d}"
        );
        let re = rho * v * throat / mu_w;
        assert!(
            (number_after("Re on the throat ") / re - 1.0).abs() < 1e-3,
            "{d} vs {re}"
        );
        // The retry with doubled viscosities (the default ladder: ×1, ×2, ×4) names them.
        let (mu_w2, ..) = viscosity_of(&attempts[1].scene);
        let d2 = toml::from_str::<toml::Table>(&attempts[1].scene).unwrap()["description"]
            .as_str()
            .unwrap()
            .to_string();
        assert!(d2.contains(&format!("{mu_w2:.4e} Pa s (wetting)")), "{d2}");
        assert!((mu_w2 / mu_w - 2.0).abs() < 1e-12);
    }

    #[test]
    fn a_scene_that_differs_only_in_its_description_is_the_same_run() {
        assert!(same_scene("a = 1\n", "a = 1\n"));
        assert!(same_scene("description = \"old\"\na = 1\n", "a = 1\n"));
        assert!(same_scene(
            "description = \"Ca = 1e-2\"\na = 1\n",
            "a = 1\ndescription = \"Ca = 1e-3\"\n"
        ));
        assert!(!same_scene("description = \"x\"\na = 1\n", "a = 2\n"));
        // Text that is not TOML matches only itself.
        assert!(!same_scene("a = ", "a = 1\n"));
    }

    #[test]
    fn the_workers_take_the_most_expensive_point_first() {
        let points = [("a", 3.0), ("b", 10.0), ("c", 1.0), ("d", 5.0)];
        let mut q = pop_order(&points, |p| p.1);
        let taken: Vec<&str> = std::iter::from_fn(|| q.pop().map(|p| p.0)).collect();
        assert_eq!(taken, ["b", "d", "a", "c"]);
    }

    #[test]
    fn an_interrupted_point_is_continued_from_its_checkpoint_and_its_wall_time_summed() {
        let dir = std::env::temp_dir().join(format!("pfsph_xtask_resume_{}", std::process::id()));
        let run = dir.join("run");
        std::fs::create_dir_all(&run).unwrap();
        let attempt = |scene: &str| Attempt {
            scene: scene.into(),
            viscosity: 1.0,
            shifting: 1.0,
        };
        let attempts = [attempt("a = 1\n"), attempt("a = 2\n")];
        let summary = |status: &str, wall: f64| {
            let s = serde_json::json!({"status": status, "wall_seconds": wall});
            std::fs::write(run.join("summary.json"), s.to_string()).unwrap();
        };
        // No scene yet, or a scene of no attempt (another grid or template): fresh.
        assert_eq!(point_state(&dir, &attempts), PointState::Fresh);
        std::fs::write(dir.join("scene.toml"), "a = 3\n").unwrap();
        std::fs::write(run.join("scene.toml"), "a = 3\n").unwrap();
        std::fs::write(run.join("checkpoint.bin"), b"ck").unwrap();
        summary("interrupted", 5.0);
        assert_eq!(point_state(&dir, &attempts), PointState::Fresh);
        // The second attempt, interrupted: continued, with the interrupted invocation's time.
        std::fs::write(dir.join("scene.toml"), "a = 2\n").unwrap();
        std::fs::write(run.join("scene.toml"), "a = 2\n").unwrap();
        assert_eq!(point_state(&dir, &attempts), PointState::Resume(1));
        assert_eq!(wall_before_resume(&dir), 5.0);
        std::fs::write(dir.join(EARLIER_WALL), "7.5\n").unwrap();
        assert_eq!(wall_before_resume(&dir), 12.5);
        // Killed without a summary: the periodic checkpoint is continued.
        std::fs::remove_file(run.join("summary.json")).unwrap();
        assert_eq!(point_state(&dir, &attempts), PointState::Resume(1));
        assert_eq!(wall_before_resume(&dir), 7.5);
        // No checkpoint, or one of another scene: fresh.
        std::fs::write(run.join("scene.toml"), "a = 1\n").unwrap();
        assert_eq!(point_state(&dir, &attempts), PointState::Fresh);
        std::fs::write(run.join("scene.toml"), "a = 2\n").unwrap();
        std::fs::remove_file(run.join("checkpoint.bin")).unwrap();
        assert_eq!(point_state(&dir, &attempts), PointState::Fresh);
        std::fs::write(run.join("checkpoint.bin"), b"ck").unwrap();
        // A failed run is not continued (its ladder restarts); a completed one is done.
        summary("failed", 3.0);
        assert_eq!(point_state(&dir, &attempts), PointState::Fresh);
        summary("completed", 3.0);
        assert_eq!(point_state(&dir, &attempts), PointState::Done);
        // A sweep written with another description (older points carried the template's)
        // is still that point; another key is another run.
        std::fs::write(dir.join("scene.toml"), "description = \"old\"\na = 2\n").unwrap();
        assert_eq!(point_state(&dir, &attempts), PointState::Done);
        std::fs::write(dir.join("scene.toml"), "description = \"old\"\na = 4\n").unwrap();
        assert_eq!(point_state(&dir, &attempts), PointState::Fresh);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn the_density_guard_stop_is_recognised_from_the_summary() {
        let dir = std::env::temp_dir().join(format!("pfsph_xtask_guard_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let write = |error: &str| {
            let s = serde_json::json!({"status": "failed", "error": error});
            std::fs::write(dir.join("summary.json"), s.to_string()).unwrap();
        };
        write("density excursion at step 2768 (t = 1.5e-4 s): particle id 767 …");
        assert!(stopped_on_density_guard(&dir));
        write("solid penetration at step 10 …");
        assert!(!stopped_on_density_guard(&dir));
        std::fs::remove_file(dir.join("summary.json")).unwrap();
        assert!(!stopped_on_density_guard(&dir));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// The particle capillary number as recorded, or in an older summary from We_Δx, Re and
    /// M: the full micromodel's M = 0.1, Ca = 1 control (summary numbers as written; Ca_w =
    /// 10 through its 13.73 µm narrowest throat at Δx = 5 µm gives 10 × 5/13.73 = 3.643).
    #[test]
    fn the_particle_capillary_number_is_read_or_derived_from_the_summary() {
        let older = serde_json::json!({
            "m": 0.1,
            "reynolds": 0.23333927367324866,
            "weber_particle": 0.08500000000000006,
        });
        let w = 5e-6 * 0.23333927367324872 / 0.08500000000000006; // Δx · We/We_Δx
        let ca = capillary_particle(&older);
        assert!((ca - 10.0 * 5e-6 / w).abs() < 1e-9, "{ca}");
        assert!((ca - 3.643).abs() < 1e-3, "{ca}");
        let recorded = serde_json::json!({"capillary_particle": 0.5, "m": 0.1, "reynolds": 1.0, "weber_particle": 1.0});
        assert_eq!(capillary_particle(&recorded), 0.5);
        assert!(capillary_particle(&serde_json::json!({})).is_nan());
    }
}
