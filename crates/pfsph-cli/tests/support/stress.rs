//! The stability suite's cases and how a finished run is judged, shared by the quick tier in
//! `cargo test` (`crates/pfsph-cli/tests/stability_quick.rs`) and by `cargo xtask stress`
//! (`xtask/src/stress.rs` includes this file with `#[path]`). It uses only `std` and
//! `serde_json`, and runs the `pfsph` binary as a user would.
//!
//! The cases are data: `tests/fixtures/stress/cases.json` lists, for each case, a base scene
//! (a TOML template in the same folder with `{{KEY}}` fields), the values of its fields, the
//! tier (`quick`: also in `cargo test`; `full`: `cargo xtask stress` only), what outcome is
//! acceptable, and the physical checks of a finished run.
//!
//! A run is acceptable when either
//! - it completed (exit 0, `summary.json` status `completed`) and every check holds, or
//! - the case allows a clean failure and the run stopped cleanly: exit 1, status `failed`, an
//!   error naming the step and the broken limit (and the particle, for particle guards), and
//!   `failed_state.csv` plus a finite `last_good_state.csv` written.
#![allow(dead_code)]

use serde_json::Value;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

/// Which runs a case belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Tier {
    /// In `cargo test` and in `cargo xtask stress`.
    Quick,
    /// Only in `cargo xtask stress` (without `--quick`).
    Full,
}

/// What a case is allowed to do.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Expect {
    /// It must complete and pass every check.
    Stable,
    /// It must complete and pass every check, or fail cleanly.
    StableOrCleanFailure,
}

/// One stress case.
#[derive(Debug, Clone)]
pub struct Case {
    /// Unique name (also the output folder).
    pub name: String,
    /// Which corner it probes (the table's grouping).
    pub group: String,
    /// Base template file name.
    pub base: String,
    /// Tier.
    pub tier: Tier,
    /// Outcome allowed.
    pub expect: Expect,
    /// Field values (base defaults overridden by the case).
    pub params: BTreeMap<String, String>,
    /// Checks (JSON objects with a `kind`).
    pub checks: Vec<Value>,
    /// Free text for the table.
    pub note: String,
    /// Threads to run with (`--threads`), if fixed.
    pub threads: Option<usize>,
    /// A known defect this case shows (it is reported, and the quick tier checks that it
    /// still shows, so that a fix is noticed and the manifest updated).
    pub known_issue: Option<String>,
}

/// The folder of the fixtures.
pub fn fixtures_dir(root: &Path) -> PathBuf {
    root.join("tests").join("fixtures").join("stress")
}

