//! Momentum equation in number-density form (Tartakovsky & Meakin 2005; DESIGN §1):
//!
//! m_i dv_i/dt = − Σ_j (P_i/n_i² + P_j/n_j²) ∇_i W_ij
//!               + Σ_j (μ_i + μ_j) (v_i − v_j) / (n_i n_j) · F(r_ij)
//!               + Σ_j s_ij cos(3π r_ij / 2h) e_ij
//!               + m_i g,
//!
//! with ∇_i W_ij = F(r_ij) (r_i − r_j) and F(r) = (1/r) ∂W/∂r. The viscous term is Morris,
//! Fox & Zhu (1997); its coefficient (μ_i + μ_j) — or 4μ_iμ_j/(μ_i + μ_j) for the harmonic
//! mean — comes from the phase table. The pressure term is antisymmetric in i, j, so
//! momentum is conserved to round-off in the absence of walls.
//!
//! The per-pair loop is monomorphised over the kernel and over which terms the scene has
//! (`PAIRWISE`, `VISCOUS`), chosen once per step: no per-pair branch on scene features.
//!
//! **Loops.** [`accelerations_packed`] is the one the solver runs: every particle's force
//! inputs (r, v, P/n², 1/n, phase) are packed into one 64-byte record ([`PackedParticle`]),
//! so a neighbour costs one cache line instead of five scattered loads, and a row is
//! processed in blocks of [`LANES`] neighbours — gather the block, then do the arithmetic
//! lane by lane with one accumulator per lane — which the compiler turns into SIMD
//! arithmetic (sqrt, division, kernel and cosine polynomials on 2 or 4 pairs at a time). The
//! last block is padded with the particle itself (r = 0, zero contribution). The sums differ
//! from a single-accumulator loop only in summation order. Without the pair-wise term the
//! block is called out of line (see the documentation of `block`: that is what gets it
//! vectorised 4-wide). The optional repulsive core ([`super::repulsive_core`]) and the
//! in-run particle shift are fused into this loop as monomorphisations of their own (see
//! [`accelerations_packed`]). [`accelerations`] (one pair at a
//! time, separate arrays) and [`accelerations_generic`] (runtime branches on the scene's
//! terms) are kept as ablation baselines, [`accelerations_reference`] as the O(N²) oracle.

use super::pairwise_force::{PairwiseProfile, cos_0_to_3pi_2};
use super::particle_shifting::{RunShift, SOLID_TAG, ShiftLanes};
use super::{CHUNK, LANES};
use crate::kernel::Kernel;
use crate::neighbours::NeighbourList;
use crate::particles::{Kind, Vector};
use crate::phases::MAX_PHASES;

const _: () = assert!(MAX_PHASES.is_power_of_two());
use rayon::prelude::*;

/// Per-particle inputs of the force pass, over all particles (owned and ghosts).
pub struct ForceInputs<'a, const D: usize> {
    /// Positions (m).
    pub pos: &'a [Vector<D>],
    /// Velocities seen by neighbours (m/s).
    pub vel: &'a [Vector<D>],
    /// P/n² (Pa·m^(2D)).
    pub p_over_n2: &'a [f64],
    /// 1/n (m^D).
    pub inv_n: &'a [f64],
    /// Phase index.
    pub phase: &'a [u8],
    /// Kinds.
    pub kind: &'a [Kind],
    /// Masses of the owned particles.
    pub mass: &'a [f64],
}

/// Per-scene constants of the force pass.
pub struct ForceParams<'a, const D: usize> {
    /// Body force (m/s²).
    pub g: Vector<D>,
    /// Viscous pair coefficients, `[φi · MAX_PHASES + φj]` (Pa·s).
    pub visc: &'a [f64; MAX_PHASES * MAX_PHASES],
    /// Pair-wise strengths, same layout.
    pub s: &'a [f64; MAX_PHASES * MAX_PHASES],
}

/// Summary of a force pass, used for the time-step limits and the guards.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ForceStats {
    /// Largest |a|² over fluid particles (m²/s⁴).
    pub max_acc2: f64,
    /// Whether any acceleration is non-finite.
    pub non_finite: bool,
}

