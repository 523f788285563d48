//! The capillary parts of `cargo xtask converge`: error against run time of the static drop
//! (σ from Laplace's law) and of the sessile drop (static contact angle θ), over the drop
//! resolution, h/Δx = 3, 4, 5 and each kernel, with the strengths of the **analytical** map
//! (the lattice-sum prefactor at the run's h/Δx, no measured correction), so that the error is
//! what a user gets from the map at that setting.
//!
//! * Static drop (`pfsph_calibrate::static_drop`): a non-wetting drop of radius R in a
//!   periodic box of the wetting fluid, σ = 0.03 N/m, R = 1 mm, Δx = R/(R/Δx), relaxed for
//!   `steps_per_radius` · R/Δx steps; σ_measured = ΔP_mech · R (2D Young–Laplace, ΔP = σ/R,
//!   mechanical pressure = EOS + pair-wise virial, averaged over the last 40 % of the run).
//!   Error: |σ_measured/σ − 1|.
//! * Sessile drop (`pfsph_calibrate::sessile_drop::measure_contact_angle`): θ = 60°, a drop
//!   of equivalent radius R_eq on a flat particle wall, two runs started at θ ∓ 15°, each
//!   `steps_per_radius` · R_eq/Δx steps, the angle of a circle fitted to the interface more
//!   than h above the wall, averaged over the last 20 % of each run; θ_measured is the
//!   midpoint of the two. Error: |θ_measured − 60°| in degrees.
//!
//! Run time: wall clock of the whole measurement (set-up included) on one thread.

use crate::converge::{CurvePoint, PlotSpec, kernel_name, plot};
use anyhow::{Context, Result};
use pfsph_calibrate::analytical_map::{CalibrationInput, analytical};
use pfsph_calibrate::measure::{drop_params, sessile_params};
use pfsph_calibrate::sessile_drop::{SessileOptions, measure_contact_angle};
use pfsph_calibrate::static_drop::{RelaxOptions, StaticDropSpec, run_static_drop};
use pfsph_core::prelude::*;
use plotters::prelude::SeriesLabelPosition;
use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

/// Interfacial tension of the sweeps (N/m).
const SIGMA: f64 = 0.03;
/// Physical drop radius (m): Δx = R/(R/Δx).
const RADIUS: f64 = 1e-3;
/// Target contact angle of the sessile sweep (degrees, through the wetting phase).
const THETA: f64 = 60.0;

/// Which capillary case.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Case {
    /// Static drop, σ.
    Laplace,
    /// Sessile drop, θ.
    ContactAngle,
}

impl Case {
    /// Both cases, in report order.
    pub const ALL: [Case; 2] = [Case::Laplace, Case::ContactAngle];

    /// The `--only` name.
    pub fn name(self) -> &'static str {
        match self {
            Case::Laplace => "laplace",
            Case::ContactAngle => "contact_angle",
        }
    }

    /// The report heading.
    pub fn heading(self) -> &'static str {
        match self {
            Case::Laplace => "Static drop (σ)",
            Case::ContactAngle => "Sessile drop (θ)",
        }
    }

    /// Drop resolutions swept: R/Δx, or R_eq/Δx (at least 2h/Δx for the sessile drop).
    fn resolutions(self) -> &'static [f64] {
        match self {
            Case::Laplace => &[8.0, 12.0, 16.0, 24.0],
            Case::ContactAngle => &[10.0, 12.0, 16.0, 20.0],
        }
    }

    /// Steps per Δx of drop radius (`--quick`: fewer).
    fn steps_per_radius(self, quick: bool) -> u64 {
        match (self, quick) {
            (Case::Laplace, true) => 200,
            (Case::Laplace, false) => 300,
            (Case::ContactAngle, true) => 300,
            (Case::ContactAngle, false) => 500,
        }
    }

    fn file_stem(self) -> &'static str {
        match self {
            Case::Laplace => "converge_laplace",
            Case::ContactAngle => "converge_contact_angle",
        }
    }
}

/// One measured setting.
#[derive(Debug, Clone)]
pub struct CapPoint {
    kernel: KernelKind,
    h_over_dx: f64,
    /// R/Δx (static drop) or R_eq/Δx (sessile drop).
    resolution: f64,
    particles: usize,
    steps: u64,
    wall_s: f64,
    /// σ_measured (N/m) or θ_measured (degrees).
    measured: f64,
    /// Relative σ error, or |Δθ| in degrees.
    error: f64,
    /// Largest spurious-current capillary number over the averaging window.
    ca_max: f64,
}

