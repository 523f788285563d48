//! `pfsph calibrate --sigma <N/m> --theta-deg <deg> --dx <m> [--h-over-dx 4] [--measure]
//! [--json]`: the pair-wise force strengths for a surface tension and contact angle, the σ
//! and θ they are predicted to give, and with `--measure` the values measured by running
//! static and sessile drops (pfsph-calibrate), with the resulting correction.

use anyhow::Result;
use pfsph_calibrate::{
    Calibration, CalibrationInput, Convention, Correction, Dim, MapKind, MeasureOptions,
    Measurement, analytical, corrected, measure,
};
use pfsph_core::kernel::KernelKind;
use serde::Serialize;

/// What `pfsph calibrate` prints.
#[derive(Debug, Clone, Serialize)]
pub struct CalibrateReport {
    /// s_nn (N/m per unit depth in 2D).
    pub s_nn: f64,
    /// s_ww.
    pub s_ww: f64,
    /// s_nw.
    pub s_nw: f64,
    /// s_ns.
    pub s_ns: f64,
    /// s_ws.
    pub s_ws: f64,
    /// σ the strengths are predicted to give (N/m).
    pub sigma: f64,
    /// θ they are predicted to give (degrees through the wetting fluid).
    pub theta_deg: f64,
    /// Which map gave the strengths.
    pub map: String,
    /// The calibration to use: the recorded or just-measured corrected map (or the
    /// analytical one where nothing was measured).
    pub calibration: Calibration,
    /// σ measured by the static drops (N/m), with `--measure`.
    pub sigma_measured: Option<f64>,
    /// θ measured by the sessile drops (degrees), with `--measure`.
    pub theta_deg_measured: Option<f64>,
    /// The measurement, with `--measure`.
    pub measurement: Option<Measurement>,
}

/// Calibrate (and optionally measure) at one resolution. Without `--measure` the strengths
/// are those of the recorded measured correction where one exists (h/Δx = 4 in 2D), of the
/// lattice-sum map otherwise. With `--measure` the lattice-sum map is run through the static
/// and sessile drops: its s_ij and predicted σ, θ are reported beside the measured ones, and
/// `calibration` holds the corrected map built from this measurement.
pub fn calibrate(
    sigma: f64,
    theta_deg: f64,
    dx: f64,
    h_over_dx: f64,
    kernel: &str,
    measure_it: bool,
    quick: bool,
) -> Result<CalibrateReport> {
    let kernel = KernelKind::from_name(kernel).ok_or_else(|| {
        anyhow::anyhow!(
            "--kernel {kernel:?} is not a kernel: use one of {}",
            KernelKind::ALL.map(|k| k.name()).join(", ")
        )
    })?;
    let input = CalibrationInput {
        kernel,
        sigma,
        theta_deg,
        dx,
        h_over_dx,
        dim: Dim::Two,
        convention: Convention::default(),
    };
    let (shown, cal, measurement) = if measure_it {
        let opts = if quick {
            MeasureOptions::quick()
        } else {
            MeasureOptions::standard()
        };
        let m = measure(&input, &opts)?;
        (m.analytical.clone(), m.corrected.clone(), Some(m))
    } else {
        let cal = match Correction::recorded(Dim::Two, h_over_dx, kernel) {
            Some(c) => corrected(&input, &c)?,
            None => analytical(&input)?,
        };
        (cal.clone(), cal, None)
    };
    Ok(CalibrateReport {
        s_nn: shown.s_nn,
        s_ww: shown.s_ww,
        s_nw: shown.s_nw,
        s_ns: shown.s_ns,
        s_ws: shown.s_ws,
        sigma: shown.sigma,
        theta_deg: shown.theta_deg,
        map: match shown.map {
            MapKind::Analytical => "analytical",
            MapKind::Corrected => "corrected",
        }
        .to_string(),
        sigma_measured: measurement.as_ref().map(|m| m.sigma_measured),
        theta_deg_measured: measurement.as_ref().map(|m| m.theta_deg_measured),
        measurement,
        calibration: cal,
    })
}

/// Human-readable rendering.
pub fn render(r: &CalibrateReport) -> String {
    let mut s = String::new();
    s.push_str(&format!("map              {}\n", r.map));
    if let Some(c) = &r.calibration.correction {
        s.push_str(&format!(
            "correction       f_σ = {}, cos θ = {} cos θ_map + {} ({})\n",
            c.sigma_factor, c.cos_scale, c.cos_offset, c.source
        ));
    }
    s.push_str(&format!("s_nn = s_ww      {:.6e} N/m\n", r.s_nn));
    s.push_str(&format!("s_nw             {:.6e} N/m\n", r.s_nw));
    s.push_str(&format!("s_ws             {:.6e} N/m\n", r.s_ws));
    s.push_str(&format!("s_ns             {:.6e} N/m\n", r.s_ns));
    s.push_str(&format!("σ predicted      {:.6e} N/m\n", r.sigma));
    s.push_str(&format!("θ predicted      {:.3}°\n", r.theta_deg));
    if let (Some(sm), Some(tm), Some(m)) = (r.sigma_measured, r.theta_deg_measured, &r.measurement)
    {
        s.push_str(&format!(
            "σ measured       {sm:.6e} N/m ({:+.2} %)\n",
            100.0 * (sm / r.sigma - 1.0)
        ));
        s.push_str(&format!(
            "θ measured       {tm:.3}° ({:+.2}°)\n",
            tm - r.theta_deg
        ));
        let c = &m.correction;
        s.push_str(&format!(
            "correction       f_σ = {:.4}, cos θ = {:.4} cos θ_map + {:.4}\n",
            c.sigma_factor, c.cos_scale, c.cos_offset
        ));
        let k = &r.calibration;
        s.push_str(&format!(
            "corrected s_ij   s_nn = s_ww = {:.6e}, s_nw = {:.6e}, s_ws = {:.6e}, s_ns = {:.6e} N/m\n",
            k.s_nn, k.s_nw, k.s_ws, k.s_ns
        ));
        s.push_str(&format!(
            "cost             {:.3e} particle-steps, {:.1} s\n",
            m.particle_steps, m.wall_seconds
        ));
    }
    s
}
