//! The whole measurement at one resolution: Laplace fit of static drops for σ, sessile drops
//! for θ, the measured [`Correction`], and (optionally) a verification run of the corrected
//! map. 2D only (the 3D analytical map is offered; 3D drops are too costly for a couple of
//! minutes on two cores).

use crate::analytical_map::{Calibration, CalibrationInput, Dim, analytical, corrected};
use crate::correction::Correction;
use crate::error::CalibrateError;
use crate::line_fit::fit_line;
use crate::scene::HarnessParams;
use crate::sessile_drop::{ContactAngleMeasurement, SessileOptions, measure_contact_angle};
use crate::static_drop::{
    JumpPressure, LaplaceFit, RelaxOptions, StaticDropRun, StaticDropSpec, laplace_fit_with,
    run_static_drop,
};
use serde::Serialize;
use std::time::Instant;

pub use crate::scene::{BACKGROUND, DROP_OHNESORGE, SESSILE_OHNESORGE};

/// Harness numerics for the static drops at the input's σ, Δx, h/Δx.
pub fn drop_params(input: &CalibrationInput) -> HarnessParams {
    HarnessParams {
        h_over_dx: input.h_over_dx,
        kernel: input.kernel,
        ohnesorge: DROP_OHNESORGE,
        background: BACKGROUND,
        ..HarnessParams::new(input.sigma, input.dx)
    }
}

/// Harness numerics for the sessile drops at the input's σ, Δx, h/Δx.
pub fn sessile_params(input: &CalibrationInput) -> HarnessParams {
    HarnessParams {
        ohnesorge: SESSILE_OHNESORGE,
        ..drop_params(input)
    }
}

/// What to run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MeasureOptions {
    /// Drop radii R/Δx of the Laplace fit (at least two; four for the reported fits).
    pub radii_cells: Vec<f64>,
    /// Steps of each static drop per unit of R/Δx (the larger drops relax more slowly).
    pub steps_per_radius: u64,
    /// Contact angles (degrees) of the θ correction table; the input's θ is added.
    pub thetas_deg: Vec<f64>,
    /// Sessile-drop runs.
    pub sessile: SessileOptions,
    /// Numerics of the static drops (`None`: [`drop_params`]).
    pub drop_params: Option<HarnessParams>,
    /// Numerics of the sessile drops (`None`: [`sessile_params`]).
    pub sessile_params: Option<HarnessParams>,
    /// Re-run the Laplace fit and the input's angle with the corrected strengths.
    pub verify: bool,
    /// Which pressure jump gives σ_measured (both fits are always reported).
    pub pressure: JumpPressure,
}

impl MeasureOptions {
    /// The full measurement: R = 8, 10, 12, 14 Δx (2h to 3.5h at h = 4Δx), 500 steps per Δx of radius, θ = 30°, 60°,
    /// 90°, 120°, 150° (and the input's), no verification.
    pub fn standard() -> Self {
        Self {
            radii_cells: vec![8.0, 10.0, 12.0, 14.0],
            steps_per_radius: 500,
            thetas_deg: vec![30.0, 60.0, 90.0, 120.0, 150.0],
            sessile: SessileOptions::default(),
            drop_params: None,
            sessile_params: None,
            verify: false,
            pressure: JumpPressure::Mechanical,
        }
    }

    /// The cheapest meaningful measurement: the same four radii with 300 steps per Δx, and
    /// only the input's angle.
    pub fn quick() -> Self {
        Self {
            steps_per_radius: 300,
            thetas_deg: vec![],
            sessile: SessileOptions {
                relax: RelaxOptions {
                    steps: 3000,
                    average_from: 2400,
                    sample_every: 100,
                },
                ..SessileOptions::default()
            },
            ..Self::standard()
        }
    }

