//! The mean-field map between (σ, θ) and the pair-wise force strengths s_ij.
//!
//! Sharp-interface, mean-field theory of the Tartakovsky–Meakin pair-wise force
//! F_ij = s_ij cos(3π r_ij / 2h) e_ij (Tartakovsky & Meakin 2005, Phys. Rev. E 72, 026301;
//! Bandara, Tartakovsky & Palmer 2013, Adv. Water Resour. 62, 356): the Kirkwood–Buff
//! integral (Kirkwood & Buff 1949, J. Chem. Phys. 17, 338) of the pair force across a flat
//! interface between phases α and β of number densities n_α, n_β gives
//!
//! σ_αβ = λ_d (n_α² s_αα + n_β² s_ββ − 2 n_α n_β s_αβ),
//! λ_2 = −(1/3) ∫_0^h r³ cos(3πr/2h) dr ≈ 0.047568 h⁴,
//! λ_3 = −(π/8) ∫_0^h r⁴ cos(3πr/2h) dr ≈ 0.042357 h⁵,
//!
//! and Young's law (Young 1805, Phil. Trans. R. Soc. 95, 65), θ measured through the wetting
//! phase w, cos θ = (σ_ns − σ_ws)/σ_nw, which for equal number densities is
//!
//! cos θ = [s_nn − s_ww + 2(s_ws − s_ns)] / (s_nn + s_ww − 2 s_nw).
//!
//! The map has more unknowns (five strengths) than data (σ, θ). The [`Convention`] fixes the
//! free ones: s_nn = s_ww = s, s_nw = κ s, and s_ws, s_ns = (s + s_nw)/2 ± cos θ (s − s_nw)/2,
//! so both solid strengths lie in [s_nw, s]. Then σ = 2Λ s (1 − κ) with Λ = λ_d n² (or its
//! lattice-sum value, see [`crate::lattice_sum`]), and s_ws − s_ns = cos θ (s − s_nw).

use crate::correction::Correction;
use crate::error::CalibrateError;
use crate::lattice_sum::{Orientation, lattice_lambda_coefficient};
use pfsph_core::kernel::KernelKind;
use serde::Serialize;

/// Default h/Δx.
pub const DEFAULT_H_OVER_DX: f64 = 4.0;

/// Default κ = s_nw/s, chosen by measurement (docs/calibration.md, "Choice of κ"): at the
/// harness numerics, κ = 0 and 0.25 leave spurious currents of Ca ≈ 6e-3 and 1.5e-3 after
/// 6000 steps, κ = 0.5 and 0.75 bring them below 5e-4; κ = 0.5 does so with the smaller
/// error of the analytical σ map (+7 % against +10 % for a drop of R = 8Δx at h = 4Δx).
pub const DEFAULT_KAPPA: f64 = 0.5;

/// Spatial dimension of the calibration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
pub enum Dim {
    /// Two dimensions (a slice of unit depth; s in N/m, σ in N/m).
    #[default]
    #[serde(rename = "2d")]
    Two,
    /// Three dimensions (s in N, σ in N/m).
    #[serde(rename = "3d")]
    Three,
}

impl Dim {
    /// The dimension as a number.
    pub fn get(self) -> usize {
        match self {
            Dim::Two => 2,
            Dim::Three => 3,
        }
    }
}

/// Which value of the σ prefactor Λ (σ = Λ Δs) the map uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Prefactor {
    /// The continuum integral Λ = λ_d n² (DESIGN §2).
    Continuum,
    /// The discrete Kirkwood–Buff sum over the square (cubic) lattice at the actual h/Δx,
    /// averaged over interface orientations ([`crate::lattice_sum`]).
    #[default]
    LatticeSum,
}

impl Prefactor {
    /// Name for reports.
    pub fn name(self) -> &'static str {
        match self {
            Prefactor::Continuum => "continuum",
            Prefactor::LatticeSum => "lattice_sum",
        }
    }
}

/// How the free strengths are fixed: s_nn = s_ww = s, s_nw = κ s,
/// s_ws, s_ns = (s + s_nw)/2 ± cos θ (s − s_nw)/2.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Convention {
    /// κ = s_nw/s, below 1 (immiscibility).
    pub kappa: f64,
    /// Which σ prefactor the map uses.
    pub prefactor: Prefactor,
}

impl Default for Convention {
    fn default() -> Self {
        Self {
            kappa: DEFAULT_KAPPA,
            prefactor: Prefactor::default(),
        }
    }
}

