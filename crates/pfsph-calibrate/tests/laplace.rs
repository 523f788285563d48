//! Laplace's law in the static drop: ΔP_mech linear in 1/R, σ close to the lattice-sum
//! prediction, immiscible, a sharp interface. Three radii and short relaxation to stay cheap
//! (the full four-radius fit is `cargo run --release -p pfsph-calibrate --example
//! calibration_tables -- measure`).

mod common;

use pfsph_calibrate::analytical;
use pfsph_calibrate::measure::{MeasureOptions, drop_params, measure_laplace};

#[test]
fn pressure_jump_follows_laplace() {
    let input = common::input(90.0, 4.0);
    let cal = analytical(&input).unwrap();
    let opts = MeasureOptions {
        radii_cells: vec![8.0, 10.0, 12.0],
        steps_per_radius: 300,
        ..MeasureOptions::standard()
    };
    let m = measure_laplace(&drop_params(&input), &cal, &opts).unwrap();
    assert!(m.fit.r_squared > 0.99, "R² = {}", m.fit.r_squared);
    // The lattice-sum map predicts σ; the measured value is within 15 %.
    assert!(
        (m.sigma_ratio - 1.0).abs() < 0.15,
        "σ_measured/σ = {}",
        m.sigma_ratio
    );
    // Laplace has no intercept: |a| below 0.1 σ/h.
    assert!(
        (m.fit.intercept * cal.h / input.sigma).abs() < 0.1,
        "intercept {}",
        m.fit.intercept
    );
    for d in &m.drops {
        assert_eq!(d.misplaced, 0, "immiscibility: {d:?}");
        assert!(
            d.interface_width_h < 1.0,
            "interface width {} h",
            d.interface_width_h
        );
        assert!(
            (d.radius / (d.radius_cells * input.dx) - 1.0).abs() < 0.05,
            "radius {d:?}"
        );
    }
}

/// The harness kernel reaches the solver: its config names it and the masses are set from
/// that kernel's lattice number density (which differs between the kernels, so a harness that
/// ignored the field would fail here).
#[test]
fn harness_kernel_sets_the_solver_kernel_and_rest_density() {
    use pfsph_calibrate::static_drop::{StaticDropSpec, build_static_drop};
    use pfsph_core::kernel::KernelKind;
    use pfsph_core::physics::number_density::lattice_number_density_of;
    let input = common::input(90.0, 4.0);
    let cal = analytical(&input).unwrap();
    let mut seen = Vec::new();
    for kernel in KernelKind::ALL {
        let mut params = drop_params(&input);
        params.kernel = kernel;
        let spec = StaticDropSpec {
            params,
            strengths: cal.strengths(),
            radius_cells: 8.0,
            box_cells: None,
        };
        let s = build_static_drop::<2>(&spec).unwrap();
        assert_eq!(s.config().kernel, kernel);
        let n0 = lattice_number_density_of::<2>(kernel, params.h(), params.dx).unwrap();
        assert_eq!(s.rest_number_density(), n0);
        assert_eq!(s.particles().mass[0], params.rho / n0);
        seen.push(n0);
    }
    assert!(seen[0] != seen[1] && seen[1] != seen[2] && seen[0] != seen[2]);
}