impl ForceStats {
    /// Account for one particle's acceleration with |a|² = `a2`.
    #[inline(always)]
    pub(crate) fn record(&mut self, a2: f64) {
        if !a2.is_finite() {
            self.non_finite = true;
        } else if a2 > self.max_acc2 {
            self.max_acc2 = a2;
        }
    }

    pub(crate) fn merge(a: Self, b: Self) -> Self {
        Self {
            max_acc2: a.max_acc2.max(b.max_acc2),
            non_finite: a.non_finite || b.non_finite,
        }
    }
}

/// The force inputs of one particle, packed so that a neighbour's data is one cache line
/// (2D: 64 bytes), with what the fused particle-shifting sums read
/// ([`accelerations_packed`] with a shift).
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C, align(32))]
pub struct PackedParticle<const D: usize> {
    /// Position (m).
    pub x: [f64; D],
    /// Velocity seen by neighbours (m/s).
    pub v: [f64; D],
    /// P/n² (Pa·m^(2D)).
    pub p_over_n2: f64,
    /// 1/n (m^D).
    pub inv_n: f64,
    /// 1/n with the solids at 1/n₀ (m^D): the weight of the particle concentration
    /// C = Σ W/n of particle shifting.
    pub shift_inv_n: f64,
    /// Phase index.
    pub phase: u32,
    /// The phase for fluid and buffer particles, [`SOLID_TAG`] for solids.
    pub tag: u32,
}

impl<const D: usize> Default for PackedParticle<D> {
    fn default() -> Self {
        Self {
            x: [0.0; D],
            v: [0.0; D],
            p_over_n2: 0.0,
            inv_n: 0.0,
            shift_inv_n: 0.0,
            phase: 0,
            tag: 0,
        }
    }
}

impl<const D: usize> PackedParticle<D> {
    /// Pack position, velocity, pressure, number density, phase and kind (`n0`: the rest
    /// number density, which stands for a solid's n in the shifting weight).
    #[inline(always)]
    pub fn new(
        x: &Vector<D>,
        v: &Vector<D>,
        p: f64,
        n: f64,
        phase: u8,
        kind: Kind,
        n0: f64,
    ) -> Self {
        let solid = kind == Kind::Solid;
        Self {
            x: std::array::from_fn(|a| x[a]),
            v: std::array::from_fn(|a| v[a]),
            p_over_n2: p / (n * n),
            inv_n: 1.0 / n,
            shift_inv_n: 1.0 / if solid { n0 } else { n },
            phase: u32::from(phase),
            tag: if solid { SOLID_TAG } else { u32::from(phase) },
        }
    }
}

/// Accelerations of the owned fluid particles into `acc` (kinematic particles get zero),
/// from the packed inputs of all particles (owned and ghosts); `kind` and `mass` cover at
/// least the owned particles. The solver's loop (see the module documentation).
///
/// With `shift` = `Some((rs, out))`, also the in-run particle shift of every owned free
/// fluid particle into `out` (same length as `acc`), fused into the pair loop: the force
/// pass already has r_ij, F(r_ij) and the neighbour's record, so the shift costs the
/// accumulation of Σ F r_ij / n_j and of its other-fluid part per pair
/// ([`ShiftLanes::add`]). The shifts are bitwise those of the separate pass
/// [`super::particle_shifting::run_shifts`] (same arithmetic, same order: its test oracle).
/// The two cases are separate monomorphisations: without a shift the loop is the one it
/// was.
///
/// With `core` > 0 and the pair-wise term (`PAIRWISE`), also the phase-blind repulsive core
/// of strength `core` ([`super::repulsive_core`]; N/m per unit depth in 2D, N in 3D), fused
/// into the pair loop: the block already has r_ij² and cos(3πr_ij/2h), so the core costs
/// the test r² < (h/3)² per pair and the accumulation of the few pairs inside. It is
/// accumulated on its own, in row order, and added to the acceleration after it as
/// F^core_i/m_i: bitwise the separate pass [`super::repulsive_core::add_core_accelerations`]
/// (its test oracle). Without the pair-wise term `core` is ignored (the solver then runs
/// the separate pass). `core` = 0 runs the loop it was.
///
/// # Panics
/// If `out` and `acc` differ in length.
#[allow(clippy::too_many_arguments)]
pub fn accelerations_packed<
    K: Kernel<D>,
    const D: usize,
    const PAIRWISE: bool,
    const VISCOUS: bool,
