//! Times the neighbour rebuild of a step (`SortedCells::rebuild`: cell indexing, counting
//! sort, permutation of the particle arrays, halo, cell starts) on rayon pools of 1 and 2
//! threads, interleaved call by call, and checks that both pools give the same particle
//! order and halo bit for bit:
//!
//! `step_profile_rebuild [size] [rounds]`
//!
//! The scene is the one-fluid channel of `scenes::channel_2d(size, size, 1e-5, false)`
//! (periodic along x), stepped a few times so that the particles are in the solver's cell
//! order; every round rebuilds from the same, slightly shuffled copy of that state (a
//! particle moved to the next cell), as a step does after the drift.
use pfsph_core::neighbours::{Halo, SortedCells};
use pfsph_core::prelude::*;
use std::time::Instant;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let size: usize = a.get(1).and_then(|s| s.parse().ok()).unwrap_or(316);
    let rounds: usize = a.get(2).and_then(|s| s.parse().ok()).unwrap_or(41);
    let mut s = pfsph_core::scenes::channel_2d(size, size, 1e-5, false).unwrap();
    for _ in 0..3 {
        s.step().unwrap();
    }
    let cfg = s.config().clone();
    let mut base = s.particles().clone();
    // Move every 7th particle by a cell edge along x, so that the sort has work to do.
    let dx = cfg.h / 2.0;
    for (i, x) in base.pos.iter_mut().enumerate() {
        if i % 7 == 0 {
            x[0] += dx;
            cfg.domain.wrap(x);
        }
    }
    let pools: Vec<rayon::ThreadPool> = [1, 2]
        .iter()
        .map(|&t| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(t)
                .build()
                .unwrap()
        })
        .collect();
    let mut state: Vec<_> = pools
        .iter()
        .map(|_| {
            (
                SortedCells::<2>::default(),
                Halo::default(),
                Particles::<2>::default(),
                base.clone(),
            )
        })
        .collect();
    let mut times = vec![Vec::with_capacity(rounds); pools.len()];
    for round in 0..=rounds {
        for (k, pool) in pools.iter().enumerate() {
            let (cells, halo, scratch, p) = &mut state[k];
            p.clone_from(&base);
            let t0 = Instant::now();
            pool.install(|| cells.rebuild(p, halo, &cfg.domain, cfg.h, scratch))
                .unwrap();
            let t = t0.elapsed().as_secs_f64();
            if round > 0 {
                times[k].push(t);
            }
        }
        let (a, b) = (&state[0], &state[1]);
        assert_eq!(a.3.id, b.3.id, "particle order differs between pools");
        assert_eq!(a.1.src, b.1.src, "halo differs between pools");
        for (x, y) in a.3.pos.iter().zip(&b.3.pos) {
            assert_eq!(x[0].to_bits(), y[0].to_bits());
            assert_eq!(x[1].to_bits(), y[1].to_bits());
        }
    }
    let mut med = Vec::new();
    for t in &mut times {
        t.sort_by(f64::total_cmp);
        med.push(t[t.len() / 2]);
    }
    println!(
        "rebuild of {} particles (+{} ghosts), {rounds} rounds: 1 thread {:.3} ms, 2 threads {:.3} ms, speed-up {:.2} (same output bitwise)",
        base.len(),
        state[0].1.len(),
        med[0] * 1e3,
        med[1] * 1e3,
        med[0] / med[1]
    );
}