fn text_of(v: &Value) -> String {
    match v {
        Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// Reads `cases.json`.
pub fn load_cases(fixtures: &Path) -> Result<Vec<Case>, String> {
    let path = fixtures.join("cases.json");
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let doc: Value = serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    parse_cases(&doc, &path.display().to_string())
}

/// The cases of a manifest (`origin` names it in messages).
pub fn parse_cases(doc: &Value, origin: &str) -> Result<Vec<Case>, String> {
    let bases = doc["bases"]
        .as_object()
        .ok_or_else(|| format!("{origin}: no `bases` object"))?;
    let mut cases = Vec::new();
    for (k, c) in doc["cases"]
        .as_array()
        .ok_or_else(|| format!("{origin}: no `cases` array"))?
        .iter()
        .enumerate()
    {
        let err = |m: &str| format!("{origin}: cases[{k}]: {m}");
        let name = c["name"]
            .as_str()
            .ok_or_else(|| err("no name"))?
            .to_string();
        let base_name = c["base"].as_str().ok_or_else(|| err("no base"))?;
        let base = bases
            .get(base_name)
            .ok_or_else(|| err(&format!("unknown base {base_name:?}")))?;
        let mut params = BTreeMap::new();
        for src in [&doc["defaults"], &base["defaults"], &c["set"]] {
            if let Some(obj) = src.as_object() {
                for (key, v) in obj {
                    params.insert(key.clone(), text_of(v));
                }
            }
        }
        let mut checks: Vec<Value> = base["checks"].as_array().cloned().unwrap_or_default();
        if c["replace_checks"].as_bool() == Some(true) {
            checks.clear();
        }
        checks.extend(c["checks"].as_array().cloned().unwrap_or_default());
        let tier = match c["tier"].as_str() {
            Some("quick") => Tier::Quick,
            Some("full") | None => Tier::Full,
            Some(other) => return Err(err(&format!("unknown tier {other:?}"))),
        };
        let expect = match c["expect"].as_str() {
            Some("stable") | None => Expect::Stable,
            Some("stable_or_clean_failure") => Expect::StableOrCleanFailure,
            Some(other) => return Err(err(&format!("unknown expectation {other:?}"))),
        };
        if cases.iter().any(|x: &Case| x.name == name) {
            return Err(err(&format!("duplicate case name {name:?}")));
        }
        cases.push(Case {
            name,
            group: c["group"].as_str().unwrap_or("").to_string(),
            base: base["file"]
                .as_str()
                .ok_or_else(|| err("base without file"))?
                .to_string(),
            tier,
            expect,
            params,
            checks,
            note: c["note"].as_str().unwrap_or("").to_string(),
            threads: c["threads"].as_u64().map(|t| t as usize),
            known_issue: c["known_issue"].as_str().map(str::to_string),
        });
    }
    Ok(cases)
}

/// The scene text of a case: its template with every `{{KEY}}` replaced.
pub fn scene_text(fixtures: &Path, case: &Case) -> Result<String, String> {
    let path = fixtures.join(&case.base);
    let mut text =
        std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    for (k, v) in &case.params {
        text = text.replace(&format!("{{{{{k}}}}}"), v);
    }
    if let Some(i) = text.find("{{") {
        let end = text[i..].find("}}").map_or(text.len(), |j| i + j + 2);
        return Err(format!(
            "case {}: field {} of {} has no value",
            case.name,
            &text[i..end],
            case.base
        ));
    }
    Ok(text)
}

/// A numeric parameter of a case.
pub fn param(case: &Case, key: &str) -> Result<f64, String> {
    let v = case
        .params
        .get(key)
        .ok_or_else(|| format!("case {}: no parameter {key}", case.name))?;
    v.parse().map_err(|_| {
        format!(
            "case {}: parameter {key} = {v:?} is not a number",
            case.name
        )
    })
}

/// What one run did.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// The case.
    pub name: String,
    /// Exit code of `pfsph run` (None: killed by a signal).
    pub exit: Option<i32>,
    /// `summary.json` status, if written.
    pub status: String,
    /// The error of `summary.json`, or the last line of stderr.
    pub error: String,
    /// Steps taken.
    pub steps: u64,
    /// Wall time of the whole process (s).
    pub wall: f64,
    /// Which limit set Δt over most of the run (acoustic, viscous, force, mixed).
    pub binding: String,
    /// Largest |n/n₀ − 1| over the series.
    pub max_density_deviation: f64,
    /// Relative mass drift.
    pub mass_drift: f64,
    /// Largest kinetic energy over the series (J/m).
    pub ke_max: f64,
    /// Check results: (description, passed).
    pub checks: Vec<(String, bool)>,
    /// Whether the outcome is acceptable for the case.
    pub accepted: bool,
    /// One line saying why it is (not) acceptable.
    pub verdict: String,
}

impl Outcome {
    /// `completed` or `failed` etc. in one word for the table.
    pub fn result_word(&self) -> &str {
        match self.status.as_str() {
            "completed" => "stable",
            "failed" => "stopped",
            "" => "crashed",
            s => s,
        }
    }
}

/// Runs `pfsph run` on a case in `out` (emptied first) and judges the result.
pub fn run_case(bin: &Path, fixtures: &Path, case: &Case, out: &Path) -> Result<Outcome, String> {
    let _ = std::fs::remove_dir_all(out);
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let scene = out.join(format!("{}.toml", sanitize(&case.name)));
    std::fs::write(&scene, scene_text(fixtures, case)?)
        .map_err(|e| format!("{}: {e}", scene.display()))?;
    let run_dir = out.join("run");
    let mut cmd = Command::new(bin);
    if let Some(t) = case.threads {
        cmd.arg("--threads").arg(t.to_string());
    }
    cmd.arg("run")
        .arg(&scene)
        .arg("--out")
        .arg(&run_dir)
        .arg("--quiet");
    let t0 = Instant::now();
    let output = cmd
        .output()
        .map_err(|e| format!("cannot run {}: {e}", bin.display()))?;
    let wall = t0.elapsed().as_secs_f64();
    let stderr = String::from_utf8_lossy(&output.stderr).to_string();
    judge(case, &run_dir, output.status.code(), &stderr, wall)
}

/// Folder-safe form of a case name.
pub fn sanitize(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '.' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// The CSV time series: column name → values.
pub struct Series {
    cols: BTreeMap<String, Vec<f64>>,
}

impl Series {
    /// Reads `series.csv` (header `name [unit]`).
    pub fn read(path: &Path) -> Result<Self, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut lines = text.lines();
        let header: Vec<String> = lines
            .next()
            .unwrap_or("")
            .split(',')
            .map(|h| h.split(" [").next().unwrap_or("").to_string())
            .collect();
        let mut cols: BTreeMap<String, Vec<f64>> =
            header.iter().map(|h| (h.clone(), Vec::new())).collect();
        for (i, line) in lines.enumerate() {
            for (h, v) in header.iter().zip(line.split(',')) {
                let x: f64 = v.trim().parse().map_err(|_| {
                    format!("{}: line {}: {v:?} is not a number", path.display(), i + 2)
                })?;
                if let Some(c) = cols.get_mut(h) {
                    c.push(x);
                }
            }
        }
        Ok(Self { cols })
    }

    /// A column.
    pub fn col(&self, name: &str) -> &[f64] {
        self.cols.get(name).map_or(&[], |v| v.as_slice())
    }
}

/// A particle CSV (`final.csv`, `failed_state.csv`, `last_good_state.csv`): rows of
/// (position, velocity, phase, kind).
pub struct ParticleRow {
    /// Position (m).
    pub x: Vec<f64>,
    /// Velocity (m/s).
    pub v: Vec<f64>,
    /// Phase index.
    pub phase: usize,
    /// Kind (0 fluid, 1 solid, ...).
    pub kind: u8,
    /// All values finite.
    pub finite: bool,
}

/// Reads a particle CSV written by `pfsph run`.
pub fn read_particles(path: &Path) -> Result<Vec<ParticleRow>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
    let d = header
        .iter()
        .filter(|h| ["x", "y", "z"].contains(h))
        .count();
    if d == 0 || header.len() != 2 * d + 5 {
        return Err(format!("{}: unexpected header {header:?}", path.display()));
    }
    let mut rows = Vec::new();
    for (i, line) in lines.enumerate() {
        let f: Vec<&str> = line.split(',').collect();
        if f.len() != header.len() {
            return Err(format!("{}: line {} is torn", path.display(), i + 2));
        }
        let num = |s: &str| -> Result<f64, String> {
            s.parse::<f64>()
                .map_err(|_| format!("{}: line {}: {s:?}", path.display(), i + 2))
        };
        let mut vals = Vec::with_capacity(f.len());
        for s in &f[..2 * d + 2] {
            vals.push(num(s)?);
        }
        rows.push(ParticleRow {
            finite: vals.iter().all(|v| v.is_finite()),
            x: vals[..d].to_vec(),
            v: vals[d..2 * d].to_vec(),
            phase: f[2 * d + 2]
                .parse()
                .map_err(|_| format!("{}: line {}: bad phase", path.display(), i + 2))?,
            kind: f[2 * d + 3]
                .parse()
                .map_err(|_| format!("{}: line {}: bad kind", path.display(), i + 2))?,
        });
    }
    Ok(rows)
}

