//! The calibration scenes of issue 3, run through the same library call as `pfsph run`:
//! a reduced Laplace scene (static drops of four radii in one periodic box) and the
//! contact-angle scene, each asserting the physics criteria of the issue; and the refusal of
//! bad calibration input at the `pfsph calibrate` and scene level, with the value named
//! (pfsph-calibrate's tests/bad_input.rs asserts the exact messages of the map itself,
//! including the miscible s_nw ≥ (s_nn + s_ww)/2 of the inverse map, and
//! tests/fixtures/bad_scenes θ = 200° and σ = 0 in a scene).
//!
//! The full scenes and their measured numbers are in docs/validation.md (Calibration).

mod common;

use pfsph::cli::{RunStatus, Summary, run_scene};
use std::path::Path;

fn run_text(name: &str, text: &str) -> Summary {
    let out = common::out_dir(name);
    std::fs::create_dir_all(&out).unwrap();
    let file = out.join(format!("{name}.toml"));
    std::fs::write(&file, text).unwrap();
    let loaded = pfsph::io::scene::parse(text, &file).expect("scene loads");
    let summary = run_scene(&loaded, &common::quiet(&out.join("run"))).expect("run succeeds");
    assert_eq!(summary.status, RunStatus::Completed);
    summary
}

fn entry(s: &Summary, prefix: &str) -> f64 {
    s.validation
        .iter()
        .find(|v| v.name.starts_with(prefix))
        .unwrap_or_else(|| panic!("no validation entry `{prefix}…` in {:#?}", s.validation))
        .value
}

/// The reduced Laplace scene: `configs/laplace_drop.toml` (Wendland C2 kernel, background
/// pressure 96 σ/h) in a smaller box (80 × 80 Δx instead of 96 × 96) with drops of R = 15,
/// 12.5, 10 and 8 Δx (instead of 17, 13, 10, 7), centred off the lattice's symmetry points, a
/// shorter run (16 000 steps instead of 32 000) and both viscosities halved (Oh_h = 0.5,
/// which relaxes faster); same interface and numerics. Measured by this test (2 threads,
/// 57 s): σ_mech = 1.001 σ, R² = 0.9999, no misplaced particle, width 0.125 h, spurious
/// Ca 3.8e-4 over the second half (decaying, growth factor 0.15).
fn reduced_laplace() -> String {
    let full = std::fs::read_to_string(common::config("laplace_drop.toml")).unwrap();
    let head = &full[..full.find("[[region]]").expect("regions")];
    let tail = &full[full.find("[time]").expect("[time]")..];
    let mut head = head.replace(LAPLACE_FULL_MAX, LAPLACE_REDUCED_MAX);
    assert_eq!(head.matches(FULL_VISCOSITY).count(), 2, "two fluids");
    head = head.replace(FULL_VISCOSITY, REDUCED_VISCOSITY);
    let mut regions = String::new();
    for (cx, cy, r) in LAPLACE_REDUCED_DROPS {
        regions.push_str(&format!(
            "[[region]]\nfluid = \"oil\"\nshape = \"circle\"\ncenter = [{:e}, {:e}]\nradius = {:e}\n\n",
            cx * DX,
            cy * DX,
            r * DX
        ));
    }
    let tail = tail.replace(LAPLACE_FULL_END, LAPLACE_REDUCED_END);
    format!("{head}{regions}{tail}")
}

const DX: f64 = 1.0e-5;
const LAPLACE_FULL_MAX: &str = "max = [9.6e-4, 9.6e-4]";
const LAPLACE_REDUCED_MAX: &str = "max = [8.0e-4, 8.0e-4]";
const LAPLACE_FULL_END: &str = "end = 8.5e-3";
const LAPLACE_REDUCED_END: &str = "end = 4.267e-3";
const FULL_VISCOSITY: &str = "viscosity = 0.0346 ";
const REDUCED_VISCOSITY: &str = "viscosity = 0.01732";
/// Drop centres and radii in lattice spacings (centres off the lattice's symmetry points,
/// as in the full scene).
const LAPLACE_REDUCED_DROPS: [(f64, f64, f64); 4] = [
    (20.3, 20.15, 15.0),
    (60.1, 20.4, 12.5),
    (20.27, 60.61, 10.0),
    (59.8, 60.33, 8.0),
];

/// The reduced Laplace run, shared by the tests below (run once).
fn laplace() -> &'static Summary {
    static RUN: std::sync::OnceLock<Summary> = std::sync::OnceLock::new();
    RUN.get_or_init(|| {
        let text = reduced_laplace();
        assert!(text.contains(LAPLACE_REDUCED_MAX) && text.contains(LAPLACE_REDUCED_END));
        run_text("laplace_reduced", &text)
    })
}

