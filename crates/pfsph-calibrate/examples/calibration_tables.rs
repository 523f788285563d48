//! The measurement tables of docs/calibration.md.
//!
//! `cargo run --release -p pfsph-calibrate --example calibration_tables -- SECTION`, with
//! SECTION one of `lattice`, `laplace H K` (H = h/Δx, K = κ), `kappa K`, `kappa_scan`,
//! `background`, `numerics_scan`, `measure [KERNEL [K [θ,θ,…]]]`, `viscosity`, `spurious K`, `pinning`. Every
//! number is computed here from the solver; nothing is stored. docs/calibration.md records
//! the output.

use pfsph_calibrate::analytical_map::{Dim, Prefactor, analytical, corrected};
use pfsph_calibrate::lattice_sum::lattice_sum_table;
use pfsph_calibrate::measure::{
    MeasureOptions, drop_params, measure, measure_laplace, sessile_params,
};
use pfsph_calibrate::scene::HarnessParams;
use pfsph_calibrate::sessile_drop::measure_contact_angle;
use pfsph_calibrate::static_drop::{
    RelaxOptions, StaticDropSpec, build_static_drop, run_static_drop,
};
use pfsph_calibrate::{CalibrationInput, Convention};
use pfsph_core::kernel::KernelKind;
use pfsph_core::particles::Vector;
use pfsph_core::phases::ViscosityMean;

const SIGMA: f64 = 0.01;
const DX: f64 = 1e-5;

fn input(h_over_dx: f64, kappa: f64) -> CalibrationInput {
    CalibrationInput {
        h_over_dx,
        convention: Convention {
            kappa,
            prefactor: Prefactor::LatticeSum,
        },
        ..CalibrationInput::new(SIGMA, 90.0, DX)
    }
}

/// Radii 2h, 2.5h, 3h, 3.5h and 2000/(h/Δx) steps per Δx of radius (the relaxation time in
/// steps scales as R/h at fixed Oh_h).
fn options(h_over_dx: f64) -> MeasureOptions {
    MeasureOptions {
        radii_cells: [2.0, 2.5, 3.0, 3.5].iter().map(|f| f * h_over_dx).collect(),
        steps_per_radius: (2000.0 / h_over_dx).round() as u64,
        ..MeasureOptions::standard()
    }
}

fn laplace(h_over_dx: f64, kappa: f64) {
    let inp = input(h_over_dx, kappa);
    let cal = analytical(&inp).unwrap();
    let params = drop_params(&inp);
    let m = measure_laplace(&params, &cal, &options(h_over_dx)).unwrap();
    for d in &m.drops {
        println!(
            "  R = {:5.2} dx (fit {:6.3}): dP_mech R/sigma = {:.4}, dP_eos R/sigma = {:.4}, Ca window early/late {:.2e}/{:.2e}, misplaced {}, width {:.2} h, {:.1} s",
            d.radius_cells,
            d.radius / DX,
            d.ratio,
            d.dp_eos * d.radius / SIGMA,
            d.ca_early,
            d.ca_late,
            d.misplaced,
            d.interface_width_h,
            d.wall_seconds
        );
    }
    println!(
        "laplace h/dx = {h_over_dx} kappa = {kappa}: sigma_measured/sigma_lattice = {:.4}, sigma_measured/sigma_continuum = {:.4}, intercept = {:.4} sigma/h, R^2 = {:.5}, Ca_max(window) = {:.2e}, growing = {}, {:.2e} particle-steps, {:.1} s",
        m.fit.sigma_measured / cal.sigma_analytical,
        m.fit.sigma_measured / cal.sigma_continuum,
        m.fit.intercept * cal.h / SIGMA,
        m.fit.r_squared,
        m.ca_max_relaxed,
        m.ca_growing,
        m.particle_steps,
        m.wall_seconds
    );
    let eos = m.fit_eos.line;
    println!(
        "laplace h/dx = {h_over_dx} kappa = {kappa}, EOS pressure only: sigma/sigma_lattice = {:.4}, intercept = {:.4} sigma/h, R^2 = {:.5}",
        eos.slope / cal.sigma_analytical,
        eos.intercept * cal.h / SIGMA,
        eos.r_squared
    );
}

