//! The scene format, version 1: plain serde structs, every unknown key rejected.
//!
//! SI units throughout: lengths in m, times in s, densities in kg/m³, viscosities in Pa·s,
//! surface tension in N/m, accelerations in m/s², pressures in Pa. A 2D scene is a slice of
//! unit depth. The reference for users is `docs/scene_format.md`; every field below carries
//! its unit and default.

use pfsph_geometry::MediumSpec;
use serde::{Deserialize, Serialize};

/// The current scene-format version.
pub const SCENE_VERSION: u32 = 1;

/// A complete scene.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scene {
    /// Format version; must be 1.
    pub version: u32,
    /// Short name (defaults to the file stem).
    #[serde(default)]
    pub name: Option<String>,
    /// Free text.
    #[serde(default)]
    pub description: Option<String>,
    /// The simulation box.
    #[serde(default)]
    pub domain: DomainSpec,
    /// Particle spacing, kernel and support.
    pub resolution: ResolutionSpec,
    /// Fluid phases, in order (the first is the resident/wetting fluid unless `interface`
    /// says otherwise).
    #[serde(rename = "fluid")]
    pub fluids: Vec<FluidSpec>,
    /// Solids: a porous medium and/or flat walls.
    #[serde(default)]
    pub geometry: GeometrySpec,
    /// Initial placement of fluids: later regions override earlier ones; everything not in
    /// a region holds the first fluid.
    #[serde(default, rename = "region")]
    pub regions: Vec<RegionSpec>,
    /// Interfacial tension and contact angle, calibrated into pair-wise forces.
    #[serde(default)]
    pub interface: Option<InterfaceSpec>,
    /// Wall treatment and moving walls.
    #[serde(default)]
    pub walls: WallsSpec,
    /// Uniform body force g (m/s²), one component per axis.
    #[serde(default)]
    pub body_force: Option<Vec<f64>>,
    /// Prescribed-flux inlet and outlet.
    #[serde(default)]
    pub inflow: Option<InflowSpec>,
    /// Speed of sound.
    #[serde(default)]
    pub sound: SoundSpec,
    /// Run length.
    pub time: TimeSpec,
    /// Time-step safety factors.
    #[serde(default)]
    pub time_step: TimeStepSpec,
    /// Particle shifting during the run.
    #[serde(default)]
    pub shifting: ShiftingSpec,
    /// Stability guards.
    #[serde(default)]
    pub guards: GuardSpec,
    /// What is written and how often.
    #[serde(default)]
    pub output: OutputSpec,
    /// Analytical checks reported in `summary.json`.
    #[serde(default)]
    pub validation: Vec<ValidationSpec>,
    /// Drainage: stop rule and pattern analysis during the run.
    #[serde(default)]
    pub drainage: Option<DrainageSpec>,
}

/// `[drainage]`: a non-wetting fluid injected into a wetting-saturated medium.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DrainageSpec {
    /// After breakthrough, run on for this fraction of the breakthrough time (default 0.1).
    #[serde(default = "default_margin")]
    pub margin: f64,
    /// Stop when this many pore volumes of the porous region have been injected (default 2).
    #[serde(default = "default_max_pv")]
    pub max_pore_volumes: f64,
    /// Time between pattern analyses (s); default time.end / 40.
    #[serde(default)]
    pub analysis_every: Option<f64>,
}

fn default_margin() -> f64 {
    0.1
}
fn default_max_pv() -> f64 {
    2.0
}

/// `[domain]`: the box. For scenes with a `[geometry.medium]` the box comes from the medium
/// and `min`/`max` must be omitted.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DomainSpec {
    /// Lower corner (m); its length sets the dimension (2 or 3).
    #[serde(default)]
    pub min: Option<Vec<f64>>,
    /// Upper corner (m).
    #[serde(default)]
    pub max: Option<Vec<f64>>,
    /// Periodic axes (default: none).
    #[serde(default)]
    pub periodic: Option<Vec<bool>>,
}