>(
    kernel: &K,
    params: &ForceParams<'_, D>,
    packed: &[PackedParticle<D>],
    kind: &[Kind],
    mass: &[f64],
    list: &NeighbourList,
    acc: &mut [Vector<D>],
    shift: Option<(&RunShift, &mut [Vector<D>])>,
    core: f64,
    simd: bool,
) -> ForceStats {
    let args = (kernel, params, packed, kind, mass, list);
    let fused_core = PAIRWISE && core > 0.0;
    match (shift, fused_core) {
        (Some((rs, out)), false) => {
            assert_eq!(out.len(), acc.len(), "one shift per acceleration");
            packed_pass::<K, D, PAIRWISE, VISCOUS, true, false>(args, acc, (rs, out), 0.0, simd)
        }
        (Some((rs, out)), true) => {
            assert_eq!(out.len(), acc.len(), "one shift per acceleration");
            packed_pass::<K, D, PAIRWISE, VISCOUS, true, true>(args, acc, (rs, out), core, simd)
        }
        (None, false) => packed_pass::<K, D, PAIRWISE, VISCOUS, false, false>(
            args,
            acc,
            (&RunShift::OFF, &mut []),
            0.0,
            simd,
        ),
        (None, true) => packed_pass::<K, D, PAIRWISE, VISCOUS, false, true>(
            args,
            acc,
            (&RunShift::OFF, &mut []),
            core,
            simd,
        ),
    }
}

/// The packed force pass, with the fused shift when `SHIFT` (then `shift.1` has the length
/// of `acc`; otherwise it is empty) and the fused repulsive core of strength `core` when
/// `CORE`.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn packed_pass<
    K: Kernel<D>,
    const D: usize,
    const PAIRWISE: bool,
    const VISCOUS: bool,
    const SHIFT: bool,
    const CORE: bool,
>(
    (kernel, params, packed, kind, mass, list): (
        &K,
        &ForceParams<'_, D>,
        &[PackedParticle<D>],
        &[Kind],
        &[f64],
        &NeighbourList,
    ),
    acc: &mut [Vector<D>],
    (rs, shift): (&RunShift, &mut [Vector<D>]),
    core: f64,
    simd: bool,
) -> ForceStats {
    let wide = super::avx2(simd);
    let chunk_of = |chunk: usize, a_c: &mut [Vector<D>], s_c: &mut [Vector<D>]| {
        let args = (
            kernel,
            params,
            packed,
            kind,
            mass,
            list,
            chunk * CHUNK,
            a_c,
            core,
        );
        #[cfg(target_arch = "x86_64")]
        if wide {
            // SAFETY: the only precondition of a `#[target_feature(enable = "avx2")]`
            // function is that the CPU has AVX2, which `avx2` detected at run time.
            // The AVX2 twin is the same code with 4-wide registers: it gives bitwise
            // the same results (no FMA contraction) and measured 20–25 % faster
            // (docs/benchmarks.md).
            return unsafe {
                force_chunk_avx2::<K, D, PAIRWISE, VISCOUS, SHIFT, CORE>(args, rs, s_c)
            };
        }
        let _ = wide;
        force_chunk::<K, D, PAIRWISE, VISCOUS, SHIFT, CORE, false>(args, rs, s_c)
    };
    if SHIFT {
        acc.par_chunks_mut(CHUNK)
            .zip(shift.par_chunks_mut(CHUNK))
            .enumerate()
            .map(|(chunk, (a_c, s_c))| chunk_of(chunk, a_c, s_c))
            .reduce(ForceStats::default, ForceStats::merge)
    } else {
        acc.par_chunks_mut(CHUNK)
            .enumerate()
            .map(|(chunk, a_c)| chunk_of(chunk, a_c, &mut []))
            .reduce(ForceStats::default, ForceStats::merge)
    }
}

