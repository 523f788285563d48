//! From a validated scene to a ready solver: particles (box lattice or sampled medium, walls,
//! fluid regions), phases with their equations of state, the speed of sound, time-step and
//! guard settings, boundary hooks and analytical checks.

use crate::checks::{Check, build_checks};
use crate::hooks::SceneHooks;
use pfsph_core::prelude::*;
use pfsph_core::sound_speed::SoundSpeedConstraint;
use pfsph_geometry::{BoxLattice, Face, Medium, SampleOptions, SurfaceRule, sample, sample_box};
use pfsph_io::scene::{LoadedScene, SceneError, face_axis};
use serde::Serialize;
use std::path::Path;
use std::sync::Arc;
use thiserror::Error;

/// Why a scene could not be set up.
#[derive(Debug, Error)]
pub enum SetupError {
    /// The scene is invalid (including checks that need the built geometry).
    #[error(transparent)]
    Scene(#[from] SceneError),
    /// The geometry could not be built or sampled.
    #[error("{file}: key `{key}`: {error}")]
    Geometry {
        /// Scene file.
        file: String,
        /// Key path.
        key: String,
        /// Geometry error (part of the message, not a separate source).
        error: Box<pfsph_geometry::GeometryError>,
    },
    /// The solver refused the configuration.
    #[error("{file}: {context}: {error}")]
    Core {
        /// Scene file.
        file: String,
        /// What was being set up.
        context: String,
        /// Core error (part of the message, not a separate source).
        error: Box<CoreError>,
    },
}

/// Damped relaxation steps before t = 0 in scenes with a porous medium (sampling moves
/// particles off the lattice near curved walls; see `pfsph_core::solver::Solver::relax`).
pub const DEFAULT_MEDIUM_RELAXATION: u64 = 30;

/// Walls extend this many h beyond the inlet and the outlet: active buffer h, support layer h
/// and h of wall beyond (pfsph-bc).
const INFLOW_WALL_EXTENSION: f64 = 3.0;

/// Background pressure of scenes with open boundaries, in units of ρc².
const OPEN_BOUNDARY_BACKGROUND: f64 = 0.05;

/// The surface-tension term of the speed of sound uses L = h/3, i.e. c² ≥ 3σ/(ρhδ).
const SURFACE_LENGTH_OVER_H_INV: f64 = 3.0;

/// Particle counts by kind.
#[derive(Debug, Clone, Copy, Serialize, PartialEq, Eq)]
pub struct Counts {
    /// Free fluid particles.
    pub fluid: usize,
    /// Solid particles.
    pub solid: usize,
    /// Buffer (inlet/outlet) particles.
    pub buffer: usize,
}

impl Counts {
    /// Counts of a particle set.
    pub fn of<const D: usize>(p: &Particles<D>) -> Self {
        let (fluid, solid, buffer) = p.count_by_kind();
        Self {
            fluid,
            solid,
            buffer,
        }
    }