    fn validate(&self) -> Result<(), CalibrateError> {
        if self.radii_cells.len() < 2 {
            return Err(CalibrateError::Option {
                name: "radii_cells",
                value: format!("{:?}", self.radii_cells),
                expected: "at least two drop radii",
            });
        }
        if self.steps_per_radius < 20 {
            return Err(CalibrateError::Option {
                name: "steps_per_radius",
                value: format!("{}", self.steps_per_radius),
                expected: "at least 20 steps per lattice spacing of radius",
            });
        }
        for &t in &self.thetas_deg {
            if !(t.is_finite() && (0.0..=180.0).contains(&t)) {
                return Err(CalibrateError::ContactAngle(t));
            }
        }
        Ok(())
    }
}

/// One static drop of the Laplace fit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DropSummary {
    /// Nominal radius R/Δx.
    pub radius_cells: f64,
    /// Equivalent radius after relaxation (m).
    pub radius: f64,
    /// Mechanical pressure jump (Pa).
    pub dp_mechanical: f64,
    /// EOS pressure jump (Pa).
    pub dp_eos: f64,
    /// ΔP_mech R/σ_target.
    pub ratio: f64,
    /// Largest Ca over the averaging window.
    pub ca_max_relaxed: f64,
    /// Largest Ca in the first and second halves of the window.
    pub ca_early: f64,
    /// See `ca_early`.
    pub ca_late: f64,
    /// Particles on the wrong side by more than h.
    pub misplaced: usize,
    /// Interface width in units of h.
    pub interface_width_h: f64,
    /// Wall-clock time (s).
    pub wall_seconds: f64,
}

impl DropSummary {
    fn from_run(r: &StaticDropRun, sigma: f64) -> Self {
        Self {
            radius_cells: r.spec.radius_cells,
            radius: r.jump.radius,
            dp_mechanical: r.jump.dp_mechanical,
            dp_eos: r.jump.dp_eos,
            ratio: r.jump.dp_mechanical * r.jump.radius / ((r.dim as f64 - 1.0) * sigma),
            ca_max_relaxed: r.ca_max_relaxed,
            ca_early: r.ca_max_early,
            ca_late: r.ca_max_late,
            misplaced: r.jump.misplaced,
            interface_width_h: r.jump.interface_width_h,
            wall_seconds: r.wall_seconds,
        }
    }
}

/// A Laplace measurement over several radii.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LaplaceMeasurement {
    /// The fit that gives σ_measured (see `pressure`).
    pub fit: LaplaceFit,
    /// Which pressure `fit` uses.
    pub pressure: JumpPressure,
    /// The fit of the mechanical jump (EOS + pair-wise virial) against 1/R.
    pub fit_mechanical: LaplaceFit,
    /// The fit of the EOS jump against 1/R.
    pub fit_eos: LaplaceFit,
    /// σ_measured/σ_target.
    pub sigma_ratio: f64,
    /// The drops.
    pub drops: Vec<DropSummary>,
    /// Largest Ca over all averaging windows.
    pub ca_max_relaxed: f64,
    /// Whether Ca grew from the first to the second half of any window (by more than 20 %
    /// and above 1e-4).
    pub ca_growing: bool,
    /// Particle-steps.
    pub particle_steps: f64,
    /// Wall-clock time (s).
    pub wall_seconds: f64,
}

