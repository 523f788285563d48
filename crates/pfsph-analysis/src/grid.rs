//! The labelled grid: the common currency of the analysis.
//!
//! A [`LabelledGrid`] is a rectangular raster of `nx × ny` square cells, each labelled
//! [`Cell::Solid`], [`Cell::Defending`] or [`Cell::Invading`], with the physical position of
//! its lower-left corner (`origin`, metres), its cell size (metres) and the direction of the
//! mean flow ([`FlowDirection`]). Cell `(i, j)` covers
//! `[origin.x + i·cell, origin.x + (i+1)·cell) × [origin.y + j·cell, origin.y + (j+1)·cell)`;
//! cells are stored row by row (`index = j·nx + i`), x fastest.
//!
//! The **inlet** is the side of the grid the flow enters through (x = min for `+x`), the
//! **outlet** the opposite side. Observables that need "the inlet line" use the first line
//! of cells, counted from the inlet, that contains at least one pore (non-solid) cell, and
//! "the outlet line" the last such line (so a solid frame around a scanned micromodel does
//! not hide the inlet).

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use crate::error::{AnalysisError, Result, invalid_option};

/// Label of one grid cell.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
#[repr(u8)]
pub enum Cell {
    /// Grain, wall or any other non-pore cell.
    Solid = 0,
    /// Pore cell occupied by the resident (defending, displaced) fluid.
    Defending = 1,
    /// Pore cell occupied by the injected (invading, displacing) fluid.
    Invading = 2,
}

impl Cell {
    /// `true` for pore cells (defending or invading).
    #[inline]
    pub fn is_pore(self) -> bool {
        self != Cell::Solid
    }
}

/// Direction of the mean flow, from the inlet to the outlet.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum FlowDirection {
    /// Flow towards increasing x (inlet at x = min). The default.
    #[default]
    #[serde(rename = "+x")]
    PlusX,
    /// Flow towards decreasing x (inlet at x = max).
    #[serde(rename = "-x")]
    MinusX,
    /// Flow towards increasing y (inlet at y = min).
    #[serde(rename = "+y")]
    PlusY,
    /// Flow towards decreasing y (inlet at y = max).
    #[serde(rename = "-y")]
    MinusY,
}

impl FlowDirection {
    /// The spelling used by [`FromStr`] and serde: `+x`, `-x`, `+y`, `-y`.
    pub fn as_str(self) -> &'static str {
        match self {
            FlowDirection::PlusX => "+x",
            FlowDirection::MinusX => "-x",
            FlowDirection::PlusY => "+y",
            FlowDirection::MinusY => "-y",
        }
    }
}

impl fmt::Display for FlowDirection {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl FromStr for FlowDirection {
    type Err = AnalysisError;

    /// Accepts `+x`, `x`, `-x`, `+y`, `y`, `-y` (case-insensitive, surrounding blanks ignored).
    fn from_str(s: &str) -> Result<Self> {
        match s.trim().to_ascii_lowercase().as_str() {
            "+x" | "x" => Ok(FlowDirection::PlusX),
            "-x" => Ok(FlowDirection::MinusX),
            "+y" | "y" => Ok(FlowDirection::PlusY),
            "-y" => Ok(FlowDirection::MinusY),
            other => Err(invalid_option(
                "flow",
                format!("`{other}` is not a flow direction; use +x, -x, +y or -y"),
            )),
        }
    }
}

/// A rectangular raster of labelled cells with physical placement and a flow direction.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LabelledGrid {
    nx: usize,
    ny: usize,
    cells: Vec<Cell>,
    origin: [f64; 2],
    cell_size: f64,
    flow: FlowDirection,
}

impl LabelledGrid {
    /// A grid of `nx × ny` cells all equal to `fill`.
    ///
    /// Errors: zero dimension, a non-positive or non-finite `cell_size`, a non-finite origin.
    pub fn new(
        nx: usize,
        ny: usize,
        fill: Cell,
        origin: [f64; 2],
        cell_size: f64,
        flow: FlowDirection,
    ) -> Result<Self> {
        let n = checked_len(nx, ny)?;
        Self::from_cells(nx, ny, vec![fill; n], origin, cell_size, flow)
    }