#[test]
fn reduced_laplace_sigma_within_5_percent_and_linear_in_curvature() {
    let s = laplace();
    let sigma = 0.03;
    let drops = s
        .validation
        .iter()
        .filter(|v| v.name.starts_with("laplace: ΔP·R of the drop"))
        .count();
    assert_eq!(drops, 4, "four radii: {:#?}", s.validation);
    // σ from the slope of the mechanical pressure jump against 1/R, within 5 % of the
    // target after calibration, with R² > 0.99.
    let slope = entry(s, "laplace: σ = slope of the mechanical-pressure jump");
    assert!(
        (slope / sigma - 1.0).abs() < 0.05,
        "σ = {slope} N/m against {sigma}: {:#?}",
        s.validation
    );
    let r2 = entry(s, "laplace: R² of the mechanical");
    assert!(r2 > 0.99, "R² = {r2}");
}

#[test]
fn reduced_laplace_phases_stay_apart() {
    let s = laplace();
    assert_eq!(entry(s, "immiscibility: particles more than h"), 0.0);
    let width = entry(s, "immiscibility: interface thickness");
    assert!(width > 0.0 && width < 1.0, "interface {width} h thick");
}

#[test]
fn reduced_laplace_spurious_currents_do_not_grow() {
    let s = laplace();
    let growth = entry(s, "spurious currents: growth factor");
    let ca = entry(s, "spurious currents: max");
    assert!(
        growth <= 1.0 && ca < 1e-2,
        "spurious Ca = {ca} over the second half, growth factor {growth}"
    );
}

/// Issue 3's bound on the spurious currents, μ|v|max/σ < 1e-3 over the second half (3.8e-4
/// in this reduced scene, 1.2e-4 in configs/laplace_drop.toml; with the quintic kernel and
/// the default background pressure it was 1.8e-3 and 2.7e-3: docs/calibration.md § 11).
#[test]
fn reduced_laplace_spurious_currents_below_1e3() {
    let s = laplace();
    let ca = entry(s, "spurious currents: max");
    assert!(ca < 1e-3, "spurious Ca = {ca} over the second half");
}

/// The reduced scene with one fluid's viscosity divided by 100 (the other keeps Oh_h = 0.5
/// and the time step): μ_n/μ_w = 0.01 (the drops at Oh_h = 0.005) and 100 (the surrounding
/// fluid at Oh_h = 0.005). Issue 3: the drop test also passes at these ratios. At 100 the
/// run is twice as long (32 000 steps): the drops ring in the nearly inviscid surrounding
/// fluid, and over the standard 16 000 steps the largest μ|v|/σ of the second half is
/// 2.2e-3, still decaying (growth factor 0.26), as in the full scene (docs/validation.md).
fn reduced_laplace_at_ratio(ratio: f64) -> Summary {
    let text = reduced_laplace();
    let low = "viscosity = 0.0001732";
    // The first `viscosity` line is the wetting (surrounding) fluid's, the second the drops'.
    let (first, second) = text.split_at(text.rfind(REDUCED_VISCOSITY).expect("two fluids"));
    let text = if ratio < 1.0 {
        format!("{first}{}", second.replacen(REDUCED_VISCOSITY, low, 1))
    } else {
        format!("{}{second}", first.replacen(REDUCED_VISCOSITY, low, 1))
    };
    assert_eq!(text.matches(low).count(), 1);
    let text = if ratio > 1.0 {
        assert!(text.contains(LAPLACE_REDUCED_END));
        text.replace(LAPLACE_REDUCED_END, "end = 8.533e-3")
    } else {
        text
    };
    run_text(&format!("laplace_reduced_ratio_{ratio}"), &text)
}

#[test]
fn reduced_laplace_holds_at_viscosity_ratios_0_01_and_100() {
    for ratio in [0.01, 100.0] {
        let s = reduced_laplace_at_ratio(ratio);
        let slope = entry(&s, "laplace: σ = slope of the mechanical-pressure jump");
        let r2 = entry(&s, "laplace: R² of the mechanical");
        let ca = entry(&s, "spurious currents: max");
        let growth = entry(&s, "spurious currents: growth factor");
        let misplaced = entry(&s, "immiscibility: particles more than h");
        let width = entry(&s, "immiscibility: interface thickness");
        let what = format!(
            "μ_n/μ_w = {ratio}: σ = {slope} N/m, R² = {r2}, Ca = {ca}, growth {growth}, misplaced {misplaced}, width {width} h"
        );
        assert!((slope / 0.03 - 1.0).abs() < 0.05 && r2 > 0.99, "{what}");
        assert!(ca < 1e-3 && growth <= 1.0, "{what}");
        assert!(misplaced == 0.0 && width > 0.0 && width < 1.0, "{what}");
        eprintln!("{what}");
    }
}