/// `[resolution]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ResolutionSpec {
    /// Particle spacing Δx (m).
    pub dx: f64,
    /// Support radius in units of Δx (default 4; 3–5 is the useful range).
    #[serde(default = "default_h_over_dx")]
    pub h_over_dx: f64,
    /// Kernel: "quintic" (default), "wendland_c2", "cubic_spline".
    #[serde(default = "default_kernel")]
    pub kernel: String,
    /// Viscosity mean between unlike fluids: "arithmetic" (default) or "harmonic".
    #[serde(default = "default_mean")]
    pub viscosity_mean: String,
}

fn default_h_over_dx() -> f64 {
    4.0
}
fn default_kernel() -> String {
    "quintic".into()
}
fn default_mean() -> String {
    "arithmetic".into()
}

/// `[[fluid]]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FluidSpec {
    /// Name used by regions, the interface and the inlet.
    pub name: String,
    /// Rest density ρ₀ (kg/m³).
    pub density: f64,
    /// Dynamic viscosity μ (Pa·s). Give this or `viscosity_ratio`.
    #[serde(default)]
    pub viscosity: Option<f64>,
    /// Viscosity as a multiple of the first fluid's (dimensionless; e.g. the viscosity ratio
    /// M = μ_d/μ_r for an injected fluid).
    #[serde(default)]
    pub viscosity_ratio: Option<f64>,
    /// Equation of state: "tait" (default) or "linear".
    #[serde(default = "default_eos")]
    pub eos: String,
    /// Tait exponent γ (default 7).
    #[serde(default = "default_gamma")]
    pub gamma: f64,
    /// Speed of sound c (m/s); computed from the scene's scales if omitted.
    #[serde(default)]
    pub sound_speed: Option<f64>,
    /// Background pressure (Pa); default 0 for one fluid, and 12 σ/h with an interface
    /// (the pair-wise cohesion needs it: docs/calibration.md).
    #[serde(default)]
    pub background_pressure: Option<f64>,
}

fn default_eos() -> String {
    "tait".into()
}
fn default_gamma() -> f64 {
    7.0
}

/// `[geometry]`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GeometrySpec {
    /// A porous medium from pfsph-geometry (micromodel preset, lattices, packings, images).
    #[serde(default)]
    pub medium: Option<MediumSpec>,
    /// Faces of the box closed by flat solid walls, e.g. `["y-", "y+"]`. The walls lie outside
    /// the box, at least h deep.
    #[serde(default)]
    pub walls: Vec<String>,
    /// How lattice points of the pore space near a curved solid surface are placed
    /// (pfsph-geometry `SurfaceRule`: `{ rule = "compress" }` (default), `{ rule = "nudge" }`
    /// or `{ rule = "drop" }`).
    #[serde(default)]
    pub surface_rule: Option<pfsph_geometry::SurfaceRule>,
}

/// `[[region]]`: where a fluid sits initially, tagged by `shape`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "shape", rename_all = "snake_case", deny_unknown_fields)]
pub enum RegionSpec {
    /// Axis-aligned box `min ≤ x ≤ max` (m).
    Rectangle {
        /// The fluid's name.
        fluid: String,
        /// Lower corner (m).
        min: Vec<f64>,
        /// Upper corner (m).
        max: Vec<f64>,
    },
    /// Disc (2D) or ball (3D) `|x − center| < radius` (m).
    Circle {
        /// The fluid's name.
        fluid: String,
        /// Centre (m).
        center: Vec<f64>,
        /// Radius (m).
        radius: f64,
    },
    /// Half-space `(x − point)·normal > 0`: the normal points into the region.
    HalfPlane {
        /// The fluid's name.
        fluid: String,
        /// A point on the boundary (m).
        point: Vec<f64>,
        /// Normal pointing into the region.
        normal: Vec<f64>,
    },
}

impl RegionSpec {
    /// The fluid the region holds.
    pub fn fluid(&self) -> &str {
        match self {
            RegionSpec::Rectangle { fluid, .. }
            | RegionSpec::Circle { fluid, .. }
            | RegionSpec::HalfPlane { fluid, .. } => fluid,
        }
    }