    /// A grid from row-major cells (`index = j·nx + i`).
    ///
    /// Errors: `cells.len() != nx·ny`, zero dimension, bad cell size or origin.
    pub fn from_cells(
        nx: usize,
        ny: usize,
        cells: Vec<Cell>,
        origin: [f64; 2],
        cell_size: f64,
        flow: FlowDirection,
    ) -> Result<Self> {
        let n = checked_len(nx, ny)?;
        if cells.len() != n {
            return Err(AnalysisError::InvalidGrid(format!(
                "{} cells given for a {nx} × {ny} grid ({n} expected)",
                cells.len()
            )));
        }
        if !(cell_size.is_finite() && cell_size > 0.0) {
            return Err(invalid_option(
                "cell_size",
                format!("must be a positive finite length in metres, got {cell_size}"),
            ));
        }
        if !(origin[0].is_finite() && origin[1].is_finite()) {
            return Err(invalid_option(
                "origin",
                format!("must be finite, got {origin:?}"),
            ));
        }
        Ok(Self {
            nx,
            ny,
            cells,
            origin,
            cell_size,
            flow,
        })
    }

    /// A grid drawn as text, top row first: `#` solid, `I` invading, any other character
    /// defending; origin (0, 0). For small patterns in tests and examples.
    ///
    /// Errors: no rows, rows of different lengths (the row is named), bad cell size.
    pub fn from_rows(rows: &[&str], cell_size: f64, flow: FlowDirection) -> Result<Self> {
        let ny = rows.len();
        let nx = rows.first().map_or(0, |r| r.chars().count());
        if let Some((k, r)) = rows
            .iter()
            .enumerate()
            .find(|(_, r)| r.chars().count() != nx)
        {
            return Err(AnalysisError::InvalidGrid(format!(
                "row {k} has {} cells, the first row {nx}",
                r.chars().count()
            )));
        }
        let mut cells = vec![Cell::Solid; nx * ny];
        for (r, row) in rows.iter().enumerate() {
            for (i, ch) in row.chars().enumerate() {
                cells[(ny - 1 - r) * nx + i] = match ch {
                    '#' => Cell::Solid,
                    'I' => Cell::Invading,
                    _ => Cell::Defending,
                };
            }
        }
        Self::from_cells(nx, ny, cells, [0.0, 0.0], cell_size, flow)
    }

    /// Number of cells along x.
    pub fn nx(&self) -> usize {
        self.nx
    }
    /// Number of cells along y.
    pub fn ny(&self) -> usize {
        self.ny
    }
    /// Position of the lower-left corner of cell (0, 0), metres.
    pub fn origin(&self) -> [f64; 2] {
        self.origin
    }
    /// Edge length of a cell, metres.
    pub fn cell_size(&self) -> f64 {
        self.cell_size
    }
    /// Direction of the mean flow.
    pub fn flow(&self) -> FlowDirection {
        self.flow
    }
    /// A copy with another flow direction.
    pub fn with_flow(mut self, flow: FlowDirection) -> Self {
        self.flow = flow;
        self
    }
    /// All cells, row-major (`index = j·nx + i`).
    pub fn cells(&self) -> &[Cell] {
        &self.cells
    }
    /// Linear index of cell `(i, j)`; `None` outside the grid.
    pub fn index(&self, i: usize, j: usize) -> Option<usize> {
        (i < self.nx && j < self.ny).then(|| j * self.nx + i)
    }
    /// Label of cell `(i, j)`; `None` outside the grid.
    pub fn get(&self, i: usize, j: usize) -> Option<Cell> {
        self.index(i, j).map(|k| self.cells[k])
    }
    /// Sets the label of cell `(i, j)`; returns `false` (and does nothing) outside the grid.
    pub fn set(&mut self, i: usize, j: usize, cell: Cell) -> bool {
        match self.index(i, j) {
            Some(k) => {
                self.cells[k] = cell;
                true
            }
            None => false,
        }
    }
    /// Number of cells with the given label.
    pub fn count(&self, cell: Cell) -> usize {
        self.cells.iter().filter(|&&c| c == cell).count()
    }
    /// Centre of cell `(i, j)` in metres (no bounds check: any index gives a position).
    pub fn cell_centre(&self, i: usize, j: usize) -> [f64; 2] {
        [
            self.origin[0] + (i as f64 + 0.5) * self.cell_size,
            self.origin[1] + (j as f64 + 0.5) * self.cell_size,
        ]
    }
    /// The solid cells as a boolean mask (row-major), for the baselines.
    pub fn solid_mask(&self) -> Vec<bool> {
        self.cells.iter().map(|&c| c == Cell::Solid).collect()
    }
}

