//! Position, width and roughness of the invading front.
//!
//! The front is the boundary between the **invaded zone** and the defending fluid still
//! connected to the outlet. The invaded zone is the inlet-connected invader together with
//! the defending clusters it has trapped (their fluid can no longer move, see
//! [`crate::clusters`]): the hull of the invasion, as the front of invasion percolation
//! with trapping is defined (Wilkinson & Willemsen 1983). On every line along the flow that
//! holds a pore cell (one line per transverse position `t`), the front height `h(t)` is the
//! distance from the inlet edge to the downstream edge of the furthest cell of the invaded
//! zone on that line (0 where the line holds none).
//!
//! Why the trapped clusters count: in a lattice of grains some lines along the flow cross
//! the pore space only in the throats between grains of one row. A flat front that fills
//! every pore body leaves the wetting fluid of those throats trapped (in a 2D model it has
//! no film or corner to drain through), and with the invader alone these lines read
//! `h = 0`. Measured on the 12 patterns of the quick phase-diagram sweep on the regular
//! lattice (no post disorder), every one with all three channels invaded to the outlet:
//! `w / max h` = 0.42–0.48 from the invader alone, 0.09–0.18 on the invaded zone, at
//! breakthrough (docs/validation.md).
//!
//! Then (Lenormand, Touboul & Zarcone 1988; the interface-width definition of
//! Barabási & Stanley 1995, *Fractal Concepts in Surface Growth*, ch. 2):
//!
//! - mean position `⟨h⟩`; leading and trailing positions `max h`, `min h`;
//! - width `w = sqrt(⟨(h − ⟨h⟩)²⟩)`, the spread of the front along the flow across the
//!   transverse lines; extent `max h − min h`;
//! - roughness `sqrt(⟨(h(t+1) − h(t))²⟩)` over neighbouring lines that both hold pore
//!   cells: the local (line-to-line) roughness, small for a smooth front even when it is
//!   tilted or curved, large for fingers;
//! - `width_over_domain_width` (`w / W`) and `width_over_leading` (`w / max h`), the
//!   dimensionless widths used by the classifier.

use serde::{Deserialize, Serialize};

use super::breakthrough::inlet_connected_frame;
use crate::clusters::trapped_mask_frame;
use crate::error::{Result, insufficient};
use crate::grid::{Frame, LabelledGrid};

/// Front statistics; lengths in metres.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FrontStats {
    /// Number of transverse lines holding a pore cell.
    pub lines: usize,
    /// Mean front position ⟨h⟩ from the inlet edge, m.
    pub mean_position: f64,
    /// Leading (furthest) front position, m.
    pub leading_position: f64,
    /// Trailing (least advanced) front position, m.
    pub trailing_position: f64,
    /// Front width (standard deviation of h), m.
    pub width: f64,
    /// Front extent (max h − min h), m.
    pub extent: f64,
    /// Line-to-line roughness, m.
    pub roughness: f64,
    /// Distance from the inlet edge to the outlet edge, m.
    pub domain_length: f64,
    /// Domain width across the flow, m.
    pub domain_width: f64,
    /// Width / domain width.
    pub width_over_domain_width: f64,
    /// Width / leading position (0 when nothing is invaded).
    pub width_over_leading: f64,
}

/// Front statistics of the invaded zone (see the module documentation).
/// Errors: no pore cell.
pub fn front(grid: &LabelledGrid) -> Result<FrontStats> {
    let f = Frame::new(grid);
    let zone = invaded_zone(&inlet_connected_frame(&f), &trapped_mask_frame(&f)?);
    front_frame(&f, &zone)
}

/// The invaded zone: inlet-connected invader (`connected`) or trapped defending fluid
/// (`trapped`), per cell of the frame.
pub(crate) fn invaded_zone(connected: &[bool], trapped: &[bool]) -> Vec<bool> {
    connected
        .iter()
        .zip(trapped)
        .map(|(&c, &t)| c || t)
        .collect()
}

/// Front heights h(t) in cells from the inlet edge, `None` for lines without pore cells.
pub(crate) fn heights(f: &Frame, connected: &[bool], inlet: usize) -> Vec<Option<usize>> {
    (0..f.nt)
        .map(|t| {
            let row = &f.cells[t * f.na..(t + 1) * f.na];
            if !row.iter().any(|c| c.is_pore()) {
                return None;
            }
            let crow = &connected[t * f.na..(t + 1) * f.na];
            Some(crow.iter().rposition(|&b| b).map_or(0, |a| a + 1 - inlet))
        })
        .collect()
}

pub(crate) fn front_frame(f: &Frame, connected: &[bool]) -> Result<FrontStats> {
    let (inlet, outlet) = f
        .inlet_outlet()
        .ok_or_else(|| insufficient("front", "the grid has no pore cell"))?;
    let h = heights(f, connected, inlet);
    let vals: Vec<f64> = h.iter().flatten().map(|&x| x as f64).collect();
    let n = vals.len() as f64;
    let mean = vals.iter().sum::<f64>() / n;
    let var = vals.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / n;
    let lead = vals.iter().copied().fold(0.0, f64::max);
    let trail = vals.iter().copied().fold(f64::INFINITY, f64::min);
    let mut sq = 0.0;
    let mut pairs = 0usize;
    for w in h.windows(2) {
        if let [Some(a), Some(b)] = w {
            let d = *a as f64 - *b as f64;
            sq += d * d;
            pairs += 1;
        }
    }
    let rough = if pairs > 0 {
        (sq / pairs as f64).sqrt()
    } else {
        0.0
    };
    let cs = f.cell_size;
    let width = var.sqrt();
    Ok(FrontStats {
        lines: vals.len(),
        mean_position: mean * cs,
        leading_position: lead * cs,
        trailing_position: trail * cs,
        width: width * cs,
        extent: (lead - trail) * cs,
        roughness: rough * cs,
        domain_length: (outlet + 1 - inlet) as f64 * cs,
        domain_width: f.nt as f64 * cs,
        width_over_domain_width: width / f.nt as f64,
        width_over_leading: if lead > 0.0 { width / lead } else { 0.0 },
    })
}