/// One static drop with the analytical strengths.
fn laplace(kernel: KernelKind, h_over_dx: f64, radius_cells: f64, spr: u64) -> Result<CapPoint> {
    let t0 = Instant::now();
    let dx = RADIUS / radius_cells;
    let input = CalibrationInput {
        h_over_dx,
        ..CalibrationInput::new(SIGMA, 90.0, dx)
    };
    let cal = analytical(&input)?;
    let mut params = drop_params(&input);
    params.kernel = kernel;
    let spec = StaticDropSpec {
        params,
        strengths: cal.strengths(),
        radius_cells,
        box_cells: None,
    };
    let steps = (spr as f64 * radius_cells).round() as u64;
    let relax = RelaxOptions {
        steps,
        average_from: steps * 6 / 10,
        sample_every: (steps / 50).max(1),
    };
    let run = run_static_drop::<2>(&spec, &relax)?;
    let sigma = run.jump.dp_mechanical * run.jump.radius;
    Ok(CapPoint {
        kernel,
        h_over_dx,
        resolution: radius_cells,
        particles: run.particles,
        steps: run.steps,
        wall_s: t0.elapsed().as_secs_f64(),
        measured: sigma,
        error: (sigma / SIGMA - 1.0).abs(),
        ca_max: run.ca_max_relaxed,
    })
}

/// One contact-angle measurement (two sessile drops) with the analytical strengths.
fn contact(kernel: KernelKind, h_over_dx: f64, r_eq_cells: f64, spr: u64) -> Result<CapPoint> {
    let t0 = Instant::now();
    let dx = RADIUS / r_eq_cells;
    let input = CalibrationInput {
        h_over_dx,
        ..CalibrationInput::new(SIGMA, THETA, dx)
    };
    let cal = analytical(&input)?;
    let mut params = sessile_params(&input);
    params.kernel = kernel;
    let steps = (spr as f64 * r_eq_cells).round() as u64;
    let opts = SessileOptions {
        equivalent_radius_cells: r_eq_cells,
        start_offset_deg: 15.0,
        relax: RelaxOptions {
            steps,
            average_from: steps * 8 / 10,
            sample_every: (steps / 50).max(1),
        },
    };
    let m = measure_contact_angle(&params, &cal.strengths(), THETA, &opts)?;
    Ok(CapPoint {
        kernel,
        h_over_dx,
        resolution: r_eq_cells,
        particles: (m.particle_steps / (2 * steps) as f64).round() as usize,
        steps: 2 * steps,
        wall_s: t0.elapsed().as_secs_f64(),
        measured: m.theta_deg,
        error: (m.theta_deg - THETA).abs(),
        ca_max: m.ca_max_relaxed,
    })
}

/// Sweep one case over kernels × h/Δx × resolutions on a one-thread pool, write its CSV and
/// plots into `out`, and return its markdown summary.
pub fn sweep(
    case: Case,
    kernels: &[KernelKind],
    quick: bool,
    out: &Path,
    cmd: &str,
) -> Result<String> {
    let steps_per_radius = case.steps_per_radius(quick);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .context("building the thread pool")?;
    let mut points = Vec::new();
    for &kernel in kernels {
        for h_over_dx in [3.0, 4.0, 5.0] {
            for &res in case.resolutions() {
                let p = pool
                    .install(|| match case {
                        Case::Laplace => laplace(kernel, h_over_dx, res, steps_per_radius),
                        Case::ContactAngle => contact(kernel, h_over_dx, res, steps_per_radius),
                    })
                    .with_context(|| {
                        format!(
                            "{case:?} with {} h/dx {h_over_dx} at {res} cells",
                            kernel_name(kernel)
                        )
                    })?;
                eprintln!(
                    "{:?} {:<12} h/dx {} res {:>3}: {:>5} particles, {:>6} steps, {:>8.2} s, measured {:.5}, error {:.4}, Ca {:.2e}",
                    case,
                    kernel_name(kernel),
                    h_over_dx,
                    res,
                    p.particles,
                    p.steps,
                    p.wall_s,
                    p.measured,
                    p.error,
                    p.ca_max
                );
                points.push(p);
            }
        }
    }
    let stem = case.file_stem();
    let csv = out.join(format!("{stem}.csv"));
    let mut text = match case {
        Case::Laplace => String::from(
            "kernel,h_over_dx,r_over_dx,particles,steps,wall_s,sigma_measured,sigma_target,relative_error,ca_max\n",
        ),
        Case::ContactAngle => String::from(
            "kernel,h_over_dx,r_eq_over_dx,particles,steps,wall_s,theta_deg_measured,theta_deg_target,error_deg,ca_max\n",
        ),
    };
    let target = match case {
        Case::Laplace => SIGMA,
        Case::ContactAngle => THETA,
    };
    for p in &points {
        let _ = writeln!(
            text,
            "{},{},{},{},{},{:.6},{:.6e},{},{:.6e},{:.3e}",
            kernel_name(p.kernel),
            p.h_over_dx,
            p.resolution,
            p.particles,
            p.steps,
            p.wall_s,
            p.measured,
            target,
            p.error,
            p.ca_max
        );
    }
    std::fs::write(&csv, text).with_context(|| format!("writing {}", csv.display()))?;
    let (spec, scale) = plot_spec(case);
    let curve: Vec<CurvePoint> = points
        .iter()
        .map(|p| CurvePoint {
            kernel: p.kernel,
            h_over_dx: p.h_over_dx,
            wall_s: p.wall_s,
            error: scale * p.error,
        })
        .collect();
    plot(out, stem, &curve, &spec)?;
    Ok(summary(case, &points, cmd))
}