/// Largest number of cells of a grid (2^28 ≈ 2.7·10^8, e.g. 16384 × 16384): beyond it the
/// analysis' working arrays would need more than a few GB, so such grids are refused with
/// an error rather than aborting on allocation.
pub const MAX_CELLS: usize = 1 << 28;

fn checked_len(nx: usize, ny: usize) -> Result<usize> {
    if nx == 0 || ny == 0 {
        return Err(AnalysisError::InvalidGrid(format!(
            "grid dimensions must be positive, got {nx} × {ny}"
        )));
    }
    nx.checked_mul(ny)
        .filter(|&n| n <= MAX_CELLS)
        .ok_or_else(|| {
            AnalysisError::InvalidGrid(format!(
                "grid of {nx} × {ny} cells is larger than the supported 2^28 cells"
            ))
        })
}

/// The grid seen in flow coordinates: `a` counts cells from the inlet side towards the
/// outlet (`0..na`), `t` counts cells across the flow (`0..nt`). Storage is `t·na + a`.
///
/// Every observable is computed in this frame, so one implementation serves the four
/// flow directions.
#[derive(Clone, Debug)]
pub(crate) struct Frame {
    pub na: usize,
    pub nt: usize,
    pub cells: Vec<Cell>,
    pub cell_size: f64,
    pub flow: FlowDirection,
    nx: usize,
    ny: usize,
    origin: [f64; 2],
}

impl Frame {
    pub fn new(grid: &LabelledGrid) -> Self {
        let (nx, ny) = (grid.nx, grid.ny);
        let (na, nt) = match grid.flow {
            FlowDirection::PlusX | FlowDirection::MinusX => (nx, ny),
            FlowDirection::PlusY | FlowDirection::MinusY => (ny, nx),
        };
        let mut cells = vec![Cell::Solid; na * nt];
        match grid.flow {
            FlowDirection::PlusX => cells.copy_from_slice(&grid.cells),
            FlowDirection::MinusX => {
                for j in 0..ny {
                    let row = &grid.cells[j * nx..(j + 1) * nx];
                    let out = &mut cells[j * na..(j + 1) * na];
                    for (a, c) in out.iter_mut().enumerate() {
                        *c = row[nx - 1 - a];
                    }
                }
            }
            FlowDirection::PlusY => {
                for j in 0..ny {
                    for i in 0..nx {
                        cells[i * na + j] = grid.cells[j * nx + i];
                    }
                }
            }
            FlowDirection::MinusY => {
                for j in 0..ny {
                    for i in 0..nx {
                        cells[i * na + (ny - 1 - j)] = grid.cells[j * nx + i];
                    }
                }
            }
        }
        Self {
            na,
            nt,
            cells,
            cell_size: grid.cell_size,
            flow: grid.flow,
            nx,
            ny,
            origin: grid.origin,
        }
    }

    #[inline]
    pub fn idx(&self, a: usize, t: usize) -> usize {
        t * self.na + a
    }

    /// Converts a physical point (metres) into continuous frame coordinates (cells).
    pub fn point_to_frame(&self, p: [f64; 2]) -> [f64; 2] {
        let u = (p[0] - self.origin[0]) / self.cell_size;
        let v = (p[1] - self.origin[1]) / self.cell_size;
        match self.flow {
            FlowDirection::PlusX => [u, v],
            FlowDirection::MinusX => [self.nx as f64 - u, v],
            FlowDirection::PlusY => [v, u],
            FlowDirection::MinusY => [self.ny as f64 - v, u],
        }
    }