    /// Whether `x` (m) lies in the region.
    pub fn contains(&self, x: &[f64]) -> bool {
        match self {
            RegionSpec::Rectangle { min, max, .. } => x
                .iter()
                .zip(min.iter().zip(max))
                .all(|(x, (a, b))| x >= a && x <= b),
            RegionSpec::Circle { center, radius, .. } => {
                x.iter()
                    .zip(center)
                    .map(|(x, c)| (x - c) * (x - c))
                    .sum::<f64>()
                    < radius * radius
            }
            RegionSpec::HalfPlane { point, normal, .. } => {
                x.iter()
                    .zip(point.iter().zip(normal))
                    .map(|(x, (p, n))| (x - p) * n)
                    .sum::<f64>()
                    > 0.0
            }
        }
    }
}

/// `[interface]`: σ and θ, turned into pair-wise force strengths by pfsph-calibrate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InterfaceSpec {
    /// Interfacial tension σ (N/m).
    pub sigma: f64,
    /// Static contact angle θ measured through the wetting fluid (degrees, 0–180).
    #[serde(default = "default_theta")]
    pub theta_deg: f64,
    /// Name of the wetting fluid (default: the first fluid).
    #[serde(default)]
    pub wetting: Option<String>,
    /// Name of the non-wetting fluid (default: the second fluid).
    #[serde(default)]
    pub nonwetting: Option<String>,
    /// Which calibration to apply: "analytical" (continuum mean-field map), "lattice"
    /// (lattice-sum prefactor at the scene's h/Δx), "measured" (the correction measured by
    /// pfsph-calibrate at this h/Δx; an error where none is recorded) or "auto" (measured
    /// where recorded, lattice otherwise). Default "auto".
    #[serde(default = "default_calibration")]
    pub calibration: String,
    /// κ = s_nw/s_nn (= s_nw/s_ww) of the free-parameter convention, below 1 (default 0.5, the
    /// convention the recorded correction was measured with; any other κ uses the lattice-sum
    /// map without a correction).
    #[serde(default)]
    pub kappa: Option<f64>,
    /// Strength of a phase-blind repulsive core, in units of σ/Λ (Λ the calibration's
    /// lattice moment, so that the like-phase strength is s = σ/(2Λ(1 − κ)), 0.90 σ/Λ at
    /// the default κ): F = s_c max(cos(3πr/2h), 0) e_ij on a fluid particle from every
    /// neighbour, fluid of either phase or solid. Cancels from σ and θ in the mean field
    /// (pfsph-core `physics::repulsive_core`). Default 0 (none).
    #[serde(default)]
    pub repulsive_core: Option<f64>,
}

fn default_theta() -> f64 {
    90.0
}
fn default_calibration() -> String {
    "auto".into()
}

/// `[walls]`: how walls act on the fluid, and moving walls.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WallsSpec {
    /// Velocity of solid particles in the viscous term: "zero" (the wall's own velocity) or
    /// "extrapolated" (no-slip ghost velocity, Adami et al. 2012). Default "extrapolated".
    #[serde(default = "default_wall_velocity")]
    pub velocity: String,
    /// Walls moving tangentially at a constant velocity (Couette flow).
    #[serde(default)]
    pub moving: Vec<MovingWallSpec>,
}

impl Default for WallsSpec {
    fn default() -> Self {
        Self {
            velocity: default_wall_velocity(),
            moving: Vec::new(),
        }
    }
}

fn default_wall_velocity() -> String {
    "extrapolated".into()
}

/// `[[walls.moving]]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MovingWallSpec {
    /// Which wall, e.g. "y+".
    pub face: String,
    /// Its velocity (m/s), one component per axis.
    pub velocity: Vec<f64>,
}

