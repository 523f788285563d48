//! Contact angle of the sessile drop, evaluated on the initial cap and measured after
//! relaxation from both sides.

mod common;

use pfsph_calibrate::analytical;
use pfsph_calibrate::measure::sessile_params;
use pfsph_calibrate::sessile_drop::{
    SessileDropSpec, SessileOptions, build_sessile_drop, contact_angle, measure_contact_angle,
};
use pfsph_calibrate::static_drop::RelaxOptions;

#[test]
fn initial_caps_read_back() {
    // The evaluation (iso-line, circle fit, wall intersection) recovers the angle of the
    // lattice cap it was given, for drops of either phase.
    let input = common::input(60.0, 4.0);
    let cal = analytical(&input).unwrap();
    for theta in [30.0, 60.0, 90.0, 120.0, 150.0] {
        let spec = SessileDropSpec {
            params: sessile_params(&input),
            strengths: cal.strengths(),
            theta_initial_deg: theta,
            equivalent_radius_cells: 10.0,
        };
        let g = spec.geometry().unwrap();
        let solver = build_sessile_drop(&spec).unwrap();
        let a = contact_angle(&solver, g.drop_phase, g.wall_y).unwrap();
        assert!(
            (a.theta_deg - theta).abs() < 3.0,
            "cap {theta}: read {}",
            a.theta_deg
        );
        assert!(a.circle.rms < 0.2 * input.dx, "rms {}", a.circle.rms);
    }
}

#[test]
fn sixty_degrees_from_both_sides() {
    let input = common::input(60.0, 4.0);
    let cal = analytical(&input).unwrap();
    let opts = SessileOptions {
        relax: RelaxOptions {
            steps: 2500,
            average_from: 2000,
            sample_every: 100,
        },
        ..SessileOptions::default()
    };
    let m = measure_contact_angle(&sessile_params(&input), &cal.strengths(), 60.0, &opts).unwrap();
    // Both drops moved towards Young's angle from their starting caps at 45° and 75° …
    assert!(m.theta_from_below_deg > 47.0, "{m:?}");
    assert!(m.theta_from_above_deg < 73.0, "{m:?}");
    // … and the midpoint of where they stopped is Young's angle within 5°.
    assert!((m.theta_deg - 60.0).abs() < 5.0, "{m:?}");
}

#[test]
fn a_failed_sessile_drop_is_named_with_its_map_angle_and_start() {
    // A relaxation window that starts at the last step is refused before the drop runs;
    // the error says which drop of the measurement it was (θ_map = 30°, started 15° below).
    let input = common::input(30.0, 4.0);
    let cal = analytical(&input).unwrap();
    let opts = SessileOptions {
        relax: RelaxOptions {
            steps: 100,
            average_from: 100,
            sample_every: 10,
        },
        ..SessileOptions::default()
    };
    let e = measure_contact_angle(&sessile_params(&input), &cal.strengths(), 30.0, &opts)
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with(
            "sessile drop for theta_map = 30° started at 15°: invalid measurement option `relax`"
        ) && e.contains("average_from < steps"),
        "{e}"
    );
}
