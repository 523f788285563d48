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
//!
//! **During the run** ([`run_shifts`], scene key `shifting.coefficient`, off by default), the
//! same gradient moves each free fluid particle after every step by Lind et al.'s (2012,
//! J. Comput. Phys. 231, 1499, eq. 13) diffusion-like shift
//!
//! δr_i = −A h |v_i| Δt ∇C_i,
//!
//! h the support radius (Lind's 2h; A = 1 here is their A = 2), capped at the step 1/λ̂ that
//! removes the stiffest lattice mode (so it never amplifies one) and at
//! [`MAX_RUN_SHIFT`] Δx. A particle that sees the other fluid keeps only the component of its
//! shift tangential to the fluid-fluid interface, whose normal is the colour gradient
//! Σ_{j of the other fluid} F(r_ij) r_ij / n_j (the free-surface rule of Lind et al., applied to
//! the fluid-fluid interface as Mokos et al. 2017, Comput. Part. Mech. 4, 1): shifting then
//! does not carry particles across the interface that the pair-wise forces hold. Velocities
//! are not corrected for the shift (Lind et al.'s Taylor correction is first order in δr,
//! which is of order A |v| Δt ∇C h ≪ |v| Δt); mass and momentum are unchanged by it.
//!
//! The solver accumulates the row sums in its force pass, which already has r_ij, F(r_ij)
//! and the neighbour's record (`momentum::accelerations_packed` with a shift; the pass costs
//! 7–13 % more on the drainage micromodel, against 24–48 % for the separate pass,
//! docs/benchmarks.md). [`run_shifts`] is the separate pass, kept as its oracle and for the
//! other force loops; both fill [`ShiftLanes`] with the same arithmetic in the same order
//! and give bitwise the same shifts.

use super::{CHUNK, LANES};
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

/// Largest in-run shift of a particle per step (in Δx).
pub const MAX_RUN_SHIFT: f64 = 0.01;

/// What [`run_shifts`] reads of every particle (owned and ghosts), packed into one record so
/// that a neighbour costs one load.
#[derive(Debug, Clone, Copy)]
pub struct ShiftPoint<const D: usize> {
    /// Position (m).
    pub x: [f64; D],
    /// 1/n (m^D); solids at 1/n₀.
    pub inv_n: f64,
    /// Phase index for fluid and buffer particles, [`SOLID_TAG`] for solids.
    pub tag: u32,
}

impl<const D: usize> Default for ShiftPoint<D> {
    fn default() -> Self {
        Self {
            x: [0.0; D],
            inv_n: 0.0,
            tag: 0,
        }
    }
}

/// [`ShiftPoint::tag`] of a solid particle.
pub const SOLID_TAG: u32 = u32::MAX;

/// The constants of an in-run shift (see [`run_shifts`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunShift {
    /// A h Δt (m·s): the shift is `coef` |v_i| ∇C_i.
    pub coef: f64,
    /// 1/λ̂ (m²): the largest `coef` |v_i| (the step that removes the stiffest lattice mode).
    pub cap: f64,
    /// Largest shift length (m).
    pub max_shift: f64,
}

/// Lane accumulators of one row of an in-run shift: ∇C, the other fluid's part of it (the
/// interface normal), and the number of the other fluid's neighbours. [`run_shifts`] and the
/// force pass it is fused into (`momentum::accelerations_packed` with a shift) fill them
/// with the same arithmetic in the same order, so their shifts are bitwise equal.
#[derive(Debug, Clone, Copy)]
pub struct ShiftLanes<const D: usize> {
    /// Σ_j F(r_ij) r_ij / n_j, lane-wise.
    pub g: [[f64; LANES]; D],
    /// The same over the other fluid's neighbours.
    pub normal: [[f64; LANES]; D],
    /// Count of the other fluid's neighbours.
    pub others: [f64; LANES],
}

impl RunShift {
    /// No shift (the constants of a pass without one).
    pub const OFF: RunShift = RunShift {
        coef: 0.0,
        cap: 0.0,
        max_shift: 0.0,
    };
}