/// What a user states, in SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CalibrationInput {
    /// Interfacial tension σ between the fluids (N/m).
    pub sigma: f64,
    /// Static contact angle θ, measured through the wetting phase (degrees, in [0, 180]).
    pub theta_deg: f64,
    /// Lattice spacing Δx (m); the number density is n = 1/Δx^d.
    pub dx: f64,
    /// Support radius over lattice spacing, h/Δx (3 to 5 is the useful range).
    pub h_over_dx: f64,
    /// Dimension.
    pub dim: Dim,
    /// The convention for the free strengths.
    pub convention: Convention,
    /// SPH kernel of the runs the strengths are for. The analytical map does not depend on
    /// it (the pair-wise force has its own shape); a measured [`crate::Correction`] does,
    /// through the particle arrangement the kernel's density and pressure sums settle to.
    #[serde(serialize_with = "crate::scene::kernel_name")]
    pub kernel: KernelKind,
}

impl CalibrationInput {
    /// 2D input with h/Δx = 4 and the default convention.
    pub fn new(sigma: f64, theta_deg: f64, dx: f64) -> Self {
        Self {
            sigma,
            theta_deg,
            dx,
            h_over_dx: DEFAULT_H_OVER_DX,
            dim: Dim::Two,
            convention: Convention::default(),
            kernel: KernelKind::Quintic,
        }
    }

    /// Support radius h = (h/Δx) Δx (m).
    pub fn h(&self) -> f64 {
        self.h_over_dx * self.dx
    }

    /// Lattice number density n = 1/Δx^d (m^-d).
    pub fn number_density(&self) -> f64 {
        self.dx.powi(-(self.dim.get() as i32))
    }

    /// Check every field; the error names the offending value.
    pub fn validate(&self) -> Result<(), CalibrateError> {
        if !(self.sigma.is_finite() && self.sigma > 0.0) {
            return Err(CalibrateError::SurfaceTension(self.sigma));
        }
        if !(self.theta_deg.is_finite() && (0.0..=180.0).contains(&self.theta_deg)) {
            return Err(CalibrateError::ContactAngle(self.theta_deg));
        }
        check_geometry(self.dx, self.h_over_dx)?;
        if !(self.convention.kappa.is_finite() && self.convention.kappa < 1.0) {
            return Err(CalibrateError::Kappa(self.convention.kappa));
        }
        Ok(())
    }
}

/// Check Δx > 0 and h/Δx > 1.
pub fn check_geometry(dx: f64, h_over_dx: f64) -> Result<(), CalibrateError> {
    if !(dx.is_finite() && dx > 0.0) {
        return Err(CalibrateError::LatticeSpacing(dx));
    }
    if !(h_over_dx.is_finite() && h_over_dx > 1.0) {
        return Err(CalibrateError::SupportRadius {
            h: h_over_dx * dx,
            h_over_dx,
        });
    }
    Ok(())
}

/// The five pair-wise strengths (N/m per unit depth in 2D, N in 3D).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Strengths {
    /// Non-wetting–non-wetting.
    pub s_nn: f64,
    /// Wetting–wetting.
    pub s_ww: f64,
    /// Non-wetting–wetting.
    pub s_nw: f64,
    /// Non-wetting–solid.
    pub s_ns: f64,
    /// Wetting–solid.
    pub s_ws: f64,
}

/// Phase order of [`Strengths::table`]: wetting, non-wetting, solid.
pub const PHASE_ORDER: [&str; 3] = ["wetting", "nonwetting", "solid"];

impl Strengths {
    /// The symmetric table over the phases (wetting, non-wetting, solid), s_ss = 0, as
    /// `pfsph_core::phases::PhaseTable::new` takes it.
    pub fn table(&self) -> Vec<Vec<f64>> {
        vec![
            vec![self.s_ww, self.s_nw, self.s_ws],
            vec![self.s_nw, self.s_nn, self.s_ns],
            vec![self.s_ws, self.s_ns, 0.0],
        ]
    }

    /// The two-fluid table (wetting, non-wetting), for scenes without solid.
    pub fn fluid_table(&self) -> Vec<Vec<f64>> {
        vec![vec![self.s_ww, self.s_nw], vec![self.s_nw, self.s_nn]]
    }

    /// All strengths multiplied by `f` (σ scales with f, θ is unchanged).
    pub fn scaled(&self, f: f64) -> Self {
        Self {
            s_nn: self.s_nn * f,
            s_ww: self.s_ww * f,
            s_nw: self.s_nw * f,
            s_ns: self.s_ns * f,
            s_ws: self.s_ws * f,
        }
    }