fn within(value: f64, bound: f64) -> bool {
    value.is_finite() && value <= bound
}

/// Judges a finished run in `run_dir`.
pub fn judge(
    case: &Case,
    run_dir: &Path,
    exit: Option<i32>,
    stderr: &str,
    wall: f64,
) -> Result<Outcome, String> {
    let summary: Option<Value> = std::fs::read_to_string(run_dir.join("summary.json"))
        .ok()
        .and_then(|t| serde_json::from_str(&t).ok());
    let status = summary
        .as_ref()
        .and_then(|s| s["status"].as_str())
        .unwrap_or("")
        .to_string();
    let error = summary
        .as_ref()
        .and_then(|s| s["error"].as_str())
        .map(str::to_string)
        .unwrap_or_else(|| stderr.lines().last().unwrap_or("").to_string());
    let steps = summary
        .as_ref()
        .and_then(|s| s["steps"].as_u64())
        .unwrap_or(0);
    let mut out = Outcome {
        name: case.name.clone(),
        exit,
        status: status.clone(),
        error: error.clone(),
        steps,
        wall,
        binding: String::new(),
        max_density_deviation: f64::NAN,
        mass_drift: f64::NAN,
        ke_max: f64::NAN,
        checks: Vec::new(),
        accepted: false,
        verdict: String::new(),
    };
    let Some(summary) = summary else {
        out.verdict = format!("no summary.json (exit {exit:?}): {error}");
        return Ok(out);
    };
    let series = Series::read(&run_dir.join("series.csv"))?;
    out.binding = binding_limit(case, &summary, &series);
    let dev = series.col("max_density_deviation");
    out.max_density_deviation = dev.iter().copied().fold(0.0, f64::max);
    let mass = series.col("mass");
    if let (Some(m0), Some(m1)) = (mass.first(), mass.last()) {
        out.mass_drift = ((m1 - m0) / m0).abs();
    }
    out.ke_max = series
        .col("kinetic_energy")
        .iter()
        .copied()
        .fold(0.0, f64::max);

    if status == "completed" {
        if exit != Some(0) && exit != Some(3) {
            out.verdict = format!("status completed but exit code {exit:?}");
            return Ok(out);
        }
        let state = read_particles(&run_dir.join("final.csv"))?;
        for check in &case.checks {
            let (what, ok) = evaluate(case, check, &summary, &series, &state)?;
            out.checks.push((what, ok));
        }
        let failed: Vec<&str> = out
            .checks
            .iter()
            .filter(|c| !c.1)
            .map(|c| c.0.as_str())
            .collect();
        out.accepted = failed.is_empty();
        out.verdict = if failed.is_empty() {
            format!("completed, {} checks passed", out.checks.len())
        } else {
            format!("completed but failed: {}", failed.join("; "))
        };
        return Ok(out);
    }
    if status == "failed" {
        let clean = clean_failure(run_dir, exit, &error);
        match (clean, case.expect) {
            (Ok(()), Expect::StableOrCleanFailure) => {
                out.accepted = true;
                out.verdict = format!("stopped cleanly: {error}");
            }
            (Ok(()), Expect::Stable) => {
                out.verdict = format!("expected a stable run, but it stopped: {error}");
            }
            (Err(why), _) => {
                out.verdict = format!("stopped, but not cleanly ({why}): {error}");
            }
        }
        return Ok(out);
    }
    out.verdict = format!("status {status:?}, exit {exit:?}: {error}");
    Ok(out)
}

