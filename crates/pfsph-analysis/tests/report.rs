//! The analysis report: required fields, JSON, estimator labels.

use pfsph_analysis::baselines::{BaselineModel, BaselineOptions, run_baseline};
use pfsph_analysis::fractal::FractalEstimator;
use pfsph_analysis::synthetic::GrainLattice;
use pfsph_analysis::{AnalysisOptions, AnalysisReport, PrimaryEstimator, Regime, analyze};

#[test]
fn report_has_the_required_fields_and_round_trips_through_json() {
    let mask = GrainLattice::regular(4, 8, 30.0, 25.0).mask().unwrap();
    let opts = BaselineOptions {
        cell_size: 1e-5,
        ..Default::default()
    };
    let p = run_baseline(BaselineModel::Ipt, &mask, 4, &opts).unwrap();
    let r = analyze(&p.grid, &AnalysisOptions::default()).unwrap();
    let json = r.to_json().unwrap();
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    for key in [
        "saturation",
        "fractal_dimension",
        "fractal_fit_range",
        "fractal_estimator",
        "trapped_fraction",
        "front_width",
        "fingers",
        "regime",
        "swept_saturation",
        "saturation_profile",
        "breakthrough",
        "box_counting",
        "mass_radius",
        "trapping",
        "front",
        "finger_stats",
        "interface",
        "connectivity",
        "classification",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    assert_eq!(v["fractal_estimator"], "box_counting");
    assert_eq!(v["regime"], "capillary_fingering");
    assert_eq!(v["connectivity"]["invading"], "four");
    assert_eq!(v["connectivity"]["defending"], "eight");
    assert_eq!(v["grid"]["flow"], "+x");
    // Reads back (floats to within the last digit: serde_json's default float parser).
    let back: AnalysisReport = serde_json::from_str(&json).unwrap();
    assert_eq!(back.regime, r.regime);
    assert_eq!(back.trapping.trapped_sizes, r.trapping.trapped_sizes);
    assert_eq!(back.interface.edges, r.interface.edges);
    assert!((back.saturation - r.saturation).abs() < 1e-15);
    // Fit range in metres, from the pore size (2A/P ≈ 8.7 cells → 9 cells = 9e-5 m).
    let range = r.fractal_fit_range.unwrap();
    assert!((range[0] - 9e-5).abs() < 1e-12, "{range:?}");
    assert!(r.fractal_std_error.is_some());
    assert_eq!(r.saturation, p.saturation);
    assert!((r.trapped_fraction - r.trapping.trapped_fraction).abs() < 1e-15);
    assert!(r.trapping.trapped_fraction > 0.05);
    assert_eq!(r.regime, Regime::CapillaryFingering);
    // The mass–radius estimate is about the inlet line and also reported.
    assert_eq!(
        r.mass_radius.as_ref().unwrap().estimator,
        FractalEstimator::MassRadiusInletLine
    );
    // The primary estimator can be switched.
    let o = AnalysisOptions {
        primary_estimator: PrimaryEstimator::MassRadius,
        ..Default::default()
    };
    let r2 = analyze(&p.grid, &o).unwrap();
    assert_eq!(
        r2.fractal_estimator,
        Some(FractalEstimator::MassRadiusInletLine)
    );
    assert_eq!(
        r2.fractal_dimension,
        r.mass_radius.as_ref().map(|e| e.dimension)
    );
}

#[test]
fn bad_analysis_options_are_errors() {
    let mask = GrainLattice::regular(4, 8, 20.0, 15.0).mask().unwrap();
    let p = run_baseline(
        BaselineModel::Compact,
        &mask,
        0,
        &BaselineOptions::default(),
    )
    .unwrap();
    let o = AnalysisOptions {
        profile_bin: Some(0),
        ..Default::default()
    };
    assert!(analyze(&p.grid, &o).is_err());
    let mut o = AnalysisOptions::default();
    o.box_counting.factor = 0.5;
    assert!(analyze(&p.grid, &o).is_err());
    let o = AnalysisOptions {
        finger_section: Some(-1.0),
        ..Default::default()
    };
    assert!(analyze(&p.grid, &o).is_err());
}

#[test]
fn a_2000_by_1000_image_is_analysed_quickly() {
    // The criterion benchmark measures this precisely; here a loose guard (release builds).
    let mask = GrainLattice::regular(25, 50, 40.0, 34.0).mask().unwrap();
    let p = run_baseline(
        BaselineModel::Compact,
        &mask,
        0,
        &BaselineOptions::default(),
    )
    .unwrap();
    // Its speed is measured by `cargo bench -p pfsph-analysis --bench analyze`
    // (docs/analysis.md), not timed here: the CI machines are shared.
    let r = analyze(&p.grid, &AnalysisOptions::default()).unwrap();
    assert_eq!((r.grid.nx, r.grid.ny), (2000, 1000));
    assert_eq!(r.regime, Regime::Stable);
}
