//! The speed guard: a fluid particle faster than `guards.max_mach` × c stops the step with a
//! diagnostic naming the particle, its speed and Mach number (weak compressibility assumes
//! |v| ≲ 0.1 c; the default bound is 0.5). Below the bound the step goes on.

use pfsph_core::error::{CoreError, GuardError};
use pfsph_core::particles::Kind;
use pfsph_core::scenes::drop_2d;

fn kicked_drop(mach: f64) -> (pfsph_core::solver::Solver<2>, u64, f64) {
    let mut s = drop_2d(24, 1e-5, false).expect("scene");
    let c = s.config().phases.max_sound_speed();
    let p = s.particles_mut();
    let i = (0..p.len()).find(|&i| p.kind[i] == Kind::Fluid).unwrap() + 100;
    p.vel[i][0] = mach * c;
    let id = p.id[i];
    (s, id, c)
}

#[test]
fn a_particle_beyond_the_mach_bound_stops_the_step_naming_it() {
    let (mut s, id, c) = kicked_drop(0.8);
    let e = s.step().expect_err("the speed guard must fire");
    match &e {
        CoreError::Guard(GuardError::SpeedExcursion {
            id: got,
            mach,
            speed,
            bound,
            step,
            ..
        }) => {
            assert_eq!(*got, id);
            assert_eq!(*step, 1);
            assert_eq!(*bound, 0.5);
            // One step of the pair forces changes the kick by far less than 10 %.
            assert!((mach - 0.8).abs() < 0.08, "Mach {mach}");
            assert!((speed / c - mach).abs() < 1e-12);
        }
        other => panic!("expected a speed excursion, got {other:?}"),
    }
    let msg = e.to_string();
    assert!(msg.starts_with("speed excursion at step 1 "), "{msg}");
    assert!(msg.contains(&format!("particle id {id} at (")), "{msg}");
    assert!(msg.contains("beyond the bound 0.5"), "{msg}");
}

#[test]
fn a_particle_below_the_mach_bound_does_not() {
    let (mut s, _, _) = kicked_drop(0.3);
    s.step().expect("0.3 c is inside the bound");
}

/// The energy guard: with `guards.max_kinetic_energy` set, a kinetic energy above it stops the
/// run at the next check (every `ENERGY_CHECK_EVERY` steps) with both numbers in the message.
fn drop_with_energy_bound(bound_over_ke: f64) -> (pfsph_core::solver::Solver<2>, f64) {
    let s = drop_2d(24, 1e-5, false).expect("scene");
    let mut p = s.particles().clone();
    // One fluid (no interface to relax) in a periodic box drifting uniformly: no force
    // changes the drift, so the kinetic energy stays at ½ M v² to round-off.
    let mut ke = 0.0;
    for i in 0..p.len() {
        p.phase[i] = 0;
        p.vel[i][0] = 1e-3;
        ke += 0.5 * p.mass[i] * 1e-6;
    }
    let mut cfg = s.config().clone();
    cfg.guards.max_kinetic_energy = bound_over_ke * ke;
    (pfsph_core::solver::Solver::new(cfg, p).expect("solver"), ke)
}

#[test]
fn kinetic_energy_beyond_the_bound_stops_the_run_at_the_next_energy_check() {
    let (mut s, ke) = drop_with_energy_bound(2.02);
    // Twice the drift speed after the start: four times the energy, twice the bound.
    for v in s.particles_mut().vel.iter_mut() {
        v[0] *= 2.0;
    }
    let ke = 4.0 * ke;
    let every = pfsph_core::solver::ENERGY_CHECK_EVERY;
    for _ in 1..every {
        s.step()
            .expect("no energy check before step ENERGY_CHECK_EVERY");
    }
    let e = s.step().expect_err("the energy guard must fire");
    match &e {
        CoreError::Guard(GuardError::EnergyExcursion {
            step,
            kinetic,
            bound,
            ..
        }) => {
            assert_eq!(*step, every);
            assert!(
                (kinetic / ke - 1.0).abs() < 0.05,
                "KE {kinetic} against {ke}"
            );
            assert!((bound / ke - 2.02 / 4.0).abs() < 1e-12);
        }
        other => panic!("expected an energy excursion, got {other:?}"),
    }
    let msg = e.to_string();
    assert!(
        msg.starts_with(&format!("energy excursion at step {every} ")),
        "{msg}"
    );
    assert!(msg.contains("exceeds"), "{msg}");
    // The state before the failing step is kept as the last good one.
    assert!(s.last_good_state().is_some());
}

#[test]
fn kinetic_energy_inside_the_bound_goes_on() {
    let (mut s, _) = drop_with_energy_bound(1.5);
    for _ in 0..3 * pfsph_core::solver::ENERGY_CHECK_EVERY {
        s.step().expect("inside the bound");
    }
}

#[test]
fn a_non_positive_energy_bound_is_refused_naming_the_key() {
    let s = drop_2d(24, 1e-5, false).expect("scene");
    let mut cfg = s.config().clone();
    cfg.guards.max_kinetic_energy = 0.0;
    let Err(e) = pfsph_core::solver::Solver::new(cfg, s.particles().clone()) else {
        panic!("a zero energy bound must be refused");
    };
    assert!(e.to_string().contains("guards.max_kinetic_energy"), "{e}");
}
