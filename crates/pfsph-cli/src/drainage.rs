//! Drainage: a non-wetting fluid injected at a constant rate into a wetting-saturated porous
//! medium (Lenormand, Touboul & Zarcone 1988; Zhang et al. 2011; Bandara et al. 2013).
//!
//! The monitor watches a run with a `[drainage]` section: every few steps it checks for
//! breakthrough (an invading-phase fluid particle beyond the end of the porous region) and
//! for the injected pore volume; at the analysis times it rasterises the porous region at Δx
//! and runs pfsph-analysis on the pattern (saturation and its profile, fractal dimensions,
//! trapped clusters, front, fingers, regime), writing one row a time to `drainage.csv`; the
//! run stops at breakthrough plus a margin (a fraction of the breakthrough time) or at a set
//! injected pore volume. The summary states the capillary number and viscosity ratio
//! requested and measured: Ca = μ_n v/σ with v the mean pore velocity of the invading fluid
//! measured from the growth of its volume inside the medium, M = μ_n/μ_w.

use crate::inflow::FlowInfo;
use anyhow::{Context, Result};
use pfsph_analysis::observables::{BREAKUP_PARTICLE_CAPILLARY, BREAKUP_PARTICLE_WEBER};
use pfsph_analysis::raster::{
    Kind as AKind, ParticleData, Phase as APhase, RasterOptions, rasterise_particles,
};
use pfsph_analysis::{AnalysisOptions, AnalysisReport, FlowDirection, LabelledGrid, analyze};
use pfsph_core::particles::Kind;
use pfsph_core::solver::Solver;
use pfsph_io::output::{Column, CsvSeries};
use pfsph_io::scene::DrainageSpec;
use serde::Serialize;
use std::path::{Path, PathBuf};

/// The analysis at breakthrough, kept beside the checkpoint so that a run resumed after
/// breakthrough reports it (the checkpoint holds numbers only).
pub const AT_BREAKTHROUGH: &str = "at_breakthrough.json";

/// Weber number ρ v² ℓ/σ: the dynamic pressure of a flow at speed v over the capillary
/// pressure of a droplet of size ℓ (∞ without interfacial tension).
pub fn weber(rho: f64, v: f64, length: f64, sigma: f64) -> f64 {
    rho * v * v * length / sigma
}

/// The set-up's warning when the particle Weber number ρ v² Δx/σ of the injection (v the
/// mean pore velocity) exceeds [`BREAKUP_PARTICLE_WEBER`]: a droplet is stable against
/// inertial breakup below a critical Weber number of order 1 to 10 (Hinze 1955), so above
/// the low end of it the smallest droplet the flow can make may be below Δx, where the pair
/// forces hold no interface. Measured
/// on the quick micromodel (docs/validation.md, "The experiment's protocol"): the share of
/// the invader in one- and two-particle fragments is 0–1.0 % at We_Δx ≤ 0.125, 1.2–3.1 % at
/// 1.25 and 4.7–6.5 % at 12.5.
pub fn breakup_warning(rho: f64, v: f64, dx: f64, sigma: f64) -> Option<String> {
    let we = weber(rho, v, dx, sigma);
    (sigma > 0.0 && we > BREAKUP_PARTICLE_WEBER).then(|| {
        format!(
            "warning: the particle Weber number ρv²Δx/σ of the injection is {we:.3} (> {BREAKUP_PARTICLE_WEBER}) at the pore velocity {v:.4e} m/s: the flow can tear droplets smaller than the particle spacing Δx = {dx:e} m off the invader, which no interface holds together, so the pattern may not be resolved (lower the rate or the density, or refine Δx; the drainage analysis counts them in `fragments`)"
        )
    })
}

/// Particle capillary number μ v Δx/(σ w): the viscous stress μ v/w of a flow at speed v
/// through a throat of width w over the capillary pressure σ/Δx of a particle-sized droplet
/// (∞ without interfacial tension).
pub fn particle_capillary(mu: f64, v: f64, dx: f64, w: f64, sigma: f64) -> f64 {
    mu * v * dx / (sigma * w)
}