#[test]
fn contact_angle_scene_reproduces_its_angle() {
    let loaded = pfsph::io::scene::load(&common::config("contact_angle.toml")).unwrap();
    let target = loaded.scene.interface.as_ref().unwrap().theta_deg;
    let out = common::out_dir("contact_angle_ci");
    let s = run_scene(&loaded, &common::quiet(&out)).expect("run succeeds");
    assert_eq!(s.status, RunStatus::Completed);
    let mean = entry(&s, "contact angle, mean of 2 drops");
    assert!(
        (mean - target).abs() <= 5.0,
        "θ = {mean}° against {target}°: {:#?}",
        s.validation
    );
    // The two pinned drops, started 15° below and above, end on either side of the target.
    let (a, b) = (
        entry(&s, "contact angle of drop 1"),
        entry(&s, "contact angle of drop 2"),
    );
    assert!(a < target && b > target, "drops at {a}° and {b}°");
    assert!(s.all_passed, "{:#?}", s.validation);
}

fn calibrate_refusal(sigma: f64, theta: f64) -> String {
    match pfsph::cli::commands::calibrate::calibrate(
        sigma, theta, 1e-5, 4.0, "quintic", false, false,
    ) {
        Ok(r) => panic!("σ = {sigma}, θ = {theta} accepted: {r:?}"),
        Err(e) => format!("{e:#}"),
    }
}

#[test]
fn calibrate_refuses_bad_input_naming_the_value() {
    for theta in [-0.5, 180.5, f64::NAN] {
        let m = calibrate_refusal(0.03, theta);
        assert!(
            m.contains(&format!("theta = {theta}°")) && m.contains("outside [0°, 180°]"),
            "{m}"
        );
    }
    for sigma in [0.0, -0.03] {
        let m = calibrate_refusal(sigma, 60.0);
        assert!(
            m.contains(&format!("sigma = {sigma} N/m")) && m.contains("finite and positive"),
            "{m}"
        );
    }
    // The end points of [0°, 180°] are valid.
    for theta in [0.0, 180.0] {
        assert!(
            pfsph::cli::commands::calibrate::calibrate(
                0.03, theta, 1e-5, 4.0, "quintic", false, false
            )
            .is_ok()
        );
    }
    // An unknown kernel is named, with the choices.
    let e =
        pfsph::cli::commands::calibrate::calibrate(0.03, 60.0, 1e-5, 4.0, "gaussian", false, false)
            .unwrap_err();
    assert_eq!(
        format!("{e:#}"),
        "--kernel \"gaussian\" is not a kernel: use one of quintic, wendland_c2, cubic_spline"
    );
}

#[test]
fn calibrate_applies_the_recorded_correction_of_its_own_kernel_only() {
    let cal = |k: &str| {
        pfsph::cli::commands::calibrate::calibrate(0.03, 60.0, 1e-5, 4.0, k, false, false).unwrap()
    };
    // The quintic has a recorded correction (f_σ = 1.1095): its strengths are those of
    // σ/f_σ. The Wendland C2 has none: the lattice-sum map, uncorrected.
    let (q, w) = (cal("quintic"), cal("wendland_c2"));
    assert_eq!(q.map, "corrected");
    assert_eq!(w.map, "analytical");
    assert!(
        (w.s_nn / q.s_nn - 1.1095).abs() < 0.02,
        "{} {}",
        w.s_nn,
        q.s_nn
    );
}

fn scene_refusal(text: &str) -> String {
    let file = Path::new("bad_calibration.toml");
    match pfsph::io::scene::parse(text, file) {
        Err(e) => e.to_string(),
        Ok(loaded) => match pfsph::cli::commands::check(&loaded) {
            Err(e) => format!("{e:#}"),
            Ok(_) => panic!("accepted:\n{text}"),
        },
    }
}

#[test]
fn scenes_refuse_bad_interface_input_naming_the_value() {
    // tests/fixtures/bad_scenes covers θ = 200° and σ = 0; here the other sides.
    let base = std::fs::read_to_string(common::config("contact_angle.toml")).unwrap();
    let theta = base.replace("theta_deg = 60.0", "theta_deg = -10.0");
    assert_ne!(theta, base);
    let m = scene_refusal(&theta);
    assert!(
        m.contains("interface.theta_deg") && m.contains("-10"),
        "{m}"
    );
    let sigma = base.replace("sigma = 0.03", "sigma = -0.03");
    assert_ne!(sigma, base);
    let m = scene_refusal(&sigma);
    assert!(m.contains("interface.sigma") && m.contains("-0.03"), "{m}");
    // `calibration = "measured"` with a kernel that has no recorded correction.
    let wendland = base
        .replacen(
            "h_over_dx = 4.0\n",
            "h_over_dx = 4.0\nkernel = \"wendland_c2\"\n",
            1,
        )
        .replacen(
            "[interface]\n",
            "[interface]\ncalibration = \"measured\"\n",
            1,
        );
    assert_eq!(wendland.matches("wendland_c2").count(), 1);
    assert_eq!(wendland.matches("calibration = \"measured\"").count(), 1);
    let m = scene_refusal(&wendland);
    assert!(
        m.contains("interface.calibration")
            && m.contains("no measured correction is recorded for 2D at h/Δx = 4, κ = 0.5 with the wendland_c2 kernel"),
        "{m}"
    );
}

