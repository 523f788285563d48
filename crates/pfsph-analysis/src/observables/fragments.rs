//! Fragments: invading fluid detached from the invader that is connected to the inlet.
//!
//! The invading cells are labelled in 4-connectivity
//! ([`INVADING_CONNECTIVITY`](crate::clusters::INVADING_CONNECTIVITY), as for breakthrough);
//! every cluster that holds no cell of the inlet-connected invader is a **fragment**: a
//! ganglion or droplet of the invader that snapped off. The **detached fraction** is the
//! share of the invading cells in fragments, and the **unresolved fraction** the share in
//! fragments of at most [`UNRESOLVED_FRAGMENT_CELLS`] cells.
//!
//! The second is a resolution check. A run rasterises its pattern at one cell per particle
//! spacing Δx, so a fragment of one or two cells is one or two particles: a droplet smaller
//! than the interaction range of the pair forces, which no interface holds together. Breakup
//! at that scale is set by two numbers: the particle Weber number We_Δx = ρ v² Δx/σ (the
//! dynamic pressure over the capillary pressure σ/Δx of a particle-sized droplet), and the
//! particle capillary number Ca_Δx = μ_max v Δx/(σ w) (the viscous stress μ v/w of the flow
//! through a throat of width w over the same σ/Δx). Where a pattern carries more than a
//! few per cent of its invader in such fragments, the pattern is no longer the resolved one.
//! Measured on the micromodels (docs/validation.md): 0–1.0 % at We_Δx ≤ 0.125 and
//! Ca_Δx ≤ 0.3; 1.2–6.5 % at We_Δx 1.25–12.5; at We_Δx ≤ 0.5 the share grows with Ca_Δx,
//! 1.7 % at 0.9 and 2.0 % at 0.36 (on the longer full micromodel), 4.6 % at 3.6, where a
//! six times smaller We_Δx (0.085 against 0.5) leaves it unchanged (4.6 against 4.7 %).

use serde::{Deserialize, Serialize};

use crate::clusters::{INVADING_CONNECTIVITY, label_components};
use crate::grid::{Cell, Frame, LabelledGrid};
use crate::observables::inlet_connected_frame;

/// Largest fragment, in cells, counted as unresolved (one or two particles at a raster cell
/// of one particle spacing).
pub const UNRESOLVED_FRAGMENT_CELLS: usize = 2;

/// Particle Weber number ρ v² Δx/σ above which a flow can tear droplets smaller than the
/// particle spacing off the invader. A droplet resists inertial breakup up to a critical
/// Weber number of order 1 to 10 (about 1 in turbulent stresses, about 12 in a steady
/// stream: Hinze 1955, AIChE J. 1, 289); the limit takes the low end, where the measured
/// fragments start to grow (the set-up of a drainage run warns above it, and the sweep's
/// report marks such points as not resolved).
pub const BREAKUP_PARTICLE_WEBER: f64 = 1.0;

/// Particle capillary number μ_max v Δx/(σ w) above which the viscous stress of the flow
/// through a throat of width w can tear droplets smaller than the particle spacing off the
/// invader. A sheared drop breaks above a critical capillary number of order 1 (0.4–1 for
/// viscosity ratios 0.1–1 in simple shear, lower in elongation: Grace 1982, Chem. Eng.
/// Commun. 14, 225); the limit takes 1, the order of the critical value, where the measured
/// fragments reach about 2 % of the invader at a low Weber number (docs/validation.md, the
/// full micromodel's M = 0.1 row: at Ca_Δx 3.6 the fragments are 4.6 % at We_Δx 0.085 and
/// 4.7 % at 0.5).
pub const BREAKUP_PARTICLE_CAPILLARY: f64 = 1.0;

