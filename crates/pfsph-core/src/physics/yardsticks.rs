//! The two yardsticks the step loop is measured against (docs/benchmarks.md):
//!
//! * [`ReferenceLoop`]: the simplest correct implementation of one force evaluation over the
//!   same neighbours — a plain cell list with index indirection (Hockney & Eastwood 1988)
//!   over the particles in whatever order they are stored, periodic ghosts appended, and
//!   three separate cell scans (number density, wall extrapolation, forces), each testing
//!   r ≤ h per candidate, with the scene's terms tested per pair, `kernel.f(r)` for
//!   F = W'/r and `f64::cos` for the pair-wise profile. No neighbour list, no reordering, no
//!   packing, no blocking. It computes the same accelerations as the solver (to round-off;
//!   `tests/yardsticks.rs` checks it), and every optimisation is measured against it.
//! * [`minimal_pair_loop`]: only the pair arithmetic of a step over the solver's own
//!   neighbour list — W for the number density of fluid rows, the four wall sums of solid
//!   rows, and the pressure, viscous and pair-wise force of fluid rows, all with the
//!   solver's blocked inner loops — and nothing else: no neighbour search, no equation of
//!   state, no integration, no guards. It stands for the practical limit of a step on the
//!   machine; the whole step is reported as a multiple of it.

use super::momentum::{ForceParams, PackedParticle, pair_sum};
use super::particle_shifting::ShiftLanes;
use super::{CHUNK, LANES};
use crate::error::CoreError;
use crate::kernel::Kernel;
use crate::neighbours::{CellList, Halo};
use crate::particles::{Kind, Particles, Vector};
use crate::physics::wall_extrapolation::WallVelocity;
use crate::solver::Solver;
use rayon::prelude::*;

/// The plain reference loop (see the module documentation). Holds its scratch storage so
/// that repeated runs do not allocate.
#[derive(Debug, Clone, Default)]
pub struct ReferenceLoop<const D: usize> {
    work: Particles<D>,
    halo: Halo,
    cells: CellList<D>,
    n: Vec<f64>,
    acc: Vec<Vector<D>>,
    wall: Vec<(f64, Vector<D>)>,
}

impl<const D: usize> ReferenceLoop<D> {
    /// Number densities, pressures, wall values and accelerations for the current state of
    /// `solver` (positions, velocities, phases), in the solver's particle order. Returns
    /// the accelerations of the owned particles (zero for kinematic ones).
    pub fn run(&mut self, solver: &Solver<D>) -> Result<&[Vector<D>], CoreError> {
        let cfg = solver.config();
        match cfg.kernel {
            crate::kernel::KernelKind::Quintic => {
                self.run_with(solver, crate::kernel::Quintic::<D>::new(cfg.h)?)
            }
            crate::kernel::KernelKind::WendlandC2 => {
                self.run_with(solver, crate::kernel::WendlandC2::<D>::new(cfg.h)?)
            }
            crate::kernel::KernelKind::CubicSpline => {
                self.run_with(solver, crate::kernel::CubicSpline::<D>::new(cfg.h)?)
            }
        }
    }