/// Arguments of one chunk of the force pass: kernel, params, packed inputs, kinds, masses,
/// list, first row, accelerations of the chunk, strength of the repulsive core.
type ForceChunk<'a, 'b, K, const D: usize> = (
    &'a K,
    &'a ForceParams<'b, D>,
    &'a [PackedParticle<D>],
    &'a [Kind],
    &'a [f64],
    &'a NeighbourList,
    usize,
    &'a mut [Vector<D>],
    f64,
);

/// One chunk of [`accelerations_packed`] (`SHIFT`: with the shifts of its rows into
/// `s_c`; `CORE`: with the repulsive core); `WIDE`: this is the body of the AVX2 twin (see
/// [`block`]).
#[inline(always)]
fn force_chunk<
    K: Kernel<D>,
    const D: usize,
    const PAIRWISE: bool,
    const VISCOUS: bool,
    const SHIFT: bool,
    const CORE: bool,
    const WIDE: bool,
>(
    (kernel, params, packed, kind, mass, list, i0, a_c, core): ForceChunk<'_, '_, K, D>,
    rs: &RunShift,
    s_c: &mut [Vector<D>],
) -> ForceStats {
    let k_cos = 1.5 * std::f64::consts::PI / kernel.h();
    let tiny = 1e-12 * kernel.h();
    let core_r2 = super::repulsive_core::core_r2_cut(kernel.h());
    let mut stats = ForceStats::default();
    for (k, a_i) in a_c.iter_mut().enumerate() {
        let i = i0 + k;
        if kind[i] != Kind::Fluid {
            *a_i = Vector::<D>::zeros();
            if SHIFT {
                s_c[k] = Vector::<D>::zeros();
            }
            continue;
        }
        let mut lanes = ShiftLanes::<D>::default();
        let mut f_core = [0.0f64; D];
        let f = pair_sum::<K, D, PAIRWISE, VISCOUS, SHIFT, CORE, WIDE>(
            kernel,
            params,
            packed,
            i,
            list.row(i),
            k_cos,
            tiny,
            &mut lanes,
            (core, core_r2, &mut f_core),
        );
        let mut a = Vector::<D>::from_fn(|a, _| f[a]) / mass[i] + params.g;
        if CORE {
            // As the separate pass adds it: a_i += F^core_i / m_i.
            a += Vector::<D>::from_fn(|a, _| f_core[a]) / mass[i];
        }
        stats.record(a.norm_squared());
        *a_i = a;
        if SHIFT {
            let v = Vector::<D>::from_fn(|a, _| packed[i].v[a]);
            s_c[k] = lanes.shift(rs, &v);
        }
    }
    stats
}

/// [`force_chunk`] compiled for AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn force_chunk_avx2<
    K: Kernel<D>,
    const D: usize,
    const PAIRWISE: bool,
    const VISCOUS: bool,
    const SHIFT: bool,
    const CORE: bool,
>(
    args: ForceChunk<'_, '_, K, D>,
    rs: &RunShift,
    s_c: &mut [Vector<D>],
) -> ForceStats {
    force_chunk::<K, D, PAIRWISE, VISCOUS, SHIFT, CORE, true>(args, rs, s_c)
}

/// Σ_j over the row of particle `i` of the pressure, viscous and pair-wise pair forces, in
/// blocks of [`LANES`] (see the module documentation and [`block`]). `WIDE`: called from
/// an AVX2 twin (only where [`super::avx2`] said yes). With `SHIFT` the row's
/// particle-shifting sums go into `lanes` (untouched without). With `CORE` (and
/// `PAIRWISE`) the repulsive core of strength `core.0` over the row's pairs with r² under
/// `core.1` goes into `core.2`, pair by pair in row order (untouched without).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn pair_sum<
    K: Kernel<D>,
    const D: usize,
    const PAIRWISE: bool,
    const VISCOUS: bool,
    const SHIFT: bool,
    const CORE: bool,
    const WIDE: bool,
