//! The plain reference loop computes the solver's accelerations to round-off, and every
//! [`PassOptions`] choice gives the same accelerations, on two-phase scenes with solids and
//! periodic ghosts (the yardsticks of docs/benchmarks.md are only meaningful if they do the
//! same work as the solver).

use pfsph_core::physics::yardsticks::{MinimalOutput, ReferenceLoop, minimal_pair_loop};
use pfsph_core::physics::{ForceLoop, PassOptions, Scan};
use pfsph_core::prelude::*;
use pfsph_core::scenes::{channel_2d, drop_2d};
use std::collections::HashMap;

/// A two-phase drop between walls (periodic along x, so ghosts exist), stepped until the
/// velocities and the particle order are no longer those of the lattice.
fn drop_scene() -> Solver<2> {
    let mut s = drop_2d(40, 1e-5, true).unwrap();
    for _ in 0..20 {
        s.step().unwrap();
    }
    s
}

/// A two-phase channel (pair-wise forces, viscosity, gravity, extrapolated walls, periodic
/// along x) after a few steps.
fn channel_scene() -> Solver<2> {
    let mut s = channel_2d(32, 40, 1e-5, true).unwrap();
    // Stir the fluid so that the viscous and wall-velocity terms are not negligible.
    for (i, (v, k)) in {
        let p = s.particles_mut();
        p.vel.iter_mut().zip(p.kind.iter())
    }
    .enumerate()
    {
        if *k == Kind::Fluid {
            let a = i as f64 * 0.731;
            *v = Vector::<2>::new(a.sin(), a.cos()) * 1e-3;
        }
    }
    for _ in 0..10 {
        s.step().unwrap();
    }
    s
}

/// Accelerations of the owned particles keyed by id.
fn acc_by_id(s: &Solver<2>) -> HashMap<u64, Vector<2>> {
    let p = s.particles();
    p.id.iter().copied().zip(p.acc.iter().copied()).collect()
}

/// Largest |a − b| over all particles, divided by the largest |a − g| (the scale of the
/// forces; g alone would hide errors in them).
fn max_rel_diff(a: &HashMap<u64, Vector<2>>, b: &HashMap<u64, Vector<2>>, g: Vector<2>) -> f64 {
    assert_eq!(a.len(), b.len());
    let scale = a.values().map(|x| (x - g).norm()).fold(0.0, f64::max);
    assert!(scale > 0.0, "scene has no forces");
    let diff = a
        .iter()
        .map(|(id, x)| (x - b[id]).norm())
        .fold(0.0, f64::max);
    diff / scale
}

fn check_reference(mut s: Solver<2>, name: &str) {
    s.compute_forces().unwrap();
    let g = s.body_force();
    let ours = acc_by_id(&s);
    let mut reference = ReferenceLoop::<2>::default();
    let acc = reference.run(&s).unwrap();
    let p = s.particles();
    assert_eq!(acc.len(), p.len());
    let theirs: HashMap<u64, Vector<2>> = p.id.iter().copied().zip(acc.iter().copied()).collect();
    let (_, solids, _) = p.count_by_kind();
    assert!(solids > 0, "{name}: scene must have solids");
    let rel = max_rel_diff(&theirs, &ours, g);
    assert!(
        rel < 1e-12,
        "{name}: reference loop differs by {rel:e} (relative)"
    );
    // A second run reuses its scratch storage and gives the same answer bitwise.
    let again = reference.run(&s).unwrap().to_vec();
    let first: Vec<Vector<2>> = p.id.iter().map(|id| theirs[id]).collect();
    assert_eq!(again, first, "{name}: reference loop is not repeatable");
}

#[test]
fn reference_loop_matches_solver_on_a_drop_between_walls() {
    check_reference(drop_scene(), "drop");
}

#[test]
fn reference_loop_matches_solver_on_a_two_phase_channel() {
    check_reference(channel_scene(), "channel");
}

