//! What the measurement scenes share: fluid properties, numerics and the phase table.
//!
//! The calibration is a property of the dimensionless numbers h/Δx, κ, the particle
//! arrangement and the numerics (speed of sound, time-step factors, background pressure),
//! not of ρ and μ: the harnesses therefore use the user's σ and Δx (the strengths depend on
//! them through n and h) and choose ρ and μ so that the drop relaxes in few steps. The
//! viscosity is set by the Ohnesorge number at the particle scale, Oh_h = μ/√(ρσh), and the
//! speed of sound by c² = f_c σ/(ρ h δ) (Morris 2000: c² ≥ σ/(ρLδ) with L = h, the
//! shortest capillary length of the scene).

use crate::analytical_map::Strengths;
use crate::error::CalibrateError;
use pfsph_core::eos::{Eos, Tait};
use pfsph_core::kernel::KernelKind;
use pfsph_core::phases::{Phase, PhaseTable, ViscosityMean};
use pfsph_core::timestep::TimeStepConfig;
use serde::Serialize;

/// Default Ohnesorge number μ_w/√(ρσh) of the static drops: about critically damped
/// shape oscillations (docs/calibration.md).
pub const DROP_OHNESORGE: f64 = 1.0;
/// Default Ohnesorge number of the sessile drops: contact-line motion is viscosity-limited,
/// so the sessile drops use a low viscosity (docs/calibration.md).
pub const SESSILE_OHNESORGE: f64 = 0.001;
/// Default background pressure in units of σ/h: about twice the magnitude of the cohesive
/// pair-wise virial at κ = 0.5 (≈ −6.3 σ/h). Without it the particles rearrange in
/// avalanches and the pressure jump fluctuates by 15–25 %; at 12 σ/h the spurious currents
/// of a relaxed drop decay monotonically (docs/calibration.md).
pub const BACKGROUND: f64 = 12.0;

/// Phase indices of the harness scenes.
pub const WETTING: u8 = 0;
/// Non-wetting phase index.
pub const NONWETTING: u8 = 1;
/// Solid phase index.
pub const SOLID: u8 = 2;

/// Fluid properties and numerics of a measurement scene.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HarnessParams {
    /// Lattice spacing Δx (m).
    pub dx: f64,
    /// h/Δx.
    pub h_over_dx: f64,
    /// Target σ (N/m): sets the speed of sound and the viscosity scale.
    pub sigma: f64,
    /// Rest density of both fluids (kg/m³).
    pub rho: f64,
    /// Ohnesorge number at the particle scale of the wetting fluid, μ_w/√(ρσh).
    pub ohnesorge: f64,
    /// Viscosity ratio μ_n/μ_w.
    pub viscosity_ratio: f64,
    /// How viscosities combine in the viscous term.
    #[serde(skip)]
    pub viscosity_mean: ViscosityMean,
    /// f_c in c² = f_c σ/(ρ h δ), δ = 0.01.
    pub sound_factor: f64,
    /// Background pressure in units of σ/h.
    pub background: f64,
    /// Tait exponent γ (1 gives a linear-like stiffness near rest).
    pub gamma: f64,
    /// Time-step safety factors.
    #[serde(skip)]
    pub time_step: TimeStepConfig,
    /// SPH kernel of the density and force sums (the calibration itself does not depend on
    /// it: the pair-wise force has its own shape).
    #[serde(serialize_with = "kernel_name")]
    pub kernel: KernelKind,
}

pub(crate) fn kernel_name<S: serde::Serializer>(k: &KernelKind, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(k.name())
}

impl HarnessParams {
    /// Defaults for a scene at σ and Δx (h/Δx = 4), established in docs/calibration.md:
    /// ρ = 1000 kg/m³, Oh_h = [`DROP_OHNESORGE`], equal viscosities (arithmetic mean),
    /// c² = 3σ/(ρhδ), background pressure [`BACKGROUND`] σ/h, Tait γ = 7, the core's
    /// default time-step factors, the quintic kernel.
    pub fn new(sigma: f64, dx: f64) -> Self {
        Self {
            dx,
            h_over_dx: 4.0,
            sigma,
            rho: 1000.0,
            ohnesorge: DROP_OHNESORGE,
            viscosity_ratio: 1.0,
            viscosity_mean: ViscosityMean::Arithmetic,
            sound_factor: 3.0,
            background: BACKGROUND,
            gamma: 7.0,
            time_step: TimeStepConfig::default(),
            kernel: KernelKind::Quintic,
        }
    }

    /// Support radius h (m).
    pub fn h(&self) -> f64 {
        self.h_over_dx * self.dx
    }

    /// Wetting viscosity μ_w = Oh_h √(ρσh) (Pa·s).
    pub fn mu_w(&self) -> f64 {
        self.ohnesorge * (self.rho * self.sigma * self.h()).sqrt()
    }

    /// Non-wetting viscosity μ_n = ratio · μ_w (Pa·s).
    pub fn mu_n(&self) -> f64 {
        self.viscosity_ratio * self.mu_w()
    }

    /// Speed of sound c = √(f_c σ/(ρ h δ)), δ = 0.01 (m/s).
    pub fn sound_speed(&self) -> f64 {
        (self.sound_factor * self.sigma / (self.rho * self.h() * 0.01)).sqrt()
    }

    /// Background pressure (Pa).
    pub fn background_pressure(&self) -> f64 {
        self.background * self.sigma / self.h()
    }

    /// Check every field.
    pub fn validate(&self) -> Result<(), CalibrateError> {
        crate::analytical_map::check_geometry(self.dx, self.h_over_dx)?;
        if !(self.sigma.is_finite() && self.sigma > 0.0) {
            return Err(CalibrateError::SurfaceTension(self.sigma));
        }
        for (name, v, ok) in [
            ("rho", self.rho, self.rho > 0.0),
            ("ohnesorge", self.ohnesorge, self.ohnesorge > 0.0),
            (
                "viscosity_ratio",
                self.viscosity_ratio,
                self.viscosity_ratio > 0.0,
            ),
            ("sound_factor", self.sound_factor, self.sound_factor > 0.0),
            ("background", self.background, self.background >= 0.0),
            ("gamma", self.gamma, self.gamma >= 1.0),
        ] {
            if !(v.is_finite() && ok) {
                return Err(CalibrateError::Option {
                    name,
                    value: format!("{v}"),
                    expected: "a finite value in range (positive; background ≥ 0; gamma ≥ 1)",
                });
            }
        }
        Ok(())
    }

    /// The phase table: wetting (0), non-wetting (1) and, if `with_solid`, solid (2), with the
    /// strengths `s`.
    pub fn phase_table(
        &self,
        s: &Strengths,
        with_solid: bool,
    ) -> Result<PhaseTable, CalibrateError> {
        let eos = Eos::Tait(Tait::new(
            self.rho,
            self.sound_speed(),
            self.gamma,
            self.background_pressure(),
        )?);
        let mut phases = vec![
            Phase::fluid("wetting", self.mu_w(), eos)?,
            Phase::fluid("nonwetting", self.mu_n(), eos)?,
        ];
        let table = if with_solid {
            phases.push(Phase::solid("solid"));
            s.table()
        } else {
            s.fluid_table()
        };
        Ok(PhaseTable::new(phases, self.viscosity_mean, Some(&table))?)
    }
}