>(
    kernel: &K,
    params: &ForceParams<'_, D>,
    packed: &[PackedParticle<D>],
    i: usize,
    row: &[u32],
    k_cos: f64,
    tiny: f64,
    lanes: &mut ShiftLanes<D>,
    core: (f64, f64, &mut [f64; D]),
) -> [f64; D] {
    let me = &packed[i];
    let table = me.phase as usize * MAX_PHASES;
    // Fixed-size rows of the pair tables, indexed by the neighbour's phase masked to the
    // table width (phases are validated to be < MAX_PHASES, a power of two): no bounds test.
    let ctx = BlockCtx {
        kernel,
        packed,
        me,
        s_row: params.s[table..table + MAX_PHASES].try_into().unwrap(),
        v_row: params.visc[table..table + MAX_PHASES].try_into().unwrap(),
        k_cos,
        tiny,
        core: core.0,
        core_r2: core.1,
    };
    let mut acc = [[0.0f64; LANES]; D];
    let f_core = core.2;
    let blocks = row.chunks_exact(LANES);
    let rest = blocks.remainder();
    for blk in blocks {
        let js: [usize; LANES] = std::array::from_fn(|l| blk[l] as usize);
        block::<K, D, PAIRWISE, VISCOUS, SHIFT, CORE, WIDE>(&ctx, &js, &mut acc, lanes, f_core);
    }
    if !rest.is_empty() {
        // Padded with the particle itself: r = 0, which the core's factor also gives 0.
        let js: [usize; LANES] =
            std::array::from_fn(|l| if l < rest.len() { rest[l] as usize } else { i });
        block::<K, D, PAIRWISE, VISCOUS, SHIFT, CORE, WIDE>(&ctx, &js, &mut acc, lanes, f_core);
    }
    std::array::from_fn(|a| (acc[a][0] + acc[a][1]) + (acc[a][2] + acc[a][3]))
}

/// What every block of one row shares: kernel, packed inputs, the row's own particle, its
/// rows of the pair tables, the cosine's wavenumber, the division guard, and the repulsive
/// core's strength and r² pre-cut.
struct BlockCtx<'a, K, const D: usize> {
    kernel: &'a K,
    packed: &'a [PackedParticle<D>],
    me: &'a PackedParticle<D>,
    s_row: &'a [f64; MAX_PHASES],
    v_row: &'a [f64; MAX_PHASES],
    k_cos: f64,
    tiny: f64,
    core: f64,
    core_r2: f64,
}

/// One block of a row. With the pair-wise term the block is inlined into the row loop (in
/// the AVX2 twin it then runs 4-wide). Without it, the block is called **out of line**: the
/// accumulators are then loaded from and stored back to `acc`, and those adjacent stores
/// are what the SLP vectoriser builds its 4-wide tree from (sqrt, division, kernel,
/// products). Inlined, the accumulators become loop-carried registers and LLVM kept most of
/// the block scalar for the loops without the pair-wise term (scalar `vdivsd` and kernel
/// polynomial): the one-fluid force pass ran 15–20 % slower than the forced two-phase one.
/// Out of line, the pair-wise loops are slower (the call is not worth it where the inlined
/// block vectorises anyway): measured in docs/benchmarks.md with
/// `examples/step_profile_forces`. Same results bitwise either way.
#[inline(always)]
fn block<
    K: Kernel<D>,
    const D: usize,
    const PAIRWISE: bool,
    const VISCOUS: bool,
    const SHIFT: bool,
    const CORE: bool,
    const WIDE: bool,
>(
    ctx: &BlockCtx<'_, K, D>,
    js: &[usize; LANES],
    acc: &mut [[f64; LANES]; D],
    lanes: &mut ShiftLanes<D>,
    f_core: &mut [f64; D],
) {
    if PAIRWISE {
        pair_block::<K, D, PAIRWISE, VISCOUS, SHIFT, CORE>(ctx, js, acc, lanes, f_core);
        return;
    }
    // The core is fused only with the pair-wise term (it needs the block's cosine).
    let _ = f_core;
    #[cfg(target_arch = "x86_64")]
    if WIDE {
        // SAFETY: `WIDE` is only set in the AVX2 twin, which runs only where `super::avx2`
        // detected AVX2 at run time: the one precondition of this function.
        unsafe { pair_block_avx2::<K, D, PAIRWISE, VISCOUS, SHIFT>(ctx, js, acc, lanes) };
        return;
    }
    pair_block_base::<K, D, PAIRWISE, VISCOUS, SHIFT>(ctx, js, acc, lanes);
}

