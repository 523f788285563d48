//! The cell list with its periodic halo against the naive O(N²) oracle, on random clouds,
//! on lattices with pairs at exactly h, and across periodic edges.

mod common;

use pfsph_core::neighbours::naive;
use pfsph_core::neighbours::{CellList, Halo, SortedCells};
use pfsph_core::prelude::*;
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;
use std::collections::BTreeSet;

type Pair<const D: usize> = (u64, u64, [i8; D]);

fn cell_list_pairs<const D: usize>(
    p: &Particles<D>,
    domain: &Domain<D>,
    h: f64,
) -> BTreeSet<Pair<D>> {
    let mut q = p.clone();
    let mut halo = Halo::default();
    halo.build(&mut q, domain, h);
    let mut cl = CellList::default();
    cl.build(&q.pos, h).unwrap();
    let l = domain.length();
    let src = |k: usize| {
        if k < halo.n_owned {
            k
        } else {
            halo.src[k - halo.n_owned] as usize
        }
    };
    let mut out = BTreeSet::new();
    for i in 0..halo.n_owned {
        let c = cl.grid.coords(&q.pos[i]);
        cl.grid.for_each_adjacent(&c, |cell| {
            for &j in cl.cell_particles(cell) {
                let j = j as usize;
                if j == i {
                    continue;
                }
                if (q.pos[i] - q.pos[j]).norm_squared() <= h * h {
                    let s = src(j);
                    let mut shift = [0i8; D];
                    for a in 0..D {
                        shift[a] = ((q.pos[j][a] - p.pos[s][a]) / l[a]).round() as i8;
                    }
                    assert!(out.insert((p.id[i], p.id[s], shift)), "pair found twice");
                }
            }
        });
    }
    out
}

fn naive_pairs<const D: usize>(p: &Particles<D>, domain: &Domain<D>, h: f64) -> BTreeSet<Pair<D>> {
    naive::neighbours(&p.pos, domain, h)
        .into_iter()
        .map(|(i, j, s)| (p.id[i], p.id[j], s))
        .collect()
}

fn random_cloud<const D: usize>(n: usize, l: f64, seed: u64) -> Particles<D> {
    let mut rng = Pcg64::seed_from_u64(seed);
    let mut p = Particles::with_capacity(n);
    for k in 0..n {
        let x = Vector::<D>::from_fn(|_, _| rng.random::<f64>() * l);
        p.push(x, Vector::<D>::zeros(), 1.0, 0, Kind::Fluid, k as u64);
    }
    p
}

#[test]
fn random_2d_clouds_match_naive() {
    for (seed, periodic) in [
        (1, [true, true]),
        (2, [true, false]),
        (3, [false, false]),
        (4, [false, true]),
    ] {
        let domain =
            Domain::<2>::new(Vector::<2>::zeros(), Vector::<2>::new(1.0, 1.0), periodic).unwrap();
        let p = random_cloud::<2>(400, 1.0, seed);
        let h = 0.13;
        let a = cell_list_pairs(&p, &domain, h);
        let b = naive_pairs(&p, &domain, h);
        assert!(!a.is_empty());
        assert_eq!(a, b, "seed {seed}, periodic {periodic:?}");
    }
}

/// `SortedCells::rebuild` on pools of 1, 2 and 3 threads gives the same order, positions and
/// halo bit for bit (a parallel rebuild must keep it so), and the order is the stable sort of
/// the input by cell.
#[test]
fn sorted_cells_rebuild_is_the_same_on_any_pool() {
    let domain = Domain::<2>::new(
        Vector::<2>::zeros(),
        Vector::<2>::new(1.0, 1.0),
        [true, false],
    )
    .unwrap();
    let h = 0.01;
    let base = random_cloud::<2>(60_000, 1.0, 11);
    type Bits = Vec<[u64; 2]>;
    let mut results: Vec<(Vec<u64>, Bits, Vec<u32>)> = Vec::new();
    for threads in [1usize, 2, 3] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let mut p = base.clone();
        let mut cells = SortedCells::<2>::default();
        let (mut halo, mut scratch) = (Halo::default(), Particles::<2>::default());
        pool.install(|| {
            cells
                .rebuild(&mut p, &mut halo, &domain, h, &mut scratch)
                .unwrap()
        });
        // Stable sort by cell: ids (the input order) ascend within each cell.
        let owned = halo.n_owned;
        for i in 1..owned {
            let (a, b) = (cells.grid.index(&p.pos[i - 1]), cells.grid.index(&p.pos[i]));
            assert!(
                a < b || (a == b && p.id[i - 1] < p.id[i]),
                "{threads} threads: not a stable sort at {i}"
            );
        }
        // A second rebuild from the sorted state after a drift, as in the step loop.
        halo.strip(&mut p);
        for x in p.pos.iter_mut().step_by(5) {
            x[0] += 0.4 * h;
            domain.wrap(x);
        }
        pool.install(|| {
            cells
                .rebuild(&mut p, &mut halo, &domain, h, &mut scratch)
                .unwrap()
        });
        let bits = p
            .pos
            .iter()
            .map(|x| [x[0].to_bits(), x[1].to_bits()])
            .collect();
        results.push((p.id.clone(), bits, halo.src.clone()));
    }
    assert!(!results[0].2.is_empty(), "no ghosts");
    for r in &results[1..] {
        assert!(*r == results[0], "rebuild differs between thread counts");
    }
}