#[test]
fn reference_loop_sees_a_wrong_acceleration() {
    // The comparison is not vacuous: perturbing one fluid particle's velocity after the
    // solver's force pass makes the reference differ.
    let mut s = channel_scene();
    s.compute_forces().unwrap();
    let g = s.body_force();
    let ours = acc_by_id(&s);
    let i = s
        .particles()
        .kind
        .iter()
        .position(|k| *k == Kind::Fluid)
        .unwrap();
    s.particles_mut().vel[i] += Vector::<2>::new(1e-2, 0.0);
    let mut reference = ReferenceLoop::<2>::default();
    let acc = reference.run(&s).unwrap();
    let p = s.particles();
    let theirs: HashMap<u64, Vector<2>> = p.id.iter().copied().zip(acc.iter().copied()).collect();
    assert!(max_rel_diff(&theirs, &ours, g) > 1e-9);
}

fn all_options() -> Vec<PassOptions> {
    let mut v = Vec::new();
    for cells_per_h in [1, 2, 3] {
        for scan in [Scan::Branchless, Scan::Branchy] {
            for force_loop in [ForceLoop::Blocked, ForceLoop::Scalar, ForceLoop::Generic] {
                for simd in [true, false] {
                    v.push(PassOptions {
                        cells_per_h,
                        scan,
                        force_loop,
                        simd,
                        fused_shift: true,
                        fused_core: true,
                    });
                }
            }
        }
    }
    v
}

fn check_options(base: Solver<2>, name: &str) {
    let mut s = base;
    s.compute_forces().unwrap();
    let g = s.body_force();
    let default = acc_by_id(&s);
    let n_default = s.particles().n.clone();
    let state = s.state();
    for opt in all_options() {
        let mut t = Solver::from_state(s.config().clone(), state.clone()).unwrap();
        t.set_pass_options(opt);
        t.compute_forces().unwrap();
        assert_eq!(t.pass_options(), opt);
        let rel = max_rel_diff(&acc_by_id(&t), &default, g);
        assert!(rel < 1e-12, "{name}: {opt:?} differs by {rel:e} (relative)");
        // Number densities: same neighbours, same kernel, sums in possibly another order.
        let by_id: HashMap<u64, f64> = t
            .particles()
            .id
            .iter()
            .copied()
            .zip(t.particles().n.iter().copied())
            .collect();
        for (id, n) in s.particles().id.iter().zip(&n_default) {
            assert!(
                ((by_id[id] - n) / n).abs() < 1e-13,
                "{name}: {opt:?}: number density of {id}"
            );
        }
        // The pairs are the same set whatever the cell size (the list order may differ).
        assert_eq!(
            t.pair_count(),
            s.pair_count(),
            "{name}: {opt:?}: pair count"
        );
    }
}

#[test]
fn every_pass_option_gives_the_same_accelerations_on_a_drop_between_walls() {
    check_options(drop_scene(), "drop");
}

#[test]
fn every_pass_option_gives_the_same_accelerations_on_a_two_phase_channel() {
    check_options(channel_scene(), "channel");
}

#[test]
fn forcing_all_terms_on_a_one_fluid_channel_changes_nothing_but_the_path() {
    // Zero pair-wise strengths: the generic path computes the same accelerations.
    let mut a = channel_2d(32, 40, 1e-5, false).unwrap();
    for _ in 0..5 {
        a.step().unwrap();
    }
    let state = a.state();
    let mut b = Solver::from_state(a.config().clone(), state).unwrap();
    b.set_force_all_terms(true);
    a.compute_forces().unwrap();
    b.compute_forces().unwrap();
    let rel = max_rel_diff(&acc_by_id(&b), &acc_by_id(&a), a.body_force());
    assert!(rel < 1e-12, "forced path differs by {rel:e}");
}

#[test]
fn minimal_loop_visits_the_solver_rows() {
    // The minimal loop's Σ W over a fluid row is the solver's number density (same list,
    // same kernel; only the blocking may differ), so it does the solver's pair work.
    let mut s = drop_scene();
    s.compute_forces().unwrap();
    let mut out = MinimalOutput::<2>::default();
    minimal_pair_loop(&s, &mut out).unwrap();
    let p = s.particles();
    assert_eq!(out.sums.len(), p.len());
    let mut fluid = 0;
    for i in 0..p.len() {
        if p.kind[i] == Kind::Fluid {
            fluid += 1;
            assert!(((out.sums[i] - p.n[i]) / p.n[i]).abs() < 1e-12, "row {i}");
        }
    }
    assert!(fluid > 0);
}