    fn run_with<K: Kernel<D>>(
        &mut self,
        solver: &Solver<D>,
        kernel: K,
    ) -> Result<&[Vector<D>], CoreError> {
        let cfg = solver.config();
        let h = cfg.h;
        let n0 = solver.rest_number_density();
        let phases = &cfg.phases;
        let w = &mut self.work;
        w.clone_from(solver.particles());
        let n_owned = w.len();
        for x in w.pos.iter_mut() {
            cfg.domain.wrap(x);
        }
        self.halo.build(w, &cfg.domain, h);
        self.cells.build(&w.pos, h)?;
        let cells = &self.cells;

        // Number density of non-solid particles (self term included); n₀ for solids.
        let pos = &w.pos;
        let kind = &w.kind;
        self.n.clear();
        self.n.par_extend((0..n_owned).into_par_iter().map(|i| {
            if kind[i] == Kind::Solid {
                return n0;
            }
            let mut sum = 0.0;
            for_each_candidate(cells, &pos[i], |j| {
                let r = (pos[i] - pos[j]).norm();
                if r <= h {
                    sum += kernel.w(r);
                }
            });
            sum
        }));
        w.n[..n_owned].copy_from_slice(&self.n);
        // Pressure from each fluid's equation of state.
        for i in 0..n_owned {
            if w.kind[i] != Kind::Solid {
                let eos = phases.phases()[w.phase[i] as usize].eos();
                w.p[i] = eos.map_or(0.0, |e| e.pressure(w.n[i] / n0));
            }
        }
        self.halo.sync_scalars(w);

        // Wall pressure and velocity (Adami et al. 2012) from the fluid neighbours.
        if phases.has_solid() {
            let g = solver.body_force();
            let (pos, vel, kind, mass, nn, p, vp) = (
                &w.pos,
                &w.vel,
                &w.kind,
                &w.mass,
                &w.n,
                &w.p,
                &w.vel_prescribed,
            );
            self.wall.clear();
            self.wall.par_extend((0..n_owned).into_par_iter().map(|i| {
                if kind[i] != Kind::Solid {
                    return (p[i], vel[i]);
                }
                let (mut sw, mut sp) = (0.0, 0.0);
                let (mut sv, mut sr) = (Vector::<D>::zeros(), Vector::<D>::zeros());
                for_each_candidate(cells, &pos[i], |j| {
                    if kind[j] == Kind::Solid {
                        return;
                    }
                    let d = pos[i] - pos[j];
                    let r = d.norm();
                    if r <= h {
                        let wij = kernel.w(r);
                        sw += wij;
                        sp += p[j] * wij;
                        sv += vel[j] * wij;
                        sr += d * (mass[j] * nn[j] * wij);
                    }
                });
                if sw > 0.0 {
                    let v = match cfg.wall_velocity {
                        WallVelocity::Zero => vp[i],
                        WallVelocity::Extrapolated => 2.0 * vp[i] - sv / sw,
                    };
                    ((sp + g.dot(&sr)) / sw, v)
                } else {
                    (0.0, vp[i])
                }
            }));
            for (i, &(pw, vw)) in self.wall.iter().enumerate() {
                if w.kind[i] == Kind::Solid {
                    w.p[i] = pw;
                    w.vel[i] = vw;
                }
            }
            self.halo.sync_all(w);
        }

        // Forces, the scene's terms tested per pair.
        let pairwise = phases.has_pairwise();
        let viscous = phases.max_kinematic_viscosity() > 0.0;
        let g = solver.body_force();
        let k = 1.5 * std::f64::consts::PI / h;
        let (pos, vel, kind, mass, nn, p, ph) =
            (&w.pos, &w.vel, &w.kind, &w.mass, &w.n, &w.p, &w.phase);
        self.acc.clear();
        self.acc.par_extend((0..n_owned).into_par_iter().map(|i| {
            if kind[i] != Kind::Fluid {
                return Vector::<D>::zeros();
            }
            let mut f = Vector::<D>::zeros();
            for_each_candidate(cells, &pos[i], |j| {
                if j == i {
                    return;
                }
                let d = pos[i] - pos[j];
                let r = d.norm();
                if r > h {
                    return;
                }
                let grad = d * kernel.f(r);
                f -= grad * (p[i] / (nn[i] * nn[i]) + p[j] / (nn[j] * nn[j]));
                if viscous {
                    let coef = phases.visc_coefficient(ph[i], ph[j]) / (nn[i] * nn[j]);
                    f += (vel[i] - vel[j]) * (coef * kernel.f(r));
                }
                if pairwise && r > 0.0 {
                    f += d * (phases.s(ph[i], ph[j]) * (k * r).cos() / r);
                }
            });
            f / mass[i] + g
        }));
        Ok(&self.acc)
    }
}

/// Calls `f(j)` for every particle of the 3^D cells around `x`.
#[inline]
fn for_each_candidate<const D: usize>(
    cells: &CellList<D>,
    x: &Vector<D>,
    mut f: impl FnMut(usize),
) {
    let c = cells.grid.coords(x);
    cells.grid.for_each_adjacent(&c, |cell| {
        for &j in cells.cell_particles(cell) {
            f(j as usize);
        }
    });
}

/// What the minimal loop computed (kept so that the optimiser cannot drop the work).
#[derive(Debug, Clone, Default)]
pub struct MinimalOutput<const D: usize> {
    /// Σ W per fluid row, the wall sums' Σ W per solid row.
    pub sums: Vec<f64>,
    /// Force sums per fluid row.
    pub forces: Vec<[f64; D]>,
}

/// The minimal pair loop over the solver's current neighbour list and packed inputs (see
/// the module documentation): the pair arithmetic of one step and nothing else, with the
/// scene's terms as the solver runs them. Call after a step or [`Solver::compute_forces`].
pub fn minimal_pair_loop<const D: usize>(
    solver: &Solver<D>,
    out: &mut MinimalOutput<D>,
) -> Result<(), CoreError> {
    let cfg = solver.config();
    match cfg.kernel {
        crate::kernel::KernelKind::Quintic => {
            minimal_with(solver, crate::kernel::Quintic::<D>::new(cfg.h)?, out)
        }
        crate::kernel::KernelKind::WendlandC2 => {
            minimal_with(solver, crate::kernel::WendlandC2::<D>::new(cfg.h)?, out)
        }
        crate::kernel::KernelKind::CubicSpline => {
            minimal_with(solver, crate::kernel::CubicSpline::<D>::new(cfg.h)?, out)
        }
    }
    Ok(())
}

