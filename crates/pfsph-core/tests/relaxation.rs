//! The initial relaxation (`Solver::relax`, particle shifting with the step of
//! `physics::particle_shifting::stiffest_mode`) must converge: a lattice perturbed by small
//! random displacements returns to a uniform number density, for every kernel. With the
//! earlier fixed step δr = −0.25 h² ∇C the stiffest lattice mode was amplified 2.3× per
//! iteration (quintic, h = 4 Δx) and the largest |n/n₀ − 1| grew instead.

mod common;

use pfsph_core::prelude::*;

fn perturbed_lattice(kernel: KernelKind, hdx: f64, jitter: f64, seed: u64) -> Solver<2> {
    let dx = 1e-5;
    let (domain, p) = common::periodic_box(32, 32, dx, jitter, seed);
    let eos = Eos::Tait(Tait::new(1000.0, 1.0, 7.0, 0.0).unwrap());
    let phases = PhaseTable::new(
        vec![
            Phase::fluid("w", 1e-3, eos).unwrap(),
            Phase::fluid("n", 1e-3, eos).unwrap(),
        ],
        ViscosityMean::Arithmetic,
        None,
    )
    .unwrap();
    let mut cfg = SolverConfig::new(kernel, hdx * dx, dx, domain, phases);
    cfg.guards.max_density_deviation = 0.5;
    Solver::new(cfg, p).unwrap()
}

#[test]
fn relaxation_returns_a_perturbed_lattice_to_uniform_density_for_every_kernel() {
    let mut failures = Vec::new();
    for kernel in KernelKind::ALL {
        for hdx in [3.0, 4.0] {
            // The cubic B-spline at h = 3 Δx has a transverse lattice mode of negative
            // curvature (λ_min h² = −0.80 against λ̂h² = 8.4; the pairing regime of that
            // kernel): shifting grows it at any positive step, so it is not a case to pass.
            if kernel == KernelKind::CubicSpline && hdx == 3.0 {
                continue;
            }
            for seed in [1, 2] {
                // Displacements within ±0.02 Δx: below the 0.05 Δx cap, the linear regime.
                let mut s = perturbed_lattice(kernel, hdx, 0.04, seed);
                let before = s.relax(0).unwrap();
                let after = s.relax(30).unwrap();
                assert!(
                    before > 1e-3,
                    "the perturbation must be measurable ({before})"
                );
                if after >= 0.2 * before {
                    failures.push(format!(
                        "{kernel:?} h/dx {hdx} seed {seed}: max |n/n0 - 1| {before:.3e} -> {after:.3e} after 30 iterations"
                    ));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn relaxation_leaves_an_unperturbed_lattice_where_it_is() {
    let mut s = perturbed_lattice(KernelKind::Quintic, 4.0, 0.0, 1);
    let before: Vec<_> = s.particles().pos.clone();
    let dev = s.relax(30).unwrap();
    assert!(dev < 1e-12, "{dev}");
    for (a, b) in before.iter().zip(&s.particles().pos) {
        assert!((a - b).norm() < 1e-12 * 1e-5, "{a:?} moved to {b:?}");
    }
}