impl<const D: usize> Default for ShiftLanes<D> {
    fn default() -> Self {
        Self {
            g: [[0.0; LANES]; D],
            normal: [[0.0; LANES]; D],
            others: [0.0; LANES],
        }
    }
}

impl<const D: usize> ShiftLanes<D> {
    /// Add lane `l`'s pair: `d` = r_i − r_j, `w` = F(r_ij)/n_j, `other` 1 for a particle of
    /// the other fluid and 0 otherwise.
    #[inline(always)]
    pub fn add(&mut self, l: usize, d: &[[f64; LANES]; D], w: f64, other: f64) {
        let wo = w * other;
        for a in 0..D {
            self.g[a][l] += d[a][l] * w;
            self.normal[a][l] += d[a][l] * wo;
        }
        self.others[l] += other;
    }

    /// The shift of a free fluid particle moving at `v` whose row filled these lanes:
    /// −min(coef |v|, cap) ∇C, less its interface-normal part where the row saw the other
    /// fluid, at most `max_shift` long.
    #[inline(always)]
    pub fn shift(&self, rs: &RunShift, v: &Vector<D>) -> Vector<D> {
        let step = (rs.coef * v.norm()).min(rs.cap);
        if step <= 0.0 {
            return Vector::<D>::zeros();
        }
        let sum = |acc: &[f64; LANES]| (acc[0] + acc[1]) + (acc[2] + acc[3]);
        let mut ds = Vector::<D>::from_fn(|a, _| -step * sum(&self.g[a]));
        if sum(&self.others) > 0.0 {
            let n = Vector::<D>::from_fn(|a, _| sum(&self.normal[a]));
            let len = n.norm();
            if len > 0.0 {
                let nh = n / len;
                ds -= nh * ds.dot(&nh);
            }
        }
        let len = ds.norm();
        if len > rs.max_shift {
            ds *= rs.max_shift / len;
        }
        ds
    }
}

impl<const D: usize> ShiftPoint<D> {
    /// Pack a particle.
    #[inline(always)]
    pub fn new(x: &Vector<D>, inv_n: f64, phase: u8, kind: Kind) -> Self {
        Self {
            x: std::array::from_fn(|a| x[a]),
            inv_n,
            tag: if kind == Kind::Solid {
                SOLID_TAG
            } else {
                u32::from(phase)
            },
        }
    }
}

/// In-run shift δr_i = −min(`rs.coef` |v_i|, `rs.cap`) ∇C_i ([`RunShift`]) of every owned
/// free fluid particle (`kind[i]` = fluid; `vel` and `kind` over the owned particles,
/// `points` over owned particles and ghosts) into `shift` (zero for solids and buffers), its
/// interface-normal part removed where the particle sees the other fluid, each at most
/// `rs.max_shift` (m) long. Returns the largest shift length (m). The row sums run in blocks
/// of [`LANES`] neighbours like the force pass (`simd`: the AVX2 twin where the CPU has it;
/// the same results bitwise).
///
/// This separate pass is the oracle of the fused one the solver runs
/// (`momentum::accelerations_packed` with a shift, which accumulates the same sums in the force
/// pass's pair loop and gives bitwise the same shifts): it is kept for scenes run with
/// another force loop (`PassOptions::force_loop`) and as the test reference.
#[allow(clippy::too_many_arguments)]
pub fn run_shifts<K: Kernel<D>, const D: usize>(
    kernel: &K,
    points: &[ShiftPoint<D>],
    vel: &[Vector<D>],
    kind: &[Kind],
    list: &NeighbourList,
    rs: &RunShift,
    simd: bool,
    shift: &mut [Vector<D>],
) -> f64 {
    let wide = super::avx2(simd);
    let args = ShiftArgs {
        kernel,
        points,
        vel,
        kind,
        list,
        rs,
    };
    shift
        .par_chunks_mut(CHUNK)
        .enumerate()
        .map(|(c, s_c)| {
            #[cfg(target_arch = "x86_64")]
            if wide {
                // SAFETY: the only precondition of a `#[target_feature(enable = "avx2")]`
                // function is that the CPU has AVX2, which `avx2` detected at run time.
                return unsafe { shift_chunk_avx2(&args, c * CHUNK, s_c) };
            }
            let _ = wide;
            shift_chunk::<K, D, false>(&args, c * CHUNK, s_c)
        })
        .reduce(|| 0.0, f64::max)
}