fn minimal_with<K: Kernel<D>, const D: usize>(
    solver: &Solver<D>,
    kernel: K,
    out: &mut MinimalOutput<D>,
) {
    let phases = &solver.config().phases;
    let pairwise = phases.has_pairwise() || solver.forces_all_terms();
    let viscous = phases.max_kinematic_viscosity() > 0.0 || solver.forces_all_terms();
    match (pairwise, viscous) {
        (true, true) => minimal_typed::<K, D, true, true>(solver, kernel, out),
        (true, false) => minimal_typed::<K, D, true, false>(solver, kernel, out),
        (false, true) => minimal_typed::<K, D, false, true>(solver, kernel, out),
        (false, false) => minimal_typed::<K, D, false, false>(solver, kernel, out),
    }
}

fn minimal_typed<K: Kernel<D>, const D: usize, const PAIRWISE: bool, const VISCOUS: bool>(
    solver: &Solver<D>,
    kernel: K,
    out: &mut MinimalOutput<D>,
) {
    let list = solver.neighbour_list();
    let packed = solver.packed_particles();
    let kind = &solver.particles().kind;
    let n_owned = kind.len();
    let cfg = solver.config();
    let params = ForceParams {
        g: cfg.body_force,
        visc: &cfg.phases.visc,
        s: &cfg.phases.s,
    };
    let k_cos = 1.5 * std::f64::consts::PI / kernel.h();
    let tiny = 1e-12 * kernel.h();
    let w0 = kernel.w(0.0);
    out.sums.resize(n_owned, 0.0);
    out.forces.resize(n_owned, [0.0; D]);
    out.sums
        .par_chunks_mut(CHUNK)
        .zip(out.forces.par_chunks_mut(CHUNK))
        .enumerate()
        .for_each(|(c, (s_c, f_c))| {
            for (k, (s, f)) in s_c.iter_mut().zip(f_c.iter_mut()).enumerate() {
                let i = c * CHUNK + k;
                let row = list.row(i);
                if kind[i] == Kind::Solid {
                    *s = wall_sums(&kernel, packed, i, row);
                } else {
                    *s = w0 + density_sum(&kernel, packed, i, row);
                    if kind[i] == Kind::Fluid {
                        *f = pair_sum::<K, D, PAIRWISE, VISCOUS, false, false, false>(
                            &kernel,
                            &params,
                            packed,
                            i,
                            row,
                            k_cos,
                            tiny,
                            &mut ShiftLanes::default(),
                            (0.0, 0.0, &mut [0.0; D]),
                        );
                    }
                }
            }
        });
}

/// Σ_j W(r_ij) over a row, in blocks of [`LANES`] (padding with the particle itself is
/// replaced by r² = 4h², where W vanishes).
#[inline(always)]
fn density_sum<K: Kernel<D>, const D: usize>(
    kernel: &K,
    packed: &[PackedParticle<D>],
    i: usize,
    row: &[u32],
) -> f64 {
    let me = &packed[i];
    let far = 4.0 * kernel.h() * kernel.h();
    let mut acc = [0.0f64; LANES];
    for blk in row.chunks(LANES) {
        let mut r2 = [far; LANES];
        for (l, &j) in blk.iter().enumerate() {
            let q = &packed[j as usize];
            let mut s = 0.0;
            for a in 0..D {
                let d = me.x[a] - q.x[a];
                s += d * d;
            }
            r2[l] = s;
        }
        for l in 0..LANES {
            acc[l] += kernel.w(r2[l].sqrt());
        }
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3])
}

/// The four wall sums of a solid row (Σ W, Σ P W, Σ v W, Σ ρ r W; P and ρ stood in for by
/// the packed P/n² and 1/n, the arithmetic being the same), returned folded into one number.
#[inline(always)]
fn wall_sums<K: Kernel<D>, const D: usize>(
    kernel: &K,
    packed: &[PackedParticle<D>],
    i: usize,
    row: &[u32],
) -> f64 {
    let me = &packed[i];
    let (mut sw, mut sp) = (0.0, 0.0);
    let (mut sv, mut sr) = ([0.0; D], [0.0; D]);
    for &j in row {
        let q = &packed[j as usize];
        let mut r2 = 0.0;
        let mut d = [0.0; D];
        for a in 0..D {
            d[a] = me.x[a] - q.x[a];
            r2 += d[a] * d[a];
        }
        let w = kernel.w(r2.sqrt());
        sw += w;
        sp += q.p_over_n2 * w;
        for a in 0..D {
            sv[a] += q.v[a] * w;
            sr[a] += d[a] * (q.inv_n * w);
        }
    }
    sw + sp + sv.iter().sum::<f64>() + sr.iter().sum::<f64>()
}
