//! Mechanical pressure of each particle from the public particle data: the EOS pressure
//! plus the virial of the pair-wise forces (DESIGN §2; Irving & Kirkwood 1950 for the pair
//! virial, Tartakovsky & Meakin 2005 for the force):
//!
//! P_i = P_EOS,i + (n_i/(2D)) Σ_j r_ij · F_ij,  F_ij = s_ij cos(3π r_ij/2h) e_ij,
//!
//! with, where the scene has one, the phase-blind repulsive core's
//! s_c max(cos(3π r_ij/2h), 0) e_ij added to F_ij (pfsph-core `physics::repulsive_core`);
//! and, as a diagnostic, the virial of the SPH pressure pair force
//! f_ij = −(P_i/n_i² + P_j/n_j²) ∇_i W_ij, P^SPH_i = (n_i/(2D)) Σ_j r_ij · f_ij, which
//! equals P_EOS,i in a uniform, isotropic bulk (Σ_j r_ij ∂W/∂r = −D n) and departs from it
//! where the particle arrangement is anisotropic.
//!
//! The neighbour search reuses the core's periodic halo and cell list on a copy of the
//! particles, so the solver is untouched.

use crate::error::CalibrateError;
use pfsph_core::kernel::{CubicSpline, Kernel, KernelKind, Quintic, WendlandC2};
use pfsph_core::neighbours::{CellList, Halo};
use pfsph_core::particles::{Kind, Vector};
use pfsph_core::physics::pairwise_force::PairwiseProfile;
use pfsph_core::physics::repulsive_core::core_virial;
use pfsph_core::solver::Solver;

/// Per-particle pressures of the owned particles (Pa); solid entries are zero.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ParticlePressures {
    /// EOS pressure P_EOS,i.
    pub eos: Vec<f64>,
    /// Pair-wise force virial (n_i/(2D)) Σ_j r_ij·F_ij.
    pub pairwise_virial: Vec<f64>,
    /// SPH pressure-force virial (n_i/(2D)) Σ_j r_ij·f_ij.
    pub sph_virial: Vec<f64>,
}

impl ParticlePressures {
    /// Mechanical pressure P_EOS + pair-wise virial of particle `i`.
    pub fn mechanical(&self, i: usize) -> f64 {
        self.eos[i] + self.pairwise_virial[i]
    }
}

/// Compute the pressures of every owned particle of `solver` in its current state.
pub fn particle_pressures<const D: usize>(
    solver: &Solver<D>,
) -> Result<ParticlePressures, CalibrateError> {
    let cfg = solver.config();
    match cfg.kernel {
        KernelKind::Quintic => pressures(solver, Quintic::<D>::new(cfg.h)?),
        KernelKind::WendlandC2 => pressures(solver, WendlandC2::<D>::new(cfg.h)?),
        KernelKind::CubicSpline => pressures(solver, CubicSpline::<D>::new(cfg.h)?),
    }
}

fn pressures<const D: usize, K: Kernel<D>>(
    solver: &Solver<D>,
    kernel: K,
) -> Result<ParticlePressures, CalibrateError> {
    let cfg = solver.config();
    let h = cfg.h;
    let phases = &cfg.phases;
    let mut p = solver.particles().clone();
    let n_owned = p.len();
    for x in p.pos.iter_mut() {
        cfg.domain.wrap(x);
    }
    let mut halo = Halo::default();
    halo.build(&mut p, &cfg.domain, h);
    let mut cells = CellList::<D>::default();
    cells.build(&p.pos, h)?;
    let profile = PairwiseProfile::new(h);
    let h2 = h * h;
    let mut out = ParticlePressures {
        eos: vec![0.0; n_owned],
        pairwise_virial: vec![0.0; n_owned],
        sph_virial: vec![0.0; n_owned],
    };
    let inv_2d = 1.0 / (2.0 * D as f64);
    for i in 0..n_owned {
        if p.kind[i] == Kind::Solid {
            continue;
        }
        let xi: Vector<D> = p.pos[i];
        let ni = p.n[i];
        let pi_n2 = p.p[i] / (ni * ni);
        let (mut vir_pw, mut vir_sph) = (0.0, 0.0);
        let c = cells.grid.coords(&xi);
        cells.grid.for_each_adjacent(&c, |cell| {
            for &j in cells.cell_particles(cell) {
                let j = j as usize;
                if j == i {
                    continue;
                }
                let d = xi - p.pos[j];
                let r2 = d.norm_squared();
                if r2 > h2 {
                    continue;
                }
                let r = r2.sqrt();
                vir_pw += profile.virial(phases.s(p.phase[i], p.phase[j]), r)
                    + core_virial(cfg.repulsive_core, h, r);
                let nj = p.n[j];
                vir_sph -= (pi_n2 + p.p[j] / (nj * nj)) * kernel.f(r) * r2;
            }
        });
        out.eos[i] = p.p[i];
        out.pairwise_virial[i] = ni * inv_2d * vir_pw;
        out.sph_virial[i] = ni * inv_2d * vir_sph;
    }
    Ok(out)
}
