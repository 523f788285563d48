//! Steps a benchmark scene for profiling and paired A/B timing of pass options:
//!
//! `step_profile <scene> <size> <steps> [variant ...]`
//!
//! scene: `channel` (one fluid), `channel_forced` (the same through the two-phase path),
//! `channel2` (two fluids), `drop`, `drop_solid`; size: particles across (the channel is
//! size × size fluid, the drop box size × size). Each variant is a comma list of
//! `cells1|cells2|cells3`, `branchy|branchless`, `blocked|scalar|generic`, `nosimd`,
//! `forced` (force every term on: the two-phase path), `shift` (particle shifting during the
//! run, A = 1, fused into the force pass), `sepshift` (the same with the separate shift pass),
//! `t1|t2|t3|t4` (step on a rayon pool of its own with that many threads; default: the
//! global pool); default: the solver's defaults. The variants run interleaved step by step on identical scenes and the
//! median step time of each is printed with its ratio to the first.
use pfsph_core::physics::{ForceLoop, PassOptions, Scan};
use pfsph_core::prelude::*;
use std::time::Instant;

fn build(scene: &str, size: usize) -> Solver<2> {
    let dx = 1e-5;
    match scene {
        "channel" => pfsph_core::scenes::channel_2d(size, size, dx, false).unwrap(),
        "channel_forced" => {
            let mut s = pfsph_core::scenes::channel_2d(size, size, dx, false).unwrap();
            s.set_force_all_terms(true);
            s
        }
        "channel2" => pfsph_core::scenes::channel_2d(size, size, dx, true).unwrap(),
        "drop" => pfsph_core::scenes::drop_2d(size, dx, false).unwrap(),
        "drop_solid" => pfsph_core::scenes::drop_2d(size, dx, true).unwrap(),
        other => panic!("unknown scene {other}"),
    }
}

fn options(spec: &str) -> (PassOptions, bool, Option<usize>, f64) {
    let mut o = PassOptions::default();
    let mut forced = false;
    let mut threads = None;
    let mut shifting = 0.0;
    for part in spec.split(',').filter(|s| !s.is_empty()) {
        match part {
            "forced" => forced = true,
            "t1" => threads = Some(1),
            "t2" => threads = Some(2),
            "t3" => threads = Some(3),
            "t4" => threads = Some(4),
            "cells1" => o.cells_per_h = 1,
            "cells2" => o.cells_per_h = 2,
            "cells3" => o.cells_per_h = 3,
            "branchy" => o.scan = Scan::Branchy,
            "branchless" => o.scan = Scan::Branchless,
            "blocked" => o.force_loop = ForceLoop::Blocked,
            "scalar" => o.force_loop = ForceLoop::Scalar,
            "generic" => o.force_loop = ForceLoop::Generic,
            "nosimd" => o.simd = false,
            "shift" => shifting = 1.0,
            "sepshift" => {
                shifting = 1.0;
                o.fused_shift = false;
            }
            "default" => {}
            other => panic!("unknown option {other}"),
        }
    }
    (o, forced, threads, shifting)
}

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let scene = a.get(1).map_or("channel2", String::as_str);
    let size: usize = a.get(2).and_then(|s| s.parse().ok()).unwrap_or(100);
    let steps: usize = a.get(3).and_then(|s| s.parse().ok()).unwrap_or(20);
    let mut specs: Vec<String> = a.iter().skip(4).cloned().collect();
    if specs.is_empty() {
        specs.push("default".into());
    }
    let pools: Vec<Option<rayon::ThreadPool>> = specs
        .iter()
        .map(|s| {
            options(s).2.map(|t| {
                rayon::ThreadPoolBuilder::new()
                    .num_threads(t)
                    .build()
                    .unwrap()
            })
        })
        .collect();
    let run = |k: usize, f: &mut (dyn FnMut() + Send)| match &pools[k] {
        Some(pool) => pool.install(f),
        None => f(),
    };
    let mut solvers: Vec<Solver<2>> = specs
        .iter()
        .enumerate()
        .map(|(k, s)| {
            let mut sol = build(scene, size);
            let (o, forced, _, shifting) = options(s);
            sol.set_pass_options(o);
            sol.set_shifting(shifting).unwrap();
            if forced {
                sol.set_force_all_terms(true);
            }
            run(k, &mut || {
                sol.step().unwrap();
            });
            sol
        })
        .collect();
    let mut times: Vec<Vec<f64>> = vec![Vec::new(); solvers.len()];
    for _ in 0..steps {
        for (k, (s, t)) in solvers.iter_mut().zip(times.iter_mut()).enumerate() {
            run(k, &mut || {
                let t0 = Instant::now();
                s.step().unwrap();
                t.push(t0.elapsed().as_secs_f64());
            });
        }
    }
    if steps == 0 {
        return;
    }
    let n = solvers[0].particles().len();
    let pairs = solvers[0].pair_count() as f64 / n as f64;
    let mut first = 0.0;
    for (k, (spec, t)) in specs.iter().zip(times.iter_mut()).enumerate() {
        t.sort_by(f64::total_cmp);
        let med = t[t.len() / 2];
        if k == 0 {
            first = med;
        }
        let tm = solvers[k].timers();
        println!(
            "{scene} {n} particles ({pairs:.1} pairs each) [{spec}]: median step {:.3} ms, {:.3e} particle-steps/s, ratio {:.3}; split ns {:.2} dens {:.2} forces {:.2} shift {:.2} integ {:.2} s",
            med * 1e3,
            n as f64 / med,
            med / first,
            tm.neighbour_search.as_secs_f64(),
            tm.density.as_secs_f64(),
            tm.forces.as_secs_f64(),
            tm.shifting.as_secs_f64(),
            tm.integration.as_secs_f64()
        );
    }
}
