//! Mathematical properties of the discrete equations: momentum conservation to round-off in a
//! periodic box of randomly perturbed particles, agreement of the optimised force loop with the
//! plain reference loop, and bitwise determinism across thread counts.

mod common;

use pfsph_core::diagnostics::{total_force, totals};
use pfsph_core::prelude::*;

fn solver(seed: u64, pairwise: bool) -> Solver<2> {
    let dx = 1e-4;
    let (domain, p) = common::periodic_box(24, 20, dx, 0.4, seed);
    let phases = if pairwise {
        common::two_fluid_phases(0.05, 1e-6)
    } else {
        let eos = Eos::Tait(Tait::new(1000.0, 0.05, 7.0, 0.0).unwrap());
        let eos2 = Eos::Tait(Tait::new(1000.0, 0.05, 7.0, 0.0).unwrap());
        PhaseTable::new(
            vec![
                Phase::fluid("w", 1e-3, eos).unwrap(),
                Phase::fluid("n", 3e-3, eos2).unwrap(),
            ],
            ViscosityMean::Harmonic,
            None,
        )
        .unwrap()
    };
    let mut cfg = SolverConfig::new(KernelKind::Quintic, 4.0 * dx, dx, domain, phases);
    cfg.guards.max_density_deviation = 0.5;
    Solver::new(cfg, p).unwrap()
}

#[test]
fn momentum_conserved_to_round_off() {
    for pairwise in [false, true] {
        let mut s = solver(11, pairwise);
        let p0 = totals(s.particles()).momentum;
        // The total force vanishes (antisymmetric pair terms).
        let f = total_force(s.particles());
        let scale: f64 = s
            .particles()
            .acc
            .iter()
            .zip(&s.particles().mass)
            .map(|(a, m)| a.norm() * m)
            .sum();
        assert!(f.norm() < 1e-12 * scale, "net force {f:?} vs scale {scale}");
        for _ in 0..50 {
            s.step().unwrap();
        }
        let p1 = totals(s.particles()).momentum;
        let ref_mom: f64 = s
            .particles()
            .vel
            .iter()
            .zip(&s.particles().mass)
            .map(|(v, m)| v.norm() * m)
            .sum();
        assert!(
            (p1 - p0).norm() < 1e-12 * ref_mom,
            "momentum drift {:?} (pairwise {pairwise})",
            p1 - p0
        );
    }
}

#[test]
fn optimised_forces_match_reference_loop() {
    use pfsph_core::physics::momentum::{ForceInputs, ForceParams, accelerations_reference};
    let s = solver(5, true);
    let p = s.particles();
    let h = s.config().h;
    let k = Quintic::<2>::new(h).unwrap();
    // Rebuild the same inputs with explicit periodic images for the O(N²) loop.
    let domain = s.config().domain;
    let l = domain.length();
    let mut pos = p.pos.clone();
    let mut vel = p.vel.clone();
    let mut pn2: Vec<f64> = p.p.iter().zip(&p.n).map(|(pr, n)| pr / (n * n)).collect();
    let mut inv_n: Vec<f64> = p.n.iter().map(|n| 1.0 / n).collect();
    let mut phase = p.phase.clone();
    let mut kind = p.kind.clone();
    for sx in -1i32..=1 {
        for sy in -1i32..=1 {
            if sx == 0 && sy == 0 {
                continue;
            }
            for i in 0..p.len() {
                pos.push(p.pos[i] + Vector::<2>::new(sx as f64 * l[0], sy as f64 * l[1]));
                vel.push(p.vel[i]);
                pn2.push(pn2[i]);
                inv_n.push(inv_n[i]);
                phase.push(p.phase[i]);
                kind.push(p.kind[i]);
            }
        }
    }
    let phases = &s.config().phases;
    let mut visc = [0.0; 16];
    let mut st = [0.0; 16];
    for i in 0..2u8 {
        for j in 0..2u8 {
            visc[i as usize * 4 + j as usize] = phases.visc_coefficient(i, j);
            st[i as usize * 4 + j as usize] = phases.s(i, j);
        }
    }
    let params = ForceParams {
        g: Vector::<2>::zeros(),
        visc: &visc,
        s: &st,
    };
    let inp = ForceInputs {
        pos: &pos,
        vel: &vel,
        p_over_n2: &pn2,
        inv_n: &inv_n,
        phase: &phase,
        kind: &kind,
        mass: &p.mass,
    };
    let reference = accelerations_reference(&k, &params, &inp, p.len());
    let scale = reference.iter().map(|a| a.norm()).fold(0.0, f64::max);
    for (a, b) in p.acc.iter().zip(&reference) {
        assert!((a - b).norm() < 1e-9 * scale, "{a:?} vs {b:?}");
    }
}

#[test]
fn bitwise_identical_with_one_and_two_threads() {
    let run = |threads: usize| {
        common::on_threads(threads, || {
            let mut s = solver(3, true);
            for _ in 0..40 {
                s.step().unwrap();
            }
            s.state()
        })
    };
    let a = run(1);
    let b = run(2);
    assert_eq!(a.particles.id, b.particles.id);
    for (x, y) in a.particles.pos.iter().zip(&b.particles.pos) {
        assert_eq!(x[0].to_bits(), y[0].to_bits());
        assert_eq!(x[1].to_bits(), y[1].to_bits());
    }
    for (x, y) in a.particles.vel.iter().zip(&b.particles.vel) {
        assert_eq!(x[0].to_bits(), y[0].to_bits());
        assert_eq!(x[1].to_bits(), y[1].to_bits());
    }
    assert_eq!(a.time.to_bits(), b.time.to_bits());
}

#[test]
fn resume_from_state_is_bit_identical() {
    let mut full = solver(9, true);
    let mut half = solver(9, true);
    for _ in 0..15 {
        full.step().unwrap();
        half.step().unwrap();
    }
    let cfg = half.config().clone();
    let state = half.state();
    let mut resumed = Solver::from_state(cfg, state).unwrap();
    for _ in 0..15 {
        full.step().unwrap();
        resumed.step().unwrap();
    }
    assert_eq!(full.state(), resumed.state());
}
