//! The measured correction of the analytical map at one resolution and convention.
//!
//! The analytical map (mean-field Kirkwood–Buff σ and Young's law, see
//! [`crate::analytical_map`]) ignores the particles' actual arrangement at the interface.
//! The correction records how far a relaxed simulation is from it:
//!
//! * σ: σ_measured = f_σ σ_map, from the Laplace fit of the static drop
//!   ([`crate::static_drop`]); applied by asking the map for σ/f_σ. Because σ is linear in
//!   the strengths and Young's law is invariant under a common scale, this leaves θ alone.
//! * θ: cos θ_measured = a cos θ_map + b, a least-squares line through the sessile-drop
//!   angles ([`crate::sessile_drop`]); applied by asking the map for
//!   cos θ_map = (cos θ_target − b)/a, clamped to [−1, 1].

use crate::analytical_map::{CalibrationInput, Dim, Prefactor};
use crate::error::CalibrateError;
use pfsph_core::kernel::KernelKind;
use serde::Serialize;

/// A measured correction, valid at the resolution and convention it was measured at.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Correction {
    /// f_σ = σ_measured/σ_map.
    pub sigma_factor: f64,
    /// a in cos θ_measured = a cos θ_map + b.
    pub cos_scale: f64,
    /// b in cos θ_measured = a cos θ_map + b.
    pub cos_offset: f64,
    /// h/Δx it was measured at.
    pub h_over_dx: f64,
    /// κ it was measured at.
    pub kappa: f64,
    /// Prefactor of the map it corrects.
    pub prefactor: Prefactor,
    /// Dimension.
    pub dim: Dim,
    /// SPH kernel of the runs it was measured with.
    #[serde(serialize_with = "crate::scene::kernel_name")]
    pub kernel: KernelKind,
    /// Where the numbers come from (e.g. "measured: static drop R = 8, 10, 12, 14 Δx; …").
    pub source: String,
}

impl Correction {
    /// The corrections measured for this release (docs/calibration.md), by dimension and
    /// h/Δx, for the default convention (κ = 0.5, lattice-sum prefactor) and the harness
    /// numerics of [`crate::scene::HarnessParams::new`]. Reproduce with
    /// `cargo run --release -p pfsph-calibrate --example calibration_tables -- measure`.
    /// `None` where nothing was measured.
    pub fn recorded(dim: Dim, h_over_dx: f64, kernel: KernelKind) -> Option<Correction> {
        if dim != Dim::Two || (h_over_dx - 4.0).abs() > 1e-9 {
            return None;
        }
        let (sigma_factor, cos_scale, cos_offset) = match kernel {
            KernelKind::Quintic => (1.1095, 0.992, -0.0003),
            KernelKind::WendlandC2 | KernelKind::CubicSpline => return None,
        };
        Some(Correction {
            sigma_factor,
            cos_scale,
            cos_offset,
            h_over_dx: 4.0,
            kappa: crate::analytical_map::DEFAULT_KAPPA,
            prefactor: Prefactor::LatticeSum,
            dim: Dim::Two,
            kernel,
            source: format!(
                "measured (docs/calibration.md): {} kernel, static drops R = 8, 10, 12, 14 Δx, mechanical pressure jump; \
                 sessile drops θ = 30°–150° at h/Δx = 4",
                kernel.name()
            ),
        })
    }

    /// Check the factors are usable.
    pub fn validate(&self) -> Result<(), CalibrateError> {
        if !(self.sigma_factor.is_finite() && self.sigma_factor > 0.0) {
            return Err(CalibrateError::Correction {
                name: "sigma_factor",
                value: self.sigma_factor,
                expected: "a finite, positive ratio of measured to predicted σ",
            });
        }
        if !(self.cos_scale.is_finite() && self.cos_scale > 0.0) {
            return Err(CalibrateError::Correction {
                name: "cos_scale",
                value: self.cos_scale,
                expected: "a finite, positive slope of measured against predicted cos θ",
            });
        }
        if !self.cos_offset.is_finite() {
            return Err(CalibrateError::Correction {
                name: "cos_offset",
                value: self.cos_offset,
                expected: "a finite offset of measured against predicted cos θ",
            });
        }
        Ok(())
    }

