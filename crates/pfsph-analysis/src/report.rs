//! `analyze`: every observable of a pattern in one serialisable report.
//!
//! The grid is turned once into flow coordinates; then, in order: saturation (overall,
//! profile, and within the swept zone between the inlet and the leading tip), the
//! inlet-connected invader and breakthrough, trapped/connected defending clusters, front
//! statistics, finger counts, interface length, wetting films, detached fragments,
//! box-counting and mass–radius (about the inlet line) dimensions, and the regime. Every pass is O(N) (box counting O(N · number of
//! box sizes)), so a 2000 × 1000 image takes tens of milliseconds (benchmark in
//! `benches/analyze.rs`, result in `docs/analysis.md`).

use serde::{Deserialize, Serialize};

use crate::classify::{Classification, ClassifierThresholds, Regime, RegimeFeatures, classify};
use crate::clusters::{
    Connectivity, DEFENDING_CONNECTIVITY, INVADING_CONNECTIVITY, TrappingStats,
    trapping_and_mask_frame,
};
use crate::error::{Result, insufficient, invalid_option};
use crate::fractal::{
    BoxCountingOptions, FractalEstimate, FractalEstimator, MassRadiusOptions, box_counting_impl,
    mass_radius_frame,
};
use crate::grid::{Cell, FlowDirection, Frame, LabelledGrid};
use crate::morphology::characteristic_pore_size;
use crate::observables::{
    FilmStats, FingerStats, FragmentStats, FrontStats, InterfaceStats, SaturationProfile,
    breakthrough_frame, films, fingers_frame, fragments_frame, front_frame, inlet_connected_frame,
    interface, invaded_zone, profile_frame,
};

/// Which estimator fills `fractal_dimension` (both are always reported when computable).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PrimaryEstimator {
    /// Box counting between the pore size and a quarter of the pattern's extent (default).
    #[default]
    BoxCounting,
    /// Mass–radius (by default about the inlet line).
    MassRadius,
}

/// Options of [`analyze`].
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AnalysisOptions {
    /// Box-counting options (default range: pore size to a quarter of the extent).
    pub box_counting: BoxCountingOptions,
    /// Mass–radius options (default: about the inlet line).
    pub mass_radius: MassRadiusOptions,
    /// The estimator reported as `fractal_dimension`.
    pub primary_estimator: PrimaryEstimator,
    /// Slab thickness of the saturation profile, cells (`None`: the pore size, or 1/100 of
    /// the length without solids).
    pub profile_bin: Option<usize>,
    /// Section for the finger count, m from the inlet edge (`None`: midway to the tip).
    pub finger_section: Option<f64>,
    /// Classifier thresholds.
    pub classifier: ClassifierThresholds,
}

/// Size and composition of the analysed grid.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GridSummary {
    /// Cells along x.
    pub nx: usize,
    /// Cells along y.
    pub ny: usize,
    /// Cell size, m.
    pub cell_size: f64,
    /// Lower-left corner, m.
    pub origin: [f64; 2],
    /// Flow direction.
    pub flow: FlowDirection,
    /// Solid cells.
    pub solid_cells: usize,
    /// Defending cells.
    pub defending_cells: usize,
    /// Invading cells.
    pub invading_cells: usize,
    /// Pore cells / all cells.
    pub porosity: f64,
    /// Characteristic pore size 2A/P, m (`None` without solids).
    pub pore_size: Option<f64>,
}

/// Connectivity used for each phase.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct ConnectivityUsed {
    /// Invading phase (breakthrough, front, fingers): 4.
    pub invading: Connectivity,
    /// Defending phase (trapping): 8.
    pub defending: Connectivity,
}

/// Everything [`analyze`] measures. Lengths in metres; see each field's type for the
/// method.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AnalysisReport {
    /// The grid.
    pub grid: GridSummary,
    /// Invading saturation: invading cells / pore cells.
    pub saturation: f64,
    /// Invading saturation of the swept zone (pore cells from the inlet line to the
    /// leading tip of the inlet-connected invader; 0 if nothing is invaded).
    pub swept_saturation: f64,
    /// Saturation profile along the flow.
    pub saturation_profile: SaturationProfile,
    /// The inlet-connected invader reaches the outlet line.
    pub breakthrough: bool,
    /// Fractal dimension by the primary estimator (`None` if the pattern is too small).
    pub fractal_dimension: Option<f64>,
    /// Its standard error (fit).
    pub fractal_std_error: Option<f64>,
    /// Its fitted range, m.
    pub fractal_fit_range: Option<[f64; 2]>,
    /// Its estimator.
    pub fractal_estimator: Option<FractalEstimator>,
    /// Box-counting estimate.
    pub box_counting: Option<FractalEstimate>,
    /// Mass–radius estimate.
    pub mass_radius: Option<FractalEstimate>,
    /// Trapped defending area / pore area.
    pub trapped_fraction: f64,
    /// Trapped/connected defending clusters.
    pub trapping: TrappingStats,
    /// Front width (standard deviation of the front position across the flow), m.
    pub front_width: f64,
    /// Front statistics.
    pub front: FrontStats,
    /// Fingers crossing the reported section.
    pub fingers: usize,
    /// Finger statistics.
    pub finger_stats: FingerStats,
    /// Invading–defending interface.
    pub interface: InterfaceStats,
    /// Wetting films left by the invader (absent in reports written before it was added).
    #[serde(default)]
    pub films: FilmStats,
    /// Invader detached from the inlet-connected invader, and the share of it in fragments
    /// of one or two cells (absent in reports written before it was added).
    #[serde(default)]
    pub fragments: FragmentStats,
    /// Connectivity used for each phase.
    pub connectivity: ConnectivityUsed,
    /// The regime.
    pub regime: Regime,
    /// The classifier's features and the rule that decided.
    pub classification: Classification,
}