/// Run the static drops of `opts` with `cal`'s strengths and fit Laplace's law.
pub fn measure_laplace(
    params: &HarnessParams,
    cal: &Calibration,
    opts: &MeasureOptions,
) -> Result<LaplaceMeasurement, CalibrateError> {
    opts.validate()?;
    let t0 = Instant::now();
    let mut runs = Vec::new();
    let mut particle_steps = 0.0;
    for &r in &opts.radii_cells {
        let steps = (opts.steps_per_radius as f64 * r).round().max(20.0) as u64;
        let relax = RelaxOptions {
            steps,
            average_from: steps * 6 / 10,
            sample_every: (steps / 50).max(1),
        };
        let spec = StaticDropSpec {
            params: *params,
            strengths: cal.strengths(),
            radius_cells: r,
            box_cells: None,
        };
        let run = run_static_drop::<2>(&spec, &relax)?;
        particle_steps += run.particles as f64 * run.steps as f64;
        runs.push(run);
    }
    let fit_mechanical = laplace_fit_with(&runs, JumpPressure::Mechanical)?;
    let fit_eos = laplace_fit_with(&runs, JumpPressure::Eos)?;
    let fit = match opts.pressure {
        JumpPressure::Mechanical => fit_mechanical,
        JumpPressure::Eos => fit_eos,
    };
    let drops: Vec<DropSummary> = runs
        .iter()
        .map(|r| DropSummary::from_run(r, params.sigma))
        .collect();
    Ok(LaplaceMeasurement {
        sigma_ratio: fit.sigma_measured / params.sigma,
        ca_max_relaxed: drops.iter().map(|d| d.ca_max_relaxed).fold(0.0, f64::max),
        ca_growing: drops
            .iter()
            .any(|d| d.ca_late > 1.2 * d.ca_early && d.ca_late > 1e-4),
        fit,
        pressure: opts.pressure,
        fit_mechanical,
        fit_eos,
        drops,
        particle_steps,
        wall_seconds: t0.elapsed().as_secs_f64(),
    })
}

/// The verification of the corrected map.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Verification {
    /// Laplace measurement with the corrected strengths.
    pub laplace: LaplaceMeasurement,
    /// σ measured with the corrected strengths (N/m).
    pub sigma_measured: f64,
    /// Contact angle measured with the corrected strengths at the input's θ.
    pub angle: ContactAngleMeasurement,
    /// θ measured with the corrected strengths (degrees).
    pub theta_deg_measured: f64,
}

/// Everything `measure` found.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Measurement {
    /// The analytical calibration that was measured.
    pub analytical: Calibration,
    /// σ measured with the analytical strengths (N/m).
    pub sigma_measured: f64,
    /// θ measured with the analytical strengths at the input's θ (degrees).
    pub theta_deg_measured: f64,
    /// σ_measured/σ.
    pub sigma_ratio: f64,
    /// θ_measured − θ (degrees).
    pub theta_error_deg: f64,
    /// The Laplace measurement.
    pub laplace: LaplaceMeasurement,
    /// The contact-angle table (map angle → measured), the input's angle included.
    pub angles: Vec<ContactAngleMeasurement>,
    /// The measured correction.
    pub correction: Correction,
    /// The corrected calibration (what to use).
    pub corrected: Calibration,
    /// The verification, if requested.
    pub verification: Option<Verification>,
    /// Numerics of the static drops.
    pub drop_params: HarnessParams,
    /// Numerics of the sessile drops.
    pub sessile_params: HarnessParams,
    /// Particle-steps of everything.
    pub particle_steps: f64,
    /// Wall-clock time of everything (s).
    pub wall_seconds: f64,
}

