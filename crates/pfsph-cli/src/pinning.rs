//! Pinned flow: a warning before the run, not a fix.
//!
//! With the pair-wise forces (and the background pressure they need, 12 σ/h) the particle
//! lattice has a yield stress of the order of the lattice scale σ/h: below it a
//! body-force-driven fluid creeps like an elastic solid instead of flowing (docs/stability.md,
//! known issue). The scene's largest possible driving stress is that of the body force on
//! the whole extent across it,
//!
//! τ_max = ρ_max |g| L_⊥ / 2,  Π = τ_max / (σ/h),
//!
//! with L_⊥ the largest box extent across g (every extent, for a g off the axes). Measured in
//! the stress suite's two-layer channel (W = 24 Δx = L_⊥, h = 4Δx, σ = 0.03 N/m; `cargo xtask
//! stress --only Ca=…`), the kinetic energy reached, as a fraction of the viscous start-up
//! flow's: Π = 0.667 (Ca = 1): within 2.5 %; Π = 0.0667 (Ca = 0.1): about 17 %; Π ≤ 0.00667
//! (Ca ≤ 1e-2): below 0.1 %. A flux-driven scene (`[inflow]`) cannot stay pinned, since the
//! inlet imposes the displacement; there the yield acts as an extra resistance and gets no
//! warning.

/// Warn below this Π: the channel followed the viscous solution at 0.667 and no lower value
/// was measured to.
pub const PINNING_WARN_BELOW: f64 = 0.6;

/// Π = ρ_max |g| L_⊥ / 2 / (σ/h) for a body-force-driven scene with pair-wise forces
/// (σ > 0); `None` when σ or g is zero. `extent` is the box size per axis (m).
pub fn pinning_number(
    sigma: f64,
    h: f64,
    g: &[f64],
    extent: &[f64],
    densities: &[f64],
) -> Option<f64> {
    let gn = g.iter().map(|x| x * x).sum::<f64>().sqrt();
    if !(sigma > 0.0 && gn > 0.0 && h > 0.0) {
        return None;
    }
    // Across g: the axes g has (numerically) no component along; all axes otherwise.
    let across: Vec<f64> = g
        .iter()
        .zip(extent)
        .filter(|(ga, _)| ga.abs() <= 1e-12 * gn)
        .map(|(_, e)| *e)
        .collect();
    let l_perp = if across.is_empty() || g.iter().filter(|ga| ga.abs() > 1e-12 * gn).count() > 1 {
        extent.iter().copied().fold(0.0, f64::max)
    } else {
        across.iter().copied().fold(0.0, f64::max)
    };
    let rho = densities.iter().copied().fold(0.0, f64::max);
    Some(rho * gn * l_perp / 2.0 / (sigma / h))
}

/// The note `pfsph check` prints and `summary.json` keeps (setup.notes).
pub fn warning(pi: f64, sigma: f64, h: f64) -> String {
    format!(
        "warning: pinned flow expected: the largest driving stress of the body force is Π = {pi:.3e} of the lattice scale σ/h = {:.4e} Pa; below Π ≈ 0.6 the pair-wise forces hold the particles like an elastic solid (measured in a channel: Π = 0.67 reaches the viscous flow, 0.067 about 17 % of its kinetic energy, ≤ 0.0067 below 0.1 %; docs/stability.md). Raise the body force or σ's resolution (larger h/σ), or drive the flow with [inflow]",
        sigma / h
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The stress suite's Ca = 0.1 channel: ρ 1000, g 416.7 m/s² along x, W = 240 µm,
    /// σ = 0.03 N/m, h = 40 µm: Π = 1000·416.7·1.2e-4 / 750 = 0.06668.
    #[test]
    fn channel_number() {
        let pi = pinning_number(
            0.03,
            4e-5,
            &[416.7, 0.0],
            &[1.6e-4, 2.4e-4],
            &[1000.0, 1000.0],
        )
        .unwrap();
        assert!((pi - 0.066672).abs() < 1e-6, "{pi}");
        assert!(pi < PINNING_WARN_BELOW);
        // Ca = 1: ten times the body force, 0.667, no warning.
        let pi1 = pinning_number(0.03, 4e-5, &[4167.0, 0.0], &[1.6e-4, 2.4e-4], &[1000.0]).unwrap();
        assert!(pi1 > PINNING_WARN_BELOW, "{pi1}");
    }

    #[test]
    fn no_number_without_sigma_or_body_force() {
        assert!(pinning_number(0.0, 4e-5, &[1.0, 0.0], &[1.0, 1.0], &[1000.0]).is_none());
        assert!(pinning_number(0.03, 4e-5, &[0.0, 0.0], &[1.0, 1.0], &[1000.0]).is_none());
    }

    /// A body force off the axes takes the largest extent of all.
    #[test]
    fn oblique_body_force_uses_the_largest_extent() {
        let pi = pinning_number(1.0, 1.0, &[3.0, 4.0], &[2.0, 6.0], &[1.0]).unwrap();
        assert!((pi - 5.0 * 6.0 / 2.0).abs() < 1e-12);
    }
}
