//! Static drop: Laplace's law for the surface tension.
//!
//! A drop of the non-wetting phase (radius R) sits in a periodic box of the wetting phase,
//! both on one square (cubic) lattice; after relaxation the jump of the mechanical pressure
//! (EOS plus pair-wise virial, see [`crate::mechanical_pressure`]) between bulk regions more
//! than h inside and outside the interface obeys Young–Laplace (Young 1805; Laplace 1806),
//!
//! ΔP = (D − 1) σ / R,
//!
//! so a line fitted to ΔP against 1/R over several radii has slope (D − 1) σ_measured and
//! an intercept that should vanish (Tartakovsky & Meakin 2005, Phys. Rev. E 72, 026301,
//! used the same test for the pair-wise force model).
//!
//! Besides σ the run reports the spurious currents as a capillary number
//! Ca = max_i μ_i |v_i| / σ over time, immiscibility (particles found on the wrong side of
//! the interface by more than h) and the interface width.

use crate::analytical_map::Strengths;
use crate::error::CalibrateError;
use crate::line_fit::{LineFit, fit_line};
use crate::mechanical_pressure::particle_pressures;
use crate::scene::{HarnessParams, NONWETTING, WETTING};
use pfsph_core::domain::Domain;
use pfsph_core::particles::{Kind, Particles, Vector};
use pfsph_core::physics::number_density::lattice_number_density_of;
use pfsph_core::solver::{Solver, SolverConfig};
use serde::Serialize;
use std::time::Instant;

/// A static-drop scene.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StaticDropSpec {
    /// Fluids and numerics.
    pub params: HarnessParams,
    /// Pair-wise strengths.
    pub strengths: Strengths,
    /// Drop radius R/Δx.
    pub radius_cells: f64,
    /// Box side in lattice cells; `None`: 2R/Δx + 6h/Δx rounded up.
    pub box_cells: Option<usize>,
}

impl StaticDropSpec {
    /// Box side in cells.
    pub fn box_side_cells(&self) -> usize {
        self.box_cells.unwrap_or_else(|| {
            (2.0 * self.radius_cells + 6.0 * self.params.h_over_dx).ceil() as usize
        })
    }

    fn validate(&self) -> Result<(), CalibrateError> {
        self.params.validate()?;
        let r = self.radius_cells;
        if !(r.is_finite() && r >= self.params.h_over_dx) {
            return Err(CalibrateError::Option {
                name: "radius_cells",
                value: format!("{r}"),
                expected: "a drop radius of at least h/dx cells",
            });
        }
        let side = self.box_side_cells() as f64;
        if side < 2.0 * r + 4.0 * self.params.h_over_dx {
            return Err(CalibrateError::Option {
                name: "box_cells",
                value: format!("{side}"),
                expected: "a box side of at least 2R/dx + 4h/dx cells (bulk on both sides)",
            });
        }
        Ok(())
    }
}

/// Build the static-drop solver: a periodic box of side L, lattice particles at cell
/// centres, those within R of the box centre non-wetting, masses m = ρ/n₀ so that the
/// lattice is at rest density (the params' kernel).
pub fn build_static_drop<const D: usize>(
    spec: &StaticDropSpec,
) -> Result<Solver<D>, CalibrateError> {
    spec.validate()?;
    let prm = &spec.params;
    let dx = prm.dx;
    let h = prm.h();
    let side = spec.box_side_cells();
    let l = side as f64 * dx;
    let domain = Domain::<D>::new(Vector::<D>::zeros(), Vector::<D>::repeat(l), [true; D])?;
    let phases = prm.phase_table(&spec.strengths, false)?;
    let n0 = lattice_number_density_of::<D>(prm.kernel, h, dx)?;
    let mass = prm.rho / n0;
    let centre = Vector::<D>::repeat(0.5 * l);
    let r = spec.radius_cells * dx;
    let total = side.pow(D as u32);
    let mut p = Particles::<D>::with_capacity(total);
    for lin in 0..total {
        let mut rest = lin;
        let mut x = Vector::<D>::zeros();
        for a in 0..D {
            x[a] = ((rest % side) as f64 + 0.5) * dx;
            rest /= side;
        }
        let phase = if (x - centre).norm() < r {
            NONWETTING
        } else {
            WETTING
        };
        p.push(
            x,
            Vector::<D>::zeros(),
            mass,
            phase,
            Kind::Fluid,
            lin as u64,
        );
    }
    let mut cfg = SolverConfig::new(prm.kernel, h, dx, domain, phases);
    cfg.time_step = prm.time_step;
    cfg.guards.max_density_deviation = 0.3;
    cfg.rest_number_density = Some(n0);
    Ok(Solver::new(cfg, p)?)
}

