//! The time-step loop: one [`Solver`] owns the particles and all scratch storage and advances
//! them with kick–drift–kick, rebuilding neighbours and number densities every step.
//!
//! One step:
//! 1. kick v += (Δt/2)a and drift r += Δt v (kinematic particles follow their prescribed
//!    velocity); boundary hooks may then create, remove or convert particles;
//! 2. wrap periodic axes, reorder the particles by cell (every step), append the
//!    periodic halo, bin everything into the cell list;
//! 3. number density + neighbour list, EOS pressure, wall extrapolation (solids);
//! 4. accelerations (pressure, viscous, pair-wise, body force), dispatched once on the kernel
//!    and on which terms the scene has;
//! 5. second kick, guards (non-finite values, density excursion, speed excursion, solid
//!    penetration) and the next Δt.
//!
//! Nothing in the loop allocates once the buffers have grown to the particle count.

use crate::domain::Domain;
use crate::eos::Eos;
use crate::error::{CoreError, GuardError};
use crate::integrator::kick_drift_kick::{drift, kick};
use crate::kernel::{CubicSpline, Kernel, KernelKind, Quintic, WendlandC2};
use crate::neighbours::{Halo, NeighbourList, SortedCells};
use crate::particles::{Kind, Particles, Vector};
use crate::phases::{MAX_PHASES, PhaseTable};
use crate::physics::momentum::{
    ForceInputs, ForceParams, ForceStats, PackedParticle, accelerations, accelerations_generic,
    accelerations_packed,
};
use crate::physics::number_density::{
    density_and_neighbours, density_and_neighbours_branchy, density_and_neighbours_simd,
    lattice_number_density,
};
use crate::physics::particle_shifting::RunShift;
use crate::physics::wall_extrapolation::{WallInputs, WallParams, WallVelocity, extrapolate};
use crate::physics::{CHUNK, ForceLoop, PassOptions, Scan};
use crate::timestep::{DtLimits, TimeStepConfig, time_step};
use rayon::prelude::*;
use std::sync::Arc;
use std::time::{Duration, Instant};

/// Signed distance to the solid (m), negative inside; used by the solid-penetration guard.
pub trait SolidOracle<const D: usize>: Send + Sync {
    /// Signed distance from `x` to the nearest solid surface, negative inside a solid.
    fn signed_distance(&self, x: &Vector<D>) -> f64;
}

/// Limits of the stability guards.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GuardConfig {
    /// Largest allowed |n/n₀ − 1| of a non-solid particle.
    pub max_density_deviation: f64,
    /// Check solid penetration every this many steps (0: never).
    pub penetration_check_every: u64,
    /// Allowed penetration depth of a fluid particle into a solid (m).
    pub max_penetration: f64,
    /// Largest allowed Mach number |v|/c of a non-solid particle, c the largest sound speed
    /// of the phases (`f64::INFINITY`: never checked). The weakly compressible model assumes
    /// |v| ≤ c √δ ≈ 0.1 c (Monaghan 1994; Morris, Fox & Zhu 1997); a particle at half the
    /// speed of sound means the run has gone wrong even where the density guard, which sees
    /// compression only, does not fire (a drop flung across a periodic box, an unstable
    /// viscous or force time step: docs/stability.md).
    pub max_mach: f64,
    /// Largest allowed kinetic energy of the non-solid particles (J, or J/m in 2D;
    /// `f64::INFINITY`: never checked), checked every [`ENERGY_CHECK_EVERY`] steps. In a scene
    /// with no energy input (no body force, inflow or moving wall) the kinetic energy can
    /// never exceed what the initial state holds: its kinetic energy plus the interfacial
    /// energy that can be released, since the pair-wise forces and the equation of state are
    /// conservative and viscosity only dissipates. A run beyond it has an explicit-integration
    /// instability (a force or viscous time step too large: docs/stability.md) even where
    /// density and speed still look sane. The CLI derives it from the initial state.
    pub max_kinetic_energy: f64,
}

/// Largest accepted [`SolverConfig::shifting`] coefficient. (Whatever A, the shift of a
/// particle is capped at the step 1/λ̂ that removes the stiffest lattice mode, so the
/// shifting alone can never amplify a mode.)
pub const MAX_SHIFTING: f64 = 10.0;

/// Steps between two checks of [`GuardConfig::max_kinetic_energy`].
pub const ENERGY_CHECK_EVERY: u64 = 10;

impl Default for GuardConfig {
    fn default() -> Self {
        Self {
            max_density_deviation: 0.1,
            penetration_check_every: 20,
            max_penetration: 0.0,
            max_mach: 0.5,
            max_kinetic_energy: f64::INFINITY,
        }
    }
}

/// Everything the solver needs besides the particles.
#[derive(Debug, Clone)]
pub struct SolverConfig<const D: usize> {
    /// Kernel.
    pub kernel: KernelKind,
    /// Support radius h (m).
    pub h: f64,
    /// Initial lattice spacing Δx (m): sets the rest number density and list capacity.
    pub dx: f64,
    /// Simulation box.
    pub domain: Domain<D>,
    /// Phases and pair tables.
    pub phases: PhaseTable,
    /// Body force g (m/s²).
    pub body_force: Vector<D>,
    /// Wall velocity treatment in the viscous term.
    pub wall_velocity: WallVelocity,
    /// Time-step control.
    pub time_step: TimeStepConfig,
    /// Guards.
    pub guards: GuardConfig,
    /// Keep an in-memory copy of the state every this many steps, returned as the last good
    /// state when a guard stops the run (0: never).
    pub backup_every: u64,
    /// Rest number density n₀ (m^-D); the lattice sum at `dx` if `None`.
    pub rest_number_density: Option<f64>,
    /// Particle-shifting relaxation iterations run by [`Solver::new`] before t = 0 (see
    /// [`Solver::relax`]).
    pub relaxation_steps: u64,
    /// Particle shifting during the run (Lind et al. 2012): the coefficient A of
    /// δr_i = −A h |v_i| Δt ∇C_i, applied after every step's forces
    /// ([`crate::physics::particle_shifting::run_shifts`]); 0 (the default) turns it off.
    pub shifting: f64,
    /// Strength s_c of the phase-blind repulsive core on the fluid from every neighbour
    /// ([`crate::physics::repulsive_core`]; N/m per unit depth in 2D, N in 3D); 0 (the
    /// default) adds nothing and skips the pass.
    pub repulsive_core: f64,
}