/// Fragment statistics (see the module documentation).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct FragmentStats {
    /// Invading cells.
    pub invading_cells: usize,
    /// Invading clusters not connected to the inlet-connected invader.
    pub fragments: usize,
    /// Invading cells in fragments.
    pub detached_cells: usize,
    /// `detached_cells / invading_cells` (0 without invader).
    pub detached_fraction: f64,
    /// Fragments of at most [`UNRESOLVED_FRAGMENT_CELLS`] cells.
    pub unresolved_fragments: usize,
    /// Invading cells in those fragments / invading cells (0 without invader).
    pub unresolved_fraction: f64,
    /// Cells of the largest fragment (0 if none).
    pub largest_fragment: usize,
}

/// The fragments of the invader in `grid`.
pub fn fragments(grid: &LabelledGrid) -> FragmentStats {
    let f = Frame::new(grid);
    let connected = inlet_connected_frame(&f);
    fragments_frame(&f, &connected)
}

/// The fragments of a frame, given its inlet-connected invader.
pub(crate) fn fragments_frame(f: &Frame, connected: &[bool]) -> FragmentStats {
    let mask: Vec<bool> = f.cells.iter().map(|&c| c == Cell::Invading).collect();
    let invading_cells = mask.iter().filter(|&&m| m).count();
    let Ok(labels) = label_components(&mask, f.na, f.nt, INVADING_CONNECTIVITY) else {
        return FragmentStats::default();
    };
    let mut attached = vec![false; labels.count()];
    for (k, &l) in labels.labels.iter().enumerate() {
        if l > 0 && connected[k] {
            attached[l as usize - 1] = true;
        }
    }
    let mut s = FragmentStats {
        invading_cells,
        ..FragmentStats::default()
    };
    for (&size, _) in labels.sizes.iter().zip(&attached).filter(|(_, a)| !**a) {
        s.fragments += 1;
        s.detached_cells += size;
        s.largest_fragment = s.largest_fragment.max(size);
        if size <= UNRESOLVED_FRAGMENT_CELLS {
            s.unresolved_fragments += 1;
            s.unresolved_fraction += size as f64;
        }
    }
    if invading_cells > 0 {
        let n = invading_cells as f64;
        s.detached_fraction = s.detached_cells as f64 / n;
        s.unresolved_fraction /= n;
    } else {
        s.unresolved_fraction = 0.0;
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::FlowDirection;

    fn grid_from(rows: &[&str], flow: FlowDirection) -> LabelledGrid {
        LabelledGrid::from_rows(rows, 1.0, flow).unwrap()
    }

    /// A finger from the inlet (9 cells), a ganglion of 4 cells, a pair and two single cells
    /// (one touching the finger only by a corner, which 4-connectivity does not join):
    /// 4 fragments, 8 detached cells of 17, 3 unresolved fragments holding 4 cells.
    #[test]
    fn fragments_are_the_clusters_off_the_inlet_connected_invader() {
        let g = grid_from(
            &[
                "IIIII.....", //
                "IIII..II.I", //
                "....I.II..", //
                "........II", //
                "#.........", //
            ],
            FlowDirection::PlusX,
        );
        let s = fragments(&g);
        assert_eq!(s.invading_cells, 17);
        assert_eq!(s.fragments, 4);
        assert_eq!(s.detached_cells, 8);
        assert!((s.detached_fraction - 8.0 / 17.0).abs() < 1e-15);
        assert_eq!(s.unresolved_fragments, 3);
        assert!((s.unresolved_fraction - 4.0 / 17.0).abs() < 1e-15);
        assert_eq!(s.largest_fragment, 4);
        // Flowing the other way the inlet is the right edge: the single cell and the pair
        // there are now the attached invader and everything else is detached.
        let r = fragments(&g.with_flow(FlowDirection::MinusX));
        assert_eq!((r.fragments, r.detached_cells), (3, 14));
        // No invader: no fragments, no NaN.
        let empty = fragments(&grid_from(&["....", "...."], FlowDirection::PlusX));
        assert_eq!(empty, FragmentStats::default());
    }
}
