//! Times the force pass alone over one solver's neighbour list and packed inputs, for each
//! monomorphisation of [`accelerations_packed`] (which terms are compiled in), interleaved
//! round by round; prints medians and the ratio of each to the first:
//!
//! `step_profile_forces [size] [rounds] [nosimd]`
//!
//! The scene is the one-fluid channel of `scenes::channel_2d(size, size, 1e-5, false)`
//! (quintic kernel, h = 4Δx), stepped once so that the list and packed inputs are the
//! solver's own. Variants: `visc` (pressure + viscous: the one-fluid path), `visc+pair`
//! (pressure + viscous + pair-wise: the forced two-phase path), `pressure` and
//! `pressure+pair`. The difference `visc+pair` − `visc` is what the pair-wise term costs
//! in the force pass; against the whole step it bounds what skipping it can buy. Then the
//! same for `minimal_pair_loop` (density sums + force sums, the pair arithmetic of a step),
//! one-fluid against forced, interleaved.
use pfsph_core::phases::MAX_PHASES;
use pfsph_core::physics::momentum::{ForceParams, ForceStats, accelerations_packed};
use pfsph_core::physics::yardsticks::{MinimalOutput, minimal_pair_loop};
use pfsph_core::prelude::*;
use std::time::Instant;

type Pass = fn(&Solver<2>, &Quintic<2>, &mut [Vector<2>], bool) -> ForceStats;

fn pass<const PAIRWISE: bool, const VISCOUS: bool>(
    s: &Solver<2>,
    k: &Quintic<2>,
    acc: &mut [Vector<2>],
    simd: bool,
) -> ForceStats {
    let cfg = s.config();
    let (mut visc, mut st) = (
        [0.0; MAX_PHASES * MAX_PHASES],
        [0.0; MAX_PHASES * MAX_PHASES],
    );
    let np = cfg.phases.len();
    for i in 0..np {
        for j in 0..np {
            visc[i * MAX_PHASES + j] = cfg.phases.visc_coefficient(i as u8, j as u8);
            st[i * MAX_PHASES + j] = cfg.phases.s(i as u8, j as u8);
        }
    }
    let params = ForceParams {
        g: cfg.body_force,
        visc: &visc,
        s: &st,
    };
    let p = s.particles();
    accelerations_packed::<Quintic<2>, 2, PAIRWISE, VISCOUS>(
        k,
        &params,
        s.packed_particles(),
        &p.kind,
        &p.mass,
        s.neighbour_list(),
        acc,
        None,
        0.0,
        simd,
    )
}

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let size: usize = a.get(1).and_then(|s| s.parse().ok()).unwrap_or(316);
    let rounds: usize = a.get(2).and_then(|s| s.parse().ok()).unwrap_or(31);
    let simd = a.get(3).map(String::as_str) != Some("nosimd");
    let mut s = pfsph_core::scenes::channel_2d(size, size, 1e-5, false).unwrap();
    s.step().unwrap();
    let k = Quintic::<2>::new(s.config().h).unwrap();
    let variants: [(&str, Pass); 4] = [
        ("visc (one-fluid)", pass::<false, true>),
        ("visc+pair (forced)", pass::<true, true>),
        ("pressure", pass::<false, false>),
        ("pressure+pair", pass::<true, false>),
    ];
    let n = s.particles().len();
    let mut acc = vec![Vector::<2>::zeros(); n];
    let mut times = vec![Vec::with_capacity(rounds); variants.len()];
    // Bit hashes of each variant's accelerations and of the number densities of the step,
    // to compare builds (the loops must give the same bits whatever their code generation).
    let hash = |v: &mut dyn Iterator<Item = u64>| {
        v.fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
            (h ^ b).wrapping_mul(0x0100_0000_01b3)
        })
    };
    let n_hash = hash(&mut s.particles().n.iter().map(|x| x.to_bits()));
    let mut acc_hash = Vec::new();
    for (_, f) in &variants {
        std::hint::black_box(f(&s, &k, &mut acc, simd));
        acc_hash.push(hash(
            &mut acc.iter().flat_map(|a| [a[0].to_bits(), a[1].to_bits()]),
        ));
    }
    let step_t = {
        let mut t = Vec::new();
        for _ in 0..rounds {
            for ((_, f), tv) in variants.iter().zip(times.iter_mut()) {
                let t0 = Instant::now();
                std::hint::black_box(f(&s, &k, &mut acc, simd));
                tv.push(t0.elapsed().as_secs_f64());
            }
        }
        // A few whole steps for scale (the scene drifts a little; only the size matters).
        for _ in 0..5 {
            let t0 = Instant::now();
            s.step().unwrap();
            t.push(t0.elapsed().as_secs_f64());
        }
        t.sort_by(f64::total_cmp);
        t[t.len() / 2]
    };
    let (mut mo, mut mf) = (Vec::new(), Vec::new());
    let mut out = MinimalOutput::<2>::default();
    minimal_pair_loop(&s, &mut out).unwrap();
    for _ in 0..rounds {
        for (forced, tv) in [(false, &mut mo), (true, &mut mf)] {
            s.set_force_all_terms(forced);
            let t0 = Instant::now();
            minimal_pair_loop(&s, &mut out).unwrap();
            tv.push(t0.elapsed().as_secs_f64());
            std::hint::black_box(&out);
        }
    }
    s.set_force_all_terms(false);
    mo.sort_by(f64::total_cmp);
    mf.sort_by(f64::total_cmp);
    let pairs = s.pair_count() as f64 / n as f64;
    println!(
        "channel {n} particles ({pairs:.1} pairs each), {rounds} rounds, simd {simd}; whole step (median of 5) {:.3} ms; bit hash of n {n_hash:016x}",
        step_t * 1e3
    );
    let mut first = 0.0;
    for (k, ((label, _), t)) in variants.iter().zip(times.iter_mut()).enumerate() {
        t.sort_by(f64::total_cmp);
        let med = t[t.len() / 2];
        if k == 0 {
            first = med;
        }
        println!(
            "  {label:<20} force pass median {:.3} ms, {:.2} ns/pair, ratio to first {:.3}; bit hash {:016x}",
            med * 1e3,
            med * 1e9 / s.pair_count() as f64,
            med / first,
            acc_hash[k]
        );
    }
    let (a, b) = (mo[mo.len() / 2], mf[mf.len() / 2]);
    println!(
        "  minimal pair loop: one-fluid {:.3} ms, forced {:.3} ms, forced / one-fluid {:.3}",
        a * 1e3,
        b * 1e3,
        b / a
    );
}