/// `[inflow]`: prescribed-flux injection along +x through the `x-` face, outflow through `x+`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InflowSpec {
    /// The injected fluid's name.
    pub fluid: String,
    /// Inlet (plug) velocity (m/s). Give exactly one of `velocity`, `rate`,
    /// `pore_velocity`, `capillary_number`.
    #[serde(default)]
    pub velocity: Option<f64>,
    /// Volumetric rate per unit depth (m²/s) through the inlet.
    #[serde(default)]
    pub rate: Option<f64>,
    /// Mean pore (interstitial) velocity of the injected fluid in the medium (m/s).
    #[serde(default)]
    pub pore_velocity: Option<f64>,
    /// Target capillary number Ca = v μ_d / σ with v the mean pore velocity.
    #[serde(default)]
    pub capillary_number: Option<f64>,
    /// Velocity profile across the inlet: "uniform" (plug, the paper's; default),
    /// "parabolic", or "extrapolated" (the flux is prescribed, its distribution across the
    /// inlet follows the flow just downstream).
    #[serde(default = "default_profile")]
    pub profile: String,
    /// Outlet condition: "pressure" (characteristic outlet holding `outlet_pressure`: it
    /// absorbs acoustic waves, docs/boundary_conditions.md), "mass_balance" (outlet velocity
    /// set so that mass in = mass out) or "auto" (the default: "pressure" for one fluid,
    /// "mass_balance" with an interface, where the characteristic outlet let the water behind
    /// the last grains rarefy while the capillary barrier held the invader back).
    #[serde(default = "default_outlet")]
    pub outlet: String,
    /// Reference outlet pressure (Pa) for `outlet = "pressure"`; default: the background
    /// pressure of the resident fluid.
    #[serde(default)]
    pub outlet_pressure: Option<f64>,
}

fn default_outlet() -> String {
    "auto".into()
}
fn default_profile() -> String {
    "uniform".into()
}

/// `[sound]`: the speed of sound c from c² ≥ max(U²/δ, νU/(Lδ), σ/(ρLδ), |g|L/δ).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SoundSpec {
    /// Target relative density variation δ (default 0.01).
    #[serde(default = "default_delta")]
    pub delta: f64,
    /// Velocity scale U (m/s); estimated from the drivers of the flow if omitted.
    #[serde(default)]
    pub velocity: Option<f64>,
    /// Length scale L (m); the narrowest wall-to-wall distance (or the box) if omitted.
    #[serde(default)]
    pub length: Option<f64>,
}

impl Default for SoundSpec {
    fn default() -> Self {
        Self {
            delta: default_delta(),
            velocity: None,
            length: None,
        }
    }
}

fn default_delta() -> f64 {
    0.01
}

/// `[time]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimeSpec {
    /// End time (s).
    pub end: f64,
    /// Stop after this many steps even before `end` (optional).
    #[serde(default)]
    pub max_steps: Option<u64>,
    /// Damped relaxation steps before t = 0, letting particles sampled near curved walls
    /// settle, by particle shifting (default 30 iterations with a porous medium, 0 otherwise).
    #[serde(default)]
    pub relaxation_steps: Option<u64>,
}

/// `[time_step]`: Δt = min(C_a h/(c+|v|), C_v h²/ν, C_f √(h/|a|)).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimeStepSpec {
    /// Acoustic factor C_a.
    #[serde(default = "default_acoustic")]
    pub acoustic: f64,
    /// Viscous factor C_v.
    #[serde(default = "default_viscous")]
    pub viscous: f64,
    /// Force factor C_f.
    #[serde(default = "default_force")]
    pub force: f64,
    /// Upper bound on Δt (s).
    #[serde(default)]
    pub max: Option<f64>,
    /// Fixed Δt (s) instead of the adaptive one.
    #[serde(default)]
    pub fixed: Option<f64>,
}

impl Default for TimeStepSpec {
    fn default() -> Self {
        Self {
            acoustic: default_acoustic(),
            viscous: default_viscous(),
            force: default_force(),
            max: None,
            fixed: None,
        }
    }
}

fn default_acoustic() -> f64 {
    pfsph_defaults::ACOUSTIC
}
fn default_viscous() -> f64 {
    pfsph_defaults::VISCOUS
}
fn default_force() -> f64 {
    pfsph_defaults::FORCE
}

/// Default safety factors (mirror `pfsph_core::timestep::TimeStepConfig::default`).
pub mod pfsph_defaults {
    /// Acoustic factor.
    pub const ACOUSTIC: f64 = 0.1;
    /// Viscous factor.
    pub const VISCOUS: f64 = 0.015;
    /// Force factor.
    pub const FORCE: f64 = 0.15;
}