impl<const D: usize> SolverConfig<D> {
    /// A configuration with default time-step factors and guards.
    pub fn new(kernel: KernelKind, h: f64, dx: f64, domain: Domain<D>, phases: PhaseTable) -> Self {
        Self {
            kernel,
            h,
            dx,
            domain,
            phases,
            body_force: Vector::<D>::zeros(),
            wall_velocity: WallVelocity::Zero,
            time_step: TimeStepConfig::default(),
            guards: GuardConfig::default(),
            backup_every: 100,
            rest_number_density: None,
            relaxation_steps: 0,
            shifting: 0.0,
            repulsive_core: 0.0,
        }
    }
}

/// What boundary conditions may touch between the phases of a step.
pub struct HookContext<'a, const D: usize> {
    /// The owned particles (no ghosts).
    pub particles: &'a mut Particles<D>,
    /// Time (s): at the end of the step for `after_drift` and `after_step`.
    pub time: f64,
    /// The step's Δt (s).
    pub dt: f64,
    /// Step number (already incremented in `after_drift` and `after_step`).
    pub step: u64,
    /// Body force (m/s²), which a controller may adjust.
    pub body_force: &'a mut Vector<D>,
    /// Next free particle id.
    pub next_id: &'a mut u64,
    /// The box.
    pub domain: &'a Domain<D>,
    /// Support radius (m).
    pub h: f64,
    /// Lattice spacing (m).
    pub dx: f64,
    /// Rest number density (m^-D).
    pub n0: f64,
    /// Phase table.
    pub phases: &'a PhaseTable,
}

/// Boundary conditions and controllers, called three times per step (dynamic dispatch once
/// per call, never per particle pair).
pub trait StepHooks<const D: usize> {
    /// Before the first kick.
    fn before_step(&mut self, _ctx: &mut HookContext<'_, D>) -> Result<(), CoreError> {
        Ok(())
    }
    /// After the drift, before the neighbour search: create, remove or convert particles.
    fn after_drift(&mut self, _ctx: &mut HookContext<'_, D>) -> Result<(), CoreError> {
        Ok(())
    }
    /// After the second kick.
    fn after_step(&mut self, _ctx: &mut HookContext<'_, D>) -> Result<(), CoreError> {
        Ok(())
    }
}

/// No boundary hooks.
#[derive(Debug, Default, Clone, Copy)]
pub struct NoHooks;
impl<const D: usize> StepHooks<D> for NoHooks {}

/// Wall-clock time spent in each part of the step since the solver was built.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Timers {
    /// Wrapping, reordering, halo and cell list.
    pub neighbour_search: Duration,
    /// Number density, neighbour list and EOS.
    pub density: Duration,
    /// Wall extrapolation and accelerations (with the particle shift fused into the force
    /// pass, the default, its cost too).
    pub forces: Duration,
    /// Kicks, drift, guards and Δt.
    pub integration: Duration,
    /// Boundary hooks.
    pub boundaries: Duration,
    /// Particle shifting during the run ([`SolverConfig::shifting`]) where it runs as a
    /// separate pass ([`crate::physics::PassOptions::fused_shift`] off, or a force loop other
    /// than the blocked one); fused, it is counted in `forces` and this stays near zero.
    pub shifting: Duration,
}

impl Timers {
    /// Total.
    pub fn total(&self) -> Duration {
        self.neighbour_search
            + self.density
            + self.forces
            + self.integration
            + self.boundaries
            + self.shifting
    }
}

/// A copy of the state, for the last-good-state guarantee and for checkpoints.
#[derive(Debug, Clone, PartialEq)]
pub struct SolverState<const D: usize> {
    /// Owned particles.
    pub particles: Particles<D>,
    /// Time (s).
    pub time: f64,
    /// Steps taken.
    pub step: u64,
    /// Δt of the next step (s).
    pub dt: f64,
    /// Next free particle id.
    pub next_id: u64,
    /// Body force (m/s²).
    pub body_force: Vector<D>,
}

impl<const D: usize> Default for SolverState<D> {
    fn default() -> Self {
        Self {
            particles: Particles::default(),
            time: 0.0,
            step: 0,
            dt: 0.0,
            next_id: 0,
            body_force: Vector::<D>::zeros(),
        }
    }
}

/// Per-step report.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepInfo {
    /// Step number after the step.
    pub step: u64,
    /// Time after the step (s).
    pub time: f64,
    /// Δt used (s).
    pub dt: f64,
    /// Limits for the next step.
    pub next: DtLimits,
    /// Largest |n/n₀ − 1|.
    pub max_density_deviation: f64,
    /// Largest speed of a non-solid particle (m/s).
    pub max_speed: f64,
    /// Directed neighbour pairs visited by one pair pass.
    pub pairs: usize,
}

/// The PF-SPH solver.
pub struct Solver<const D: usize> {
    cfg: SolverConfig<D>,
    particles: Particles<D>,
    time: f64,
    step: u64,
    dt: DtLimits,
    next_id: u64,
    n0: f64,
    c_max: f64,
    nu_max: f64,
    eos: [Option<Eos>; MAX_PHASES],
    cells: SortedCells<D>,
    halo: Halo,
    list: NeighbourList,
    p_over_n2: Vec<f64>,
    inv_n: Vec<f64>,
    packed: Vec<PackedParticle<D>>,
    options: PassOptions,
    force_all_terms: bool,
    wall_p: Vec<f64>,
    wall_n: Vec<f64>,
    wall_v: Vec<Vector<D>>,
    permute_scratch: Particles<D>,
    backup: SolverState<D>,
    has_backup: bool,
    timers: Timers,
    oracle: Option<Arc<dyn SolidOracle<D>>>,
    last: StepInfo,
    force_stats: ForceStats,
    density_stats: (f64, usize),
    /// Shift of every owned particle computed by the last pass with `shift_dt > 0`.
    shift: Vec<Vector<D>>,
    /// Packed inputs of the shift pass (owned particles and ghosts).
    shift_points: Vec<crate::physics::particle_shifting::ShiftPoint<D>>,
    /// Δt of the step whose forces are being computed (0: no shift to compute).
    shift_dt: f64,
    /// 1/λ̂ of [`crate::physics::particle_shifting::stiffest_mode`] (m²; 0: not computed yet).
    shift_cap: f64,
}

