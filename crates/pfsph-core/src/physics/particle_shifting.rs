//! Particle shifting for the initial relaxation (Xu, Stansby & Laurence 2009; Lind et al.
//! 2012): every fluid particle is moved down the gradient of the particle concentration
//! C_i = Σ_j W_ij / n_j (solids included, with n = n₀),
//!
//! δr_i = −ω ∇C_i / λ̂,  ∇C_i = Σ_j F(r_ij) (r_i − r_j) / n_j,
//!
//! capped at `max_shift` per iteration. On a uniform arrangement ∇C = 0 and nothing moves;
//! a locally compressed spot (C > 1) pushes its particles apart. This is geometric
//! relaxation: no time step, no velocities, so it works whatever the viscosity.
//!
//! **Step size.** The iteration is a Richardson iteration on the particle displacements u.
//! Linearised about a square (cubic) lattice of spacing Δx, a displacement mode
//! u_j = û e^{ik·x_j} changes ∇C by A(k) û with the symbol
//!
//! A(k) = Σ_j (1 − cos k·r_j) H_W(r_j) / n₀,
//!
//! H_W the Hessian of W, so one iteration multiplies the mode by 1 − (ω/λ̂) A(k). It
//! converges if (ω/λ̂) λ_max(A) < 2 for every k in the Brillouin zone. λ̂ =
//! max_k tr A(k) (the lattice sum of the Laplacian ∇²W = W'' + (D − 1) W'/r, [`stiffest_mode`])
//! bounds λ_max from above wherever the other eigenvalues are ≥ 0, and equals it to 0.4 % for
//! the three kernels at h/Δx = 3 and 4 in 2D (the transverse eigenvalue of the stiffest mode
//! is ≈ 0): λ̂h² = 13.3 (quintic), 10.3 (Wendland C2), 9.3 (cubic B-spline) at h/Δx = 4.
//! ω = 1 removes the stiffest mode in one iteration but leaves the long waves (A ∝ k²) slow;
//! ω = [`RELAXATION_FACTOR`] = 1.5 multiplies the stiffest mode by −0.5 and the long waves
//! decay 1.5 times faster, with a margin of 4/3 to the stability limit ω = 2. On a periodic
//! lattice jittered by ±0.02 Δx, 30 iterations cut the largest |n/n₀ − 1| 7.8- to 14-fold
//! for the three kernels at h = 3 and 4 Δx (`tests/relaxation.rs`). One case cannot
//! converge at any step: the cubic B-spline at h = 3 Δx, whose symbol has a negative
//! transverse eigenvalue (λ_min h² = −0.80, its pairing regime); at h = 4 Δx it is −0.16
//! and 30 iterations still cut the deviation thirteenfold.
//!
//! The previous fixed step δr = −0.25 h² ∇C had a gain of 1 − 0.25 λ̂h² = −2.3 at the
//! stiffest quintic mode: the iteration amplified it until the cap held it, and 30
//! iterations left a bulk number-density noise of ±2 % on the drainage micromodels
//! (docs/stability.md, "The initial relaxation").

use super::CHUNK;
use crate::kernel::Kernel;
use crate::neighbours::NeighbourList;
use crate::particles::{Kind, Vector};
use rayon::prelude::*;

/// ω: the step as a multiple of the one that removes the stiffest lattice mode exactly
/// (stable below 2; see the module documentation).
pub const RELAXATION_FACTOR: f64 = 1.5;

/// Points per axis of the wavenumber grid over [0, π/Δx]^D on which [`stiffest_mode`]
/// maximises the symbol (by the lattice's reflection symmetry this covers the zone).
const MODE_GRID: usize = 25;

/// λ̂ = max_k Σ_j (1 − cos k·r_j) ∇²W(r_j) / n₀ (m⁻²) over the square (cubic) lattice of
/// spacing `dx`, n₀ = Σ_j W(r_j) its number density: the largest eigenvalue of the
/// linearised shifting operator (see the module documentation). δr = −∇C/λ̂ removes that mode
/// in one iteration.
pub fn stiffest_mode<K: Kernel<D>, const D: usize>(kernel: &K, dx: f64) -> f64 {
    let h = kernel.h();
    let m = (h / dx).ceil() as i64 + 1;
    let side = (2 * m + 1) as usize;
    let eps = 1e-6 * h;
    let n0 = super::number_density::lattice_number_density(kernel, dx);
    // (offset, ∇²W) for every lattice neighbour inside the support.
    let mut offsets: Vec<([f64; D], f64)> = Vec::new();
    for lin in 0..side.pow(D as u32) {
        let mut rest = lin;
        let mut r = [0.0; D];
        for c in r.iter_mut() {
            *c = ((rest % side) as i64 - m) as f64 * dx;
            rest /= side;
        }
        let d = r.iter().map(|c| c * c).sum::<f64>().sqrt();
        if d > 0.0 && d < h {
            let w2 = (kernel.dw_dr(d + eps) - kernel.dw_dr(d - eps)) / (2.0 * eps);
            let lap = w2 + (D as f64 - 1.0) * kernel.dw_dr(d) / d;
            offsets.push((r, lap));
        }
    }
    let mut best = 0.0f64;
    for lin in 0..MODE_GRID.pow(D as u32) {
        let mut rest = lin;
        let mut k = [0.0; D];
        for c in k.iter_mut() {
            *c = (rest % MODE_GRID) as f64 * std::f64::consts::PI / (dx * (MODE_GRID - 1) as f64);
            rest /= MODE_GRID;
        }
        let tr: f64 = offsets
            .iter()
            .map(|(r, lap)| {
                let phase: f64 = r.iter().zip(&k).map(|(a, b)| a * b).sum();
                (1.0 - phase.cos()) * lap
            })
            .sum();
        best = best.max(tr / n0);
    }
    best
}

