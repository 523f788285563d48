//! Typed errors of the core.
use thiserror::Error;

/// Errors raised while setting up or advancing a simulation.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum CoreError {
    /// Only 1, 2 and 3 dimensions have kernel normalisations.
    #[error("unsupported dimension {0}: pfsph supports 1, 2 and 3 dimensions")]
    Dimension(usize),
    /// A parameter has a value outside its valid range.
    #[error("invalid parameter `{name}` = {value}: {expected}")]
    InvalidParameter {
        /// Parameter name, as the user knows it.
        name: String,
        /// The offending value, formatted.
        value: String,
        /// What was expected.
        expected: String,
    },
    /// A particle array has a length different from the others.
    #[error("particle array `{name}` has length {len}, expected {expected}")]
    ArrayLength {
        /// Array name.
        name: &'static str,
        /// Its length.
        len: usize,
        /// The particle count.
        expected: usize,
    },
    /// A particle refers to a phase that the phase table does not define.
    #[error("particle {id} has phase {phase}, but only {count} phases are defined")]
    UnknownPhase {
        /// Particle id.
        id: u64,
        /// Its phase index.
        phase: u8,
        /// Number of defined phases.
        count: usize,
    },
    /// A stability guard stopped the run.
    #[error(transparent)]
    Guard(#[from] GuardError),
}

/// What a stability guard found. Each variant names the limit, the particle and the step.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum GuardError {
    /// A position, velocity, acceleration, density or pressure became NaN or infinite.
    #[error(
        "non-finite {quantity} at step {step} (t = {time:.6e} s) on particle id {id} at {position}: \
         the time step is probably too large for the forces in the scene"
    )]
    NonFinite {
        /// The quantity that went non-finite.
        quantity: &'static str,
        /// Step number at which it was detected.
        step: u64,
        /// Physical time (s).
        time: f64,
        /// Particle id.
        id: u64,
        /// Particle position, formatted.
        position: String,
    },
    /// A number-density excursion beyond the allowed bound (weak compressibility violated).
    #[error(
        "density excursion at step {step} (t = {time:.6e} s): particle id {id} at {position} has \
         n/n0 − 1 = {deviation:+.4} beyond the bound ±{bound}: the speed of sound is too low for the \
         flow or the time step too large"
    )]
    DensityExcursion {
        /// Step number.
        step: u64,
        /// Physical time (s).
        time: f64,
        /// Particle id.
        id: u64,
        /// Particle position, formatted.
        position: String,
        /// Relative deviation n/n0 − 1.
        deviation: f64,
        /// The bound that was exceeded.
        bound: f64,
    },
    /// A particle moving faster than the allowed fraction of the speed of sound.
    #[error(
        "speed excursion at step {step} (t = {time:.6e} s): particle id {id} at {position} moves at \
         {speed:.4e} m/s, Mach {mach:.3} beyond the bound {bound}: the flow is no longer weakly \
         compressible (a time step too large for the viscous or pair-wise force term, or forces \
         out of balance)"
    )]
    SpeedExcursion {
        /// Step number.
        step: u64,
        /// Physical time (s).
        time: f64,
        /// Particle id.
        id: u64,
        /// Particle position, formatted.
        position: String,
        /// Its speed (m/s).
        speed: f64,
        /// |v|/c.
        mach: f64,
        /// The bound that was exceeded.
        bound: f64,
    },
    /// Kinetic energy beyond what the initial state can release (no energy input).
    #[error(
        "energy excursion at step {step} (t = {time:.6e} s): the kinetic energy {kinetic:.4e} \
         J/m^(3-D) exceeds {bound:.4e}, the bound set by the initial kinetic energy plus all the \
         interfacial energy the scene can release (guards.max_energy_ratio times that, in a scene \
         without body force, inflow or moving walls): energy is being created, an \
         explicit-integration instability (a time step too large for the pair-wise force or \
         viscous term)"
    )]
    EnergyExcursion {
        /// Step number.
        step: u64,
        /// Physical time (s).
        time: f64,
        /// Kinetic energy of the non-solid particles (J, or J/m in 2D).
        kinetic: f64,
        /// The bound that was exceeded (same unit).
        bound: f64,
    },
    /// A fluid particle penetrated a solid deeper than allowed.
    #[error(
        "particle id {id} entered a solid at step {step} (t = {time:.6e} s): at {position} it is \
         {depth:.3e} m inside the solid surface (allowed {allowed:.3e} m)"
    )]
    SolidPenetration {
        /// Step number.
        step: u64,
        /// Physical time (s).
        time: f64,
        /// Particle id.
        id: u64,
        /// Particle position, formatted.
        position: String,
        /// Penetration depth (m).
        depth: f64,
        /// Allowed depth (m).
        allowed: f64,
    },
    /// The time step collapsed below the allowed minimum.
    #[error(
        "time step collapsed at step {step} (t = {time:.6e} s): Δt = {dt:.3e} s below the minimum \
         {dt_min:.3e} s, set by the {limit} limit"
    )]
    TimeStepCollapse {
        /// Step number.
        step: u64,
        /// Physical time (s).
        time: f64,
        /// The time step (s).
        dt: f64,
        /// The minimum allowed (s).
        dt_min: f64,
        /// Which limit set it.
        limit: &'static str,
    },
}