impl<const D: usize> std::fmt::Debug for Solver<D> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Solver")
            .field("particles", &self.particles.len())
            .field("time", &self.time)
            .field("step", &self.step)
            .field("dt", &self.dt)
            .finish()
    }
}

/// The repulsive core's strength must be finite and ≥ 0.
fn check_repulsive_core(s_core: f64) -> Result<(), CoreError> {
    if s_core.is_finite() && s_core >= 0.0 {
        Ok(())
    } else {
        Err(invalid(
            "repulsive_core",
            s_core,
            "a finite, non-negative core strength (N/m in 2D, N in 3D)",
        ))
    }
}

fn invalid(name: &str, value: impl std::fmt::Display, expected: &str) -> CoreError {
    CoreError::InvalidParameter {
        name: name.into(),
        value: value.to_string(),
        expected: expected.into(),
    }
}

fn fmt_vec<const D: usize>(x: &Vector<D>) -> String {
    let parts: Vec<String> = x.iter().map(|v| format!("{v:.6e}")).collect();
    format!("({}) m", parts.join(", "))
}

impl<const D: usize> Solver<D> {
    /// Build a solver, validate the configuration and the particles, and compute the initial
    /// number densities, pressures and accelerations.
    pub fn new(cfg: SolverConfig<D>, particles: Particles<D>) -> Result<Self, CoreError> {
        let next_id = particles.id.iter().copied().max().map_or(0, |m| m + 1);
        let state = SolverState {
            particles,
            time: 0.0,
            step: 0,
            dt: 0.0,
            next_id,
            body_force: cfg.body_force,
        };
        let mut s = Self::assemble(cfg, state)?;
        s.compute_forces()?;
        s.dt = s.limits();
        if s.cfg.relaxation_steps > 0 {
            s.relax(s.cfg.relaxation_steps)?;
        }
        s.check_guards()?;
        s.save_backup();
        Ok(s)
    }

    /// Relaxation of the initial particle arrangement by particle shifting
    /// ([`crate::physics::particle_shifting`]): `iterations` geometric steps that move fluid
    /// particles down the gradient of the particle concentration (δr = −1.5 ∇C/λ̂, 1.5 times
    /// the step that removes the stiffest lattice mode in one iteration, at most 0.05 Δx per
    /// iteration), so that particles sampled off the lattice near curved walls settle to a
    /// uniform number density before t = 0. Velocities stay zero; time and step count are
    /// untouched. Returns the largest |n/n₀ − 1| left.
    pub fn relax(&mut self, iterations: u64) -> Result<f64, CoreError> {
        match self.cfg.kernel {
            KernelKind::Quintic => self.relax_with(Quintic::<D>::new(self.cfg.h)?, iterations),
            KernelKind::WendlandC2 => {
                self.relax_with(WendlandC2::<D>::new(self.cfg.h)?, iterations)
            }
            KernelKind::CubicSpline => {
                self.relax_with(CubicSpline::<D>::new(self.cfg.h)?, iterations)
            }
        }
    }

    fn relax_with<K: Kernel<D>>(&mut self, kernel: K, iterations: u64) -> Result<f64, CoreError> {
        let max_shift = 0.05 * self.cfg.dx;
        let step = crate::physics::particle_shifting::RELAXATION_FACTOR
            / crate::physics::particle_shifting::stiffest_mode(&kernel, self.cfg.dx);
        let mut shift: Vec<Vector<D>> = Vec::new();
        for _ in 0..iterations {
            // Neighbours and 1/n over owned particles and ghosts, as in a step.
            let domain = self.cfg.domain;
            if domain.any_periodic() {
                self.particles.pos.iter_mut().for_each(|x| domain.wrap(x));
            }
            let n_owned = self.particles.len();
            self.cells.rebuild(
                &mut self.particles,
                &mut self.halo,
                &domain,
                self.cfg.h,
                &mut self.permute_scratch,
            )?;
            let mut stride = self.list.stride.max(self.initial_stride());
            loop {
                self.list.reset(n_owned, stride);
                let p = &mut self.particles;
                if density_and_neighbours(
                    &kernel,
                    &p.pos,
                    &p.kind,
                    &self.cells,
                    &mut p.n[..n_owned],
                    &mut self.list,
                ) {
                    break;
                }
                stride = stride * 3 / 2 + 8;
            }
            {
                let p = &mut self.particles;
                for i in 0..n_owned {
                    if p.kind[i] == Kind::Solid {
                        p.n[i] = self.n0;
                    }
                }
            }
            self.halo.sync_scalars(&mut self.particles);
            self.inv_n.clear();
            self.inv_n.extend(self.particles.n.iter().map(|&n| 1.0 / n));
            shift.resize(n_owned, Vector::<D>::zeros());
            let p = &self.particles;
            let largest = crate::physics::particle_shifting::shifts(
                &kernel,
                &p.pos,
                &self.inv_n,
                &p.kind,
                &self.list,
                step,
                max_shift,
                &mut shift,
            );
            self.halo.strip(&mut self.particles);
            for (x, s) in self.particles.pos.iter_mut().zip(&shift) {
                *x += s;
            }
            if largest < 1e-4 * self.cfg.dx {
                break;
            }
        }
        self.compute_forces()?;
        self.dt = self.limits();
        Ok(self.density_stats.0)
    }

    /// Rebuild a solver from a saved state without recomputing anything: the continuation is
    /// bit-identical to the run that saved it.
    pub fn from_state(cfg: SolverConfig<D>, state: SolverState<D>) -> Result<Self, CoreError> {
        let dt = state.dt;
        let mut s = Self::assemble(cfg, state)?;
        s.dt = s.limits();
        s.dt.dt = dt;
        s.save_backup();
        Ok(s)
    }