#[allow(clippy::too_many_arguments)]
/// Shift δr_i = −`step` ∇C_i of each owned fluid particle (zero for kinematic ones) into
/// `shift`, `step` in m² (ω/λ̂ for the relaxation); returns the largest shift length (m).
pub fn shifts<K: Kernel<D>, const D: usize>(
    kernel: &K,
    pos: &[Vector<D>],
    inv_n: &[f64],
    kind: &[Kind],
    list: &NeighbourList,
    step: f64,
    max_shift: f64,
    shift: &mut [Vector<D>],
) -> f64 {
    shift
        .par_chunks_mut(CHUNK)
        .enumerate()
        .map(|(c, s_c)| {
            let mut largest = 0.0f64;
            for (k, s) in s_c.iter_mut().enumerate() {
                let i = c * CHUNK + k;
                if kind[i] != Kind::Fluid {
                    *s = Vector::<D>::zeros();
                    continue;
                }
                let mut g = Vector::<D>::zeros();
                for &j in list.row(i) {
                    let j = j as usize;
                    let d = pos[i] - pos[j];
                    g += d * (kernel.f(d.norm()) * inv_n[j]);
                }
                let mut ds = g * (-step);
                let len = ds.norm();
                if len > max_shift {
                    ds *= max_shift / len;
                }
                largest = largest.max(ds.norm());
                *s = ds;
            }
            largest
        })
        .reduce(|| 0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::{CubicSpline, Quintic, WendlandC2};

    /// λ̂h² against an independent evaluation of the same lattice sums (numpy, Hessian by
    /// finite differences and its largest eigenvalue on a 48 × 48 wavenumber grid:
    /// 13.32, 10.30, 9.31 at h/Δx = 4 and 14.15, 10.67, 8.40 at h/Δx = 3 in 2D).
    #[test]
    fn the_stiffest_lattice_mode_matches_the_hessian_eigenvalues() {
        let dx = 1.0e-5;
        for (hdx, expected) in [(4.0, [13.32, 10.30, 9.31]), (3.0, [14.15, 10.67, 8.40])] {
            let h = hdx * dx;
            let got = [
                stiffest_mode(&Quintic::<2>::new(h).unwrap(), dx) * h * h,
                stiffest_mode(&WendlandC2::<2>::new(h).unwrap(), dx) * h * h,
                stiffest_mode(&CubicSpline::<2>::new(h).unwrap(), dx) * h * h,
            ];
            for (g, e) in got.iter().zip(expected) {
                assert!(
                    (g / e - 1.0).abs() < 0.01,
                    "h/dx {hdx}: {got:?} against {expected:?}"
                );
            }
        }
    }

    /// In 1D the symbol is exactly scalar: A(π/Δx) = Σ_j (1 − (−1)^j) W''(jΔx)/n₀, the
    /// alternating mode, which the grid contains.
    #[test]
    fn in_one_dimension_the_alternating_mode_bounds_the_grid_maximum() {
        let dx = 1.0e-5;
        let k = Quintic::<1>::new(4.0 * dx).unwrap();
        let eps = 1e-6 * k.h();
        let (mut n0, mut alt) = (0.0, 0.0);
        for j in -5i32..=5 {
            let r = (j as f64 * dx).abs();
            n0 += k.w(r);
            if j != 0 && r < k.h() {
                let w2 = (k.dw_dr(r + eps) - k.dw_dr(r - eps)) / (2.0 * eps);
                alt += (1.0 - (-1f64).powi(j)) * w2;
            }
        }
        let lam = stiffest_mode(&k, dx);
        assert!(lam >= alt / n0 * (1.0 - 1e-9), "{lam} against {}", alt / n0);
    }
}