#[test]
fn random_3d_clouds_match_naive() {
    let domain = Domain::<3>::new(
        Vector::<3>::zeros(),
        Vector::<3>::new(1.0, 1.0, 1.0),
        [true, false, true],
    )
    .unwrap();
    let p = random_cloud::<3>(300, 1.0, 7);
    let h = 0.21;
    assert_eq!(cell_list_pairs(&p, &domain, h), naive_pairs(&p, &domain, h));
}

#[test]
fn lattice_pairs_at_exactly_h_and_across_seams() {
    // Integer lattice with h = 3 exactly: pairs at distance 3 (and 3 across the periodic seam
    // between x = 0 and x = 9) must be found. Positions on cell edges and on the seam itself.
    let domain = Domain::<2>::new(
        Vector::<2>::zeros(),
        Vector::<2>::new(9.0, 9.0),
        [true, true],
    )
    .unwrap();
    let mut p = Particles::<2>::with_capacity(81);
    for j in 0..9 {
        for i in 0..9 {
            p.push(
                Vector::<2>::new(i as f64, j as f64),
                Vector::<2>::zeros(),
                1.0,
                0,
                Kind::Fluid,
                (j * 9 + i) as u64,
            );
        }
    }
    let h = 3.0;
    let a = cell_list_pairs(&p, &domain, h);
    let b = naive_pairs(&p, &domain, h);
    assert_eq!(a, b);
    // Particle (0,0) has 28 neighbours within 3 on the unit lattice (Gauss circle: 29 − self).
    let n00 = a.iter().filter(|(i, _, _)| *i == 0).count();
    assert_eq!(n00, 28);
    // And one of them is (3,0) at exactly h, one is the seam image (6,0) − 9 = −3.
    assert!(a.contains(&(0, 3, [0, 0])));
    assert!(a.contains(&(0, 6, [-1, 0])));
}

#[test]
fn h_not_representable_lattice() {
    // A lattice with spacing 0.1 and h = 0.3 (not exact in binary): the set of pairs is the
    // same as the oracle's, whatever rounding does at the cut-off.
    let domain = Domain::<2>::new(
        Vector::<2>::zeros(),
        Vector::<2>::new(1.0, 1.0),
        [true, true],
    )
    .unwrap();
    let mut p = Particles::<2>::with_capacity(100);
    for j in 0..10 {
        for i in 0..10 {
            p.push(
                Vector::<2>::new(i as f64 * 0.1, j as f64 * 0.1),
                Vector::<2>::zeros(),
                1.0,
                0,
                Kind::Fluid,
                (j * 10 + i) as u64,
            );
        }
    }
    let h = 0.3;
    let a = cell_list_pairs(&p, &domain, h);
    let b = naive_pairs(&p, &domain, h);
    // Ghost images are r_j + L while the oracle uses r_i − r_j − L: the two distances may differ
    // in the last bit, so pairs within a rounding error of the cut-off may be classified either
    // way (W and F vanish there). Everything else must agree exactly.
    let l = domain.length();
    for (i, j, s) in a.symmetric_difference(&b) {
        let mut d = p.pos[*i as usize] - p.pos[*j as usize];
        for k in 0..2 {
            d[k] -= s[k] as f64 * l[k];
        }
        assert!(
            (d.norm() - h).abs() < 1e-12 * h,
            "pair ({i}, {j}, {s:?}) at r = {} differs",
            d.norm()
        );
    }
    assert!(a.len() > 2000 && (a.len() as i64 - b.len() as i64).abs() < 50);
}