    fn assemble(mut cfg: SolverConfig<D>, state: SolverState<D>) -> Result<Self, CoreError> {
        crate::dim::check_dimension(D)?;
        crate::kernel::check_h(cfg.h)?;
        if !(cfg.dx.is_finite() && cfg.dx > 0.0 && cfg.dx < cfg.h) {
            return Err(invalid(
                "dx",
                cfg.dx,
                "a positive lattice spacing smaller than h (m)",
            ));
        }
        cfg.domain.check_support(cfg.h)?;
        cfg.time_step.validate()?;
        if !(cfg.guards.max_density_deviation.is_finite() && cfg.guards.max_density_deviation > 0.0)
        {
            return Err(invalid(
                "guards.max_density_deviation",
                cfg.guards.max_density_deviation,
                "a positive bound on |n/n0 - 1|",
            ));
        }
        if !(cfg.shifting.is_finite() && (0.0..=MAX_SHIFTING).contains(&cfg.shifting)) {
            return Err(invalid(
                "shifting",
                cfg.shifting,
                &format!("a shifting coefficient in [0, {MAX_SHIFTING}]"),
            ));
        }
        check_repulsive_core(cfg.repulsive_core)?;
        if cfg.guards.max_mach.is_nan() || cfg.guards.max_mach <= 0.0 {
            return Err(invalid(
                "guards.max_mach",
                cfg.guards.max_mach,
                "a positive bound on |v|/c (infinity: never checked)",
            ));
        }
        if cfg.guards.max_kinetic_energy.is_nan() || cfg.guards.max_kinetic_energy <= 0.0 {
            return Err(invalid(
                "guards.max_kinetic_energy",
                cfg.guards.max_kinetic_energy,
                "a positive bound on the kinetic energy (infinity: never checked)",
            ));
        }
        for a in 0..D {
            if !cfg.body_force[a].is_finite() {
                return Err(invalid(
                    "body_force",
                    fmt_vec(&cfg.body_force),
                    "finite components (m/s²)",
                ));
            }
        }
        let particles = state.particles;
        particles.validate()?;
        let np = cfg.phases.len();
        for (i, &ph) in particles.phase.iter().enumerate() {
            if ph as usize >= np {
                return Err(CoreError::UnknownPhase {
                    id: particles.id[i],
                    phase: ph,
                    count: np,
                });
            }
            let solid_phase = cfg.phases.phases()[ph as usize].is_solid();
            let solid_kind = particles.kind[i] == Kind::Solid;
            if solid_phase != solid_kind {
                return Err(invalid(
                    &format!("particle id {} kind", particles.id[i]),
                    particles.kind[i].name(),
                    &format!(
                        "kind `solid` exactly for particles of a solid phase (phase `{}`)",
                        cfg.phases.phases()[ph as usize].name
                    ),
                ));
            }
            if !(particles.mass[i].is_finite() && particles.mass[i] > 0.0) {
                return Err(invalid(
                    &format!("mass of particle id {}", particles.id[i]),
                    particles.mass[i],
                    "a positive mass",
                ));
            }
        }
        let n0 = match cfg.rest_number_density {
            Some(n) if n.is_finite() && n > 0.0 => n,
            Some(n) => {
                return Err(invalid(
                    "rest_number_density",
                    n,
                    "a positive number density",
                ));
            }
            None => match cfg.kernel {
                KernelKind::Quintic => lattice_number_density(&Quintic::<D>::new(cfg.h)?, cfg.dx),
                KernelKind::WendlandC2 => {
                    lattice_number_density(&WendlandC2::<D>::new(cfg.h)?, cfg.dx)
                }
                KernelKind::CubicSpline => {
                    lattice_number_density(&CubicSpline::<D>::new(cfg.h)?, cfg.dx)
                }
            },
        };
        let mut eos = [None; MAX_PHASES];
        for (k, ph) in cfg.phases.phases().iter().enumerate() {
            eos[k] = ph.eos().copied();
        }
        let c_max = cfg.phases.max_sound_speed();
        if c_max <= 0.0 {
            return Err(invalid(
                "phases",
                "no fluid phase",
                "at least one fluid phase with an equation of state",
            ));
        }
        let nu_max = cfg.phases.max_kinematic_viscosity();
        let mut body_force = state.body_force;
        if body_force.iter().any(|v| !v.is_finite()) {
            body_force = cfg.body_force;
        }
        cfg.body_force = body_force;
        let cap = particles.len();
        Ok(Self {
            particles,
            time: state.time,
            step: state.step,
            dt: DtLimits::default(),
            next_id: state.next_id,
            n0,
            c_max,
            nu_max,
            eos,
            cells: SortedCells::default(),
            halo: Halo::default(),
            list: NeighbourList::default(),
            p_over_n2: Vec::new(),
            inv_n: Vec::new(),
            packed: Vec::with_capacity(cap),
            options: PassOptions::default(),
            force_all_terms: false,
            wall_p: Vec::with_capacity(cap),
            wall_n: Vec::with_capacity(cap),
            wall_v: Vec::with_capacity(cap),
            permute_scratch: Particles::with_capacity(cap),
            backup: SolverState::default(),
            has_backup: false,
            timers: Timers::default(),
            oracle: None,
            last: StepInfo::default(),
            force_stats: ForceStats::default(),
            density_stats: (0.0, 0),
            shift: Vec::new(),
            shift_points: Vec::new(),
            shift_dt: 0.0,
            shift_cap: 0.0,
            cfg,
        })
    }

    /// Install the signed-distance oracle of the solid-penetration guard.
    pub fn set_solid_oracle(&mut self, oracle: Arc<dyn SolidOracle<D>>) {
        self.oracle = Some(oracle);
    }

    /// The configuration.
    pub fn config(&self) -> &SolverConfig<D> {
        &self.cfg
    }

    /// The owned particles.
    pub fn particles(&self) -> &Particles<D> {
        &self.particles
    }