/// `[shifting]`: particle shifting during the run, δr_i = −A h |v_i| Δt ∇C_i after every
/// step (Lind et al. 2012; `pfsph_core::physics::particle_shifting`), tangential to the
/// fluid-fluid interface where a particle sees the other fluid.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShiftingSpec {
    /// The coefficient A (dimensionless, 0 to 10; default 0: no shifting).
    #[serde(default)]
    pub coefficient: f64,
}

/// `[guards]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GuardSpec {
    /// Largest allowed |n/n₀ − 1| (default 0.1).
    #[serde(default = "default_density_dev")]
    pub max_density_deviation: f64,
    /// Allowed penetration of a fluid particle into a solid, in units of Δx (default 0.5).
    #[serde(default = "default_penetration")]
    pub max_penetration_over_dx: f64,
    /// Check penetration every this many steps (default 20; 0 = never).
    #[serde(default = "default_penetration_every")]
    pub penetration_check_every: u64,
    /// Largest allowed Mach number |v|/c of a fluid particle (default 0.5).
    #[serde(default = "default_max_mach")]
    pub max_mach: f64,
    /// The energy guard: in a scene without body force, inflow or moving walls, the run
    /// stops when the kinetic energy exceeds this many times the initial kinetic energy plus
    /// the interfacial energy the initial state can release (default 2).
    #[serde(default = "default_max_energy_ratio")]
    pub max_energy_ratio: f64,
}

impl Default for GuardSpec {
    fn default() -> Self {
        Self {
            max_density_deviation: default_density_dev(),
            max_penetration_over_dx: default_penetration(),
            penetration_check_every: default_penetration_every(),
            max_mach: default_max_mach(),
            max_energy_ratio: default_max_energy_ratio(),
        }
    }
}

fn default_max_energy_ratio() -> f64 {
    2.0
}

fn default_max_mach() -> f64 {
    0.5
}

fn default_density_dev() -> f64 {
    0.1
}
fn default_penetration() -> f64 {
    0.5
}
fn default_penetration_every() -> u64 {
    20
}

/// `[output]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputSpec {
    /// Time between snapshots (s); omit for the final state only.
    #[serde(default)]
    pub every: Option<f64>,
    /// Snapshot formats: any of "hdf5" (with XDMF), "vtk", "png". Default ["hdf5"].
    #[serde(default = "default_formats")]
    pub formats: Vec<String>,
    /// Steps between rows of the CSV time series (default 100).
    #[serde(default = "default_series_every")]
    pub series_every_steps: u64,
    /// Steps between checkpoints (default 10000; 0 = only on interruption and at the end).
    #[serde(default = "default_checkpoint_every")]
    pub checkpoint_every_steps: u64,
    /// PNG frame pixel size in units of Δx (default 1).
    #[serde(default = "default_png_pixel")]
    pub png_pixel_over_dx: f64,
}

impl Default for OutputSpec {
    fn default() -> Self {
        Self {
            every: None,
            formats: default_formats(),
            series_every_steps: default_series_every(),
            checkpoint_every_steps: default_checkpoint_every(),
            png_pixel_over_dx: default_png_pixel(),
        }
    }
}

fn default_formats() -> Vec<String> {
    vec!["hdf5".into()]
}
fn default_series_every() -> u64 {
    100
}
fn default_checkpoint_every() -> u64 {
    10000
}
fn default_png_pixel() -> f64 {
    1.0
}