    fn check_finite(&self) -> Result<(), CalibrateError> {
        for (name, value) in [
            ("s_nn", self.s_nn),
            ("s_ww", self.s_ww),
            ("s_nw", self.s_nw),
            ("s_ns", self.s_ns),
            ("s_ws", self.s_ws),
        ] {
            if !value.is_finite() {
                return Err(CalibrateError::Strength { name, value });
            }
        }
        Ok(())
    }
}

/// Number densities of the three phases (m^-d). The solver samples all phases on one
/// lattice, so they are equal there; unequal densities are supported by the map.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Densities {
    /// Wetting.
    pub n_w: f64,
    /// Non-wetting.
    pub n_n: f64,
    /// Solid.
    pub n_s: f64,
}

impl Densities {
    /// All phases at number density `n`.
    pub fn uniform(n: f64) -> Self {
        Self {
            n_w: n,
            n_n: n,
            n_s: n,
        }
    }

    fn check(&self) -> Result<(), CalibrateError> {
        for (name, value) in [("n_w", self.n_w), ("n_n", self.n_n), ("n_s", self.n_s)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(CalibrateError::NumberDensity { name, value });
            }
        }
        Ok(())
    }
}

/// The σ prefactor λ_d (m^(d+2)) for support radius `h`, dimension `dim` and prefactor
/// choice, at h/Δx = `h_over_dx` (used by the lattice sum only):
/// continuum λ_d = c_d h^(d+2) (c_2 ≈ 0.047568, c_3 ≈ 0.042357), or the lattice-sum
/// coefficient of [`crate::lattice_sum`] averaged over interface orientations.
pub fn lambda(
    dim: Dim,
    h: f64,
    h_over_dx: f64,
    prefactor: Prefactor,
) -> Result<f64, CalibrateError> {
    let d = dim.get();
    let c = match prefactor {
        Prefactor::Continuum => pfsph_core::dim::pairwise_lambda_coefficient(d)?,
        Prefactor::LatticeSum => lattice_lambda_coefficient(dim, h_over_dx, Orientation::Average)?,
    };
    Ok(c * h.powi(d as i32 + 2))
}

/// Interfacial tensions and contact angle predicted for a set of strengths.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Properties {
    /// σ_nw (N/m).
    pub sigma: f64,
    /// σ_ns (N/m).
    pub sigma_ns: f64,
    /// σ_ws (N/m).
    pub sigma_ws: f64,
    /// cos θ = (σ_ns − σ_ws)/σ_nw; outside [−1, 1] there is no partial wetting.
    pub cos_theta: f64,
    /// θ (degrees), `None` when |cos θ| > 1 (complete wetting or drying).
    pub theta_deg: Option<f64>,
}

/// The inverse map s_ij → σ, θ (Kirkwood & Buff 1949; Young 1805; DESIGN §2):
///
/// σ_αβ = λ_d (n_α² s_αα + n_β² s_ββ − 2 n_α n_β s_αβ), cos θ = (σ_ns − σ_ws)/σ_nw,
///
/// where the solid–solid strength cancels. Refuses strengths that make the fluids
/// miscible (σ_nw ≤ 0, i.e. s_nw ≥ (n_n s_nn/n_w + n_w s_ww/n_n)/2, which is
/// (s_nn + s_ww)/2 for equal densities).
pub fn properties(s: &Strengths, n: &Densities, lambda: f64) -> Result<Properties, CalibrateError> {
    s.check_finite()?;
    n.check()?;
    if !(lambda.is_finite() && lambda > 0.0) {
        return Err(CalibrateError::Correction {
            name: "lambda",
            value: lambda,
            expected: "a finite, positive σ prefactor",
        });
    }
    let pair = |na: f64, saa: f64, nb: f64, sbb: f64, sab: f64| {
        lambda * (na * na * saa + nb * nb * sbb - 2.0 * na * nb * sab)
    };
    let sigma = pair(n.n_n, s.s_nn, n.n_w, s.s_ww, s.s_nw);
    let limit = 0.5 * (n.n_n * s.s_nn / n.n_w + n.n_w * s.s_ww / n.n_n);
    if sigma.is_nan() || sigma <= 0.0 {
        return Err(CalibrateError::Miscible {
            s_nw: s.s_nw,
            limit,
        });
    }
    // The solid's own cohesion s_ss cancels in σ_ns − σ_ws; use 0.
    let sigma_ns = pair(n.n_n, s.s_nn, n.n_s, 0.0, s.s_ns);
    let sigma_ws = pair(n.n_w, s.s_ww, n.n_s, 0.0, s.s_ws);
    let cos_theta = (sigma_ns - sigma_ws) / sigma;
    let theta_deg = (cos_theta.abs() <= 1.0).then(|| cos_theta.acos().to_degrees());
    Ok(Properties {
        sigma,
        sigma_ns,
        sigma_ws,
        cos_theta,
        theta_deg,
    })
}