/// [`pair_block`] out of line, baseline x86-64 (or other target) code.
#[inline(never)]
fn pair_block_base<
    K: Kernel<D>,
    const D: usize,
    const PAIRWISE: bool,
    const VISCOUS: bool,
    const SHIFT: bool,
>(
    ctx: &BlockCtx<'_, K, D>,
    js: &[usize; LANES],
    acc: &mut [[f64; LANES]; D],
    lanes: &mut ShiftLanes<D>,
) {
    pair_block::<K, D, PAIRWISE, VISCOUS, SHIFT, false>(ctx, js, acc, lanes, &mut [0.0; D]);
}

/// [`pair_block`] out of line, compiled for AVX2 (same results bitwise: no FMA contraction).
#[cfg(target_arch = "x86_64")]
#[inline(never)]
#[target_feature(enable = "avx2")]
fn pair_block_avx2<
    K: Kernel<D>,
    const D: usize,
    const PAIRWISE: bool,
    const VISCOUS: bool,
    const SHIFT: bool,
>(
    ctx: &BlockCtx<'_, K, D>,
    js: &[usize; LANES],
    acc: &mut [[f64; LANES]; D],
    lanes: &mut ShiftLanes<D>,
) {
    pair_block::<K, D, PAIRWISE, VISCOUS, SHIFT, false>(ctx, js, acc, lanes, &mut [0.0; D]);
}

/// One block of [`LANES`] pairs: gather, then lane-wise arithmetic into `acc` (and with
/// `SHIFT` the shifting sums into `lanes`, with the same F(r) and r_ij; with `CORE` the
/// repulsive core into `f_core`, with the same r_ij² and cosine, lane by lane after the
/// lane-wise loop so that it keeps the separate pass's order).
#[inline(always)]
fn pair_block<
    K: Kernel<D>,
    const D: usize,
    const PAIRWISE: bool,
    const VISCOUS: bool,
    const SHIFT: bool,
    const CORE: bool,
