//! Confusion matrix of the regime classifier on seeded baselines over the micromodel
//! geometries of the sweep (square lattices of circular grains, 4–8 rows × 8–16 columns,
//! spacing 20–40 cells, throats 3–10 cells).
//!
//! `cargo run --release -p pfsph-analysis --example confusion [-- SEEDS]` (default 30
//! seeds per class and geometry); prints markdown tables recorded in `docs/analysis.md`.

use std::collections::BTreeMap;
use std::time::Instant;

use pfsph_analysis::baselines::{BaselineModel, BaselineOptions, run_baseline};
use pfsph_analysis::synthetic::GrainLattice;
use pfsph_analysis::{AnalysisOptions, Regime, analyze};

const GEOMETRIES: [(usize, usize, f64, f64); 15] = [
    (4, 8, 20.0, 15.0),
    (4, 8, 20.0, 17.0),
    (4, 8, 24.0, 14.0),
    (4, 8, 24.0, 20.0),
    (4, 8, 30.0, 25.0),
    (4, 8, 40.0, 30.0),
    (5, 10, 30.0, 26.0),
    (6, 12, 24.0, 16.0),
    (6, 12, 30.0, 25.0),
    (6, 12, 36.0, 33.0),
    (6, 12, 40.0, 32.0),
    (4, 16, 30.0, 24.0),
    (8, 8, 30.0, 25.0),
    (8, 16, 20.0, 16.0),
    (8, 16, 40.0, 34.0),
];

const REGIMES: [Regime; 4] = [
    Regime::ViscousFingering,
    Regime::CapillaryFingering,
    Regime::Stable,
    Regime::Crossover,
];

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let seeds: u64 = match std::env::args().nth(1) {
        Some(s) => s.parse()?,
        None => 30,
    };
    let models = [
        BaselineModel::Dla,
        BaselineModel::Ipt,
        BaselineModel::Compact,
    ];
    let mut total: BTreeMap<(usize, usize), usize> = BTreeMap::new();
    // Feature ranges per model: [min, max] of S, S_zone, w, f, c, T, D.
    let mut ranges = vec![[[f64::INFINITY, f64::NEG_INFINITY]; 7]; 3];
    println!(
        "| geometry (rows × cols, spacing, grain) | cells | model | viscous | capillary | stable | crossover | s/pattern |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    for &(rows, cols, spacing, diameter) in &GEOMETRIES {
        let mask = GrainLattice::regular(rows, cols, spacing, diameter).mask()?;
        for (mi, &model) in models.iter().enumerate() {
            let mut row = [0usize; 4];
            let t = Instant::now();
            for seed in 0..seeds {
                let p = run_baseline(model, &mask, seed, &BaselineOptions::default())?;
                let r = analyze(&p.grid, &AnalysisOptions::default())?;
                let k = REGIMES.iter().position(|&x| x == r.regime).unwrap_or(3);
                row[k] += 1;
                *total.entry((mi, k)).or_default() += 1;
                let f = &r.classification.features;
                let vals = [
                    Some(f.swept_saturation),
                    Some(f.invaded_zone_saturation),
                    Some(f.relative_front_width),
                    f.defending_contact_fraction,
                    f.wall_contact_ratio,
                    Some(f.trapped_fraction),
                    f.box_dimension,
                ];
                for (j, v) in vals.iter().enumerate() {
                    if let Some(v) = v {
                        ranges[mi][j][0] = ranges[mi][j][0].min(*v);
                        ranges[mi][j][1] = ranges[mi][j][1].max(*v);
                    }
                }
            }
            println!(
                "| {rows} × {cols}, {spacing}, {diameter} | {} × {} | {model} | {} | {} | {} | {} | {:.3} |",
                mask.nx(),
                mask.ny(),
                row[0],
                row[1],
                row[2],
                row[3],
                t.elapsed().as_secs_f64() / seeds as f64
            );
        }
    }
    println!(
        "\nAll geometries ({} patterns per model):\n",
        seeds as usize * GEOMETRIES.len()
    );
    println!("| model | viscous_fingering | capillary_fingering | stable | crossover | correct |");
    println!("|---|---|---|---|---|---|");
    for (mi, model) in models.iter().enumerate() {
        let c: Vec<usize> = (0..4).map(|k| *total.get(&(mi, k)).unwrap_or(&0)).collect();
        let n: usize = c.iter().sum();
        println!(
            "| {model} | {} | {} | {} | {} | {:.1} % |",
            c[0],
            c[1],
            c[2],
            c[3],
            100.0 * c[mi] as f64 / n as f64
        );
    }
    println!("\nFeature ranges (min–max over all patterns):\n");
    println!(
        "| model | swept S | invaded zone S | w/leading | defending contact | wall contact | trapped | D (box) |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    for (mi, model) in models.iter().enumerate() {
        let cells: Vec<String> = ranges[mi]
            .iter()
            .map(|[a, b]| format!("{a:.3}–{b:.3}"))
            .collect();
        println!("| {model} | {} |", cells.join(" | "));
    }
    Ok(())
}