/// What every chunk of [`run_shifts`] shares.
struct ShiftArgs<'a, K, const D: usize> {
    kernel: &'a K,
    points: &'a [ShiftPoint<D>],
    vel: &'a [Vector<D>],
    kind: &'a [Kind],
    list: &'a NeighbourList,
    rs: &'a RunShift,
}

/// [`shift_chunk`] compiled for AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn shift_chunk_avx2<K: Kernel<D>, const D: usize>(
    args: &ShiftArgs<'_, K, D>,
    i0: usize,
    s_c: &mut [Vector<D>],
) -> f64 {
    shift_chunk::<K, D, true>(args, i0, s_c)
}

/// One block of [`LANES`] neighbours `js` of `me`: gather, then lane-wise arithmetic.
#[inline(always)]
fn shift_block<K: Kernel<D>, const D: usize>(
    kernel: &K,
    points: &[ShiftPoint<D>],
    me: &ShiftPoint<D>,
    js: &[usize; LANES],
    tiny: f64,
    lanes: &mut ShiftLanes<D>,
) {
    let mut d = [[0.0f64; LANES]; D];
    let mut inv_n = [0.0f64; LANES];
    let mut other = [0.0f64; LANES];
    for l in 0..LANES {
        let q = &points[js[l]];
        for a in 0..D {
            d[a][l] = me.x[a] - q.x[a];
        }
        inv_n[l] = q.inv_n;
        // 1 for a particle of the other fluid, 0 for the same fluid or a solid.
        other[l] = f64::from(u8::from((q.tag != me.tag) & (q.tag != SOLID_TAG)));
    }
    for l in 0..LANES {
        let mut r2 = 0.0;
        for a in 0..D {
            r2 += d[a][l] * d[a][l];
        }
        let r = r2.sqrt();
        let inv_r = 1.0 / if r > tiny { r } else { tiny };
        let w = kernel.dw_dr(r) * inv_r * inv_n[l];
        lanes.add(l, &d, w, other[l]);
    }
}