/// Whether a failed run failed the way the documentation promises.
pub fn clean_failure(run_dir: &Path, exit: Option<i32>, error: &str) -> Result<(), String> {
    if exit != Some(1) {
        return Err(format!("exit code {exit:?}, expected 1"));
    }
    if !error.contains("step ") {
        return Err("the error does not name the step".into());
    }
    let particle_guard = [
        "non-finite",
        "density excursion",
        "entered a solid",
        "speed excursion",
    ]
    .iter()
    .any(|k| error.contains(k));
    let other_guard = error.contains("time step collapsed") || error.contains("energy excursion");
    if !(particle_guard || other_guard) {
        return Err("the error does not name a stability limit".into());
    }
    if particle_guard && !error.contains("particle id ") {
        return Err("the error does not name the particle".into());
    }
    let failed = read_particles(&run_dir.join("failed_state.csv"))?;
    if failed.is_empty() {
        return Err("failed_state.csv is empty".into());
    }
    let good = read_particles(&run_dir.join("last_good_state.csv"))?;
    if good.is_empty() || !good.iter().all(|r| r.finite) {
        return Err("last_good_state.csv is empty or not finite".into());
    }
    Ok(())
}

/// Which limit set Δt over most rows of the series: the acoustic and viscous limits are
/// recomputed from the factors, h, c, ν_max and the row's |v|max; a Δt well below both was
/// set by the force limit (or an output landing, which is rare and short).
pub fn binding_limit(case: &Case, summary: &Value, series: &Series) -> String {
    let setup = &summary["setup"];
    let h = setup["h"].as_f64().unwrap_or(f64::NAN);
    let c = setup["sound_speed"].as_f64().unwrap_or(f64::NAN);
    let nu_max = setup["phases"]
        .as_array()
        .map(|ps| {
            ps.iter()
                .filter_map(|p| Some(p["viscosity"].as_f64()? / p["density"].as_f64()?))
                .fold(0.0, f64::max)
        })
        .unwrap_or(0.0);
    let ca = param(case, "C_ACOUSTIC").unwrap_or(0.1);
    let cv = param(case, "C_VISCOUS").unwrap_or(0.015);
    let dt = series.col("dt");
    let speed = series.col("max_speed");
    let (mut na, mut nv, mut nf) = (0usize, 0usize, 0usize);
    for (k, (&dt, &v)) in dt.iter().zip(speed).enumerate() {
        if k == 0 || dt.is_nan() || dt <= 0.0 {
            continue; // the first row is t = 0, before any step
        }
        let a = ca * h / (c + v);
        let vi = if nu_max > 0.0 {
            cv * h * h / nu_max
        } else {
            f64::INFINITY
        };
        let m = a.min(vi);
        if dt < 0.999 * m {
            nf += 1;
        } else if a <= vi {
            na += 1;
        } else {
            nv += 1;
        }
    }
    let total = na + nv + nf;
    if total == 0 {
        return "-".into();
    }
    let (name, n) = [("acoustic", na), ("viscous", nv), ("force", nf)]
        .into_iter()
        .max_by_key(|x| x.1)
        .unwrap_or(("-", 0));
    if n * 10 >= total * 9 {
        name.to_string()
    } else {
        let mut s = String::new();
        for (k, x) in [("a", na), ("v", nv), ("f", nf)] {
            if x > 0 {
                let _ = write!(
                    s,
                    "{}{k}{:.0}%",
                    if s.is_empty() { "" } else { "/" },
                    100.0 * x as f64 / total as f64
                );
            }
        }
        s
    }
}