/// Centre of the non-wetting particles on a periodic box (circular mean per axis,
/// Bai & Breen 2008), and their count.
pub fn phase_centre<const D: usize>(
    solver: &Solver<D>,
    phase: u8,
) -> Result<(Vector<D>, usize), CalibrateError> {
    let p = solver.particles();
    let dom = solver.config().domain;
    let len = dom.length();
    let mut c = Vector::<D>::zeros();
    let mut s = Vector::<D>::zeros();
    let mut count = 0;
    for i in 0..p.len() {
        if p.phase[i] != phase || p.kind[i] == Kind::Solid {
            continue;
        }
        count += 1;
        for a in 0..D {
            let t = 2.0 * std::f64::consts::PI * (p.pos[i][a] - dom.min[a]) / len[a];
            c[a] += t.cos();
            s[a] += t.sin();
        }
    }
    if count == 0 {
        return Err(CalibrateError::Evaluation(format!(
            "no particles of phase {phase}"
        )));
    }
    let mut x = Vector::<D>::zeros();
    for a in 0..D {
        if dom.periodic[a] {
            let t = s[a].atan2(c[a]);
            let t = if t < 0.0 {
                t + 2.0 * std::f64::consts::PI
            } else {
                t
            };
            x[a] = dom.min[a] + t / (2.0 * std::f64::consts::PI) * len[a];
        } else {
            // Plain mean on a closed axis.
            let m: f64 = (0..p.len())
                .filter(|&i| p.phase[i] == phase && p.kind[i] != Kind::Solid)
                .map(|i| p.pos[i][a])
                .sum();
            x[a] = m / count as f64;
        }
    }
    Ok((x, count))
}

/// The pressure jump of a drop at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Default)]
pub struct PressureJump {
    /// Equivalent radius from the drop's particle count and inner number density (m):
    /// R = (N_n/(π n))^(1/2) in 2D, (3N_n/(4π n))^(1/3) in 3D.
    pub radius: f64,
    /// Jump of the mechanical pressure P_EOS + pair-wise virial (Pa).
    pub dp_mechanical: f64,
    /// Jump of the EOS pressure alone (Pa).
    pub dp_eos: f64,
    /// Jump of the SPH pressure-force virial (Pa), a diagnostic of the interface structure.
    pub dp_sph_virial: f64,
    /// Mean mechanical pressure inside (Pa).
    pub p_in: f64,
    /// Mean mechanical pressure outside (Pa).
    pub p_out: f64,
    /// Mean pair-wise virial inside (Pa).
    pub virial_in: f64,
    /// Mean pair-wise virial outside (Pa).
    pub virial_out: f64,
    /// Mean number density inside relative to n₀.
    pub n_in: f64,
    /// Mean number density outside relative to n₀.
    pub n_out: f64,
    /// Particles averaged inside.
    pub inner_count: usize,
    /// Particles averaged outside.
    pub outer_count: usize,
    /// Particles more than h on the wrong side of the interface (immiscibility).
    pub misplaced: usize,
    /// 10–90 % width of the radial non-wetting fraction profile, in units of h.
    pub interface_width_h: f64,
}

