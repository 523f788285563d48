//! The analytical single-phase flows of issue 2, run through the same library call as
//! `pfsph run`: body-force Poiseuille and impulsively started Couette flow, against the
//! series solutions of Morris, Fox & Zhu (1997).

mod common;

use pfsph::cli::{RunStatus, run_scene};

fn run(config: &str) -> pfsph::cli::Summary {
    let loaded = pfsph::io::scene::load(&common::config(config)).expect("scene loads");
    let out = common::out_dir(config);
    let summary = run_scene(&loaded, &common::quiet(&out)).expect("run succeeds");
    // The files users open exist.
    for f in [
        "summary.json",
        "final.csv",
        "series.csv",
        "snapshots.h5",
        "snapshots.xmf",
        "scene.toml",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    for key in [
        "scene",
        "particles",
        "steps",
        "wall_seconds",
        "particle_steps_per_second",
        "threads",
        "validation",
    ] {
        assert!(json.get(key).is_some(), "summary.json lacks `{key}`");
    }
    for v in json["validation"].as_array().unwrap() {
        for key in ["name", "value", "reference", "tolerance", "passed"] {
            assert!(v.get(key).is_some(), "validation entry lacks `{key}`");
        }
    }
    let csv = std::fs::read_to_string(out.join("final.csv")).unwrap();
    assert!(csv.starts_with("x,y,vx,vy,rho,p,phase,kind"));
    assert_eq!(csv.lines().count(), 1 + summary.particles.total());
    summary
}

fn error_of(s: &pfsph::cli::Summary, prefix: &str) -> f64 {
    s.validation
        .iter()
        .find(|v| v.name.contains(prefix))
        .unwrap_or_else(|| panic!("no check named {prefix}"))
        .value
}

#[test]
fn poiseuille_matches_series_and_parabola() {
    let s = run("poiseuille.toml");
    assert_eq!(s.status, RunStatus::Completed);
    assert_eq!(s.validation.len(), 5);
    assert!(s.all_passed, "{:#?}", s.validation);
    // Issue 2: steady relative L2 below 1 %, start-up within 2 % at three times.
    assert!(error_of(&s, "steady: relative L2") < 0.01);
    assert!(error_of(&s, "t = 0.0225") < 0.02);
    assert!(error_of(&s, "t = 0.0450") < 0.02);
    assert!(error_of(&s, "t = 0.1125") < 0.02);
    // 20 particles across the channel.
    assert_eq!(s.particles.fluid, 12 * 20);
}

#[test]
fn couette_matches_series_and_linear_profile() {
    let s = run("couette.toml");
    assert_eq!(s.status, RunStatus::Completed);
    assert!(s.all_passed, "{:#?}", s.validation);
    assert!(error_of(&s, "steady") < 0.01);
}