/// The figure of a case and the factor from the CSV's error to its display unit.
fn plot_spec(case: Case) -> (PlotSpec, f64) {
    match case {
        Case::Laplace => (
            PlotSpec {
                title: "Static drop (σ from Laplace's law, analytical map): error against run time, 1 thread",
                y_desc: "|σ_measured/σ − 1| (%)",
                peer: false,
                peer_measured: Vec::new(),
                floor: 1e-1,
                legend: SeriesLabelPosition::LowerLeft,
            },
            100.0,
        ),
        Case::ContactAngle => (
            PlotSpec {
                title: "Sessile drop (θ = 60°, analytical map): error against run time, 1 thread",
                y_desc: "|θ_measured − θ| (degrees)",
                peer: false,
                peer_measured: Vec::new(),
                floor: 1e-1,
                legend: SeriesLabelPosition::LowerLeft,
            },
            1.0,
        ),
    }
}

/// `converge --replot`: redraw the figures of `cases` from the CSV files in `out`.
pub fn replot(out: &Path, cases: &[String], peer: Option<&Path>) -> Result<()> {
    let peer = match peer {
        Some(p) => crate::converge::peer_points(&crate::converge::read_peer(p)?),
        None => Vec::new(),
    };
    for c in cases {
        let (stem, spec, scale, err_col) = match c.as_str() {
            "poiseuille" => (
                "converge",
                crate::converge::poiseuille_plot(peer.clone()),
                100.0,
                6,
            ),
            name => {
                let case = Case::ALL
                    .into_iter()
                    .find(|k| k.name() == name)
                    .with_context(|| format!("--replot: unknown case `{name}`"))?;
                let (s, f) = plot_spec(case);
                (case.file_stem(), s, f, 8)
            }
        };
        let path = out.join(format!("{stem}.csv"));
        let text = std::fs::read_to_string(&path)
            .with_context(|| format!("reading {}", path.display()))?;
        let mut curve = Vec::new();
        for (k, line) in text.lines().enumerate().skip(1) {
            let f: Vec<&str> = line.split(',').collect();
            let bad = || anyhow::anyhow!("{}: line {}: `{line}`", path.display(), k + 1);
            let kernel = f
                .first()
                .and_then(|n| KernelKind::from_name(n))
                .ok_or_else(bad)?;
            let num = |i: usize| -> Result<f64> {
                f.get(i).and_then(|v| v.parse::<f64>().ok()).ok_or_else(bad)
            };
            curve.push(CurvePoint {
                kernel,
                h_over_dx: num(1)?,
                wall_s: num(5)?,
                error: scale * num(err_col)?,
            });
        }
        plot(out, stem, &curve, &spec)?;
        eprintln!("redrew {stem}.png and {stem}.svg in {}", out.display());
    }
    Ok(())
}

fn summary(case: Case, points: &[CapPoint], cmd: &str) -> String {
    let mut s = String::new();
    let (what, unit, res) = match case {
        Case::Laplace => ("σ error", "%", "R/Δx"),
        Case::ContactAngle => ("θ error", "°", "R_eq/Δx"),
    };
    let shown = |e: f64| match case {
        Case::Laplace => format!("{:.2} %", 100.0 * e),
        Case::ContactAngle => format!("{e:.2}°"),
    };
    let _ = writeln!(s, "Produced by `{cmd}` (1 thread).\n");
    let _ = writeln!(
        s,
        "| kernel | h/Δx | {res}: {what} (run time s, Ca max) | lowest error ({unit}) |"
    );
    let _ = writeln!(s, "|---|---|---|---|");
    for (k, hdx) in crate::converge::settings(points.iter().map(|p| (p.kernel, p.h_over_dx))) {
        let v: Vec<&CapPoint> = points
            .iter()
            .filter(|p| p.kernel == k && p.h_over_dx == hdx)
            .collect();
        let runs: Vec<String> = v
            .iter()
            .map(|p| {
                format!(
                    "{}: {} ({:.1}, {:.1e})",
                    p.resolution,
                    shown(p.error),
                    p.wall_s,
                    p.ca_max
                )
            })
            .collect();
        let best = v
            .iter()
            .min_by(|a, b| a.error.total_cmp(&b.error))
            .map(|p| format!("{} at {} {}", shown(p.error), res, p.resolution))
            .unwrap_or_default();
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} |",
            kernel_name(k),
            hdx,
            runs.join(", "),
            best
        );
    }
    s
}
