//! `[interface]` → the pair-wise force table, through pfsph-calibrate.
//!
//! The wetting and non-wetting fluids and the solid get the strengths of the calibrated
//! convention (s_nn = s_ww = s, s_nw = κ s, s_ws, s_ns = (s + s_nw)/2 ± cos θ (s − s_nw)/2);
//! the table is laid out over the scene's phases (fluids in scene order, then the solid).

use crate::setup::SetupError;
use pfsph_calibrate::{
    CalibrationInput, Convention, Correction, Dim, Prefactor, analytical, corrected,
};
use pfsph_io::scene::{InterfaceSpec, Scene, SceneError};
use std::path::Path;

/// The table and a note saying which calibration was applied.
pub struct PairTable {
    /// Symmetric s_ij over [fluids..., solid] (N/m per unit depth in 2D, N in 3D).
    pub table: Vec<Vec<f64>>,
    /// σ the simulation is expected to show (N/m).
    pub sigma: f64,
    /// θ the simulation is expected to show (degrees).
    pub theta_deg: f64,
    /// Which map was used and why.
    pub note: String,
    /// Strength s_c of the phase-blind repulsive core (N/m per unit depth in 2D, N in 3D):
    /// `interface.repulsive_core` × σ/Λ, 0 without one.
    pub core: f64,
}

/// Calibrate the scene's interface.
pub fn pair_table(
    iface: &InterfaceSpec,
    scene: &Scene,
    file: &Path,
    dx: f64,
    dim: usize,
    has_solid: bool,
) -> Result<PairTable, SetupError> {
    let invalid = |key: &str, message: String| {
        SetupError::Scene(SceneError::Invalid {
            file: file.to_path_buf(),
            key: key.into(),
            message,
        })
    };
    let d = if dim == 3 { Dim::Three } else { Dim::Two };
    let h_over_dx = scene.resolution.h_over_dx;
    let kernel =
        pfsph_core::kernel::KernelKind::from_name(&scene.resolution.kernel).unwrap_or_default();
    let kappa = iface
        .kappa
        .unwrap_or(pfsph_calibrate::analytical_map::DEFAULT_KAPPA);
    // The recorded correction was measured at the default κ only.
    let recorded = if kappa == pfsph_calibrate::analytical_map::DEFAULT_KAPPA {
        Correction::recorded(d, h_over_dx, kernel)
    } else {
        None
    };
    let (prefactor, use_correction) = match iface.calibration.as_str() {
        "analytical" => (Prefactor::Continuum, false),
        "lattice" => (Prefactor::LatticeSum, false),
        "measured" if recorded.is_none() => {
            return Err(invalid(
                "interface.calibration",
                format!(
                    "no measured correction is recorded for {dim}D at h/Δx = {h_over_dx}, κ = {kappa} with the {} kernel; use \"lattice\" or \"auto\", \
                     or measure one with `pfsph calibrate --measure`",
                    kernel.name()
                ),
            ));
        }
        "measured" => (Prefactor::LatticeSum, true),
        _ => (Prefactor::LatticeSum, recorded.is_some()),
    };
    let input = CalibrationInput {
        sigma: iface.sigma,
        theta_deg: iface.theta_deg,
        dx,
        h_over_dx,
        dim: d,
        convention: Convention { prefactor, kappa },
        kernel,
    };
    let cal = match (use_correction, &recorded) {
        (true, Some(c)) => corrected(&input, c),
        _ => analytical(&input),
    }
    .map_err(|e| invalid("interface", e.to_string()))?;
    let note = match (use_correction, &recorded) {
        (true, Some(c)) => format!(
            "pair-wise forces from σ = {} N/m, θ = {}° with the measured correction (f_σ = {}, cos θ = {} cos θ_map + {}): {}",
            iface.sigma, iface.theta_deg, c.sigma_factor, c.cos_scale, c.cos_offset, c.source
        ),
        _ => format!(
            "pair-wise forces from σ = {} N/m, θ = {}° by the {} map (no measured correction applied)",
            iface.sigma,
            iface.theta_deg,
            if prefactor == Prefactor::Continuum {
                "continuum"
            } else {
                "lattice-sum"
            }
        ),
    };
    let core_units = iface.repulsive_core.unwrap_or(0.0);
    let core = core_units * iface.sigma / cal.big_lambda;
    let note = if core > 0.0 {
        format!(
            "{note}; a phase-blind repulsive core on the fluid from every neighbour of {core_units} σ/Λ = {core:.6e} (like-phase s = {:.4} σ/Λ)",
            cal.s_ww * cal.big_lambda / iface.sigma
        )
    } else {
        note
    };
    let names: Vec<&str> = scene.fluids.iter().map(|f| f.name.as_str()).collect();
    let w = iface.wetting.as_deref().unwrap_or(names[0]);
    let nw = iface.nonwetting.as_deref().unwrap_or(names[1]);
    // Role of each phase: 0 wetting, 1 non-wetting, 2 solid (pfsph-calibrate's order).
    let mut roles: Vec<usize> = names
        .iter()
        .map(|n| {
            if *n == w {
                0
            } else if *n == nw {
                1
            } else {
                0
            }
        })
        .collect();
    if has_solid {
        roles.push(2);
    }
    let full = cal.strengths().table();
    let table = roles
        .iter()
        .map(|&a| roles.iter().map(|&b| full[a][b]).collect())
        .collect();
    Ok(PairTable {
        table,
        sigma: cal.sigma,
        theta_deg: cal.theta_deg,
        note,
        core,
    })
}