/// Measure the analytical map at the input's resolution and build the correction.
pub fn measure(
    input: &CalibrationInput,
    opts: &MeasureOptions,
) -> Result<Measurement, CalibrateError> {
    input.validate()?;
    opts.validate()?;
    if input.dim != Dim::Two {
        return Err(CalibrateError::Option {
            name: "dim",
            value: "3d".into(),
            expected: "2d: the measurement harnesses are two-dimensional (the 3D analytical map is available)",
        });
    }
    let t0 = Instant::now();
    let cal = analytical(input)?;
    let dp = opts.drop_params.unwrap_or_else(|| drop_params(input));
    let sp = opts.sessile_params.unwrap_or_else(|| sessile_params(input));
    let laplace = measure_laplace(&dp, &cal, opts)?;
    let sigma_measured = laplace.fit.sigma_measured;
    let mut thetas = opts.thetas_deg.clone();
    if !thetas.iter().any(|t| (t - input.theta_deg).abs() < 1e-9) {
        thetas.push(input.theta_deg);
    }
    let mut angles = Vec::new();
    for &t in &thetas {
        let c = analytical(&CalibrationInput {
            theta_deg: t,
            ..*input
        })?;
        angles.push(measure_contact_angle(
            &sp,
            &c.strengths(),
            t,
            &opts.sessile,
        )?);
    }
    let at_input = angles
        .iter()
        .find(|a| (a.theta_map_deg - input.theta_deg).abs() < 1e-9)
        .map(|a| a.theta_deg)
        .unwrap_or(input.theta_deg);
    let correction = build_correction(
        input,
        sigma_measured / cal.sigma_analytical,
        &angles,
        &opts.radii_cells,
        opts.pressure,
    )?;
    let corr_cal = corrected(input, &correction)?;
    let verification = if opts.verify {
        let lap = measure_laplace(&dp, &corr_cal, opts)?;
        let ang =
            measure_contact_angle(&sp, &corr_cal.strengths(), input.theta_deg, &opts.sessile)?;
        Some(Verification {
            sigma_measured: lap.fit.sigma_measured,
            theta_deg_measured: ang.theta_deg,
            laplace: lap,
            angle: ang,
        })
    } else {
        None
    };
    let particle_steps = laplace.particle_steps
        + angles.iter().map(|a| a.particle_steps).sum::<f64>()
        + verification
            .as_ref()
            .map_or(0.0, |v| v.laplace.particle_steps + v.angle.particle_steps);
    Ok(Measurement {
        sigma_measured,
        theta_deg_measured: at_input,
        sigma_ratio: sigma_measured / input.sigma,
        theta_error_deg: at_input - input.theta_deg,
        analytical: cal,
        laplace,
        angles,
        correction,
        corrected: corr_cal,
        verification,
        drop_params: dp,
        sessile_params: sp,
        particle_steps,
        wall_seconds: t0.elapsed().as_secs_f64(),
    })
}

/// The correction from a σ factor and a contact-angle table: f_σ as given; cos θ_measured =
/// a cos θ_map + b by least squares over the table (with one angle: a = 1, b the offset).
pub fn build_correction(
    input: &CalibrationInput,
    sigma_factor: f64,
    angles: &[ContactAngleMeasurement],
    radii: &[f64],
    pressure: JumpPressure,
) -> Result<Correction, CalibrateError> {
    let x: Vec<f64> = angles
        .iter()
        .map(|a| a.theta_map_deg.to_radians().cos())
        .collect();
    let y: Vec<f64> = angles
        .iter()
        .map(|a| a.theta_deg.to_radians().cos())
        .collect();
    let distinct = x.iter().any(|v| (v - x[0]).abs() > 1e-6);
    let (cos_scale, cos_offset) = if x.is_empty() {
        (1.0, 0.0)
    } else if distinct {
        let f = fit_line(&x, &y)?;
        (f.slope, f.intercept)
    } else {
        (
            1.0,
            y.iter().zip(&x).map(|(a, b)| a - b).sum::<f64>() / x.len() as f64,
        )
    };
    let c = Correction {
        sigma_factor,
        cos_scale,
        cos_offset,
        h_over_dx: input.h_over_dx,
        kappa: input.convention.kappa,
        prefactor: input.convention.prefactor,
        dim: input.dim,
        kernel: input.kernel,
        source: format!(
            "measured: static drops R/dx = {radii:?} (Laplace fit of the {} pressure jump), sessile drops at theta = {:?} deg (midpoint of the angles reached from both sides)",
            match pressure {
                JumpPressure::Mechanical => "mechanical (EOS + pair-wise virial)",
                JumpPressure::Eos => "EOS",
            },
            angles.iter().map(|a| a.theta_map_deg).collect::<Vec<_>>()
        ),
    };
    c.validate()?;
    Ok(c)
}