>(
    ctx: &BlockCtx<'_, K, D>,
    js: &[usize; LANES],
    acc: &mut [[f64; LANES]; D],
    lanes: &mut ShiftLanes<D>,
    f_core: &mut [f64; D],
) {
    let BlockCtx {
        kernel,
        packed,
        me,
        s_row,
        v_row,
        k_cos,
        tiny,
        core,
        core_r2,
    } = *ctx;
    let mut r2s = [0.0f64; LANES];
    let mut rs = [0.0f64; LANES];
    let mut coss = [0.0f64; LANES];
    let mut d = [[0.0f64; LANES]; D];
    let mut dv = [[0.0f64; LANES]; D];
    let mut pj = [0.0f64; LANES];
    let mut nj = [0.0f64; LANES];
    let mut sc = [0.0f64; LANES];
    let mut vc = [0.0f64; LANES];
    let mut sn = [0.0f64; LANES];
    let mut other = [0.0f64; LANES];
    for l in 0..LANES {
        let q = &packed[js[l]];
        for a in 0..D {
            d[a][l] = me.x[a] - q.x[a];
            if VISCOUS {
                dv[a][l] = me.v[a] - q.v[a];
            }
        }
        pj[l] = q.p_over_n2;
        if VISCOUS {
            nj[l] = q.inv_n;
            vc[l] = v_row[q.phase as usize & (MAX_PHASES - 1)];
        }
        if PAIRWISE {
            sc[l] = s_row[q.phase as usize & (MAX_PHASES - 1)];
        }
        if SHIFT {
            sn[l] = q.shift_inv_n;
            // 1 for a particle of the other fluid, 0 for the same fluid or a solid.
            other[l] = f64::from(u8::from((q.tag != me.tag) & (q.tag != SOLID_TAG)));
        }
    }
    for l in 0..LANES {
        let mut r2 = 0.0;
        for a in 0..D {
            r2 += d[a][l] * d[a][l];
        }
        let r = r2.sqrt();
        // One division per pair, shared by F(r) = W'(r)/r and the pair-wise term (a select
        // rather than `f64::max`, whose NaN rule costs four extra instructions per lane).
        let inv_r = 1.0 / if r > tiny { r } else { tiny };
        let fw = kernel.dw_dr(r) * inv_r;
        let mut coef = -(me.p_over_n2 + pj[l]) * fw;
        if PAIRWISE {
            // Listed pairs have r ≤ h, so the profile needs no cut-off test here.
            let cos = cos_0_to_3pi_2(k_cos * r);
            coef += sc[l] * cos * inv_r;
            if CORE {
                (r2s[l], rs[l], coss[l]) = (r2, r, cos);
            }
        }
        for a in 0..D {
            acc[a][l] += d[a][l] * coef;
        }
        if VISCOUS {
            let cv = vc[l] * me.inv_n * nj[l] * fw;
            for a in 0..D {
                acc[a][l] += dv[a][l] * cv;
            }
        }
        if SHIFT {
            lanes.add(l, &d, fw * sn[l], other[l]);
        }
    }
    if PAIRWISE && CORE {
        // The separate pass's arithmetic: F += d · s_c cos(kr)/r for r² under the pre-cut.
        for l in 0..LANES {
            if r2s[l] < core_r2 {
                let fac =
                    super::repulsive_core::core_factor_of_cos(core, k_cos * rs[l], rs[l], coss[l]);
                for a in 0..D {
                    f_core[a] += d[a][l] * fac;
                }
            }
        }
    }
}

/// Ablation baseline: the same forces with the scene's terms tested per pair at run time
/// (no monomorphisation over `PAIRWISE`/`VISCOUS`; the kernel stays generic).
pub fn accelerations_generic<K: Kernel<D>, const D: usize>(
    kernel: &K,
    params: &ForceParams<'_, D>,
    inp: &ForceInputs<'_, D>,
    list: &NeighbourList,
    acc: &mut [Vector<D>],
    pairwise: bool,
    viscous: bool,
) -> ForceStats {
    let profile = PairwiseProfile::new(kernel.h());
    let tiny = 1e-12 * kernel.h();
    // Read the flags through `black_box` per particle so that the optimiser cannot hoist the
    // per-pair tests out of the loop: this is what a per-pair dispatch costs.
    acc.par_chunks_mut(CHUNK)
        .enumerate()
        .map(|(chunk, a_c)| {
            let mut stats = ForceStats::default();
            let i0 = chunk * CHUNK;
            for (k, a_i) in a_c.iter_mut().enumerate() {
                let i = i0 + k;
                if inp.kind[i] != Kind::Fluid {
                    *a_i = Vector::<D>::zeros();
                    continue;
                }
                let xi = inp.pos[i];
                let vi = inp.vel[i];
                let pi = inp.p_over_n2[i];
                let inv_ni = inp.inv_n[i];
                let row = inp.phase[i] as usize * MAX_PHASES;
                let mut f = Vector::<D>::zeros();
                for &j in list.row(i) {
                    let (pairwise, viscous) = std::hint::black_box((pairwise, viscous));
                    let j = j as usize;
                    let d = xi - inp.pos[j];
                    let r = d.norm();
                    let inv_r = 1.0 / r.max(tiny);
                    let fw = kernel.dw_dr(r) * inv_r;
                    let pj = inp.phase[j] as usize;
                    let mut coef = -(pi + inp.p_over_n2[j]) * fw;
                    if pairwise {
                        coef += params.s[row + pj] * profile.shape(r) * inv_r;
                    }
                    f += d * coef;
                    if viscous {
                        let cv = params.visc[row + pj] * inv_ni * inp.inv_n[j] * fw;
                        f += (vi - inp.vel[j]) * cv;
                    }
                }
                let a = f / inp.mass[i] + params.g;
                stats.record(a.norm_squared());
                *a_i = a;
            }
            stats
        })
        .reduce(ForceStats::default, ForceStats::merge)
}

