//! `[inflow]` → the prescribed-flux inlet and outlet buffers of pfsph-bc (Bandara, Tartakovsky
//! & Palmer 2013): injection through the `x-` face of the box or medium along +x, outflow
//! through the `x+` face.

use crate::setup::SetupError;
use pfsph_bc::prelude::*;
use pfsph_core::particles::{Particles, Vector};
use pfsph_core::solver::SolverConfig;
use pfsph_io::scene::{InflowSpec, Scene, SceneError};
use std::path::Path;

/// What the checks need to know of the flow boundaries.
#[derive(Debug, Clone, Copy)]
pub struct FlowInfo<const D: usize> {
    /// Inlet plane (x = x_min, flow along +x).
    pub inlet: Section<D>,
    /// Outlet plane (x = x_max).
    pub outlet: Section<D>,
    /// Prescribed volumetric rate Q (m²/s per unit depth in 2D, m³/s in 3D).
    pub rate: f64,
    /// Injected phase.
    pub injected_phase: u8,
    /// Resident (displaced) phase.
    pub resident_phase: u8,
    /// Rest density of the injected fluid (kg/m³).
    pub injected_density: f64,
    /// Porosity used to turn pore velocities into rates (1 without a medium).
    pub porosity: f64,
    /// Mean pore velocity of the injected fluid (m/s): Q/(φ A).
    pub pore_velocity: f64,
    /// The porous region along x `(start, end)` (m) and the grain period along x (m), for
    /// media.
    pub porous: Option<((f64, f64), f64)>,
}

impl<const D: usize> FlowInfo<D> {
    /// The inlet's cross-section A (m in 2D, m² in 3D).
    pub fn cross_section(&self) -> f64 {
        (1..D)
            .map(|a| self.inlet.max[a] - self.inlet.min[a])
            .product()
    }

    /// The porous region along x `(x₀, x₁)` (m), or inlet to outlet without a medium.
    pub fn porous_range(&self) -> (f64, f64) {
        self.porous
            .map_or((self.inlet.position, self.outlet.position), |p| p.0)
    }

    /// The pore volume of the porous region, φ (x₁ − x₀) A.
    pub fn pore_volume(&self) -> f64 {
        let (x0, x1) = self.porous_range();
        self.porosity * (x1 - x0) * self.cross_section()
    }
}

fn invalid(file: &Path, key: &str, message: String) -> SetupError {
    SetupError::Scene(SceneError::Invalid {
        file: file.to_path_buf(),
        key: key.into(),
        message,
    })
}

/// The mean pore velocity (m/s) of the injected fluid that the inlet imposes (0 if the
/// `[inflow]` gives no rate).
pub fn pore_velocity(
    f: &InflowSpec,
    injected_viscosity: f64,
    sigma: f64,
    porosity: f64,
    area: f64,
) -> f64 {
    if let Some(v) = f.velocity {
        v / porosity
    } else if let Some(q) = f.rate {
        q / (porosity * area)
    } else if let Some(v) = f.pore_velocity {
        v
    } else if let (Some(ca), true) = (f.capillary_number, injected_viscosity > 0.0) {
        ca * sigma / injected_viscosity
    } else {
        0.0
    }
}

/// The velocity scale (m/s) the inlet imposes, for the speed of sound: the mean pore velocity
/// of the injected fluid ([`pore_velocity()`]) times a safety factor of 2 for the faster lanes
/// and throats.
pub fn velocity_scale(pore_velocity: f64) -> f64 {
    2.0 * pore_velocity
}

/// Build and install the inlet and outlet buffers into `particles`.
#[allow(clippy::too_many_arguments)]
pub fn install<const D: usize>(
    f: &InflowSpec,
    scene: &Scene,
    file: &Path,
    cfg: &SolverConfig<D>,
    particles: &mut Particles<D>,
    lo: Vector<D>,
    hi: Vector<D>,
    porosity: f64,
    solid_phase: Option<u8>,
    porous: Option<((f64, f64), f64)>,
) -> Result<(FlowBoundaries<D>, FlowInfo<D>), SetupError> {
    let bc = |e: BcError| invalid(file, "inflow", e.to_string());
    let Some(solid) = solid_phase else {
        return Err(invalid(
            file,
            "inflow",
            "the inlet and outlet buffers need walls (a solid phase): give geometry.walls or a medium".into(),
        ));
    };
    let fluid = |name: &str| {
        scene
            .fluids
            .iter()
            .position(|x| x.name == name)
            .unwrap_or(0) as u8
    };
    let injected = fluid(&f.fluid);
    let resident = (0..scene.fluids.len() as u8)
        .find(|&k| k != injected)
        .unwrap_or(injected);
    let inlet_section = Section::new(0, lo[0], FlowDirection::Positive, lo, hi).map_err(bc)?;
    let outlet_section = Section::new(0, hi[0], FlowDirection::Positive, lo, hi).map_err(bc)?;
    let rate = if let Some(v) = f.velocity {
        InjectionRate::pore_velocity(v, 1.0)
    } else if let Some(q) = f.rate {
        InjectionRate::volumetric(q)
    } else if let Some(v) = f.pore_velocity {
        InjectionRate::pore_velocity(v, porosity)
    } else {
        let sigma = scene.interface.as_ref().map_or(0.0, |i| i.sigma);
        InjectionRate::capillary_number(f.capillary_number.unwrap_or(0.0), sigma, porosity)
    }
    .map_err(bc)?;
    let profile = match f.profile.as_str() {
        "parabolic" => InletProfile::Parabolic,
        "extrapolated" => InletProfile::Extrapolated,
        _ => InletProfile::Uniform,
    };
    let mass_balance =
        f.outlet == "mass_balance" || (f.outlet == "auto" && scene.interface.is_some());
    let control = if mass_balance {
        OutletControl::MassBalance
    } else {
        OutletControl::ReferencePressure {
            pressure: f.outlet_pressure,
        }
    };
    let inlet = InflowBuffer::new(
        InletSpec::new("inlet", inlet_section, injected, solid, rate).with_profile(profile),
    )
    .map_err(bc)?;
    let outlet = OutflowBuffer::new(
        OutletSpec::new("outlet", outlet_section, resident, solid).with_control(control),
    )
    .map_err(bc)?;
    let mut boundaries = FlowBoundaries::new().with_inlet(inlet).with_outlet(outlet);
    boundaries.install(particles, cfg).map_err(bc)?;
    let q = boundaries.inlets()[0].volumetric_rate().unwrap_or(0.0);
    let rho = cfg
        .phases
        .get(injected)
        .and_then(|p| p.eos().map(|e| e.rest_density()))
        .unwrap_or(0.0);
    let info = FlowInfo {
        inlet: inlet_section,
        outlet: outlet_section,
        rate: q,
        injected_phase: injected,
        resident_phase: resident,
        injected_density: rho,
        porosity,
        pore_velocity: q / (porosity * inlet_section.area()),
        porous,
    };
    Ok((boundaries, info))
}
