//! Trapped and connected clusters of the defending phase.
//!
//! The defending cells are labelled with 8-connectivity ([`DEFENDING_CONNECTIVITY`]) by
//! [`label_components`]; a cluster is **connected** if one of its cells lies on the outlet
//! line (the last line of cells, counted from the inlet, that holds a pore cell), and
//! **trapped** otherwise: the resident fluid in it has no path to the outlet and, being
//! incompressible and immiscible, can no longer be displaced (Lenormand, Touboul & Zarcone
//! 1988, J. Fluid Mech. 189, 165; Wilkinson & Willemsen 1983, J. Phys. A 16, 3365).
//!
//! Connectivity choice: the invading phase is 4-connected ([`INVADING_CONNECTIVITY`]) and
//! the defending phase 8-connected. The pair (4, 8) is the consistent one of digital
//! topology (Rosenfeld 1970): a closed 4-connected ring of invading cells separates the
//! defending cells inside from those outside under 8-connectivity, and an invading
//! cluster can only "cut" the defending phase with a path the invader itself can flow
//! through. Counting defending clusters 4-connected would call fluid trapped that still
//! drains through a corner contact; counting the invader 8-connected would let it pass
//! through corner contacts where no fluid can flow.

use serde::{Deserialize, Serialize};

use super::labelling::{ComponentLabels, Connectivity, label_components};
use crate::error::{Result, insufficient};
use crate::grid::{Cell, Frame, LabelledGrid};

/// Connectivity used for the invading phase (breakthrough, front, fingers).
pub const INVADING_CONNECTIVITY: Connectivity = Connectivity::Four;
/// Connectivity used for the defending phase (trapping).
pub const DEFENDING_CONNECTIVITY: Connectivity = Connectivity::Eight;

/// One bin of a cluster-size histogram: clusters with `min_size ≤ size ≤ max_size` cells.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SizeBin {
    /// Smallest size in the bin (cells).
    pub min_size: usize,
    /// Largest size in the bin (cells, inclusive).
    pub max_size: usize,
    /// Number of clusters in the bin.
    pub count: usize,
}

/// Trapping statistics of the defending phase.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrappingStats {
    /// Connectivity used to label the defending phase (always 8).
    pub connectivity: Connectivity,
    /// Pore cells (defending + invading).
    pub pore_cells: usize,
    /// Defending cells.
    pub defending_cells: usize,
    /// Defending cells in trapped clusters.
    pub trapped_cells: usize,
    /// Trapped defending area, m².
    pub trapped_area: f64,
    /// Number of trapped clusters.
    pub trapped_clusters: usize,
    /// Number of defending clusters connected to the outlet.
    pub connected_clusters: usize,
    /// Trapped defending area / pore area.
    pub trapped_fraction: f64,
    /// Trapped defending area / defending area (`None` without defending cells).
    pub trapped_fraction_of_defending: Option<f64>,
    /// Size of the largest trapped cluster (cells; 0 if none).
    pub largest_trapped_cluster: usize,
    /// Mean trapped-cluster size (cells; `None` if none).
    pub mean_trapped_cluster_size: Option<f64>,
    /// Histogram of trapped-cluster sizes in logarithmic (powers of two) bins:
    /// bin k holds sizes in [2^k, 2^(k+1) − 1].
    pub size_distribution: Vec<SizeBin>,
    /// Sizes of all trapped clusters (cells), largest first.
    pub trapped_sizes: Vec<usize>,
}

/// Labels the defending phase of `grid` and splits it into trapped and connected clusters
/// (see the module documentation for the rule and the connectivity).
///
/// Errors: the grid has no pore cell.
pub fn defending_clusters(grid: &LabelledGrid) -> Result<TrappingStats> {
    trapping_in_frame(&Frame::new(grid))
}

/// The defending clusters of a frame: the labels and, per cluster, whether it reaches the
/// outlet line.
fn defending_labels(f: &Frame) -> Result<(Vec<bool>, ComponentLabels, Vec<bool>)> {
    let (_, outlet) = f
        .inlet_outlet()
        .ok_or_else(|| insufficient("trapping", "the grid has no pore cell"))?;
    let mask: Vec<bool> = f.cells.iter().map(|&c| c == Cell::Defending).collect();
    let labels = label_components(&mask, f.na, f.nt, DEFENDING_CONNECTIVITY)?;
    let mut connected = vec![false; labels.count()];
    for t in 0..f.nt {
        let l = labels.labels[f.idx(outlet, t)];
        if l > 0 {
            connected[l as usize - 1] = true;
        }
    }
    Ok((mask, labels, connected))
}

/// Per cell: whether its defending cluster is trapped (labelled and not outlet-connected).
fn trapped_mask(labels: &ComponentLabels, connected: &[bool]) -> Vec<bool> {
    labels
        .labels
        .iter()
        .map(|&l| l > 0 && !connected[l as usize - 1])
        .collect()
}

/// Per cell of the frame: whether it holds trapped defending fluid.
pub(crate) fn trapped_mask_frame(f: &Frame) -> Result<Vec<bool>> {
    let (_, labels, connected) = defending_labels(f)?;
    Ok(trapped_mask(&labels, &connected))
}