/// Mass of each phase's particles, from `summary.json`.
fn particle_masses(summary: &Value) -> Vec<f64> {
    summary["setup"]["phases"]
        .as_array()
        .map(|ps| {
            ps.iter()
                .map(|p| p["particle_mass"].as_f64().unwrap_or(0.0))
                .collect()
        })
        .unwrap_or_default()
}

/// Evaluates one check; returns (description with the measured value, passed).
pub fn evaluate(
    case: &Case,
    check: &Value,
    summary: &Value,
    series: &Series,
    state: &[ParticleRow],
) -> Result<(String, bool), String> {
    let kind = check["kind"].as_str().unwrap_or("");
    let num = |k: &str| -> Result<f64, String> {
        check[k]
            .as_f64()
            .ok_or_else(|| format!("case {}: check {kind} needs a number `{k}`", case.name))
    };
    let masses = particle_masses(summary);
    let fluid: Vec<&ParticleRow> = state.iter().filter(|r| r.kind != 1).collect();
    let total_mass: f64 = fluid
        .iter()
        .map(|r| masses.get(r.phase).copied().unwrap_or(0.0))
        .sum();
    let time = series.col("time");
    let px = series.col("momentum_x");
    let ke = series.col("kinetic_energy");
    let speed_max = series.col("max_speed").iter().copied().fold(0.0, f64::max);
    Ok(match kind {
        "mass" => {
            let m = series.col("mass");
            let drift = m
                .iter()
                .map(|x| ((x - m[0]) / m[0]).abs())
                .fold(0.0, f64::max);
            (
                format!("mass drift {drift:.1e} ≤ 1e-12"),
                within(drift, 1e-12),
            )
        }
        "momentum_conserved" => {
            // Zero initially; both components of the final state and x over the series.
            let tol = num("tol")?;
            let scale = total_mass * speed_max.max(1e-300);
            let mut p = [0.0f64; 3];
            for r in &fluid {
                let m = masses.get(r.phase).copied().unwrap_or(0.0);
                for (a, v) in r.v.iter().enumerate() {
                    p[a] += m * v;
                }
            }
            let final_norm = p.iter().map(|x| x * x).sum::<f64>().sqrt();
            let series_max = px.iter().map(|x| x.abs()).fold(0.0, f64::max);
            let rel = final_norm.max(series_max) / scale;
            (
                format!("|momentum| / (M |v|max) = {rel:.1e} ≤ {tol:.0e}"),
                within(rel, tol),
            )
        }
        "momentum_impulse_bound" => {
            // Walls only take momentum out: 0 ≤ P_x ≤ M g t, up to 1 % of the largest momentum
            // the start-up transient carries (M |v|max), which dominates at low Ca.
            let g = param(case, "G")?;
            let m = series.col("mass").first().copied().unwrap_or(0.0);
            let slack = 0.01 * m * speed_max;
            let worst = time
                .iter()
                .zip(px)
                .map(|(t, p)| (-p - slack).max(p - m * g * t - slack))
                .fold(f64::NEG_INFINITY, f64::max);
            (
                format!(
                    "0 ≤ P_x ≤ M g t within 1 % of M |v|max (worst excess {:.1e} kg m/s)",
                    worst.max(0.0)
                ),
                worst <= 0.0,
            )
        }
        "rigid_motion" => {
            // P_x = M g t and KE = P²/(2M) to `tol`; no density change.
            let tol = num("tol")?;
            let g = param(case, "G")?;
            let gy = param(case, "G_Y").unwrap_or(0.0);
            let m = series.col("mass").first().copied().unwrap_or(0.0);
            let mut worst: f64 = 0.0;
            for ((t, p), e) in time.iter().zip(px).zip(ke) {
                if *t == 0.0 {
                    continue;
                }
                let p_ref = m * g * t;
                let e_ref = 0.5 * m * (g * g + gy * gy) * t * t;
                worst = worst.max(((p - p_ref) / p_ref).abs());
                worst = worst.max(((e - e_ref) / e_ref).abs());
            }
            let dev = series
                .col("max_density_deviation")
                .iter()
                .copied()
                .fold(0.0, f64::max);
            (
                format!(
                    "rigid block: momentum and energy within {worst:.1e} ≤ {tol:.0e}, |n/n0 - 1| ≤ {dev:.1e}"
                ),
                within(worst, tol) && within(dev, 1e-9),
            )
        }
        "ke_square_drop" => {
            // KE ≤ surface energy released by a square of side a turning into a circle.
            let a = num("side")?;
            let sigma = param(case, "SIGMA")?;
            let bound = (4.0 - 2.0 * std::f64::consts::PI.sqrt()) * a * sigma;
            let e = ke.iter().copied().fold(0.0, f64::max);
            (
                format!("KE max {e:.2e} ≤ released surface energy {bound:.2e} J/m"),
                within(e, bound),
            )
        }
        "ke_bound" => {
            let bound = num("max")?;
            let e = ke.iter().copied().fold(0.0, f64::max);
            (
                format!(
                    "KE max {e:.2e} ≤ {bound:.2e} J/m ({})",
                    check["why"].as_str().unwrap_or("")
                ),
                within(e, bound),
            )
        }
        "ke_poiseuille" => {
            // KE ≤ (1 + tol) × steady single-phase Poiseuille at the lowest ν and largest ρ,
            // ½ ρ Lx (g / 2ν)² W⁵ / 30, from time `from` on (after the start-up transient of
            // the walls and the interface, which is larger than the flow itself at low Ca).
            let (w, lx, tol) = (num("width")?, num("length")?, num("tol")?);
            let from = check["from"].as_f64().unwrap_or(0.0);
            let g = param(case, "G")?;
            let rho = param(case, "RHO_W")?.max(param(case, "RHO_N").unwrap_or(0.0));
            let mu = param(case, "MU_W")?.min(param(case, "MU_N").unwrap_or(f64::INFINITY));
            let nu = mu / rho;
            let bound = 0.5 * rho * lx * (g / (2.0 * nu)).powi(2) * w.powi(5) / 30.0;
            let e = time
                .iter()
                .zip(ke)
                .filter(|(t, _)| **t >= from)
                .map(|(_, e)| *e)
                .fold(0.0, f64::max);
            // A run that ends before `from` has not been checked at all.
            let rows_after = time.iter().filter(|t| **t >= from).count();
            let mut what = format!(
                "KE max {e:.2e} (t ≥ {from:.0e} s) ≤ Poiseuille bound {bound:.2e} J/m (+{tol})"
            );
            let mut ok = within(e, bound * (1.0 + tol)) && rows_after >= 2;
            if rows_after < 2 {
                let _ = write!(what, " (the run ends before t = {from:.0e} s: not checked)");
            }
            // With identical fluids the flat interface changes nothing: the flow is start-up
            // Poiseuille flow, known exactly at every time, so KE must also follow it (a flow
            // pinned by spurious forces has far less).
            let same = param(case, "RHO_W") == param(case, "RHO_N")
                && param(case, "MU_W") == param(case, "MU_N");
            if let (Some(exact_tol), true) = (check["exact_tol"].as_f64(), same) {
                let worst = time
                    .iter()
                    .zip(ke)
                    .filter(|(t, _)| **t >= from && **t > 0.0)
                    .map(|(t, e)| (e / poiseuille_startup_ke(g, rho, nu, w, lx, *t) - 1.0).abs())
                    .fold(0.0, f64::max);
                let _ = write!(
                    what,
                    "; |KE / KE_start-up − 1| {worst:.1e} ≤ {exact_tol} for t ≥ {from:.0e} s"
                );
                ok &= within(worst, exact_tol);
            }
            (what, ok)
        }
        "ke_decays" => {
            // The relaxation is dissipative: the last KE is below `fraction` of the peak.
            let f = num("fraction")?;
            let peak = ke.iter().copied().fold(0.0, f64::max);
            let last = ke.last().copied().unwrap_or(f64::NAN);
            (
                format!("KE end/peak {:.2} ≤ {f}", last / peak.max(1e-300)),
                within(last, f * peak),
            )
        }
        "inside" => {
            // No fluid particle inside a wall: y within [lo, hi] (the wall surfaces).
            let (lo, hi) = (num("y_min")?, num("y_max")?);
            let worst = fluid
                .iter()
                .map(|r| (lo - r.x[1]).max(r.x[1] - hi))
                .fold(f64::NEG_INFINITY, f64::max);
            let dx = summary["setup"]["dx"].as_f64().unwrap_or(1.0);
            (
                format!(
                    "no fluid particle in a wall (closest {:.2} Δx from a wall surface)",
                    -worst / dx
                ),
                worst <= 0.0,
            )
        }
        "density" => {
            let bound = num("max")?;
            let dev = series
                .col("max_density_deviation")
                .iter()
                .copied()
                .fold(0.0, f64::max);
            (
                format!("|n/n0 - 1| max {dev:.3} ≤ {bound}"),
                within(dev, bound),
            )
        }
        "validation" => {
            // At least one analytical check must have run: `all_passed` is true for none.
            let ok = summary["all_passed"].as_bool() == Some(true)
                && summary["validation"]
                    .as_array()
                    .is_some_and(|v| !v.is_empty());
            let worst = summary["validation"]
                .as_array()
                .map(|v| {
                    v.iter()
                        .filter(|e| e["passed"].as_bool() != Some(true))
                        .filter_map(|e| e["name"].as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                })
                .unwrap_or_default();
            (
                if ok {
                    "analytical checks passed".to_string()
                } else {
                    format!("analytical checks failed: {worst}")
                },
                ok,
            )
        }
        other => return Err(format!("case {}: unknown check {other:?}", case.name)),
    })
}

/// Kinetic energy (per unit depth) of start-up plane Poiseuille flow: fluid at rest at t = 0
/// between no-slip walls `w` apart, periodic length `lx`, driven by the body force g:
/// u(y, t) = g y (w − y) / 2ν − Σ_{n odd} 4 g w² / (ν π³ n³) sin(nπy/w) exp(−n²π²νt/w²).
pub fn poiseuille_startup_ke(g: f64, rho: f64, nu: f64, w: f64, lx: f64, t: f64) -> f64 {
    let pi = std::f64::consts::PI;
    let n_y = 400;
    let mut integral = 0.0;
    for k in 0..n_y {
        let y = (k as f64 + 0.5) / n_y as f64 * w;
        let mut u = g / (2.0 * nu) * y * (w - y);
        for n in (1..80).step_by(2) {
            let n = n as f64;
            u -= 4.0 * g * w * w / (nu * pi.powi(3) * n.powi(3))
                * (n * pi * y / w).sin()
                * (-(n * pi).powi(2) * nu * t / (w * w)).exp();
        }
        integral += u * u * w / n_y as f64;
    }
    0.5 * rho * lx * integral
}
