//! Shared builders for the core's integration tests.
#![allow(dead_code)]

use pfsph_core::prelude::*;
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;

/// A periodic 2D box of `nx × ny` fluid particles on a lattice, perturbed by `jitter·dx`.
pub fn periodic_box(
    nx: usize,
    ny: usize,
    dx: f64,
    jitter: f64,
    seed: u64,
) -> (Domain<2>, Particles<2>) {
    let domain = Domain::<2>::new(
        Vector::<2>::zeros(),
        Vector::<2>::new(nx as f64 * dx, ny as f64 * dx),
        [true, true],
    )
    .unwrap();
    let mut rng = Pcg64::seed_from_u64(seed);
    let mut p = Particles::with_capacity(nx * ny);
    for j in 0..ny {
        for i in 0..nx {
            let mut x = Vector::<2>::new((i as f64 + 0.5) * dx, (j as f64 + 0.5) * dx);
            x[0] += jitter * dx * (rng.random::<f64>() - 0.5);
            x[1] += jitter * dx * (rng.random::<f64>() - 0.5);
            let v = Vector::<2>::new(rng.random::<f64>() - 0.5, rng.random::<f64>() - 0.5) * 1e-3;
            let phase = if (i / 4 + j / 4) % 2 == 0 { 0 } else { 1 };
            p.push(
                x,
                v,
                1000.0 * dx * dx,
                phase,
                Kind::Fluid,
                (j * nx + i) as u64,
            );
        }
    }
    (domain, p)
}

/// Two fluids with pair-wise forces (s_nn = s_ww = 1, s_nw = 0.5 in N/m scaled by `s`).
pub fn two_fluid_phases(c: f64, s: f64) -> PhaseTable {
    let eos = Eos::Tait(Tait::new(1000.0, c, 7.0, 0.0).unwrap());
    let eos2 = Eos::Tait(Tait::new(1000.0, c, 7.0, 0.0).unwrap());
    let table = vec![vec![s, 0.5 * s], vec![0.5 * s, s]];
    PhaseTable::new(
        vec![
            Phase::fluid("w", 1e-3, eos).unwrap(),
            Phase::fluid("n", 3e-3, eos2).unwrap(),
        ],
        ViscosityMean::Arithmetic,
        Some(&table),
    )
    .unwrap()
}

/// Run `f` in a fresh rayon pool of `threads` threads.
pub fn on_threads<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(f)
}
