//! The pair passes of one step, each a gather loop over the neighbour list (no atomics, no
//! locks; every particle's sum runs over its neighbours in a fixed order, so results are
//! bitwise identical whatever the thread count).
//!
//! * [`number_density`]: n_i = Σ_j W(r_ij, h) over all particles, solid included, self term
//!   included (Tartakovsky & Meakin 2005); builds the neighbour list on the way.
//! * [`wall_extrapolation`]: wall pressure and no-slip ghost velocity of solid particles
//!   (Adami, Hu & Adams 2012).
//! * [`momentum`]: pressure, Morris viscous and Tartakovsky–Meakin pair-wise forces.
//! * [`pairwise_force`]: the pair-wise force law and its virial.
//! * [`particle_shifting`]: geometric relaxation of the initial arrangement.
//! * [`repulsive_core`]: an optional phase-blind repulsion inside h/3 on the fluid from
//!   every neighbour, added after the force pass.
//! * [`yardsticks`]: the plain reference loop and the minimal pair loop that the step is
//!   measured against.

pub mod momentum;
pub mod number_density;
pub mod pairwise_force;
pub mod particle_shifting;
pub mod repulsive_core;
pub mod wall_extrapolation;
pub mod yardsticks;

/// Particles per parallel work item. Fixed, so that work partitioning never depends on the
/// number of threads.
pub const CHUNK: usize = 256;

/// Width of the blocked pair loops: neighbours are processed in blocks of `LANES` with one
/// accumulator per lane, combined in a fixed order (so the result does not depend on the
/// SIMD width the compiler picks). Fixed at 4: two SSE2 or one AVX2 register of f64.
pub const LANES: usize = 4;

/// Whether the AVX2 twins of the pair loops may run: `wanted` and the CPU has AVX2
/// (detected at run time, so the default build stays portable: no `target-cpu` flag).
#[inline]
pub(crate) fn avx2(wanted: bool) -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        wanted && std::arch::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        let _ = wanted;
        false
    }
}

/// How the pair passes are run. Every choice gives the same physics up to round-off; the
/// defaults are the measured fastest, the others are kept for the ablation benchmarks
/// (docs/benchmarks.md) that measure what each optimisation buys.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PassOptions {
    /// Cells per support radius of the cell grid (1, 2 or 3; see
    /// [`crate::neighbours::SortedCells`]).
    pub cells_per_h: usize,
    /// Candidate scan of the number-density pass.
    pub scan: Scan,
    /// Force loop.
    pub force_loop: ForceLoop,
    /// Run the AVX2 twins of the blocked loops where the CPU has AVX2 (same results
    /// bitwise; `false` keeps the baseline x86-64 code).
    pub simd: bool,
    /// With particle shifting on and the blocked force loop: accumulate the shift in the
    /// force pass ([`momentum::accelerations_packed`] with a shift; `false`: the separate pass
    /// [`particle_shifting::run_shifts`], which the other force loops always use). Same
    /// shifts bitwise.
    pub fused_shift: bool,
    /// With a repulsive core ([`repulsive_core`]), the pair-wise term and the blocked force
    /// loop: accumulate the core in the force pass ([`momentum::accelerations_packed`] with
    /// a core; `false`: the separate pass [`repulsive_core::add_core_accelerations`], which
    /// the other force loops always use). Same accelerations bitwise.
    pub fused_core: bool,
}

impl Default for PassOptions {
    fn default() -> Self {
        Self {
            cells_per_h: crate::neighbours::DEFAULT_CELLS_PER_H,
            scan: Scan::Branchless,
            force_loop: ForceLoop::Blocked,
            simd: true,
            fused_shift: true,
            fused_core: true,
        }
    }
}

/// Candidate scan of the number-density pass.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scan {
    /// Branch-free compaction, then the kernel in blocks ([`number_density::density_and_neighbours`]).
    Branchless,
    /// One branch per candidate ([`number_density::density_and_neighbours_branchy`]).
    Branchy,
}

/// Force loop of the momentum pass.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ForceLoop {
    /// Packed inputs, blocks of [`LANES`] pairs ([`momentum::accelerations_packed`]).
    Blocked,
    /// One pair at a time over separate arrays ([`momentum::accelerations`]).
    Scalar,
    /// As `Scalar`, with the scene's terms tested per pair ([`momentum::accelerations_generic`]).
    Generic,
}