impl AnalysisReport {
    /// Pretty-printed JSON.
    pub fn to_json(&self) -> Result<String> {
        serde_json::to_string_pretty(self).map_err(|e| insufficient("JSON report", e.to_string()))
    }
}

/// Analyses a labelled grid (see the module documentation).
///
/// Errors: bad options, a grid without pore cells. A pattern too small for a fractal fit
/// is not an error: the fractal fields are then `None`.
pub fn analyze(grid: &LabelledGrid, options: &AnalysisOptions) -> Result<AnalysisReport> {
    options.box_counting.validate()?;
    options.classifier.validate()?;
    if options.profile_bin == Some(0) {
        return Err(invalid_option("profile_bin", "must be at least 1 cell"));
    }
    let f = Frame::new(grid);
    let (inlet, _) = f
        .inlet_outlet()
        .ok_or_else(|| insufficient("analysis", "the grid has no pore cell"))?;
    let cs = f.cell_size;
    let solid: Vec<bool> = f.cells.iter().map(|&c| c == Cell::Solid).collect();
    let pore_cells_size = characteristic_pore_size(&solid, f.na, f.nt);
    let n_solid = solid.iter().filter(|&&s| s).count();
    let n_inv = f.cells.iter().filter(|&&c| c == Cell::Invading).count();
    let n_def = f.cells.len() - n_solid - n_inv;
    let saturation = n_inv as f64 / (n_inv + n_def) as f64;
    let bin = options
        .profile_bin
        .unwrap_or_else(|| match pore_cells_size {
            Some(p) => (p.round() as usize).max(1),
            None => (f.na / 100).max(1),
        });
    let saturation_profile = profile_frame(&f, bin)?;
    let connected = inlet_connected_frame(&f);
    let breakthrough = breakthrough_frame(&f, &connected);
    let tip = (0..f.na)
        .rev()
        .find(|&a| (0..f.nt).any(|t| connected[f.idx(a, t)]));
    let (trapping, trapped) = trapping_and_mask_frame(&f)?;
    let zone = invaded_zone(&connected, &trapped);
    let (swept_saturation, invaded_zone_saturation) = match tip {
        Some(tip) => {
            let (mut inv, mut in_zone, mut pore) = (0usize, 0usize, 0usize);
            for t in 0..f.nt {
                let row = t * f.na;
                for a in inlet..=tip {
                    let c = f.cells[row + a];
                    if c.is_pore() {
                        pore += 1;
                        if c == Cell::Invading {
                            inv += 1;
                        }
                        if c == Cell::Invading || zone[row + a] {
                            in_zone += 1;
                        }
                    }
                }
            }
            let pore = pore.max(1) as f64;
            (inv as f64 / pore, in_zone as f64 / pore)
        }
        None => (0.0, 0.0),
    };
    let front = front_frame(&f, &zone)?;
    let finger_stats = fingers_frame(&f, &connected, options.finger_section)?;
    let interface = interface(grid);
    let occupied: Vec<bool> = f.cells.iter().map(|&c| c == Cell::Invading).collect();
    let default_min = pore_cells_size.map_or(1, |p| (p.round() as usize).max(1));
    let pore_mask: Vec<bool> = solid.iter().map(|&s| !s).collect();
    let box_counting = box_counting_impl(
        &occupied,
        f.na,
        f.nt,
        &options.box_counting,
        default_min,
        Some(cs),
        (n_solid > 0).then_some(pore_mask.as_slice()),
    )
    .ok();
    let mass_radius = mass_radius_frame(&f, &options.mass_radius).ok();
    let primary = match options.primary_estimator {
        PrimaryEstimator::BoxCounting => box_counting.as_ref(),
        PrimaryEstimator::MassRadius => mass_radius.as_ref(),
    };
    let features = RegimeFeatures {
        breakthrough,
        swept_saturation,
        invaded_zone_saturation,
        relative_front_width: front.width_over_leading,
        trapped_fraction: trapping.trapped_fraction,
        defending_contact_fraction: interface.defending_contact_fraction,
        wall_contact_ratio: interface.wall_contact_ratio,
        box_dimension: box_counting.as_ref().map(|e| e.dimension),
        mean_fingers: finger_stats.mean_count,
    };
    let classification = classify(&features, &options.classifier);
    Ok(AnalysisReport {
        grid: GridSummary {
            nx: grid.nx(),
            ny: grid.ny(),
            cell_size: cs,
            origin: grid.origin(),
            flow: grid.flow(),
            solid_cells: n_solid,
            defending_cells: n_def,
            invading_cells: n_inv,
            porosity: (n_inv + n_def) as f64 / f.cells.len() as f64,
            pore_size: pore_cells_size.map(|p| p * cs),
        },
        saturation,
        swept_saturation,
        saturation_profile,
        breakthrough,
        fractal_dimension: primary.map(|e| e.dimension),
        fractal_std_error: primary.and_then(|e| e.std_error),
        fractal_fit_range: primary.and_then(|e| e.fit_range_m),
        fractal_estimator: primary.map(|e| e.estimator),
        box_counting,
        mass_radius,
        trapped_fraction: trapping.trapped_fraction,
        trapping,
        front_width: front.width,
        front,
        fingers: finger_stats.count,
        finger_stats,
        interface,
        films: films(grid),
        fragments: fragments_frame(&f, &connected),
        connectivity: ConnectivityUsed {
            invading: INVADING_CONNECTIVITY,
            defending: DEFENDING_CONNECTIVITY,
        },
        regime: classification.regime,
        classification,
    })
}