/// The trapping statistics and the per-cell trapped mask from one labelling.
pub(crate) fn trapping_and_mask_frame(f: &Frame) -> Result<(TrappingStats, Vec<bool>)> {
    let (mask, labels, connected) = defending_labels(f)?;
    let trapped = trapped_mask(&labels, &connected);
    Ok((trapping_from_labels(f, &mask, &labels, &connected), trapped))
}

fn trapping_in_frame(f: &Frame) -> Result<TrappingStats> {
    let (mask, labels, connected) = defending_labels(f)?;
    Ok(trapping_from_labels(f, &mask, &labels, &connected))
}

fn trapping_from_labels(
    f: &Frame,
    mask: &[bool],
    labels: &ComponentLabels,
    connected: &[bool],
) -> TrappingStats {
    let mut trapped_sizes: Vec<usize> = labels
        .sizes
        .iter()
        .zip(connected)
        .filter(|&(_, &c)| !c)
        .map(|(&s, _)| s)
        .collect();
    trapped_sizes.sort_unstable_by(|a, b| b.cmp(a));
    let trapped_cells: usize = trapped_sizes.iter().sum();
    let defending_cells = mask.iter().filter(|&&m| m).count();
    let pore_cells = f.cells.iter().filter(|c| c.is_pore()).count();
    let connected_clusters = connected.iter().filter(|&&c| c).count();
    TrappingStats {
        connectivity: DEFENDING_CONNECTIVITY,
        pore_cells,
        defending_cells,
        trapped_cells,
        trapped_area: trapped_cells as f64 * f.cell_size * f.cell_size,
        trapped_clusters: trapped_sizes.len(),
        connected_clusters,
        trapped_fraction: trapped_cells as f64 / pore_cells as f64,
        trapped_fraction_of_defending: (defending_cells > 0)
            .then(|| trapped_cells as f64 / defending_cells as f64),
        largest_trapped_cluster: trapped_sizes.first().copied().unwrap_or(0),
        mean_trapped_cluster_size: (!trapped_sizes.is_empty())
            .then(|| trapped_cells as f64 / trapped_sizes.len() as f64),
        size_distribution: log2_histogram(&trapped_sizes),
        trapped_sizes,
    }
}

/// Histogram of positive sizes in bins [2^k, 2^(k+1) − 1], up to the largest occupied bin.
pub fn log2_histogram(sizes: &[usize]) -> Vec<SizeBin> {
    let Some(&max) = sizes.iter().max() else {
        return Vec::new();
    };
    let nbins = (usize::BITS - max.leading_zeros()) as usize;
    let mut bins: Vec<SizeBin> = (0..nbins)
        .map(|k| SizeBin {
            min_size: 1 << k,
            max_size: (1usize << (k + 1)) - 1,
            count: 0,
        })
        .collect();
    for &s in sizes.iter().filter(|&&s| s > 0) {
        let k = (usize::BITS - 1 - s.leading_zeros()) as usize;
        bins[k].count += 1;
    }
    bins
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::FlowDirection;

    fn grid_from(rows: &[&str], flow: FlowDirection) -> LabelledGrid {
        LabelledGrid::from_rows(rows, 1.0, flow).unwrap()
    }

    #[test]
    fn enclosed_pockets_are_trapped_and_corner_leaks_are_not() {
        // Left pocket (2 cells) fully enclosed by a 4-connected invader ring: trapped.
        // Right pocket touches open fluid through a corner only: connected under 8.
        let g = grid_from(
            &[
                "IIII.....", //
                "I..I.I...", //
                "IIIIIIII.", //
                "I....I.I.", //
                "IIIIIII..", //
            ],
            FlowDirection::PlusX,
        );
        let s = defending_clusters(&g).unwrap();
        // Pockets: row 2 "..": 2 cells enclosed; row 4 "....": 4 cells enclosed.
        assert_eq!(s.trapped_sizes, vec![4, 2]);
        assert_eq!(s.trapped_cells, 6);
        assert_eq!(s.pore_cells, 45);
        assert!((s.trapped_fraction - 6.0 / 45.0).abs() < 1e-12);
        let def = s.defending_cells as f64;
        assert!((s.trapped_fraction_of_defending.unwrap() - 6.0 / def).abs() < 1e-12);
        // The cell right of the middle ring at row 4 ("I.I.") connects by a corner.
        assert_eq!(s.connected_clusters, 1);
        assert_eq!(
            s.size_distribution,
            vec![
                SizeBin {
                    min_size: 1,
                    max_size: 1,
                    count: 0
                },
                SizeBin {
                    min_size: 2,
                    max_size: 3,
                    count: 1
                },
                SizeBin {
                    min_size: 4,
                    max_size: 7,
                    count: 1
                },
            ]
        );
    }

    #[test]
    fn outlet_depends_on_flow_direction() {
        // A defending pocket touching the left edge only: trapped for +x, connected for -x.
        let g = grid_from(&["IIII", ".III", "IIII"], FlowDirection::PlusX);
        assert_eq!(defending_clusters(&g).unwrap().trapped_cells, 1);
        let g = g.with_flow(FlowDirection::MinusX);
        assert_eq!(defending_clusters(&g).unwrap().trapped_cells, 0);
    }

    #[test]
    fn all_solid_grid_is_an_error() {
        let g = grid_from(&["##", "##"], FlowDirection::PlusX);
        assert!(defending_clusters(&g).is_err());
    }
}