/// One chunk of [`run_shifts`], rows `i0 ..`; returns its largest shift.
#[inline(always)]
fn shift_chunk<K: Kernel<D>, const D: usize, const WIDE: bool>(
    args: &ShiftArgs<'_, K, D>,
    i0: usize,
    s_c: &mut [Vector<D>],
) -> f64 {
    let tiny = 1e-12 * args.kernel.h();
    let mut largest = 0.0f64;
    for (k, s) in s_c.iter_mut().enumerate() {
        let i = i0 + k;
        *s = Vector::<D>::zeros();
        if args.kind[i] != Kind::Fluid || args.rs.coef * args.vel[i].norm() <= 0.0 {
            continue;
        }
        let me = &args.points[i];
        let mut lanes = ShiftLanes::<D>::default();
        let row = args.list.row(i);
        let blocks = row.chunks_exact(LANES);
        let rest = blocks.remainder();
        for blk in blocks {
            let js = std::array::from_fn(|l| blk[l] as usize);
            shift_block(args.kernel, args.points, me, &js, tiny, &mut lanes);
        }
        if !rest.is_empty() {
            // Pad with the particle itself: d = 0 adds nothing.
            let js = std::array::from_fn(|l| if l < rest.len() { rest[l] as usize } else { i });
            shift_block(args.kernel, args.points, me, &js, tiny, &mut lanes);
        }
        let ds = lanes.shift(args.rs, &args.vel[i]);
        largest = largest.max(ds.norm());
        *s = ds;
    }
    largest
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

    /// A 2D lattice block (not periodic) of `n × n` particles at spacing `dx`, phase 1 from
    /// column `split` on, with the brute-force neighbour list and 1/n₀ for every particle.
    fn block(n: usize, dx: f64, split: usize, h: f64) -> (Vec<Vector<2>>, Vec<u8>, NeighbourList) {
        let mut pos = Vec::new();
        let mut phase = Vec::new();
        for j in 0..n {
            for i in 0..n {
                pos.push(Vector::<2>::new(i as f64 * dx, j as f64 * dx));
                phase.push(u8::from(i >= split));
            }
        }
        let mut list = NeighbourList::default();
        list.reset(pos.len(), pos.len());
        for i in 0..pos.len() {
            let mut c = 0;
            for j in 0..pos.len() {
                if i != j && (pos[i] - pos[j]).norm() < h {
                    list.index[i * pos.len() + c] = j as u32;
                    c += 1;
                }
            }
            list.count[i] = c as u32;
        }
        (pos, phase, list)
    }

    /// The in-run shift pushes a displaced particle back towards its lattice site, except
    /// across a fluid-fluid interface: next to one it keeps only the tangential part. It is
    /// zero for particles at rest, and capped.
    #[test]
    fn run_shifts_restore_a_displaced_particle_tangentially_at_an_interface() {
        let (dx, n) = (1.0e-5, 21);
        let kernel = Quintic::<2>::new(4.0 * dx).unwrap();
        let n0 = super::super::number_density::lattice_number_density(&kernel, dx);
        let cap = 1.0 / stiffest_mode(&kernel, dx);
        let centre = 10 * n + 10;
        let shift_of_with = |split: usize, coef: f64, speed: f64, max_shift: f64, simd: bool| {
            let (mut pos, phase, list) = block(n, dx, split, kernel.h());
            pos[centre] += Vector::<2>::new(0.1 * dx, 0.1 * dx);
            // The list is the lattice's: a pair the 0.14 Δx displacement brings inside h is
            // missing, at W/W(0) < 1e-6.
            let vel = vec![Vector::<2>::new(speed, 0.0); pos.len()];
            let kind = vec![Kind::Fluid; pos.len()];
            let points: Vec<_> = pos
                .iter()
                .zip(&phase)
                .map(|(x, &ph)| ShiftPoint::new(x, 1.0 / n0, ph, Kind::Fluid))
                .collect();
            let mut shift = vec![Vector::<2>::zeros(); pos.len()];
            let rs = RunShift {
                coef,
                cap,
                max_shift,
            };
            run_shifts(&kernel, &points, &vel, &kind, &list, &rs, simd, &mut shift);
            shift
        };
        // The AVX2 twin gives bitwise the same shifts as the baseline code.
        assert_eq!(
            shift_of_with(11, 1e-4, 1.0, dx, true),
            shift_of_with(11, 1e-4, 1.0, dx, false)
        );
        let shift_of = |split: usize, coef: f64, speed: f64, max_shift: f64| {
            shift_of_with(split, coef, speed, max_shift, true)[centre]
        };
        // One fluid: back towards the site along both axes (the diagonal, by symmetry).
        let bulk = shift_of(n, 1e-4, 1.0, dx);
        assert!(bulk[0] < 0.0 && bulk[1] < 0.0, "{bulk:?}");
        assert!((bulk[0] / bulk[1] - 1.0).abs() < 0.05, "{bulk:?}");
        // The interface x = 10.5 Δx, normal along x: only the y part is left.
        let iface = shift_of(11, 1e-4, 1.0, dx);
        assert!(iface[1] < 0.0, "{iface:?}");
        assert!(iface[0].abs() < 0.02 * iface[1].abs(), "{iface:?}");
        // At rest: nothing moves.
        assert_eq!(shift_of(n, 1e-4, 0.0, dx), Vector::<2>::zeros());
        // A huge coefficient is held at the stiffest-mode step 1/λ̂ ...
        let big = shift_of(n, 1e6, 1.0, dx);
        let at_cap = shift_of(n, cap, 1.0, dx);
        assert!(
            big == at_cap && big.norm() > 1e-3 * dx,
            "{big:?} against {at_cap:?}"
        );
        // ... and at the length cap.
        let short = shift_of(n, 1e6, 1.0, 1e-3 * dx);
        assert!(
            (short.norm() / (1e-3 * dx) - 1.0).abs() < 1e-12,
            "{short:?}"
        );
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