/// The set-up's warning when the particle capillary number μ_max v Δx/(σ w) of the
/// injection (μ_max the larger viscosity, v the mean pore velocity, w the narrowest throat)
/// exceeds [`BREAKUP_PARTICLE_CAPILLARY`]: a sheared drop breaks above a critical capillary
/// number of order 1 (Grace 1982), so above it the viscous stress can tear droplets below
/// Δx off the invader whatever the inertia. Measured on the full micromodel
/// (docs/validation.md): at Ca_Δx 3.6 the same 4.6–4.7 % of the invader in one- and
/// two-particle fragments at We_Δx 0.085 and 0.5.
pub fn viscous_breakup_warning(mu: f64, v: f64, dx: f64, w: f64, sigma: f64) -> Option<String> {
    let ca = particle_capillary(mu, v, dx, w, sigma);
    (sigma > 0.0 && w > 0.0 && ca > BREAKUP_PARTICLE_CAPILLARY).then(|| {
        format!(
            "warning: the particle capillary number μvΔx/(σw) of the injection is {ca:.3} (> {BREAKUP_PARTICLE_CAPILLARY}) with the larger viscosity μ = {mu:e} Pa s, the pore velocity {v:.4e} m/s and the narrowest throat w = {w:e} m: the viscous stress can tear droplets smaller than the particle spacing Δx = {dx:e} m off the invader, which no interface holds together, so the pattern may not be resolved (lower the rate or the viscosities, or refine Δx; the drainage analysis counts them in `fragments`)"
        )
    })
}

/// Why a drainage run stopped early.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum DrainageStop {
    /// Breakthrough plus the margin.
    Breakthrough,
    /// The injected pore volume reached its bound.
    PoreVolumes,
}

/// What `summary.json` reports of a drainage run.
#[derive(Debug, Clone, Serialize)]
pub struct DrainageSummary {
    /// Requested capillary number (μ_n v/σ).
    pub ca_requested: f64,
    /// Measured capillary number: μ_n v_measured/σ.
    pub ca_measured: f64,
    /// Viscosity ratio μ_n/μ_w (invading over resident).
    pub m: f64,
    /// Mean pore velocity measured from the invading volume (m/s).
    pub pore_velocity_measured: f64,
    /// How v was measured.
    pub velocity_method: &'static str,
    /// Breakthrough time (s), if reached.
    pub breakthrough_time: Option<f64>,
    /// Analysis at breakthrough.
    pub at_breakthrough: Option<AnalysisReport>,
    /// Analysis at the end of the run.
    pub at_end: Option<AnalysisReport>,
    /// Injected pore volumes at the end.
    pub injected_pore_volumes: f64,
    /// Why the run stopped (None: it reached time.end).
    pub stopped_by: Option<DrainageStop>,
    /// Reynolds number ρ v w/μ_min on the narrowest throat w.
    pub reynolds: f64,
    /// Weber number ρ v² w/σ on the narrowest throat (dynamic over capillary pressure).
    pub weber: f64,
    /// Particle Weber number ρ v² Δx/σ: above [`BREAKUP_PARTICLE_WEBER`] the flow can tear
    /// droplets of one or two particles off the invader, below the resolution of the
    /// interface (the `fragments` of the analysis count them; docs/validation.md).
    pub weber_particle: f64,
    /// Particle capillary number μ_max v Δx/(σ w) on the narrowest throat w: above
    /// [`BREAKUP_PARTICLE_CAPILLARY`] the viscous stress can tear droplets of one or two
    /// particles off the invader (the `fragments` of the analysis count them).
    pub capillary_particle: f64,
}

/// See the module documentation.
pub struct DrainageMonitor<const D: usize> {
    spec: DrainageSpec,
    flow: FlowInfo<D>,
    porous: (f64, f64),
    y_range: (f64, f64),
    sigma: f64,
    mu_n: f64,
    mu_w: f64,
    rho_min: f64,
    throat: f64,
    pore_volume: f64,
    particle_volume: f64,
    invading0: usize,
    out: PathBuf,
    breakthrough: Option<f64>,
    at_breakthrough: Option<AnalysisReport>,
    last: Option<AnalysisReport>,
    last_grid: Option<LabelledGrid>,
    next_analysis: f64,
    every: f64,
    series: CsvSeries,
    stop: Option<DrainageStop>,
    volume_at_breakthrough: f64,
}

fn columns() -> Vec<Column> {
    vec![
        Column::new("time", "s"),
        Column::new("saturation", "1"),
        Column::new("swept_saturation", "1"),
        Column::new("front_mean", "m"),
        Column::new("front_leading", "m"),
        Column::new("front_width", "m"),
        Column::new("fractal_dimension", "1"),
        Column::new("trapped_fraction", "1"),
        Column::new("fingers", "1"),
        Column::new("injected_pore_volumes", "1"),
    ]
}