    /// Builds a grid (with the original orientation) from frame-ordered cells.
    pub fn to_grid(&self, frame_cells: &[Cell]) -> Result<LabelledGrid> {
        let (nx, ny, na) = (self.nx, self.ny, self.na);
        let mut cells = vec![Cell::Solid; nx * ny];
        for j in 0..ny {
            for i in 0..nx {
                let (a, t) = match self.flow {
                    FlowDirection::PlusX => (i, j),
                    FlowDirection::MinusX => (nx - 1 - i, j),
                    FlowDirection::PlusY => (j, i),
                    FlowDirection::MinusY => (ny - 1 - j, i),
                };
                cells[j * nx + i] = frame_cells[t * na + a];
            }
        }
        LabelledGrid::from_cells(nx, ny, cells, self.origin, self.cell_size, self.flow)
    }

    /// First and last along-lines (`a`) that contain a pore cell; `None` without pores.
    pub fn inlet_outlet(&self) -> Option<(usize, usize)> {
        let has_pore = |a: usize| (0..self.nt).any(|t| self.cells[self.idx(a, t)].is_pore());
        let first = (0..self.na).find(|&a| has_pore(a))?;
        let last = (0..self.na).rev().find(|&a| has_pore(a))?;
        Some((first, last))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(flow: FlowDirection) -> LabelledGrid {
        // 3 × 2 grid, distinct pattern.
        let c = vec![
            Cell::Invading,
            Cell::Defending,
            Cell::Solid,
            Cell::Defending,
            Cell::Invading,
            Cell::Defending,
        ];
        LabelledGrid::from_cells(3, 2, c, [0.0, 0.0], 1.0, flow).unwrap()
    }

    #[test]
    fn frame_round_trips_for_every_direction() {
        for flow in [
            FlowDirection::PlusX,
            FlowDirection::MinusX,
            FlowDirection::PlusY,
            FlowDirection::MinusY,
        ] {
            let g = sample(flow);
            let f = Frame::new(&g);
            let back = f.to_grid(&f.cells).unwrap();
            assert_eq!(back, g, "{flow}");
        }
    }

    #[test]
    fn frame_puts_the_inlet_at_a_zero() {
        // Cell (0,0) is invading; it sits on the inlet side for +x and +y only.
        let g = sample(FlowDirection::MinusX);
        let f = Frame::new(&g);
        // For -x the inlet is the column i = 2: (2,0) is solid, (2,1) defending.
        assert_eq!(f.cells[f.idx(0, 0)], Cell::Solid);
        assert_eq!(f.cells[f.idx(0, 1)], Cell::Defending);
        let g = sample(FlowDirection::MinusY);
        let f = Frame::new(&g);
        assert_eq!((f.na, f.nt), (2, 3));
        // Inlet row j = 1: cells (0,1) D, (1,1) I, (2,1) D.
        assert_eq!(f.cells[f.idx(0, 1)], Cell::Invading);
        // Point mapping: the centre of cell (1,1) maps to a = 0.5, t = 1.5.
        let p = f.point_to_frame(g.cell_centre(1, 1));
        assert!((p[0] - 0.5).abs() < 1e-12 && (p[1] - 1.5).abs() < 1e-12);
    }

    #[test]
    fn bad_grids_are_typed_errors() {
        assert!(matches!(
            LabelledGrid::new(0, 3, Cell::Solid, [0.0; 2], 1.0, FlowDirection::PlusX),
            Err(AnalysisError::InvalidGrid(_))
        ));
        assert!(matches!(
            LabelledGrid::from_cells(
                2,
                2,
                vec![Cell::Solid; 3],
                [0.0; 2],
                1.0,
                FlowDirection::PlusX
            ),
            Err(AnalysisError::InvalidGrid(_))
        ));
        assert!(matches!(
            LabelledGrid::new(2, 2, Cell::Solid, [0.0; 2], -1.0, FlowDirection::PlusX),
            Err(AnalysisError::InvalidOption {
                option: "cell_size",
                ..
            })
        ));
        assert!("z".parse::<FlowDirection>().is_err());
        assert_eq!(
            " -Y ".parse::<FlowDirection>().unwrap(),
            FlowDirection::MinusY
        );
    }
}