/// `[[validation]]`: an analytical check evaluated during or after the run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum ValidationSpec {
    /// Body-force plane Poiseuille flow between walls at the `y-` and `y+` faces: the velocity
    /// profile against the series solution of Morris, Fox & Zhu (1997) at `times` and at the
    /// end (steady).
    Poiseuille {
        /// Times (s) of the start-up checks.
        #[serde(default)]
        times: Vec<f64>,
        /// Tolerance on the relative L2 error during start-up (default 0.02).
        #[serde(default = "default_tol_transient")]
        tolerance_transient: f64,
        /// Tolerance on the relative L2 error at the end (default 0.01).
        #[serde(default = "default_tol_steady")]
        tolerance_steady: f64,
    },
    /// Plane Couette flow driven by a moving `y+` wall, against the series solution.
    Couette {
        /// Times (s) of the start-up checks.
        #[serde(default)]
        times: Vec<f64>,
        /// Tolerance on the relative L2 error during start-up (default 0.02).
        #[serde(default = "default_tol_transient")]
        tolerance_transient: f64,
        /// Tolerance on the relative L2 error at the end (default 0.01).
        #[serde(default = "default_tol_steady")]
        tolerance_steady: f64,
    },
    /// Static drop of the non-wetting fluid in the wetting one (periodic box): σ from the
    /// mechanical pressure jump (Laplace: ΔP = σ/R in 2D, 2σ/R in 3D) at the end against the
    /// interface's σ; spurious currents μ|v|max/σ sampled over the run; immiscibility.
    Laplace {
        /// Relative tolerance on σ (default 0.05).
        #[serde(default = "default_sigma_tol")]
        tolerance: f64,
        /// Bound on the spurious-current capillary number over the second half (default 1e-3).
        #[serde(default = "default_ca_tol")]
        max_capillary_number: f64,
    },
    /// Prescribed-flux channel: the mass flux through `sections` evenly spaced cross-sections
    /// (time-averaged over 40 samples after `start`) against the prescribed rate, the
    /// mid-channel profile against plane Poiseuille of the same mean, and the free-particle
    /// count over the run.
    ChannelFlux {
        /// Start of the averaging (s), after the start-up transient.
        start: f64,
        /// Number of cross-sections (default 5).
        #[serde(default = "default_sections")]
        sections: usize,
        /// Tolerance on the relative flux error (default 0.01).
        #[serde(default = "default_flux_tol")]
        tolerance_flux: f64,
        /// Tolerance on the relative L2 error of the profile (default 0.02).
        #[serde(default = "default_profile_tol")]
        tolerance_profile: f64,
        /// Tolerance on the relative change of the particle count (default 0.02).
        #[serde(default = "default_count_tol")]
        tolerance_count: f64,
    },
    /// Injection of one fluid into another: the mean front position against the mass
    /// balance Q t / W at `times`.
    InjectionFront {
        /// Times (s).
        times: Vec<f64>,
        /// Tolerance on the relative error (default 0.02).
        #[serde(default = "default_profile_tol")]
        tolerance: f64,
    },
    /// Darcy permeability of the medium, k = μ U_D L/ΔP, time-averaged over 40 samples after
    /// `start`, against `reference` (m²).
    Permeability {
        /// Start of the averaging (s).
        start: f64,
        /// Reference permeability (m²), e.g. Gebart (1992) for square arrays of cylinders.
        reference: f64,
        /// Relative tolerance (default 0.25).
        #[serde(default = "default_k_tol")]
        tolerance: f64,
    },
    /// Sessile drops of `drop` on the wall at `wall`: contact angle through the wetting fluid
    /// from a circle fit of the interface, per drop and averaged over the drops, against the
    /// interface's θ.
    ContactAngle {
        /// The drop fluid's name.
        drop: String,
        /// The wall face the drops sit on (default "y-").
        #[serde(default = "default_wall_face")]
        wall: String,
        /// Tolerance on the mean angle (degrees, default 5).
        #[serde(default = "default_theta_tol")]
        tolerance_deg: f64,
    },
}

fn default_sections() -> usize {
    5
}
fn default_flux_tol() -> f64 {
    0.01
}
fn default_profile_tol() -> f64 {
    0.02
}
fn default_count_tol() -> f64 {
    0.02
}
fn default_k_tol() -> f64 {
    0.25
}

fn default_wall_face() -> String {
    "y-".into()
}

/// Tolerances of the static-drop check.
fn default_sigma_tol() -> f64 {
    0.05
}
fn default_ca_tol() -> f64 {
    1e-3
}
fn default_theta_tol() -> f64 {
    5.0
}

fn default_tol_transient() -> f64 {
    0.02
}
fn default_tol_steady() -> f64 {
    0.01
}