impl<const D: usize> DrainageMonitor<D> {
    /// A monitor for `solver` (the initial state, or the state a resumed run restarts from),
    /// writing `drainage.csv` into `out`. `invading0` is [`initial_invading`] of the run's
    /// initial state (not of a resumed state: the invaded volume counts from t = 0).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        spec: DrainageSpec,
        flow: FlowInfo<D>,
        solver: &Solver<D>,
        invading0: usize,
        sigma: f64,
        throat: f64,
        out: &Path,
        resume: bool,
        end: f64,
    ) -> Result<Self> {
        let cfg = solver.config();
        let porous = flow.porous_range();
        let y_range = (flow.inlet.min[1], flow.inlet.max[1]);
        let phases = cfg.phases.phases();
        let mu_n = phases[flow.injected_phase as usize].viscosity();
        let mu_w = phases[flow.resident_phase as usize].viscosity();
        let rho_min = phases
            .iter()
            .filter_map(|p| p.eos().map(|e| e.rest_density()))
            .fold(f64::INFINITY, f64::min);
        let pore_volume = flow.pore_volume();
        let particle_volume = 1.0 / solver.rest_number_density();
        let every = spec.analysis_every.unwrap_or(end / 40.0);
        let path = out.join("drainage.csv");
        let series = if resume {
            CsvSeries::resume(&path, &columns(), solver.time())?
        } else {
            CsvSeries::create(&path, &columns())?
        };
        Ok(Self {
            spec,
            flow,
            porous,
            y_range,
            sigma,
            mu_n,
            mu_w,
            rho_min,
            throat,
            pore_volume,
            particle_volume,
            invading0,
            out: out.to_path_buf(),
            breakthrough: None,
            at_breakthrough: None,
            last: None,
            last_grid: None,
            next_analysis: solver.time() + every,
            every,
            series,
            stop: None,
            volume_at_breakthrough: 0.0,
        })
    }

    /// Weber number ρ v²ℓ/σ at the requested pore velocity on the length ℓ (∞ without σ).
    fn weber(&self, length: f64) -> f64 {
        weber(self.rho_min, self.flow.pore_velocity, length, self.sigma)
    }

    /// Invading volume that entered the domain (m^D): invading fluid particles downstream of
    /// the inlet times the particle volume 1/n₀.
    fn invaded_volume(&self, solver: &Solver<D>) -> f64 {
        (count_invading(solver, self.flow.injected_phase, self.flow.inlet.position) as f64
            - self.invading0 as f64)
            .max(0.0)
            * self.particle_volume
    }

    /// State kept in checkpoints: breakthrough time (NaN if none), invaded volume then, time
    /// of the next analysis.
    pub fn state(&self) -> Vec<f64> {
        vec![
            self.breakthrough.unwrap_or(f64::NAN),
            self.volume_at_breakthrough,
            self.next_analysis,
        ]
    }

    /// Restore [`DrainageMonitor::state`] (an empty slice leaves the fresh state) and, past
    /// breakthrough, the analysis then from [`AT_BREAKTHROUGH`] in the output folder.
    pub fn restore(&mut self, state: &[f64]) -> Result<()> {
        if let [tb, v, next] = *state {
            self.breakthrough = tb.is_finite().then_some(tb);
            self.volume_at_breakthrough = v;
            self.next_analysis = next;
            if let Some(tb) = self.breakthrough {
                let path = self.out.join(AT_BREAKTHROUGH);
                let text = std::fs::read_to_string(&path).with_context(|| {
                    format!(
                        "the checkpoint is past breakthrough (t = {tb:e} s) but its analysis {} cannot be read",
                        path.display()
                    )
                })?;
                self.at_breakthrough = Some(
                    serde_json::from_str(&text)
                        .with_context(|| format!("malformed {}", path.display()))?,
                );
            }
        }
        Ok(())
    }

    /// The time of the next analysis (s), for the driver to land a step on.
    pub fn next_analysis(&self) -> f64 {
        self.next_analysis
    }

    /// Called after every step; returns a stop reason once the run should end.
    pub fn after_step(&mut self, solver: &Solver<D>) -> Result<Option<DrainageStop>> {
        let t = solver.time();
        if t >= self.next_analysis * (1.0 - 1e-12) {
            self.analyse(solver)?;
            self.next_analysis += self.every;
        }
        if self.breakthrough.is_none() && solver.step_count().is_multiple_of(10) {
            let p = solver.particles();
            let end = self.porous.1;
            let through = (0..p.len()).any(|i| {
                p.kind[i] == Kind::Fluid
                    && p.phase[i] == self.flow.injected_phase
                    && p.pos[i][0] >= end
            });
            if through {
                self.breakthrough = Some(t);
                self.volume_at_breakthrough = self.invaded_volume(solver);
                self.analyse(solver)?;
                if let Some(r) = &self.last {
                    let text = serde_json::to_string_pretty(r)?;
                    pfsph_io::output::write_atomically(&self.out.join(AT_BREAKTHROUGH), |w| {
                        w.write_all(text.as_bytes())
                    })
                    .with_context(|| format!("writing {AT_BREAKTHROUGH}"))?;
                }
                self.at_breakthrough = self.last.clone();
            }
        }
        if self.stop.is_none() {
            if let Some(tb) = self.breakthrough
                && t >= tb * (1.0 + self.spec.margin)
            {
                self.stop = Some(DrainageStop::Breakthrough);
            }
            if self.invaded_volume(solver) >= self.spec.max_pore_volumes * self.pore_volume {
                self.stop = Some(DrainageStop::PoreVolumes);
            }
        }
        Ok(self.stop)
    }

    /// The porous region's pattern, rasterised at Δx.
    pub fn grid(&self, solver: &Solver<D>) -> Result<LabelledGrid> {
        let cfg = solver.config();
        let dx = cfg.dx;
        let p = solver.particles();
        let (x0, x1) = self.porous;
        let (y0, y1) = self.y_range;
        let (mut pos, mut phase, mut kind) = (Vec::new(), Vec::new(), Vec::new());
        for i in 0..p.len() {
            let x = p.pos[i];
            if p.kind[i] == Kind::Buffer || x[0] < x0 - cfg.h || x[0] > x1 + cfg.h {
                continue;
            }
            pos.push([x[0], x[1]]);
            phase.push(if p.phase[i] == self.flow.injected_phase {
                APhase::Invading
            } else {
                APhase::Defending
            });
            kind.push(if p.kind[i] == Kind::Solid {
                AKind::Solid
            } else {
                AKind::Fluid
            });
        }
        let data = ParticleData::new(&pos, &phase, &kind)?;
        let nx = ((x1 - x0) / dx).round().max(1.0) as usize;
        let ny = ((y1 - y0) / dx).round().max(1.0) as usize;
        let opts = RasterOptions {
            cell_size: Some(dx),
            origin: Some([x0, y0]),
            size: Some([nx, ny]),
            flow: FlowDirection::PlusX,
            ..RasterOptions::default()
        };
        Ok(rasterise_particles(&data, &opts)?)
    }

    fn analyse(&mut self, solver: &Solver<D>) -> Result<()> {
        let grid = self.grid(solver)?;
        let t = solver.time();
        let pv = self.invaded_volume(solver) / self.pore_volume;
        match analyze(&grid, &AnalysisOptions::default()) {
            Ok(r) => {
                self.series.append(&[
                    t,
                    r.saturation,
                    r.swept_saturation,
                    r.front.mean_position,
                    r.front.leading_position,
                    r.front_width,
                    r.fractal_dimension.unwrap_or(f64::NAN),
                    r.trapped_fraction,
                    r.fingers as f64,
                    pv,
                ])?;
                self.last = Some(r);
            }
            // Early on there may be nothing to analyse yet.
            Err(_) => {
                self.series
                    .append(&[t, 0.0, 0.0, 0.0, 0.0, 0.0, f64::NAN, 0.0, 0.0, pv])?;
            }
        }
        self.last_grid = Some(grid);
        Ok(())
    }

    /// Final analysis, `pattern.png`, and the summary.
    pub fn finish(&mut self, solver: &Solver<D>, out: &Path) -> Result<DrainageSummary> {
        self.analyse(solver)?;
        if let Some(g) = &self.last_grid {
            pfsph_analysis::raster::write_png(g, out.join("pattern.png"))
                .context("writing pattern.png")?;
        }
        let (t_ref, vol) = match self.breakthrough {
            Some(tb) => (tb, self.volume_at_breakthrough),
            None => (solver.time(), self.invaded_volume(solver)),
        };
        let area = self.flow.cross_section();
        let v = if t_ref > 0.0 {
            vol / (t_ref * self.flow.porosity * area)
        } else {
            0.0
        };
        let mu_min = self.mu_n.min(self.mu_w);
        Ok(DrainageSummary {
            ca_requested: self.mu_n * self.flow.pore_velocity / self.sigma,
            ca_measured: self.mu_n * v / self.sigma,
            m: self.mu_n / self.mu_w,
            pore_velocity_measured: v,
            velocity_method: "invading volume downstream of the inlet plane (particles × 1/n0) at breakthrough, over φ × inlet width × breakthrough time",
            breakthrough_time: self.breakthrough,
            at_breakthrough: self.at_breakthrough.clone(),
            at_end: self.last.clone(),
            injected_pore_volumes: self.invaded_volume(solver) / self.pore_volume,
            stopped_by: self.stop,
            reynolds: self.rho_min * self.flow.pore_velocity * self.throat / mu_min,
            weber: self.weber(self.throat),
            weber_particle: self.weber(solver.config().dx),
            capillary_particle: particle_capillary(
                self.mu_n.max(self.mu_w),
                self.flow.pore_velocity,
                solver.config().dx,
                self.throat,
                self.sigma,
            ),
        })
    }
}