/// Stop on a command-line argument that was given but cannot be used (a typo must not
/// measure the default instead).
fn bad_argument(message: String) -> ! {
    eprintln!("{message}");
    std::process::exit(2)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let arg = |i: usize, d: f64| match args.get(i) {
        None => d,
        Some(s) => s
            .parse()
            .unwrap_or_else(|_| bad_argument(format!("argument {i} `{s}` is not a number"))),
    };
    match args.get(1).map(String::as_str).unwrap_or("lattice") {
        "lattice" => {
            for dim in [Dim::Two, Dim::Three] {
                for r in lattice_sum_table(dim, &[3.0, 4.0, 5.0]).unwrap() {
                    println!(
                        "lattice {dim:?} h/dx = {}: continuum {:.6}, axis {:.6} ({:+.2} %), face diagonal {:.6} ({:+.2} %), average {:.6} ({:+.2} %)",
                        r.h_over_dx,
                        r.continuum,
                        r.axis,
                        100.0 * (r.axis / r.continuum - 1.0),
                        r.face_diagonal,
                        100.0 * (r.face_diagonal / r.continuum - 1.0),
                        r.average,
                        100.0 * r.average_relative
                    );
                }
            }
        }
        "laplace" => laplace(arg(2, 4.0), arg(3, 0.5)),
        "kappa" => laplace(4.0, arg(2, 0.5)),
        "measure" => {
            // Measure at σ = 0.01 N/m, θ = 90°, Δx = 10 µm; then verify the corrected map at
            // another σ, Δx and an angle outside the table. `measure wendland_c2` measures
            // with that kernel instead of the quintic; `measure quintic -4` at κ = −4.
            let inp = CalibrationInput {
                kernel: match args.get(2) {
                    None => KernelKind::default(),
                    Some(k) => KernelKind::from_name(k)
                        .unwrap_or_else(|| bad_argument(format!("`{k}` is not a kernel"))),
                },
                ..input(4.0, arg(3, 0.5))
            };
            // A fourth argument replaces the sessile angles, e.g. `30,60,90,120`.
            let mut opts = MeasureOptions::standard();
            if let Some(list) = args.get(4) {
                opts.thetas_deg = list
                    .split(',')
                    .map(|t| {
                        t.parse().unwrap_or_else(|_| {
                            bad_argument(format!("sessile angle `{t}` in `{list}` is not a number"))
                        })
                    })
                    .collect();
            }
            let m = match measure(&inp, &opts) {
                Ok(m) => m,
                Err(e) => {
                    eprintln!("measure failed: {e}");
                    std::process::exit(1);
                }
            };
            println!(
                "measure: sigma_measured/sigma = {:.4} (R^2 {:.5}, intercept {:.4} sigma/h), Ca_max {:.2e} growing {}",
                m.sigma_ratio,
                m.laplace.fit.r_squared,
                m.laplace.fit.intercept * m.analytical.h / SIGMA,
                m.laplace.ca_max_relaxed,
                m.laplace.ca_growing
            );
            for a in &m.angles {
                println!(
                    "  theta map {:5.1}: from below {:6.2}, from above {:6.2}, measured {:6.2} (error {:+.2}), hysteresis +-{:.2}, Ca_max {:.2e}, {:.1} s",
                    a.theta_map_deg,
                    a.theta_from_below_deg,
                    a.theta_from_above_deg,
                    a.theta_deg,
                    a.theta_deg - a.theta_map_deg,
                    a.hysteresis_deg,
                    a.ca_max_relaxed,
                    a.wall_seconds
                );
            }
            let c = &m.correction;
            println!(
                "correction: sigma_factor {:.4}, cos_scale {:.4}, cos_offset {:+.4}; measure cost {:.2e} particle-steps, {:.1} s",
                c.sigma_factor, c.cos_scale, c.cos_offset, m.particle_steps, m.wall_seconds
            );
            println!("json: {}", serde_json::to_string(&c).unwrap());
            let other = CalibrationInput {
                sigma: 0.05,
                theta_deg: 45.0,
                dx: 2e-6,
                ..inp
            };
            {
                let (label, cal) = ("corrected", corrected(&other, c).unwrap());
                let lap = measure_laplace(&drop_params(&other), &cal, &MeasureOptions::standard())
                    .unwrap();
                let ang = measure_contact_angle(
                    &sessile_params(&other),
                    &cal.strengths(),
                    other.theta_deg,
                    &MeasureOptions::standard().sessile,
                )
                .unwrap();
                println!(
                    "verify {label} (sigma = 0.05 N/m, dx = 2 um, theta = 45): sigma_measured/sigma = {:.4} (R^2 {:.5}), theta_measured = {:.2} (below {:.2}, above {:.2}), {:.1} s",
                    lap.fit.sigma_measured / other.sigma,
                    lap.fit.r_squared,
                    ang.theta_deg,
                    ang.theta_from_below_deg,
                    ang.theta_from_above_deg,
                    lap.wall_seconds + ang.wall_seconds
                );
            }
        }
        "viscosity" => {
            let inp = input(4.0, 0.5);
            let cal = analytical(&inp).unwrap();
            for (ratio, oh_w) in [(0.01, 1.0), (100.0, 0.01)] {
                for mean in [ViscosityMean::Arithmetic, ViscosityMean::Harmonic] {
                    let params = HarnessParams {
                        viscosity_ratio: ratio,
                        ohnesorge: oh_w,
                        viscosity_mean: mean,
                        ..drop_params(&inp)
                    };
                    let spec = StaticDropSpec {
                        params,
                        strengths: cal.strengths(),
                        radius_cells: 8.0,
                        box_cells: None,
                    };
                    let steps = 8000;
                    let relax = RelaxOptions {
                        steps,
                        average_from: 5000,
                        sample_every: 100,
                    };
                    match run_static_drop::<2>(&spec, &relax) {
                        Ok(r) => println!(
                            "viscosity ratio {ratio} ({}; Oh_w {oh_w}): dP R/sigma_measured-map = {:.4} (std {:.4}), Ca early/late {:.2e}/{:.2e}, misplaced {}, {:.1} s",
                            mean.name(),
                            r.jump.dp_mechanical * r.jump.radius / SIGMA,
                            r.dp_std * r.jump.radius / SIGMA,
                            r.ca_max_early,
                            r.ca_max_late,
                            r.jump.misplaced,
                            r.wall_seconds
                        ),
                        Err(e) => {
                            println!("viscosity ratio {ratio} ({}): FAILED: {e}", mean.name())
                        }
                    }
                }
            }
        }
        "spurious" => {
            let inp = input(4.0, arg(2, 0.5));
            let cal = analytical(&inp).unwrap();
            let spec = StaticDropSpec {
                params: drop_params(&inp),
                strengths: cal.strengths(),
                radius_cells: 10.0,
                box_cells: None,
            };
            let steps = 12000;
            let relax = RelaxOptions {
                steps,
                average_from: 6000,
                sample_every: 500,
            };
            let r = run_static_drop::<2>(&spec, &relax).unwrap();
            let h: Vec<String> = r
                .history
                .iter()
                .map(|s| format!("{}:{:.2e}", s.step, s.capillary_number))
                .collect();
            println!("spurious kappa {}: {}", inp.convention.kappa, h.join(" "));
            println!(
                "spurious: Ca max over steps 6000-9000 {:.2e}, 9000-12000 {:.2e}; dP R/sigma {:.4}; {:.1} s",
                r.ca_max_early,
                r.ca_max_late,
                r.jump.dp_mechanical * r.jump.radius / SIGMA,
                r.wall_seconds
            );
        }
        "kappa_scan" => {
            // One drop (R = 8Δx, 6000 steps) per κ: spurious currents and the jump.
            for kappa in [0.0, 0.25, 0.5, 0.75] {
                let inp = input(4.0, kappa);
                let cal = analytical(&inp).unwrap();
                let spec = StaticDropSpec {
                    params: drop_params(&inp),
                    strengths: cal.strengths(),
                    radius_cells: 8.0,
                    box_cells: None,
                };
                let relax = RelaxOptions {
                    steps: 6000,
                    average_from: 3000,
                    sample_every: 100,
                };
                match run_static_drop::<2>(&spec, &relax) {
                    Ok(r) => println!(
                        "kappa {kappa}: dP_mech R/sigma = {:.4}, dP_eos R/sigma = {:.4} (std {:.4}), pair virial {:.2} sigma/h, Ca steps 3000-4500 {:.2e}, 4500-6000 {:.2e}, misplaced {}, width {:.2} h, {:.1} s",
                        r.jump.dp_mechanical * r.jump.radius / SIGMA,
                        r.jump.dp_eos * r.jump.radius / SIGMA,
                        r.dp_std * r.jump.radius / SIGMA,
                        r.jump.virial_out * cal.h / SIGMA,
                        r.ca_max_early,
                        r.ca_max_late,
                        r.jump.misplaced,
                        r.jump.interface_width_h,
                        r.wall_seconds
                    ),
                    Err(e) => println!("kappa {kappa}: FAILED: {e}"),
                }
            }
        }
        "background" => {
            // The lead's probe conditions (R = 10Δx, 3000 steps, no background pressure)
            // against the default background pressure, for κ = 0 and 0.5; then a square
            // drop of the same area: how fast does it round (the m = 4 moment of the drop)?
            for bg in [0.0, 12.0] {
                for kappa in [0.0, 0.5] {
                    let inp = input(4.0, kappa);
                    let cal = analytical(&inp).unwrap();
                    let params = HarnessParams {
                        background: bg,
                        ..drop_params(&inp)
                    };
                    let spec = StaticDropSpec {
                        params,
                        strengths: cal.strengths(),
                        radius_cells: 10.0,
                        box_cells: None,
                    };
                    let relax = RelaxOptions {
                        steps: 3000,
                        average_from: 1500,
                        sample_every: 50,
                    };
                    match run_static_drop::<2>(&spec, &relax) {
                        Ok(r) => println!(
                            "background {bg} sigma/h, kappa {kappa}: dP_eos R/sigma = {:.4}, dP_mech R/sigma = {:.4}, sample std {:.4}, Ca steps 1500-2250 {:.2e}, 2250-3000 {:.2e}",
                            r.jump.dp_eos * r.jump.radius / SIGMA,
                            r.jump.dp_mechanical * r.jump.radius / SIGMA,
                            r.dp_std * r.jump.radius / SIGMA,
                            r.ca_max_early,
                            r.ca_max_late
                        ),
                        Err(e) => println!("background {bg}, kappa {kappa}: FAILED: {e}"),
                    }
                }
                let inp = input(4.0, 0.5);
                let cal = analytical(&inp).unwrap();
                let spec = StaticDropSpec {
                    params: HarnessParams {
                        background: bg,
                        ..drop_params(&inp)
                    },
                    strengths: cal.strengths(),
                    radius_cells: 10.0,
                    box_cells: None,
                };
                let mut solver = build_static_drop::<2>(&spec).unwrap();
                let l = solver.config().domain.length()[0];
                let centre = Vector::<2>::repeat(0.5 * l);
                let half = 0.5 * 10.0 * std::f64::consts::PI.sqrt() * DX;
                {
                    let p = solver.particles_mut();
                    for i in 0..p.len() {
                        let d = p.pos[i] - centre;
                        p.phase[i] = if d[0].abs() < half && d[1].abs() < half {
                            1
                        } else {
                            0
                        };
                    }
                }
                solver.compute_forces().unwrap();
                let moment = |s: &pfsph_core::solver::Solver<2>| {
                    let p = s.particles();
                    let (mut m4, mut m0) = (0.0, 0.0);
                    for i in 0..p.len() {
                        if p.phase[i] == 1 {
                            let d = s.config().domain.min_image(p.pos[i] - centre);
                            let r4 = d.norm().powi(4);
                            m4 += r4 * (4.0 * d[1].atan2(d[0])).cos();
                            m0 += r4;
                        }
                    }
                    m4 / m0
                };
                let mut line = vec![format!("0:{:.3}", moment(&solver))];
                for k in 1..=3000 {
                    solver.step().unwrap();
                    if k % 500 == 0 {
                        line.push(format!("{k}:{:.3}", moment(&solver)));
                    }
                }
                println!(
                    "square drop, background {bg} sigma/h: m=4 moment {}",
                    line.join(" ")
                );
            }
        }
        "numerics_scan" => {
            // R = 8Δx, 8000 steps: background pressure and static-drop viscosity.
            let inp = input(4.0, 0.5);
            let cal = analytical(&inp).unwrap();
            for (bg, oh) in [(6.0, 1.0), (12.0, 1.0), (12.0, 4.0)] {
                let spec = StaticDropSpec {
                    params: HarnessParams {
                        background: bg,
                        ohnesorge: oh,
                        ..drop_params(&inp)
                    },
                    strengths: cal.strengths(),
                    radius_cells: 8.0,
                    box_cells: None,
                };
                let mut solver = build_static_drop::<2>(&spec).unwrap();
                let mut line = Vec::new();
                for k in 1..=8000u64 {
                    solver.step().unwrap();
                    if k % 1000 == 0 {
                        let j = pfsph_calibrate::static_drop::pressure_jump(&solver).unwrap();
                        line.push(format!(
                            "{k}: Ca {:.1e} dP R/sigma {:.3}",
                            pfsph_calibrate::static_drop::capillary_number(&solver, SIGMA),
                            j.dp_mechanical * j.radius / SIGMA
                        ));
                    }
                }
                println!(
                    "numerics background {bg} sigma/h, Oh {oh}: {}",
                    line.join("; ")
                );
            }
        }
        "pinning" => {
            // θ = 60° strengths, drops started at 90° (and at 60°) for three viscosities.
            let inp = CalibrationInput {
                theta_deg: 60.0,
                ..input(4.0, 0.5)
            };
            let cal = analytical(&inp).unwrap();
            for (start, oh) in [(90.0, 1.0), (90.0, 0.1), (90.0, 0.001), (60.0, 0.001)] {
                let spec = pfsph_calibrate::sessile_drop::SessileDropSpec {
                    params: HarnessParams {
                        ohnesorge: oh,
                        ..sessile_params(&inp)
                    },
                    strengths: cal.strengths(),
                    theta_initial_deg: start,
                    equivalent_radius_cells: 10.0,
                };
                let g = spec.geometry().unwrap();
                let mut solver = pfsph_calibrate::sessile_drop::build_sessile_drop(&spec).unwrap();
                let mut line = Vec::new();
                for k in 1..=5000u64 {
                    solver.step().unwrap();
                    if k % 1000 == 0 {
                        let a = pfsph_calibrate::sessile_drop::contact_angle(
                            &solver,
                            g.drop_phase,
                            g.wall_y,
                        )
                        .unwrap();
                        line.push(format!("{k}: {:.2}", a.theta_deg));
                    }
                }
                println!(
                    "pinning: target 60, start {start}, Oh {oh}: {}",
                    line.join(", ")
                );
            }
        }
        other => eprintln!("unknown section `{other}`"),
    }
}