    /// Mutable access to the particles (setup code; the next step recomputes everything
    /// derived from positions).
    pub fn particles_mut(&mut self) -> &mut Particles<D> {
        &mut self.particles
    }

    /// Physical time (s).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Steps taken.
    pub fn step_count(&self) -> u64 {
        self.step
    }

    /// The next Δt and the limits behind it.
    pub fn dt(&self) -> DtLimits {
        self.dt
    }

    /// Shorten the next step so that it ends no later than `t_end` (s): used to land exactly
    /// on output and end times. Has no effect if the step already ends before `t_end`.
    pub fn limit_next_step_to(&mut self, t_end: f64) {
        let remaining = t_end - self.time;
        if remaining > 0.0 && remaining < self.dt.dt {
            self.dt.dt = remaining;
        }
    }

    /// Rest number density n₀ (m^-D).
    pub fn rest_number_density(&self) -> f64 {
        self.n0
    }

    /// Turn particle shifting during the run on (coefficient `a` of
    /// [`SolverConfig::shifting`], in [0, [`MAX_SHIFTING`]]) or off (0) from the next step.
    pub fn set_shifting(&mut self, a: f64) -> Result<(), CoreError> {
        if !(a.is_finite() && (0.0..=MAX_SHIFTING).contains(&a)) {
            return Err(invalid(
                "shifting",
                a,
                &format!("a shifting coefficient in [0, {MAX_SHIFTING}]"),
            ));
        }
        self.cfg.shifting = a;
        Ok(())
    }

    /// Set the strength of the phase-blind repulsive core
    /// ([`crate::physics::repulsive_core`]; N/m per unit depth in 2D, N in 3D; 0: none).
    ///
    /// # Errors
    /// [`CoreError::InvalidParameter`] unless finite and ≥ 0 (the core is left as it was).
    pub fn set_repulsive_core(&mut self, s_core: f64) -> Result<(), CoreError> {
        check_repulsive_core(s_core)?;
        self.cfg.repulsive_core = s_core;
        Ok(())
    }

    /// Body force (m/s²).
    pub fn body_force(&self) -> Vector<D> {
        self.cfg.body_force
    }

    /// Set the body force (m/s²).
    pub fn set_body_force(&mut self, g: Vector<D>) {
        self.cfg.body_force = g;
    }

    /// How the pair passes run (defaults: the measured fastest).
    pub fn pass_options(&self) -> PassOptions {
        self.options
    }

    /// Choose how the pair passes run (for benchmarks and ablations: every choice gives the
    /// same physics up to round-off). Takes effect at the next force computation.
    pub fn set_pass_options(&mut self, options: PassOptions) {
        self.options = options;
        self.cells.set_cells_per_h(options.cells_per_h);
    }

    /// Run the pair-wise and viscous terms even where the scene has none (zero strengths give
    /// zero forces): the generic two-phase path, for measuring what skipping them saves.
    pub fn set_force_all_terms(&mut self, on: bool) {
        self.force_all_terms = on;
    }

    /// Whether [`Solver::set_force_all_terms`] is on.
    pub fn forces_all_terms(&self) -> bool {
        self.force_all_terms
    }

    /// The neighbour list of the last force computation (rows of the owned particles; indices
    /// at or beyond the owned count are periodic ghosts).
    pub fn neighbour_list(&self) -> &NeighbourList {
        &self.list
    }

    /// The packed force inputs of the last force computation, owned particles then ghosts
    /// (the indices of [`Solver::neighbour_list`]).
    pub fn packed_particles(&self) -> &[PackedParticle<D>] {
        &self.packed
    }

    /// Time spent per part of the step.
    pub fn timers(&self) -> Timers {
        self.timers
    }

    /// Report of the last step.
    pub fn last_step(&self) -> StepInfo {
        self.last
    }

    /// Next free particle id.
    pub fn next_id(&self) -> u64 {
        self.next_id
    }

    /// Directed neighbour pairs in the current list.
    pub fn pair_count(&self) -> usize {
        self.list.pairs()
    }

    /// A copy of the current state.
    pub fn state(&self) -> SolverState<D> {
        SolverState {
            particles: self.particles.clone(),
            time: self.time,
            step: self.step,
            dt: self.dt.dt,
            next_id: self.next_id,
            body_force: self.cfg.body_force,
        }
    }

    /// The most recent state that passed every guard (saved every `backup_every` steps).
    pub fn last_good_state(&self) -> Option<&SolverState<D>> {
        self.has_backup.then_some(&self.backup)
    }

    fn save_backup(&mut self) {
        self.backup.particles.clone_from(&self.particles);
        self.backup.time = self.time;
        self.backup.step = self.step;
        self.backup.dt = self.dt.dt;
        self.backup.next_id = self.next_id;
        self.backup.body_force = self.cfg.body_force;
        self.has_backup = true;
    }

