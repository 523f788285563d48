//! `pfsph analyze <run-dir | image.png> [--json]`: the displacement observables of a pattern
//! (saturation, fractal dimension with its estimator and range, trapped fraction, front
//! width, fingers, regime) from a run's final particles or from a photograph of a micromodel.

use anyhow::{Context, Result, bail};
use pfsph_analysis::raster::{
    Colour, ImageOptions, Kind as AKind, ParticleData, Phase as APhase, RasterOptions,
    rasterise_particles, read_png,
};
use pfsph_analysis::{AnalysisOptions, AnalysisReport, FlowDirection, LabelledGrid, analyze};
use std::path::Path;

/// Options of `pfsph analyze`.
#[derive(Debug, Clone)]
pub struct AnalyzeOptions {
    /// Phase index of the invading fluid in a run (default 1, the second fluid).
    pub invading_phase: u8,
    /// For images: colour of the invading phase, e.g. "#0000ff" or "blue".
    pub invading_colour: String,
    /// For images: colour of the solid ("none" for no solid).
    pub solid_colour: String,
    /// For images: pixel size (m).
    pub pixel_size: f64,
    /// Flow direction: +x, -x, +y, -y.
    pub flow: String,
}

impl Default for AnalyzeOptions {
    fn default() -> Self {
        Self {
            invading_phase: 1,
            invading_colour: "blue".into(),
            solid_colour: "black".into(),
            pixel_size: 1.0,
            flow: "+x".into(),
        }
    }
}

/// The labelled grid of a run's final state: fluid particles of `invading_phase` invade,
/// the other fluid particles defend, solids are solid; buffer particles are left out. The
/// cell is the run's Δx.
pub fn grid_of_run(dir: &Path, invading_phase: u8, flow: FlowDirection) -> Result<LabelledGrid> {
    let csv_path = dir.join("final.csv");
    let text = std::fs::read_to_string(&csv_path)
        .with_context(|| format!("reading {}", csv_path.display()))?;
    let summary: serde_json::Value = std::fs::read_to_string(dir.join("summary.json"))
        .ok()
        .and_then(|t| serde_json::from_str(&t).ok())
        .unwrap_or(serde_json::Value::Null);
    let dx = summary["setup"]["dx"].as_f64();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name);
    let (Some(ix), Some(iy), Some(iph), Some(ik)) = (col("x"), col("y"), col("phase"), col("kind"))
    else {
        bail!(
            "{}: expected the columns x, y, phase and kind",
            csv_path.display()
        );
    };
    let (mut pos, mut phase, mut kind) = (Vec::new(), Vec::new(), Vec::new());
    for (n, line) in lines.enumerate() {
        let f: Vec<&str> = line.split(',').collect();
        let num = |k: usize| -> Result<f64> {
            f.get(k)
                .and_then(|v| v.parse::<f64>().ok())
                .with_context(|| {
                    format!(
                        "{}: line {}: bad number in column {k}",
                        csv_path.display(),
                        n + 2
                    )
                })
        };
        let k = num(ik)? as u8;
        if k == 2 {
            continue;
        }
        pos.push([num(ix)?, num(iy)?]);
        phase.push(if num(iph)? as u8 == invading_phase {
            APhase::Invading
        } else {
            APhase::Defending
        });
        kind.push(if k == 1 { AKind::Solid } else { AKind::Fluid });
    }
    let data = ParticleData::new(&pos, &phase, &kind)?;
    let opts = RasterOptions {
        cell_size: dx,
        flow,
        ..RasterOptions::default()
    };
    Ok(rasterise_particles(&data, &opts)?)
}

/// Analyse a run directory or an image.
pub fn analyze_path(path: &Path, opts: &AnalyzeOptions) -> Result<AnalysisReport> {
    let flow: FlowDirection = opts
        .flow
        .parse()
        .with_context(|| format!("--flow {}", opts.flow))?;
    let grid = if path.is_dir() {
        grid_of_run(path, opts.invading_phase, flow)?
    } else {
        let invading: Colour = opts
            .invading_colour
            .parse()
            .with_context(|| format!("--invading-colour {}", opts.invading_colour))?;
        let solid = if opts.solid_colour == "none" {
            None
        } else {
            Some(
                opts.solid_colour
                    .parse::<Colour>()
                    .with_context(|| format!("--solid-colour {}", opts.solid_colour))?,
            )
        };
        let io = ImageOptions {
            invading,
            solid,
            flow,
            pixel_size: opts.pixel_size,
            ..ImageOptions::default()
        };
        read_png(path, &io)?
    };
    Ok(analyze(&grid, &AnalysisOptions::default())?)
}

/// Human-readable summary of an analysis.
pub fn render(r: &AnalysisReport) -> String {
    let mut s = String::new();
    s.push_str(&format!(
        "saturation        {:.4} (swept zone {:.4})\n",
        r.saturation, r.swept_saturation
    ));
    s.push_str(&format!("breakthrough      {}\n", r.breakthrough));
    match (
        r.fractal_dimension,
        &r.fractal_fit_range,
        &r.fractal_estimator,
    ) {
        (Some(d), Some(range), Some(est)) => s.push_str(&format!(
            "fractal dimension {d:.3} ± {:.3} ({est:?}, fitted over {:.3e}–{:.3e} m)\n",
            r.fractal_std_error.unwrap_or(f64::NAN),
            range[0],
            range[1]
        )),
        _ => s.push_str("fractal dimension too small a pattern for a fit\n"),
    }
    s.push_str(&format!(
        "trapped fraction  {:.4} of the pore area\n",
        r.trapped_fraction
    ));
    s.push_str(&format!("front width       {:.4e} m\n", r.front_width));
    s.push_str(&format!("fingers           {}\n", r.fingers));
    if let (Some(fill), Some(t)) = (r.films.fill, r.films.thickness) {
        s.push_str(&format!(
            "wetting films     fill {fill:.3} near the invader, thickness {t:.3e} m (first layer at least half invading)\n"
        ));
    }
    s.push_str(&format!("regime            {:?}\n", r.regime));
    s
}
