//! No allocation in the step loop (ARCHITECTURE.md): a counting global allocator sees zero
//! allocations in `Solver::step` once the buffers have grown, on one thread and on a rayon
//! pool of two threads, for every scene kind the benchmarks run (one fluid, two fluids with
//! solids and periodic ghosts, drop with and without walls, the forced two-phase path and
//! the non-default pass options).
//!
//! One test function only: the counter is global, so nothing else may run in this binary
//! while it counts.

use pfsph_core::physics::{ForceLoop, PassOptions, Scan};
use pfsph_core::prelude::*;
use pfsph_core::scenes::{channel_2d, drop_2d};
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

struct Counting;

static COUNTING: AtomicBool = AtomicBool::new(false);
static ALLOCS: AtomicUsize = AtomicUsize::new(0);

// SAFETY: forwards every call to the system allocator unchanged; only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.load(Ordering::Relaxed) {
            ALLOCS.fetch_add(1, Ordering::Relaxed);
        }
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        if COUNTING.load(Ordering::Relaxed) {
            ALLOCS.fetch_add(1, Ordering::Relaxed);
        }
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if COUNTING.load(Ordering::Relaxed) {
            ALLOCS.fetch_add(1, Ordering::Relaxed);
        }
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Allocations made by `steps` steps of `solver` after `warm` warm-up steps, in `pool`.
fn allocations(
    pool: &rayon::ThreadPool,
    solver: &mut Solver<2>,
    warm: usize,
    steps: usize,
) -> usize {
    pool.install(|| {
        for _ in 0..warm {
            solver.step().unwrap();
        }
        ALLOCS.store(0, Ordering::SeqCst);
        COUNTING.store(true, Ordering::SeqCst);
        for _ in 0..steps {
            solver.step().unwrap();
        }
        COUNTING.store(false, Ordering::SeqCst);
        ALLOCS.load(Ordering::SeqCst)
    })
}

#[test]
fn step_does_not_allocate_after_warm_up() {
    // The counter works: a Vec allocates.
    COUNTING.store(true, Ordering::SeqCst);
    let v: Vec<u64> = std::hint::black_box(vec![1, 2, 3]);
    COUNTING.store(false, Ordering::SeqCst);
    assert!(
        ALLOCS.load(Ordering::SeqCst) >= 1,
        "counting allocator is not installed"
    );
    drop(v);

    let non_default = PassOptions {
        cells_per_h: 1,
        scan: Scan::Branchy,
        force_loop: ForceLoop::Scalar,
        simd: false,
        fused_shift: false,
        fused_core: false,
    };
    for threads in [1usize, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let scenes: Vec<(&str, Solver<2>)> = pool.install(|| {
            let mut forced = channel_2d(40, 40, 1e-5, false).unwrap();
            forced.set_force_all_terms(true);
            let mut options = drop_2d(48, 1e-5, true).unwrap();
            options.set_pass_options(non_default);
            let mut shifted = channel_2d(40, 40, 1e-5, true).unwrap();
            shifted.set_shifting(1.0).unwrap();
            let mut separate = channel_2d(40, 40, 1e-5, true).unwrap();
            separate.set_shifting(1.0).unwrap();
            separate.set_pass_options(PassOptions {
                fused_shift: false,
                ..PassOptions::default()
            });
            // The repulsive core, fused into the force pass and as its separate pass.
            let cored = |fused_core: bool| {
                let mut s = drop_2d(48, 1e-5, true).unwrap();
                let like = s.config().phases.s(0, 0);
                s.set_repulsive_core(like).unwrap();
                s.set_pass_options(PassOptions {
                    fused_core,
                    ..PassOptions::default()
                });
                s
            };
            let mut generic = channel_2d(40, 40, 1e-5, true).unwrap();
            generic.set_pass_options(PassOptions {
                force_loop: ForceLoop::Generic,
                ..PassOptions::default()
            });
            vec![
                (
                    "one-fluid channel",
                    channel_2d(40, 40, 1e-5, false).unwrap(),
                ),
                ("two-phase channel", channel_2d(40, 40, 1e-5, true).unwrap()),
                ("forced channel", forced),
                ("periodic drop", drop_2d(48, 1e-5, false).unwrap()),
                ("drop between walls", drop_2d(48, 1e-5, true).unwrap()),
                ("non-default options", options),
                ("generic force loop", generic),
                ("two-phase channel with shifting", shifted),
                ("two-phase channel, separate shift pass", separate),
                ("drop between walls with a fused core", cored(true)),
                ("drop between walls, separate core pass", cored(false)),
            ]
        });
        for (name, mut solver) in scenes {
            // Warm-up covers a backup (every 100 steps by default) and a penetration-check
            // step (every 20); the counted steps cover both again.
            let n = allocations(&pool, &mut solver, 110, 120);
            assert_eq!(
                n, 0,
                "{name}, {threads} thread(s): {n} allocations in 120 steps"
            );
        }
    }
}