/// Evaluate the drop: centre and equivalent radius from the non-wetting particles, mean
/// pressures over fluid particles with r < R − h (inside) and r > R + h (outside, nearest
/// periodic image), their jumps, misplaced particles and the interface width.
#[allow(clippy::needless_range_loop)]
pub fn pressure_jump<const D: usize>(solver: &Solver<D>) -> Result<PressureJump, CalibrateError> {
    let (centre, count) = phase_centre(solver, NONWETTING)?;
    let cfg = solver.config();
    let h = cfg.h;
    let dom = cfg.domain;
    let pr = particle_pressures(solver)?;
    let p = solver.particles();
    let dist: Vec<f64> = p
        .pos
        .iter()
        .map(|x| dom.min_image(x - centre).norm())
        .collect();
    // First pass: radius from the count and the mean inner number density (of particles
    // well inside the equivalent lattice radius).
    let n0 = solver.rest_number_density();
    let r_lattice = radius_from_count::<D>(count, n0);
    let (mut n_sum, mut n_cnt) = (0.0, 0usize);
    for i in 0..p.len() {
        if p.kind[i] == Kind::Fluid && dist[i] < r_lattice - h {
            n_sum += p.n[i];
            n_cnt += 1;
        }
    }
    let n_in = if n_cnt > 0 { n_sum / n_cnt as f64 } else { n0 };
    let radius = radius_from_count::<D>(count, n_in);
    let mut acc = [[0.0f64; 5]; 2];
    let mut cnt = [0usize; 2];
    let mut misplaced = 0;
    let half_box = 0.5 * dom.length().min();
    for i in 0..p.len() {
        if p.kind[i] != Kind::Fluid {
            continue;
        }
        let d = dist[i];
        let side = if d < radius - h {
            Some(0)
        } else if d > radius + h && d < half_box {
            Some(1)
        } else {
            None
        };
        if let Some(s) = side {
            acc[s][0] += pr.mechanical(i);
            acc[s][1] += pr.eos[i];
            acc[s][2] += pr.sph_virial[i];
            acc[s][3] += pr.pairwise_virial[i];
            acc[s][4] += p.n[i] / n0;
            cnt[s] += 1;
        }
        if (p.phase[i] == NONWETTING && d > radius + h) || (p.phase[i] == WETTING && d < radius - h)
        {
            misplaced += 1;
        }
    }
    if cnt[0] == 0 || cnt[1] == 0 {
        return Err(CalibrateError::Evaluation(format!(
            "no bulk region: {} particles inside R − h and {} outside R + h (R = {radius:.3e} m, h = {h:.3e} m)",
            cnt[0], cnt[1]
        )));
    }
    let mean = |s: usize, k: usize| acc[s][k] / cnt[s] as f64;
    Ok(PressureJump {
        radius,
        dp_mechanical: mean(0, 0) - mean(1, 0),
        dp_eos: mean(0, 1) - mean(1, 1),
        dp_sph_virial: mean(0, 2) - mean(1, 2),
        p_in: mean(0, 0),
        p_out: mean(1, 0),
        virial_in: mean(0, 3),
        virial_out: mean(1, 3),
        n_in: mean(0, 4),
        n_out: mean(1, 4),
        inner_count: cnt[0],
        outer_count: cnt[1],
        misplaced,
        interface_width_h: interface_width(&dist, &p.phase, &p.kind, NONWETTING, radius, h, cfg.dx)
            / h,
    })
}

fn radius_from_count<const D: usize>(count: usize, n: f64) -> f64 {
    let v = count as f64 / n;
    match D {
        2 => (v / std::f64::consts::PI).sqrt(),
        3 => (3.0 * v / (4.0 * std::f64::consts::PI)).cbrt(),
        _ => 0.5 * v,
    }
}

/// 10–90 % width (m) of the fraction of `drop_phase` particles in radial bins of Δx/2
/// around R: `dist` holds every particle's distance from the drop centre. The width runs
/// from the outermost bin still ≥ 90 % drop phase to the innermost bin already ≤ 10 %
/// (0 when the profile drops from above 90 % to below 10 % within one bin).
pub fn interface_width(
    dist: &[f64],
    phase: &[u8],
    kind: &[Kind],
    drop_phase: u8,
    radius: f64,
    h: f64,
    dx: f64,
) -> f64 {
    let bin = 0.5 * dx;
    let lo = radius - 2.0 * h;
    let nb = ((4.0 * h) / bin).ceil() as usize;
    let mut tot = vec![0usize; nb];
    let mut nw = vec![0usize; nb];
    for i in 0..dist.len() {
        if kind[i] != Kind::Fluid || dist[i] < lo {
            continue;
        }
        let b = ((dist[i] - lo) / bin) as usize;
        if b < nb {
            tot[b] += 1;
            if phase[i] == drop_phase {
                nw[b] += 1;
            }
        }
    }
    let frac: Vec<Option<f64>> = tot
        .iter()
        .zip(&nw)
        .map(|(&t, &n)| (t > 0).then(|| n as f64 / t as f64))
        .collect();
    // Outermost bin still above 0.9 and innermost bin already below 0.1.
    let r_at = |b: usize| lo + (b as f64 + 0.5) * bin;
    let inner = frac
        .iter()
        .rposition(|f| f.is_some_and(|f| f >= 0.9))
        .map(r_at);
    let outer = frac
        .iter()
        .position(|f| f.is_some_and(|f| f <= 0.1))
        .map(r_at);
    match (inner, outer) {
        (Some(a), Some(b)) if b > a => b - a,
        _ => 0.0,
    }
}

