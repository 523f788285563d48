//! `pfsph baseline --model dla|ipt|compact <scene.toml>`: a statistical displacement pattern
//! (diffusion-limited aggregation, invasion percolation with trapping, compact growth) on the
//! scene's porous medium, rasterised at the scene's Δx over the porous region (the manifolds
//! left out, as in a drainage run's analysis), stopped at breakthrough, analysed.
//!
//! `--noise η` (IPT only) sets the relative spread of IPT's pore radii (default 0.3, see
//! `pfsph_analysis::baselines::ipt`). With η = 0 the thresholds are the medium's own
//! Young–Laplace entry pressures, p ∝ 1/ℓ with ℓ the local thickness, and the seed no
//! longer matters: the invasion is the quasi-static (Ca → 0) drainage of this one pore
//! space, the limit a simulated drainage of the same medium approaches as Ca falls
//! (Lenormand, Touboul & Zarcone 1988).

use anyhow::{Context, Result, bail};
use pfsph_analysis::baselines::{
    BaselineModel, BaselineOptions, BaselinePattern, SolidMask, run_baseline,
};
use pfsph_analysis::{AnalysisOptions, AnalysisReport, analyze};
use pfsph_io::scene::LoadedScene;

/// Run a baseline on the scene's medium; returns the pattern and its analysis.
/// `ipt_noise`: IPT's relative spread η of the pore radii (`None`: the default, 0.3);
/// an error for the other models.
pub fn baseline(
    loaded: &LoadedScene,
    model: &str,
    seed: u64,
    ipt_noise: Option<f64>,
) -> Result<(BaselinePattern, AnalysisReport)> {
    let model: BaselineModel = model.parse()?;
    if let Some(eta) = ipt_noise {
        if model != BaselineModel::Ipt {
            bail!(
                "--noise: applies to --model ipt only (the spread of its pore radii), not to --model {model}"
            );
        }
        if !(eta.is_finite() && eta >= 0.0) {
            bail!("--noise: must be a finite number ≥ 0 (0: no noise), got {eta}");
        }
    }
    let Some(spec) = &loaded.scene.geometry.medium else {
        bail!(
            "{}: key `geometry.medium`: missing: baselines run on a porous medium ([geometry.medium])",
            loaded.file.display()
        );
    };
    let medium = spec
        .build(&loaded.base_dir)
        .with_context(|| format!("{}: key `geometry.medium`", loaded.file.display()))?;
    let cell = loaded.scene.resolution.dx;
    // The porous region only, as a drainage run rasterises it (`drainage.rs`): the manifolds
    // are open space, not part of the pattern, and the pore size that sets the box sizes of
    // the fractal fits is then the same for a baseline and a simulation of the same medium.
    let mask = medium.rasterize_region(medium.porous_region(), cell)?;
    let solid = SolidMask::new(mask.nx(), mask.ny(), mask.data().to_vec())?;
    let origin = mask.origin();
    let mut opts = BaselineOptions {
        cell_size: cell,
        origin: [origin[0], origin[1]],
        ..BaselineOptions::default()
    };
    if let Some(eta) = ipt_noise {
        opts.ipt.noise = eta;
    }
    let pattern = run_baseline(model, &solid, seed, &opts)?;
    let report = analyze(&pattern.grid, &AnalysisOptions::default())?;
    Ok((pattern, report))
}