    fn hook_context(&mut self, dt: f64) -> HookContext<'_, D> {
        HookContext {
            particles: &mut self.particles,
            time: self.time,
            dt,
            step: self.step,
            body_force: &mut self.cfg.body_force,
            next_id: &mut self.next_id,
            domain: &self.cfg.domain,
            h: self.cfg.h,
            dx: self.cfg.dx,
            n0: self.n0,
            phases: &self.cfg.phases,
        }
    }

    /// Advance one step without boundary hooks.
    pub fn step(&mut self) -> Result<StepInfo, CoreError> {
        self.step_with(&mut NoHooks)
    }

    /// Advance one step. On a guard failure the particles hold the failed state and
    /// [`Solver::last_good_state`] the last good one.
    pub fn step_with(&mut self, hooks: &mut dyn StepHooks<D>) -> Result<StepInfo, CoreError> {
        let dt = self.dt.dt;
        let t0 = Instant::now();
        hooks.before_step(&mut self.hook_context(dt))?;
        let t1 = Instant::now();
        {
            let p = &mut self.particles;
            kick(&mut p.vel, &p.acc, &p.kind, 0.5 * dt);
            drift(&mut p.pos, &mut p.vel, &p.vel_prescribed, &p.kind, dt);
        }
        self.time += dt;
        self.step += 1;
        let t2 = Instant::now();
        hooks.after_drift(&mut self.hook_context(dt))?;
        let t3 = Instant::now();
        self.timers.boundaries += (t1 - t0) + (t3 - t2);
        self.timers.integration += t2 - t1;
        self.shift_dt = if self.cfg.shifting > 0.0 { dt } else { 0.0 };
        let forces = self.compute_forces();
        self.shift_dt = 0.0;
        forces?;
        let t4 = Instant::now();
        {
            let p = &mut self.particles;
            kick(&mut p.vel, &p.acc, &p.kind, 0.5 * dt);
            if self.cfg.shifting > 0.0 {
                for (x, s) in p.pos.iter_mut().zip(&self.shift) {
                    *x += s;
                }
            }
        }
        let t5 = Instant::now();
        hooks.after_step(&mut self.hook_context(dt))?;
        let t6 = Instant::now();
        self.dt = self.limits();
        self.last.step = self.step;
        self.last.time = self.time;
        self.last.dt = dt;
        self.last.next = self.dt;
        self.last.pairs = self.list.pairs();
        self.check_guards()?;
        if self.cfg.backup_every > 0 && self.step.is_multiple_of(self.cfg.backup_every) {
            self.save_backup();
        }
        let t7 = Instant::now();
        self.timers.integration += (t5 - t4) + (t7 - t6);
        self.timers.boundaries += t6 - t5;
        Ok(self.last)
    }

    fn limits(&mut self) -> DtLimits {
        let p = &self.particles;
        let (v2, bad_v) = p
            .vel
            .par_chunks(CHUNK)
            .zip(p.kind.par_chunks(CHUNK))
            .map(|(v, k)| {
                let mut m = 0.0f64;
                let mut bad = false;
                for (v, k) in v.iter().zip(k) {
                    if *k != Kind::Solid {
                        let s = v.norm_squared();
                        if !s.is_finite() {
                            bad = true;
                        } else if s > m {
                            m = s;
                        }
                    }
                }
                (m, bad)
            })
            .reduce(|| (0.0, false), |a, b| (a.0.max(b.0), a.1 || b.1));
        self.last.max_speed = if bad_v { f64::NAN } else { v2.sqrt() };
        let a_max = self.force_stats.max_acc2.sqrt();
        time_step(
            &self.cfg.time_step,
            self.cfg.h,
            self.c_max,
            v2.sqrt(),
            self.nu_max,
            a_max,
        )
    }

    fn check_guards(&mut self) -> Result<(), CoreError> {
        let g = self.cfg.guards;
        let p = &self.particles;
        // Non-finite values anywhere.
        if self.force_stats.non_finite
            || !self.last.max_speed.is_finite()
            || !self.dt.dt.is_finite()
        {
            let bad = (0..p.len()).into_par_iter().find_first(|&i| {
                !(p.pos[i].iter().all(|v| v.is_finite())
                    && p.vel[i].iter().all(|v| v.is_finite())
                    && p.acc[i].iter().all(|v| v.is_finite())
                    && p.n[i].is_finite()
                    && p.p[i].is_finite())
            });
            let i = bad.unwrap_or(0);
            let quantity = if p.is_empty() {
                "time step"
            } else if !p.pos[i].iter().all(|v| v.is_finite()) {
                "position"
            } else if !p.vel[i].iter().all(|v| v.is_finite()) {
                "velocity"
            } else if !p.acc[i].iter().all(|v| v.is_finite()) {
                "acceleration"
            } else if !p.n[i].is_finite() {
                "number density"
            } else {
                "pressure"
            };
            return Err(GuardError::NonFinite {
                quantity,
                step: self.step,
                time: self.time,
                id: p.id.get(i).copied().unwrap_or(0),
                position: p.pos.get(i).map(fmt_vec).unwrap_or_default(),
            }
            .into());
        }
        let dev = self.density_stats;
        self.last.max_density_deviation = dev.0;
        if dev.0 > g.max_density_deviation {
            let i = dev.1;
            return Err(GuardError::DensityExcursion {
                step: self.step,
                time: self.time,
                id: p.id[i],
                position: fmt_vec(&p.pos[i]),
                deviation: p.n[i] / self.n0 - 1.0,
                bound: g.max_density_deviation,
            }
            .into());
        }
        if self.last.max_speed > g.max_mach * self.c_max {
            // The fastest non-solid particle (first of equals, for any thread count; the
            // maximum was taken as the square root of the largest |v|², so this is exact).
            let vmax = self.last.max_speed;
            let i = (0..p.len())
                .into_par_iter()
                .find_first(|&i| p.kind[i] != Kind::Solid && p.vel[i].norm_squared().sqrt() >= vmax)
                .unwrap_or(0);
            return Err(GuardError::SpeedExcursion {
                step: self.step,
                time: self.time,
                id: p.id[i],
                position: fmt_vec(&p.pos[i]),
                speed: self.last.max_speed,
                mach: self.last.max_speed / self.c_max,
                bound: g.max_mach,
            }
            .into());
        }
        if g.max_kinetic_energy.is_finite() && self.step.is_multiple_of(ENERGY_CHECK_EVERY) {
            let kinetic = crate::diagnostics::kinetic_energy(p);
            if kinetic > g.max_kinetic_energy {
                return Err(GuardError::EnergyExcursion {
                    step: self.step,
                    time: self.time,
                    kinetic,
                    bound: g.max_kinetic_energy,
                }
                .into());
            }
        }
        if self.cfg.time_step.dt_min > 0.0 && self.dt.dt < self.cfg.time_step.dt_min {
            return Err(GuardError::TimeStepCollapse {
                step: self.step,
                time: self.time,
                dt: self.dt.dt,
                dt_min: self.cfg.time_step.dt_min,
                limit: self.dt.limit.name(),
            }
            .into());
        }
        if let Some(oracle) = &self.oracle
            && g.penetration_check_every > 0
            && self.step.is_multiple_of(g.penetration_check_every)
        {
            let allowed = g.max_penetration;
            let hit = (0..p.len()).into_par_iter().find_first(|&i| {
                p.kind[i] == Kind::Fluid && oracle.signed_distance(&p.pos[i]) < -allowed
            });
            if let Some(i) = hit {
                return Err(GuardError::SolidPenetration {
                    step: self.step,
                    time: self.time,
                    id: p.id[i],
                    position: fmt_vec(&p.pos[i]),
                    depth: -oracle.signed_distance(&p.pos[i]),
                    allowed,
                }
                .into());
            }
        }
        Ok(())
    }

    /// Recompute neighbours, number densities, pressures, wall values and accelerations from
    /// the current positions and velocities.
    pub fn compute_forces(&mut self) -> Result<(), CoreError> {
        match self.cfg.kernel {
            KernelKind::Quintic => self.passes(Quintic::<D>::new(self.cfg.h)?),
            KernelKind::WendlandC2 => self.passes(WendlandC2::<D>::new(self.cfg.h)?),
            KernelKind::CubicSpline => self.passes(CubicSpline::<D>::new(self.cfg.h)?),
        }
    }

    fn passes<K: Kernel<D>>(&mut self, kernel: K) -> Result<(), CoreError> {
        let t0 = Instant::now();
        let h = self.cfg.h;
        let domain = self.cfg.domain;
        // Wrap, reorder, halo, cells.
        if domain.any_periodic() {
            self.particles
                .pos
                .par_iter_mut()
                .for_each(|x| domain.wrap(x));
        }
        let n_owned = self.particles.len();
        self.cells.rebuild(
            &mut self.particles,
            &mut self.halo,
            &domain,
            h,
            &mut self.permute_scratch,
        )?;
        let t1 = Instant::now();

        // Number density and neighbour list; grow the list on overflow.
        let mut stride = self.list.stride.max(self.initial_stride());
        loop {
            self.list.reset(n_owned, stride);
            let p = &mut self.particles;
            let (pos, kind, n) = (&p.pos, &p.kind, &mut p.n[..n_owned]);
            let ok = match self.options.scan {
                Scan::Branchless => density_and_neighbours_simd(
                    &kernel,
                    pos,
                    kind,
                    &self.cells,
                    n,
                    &mut self.list,
                    self.options.simd,
                ),
                Scan::Branchy => density_and_neighbours_branchy(
                    &kernel,
                    pos,
                    kind,
                    &self.cells,
                    n,
                    &mut self.list,
                ),
            };
            if ok {
                break;
            }
            stride = stride * 3 / 2 + 8;
        }
        // EOS for non-solid owned particles, with the density-excursion statistics.
        let n0 = self.n0;
        let eos = self.eos;
        {
            let p = &mut self.particles;
            let (n, pr, kind, phase) = (&p.n[..n_owned], &mut p.p[..n_owned], &p.kind, &p.phase);
            self.density_stats = pr
                .par_chunks_mut(CHUNK)
                .enumerate()
                .map(|(c, pc)| {
                    let mut best = (0.0f64, usize::MAX);
                    for (k, pi) in pc.iter_mut().enumerate() {
                        let i = c * CHUNK + k;
                        if kind[i] == Kind::Solid {
                            continue;
                        }
                        let ratio = n[i] / n0;
                        // Phases were validated: non-solid particles have an EOS.
                        *pi = eos[phase[i] as usize].map_or(0.0, |e| e.pressure(ratio));
                        let dev = (ratio - 1.0).abs();
                        if dev > best.0 || !dev.is_finite() {
                            best = (if dev.is_finite() { dev } else { f64::INFINITY }, i);
                        }
                    }
                    best
                })
                .reduce(
                    || (0.0, usize::MAX),
                    |a, b| {
                        if b.0 > a.0 || (b.0 == a.0 && b.1 < a.1) {
                            b
                        } else {
                            a
                        }
                    },
                );
            if self.density_stats.1 == usize::MAX {
                self.density_stats = (0.0, 0);
            }
        }
        self.halo.sync_scalars(&mut self.particles);
        let t2 = Instant::now();

        // Wall pressure and velocity of solids.
        if self.cfg.phases.has_solid() {
            self.wall_p.clear();
            self.wall_p.resize(n_owned, 0.0);
            self.wall_n.clear();
            self.wall_n.resize(n_owned, 0.0);
            self.wall_v.clear();
            self.wall_v.resize(n_owned, Vector::<D>::zeros());
            let params = WallParams {
                g: self.cfg.body_force,
                n0,
                velocity: self.cfg.wall_velocity,
            };
            let p = &self.particles;
            let inputs = WallInputs {
                pos: &p.pos,
                vel: &p.vel,
                mass: &p.mass,
                n: &p.n,
                kind: &p.kind,
                vel_prescribed: &p.vel_prescribed[..n_owned],
            };
            extrapolate(
                &kernel,
                &params,
                &inputs,
                &p.p,
                &self.list,
                &mut self.wall_p,
                &mut self.wall_n,
                &mut self.wall_v,
            );
            let p = &mut self.particles;
            for i in 0..n_owned {
                if p.kind[i] == Kind::Solid {
                    p.p[i] = self.wall_p[i];
                    p.n[i] = self.wall_n[i];
                    p.vel[i] = self.wall_v[i];
                }
            }
            self.halo.sync_all(&mut self.particles);
        }

        // Accelerations, dispatched once on the terms the scene has.
        let pairwise = self.cfg.phases.has_pairwise() || self.force_all_terms;
        let viscous = self.nu_max > 0.0 || self.force_all_terms;
        let params = ForceParams {
            g: self.cfg.body_force,
            visc: &self.cfg.phases.visc,
            s: &self.cfg.phases.s,
        };
        let list = &self.list;
        // The in-run shift of this step (Δt = `shift_dt`), fused into the blocked force pass
        // or, with another force loop, computed by the separate pass below.
        let run_shift = if self.shift_dt > 0.0 {
            if self.shift_cap == 0.0 {
                self.shift_cap =
                    1.0 / crate::physics::particle_shifting::stiffest_mode(&kernel, self.cfg.dx);
            }
            // Both passes write every entry: only the length needs setting.
            self.shift.resize(n_owned, Vector::<D>::zeros());
            Some(RunShift {
                coef: self.cfg.shifting * h * self.shift_dt,
                cap: self.shift_cap,
                max_shift: crate::physics::particle_shifting::MAX_RUN_SHIFT * self.cfg.dx,
            })
        } else {
            None
        };
        // Fused where the blocked loop runs and the option allows it; otherwise the separate
        // pass after the forces.
        let fused = run_shift
            .filter(|_| self.options.fused_shift && self.options.force_loop == ForceLoop::Blocked);
        // The repulsive core: fused into the blocked loop where it has the pair-wise term and
        // the option allows it; otherwise the separate pass after the forces.
        let core_fused = self.cfg.repulsive_core > 0.0
            && pairwise
            && self.options.fused_core
            && self.options.force_loop == ForceLoop::Blocked;
        if self.options.force_loop == ForceLoop::Blocked {
            // Packed force inputs over all particles (owned and ghosts).
            let p = &self.particles;
            self.packed.clear();
            self.packed.resize(p.len(), PackedParticle::default());
            self.packed
                .par_chunks_mut(CHUNK)
                .enumerate()
                .for_each(|(c, out)| {
                    let i0 = c * CHUNK;
                    for (k, o) in out.iter_mut().enumerate() {
                        let i = i0 + k;
                        *o = PackedParticle::new(
                            &p.pos[i], &p.vel[i], p.p[i], p.n[i], p.phase[i], p.kind[i], n0,
                        );
                    }
                });
            let p = &mut self.particles;
            let (kind, mass) = (&p.kind[..n_owned], &p.mass[..n_owned]);
            let acc = &mut p.acc[..n_owned];
            let packed = &self.packed;
            let simd = self.options.simd;
            let shift = fused.as_ref().map(|rs| (rs, &mut self.shift[..]));
            let core = if core_fused {
                self.cfg.repulsive_core
            } else {
                0.0
            };
            self.force_stats = match (pairwise, viscous) {
                (true, true) => accelerations_packed::<K, D, true, true>(
                    &kernel, &params, packed, kind, mass, list, acc, shift, core, simd,
                ),
                (true, false) => accelerations_packed::<K, D, true, false>(
                    &kernel, &params, packed, kind, mass, list, acc, shift, core, simd,
                ),
                (false, true) => accelerations_packed::<K, D, false, true>(
                    &kernel, &params, packed, kind, mass, list, acc, shift, core, simd,
                ),
                (false, false) => accelerations_packed::<K, D, false, false>(
                    &kernel, &params, packed, kind, mass, list, acc, shift, core, simd,
                ),
            };
        } else {
            // P/n² and 1/n over all particles, separate arrays.
            let p = &self.particles;
            self.p_over_n2.clear();
            self.p_over_n2
                .extend(p.p.iter().zip(&p.n).map(|(&pr, &n)| pr / (n * n)));
            self.inv_n.clear();
            self.inv_n.extend(p.n.iter().map(|&n| 1.0 / n));
            let p = &mut self.particles;
            let acc = &mut p.acc[..n_owned];
            let inp = ForceInputs {
                pos: &p.pos,
                vel: &p.vel,
                p_over_n2: &self.p_over_n2,
                inv_n: &self.inv_n,
                phase: &p.phase,
                kind: &p.kind,
                mass: &p.mass[..n_owned],
            };
            self.force_stats = match (self.options.force_loop, pairwise, viscous) {
                (ForceLoop::Generic, _, _) => accelerations_generic::<K, D>(
                    &kernel, &params, &inp, list, acc, pairwise, viscous,
                ),
                (_, true, true) => {
                    accelerations::<K, D, true, true>(&kernel, &params, &inp, list, acc)
                }
                (_, true, false) => {
                    accelerations::<K, D, true, false>(&kernel, &params, &inp, list, acc)
                }
                (_, false, true) => {
                    accelerations::<K, D, false, true>(&kernel, &params, &inp, list, acc)
                }
                (_, false, false) => {
                    accelerations::<K, D, false, false>(&kernel, &params, &inp, list, acc)
                }
            };
        }
        if self.cfg.repulsive_core > 0.0 && !core_fused {
            let p = &mut self.particles;
            self.force_stats = crate::physics::repulsive_core::add_core_accelerations(
                &p.pos,
                &p.kind,
                &p.mass[..n_owned],
                &self.list,
                h,
                self.cfg.repulsive_core,
                &mut p.acc[..n_owned],
            );
        }
        let t3 = Instant::now();
        if let (Some(rs), None) = (&run_shift, &fused) {
            // The separate shift pass (the fused one's oracle), 1/n with the solids at n₀.
            let p = &self.particles;
            self.shift_points.clear();
            self.shift_points.resize(
                p.len(),
                crate::physics::particle_shifting::ShiftPoint::default(),
            );
            self.shift_points
                .par_chunks_mut(CHUNK)
                .enumerate()
                .for_each(|(c, out)| {
                    for (k, o) in out.iter_mut().enumerate() {
                        let i = c * CHUNK + k;
                        let n = if p.kind[i] == Kind::Solid { n0 } else { p.n[i] };
                        *o = crate::physics::particle_shifting::ShiftPoint::new(
                            &p.pos[i],
                            1.0 / n,
                            p.phase[i],
                            p.kind[i],
                        );
                    }
                });
            crate::physics::particle_shifting::run_shifts(
                &kernel,
                &self.shift_points,
                &p.vel[..n_owned],
                &p.kind[..n_owned],
                &self.list,
                rs,
                self.options.simd,
                &mut self.shift,
            );
        }
        self.halo.strip(&mut self.particles);
        let t4 = Instant::now();
        self.timers.neighbour_search += t1 - t0;
        self.timers.density += t2 - t1;
        self.timers.forces += t3 - t2;
        self.timers.shifting += t4 - t3;
        Ok(())
    }

    fn initial_stride(&self) -> usize {
        let per = crate::dim::support_volume(D, self.cfg.h) / self.cfg.dx.powi(D as i32);
        (per * 1.5).ceil() as usize + 8
    }
}