/// Strengths for σ, θ under the convention, with the σ prefactor Λ = λ n² (N/m per unit of
/// s): s = σ/(2Λ(1 − κ)), s_nw = κ s, s_ws, s_ns = (s + s_nw)/2 ± cos θ (s − s_nw)/2.
pub fn strengths_for(sigma: f64, cos_theta: f64, kappa: f64, big_lambda: f64) -> Strengths {
    let s = sigma / (2.0 * big_lambda * (1.0 - kappa));
    let s_nw = kappa * s;
    let mean = 0.5 * (s + s_nw);
    let half = 0.5 * cos_theta * (s - s_nw);
    Strengths {
        s_nn: s,
        s_ww: s,
        s_nw,
        s_ns: mean - half,
        s_ws: mean + half,
    }
}

/// Which map produced a calibration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum MapKind {
    /// The analytical (mean-field) map with the convention's prefactor.
    Analytical,
    /// The analytical map corrected by a measured [`Correction`].
    Corrected,
}

/// A calibration: the strengths and what they are expected to give.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Calibration {
    /// s_nn (N/m per unit depth in 2D, N in 3D).
    pub s_nn: f64,
    /// s_ww.
    pub s_ww: f64,
    /// s_nw.
    pub s_nw: f64,
    /// s_ns.
    pub s_ns: f64,
    /// s_ws.
    pub s_ws: f64,
    /// σ these strengths are expected to give (N/m): the target.
    pub sigma: f64,
    /// θ these strengths are expected to give (degrees): the target.
    pub theta_deg: f64,
    /// σ the uncorrected analytical map (with the convention's prefactor) predicts for the
    /// strengths (N/m); equals `sigma` for an analytical calibration.
    pub sigma_analytical: f64,
    /// θ the uncorrected analytical map predicts for the strengths (degrees).
    pub theta_deg_analytical: f64,
    /// σ the continuum prefactor would predict (N/m), for comparison.
    pub sigma_continuum: f64,
    /// Which map was used.
    pub map: MapKind,
    /// The correction applied, if any.
    pub correction: Option<Correction>,
    /// The input.
    pub input: CalibrationInput,
    /// Support radius h (m).
    pub h: f64,
    /// Number density n = 1/Δx^d (m^-d).
    pub number_density: f64,
    /// The σ prefactor λ_d used (m^(d+2)).
    pub lambda: f64,
    /// Λ = λ_d n² (σ per unit of s − s_nw, times 1/2).
    pub big_lambda: f64,
    /// The continuum λ_d (m^(d+2)).
    pub lambda_continuum: f64,
}

impl Calibration {
    /// The strengths.
    pub fn strengths(&self) -> Strengths {
        Strengths {
            s_nn: self.s_nn,
            s_ww: self.s_ww,
            s_nw: self.s_nw,
            s_ns: self.s_ns,
            s_ws: self.s_ws,
        }
    }
}

/// The analytical map σ, θ → s_ij under the input's convention (no measured correction).
pub fn analytical(input: &CalibrationInput) -> Result<Calibration, CalibrateError> {
    map(input, None)
}

/// The analytical map corrected by a measured correction: the strengths are those the
/// analytical map gives for σ/f_σ and for the contact angle whose measured value is the
/// target (see [`Correction`]). The correction must have been measured at the input's
/// h/Δx, κ, prefactor and dimension.
pub fn corrected(
    input: &CalibrationInput,
    correction: &Correction,
) -> Result<Calibration, CalibrateError> {
    map(input, Some(correction))
}