/// Accelerations of the owned fluid particles into `acc` (kinematic particles get zero):
/// one pair at a time over separate arrays (the previous solver loop, kept as an ablation
/// baseline).
pub fn accelerations<K: Kernel<D>, const D: usize, const PAIRWISE: bool, const VISCOUS: bool>(
    kernel: &K,
    params: &ForceParams<'_, D>,
    inp: &ForceInputs<'_, D>,
    list: &NeighbourList,
    acc: &mut [Vector<D>],
) -> ForceStats {
    let profile = PairwiseProfile::new(kernel.h());
    let tiny = 1e-12 * kernel.h();
    acc.par_chunks_mut(CHUNK)
        .enumerate()
        .map(|(chunk, a_c)| {
            let mut stats = ForceStats::default();
            let i0 = chunk * CHUNK;
            for (k, a_i) in a_c.iter_mut().enumerate() {
                let i = i0 + k;
                if inp.kind[i] != Kind::Fluid {
                    *a_i = Vector::<D>::zeros();
                    continue;
                }
                let xi = inp.pos[i];
                let vi = inp.vel[i];
                let pi = inp.p_over_n2[i];
                let inv_ni = inp.inv_n[i];
                let row = inp.phase[i] as usize * MAX_PHASES;
                let mut f = Vector::<D>::zeros();
                for &j in list.row(i) {
                    let j = j as usize;
                    let d = xi - inp.pos[j];
                    let r = d.norm();
                    // One division per pair, shared by F(r) = W'(r)/r and the pair-wise term.
                    let inv_r = 1.0 / r.max(tiny);
                    let fw = kernel.dw_dr(r) * inv_r;
                    let pj = inp.phase[j] as usize;
                    let mut coef = -(pi + inp.p_over_n2[j]) * fw;
                    if PAIRWISE {
                        coef += params.s[row + pj] * profile.shape(r) * inv_r;
                    }
                    f += d * coef;
                    if VISCOUS {
                        let cv = params.visc[row + pj] * inv_ni * inp.inv_n[j] * fw;
                        f += (vi - inp.vel[j]) * cv;
                    }
                }
                let a = f / inp.mass[i] + params.g;
                stats.record(a.norm_squared());
                *a_i = a;
            }
            stats
        })
        .reduce(ForceStats::default, ForceStats::merge)
}

/// Reference implementation of the same forces: a plain double loop over all particles with
/// no neighbour list and no specialisation. Kept as the oracle of [`accelerations`].
pub fn accelerations_reference<K: Kernel<D>, const D: usize>(
    kernel: &K,
    params: &ForceParams<'_, D>,
    inp: &ForceInputs<'_, D>,
    n_owned: usize,
) -> Vec<Vector<D>> {
    let profile = PairwiseProfile::new(kernel.h());
    let h = kernel.h();
    (0..n_owned)
        .map(|i| {
            if inp.kind[i] != Kind::Fluid {
                return Vector::<D>::zeros();
            }
            let mut f = Vector::<D>::zeros();
            for j in 0..inp.pos.len() {
                if j == i {
                    continue;
                }
                let d = inp.pos[i] - inp.pos[j];
                let r = d.norm();
                if r > h {
                    continue;
                }
                let grad = d * kernel.f(r);
                f -= grad * (inp.p_over_n2[i] + inp.p_over_n2[j]);
                let (pi, pj) = (inp.phase[i] as usize, inp.phase[j] as usize);
                f += (inp.vel[i] - inp.vel[j])
                    * (params.visc[pi * MAX_PHASES + pj]
                        * inp.inv_n[i]
                        * inp.inv_n[j]
                        * kernel.f(r));
                f += profile.force(params.s[pi * MAX_PHASES + pj], &d);
            }
            f / inp.mass[i] + params.g
        })
        .collect()
}