/// How long to relax and how to average.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RelaxOptions {
    /// Total steps.
    pub steps: u64,
    /// Average the pressure jump over samples from this step on.
    pub average_from: u64,
    /// Sample every this many steps.
    pub sample_every: u64,
}

impl RelaxOptions {
    /// `steps` steps, averaging over the second half, 20 samples.
    pub fn new(steps: u64) -> Self {
        Self {
            steps,
            average_from: steps / 2,
            sample_every: (steps / 40).max(1),
        }
    }

    fn validate(&self) -> Result<(), CalibrateError> {
        if self.steps == 0 || self.sample_every == 0 || self.average_from >= self.steps {
            return Err(CalibrateError::Option {
                name: "relax",
                value: format!("{self:?}"),
                expected: "steps > 0, sample_every > 0 and average_from < steps",
            });
        }
        Ok(())
    }
}

/// One sample of a run's history.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Sample {
    /// Step.
    pub step: u64,
    /// Time (s).
    pub time: f64,
    /// max_i μ_i |v_i| / σ.
    pub capillary_number: f64,
}

/// Result of one relaxed static drop.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StaticDropRun {
    /// The scene.
    pub spec: StaticDropSpec,
    /// Dimension.
    pub dim: usize,
    /// Pressure jump averaged over the samples from `average_from` on.
    pub jump: PressureJump,
    /// Standard deviation of the sampled mechanical jump (Pa).
    pub dp_std: f64,
    /// Spurious-current history.
    pub history: Vec<Sample>,
    /// Largest Ca over the averaging window.
    pub ca_max_relaxed: f64,
    /// Largest Ca over the first half of the averaging window.
    pub ca_max_early: f64,
    /// Largest Ca over the second half of the averaging window (not growing: ≤ early).
    pub ca_max_late: f64,
    /// Particles.
    pub particles: usize,
    /// Steps taken.
    pub steps: u64,
    /// Wall-clock time (s).
    pub wall_seconds: f64,
}

/// max_i μ_i |v_i| / σ over the fluid particles.
pub fn capillary_number<const D: usize>(solver: &Solver<D>, sigma: f64) -> f64 {
    let p = solver.particles();
    let phases = solver.config().phases.phases();
    (0..p.len())
        .filter(|&i| p.kind[i] == Kind::Fluid)
        .map(|i| phases[p.phase[i] as usize].viscosity() * p.vel[i].norm())
        .fold(0.0, f64::max)
        / sigma
}

/// Relax a built solver and average the pressure jump (shared by the drop harnesses).
pub fn relax_and_average<const D: usize>(
    solver: &mut Solver<D>,
    sigma: f64,
    opts: &RelaxOptions,
) -> Result<(PressureJump, f64, Vec<Sample>), CalibrateError> {
    opts.validate()?;
    let mut history = Vec::new();
    let mut jumps: Vec<PressureJump> = Vec::new();
    for k in 1..=opts.steps {
        solver.step()?;
        if k % opts.sample_every == 0 {
            history.push(Sample {
                step: k,
                time: solver.time(),
                capillary_number: capillary_number(solver, sigma),
            });
            if k >= opts.average_from {
                jumps.push(pressure_jump(solver)?);
            }
        }
    }
    if jumps.is_empty() {
        jumps.push(pressure_jump(solver)?);
    }
    let m = jumps.len() as f64;
    let mut avg = jumps[jumps.len() - 1];
    avg.radius = jumps.iter().map(|j| j.radius).sum::<f64>() / m;
    avg.dp_mechanical = jumps.iter().map(|j| j.dp_mechanical).sum::<f64>() / m;
    avg.dp_eos = jumps.iter().map(|j| j.dp_eos).sum::<f64>() / m;
    avg.dp_sph_virial = jumps.iter().map(|j| j.dp_sph_virial).sum::<f64>() / m;
    avg.p_in = jumps.iter().map(|j| j.p_in).sum::<f64>() / m;
    avg.p_out = jumps.iter().map(|j| j.p_out).sum::<f64>() / m;
    avg.virial_in = jumps.iter().map(|j| j.virial_in).sum::<f64>() / m;
    avg.virial_out = jumps.iter().map(|j| j.virial_out).sum::<f64>() / m;
    avg.n_in = jumps.iter().map(|j| j.n_in).sum::<f64>() / m;
    avg.n_out = jumps.iter().map(|j| j.n_out).sum::<f64>() / m;
    avg.interface_width_h = jumps.iter().map(|j| j.interface_width_h).sum::<f64>() / m;
    avg.misplaced = jumps.iter().map(|j| j.misplaced).max().unwrap_or(0);
    let std = (jumps
        .iter()
        .map(|j| (j.dp_mechanical - avg.dp_mechanical).powi(2))
        .sum::<f64>()
        / m)
        .sqrt();
    Ok((avg, std, history))
}

