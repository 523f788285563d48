//! The short tier of the stability suite (issue 10) inside `cargo test`: every case of
//! `tests/fixtures/stress/cases.json` marked `"tier": "quick"` is run through the `pfsph`
//! binary and judged by `support/stress.rs`, the same judge `cargo xtask stress` uses. A case
//! must run stably (mass, momentum and energy as the physics says, no particle in a wall) or,
//! where the manifest allows it, stop with a clean diagnostic and the last good state saved.
//! A case with a `known_issue` must still show it (so a fix is noticed and the manifest
//! updated). The full suite, sweeps and 1e5-step runs: `cargo xtask stress`.

#[path = "support/stress.rs"]
mod stress;

use std::path::{Path, PathBuf};
use stress::{Case, Tier};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn quick_cases() -> Vec<Case> {
    let fixtures = stress::fixtures_dir(&root());
    stress::load_cases(&fixtures)
        .unwrap()
        .into_iter()
        .filter(|c| c.tier == Tier::Quick)
        .collect()
}

fn run(name: &str) {
    let fixtures = stress::fixtures_dir(&root());
    let case = quick_cases()
        .into_iter()
        .find(|c| c.name == name)
        .unwrap_or_else(|| panic!("no quick case {name:?} in cases.json"));
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("stability-quick")
        .join(stress::sanitize(name));
    let bin = Path::new(env!("CARGO_BIN_EXE_pfsph"));
    let o = stress::run_case(bin, &fixtures, &case, &dir).unwrap();
    eprintln!(
        "{name}: {} steps, Δt set by {}, {:.1} s: {}",
        o.steps, o.binding, o.wall, o.verdict
    );
    for (what, ok) in &o.checks {
        eprintln!("  {} {what}", if *ok { "ok  " } else { "FAIL" });
    }
    match &case.known_issue {
        None => assert!(o.accepted, "{name}: {}", o.verdict),
        Some(issue) => assert!(
            !o.accepted && o.status == "completed",
            "{name}: the known issue ({issue}) no longer shows ({}): update cases.json",
            o.verdict
        ),
    }
}

/// One test per quick case, so that a failure names its case.
macro_rules! quick {
    ($($test:ident => $name:literal,)*) => {
        $(
            #[test]
            fn $test() {
                run($name);
            }
        )*

        #[test]
        fn every_quick_case_of_the_manifest_has_a_test() {
            let mut listed = vec![$($name),*];
            listed.sort_unstable();
            let mut manifest: Vec<String> = quick_cases().into_iter().map(|c| c.name).collect();
            manifest.sort_unstable();
            assert_eq!(manifest, listed);
        }
    };
}

quick! {
    viscosity_ratio_1e_minus_3 => "M=1e-3",
    viscosity_ratio_1e3 => "M=1e3",
    capillary_number_1e_minus_5 => "Ca=1e-5",
    capillary_number_1 => "Ca=1",
    density_ratio_1000 => "rho 1000 equal mu",
    contact_angle_0 => "theta=0",
    contact_angle_180 => "theta=180",
    time_step_factors_doubled => "dt x2 drop",
    force_limited_drop_stopped_by_the_energy_guard => "force-limited drop x0.5",
    periodic_seams => "seams",
    particles_on_cell_edges => "cell edges h=3.5dx",
    poiseuille_to_steady_state => "poiseuille",
}

#[test]
fn every_corner_of_the_issue_has_a_quick_case() {
    let cases = quick_cases();
    for group in [
        "viscosity ratio",
        "capillary number",
        "density ratio",
        "contact angle",
        "time-step factors",
        "edges and seams",
        "long runs",
    ] {
        assert!(
            cases.iter().any(|c| c.group == group),
            "no quick case in group {group:?}"
        );
    }
}

#[test]
fn the_judge_rejects_broken_runs() {
    // A run that breaks a guard is not acceptable for a case that must be stable, and a
    // completed run whose physics is off fails its check: the suite can fail.
    let fixtures = stress::fixtures_dir(&root());
    let all = stress::load_cases(&fixtures).unwrap();
    let mut case = all.iter().find(|c| c.name == "seams").unwrap().clone();
    let bin = Path::new(env!("CARGO_BIN_EXE_pfsph"));
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("stability-quick/judge");
    // The rigid block's acceleration is g: judge it against a g 1 % off.
    case.params.insert("STEPS".into(), "200".into());
    let good = stress::run_case(bin, &fixtures, &case, &dir).unwrap();
    assert!(good.accepted, "{}", good.verdict);
    let mut wrong = case.clone();
    let g: f64 = stress::param(&case, "G").unwrap();
    wrong.params.insert("G".into(), format!("{:?}", g * 1.01));
    let judged = stress::judge(&wrong, &dir.join("run"), good.exit, "", good.wall).unwrap();
    assert!(!judged.accepted, "{}", judged.verdict);
    // The analytical start-up solution tends to the steady Poiseuille energy.
    let (g, rho, nu, w, l): (f64, f64, f64, f64, f64) = (1.0, 1000.0, 1e-6, 1e-3, 6e-4);
    let steady = 0.5 * rho * l * (g / (2.0 * nu)).powi(2) * w.powi(5) / 30.0;
    let late = stress::poiseuille_startup_ke(g, rho, nu, w, l, 10.0 * w * w / nu);
    assert!((late / steady - 1.0).abs() < 1e-3, "{late} vs {steady}");
    assert!(stress::poiseuille_startup_ke(g, rho, nu, w, l, 0.0) < 1e-6 * steady);
}

/// The pinned-flow known issue is announced before the run: every channel case of the
/// manifest that carries it gets the set-up warning (`pfsph check`, the start of `pfsph run`,
/// summary.json setup.notes), and the channel cases that flow (Ca = 1) do not.
#[test]
fn pinned_flow_cases_are_warned_before_the_run() {
    let fixtures = stress::fixtures_dir(&root());
    let cases = stress::load_cases(&fixtures).unwrap();
    let mut warned = 0;
    let mut quiet = 0;
    for c in cases.iter().filter(|c| c.base == "channel.toml") {
        let text = stress::scene_text(&fixtures, c).unwrap();
        let file = fixtures.join(format!("{}.toml", stress::sanitize(&c.name)));
        let loaded = pfsph_io::scene::parse(&text, &file).unwrap();
        let setup = pfsph_cli::setup::setup::<2>(&loaded).unwrap();
        let warning = setup
            .info
            .notes
            .iter()
            .find(|n| n.starts_with("warning: pinned flow expected"));
        let pinned = c
            .known_issue
            .as_deref()
            .is_some_and(|k| k.starts_with("pinned flow"));
        if pinned {
            assert!(warning.is_some(), "{}: no pinned-flow warning", c.name);
            warned += 1;
        } else if c.name == "Ca=1" {
            assert!(warning.is_none(), "{}: warned: {warning:?}", c.name);
            quiet += 1;
        }
    }
    assert!(
        warned >= 5 && quiet == 1,
        "warned {warned}, unwarned Ca=1 {quiet}"
    );
}