    /// Total.
    pub fn total(&self) -> usize {
        self.fluid + self.solid + self.buffer
    }
}

/// A phase as set up.
#[derive(Debug, Clone, Serialize)]
pub struct PhaseInfo {
    /// Name.
    pub name: String,
    /// Rest density (kg/m³); null for the solid.
    pub density: Option<f64>,
    /// Viscosity (Pa·s); null for the solid.
    pub viscosity: Option<f64>,
    /// Speed of sound (m/s); null for the solid.
    pub sound_speed: Option<f64>,
    /// Particle mass (kg, or kg/m per unit depth in 2D).
    pub particle_mass: f64,
    /// Number of particles.
    pub particles: usize,
}

/// Derived quantities of a scene, reported by `pfsph check` and in `summary.json`.
#[derive(Debug, Clone, Serialize)]
pub struct SetupInfo {
    /// Scene name.
    pub scene: String,
    /// Dimension.
    pub dimension: usize,
    /// Particle spacing Δx (m).
    pub dx: f64,
    /// Support radius h (m).
    pub h: f64,
    /// Kernel.
    pub kernel: String,
    /// Particle counts.
    pub particles: Counts,
    /// Phases.
    pub phases: Vec<PhaseInfo>,
    /// Rest number density n₀ (m^-D).
    pub rest_number_density: f64,
    /// Speed of sound (m/s) of the fluids without an explicit one.
    pub sound_speed: f64,
    /// What set it.
    pub sound_speed_constraint: String,
    /// Velocity scale U used (m/s).
    pub velocity_scale: f64,
    /// Length scale L used (m).
    pub length_scale: f64,
    /// Initial Δt (s).
    pub dt_initial: f64,
    /// Which limit sets it.
    pub dt_limit: String,
    /// End time (s).
    pub end_time: f64,
    /// Expected number of steps at the initial Δt.
    pub expected_steps: u64,
    /// Pair-wise force strengths s_ij (N/m per unit depth in 2D), if any.
    pub pairwise: Option<Vec<Vec<f64>>>,
    /// Strength s_c of the phase-blind repulsive core on the fluid from every neighbour (N/m
    /// per unit depth in 2D); 0 without `interface.repulsive_core`.
    pub repulsive_core: f64,
    /// Narrowest throat of the medium (m), if known.
    pub throat_min: Option<f64>,
    /// Notes on what was derived or scaled.
    pub notes: Vec<String>,
}

/// A scene ready to run.
pub struct SceneSetup<const D: usize> {
    /// The solver, forces computed for the initial state.
    pub solver: Solver<D>,
    /// Boundary hooks.
    pub hooks: SceneHooks<D>,
    /// Analytical checks.
    pub checks: Vec<Box<dyn Check<D>>>,
    /// Derived quantities.
    pub info: SetupInfo,
    /// The flow boundaries, if the scene has an inlet.
    pub flow: Option<crate::inflow::FlowInfo<D>>,
}

fn invalid(file: &Path, key: &str, message: impl Into<String>) -> SetupError {
    SetupError::Scene(SceneError::Invalid {
        file: file.to_path_buf(),
        key: key.into(),
        message: message.into(),
    })
}

fn vec_of<const D: usize>(v: &[f64]) -> Vector<D> {
    Vector::<D>::from_fn(|a, _| v.get(a).copied().unwrap_or(0.0))
}

/// Signed distance to the closed faces of a box (positive inside).
struct BoxWalls<const D: usize> {
    lo: Vector<D>,
    hi: Vector<D>,
    walls: Vec<(usize, bool)>,
}

impl<const D: usize> SolidOracle<D> for BoxWalls<D> {
    fn signed_distance(&self, x: &Vector<D>) -> f64 {
        self.walls
            .iter()
            .map(|&(a, upper)| {
                if upper {
                    self.hi[a] - x[a]
                } else {
                    x[a] - self.lo[a]
                }
            })
            .fold(f64::INFINITY, f64::min)
    }
}

/// Signed distance to the solid of a medium (positive in the pore space).
struct MediumOracle {
    medium: Medium,
}

impl<const D: usize> SolidOracle<D> for MediumOracle {
    fn signed_distance(&self, x: &Vector<D>) -> f64 {
        self.medium.solid_sdf(pfsph_geometry::Vec2::new(x[0], x[1]))
    }
}

/// Build everything a run needs from a loaded scene.
pub fn setup<const D: usize>(loaded: &LoadedScene) -> Result<SceneSetup<D>, SetupError> {
    let s = &loaded.scene;
    let file = loaded.file.as_path();
    let fname = file.display().to_string();
    let core_err = |context: &str| {
        let fname = fname.clone();
        let context = context.to_string();
        move |error: CoreError| SetupError::Core {
            file: fname.clone(),
            context: context.clone(),
            error: Box::new(error),
        }
    };
    let dx = s.resolution.dx;
    let h = s.resolution.h_over_dx * dx;
    let kernel = KernelKind::from_name(&s.resolution.kernel).unwrap_or_default();
    let mut notes = Vec::new();

    // ---- Geometry: box or medium. ----
    let periodic_vec = s.domain.periodic.clone().unwrap_or_else(|| vec![false; D]);
    let mut periodic = [false; D];
    for a in 0..D {
        periodic[a] = periodic_vec.get(a).copied().unwrap_or(false);
    }
    let mut fluid_pos: Vec<Vector<D>> = Vec::new();
    let mut solid_pos: Vec<Vector<D>> = Vec::new();
    let (lo, hi, oracle): (Vector<D>, Vector<D>, Option<Arc<dyn SolidOracle<D>>>);
    let mut wall_faces: Vec<(usize, bool)> = Vec::new();
    let mut porosity = 1.0;
    let mut porous_x: Option<((f64, f64), f64)> = None;
    let mut throat_min: Option<f64> = None;
    if let Some(spec) = &s.geometry.medium {
        if D != 2 {
            return Err(invalid(
                file,
                "geometry.medium",
                "porous media are two-dimensional",
            ));
        }
        let medium = spec
            .build(&loaded.base_dir)
            .map_err(|error| SetupError::Geometry {
                file: fname.clone(),
                key: "geometry.medium".into(),
                error: Box::new(error),
            })?;
        if let Some(throats) = pfsph_geometry::measures::throats::circle_throats(&medium) {
            let min = throats
                .iter()
                .map(|t| t.width)
                .fold(f64::INFINITY, f64::min);
            if min.is_finite() {
                throat_min = Some(min);
            }
            if min.is_finite() && dx > min {
                return Err(invalid(
                    file,
                    "resolution.dx",
                    format!(
                        "Δx = {dx:.4e} m is larger than the narrowest throat ({min:.4e} m): no particle would fit through it"
                    ),
                ));
            }
        }
        let ext = if s.inflow.is_some() {
            INFLOW_WALL_EXTENSION * h
        } else {
            0.0
        };
        // `Nudge` keeps the unbiased particle count and compresses only the points closer than
        // dx/2 to the surface (up to +7 % number density on the Zhang preset, against +16 % and
        // a 33 % denser band of 2 dx with `Compress`); the relaxation smooths the rest.
        let rule = s.geometry.surface_rule.unwrap_or(SurfaceRule::Nudge);
        let opts = SampleOptions::new(dx, h)
            .with_wall_extension(ext, ext)
            .with_surface_rule(rule);
        let sampled = sample(&medium, &opts).map_err(|error| SetupError::Geometry {
            file: fname.clone(),
            key: "geometry.medium".into(),
            error: Box::new(error),
        })?;
        let dom = medium.domain();
        lo = vec_of::<D>(&[dom.x_min, dom.y_min]);
        hi = vec_of::<D>(&[dom.x_max, dom.y_max]);
        fluid_pos.extend(sampled.fluid.iter().map(|p| vec_of::<D>(p)));
        solid_pos.extend(sampled.solid.iter().map(|p| vec_of::<D>(p)));
        for n in medium.notes() {
            notes.push(n.clone());
        }
        if s.inflow.is_none() && !periodic[0] {
            // Without an inlet or a period along x, close both ends with walls of depth h.
            let ny = ((dom.y_max - dom.y_min) / dx).round() as i64;
            let layers = (h / dx).ceil() as i64;
            let nx = ((dom.x_max - dom.x_min) / dx).round() as i64;
            for j in -layers..ny + layers {
                let y = dom.y_min + (j as f64 + 0.5) * dx;
                let ey = (dom.y_min - y).max(y - dom.y_max).max(0.0);
                for k in 0..layers {
                    let ex = (k as f64 + 0.5) * dx;
                    if (ex * ex + ey * ey).sqrt() <= h * (1.0 + 1e-9) {
                        solid_pos.push(vec_of::<D>(&[dom.x_min - ex, y]));
                        solid_pos.push(vec_of::<D>(&[dom.x_min + nx as f64 * dx + ex, y]));
                    }
                }
            }
            notes.push(
                "no inlet and no period along x: both ends of the medium are closed by walls"
                    .into(),
            );
        }
        if periodic[0] {
            let cells = (dom.x_max - dom.x_min) / dx;
            if (cells - cells.round()).abs() > 1e-6 {
                return Err(invalid(
                    file,
                    "resolution.dx",
                    format!(
                        "a periodic medium must be a whole number of particle spacings long: {cells} spacings"
                    ),
                ));
            }
        }
        wall_faces.push((1, false));
        wall_faces.push((1, true));
        porosity = medium.porosity().porous_region;
        let region = medium.porous_region();
        let period = medium
            .circles()
            .map(|cs| {
                let mut xs: Vec<f64> = cs.iter().map(|c| c.centre()[0]).collect();
                xs.sort_by(f64::total_cmp);
                xs.windows(2)
                    .map(|w| w[1] - w[0])
                    .filter(|d| *d > 1e-9 * (region.x_max - region.x_min))
                    .fold(f64::INFINITY, f64::min)
            })
            .filter(|p| p.is_finite())
            .unwrap_or(0.0);
        porous_x = Some(((region.x_min, region.x_max), period));
        oracle = Some(Arc::new(MediumOracle { medium }));
    } else {
        let min = s.domain.min.as_deref().unwrap_or(&[]);
        let max = s.domain.max.as_deref().unwrap_or(&[]);
        let mut b = BoxLattice::<D>::new(
            std::array::from_fn(|a| min[a]),
            std::array::from_fn(|a| max[a]),
            dx,
            h,
        );
        for face in &s.geometry.walls {
            if let Some(f) = face_axis(face) {
                wall_faces.push(f);
            }
        }
        for a in 0..D {
            let lower = if wall_faces.contains(&(a, false)) {
                Face::Wall
            } else {
                Face::Open
            };
            let upper = if wall_faces.contains(&(a, true)) {
                Face::Wall
            } else {
                Face::Open
            };
            b = b.with_faces(a, lower, upper);
        }
        if s.inflow.is_some() {
            b = b.with_wall_extension(0, INFLOW_WALL_EXTENSION * h, INFLOW_WALL_EXTENSION * h);
        }
        let sampled = sample_box(&b).map_err(|error| SetupError::Geometry {
            file: fname.clone(),
            key: "resolution.dx".into(),
            error: Box::new(error),
        })?;
        // Check the lattice fits the periodic length exactly (otherwise the seam has a gap).
        for a in 0..D {
            if periodic[a] {
                let cells = (max[a] - min[a]) / dx;
                if (cells - cells.round()).abs() > 1e-6 {
                    return Err(invalid(
                        file,
                        &format!("domain.max[{a}]"),
                        format!(
                            "a periodic length must be a whole number of particle spacings: {:e} m / Δx = {cells}",
                            max[a] - min[a]
                        ),
                    ));
                }
            }
        }
        lo = vec_of::<D>(min);
        hi = vec_of::<D>(max);
        fluid_pos.extend(sampled.fluid.iter().map(|p| vec_of::<D>(p)));
        solid_pos.extend(sampled.solid.iter().map(|p| vec_of::<D>(p)));
        oracle = if wall_faces.is_empty() {
            None
        } else {
            Some(Arc::new(BoxWalls::<D> {
                lo,
                hi,
                walls: wall_faces.clone(),
            }))
        };
    }
    if fluid_pos.is_empty() {
        return Err(invalid(
            file,
            "resolution.dx",
            "no fluid particle fits in the domain",
        ));
    }
    let domain = Domain::<D>::new(lo, hi, periodic).map_err(core_err("domain"))?;

    // ---- Phases and the speed of sound. ----
    let nf = s.fluids.len();
    let mu0 = s.fluids[0].viscosity.unwrap_or(0.0);
    let viscosities: Vec<f64> = s
        .fluids
        .iter()
        .map(|f| {
            f.viscosity
                .unwrap_or_else(|| mu0 * f.viscosity_ratio.unwrap_or(1.0))
        })
        .collect();
    let rho_min = s
        .fluids
        .iter()
        .map(|f| f.density)
        .fold(f64::INFINITY, f64::min);
    let nu_max = s
        .fluids
        .iter()
        .zip(&viscosities)
        .map(|(f, mu)| mu / f.density)
        .fold(0.0, f64::max);
    let nu_min = s
        .fluids
        .iter()
        .zip(&viscosities)
        .map(|(f, mu)| mu / f.density)
        .fold(f64::INFINITY, f64::min);
    let g = s
        .body_force
        .as_deref()
        .map(vec_of::<D>)
        .unwrap_or_else(Vector::<D>::zeros);
    let length_scale = s.sound.length.unwrap_or_else(|| {
        // The narrowest wall-to-wall distance, or the smallest box extent.
        let ext = hi - lo;
        let walled: Vec<f64> = (0..D)
            .filter(|&a| wall_faces.contains(&(a, false)) && wall_faces.contains(&(a, true)))
            .map(|a| ext[a])
            .collect();
        if walled.is_empty() {
            ext.iter().copied().fold(f64::INFINITY, f64::min)
        } else {
            walled.into_iter().fold(f64::INFINITY, f64::min)
        }
    });
    let wall_speed = s
        .walls
        .moving
        .iter()
        .map(|m| vec_of::<D>(&m.velocity).norm())
        .fold(0.0, f64::max);
    let gravity_speed = if g.norm() > 0.0 {
        if nu_min > 0.0 {
            // Plane Poiseuille estimate of the peak velocity.
            g.norm() * length_scale * length_scale / (8.0 * nu_min)
        } else {
            (g.norm() * length_scale).sqrt()
        }
    } else {
        0.0
    };
    let sigma = s.interface.as_ref().map_or(0.0, |i| i.sigma);
    let inflow_pore_velocity = s.inflow.as_ref().map_or(0.0, |f| {
        let k = s.fluids.iter().position(|x| x.name == f.fluid).unwrap_or(0);
        let area: f64 = (1..D).map(|a| hi[a] - lo[a]).product();
        crate::inflow::pore_velocity(f, viscosities[k], sigma, porosity, area)
    });
    let inflow_speed = crate::inflow::velocity_scale(inflow_pore_velocity);
    let velocity_scale = s
        .sound
        .velocity
        .unwrap_or_else(|| wall_speed.max(gravity_speed).max(inflow_speed));
    let explicit_c = s.fluids.iter().all(|f| f.sound_speed.is_some());
    // The Darcy pressure drop across a medium, μ U_D L/k with k ≈ φ w²/12 (slit flow through
    // the narrowest throat w): far above νU/L when k ≪ L², so it bounds c on its own.
    let mu_max = viscosities.iter().copied().fold(0.0, f64::max);
    let pressure_drop = match (&s.inflow, porous_x, throat_min) {
        (Some(_), Some(((a, b), _)), Some(w)) => {
            mu_max * 0.5 * inflow_speed * (b - a) * 12.0 / (w * w)
        }
        _ => 0.0,
    };
    let (c, constraint) = match sound_speed(&SoundSpeedInputs {
        velocity: velocity_scale,
        length: length_scale,
        kinematic_viscosity: nu_max,
        surface_tension: sigma,
        // Cohesive pressures scale with σ/h: c² ≥ 3σ/(ρhδ) (docs/calibration.md).
        surface_length: Some(h / SURFACE_LENGTH_OVER_H_INV),
        density: rho_min,
        body_force: g.norm(),
        pressure_drop,
        delta: s.sound.delta,
    }) {
        Ok(v) => v,
        Err(_) if explicit_c => (
            s.fluids[0].sound_speed.unwrap_or(1.0),
            SoundSpeedConstraint::Velocity,
        ),
        Err(e) => {
            return Err(invalid(
                file,
                "sound",
                format!(
                    "cannot derive a speed of sound ({e}); give sound.velocity (m/s) or fluid.sound_speed"
                ),
            ));
        }
    };
    // The speed of sound a phase runs at: its own `sound_speed` where given, else the derived
    // one. The largest is what the report states and what the open boundaries' background
    // pressure is sized for (not the derived value when every fluid gives its own).
    let c_phase: Vec<f64> = s
        .fluids
        .iter()
        .map(|f| f.sound_speed.unwrap_or(c))
        .collect();
    let c_used = c_phase.iter().copied().fold(0.0, f64::max);
    let constraint_name = if explicit_c {
        "fluid.sound_speed".to_string()
    } else if s.fluids.iter().any(|f| f.sound_speed.is_some()) {
        format!("{} and fluid.sound_speed (the largest)", constraint.name())
    } else {
        constraint.name().to_string()
    };

    // Rest number density of the lattice: masses are ρ₀/n₀ so the initial lattice is exactly
    // at rest density and background pressure.
    let n0 = pfsph_core::physics::number_density::lattice_number_density_of::<D>(kernel, h, dx)
        .map_err(core_err("kernel"))?;

    // Pair-wise cohesion needs a background pressure (docs/calibration.md), and so do open
    // boundaries, whose outlet would otherwise sit at zero pressure and let the tensile
    // instability disorder the walls (docs/boundary_conditions.md).
    let cohesion_background = if sigma > 0.0 {
        pfsph_calibrate::scene::BACKGROUND * sigma / h
    } else {
        0.0
    };
    let open_background = if s.inflow.is_some() {
        OPEN_BOUNDARY_BACKGROUND * rho_min * c_used * c_used
    } else {
        0.0
    };
    let background_default = cohesion_background.max(open_background);
    if open_background > cohesion_background
        && s.fluids.iter().any(|f| f.background_pressure.is_none())
    {
        notes.push(format!(
            "background pressure {background_default:.4e} Pa = {OPEN_BOUNDARY_BACKGROUND} ρc² (open boundaries need it; docs/boundary_conditions.md)"
        ));
    }
    if sigma > 0.0
        && cohesion_background >= open_background
        && s.fluids.iter().any(|f| f.background_pressure.is_none())
    {
        notes.push(format!(
            "background pressure {background_default:.4e} Pa = {} σ/h (the pair-wise cohesion needs it; docs/calibration.md)",
            pfsph_calibrate::scene::BACKGROUND
        ));
    }
    let mut phases = Vec::with_capacity(nf + 1);
    for (k, f) in s.fluids.iter().enumerate() {
        let ck = c_phase[k];
        let pb = f.background_pressure.unwrap_or(background_default);
        let eos = if f.eos == "linear" {
            Eos::Linear(Linear::new(f.density, ck, pb).map_err(core_err(&format!("fluid[{k}]")))?)
        } else {
            Eos::Tait(
                Tait::new(f.density, ck, f.gamma, pb).map_err(core_err(&format!("fluid[{k}]")))?,
            )
        };
        phases.push(
            Phase::fluid(&f.name, viscosities[k], eos).map_err(core_err(&format!("fluid[{k}]")))?,
        );
    }
    let has_solid = !solid_pos.is_empty();
    let solid_phase = nf as u8;
    if has_solid {
        phases.push(Phase::solid("solid"));
    }
    let mean = if s.resolution.viscosity_mean == "harmonic" {
        ViscosityMean::Harmonic
    } else {
        ViscosityMean::Arithmetic
    };
    let (pairwise, repulsive_core): (Option<Vec<Vec<f64>>>, f64) = match &s.interface {
        Some(iface) => {
            let t = crate::interface::pair_table(iface, s, file, dx, D, has_solid)?;
            notes.push(t.note);
            (Some(t.table), t.core)
        }
        None => (None, 0.0),
    };
    let table = PhaseTable::new(phases, mean, pairwise.as_deref()).map_err(core_err("phases"))?;

    // ---- Particles. ----
    let mut p = Particles::<D>::with_capacity(fluid_pos.len() + solid_pos.len());
    let mut id = 0u64;
    let fluid_mass: Vec<f64> = s.fluids.iter().map(|f| f.density / n0).collect();
    for x in &fluid_pos {
        let mut ph = 0usize;
        let xs: Vec<f64> = x.iter().copied().collect();
        for reg in &s.regions {
            if reg.contains(&xs) {
                ph = s
                    .fluids
                    .iter()
                    .position(|f| f.name == reg.fluid())
                    .unwrap_or(0);
            }
        }
        p.push(
            *x,
            Vector::<D>::zeros(),
            fluid_mass[ph],
            ph as u8,
            Kind::Fluid,
            id,
        );
        id += 1;
    }
    for x in &solid_pos {
        let mut v = Vector::<D>::zeros();
        for m in &s.walls.moving {
            if let Some((a, upper)) = face_axis(&m.face) {
                let beyond = if upper { x[a] > hi[a] } else { x[a] < lo[a] };
                if beyond {
                    v = vec_of::<D>(&m.velocity);
                }
            }
        }
        p.push(*x, v, fluid_mass[0], solid_phase, Kind::Solid, id);
        id += 1;
    }

    // ---- Solver. ----
    let mut cfg = SolverConfig::new(kernel, h, dx, domain, table);
    cfg.body_force = g;
    cfg.repulsive_core = repulsive_core;
    cfg.wall_velocity = if s.walls.velocity == "zero" {
        WallVelocity::Zero
    } else {
        WallVelocity::Extrapolated
    };
    cfg.time_step = TimeStepConfig {
        acoustic: s.time_step.acoustic,
        viscous: s.time_step.viscous,
        force: s.time_step.force,
        dt_max: s.time_step.max,
        fixed: s.time_step.fixed,
        dt_min: 0.0,
    };
    cfg.guards = GuardConfig {
        max_density_deviation: s.guards.max_density_deviation,
        penetration_check_every: s.guards.penetration_check_every,
        max_penetration: s.guards.max_penetration_over_dx * dx,
        max_mach: s.guards.max_mach,
        max_kinetic_energy: f64::INFINITY,
    };
    let rest_densities: Vec<f64> = s.fluids.iter().map(|f| f.density).collect();
    // A body-force-driven scene with pair-wise forces whose largest possible driving stress is
    // small against the lattice scale σ/h is expected to stay pinned (crate::pinning).
    if let Some(pi) = crate::pinning::pinning_number(
        sigma,
        h,
        g.as_slice(),
        (hi - lo).as_slice(),
        &rest_densities,
    ) && pi < crate::pinning::PINNING_WARN_BELOW
    {
        notes.push(crate::pinning::warning(pi, sigma, h));
    }
    // Breakup below the resolution (crate::drainage): the injection's particle Weber number,
    // and its particle capillary number on the narrowest throat.
    if s.inflow.is_some() {
        let v = inflow_pore_velocity;
        notes.extend(crate::drainage::breakup_warning(rho_min, v, dx, sigma));
        notes.extend(
            throat_min
                .and_then(|w| crate::drainage::viscous_breakup_warning(mu_max, v, dx, w, sigma)),
        );
    }
    // The energy guard, where nothing feeds energy in (crate::energy_budget).
    let energy_input = g.norm() > 0.0
        || s.inflow.is_some()
        || wall_speed > 0.0
        || (0..p.len()).any(|i| p.kind[i] == Kind::Solid && p.vel[i].norm_squared() > 0.0);
    if !energy_input {
        let mut cells = [None; D];
        for a in 0..D {
            if periodic[a] {
                cells[a] = Some(((hi[a] - lo[a]) / dx).round() as i64);
            }
        }
        let cos_theta = s
            .interface
            .as_ref()
            .map_or(0.0, |i| i.theta_deg.to_radians().cos());
        let budget = crate::energy_budget::energy_budget(
            &p,
            dx,
            cells,
            sigma,
            cos_theta,
            cfg.phases.max_sound_speed(),
        );
        cfg.guards.max_kinetic_energy = budget.bound(s.guards.max_energy_ratio);
        notes.push(format!(
            "energy guard: kinetic energy bounded by {:.4e} J/m^(3-D) = {} × (initial {:.3e} + releasable interfacial {:.3e} + wetting {:.3e}) + floor {:.3e} (guards.max_energy_ratio)",
            cfg.guards.max_kinetic_energy,
            s.guards.max_energy_ratio,
            budget.kinetic,
            budget.fluid_interface,
            budget.wetting,
            budget.floor
        ));
    }
    cfg.rest_number_density = Some(n0);
    cfg.relaxation_steps = s
        .time
        .relaxation_steps
        .unwrap_or(if s.geometry.medium.is_some() {
            DEFAULT_MEDIUM_RELAXATION
        } else {
            0
        });
    cfg.shifting = s.shifting.coefficient;
    // Prescribed-flux inlet and outlet.
    let mut hooks = SceneHooks::<D>::new();
    let mut flow = None;
    if let Some(f) = &s.inflow {
        let (boundaries, info) = crate::inflow::install(
            f,
            s,
            file,
            &cfg,
            &mut p,
            lo,
            hi,
            porosity,
            has_solid.then_some(solid_phase),
            porous_x,
        )?;
        notes.push(format!(
            "inflow: Q = {:.4e} m^(D-1)·m/s of `{}` through x = {:e} m, mean pore velocity {:.4e} m/s (porosity {:.4})",
            info.rate, f.fluid, lo[0], info.pore_velocity, info.porosity
        ));
        hooks.push(Box::new(boundaries));
        flow = Some(info);
    }
    let counts = Counts::of(&p);
    let mut phase_counts = vec![0usize; nf + 1];
    for &ph in &p.phase {
        phase_counts[ph as usize] += 1;
    }
    let mut solver = Solver::new(cfg, p).map_err(core_err("initial state"))?;
    if let Some(o) = oracle {
        solver.set_solid_oracle(o);
    }
    let checks = build_checks::<D>(loaded, &solver, flow.as_ref())
        .map_err(|e| invalid(file, "validation", e.to_string()))?;
    let dt0 = solver.dt();
    let phases_info = solver
        .config()
        .phases
        .phases()
        .iter()
        .enumerate()
        .map(|(k, ph)| PhaseInfo {
            name: ph.name.clone(),
            density: ph.eos().map(|e| e.rest_density()),
            viscosity: ph.eos().map(|_| ph.viscosity()),
            sound_speed: ph.eos().map(|e| e.sound_speed()),
            particle_mass: if ph.is_solid() {
                fluid_mass[0]
            } else {
                fluid_mass[k]
            },
            particles: phase_counts.get(k).copied().unwrap_or(0),
        })
        .collect();
    let info = SetupInfo {
        scene: loaded.name(),
        dimension: D,
        dx,
        h,
        kernel: kernel.name().into(),
        particles: counts,
        phases: phases_info,
        rest_number_density: n0,
        sound_speed: c_used,
        sound_speed_constraint: constraint_name,
        velocity_scale,
        length_scale,
        dt_initial: dt0.dt,
        dt_limit: dt0.limit.name().into(),
        end_time: s.time.end,
        expected_steps: (s.time.end / dt0.dt).ceil() as u64,
        pairwise,
        repulsive_core,
        throat_min,
        notes,
    };
    Ok(SceneSetup {
        solver,
        hooks,
        checks,
        info,
        flow,
    })
}