fn map(
    input: &CalibrationInput,
    correction: Option<&Correction>,
) -> Result<Calibration, CalibrateError> {
    input.validate()?;
    let h = input.h();
    let n = input.number_density();
    let lam = lambda(input.dim, h, input.h_over_dx, input.convention.prefactor)?;
    let lam_c = lambda(input.dim, h, input.h_over_dx, Prefactor::Continuum)?;
    let big = lam * n * n;
    let cos_target = input.theta_deg.to_radians().cos();
    let (sigma_map, cos_map) = match correction {
        None => (input.sigma, cos_target),
        Some(c) => {
            c.check_applies(input)?;
            (input.sigma / c.sigma_factor, c.map_cos(cos_target))
        }
    };
    let s = strengths_for(sigma_map, cos_map, input.convention.kappa, big);
    let props = properties(&s, &Densities::uniform(n), lam)?;
    let cont = properties(&s, &Densities::uniform(n), lam_c)?;
    Ok(Calibration {
        s_nn: s.s_nn,
        s_ww: s.s_ww,
        s_nw: s.s_nw,
        s_ns: s.s_ns,
        s_ws: s.s_ws,
        sigma: input.sigma,
        theta_deg: input.theta_deg,
        sigma_analytical: props.sigma,
        theta_deg_analytical: props.cos_theta.clamp(-1.0, 1.0).acos().to_degrees(),
        sigma_continuum: cont.sigma,
        map: if correction.is_some() {
            MapKind::Corrected
        } else {
            MapKind::Analytical
        },
        correction: correction.cloned(),
        input: *input,
        h,
        number_density: n,
        lambda: lam,
        big_lambda: big,
        lambda_continuum: lam_c,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn forward_then_inverse_is_identity() {
        for dim in [Dim::Two, Dim::Three] {
            for theta in [0.0, 30.0, 60.0, 90.0, 120.0, 150.0, 180.0] {
                for kappa in [-0.5, 0.0, 0.5, 0.9] {
                    for prefactor in [Prefactor::Continuum, Prefactor::LatticeSum] {
                        let input = CalibrationInput {
                            sigma: 0.072,
                            theta_deg: theta,
                            dx: 2e-6,
                            h_over_dx: 4.0,
                            dim,
                            convention: Convention { kappa, prefactor },
                            kernel: KernelKind::Quintic,
                        };
                        let c = analytical(&input).unwrap();
                        let p = properties(
                            &c.strengths(),
                            &Densities::uniform(c.number_density),
                            c.lambda,
                        )
                        .unwrap();
                        assert!(
                            (p.sigma / 0.072 - 1.0).abs() < 1e-12,
                            "{dim:?} {theta} {kappa}"
                        );
                        assert!((p.cos_theta - theta.to_radians().cos()).abs() < 1e-12);
                        // Both solid strengths lie in [s_nw, s].
                        let (lo, hi) = (c.s_nw.min(c.s_nn), c.s_nw.max(c.s_nn));
                        for v in [c.s_ns, c.s_ws] {
                            assert!(v >= lo - 1e-12 * hi.abs() && v <= hi + 1e-12 * hi.abs());
                        }
                        assert_eq!(c.map, MapKind::Analytical);
                    }
                }
            }
        }
    }

    #[test]
    fn continuum_2d_closed_form() {
        // σ = 2 λ_2 n² s (1 − κ), λ_2 = 0.047568 h⁴, n = 1/Δx²: at h = 4Δx and κ = 0,
        // s = σ Δx⁴ / (2 · 0.047568 · 256 Δx⁴) = σ / 24.3548.
        let input = CalibrationInput {
            convention: Convention {
                kappa: 0.0,
                prefactor: Prefactor::Continuum,
            },
            ..CalibrationInput::new(0.05, 90.0, 1e-5)
        };
        let c = analytical(&input).unwrap();
        assert!((c.s_nn - 0.05 / (2.0 * 0.047568 * 256.0)).abs() < 2e-5 * c.s_nn);
        assert!(
            (c.s_ws - c.s_ns).abs() < 1e-15,
            "θ = 90° means equal solid strengths"
        );
        assert!(c.s_nw == 0.0);
    }

    #[test]
    fn unequal_densities_reduce_to_equal() {
        let s = Strengths {
            s_nn: 1.0,
            s_ww: 0.8,
            s_nw: 0.3,
            s_ns: 0.5,
            s_ws: 0.7,
        };
        let p = properties(&s, &Densities::uniform(2.0), 0.25).unwrap();
        // Equal densities: σ = λ n² (s_nn + s_ww − 2 s_nw), cos θ = [s_nn − s_ww + 2(s_ws − s_ns)]/(…).
        assert!((p.sigma - 0.25 * 4.0 * (1.0 + 0.8 - 0.6)).abs() < 1e-14);
        assert!((p.cos_theta - (1.0 - 0.8 + 2.0 * 0.2) / 1.2).abs() < 1e-14);
        // Unequal densities follow n_α² s_αα + n_β² s_ββ − 2 n_α n_β s_αβ.
        let q = properties(
            &s,
            &Densities {
                n_w: 1.0,
                n_n: 2.0,
                n_s: 3.0,
            },
            1.0,
        )
        .unwrap();
        assert!((q.sigma - (4.0 + 0.8 - 2.0 * 2.0 * 0.3)).abs() < 1e-14);
        let ns = 4.0 - 2.0 * 2.0 * 3.0 * 0.5;
        let ws = 0.8 - 2.0 * 3.0 * 0.7;
        assert!((q.cos_theta - (ns - ws) / q.sigma).abs() < 1e-14);
    }
}