/// The calibrated pair table of scene text `t` (2D, with a solid), written to and loaded
/// from its own output folder `tag`.
fn pair_table_of(t: &str, tag: &str) -> pfsph::cli::interface::PairTable {
    let dir = common::out_dir(tag);
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("scene.toml");
    std::fs::write(&path, t).unwrap();
    let loaded = pfsph::io::scene::load(&path).expect("scene loads");
    let dx = loaded.scene.resolution.dx;
    pfsph::cli::interface::pair_table(
        loaded.scene.interface.as_ref().unwrap(),
        &loaded.scene,
        &path,
        dx,
        2,
        true,
    )
    .expect("calibrates")
}

/// `interface.kappa` sets the free-parameter convention s_nw = κ s_nn = κ s_ww with σ kept:
/// σ = 2Λ s (1 − κ), so s_nn scales as 1/(1 − κ) (pfsph-calibrate's analytical map), and a
/// κ other than the default uses no recorded correction (the correction was measured at 0.5).
#[test]
fn interface_kappa_sets_the_convention_and_keeps_sigma() {
    let text = std::fs::read_to_string(common::config("contact_angle.toml")).unwrap();
    let table = |kappa: Option<f64>| {
        let t = match kappa {
            Some(k) => text.replacen("[interface]\n", &format!("[interface]\nkappa = {k}\n"), 1),
            None => text.clone(),
        };
        pair_table_of(&t, &format!("kappa_{kappa:?}"))
    };
    let lattice = table(Some(0.5 - 1e-12)); // default κ, but without the recorded correction
    for k in [0.0, -1.0, -3.0] {
        let t = table(Some(k));
        assert!(t.note.contains("no measured correction"), "{}", t.note);
        let (s_ww, s_nn, s_nw) = (t.table[0][0], t.table[1][1], t.table[0][1]);
        assert!(
            (s_ww - s_nn).abs() <= 1e-15 * s_ww.abs(),
            "s_ww {s_ww} s_nn {s_nn}"
        );
        assert!(
            (s_nw / s_nn - k).abs() < 1e-12,
            "κ {k}: s_nw/s_nn = {}",
            s_nw / s_nn
        );
        // Same σ: s (1 − κ) is the same as at κ = 0.5.
        let s_ref = lattice.table[0][0] * (1.0 - (0.5 - 1e-12));
        assert!(
            (s_nn * (1.0 - k) / s_ref - 1.0).abs() < 1e-9,
            "κ {k}: s (1 − κ) = {} against {s_ref}",
            s_nn * (1.0 - k)
        );
        assert_eq!(t.sigma, lattice.sigma);
    }
    let default = table(None);
    assert!(
        default.note.contains("with the measured correction"),
        "{}",
        default.note
    );
}

/// `interface.repulsive_core` is given in units of σ/Λ: at κ = 0 on the lattice-sum map the
/// like-phase strength is s = σ/(2Λ), so a core of 0.9 is 1.8 s; the pair table itself is
/// the one without a core (the core is a separate, phase-blind term), and the note says so.
#[test]
fn interface_repulsive_core_is_in_sigma_over_lambda_and_leaves_the_table() {
    let text = std::fs::read_to_string(common::config("contact_angle.toml")).unwrap();
    let table = |extra: &str, tag: &str| {
        let t = text.replacen(
            "[interface]\n",
            &format!("[interface]\nkappa = 0.0\n{extra}"),
            1,
        );
        pair_table_of(&t, &format!("core_{tag}"))
    };
    let plain = table("", "none");
    let cored = table("repulsive_core = 0.9\n", "0.9");
    assert_eq!(plain.core, 0.0);
    assert_eq!(plain.table, cored.table);
    let s = plain.table[0][0];
    assert!(
        (cored.core / s - 1.8).abs() < 1e-12,
        "core/s = {}",
        cored.core / s
    );
    assert!(
        cored.note.contains("phase-blind repulsive core") && cored.note.contains("0.9 σ/Λ"),
        "{}",
        cored.note
    );
    assert!(
        cored.note.contains("like-phase s = 0.5000 σ/Λ"),
        "{}",
        cored.note
    );
}