/// Invading fluid particles downstream of the inlet plane of `flow` in `solver`'s state: of
/// the initial state, the origin the invaded volume counts from.
pub fn initial_invading<const D: usize>(solver: &Solver<D>, flow: &FlowInfo<D>) -> usize {
    count_invading(solver, flow.injected_phase, flow.inlet.position)
}

/// Invading fluid particles downstream of the inlet plane.
fn count_invading<const D: usize>(solver: &Solver<D>, phase: u8, x_inlet: f64) -> usize {
    let p = solver.particles();
    (0..p.len())
        .filter(|&i| p.kind[i] == Kind::Fluid && p.phase[i] == phase && p.pos[i][0] >= x_inlet)
        .count()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The quick tier's Ca = 1 point of the fixed-fluid sweep: water-like density, σ = 0.02
    /// N/m, Δx = 5 µm and v = √50 m/s give We_Δx = 12.5 and the warning; at 1 m/s (0.25) none,
    /// nor without interfacial tension.
    #[test]
    fn the_breakup_warning_names_the_particle_weber_number() {
        let v = 50f64.sqrt();
        assert!((weber(1000.0, v, 5e-6, 0.02) - 12.5).abs() < 1e-12);
        assert_eq!(
            breakup_warning(1000.0, v, 5e-6, 0.02).unwrap(),
            "warning: the particle Weber number ρv²Δx/σ of the injection is 12.500 (> 1) at the pore velocity 7.0711e0 m/s: the flow can tear droplets smaller than the particle spacing Δx = 5e-6 m off the invader, which no interface holds together, so the pattern may not be resolved (lower the rate or the density, or refine Δx; the drainage analysis counts them in `fragments`)"
        );
        assert_eq!(breakup_warning(1000.0, 1.0, 5e-6, 0.02), None);
        assert_eq!(breakup_warning(1000.0, v, 5e-6, 0.0), None);
    }

    /// A resident fluid of 10 mPa s at v = 20 m/s with σ = 0.02 N/m (Ca_w = 10, as in the
    /// full micromodel's M = 0.1, Ca = 1 points) through a 13.7 µm throat at Δx = 5 µm:
    /// Ca_Δx = 10 × 5/13.7 = 3.65 and the warning; at a tenth of the speed (0.365) none, nor
    /// without interfacial tension or a throat.
    #[test]
    fn the_viscous_breakup_warning_names_the_particle_capillary_number() {
        let ca = particle_capillary(1e-2, 20.0, 5e-6, 13.7e-6, 0.02);
        assert!((ca - 10.0 * 5.0 / 13.7).abs() < 1e-12, "{ca}");
        assert_eq!(
            viscous_breakup_warning(1e-2, 20.0, 5e-6, 13.7e-6, 0.02).unwrap(),
            "warning: the particle capillary number μvΔx/(σw) of the injection is 3.650 (> 1) with the larger viscosity μ = 1e-2 Pa s, the pore velocity 2.0000e1 m/s and the narrowest throat w = 1.37e-5 m: the viscous stress can tear droplets smaller than the particle spacing Δx = 5e-6 m off the invader, which no interface holds together, so the pattern may not be resolved (lower the rate or the viscosities, or refine Δx; the drainage analysis counts them in `fragments`)"
        );
        assert_eq!(
            viscous_breakup_warning(1e-2, 2.0, 5e-6, 13.7e-6, 0.02),
            None
        );
        assert_eq!(
            viscous_breakup_warning(1e-2, 20.0, 5e-6, 13.7e-6, 0.0),
            None
        );
        assert_eq!(viscous_breakup_warning(1e-2, 20.0, 5e-6, 0.0, 0.02), None);
    }
}