/// Build, relax and evaluate one static drop.
pub fn run_static_drop<const D: usize>(
    spec: &StaticDropSpec,
    opts: &RelaxOptions,
) -> Result<StaticDropRun, CalibrateError> {
    let t0 = Instant::now();
    let mut solver = build_static_drop::<D>(spec)?;
    let (jump, dp_std, history) = relax_and_average(&mut solver, spec.params.sigma, opts)?;
    let window: Vec<&Sample> = history
        .iter()
        .filter(|s| s.step >= opts.average_from)
        .collect();
    let half = window.len() / 2;
    let maxca = |s: &[&Sample]| s.iter().map(|s| s.capillary_number).fold(0.0, f64::max);
    Ok(StaticDropRun {
        spec: *spec,
        dim: D,
        jump,
        dp_std,
        ca_max_relaxed: maxca(&window),
        ca_max_early: maxca(&window[..half]),
        ca_max_late: maxca(&window[half..]),
        history,
        particles: solver.particles().len(),
        steps: solver.step_count(),
        wall_seconds: t0.elapsed().as_secs_f64(),
    })
}

/// Laplace fit of several relaxed drops: ΔP = a + b/R with b = (D − 1) σ_measured.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LaplaceFit {
    /// σ_measured = b/(D − 1) (N/m).
    pub sigma_measured: f64,
    /// Intercept a (Pa).
    pub intercept: f64,
    /// Intercept relative to the largest jump, a/max ΔP.
    pub intercept_relative: f64,
    /// R² of the fit.
    pub r_squared: f64,
    /// The line.
    pub line: LineFit,
}

/// Which pressure the Laplace fit uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum JumpPressure {
    /// EOS pressure plus pair-wise virial (DESIGN §2): the default.
    #[default]
    Mechanical,
    /// EOS pressure alone (equal to the mechanical jump when s_nn = s_ww and the bulk
    /// structures on both sides are the same).
    Eos,
}

/// Fit ΔP_mech against 1/R over the runs (at least two radii).
pub fn laplace_fit(runs: &[StaticDropRun]) -> Result<LaplaceFit, CalibrateError> {
    laplace_fit_with(runs, JumpPressure::Mechanical)
}

/// Fit the chosen pressure jump against 1/R over the runs (at least two radii).
pub fn laplace_fit_with(
    runs: &[StaticDropRun],
    pressure: JumpPressure,
) -> Result<LaplaceFit, CalibrateError> {
    let dim = runs.first().map_or(2, |r| r.dim);
    let x: Vec<f64> = runs.iter().map(|r| 1.0 / r.jump.radius).collect();
    let y: Vec<f64> = runs
        .iter()
        .map(|r| match pressure {
            JumpPressure::Mechanical => r.jump.dp_mechanical,
            JumpPressure::Eos => r.jump.dp_eos,
        })
        .collect();
    let line = fit_line(&x, &y)?;
    let dpmax = y.iter().map(|v| v.abs()).fold(0.0, f64::max);
    Ok(LaplaceFit {
        sigma_measured: line.slope / (dim as f64 - 1.0),
        intercept: line.intercept,
        intercept_relative: line.intercept / dpmax,
        r_squared: line.r_squared,
        line,
    })
}
