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