    /// Refuse to apply a correction measured at another resolution or convention.
    pub fn check_applies(&self, input: &CalibrationInput) -> Result<(), CalibrateError> {
        self.validate()?;
        let same = |a: f64, b: f64| (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0);
        if !same(self.h_over_dx, input.h_over_dx) {
            return Err(CalibrateError::Correction {
                name: "h_over_dx",
                value: self.h_over_dx,
                expected: "the h/dx of the input: a correction holds only at the resolution it was measured at",
            });
        }
        if !same(self.kappa, input.convention.kappa) {
            return Err(CalibrateError::Correction {
                name: "kappa",
                value: self.kappa,
                expected: "the kappa of the input's convention",
            });
        }
        if self.kernel != input.kernel {
            return Err(CalibrateError::CorrectionKernel {
                measured: self.kernel.name(),
                input: input.kernel.name(),
            });
        }
        if self.prefactor != input.convention.prefactor || self.dim != input.dim {
            return Err(CalibrateError::Correction {
                name: "prefactor/dim",
                value: self.dim.get() as f64,
                expected: "the prefactor and dimension of the input's convention",
            });
        }
        Ok(())
    }

    /// cos θ to ask the analytical map for, so that the measured angle is the target:
    /// (cos θ_target − b)/a, clamped to [−1, 1].
    pub fn map_cos(&self, cos_target: f64) -> f64 {
        ((cos_target - self.cos_offset) / self.cos_scale).clamp(-1.0, 1.0)
    }

    /// θ (degrees) the simulation is expected to show for a map angle θ_map (degrees).
    pub fn predicted_theta_deg(&self, theta_map_deg: f64) -> f64 {
        (self.cos_scale * theta_map_deg.to_radians().cos() + self.cos_offset)
            .clamp(-1.0, 1.0)
            .acos()
            .to_degrees()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analytical_map::{Convention, analytical, corrected};

    fn corr() -> Correction {
        Correction {
            sigma_factor: 0.8,
            cos_scale: 0.9,
            cos_offset: 0.05,
            h_over_dx: 4.0,
            kappa: 0.5,
            prefactor: Prefactor::LatticeSum,
            dim: Dim::Two,
            kernel: KernelKind::Quintic,
            source: "test".into(),
        }
    }

    #[test]
    fn applying_scales_sigma_and_inverts_the_cos_line() {
        let input = CalibrationInput {
            convention: Convention {
                kappa: 0.5,
                prefactor: Prefactor::LatticeSum,
            },
            ..CalibrationInput::new(0.03, 60.0, 1e-5)
        };
        let a = analytical(&input).unwrap();
        let c = corrected(&input, &corr()).unwrap();
        // σ_map = σ/0.8: every fluid strength is 1.25× larger.
        assert!((c.s_nn / a.s_nn - 1.25).abs() < 1e-12);
        assert!((c.sigma_analytical - 0.03 / 0.8).abs() < 1e-12);
        // The map angle, pushed through the measured line, gives the target back.
        let back = corr().predicted_theta_deg(c.theta_deg_analytical);
        assert!((back - 60.0).abs() < 1e-9, "{back}");
        assert_eq!(c.sigma, 0.03);
    }

    #[test]
    fn mismatched_resolution_refused() {
        let input = CalibrationInput {
            h_over_dx: 3.0,
            ..CalibrationInput::new(0.03, 60.0, 1e-5)
        };
        let e = corrected(&input, &corr()).unwrap_err();
        assert!(e.to_string().contains("h_over_dx = 4"), "{e}");
        let bad = Correction {
            sigma_factor: -1.0,
            ..corr()
        };
        assert_eq!(
            bad.validate().unwrap_err().to_string(),
            "correction sigma_factor = -1 is not valid: a finite, positive ratio of measured to predicted σ"
        );
    }

    #[test]
    fn correction_of_another_kernel_refused() {
        let input = CalibrationInput {
            kernel: KernelKind::WendlandC2,
            ..CalibrationInput::new(0.03, 60.0, 1e-5)
        };
        assert_eq!(
            corrected(&input, &corr()).unwrap_err().to_string(),
            "the correction was measured with the quintic kernel, the input uses wendland_c2: \
             a correction holds only for the kernel it was measured with"
        );
        // The recorded table is keyed by kernel: each entry names its own.
        for k in KernelKind::ALL {
            if let Some(c) = Correction::recorded(Dim::Two, 4.0, k) {
                assert_eq!(c.kernel, k);
                assert!(c.source.contains(k.name()), "{}", c.source);
            }
        }
        assert!(Correction::recorded(Dim::Two, 4.0, KernelKind::CubicSpline).is_none());
    }
}
