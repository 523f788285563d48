//! Typed errors of the calibration. Every message names the offending value.

use pfsph_core::error::CoreError;
use thiserror::Error;

/// Why a calibration or a measurement was refused or failed.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum CalibrateError {
    /// σ must be finite and positive.
    #[error("surface tension sigma = {0} N/m is not valid: it must be finite and positive")]
    SurfaceTension(f64),
    /// θ must lie in [0°, 180°] (measured through the wetting phase).
    #[error(
        "contact angle theta = {0}° is outside [0°, 180°] (measured through the wetting phase)"
    )]
    ContactAngle(f64),
    /// Δx must be finite and positive.
    #[error("lattice spacing dx = {0} m is not valid: it must be finite and positive")]
    LatticeSpacing(f64),
    /// h must be finite and positive, and larger than Δx.
    #[error(
        "support radius h = {h} m (h/dx = {h_over_dx}) is not valid: h/dx must be finite and greater than 1 (3 to 5 is the useful range)"
    )]
    SupportRadius {
        /// h (m).
        h: f64,
        /// h/Δx.
        h_over_dx: f64,
    },
    /// A number density must be finite and positive.
    #[error("number density {name} = {value} m^-d is not valid: it must be finite and positive")]
    NumberDensity {
        /// Which density.
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// A pair-wise strength is not finite.
    #[error("pair-wise strength {name} = {value} is not finite")]
    Strength {
        /// Which strength (s_nn, …).
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// The cross strength makes the two fluids miscible.
    #[error(
        "s_nw = {s_nw} makes the fluids miscible: immiscibility needs s_nw < (s_nn + s_ww)/2 = {limit}"
    )]
    Miscible {
        /// The cross strength.
        s_nw: f64,
        /// (s_nn + s_ww)/2 (weighted by the number densities when they differ).
        limit: f64,
    },
    /// κ = s_nw/s must be below 1 for immiscibility.
    #[error("kappa = s_nw/s = {0} makes the fluids miscible: it must be finite and below 1")]
    Kappa(f64),
    /// One sessile drop of a contact-angle measurement failed (its run or its fit).
    #[error("sessile drop for theta_map = {theta_map_deg}° started at {start_deg}°: {cause}")]
    SessileDrop {
        /// The map angle being measured (degrees).
        theta_map_deg: f64,
        /// The drop's starting contact angle, through the wetting phase (degrees; as
        /// `SessileDropSpec::theta_initial_deg`, not the cap angle through the drop).
        start_deg: f64,
        /// Why it failed (in the message; not a `source()`, so that a chained print does
        /// not repeat it).
        cause: Box<CalibrateError>,
    },
    /// A correction factor is not usable.
    #[error("correction {name} = {value} is not valid: {expected}")]
    Correction {
        /// Which factor.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What was expected.
        expected: &'static str,
    },
    /// A correction measured with another kernel than the input's.
    #[error(
        "the correction was measured with the {measured} kernel, the input uses {input}: a correction holds only for the kernel it was measured with"
    )]
    CorrectionKernel {
        /// Kernel of the correction.
        measured: &'static str,
        /// Kernel of the input.
        input: &'static str,
    },
    /// A measurement option is out of range.
    #[error("invalid measurement option `{name}` = {value}: {expected}")]
    Option {
        /// Option name.
        name: &'static str,
        /// The value, formatted.
        value: String,
        /// What was expected.
        expected: &'static str,
    },
    /// A fit could not be made (too few or degenerate points).
    #[error("{what} fit failed: {why}")]
    Fit {
        /// Which fit.
        what: &'static str,
        /// Why.
        why: String,
    },
    /// The drop or meniscus could not be evaluated from the particles.
    #[error("evaluation failed: {0}")]
    Evaluation(String),
    /// The solver refused the scene or stopped the run.
    #[error("simulation failed: {0}")]
    Core(#[from] CoreError),
}
