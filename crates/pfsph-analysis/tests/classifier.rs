//! The regime classifier on seeded baselines: 30 patterns per class on micromodel masks
//! (square lattices of circular grains, 4 × 8 grains, spacing 20–30 cells, throats 3–10
//! cells; the geometry cycles with the seed). Each class must be recognised in at least
//! 90 % of its patterns. The full sweep of geometries is the `confusion` example
//! (`docs/analysis.md`).
//!
//! `cargo test --release -p pfsph-analysis --test classifier -- --nocapture` prints the
//! confusion matrix.

use pfsph_analysis::baselines::{BaselineModel, BaselineOptions, run_baseline};
use pfsph_analysis::synthetic::GrainLattice;
use pfsph_analysis::{AnalysisOptions, Regime, analyze};

const GEOMETRIES: [(usize, usize, f64, f64); 5] = [
    (4, 8, 20.0, 15.0),
    (4, 8, 20.0, 17.0),
    (4, 8, 24.0, 14.0),
    (4, 8, 24.0, 20.0),
    (4, 8, 30.0, 25.0),
];

#[test]
fn confusion_matrix_on_thirty_baselines_per_class() {
    let masks: Vec<_> = GEOMETRIES
        .iter()
        .map(|&(r, c, s, d)| GrainLattice::regular(r, c, s, d).mask().unwrap())
        .collect();
    let classes = [
        (BaselineModel::Dla, Regime::ViscousFingering),
        (BaselineModel::Ipt, Regime::CapillaryFingering),
        (BaselineModel::Compact, Regime::Stable),
    ];
    let order = [
        Regime::ViscousFingering,
        Regime::CapillaryFingering,
        Regime::Stable,
        Regime::Crossover,
    ];
    let mut matrix = [[0usize; 4]; 3];
    for (ci, &(model, _)) in classes.iter().enumerate() {
        for seed in 0..30u64 {
            let mask = &masks[seed as usize % masks.len()];
            let p = run_baseline(model, mask, seed, &BaselineOptions::default()).unwrap();
            assert!(p.breakthrough);
            let r = analyze(&p.grid, &AnalysisOptions::default()).unwrap();
            let k = order.iter().position(|&x| x == r.regime).unwrap();
            matrix[ci][k] += 1;
        }
    }
    println!("| baseline | viscous_fingering | capillary_fingering | stable | crossover |");
    println!("|---|---|---|---|---|");
    for (ci, &(model, _)) in classes.iter().enumerate() {
        let m = matrix[ci];
        println!("| {model} | {} | {} | {} | {} |", m[0], m[1], m[2], m[3]);
    }
    for (ci, &(model, want)) in classes.iter().enumerate() {
        let k = order.iter().position(|&x| x == want).unwrap();
        assert!(
            matrix[ci][k] >= 27,
            "{model}: {} of 30 classified {}: {:?}",
            matrix[ci][k],
            want.as_str(),
            matrix[ci]
        );
    }
    // A fingering baseline is never given the other fingering class.
    assert_eq!(matrix[0][1], 0, "DLA called capillary fingering");
    assert_eq!(matrix[1][0], 0, "IPT called viscous fingering");
}

/// The stable front of a 2D model: every pore body and channel invaded, the wetting fluid
/// left only in the throats between the grains of each row (the lines through the grain
/// centres cross the pore space only there). Classified stable, with the front measured
/// on the invaded zone; the invader alone fills less than the first branch's 0.80.
#[test]
fn a_flat_front_with_throat_pockets_is_stable() {
    use pfsph_analysis::{Cell, FlowDirection, LabelledGrid};
    let (rows, cols, spacing, diameter) = (4, 8, 24.0, 20.0);
    let mask = GrainLattice::regular(rows, cols, spacing, diameter)
        .mask()
        .unwrap();
    let (nx, ny) = (mask.nx(), mask.ny());
    let mut cells = vec![Cell::Invading; nx * ny];
    for j in 0..ny {
        let y = j as f64 + 0.5;
        // Distance to the nearest row of grain centres, (r + ½)·spacing.
        let r = ((y / spacing - 0.5).round()).clamp(0.0, rows as f64 - 1.0);
        let in_throat_band = (y - (r + 0.5) * spacing).abs() < 0.35 * diameter;
        for i in 0..nx {
            let k = j * nx + i;
            cells[k] = if mask.solid()[k] {
                Cell::Solid
            } else if in_throat_band {
                Cell::Defending
            } else {
                Cell::Invading
            };
        }
    }
    let g = LabelledGrid::from_cells(nx, ny, cells, [0.0, 0.0], 1.0, FlowDirection::PlusX).unwrap();
    let r = analyze(&g, &AnalysisOptions::default()).unwrap();
    let f = &r.classification.features;
    println!(
        "S = {:.3}, Z = {:.3}, w = {:.3}, trapped clusters {}",
        f.swept_saturation,
        f.invaded_zone_saturation,
        f.relative_front_width,
        r.trapping.trapped_clusters
    );
    assert!(r.breakthrough);
    assert!(f.swept_saturation < 0.80, "{f:?}");
    assert!(f.invaded_zone_saturation > 0.9, "{f:?}");
    assert!(f.relative_front_width < 0.15, "{f:?}");
    assert_eq!(r.regime, Regime::Stable, "{}", r.classification.rule);
    assert!(
        r.trapping.trapped_clusters >= rows * (cols - 1),
        "{:?}",
        r.trapping
    );
}
