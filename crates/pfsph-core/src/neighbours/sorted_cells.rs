//! Cell-sorted storage for the pair passes: every step the owned particles are reordered by
//! cell (a stable counting sort, so the order is deterministic), the periodic halo is
//! appended and sorted by cell too, and each cell records where its owned and its ghost
//! particles start. Cells are numbered with axis 0 fastest, so the three cells of a row
//! (x − 1, x, x + 1) are consecutive and their particles form one contiguous index range:
//! a neighbour scan visits 3^(D−1) rows × 2 contiguous ranges, with no index indirection.
//!
//! Reordering every step costs one gather of the particle arrays (O(N), about 100 bytes a
//! particle) and keeps neighbours close in memory for every pass.
//!
//! **Sub-cells.** The cell edge is h/k for `k = cells_per_h` (1, 2 or 3), and a scan visits
//! the (2k + 1)^D cells around a particle's own: (2k + 1)^(D−1) rows of 2k + 1 consecutive
//! cells. Candidates then cover an area of ((2k + 1)/k)² h² in 2D: 9h² for k = 1, 6.25h² for
//! k = 2, 5.4h² for k = 3, against the πh² that holds the neighbours (the half-cell grid of
//! e.g. Domínguez, Crespo & Gómez-Gesteira 2011, Comput. Phys. Commun. 182, 1980). Smaller
//! cells mean fewer candidates but more, shorter ranges; `DEFAULT_CELLS_PER_H` is the
//! measured best (docs/benchmarks.md).

use super::cell_list::{CellGrid, bounding_box};
use super::halo::Halo;
use crate::domain::Domain;
use crate::error::CoreError;
use crate::particles::{Particles, Vector};
use std::ops::Range;

/// Cells per support radius used unless [`SortedCells::set_cells_per_h`] says otherwise.
pub const DEFAULT_CELLS_PER_H: usize = 2;

/// See the module documentation.
#[derive(Debug, Clone)]
pub struct SortedCells<const D: usize> {
    /// The grid.
    pub grid: CellGrid<D>,
    /// Cells per support radius k (cell edge h/k).
    cells_per_h: usize,
    /// First owned particle of each cell (absolute index), one per cell plus one.
    owned_start: Vec<u32>,
    /// First ghost particle of each cell (absolute index), one per cell plus one.
    halo_start: Vec<u32>,
    cell: Vec<u32>,
    order: Vec<u32>,
    counts: Vec<u32>,
    cursor: Vec<u32>,
    ghost_src: Vec<u32>,
}

impl<const D: usize> Default for SortedCells<D> {
    fn default() -> Self {
        Self {
            grid: CellGrid::default(),
            cells_per_h: DEFAULT_CELLS_PER_H,
            owned_start: Vec::new(),
            halo_start: Vec::new(),
            cell: Vec::new(),
            order: Vec::new(),
            counts: Vec::new(),
            cursor: Vec::new(),
            ghost_src: Vec::new(),
        }
    }
}

impl<const D: usize> SortedCells<D> {
    /// Cells per support radius k (cell edge h/k): 1, 2 or 3 (clamped). Takes effect at the
    /// next [`SortedCells::rebuild`].
    pub fn set_cells_per_h(&mut self, k: usize) {
        self.cells_per_h = k.clamp(1, 3);
    }

    /// Cells per support radius.
    pub fn cells_per_h(&self) -> usize {
        self.cells_per_h
    }

    /// Sort the owned particles of `p` by cell, append and sort the halo of
    /// `domain`'s periodic axes, and fill the cell starts. `p` must hold owned particles only.
    pub fn rebuild(
        &mut self,
        p: &mut Particles<D>,
        halo: &mut Halo,
        domain: &Domain<D>,
        h: f64,
        scratch: &mut Particles<D>,
    ) -> Result<(), CoreError> {
        let n_owned = p.len();
        let (mut lo, mut hi) = bounding_box(&p.pos);
        for a in 0..D {
            if domain.periodic[a] {
                lo[a] = lo[a].min(domain.min[a] - h);
                hi[a] = hi[a].max(domain.max[a] + h);
            }
        }
        self.grid = CellGrid::covering(lo, hi, h / self.cells_per_h as f64, n_owned)?;
        // Owned particles.
        let nc = self.grid.n_cells();
        self.sort_range(&p.pos[..n_owned], 0);
        p.permute(&self.order, scratch);
        fill_starts(&mut self.owned_start, &self.counts, 0);
        // Halo.
        halo.build(p, domain, h);
        let n = p.len();
        if n > n_owned {
            self.sort_range(&p.pos[n_owned..n], n_owned);
            p.permute_tail(n_owned, &self.order, scratch);
            // Keep the ghost → source map in step with the new ghost order.
            self.ghost_src.clear();
            self.ghost_src
                .extend(self.order.iter().map(|&o| halo.src[o as usize - n_owned]));
            std::mem::swap(&mut halo.src, &mut self.ghost_src);
        } else {
            self.counts.clear();
            self.counts.resize(nc, 0);
        }
        fill_starts(&mut self.halo_start, &self.counts, n_owned as u32);
        Ok(())
    }

    /// Counting sort of `pos` by cell into `self.order` (absolute indices offset by `base`),
    /// leaving the per-cell counts in `self.counts`. No allocation once warm.
    fn sort_range(&mut self, pos: &[Vector<D>], base: usize) {
        let nc = self.grid.n_cells();
        self.counts.clear();
        self.counts.resize(nc, 0);
        self.cell.clear();
        self.cell
            .extend(pos.iter().map(|x| self.grid.index(x) as u32));
        for &c in &self.cell {
            self.counts[c as usize] += 1;
        }
        self.cursor.clear();
        let mut acc = 0u32;
        for &n in &self.counts {
            self.cursor.push(acc);
            acc += n;
        }
        self.order.clear();
        self.order.resize(pos.len(), 0);
        for (i, &c) in self.cell.iter().enumerate() {
            let slot = &mut self.cursor[c as usize];
            self.order[*slot as usize] = (base + i) as u32;
            *slot += 1;
        }
    }

    /// Calls `f(range)` for every contiguous index range of particles in the (2k + 1)^D cells
    /// around `x`: per row of 2k + 1 cells along axis 0, first the owned range, then the
    /// ghost range (empty ranges skipped). The order is fixed.
    #[inline(always)]
    pub fn for_each_range(&self, x: &Vector<D>, mut f: impl FnMut(Range<usize>)) {
        let k = self.cells_per_h;
        let c = self.grid.coords(x);
        let x0 = c[0].saturating_sub(k);
        let x1 = (c[0] + k).min(self.grid.dims[0] - 1);
        // Odometer over the offsets of axes 1..D (each −k..=k, stored as 0..=2k).
        let mut off = [0usize; D];
        'rows: loop {
            let mut row = [0usize; D];
            let mut inside = true;
            for a in 1..D {
                let v = c[a] + off[a];
                if v < k || v - k >= self.grid.dims[a] {
                    inside = false;
                    break;
                }
                row[a] = v - k;
            }
            if inside {
                row[0] = x0;
                let first = self.grid.linear(&row);
                let last = first + (x1 - x0);
                let (a, b) = (
                    self.owned_start[first] as usize,
                    self.owned_start[last + 1] as usize,
                );
                if b > a {
                    f(a..b);
                }
                let (a, b) = (
                    self.halo_start[first] as usize,
                    self.halo_start[last + 1] as usize,
                );
                if b > a {
                    f(a..b);
                }
            }
            for a in 1..D {
                off[a] += 1;
                if off[a] <= 2 * k {
                    continue 'rows;
                }
                off[a] = 0;
            }
            break;
        }
    }
}

fn fill_starts(starts: &mut Vec<u32>, counts: &[u32], base: u32) {
    starts.clear();
    starts.reserve(counts.len() + 1);
    let mut acc = base;
    starts.push(acc);
    for &c in counts {
        acc += c;
        starts.push(acc);
    }
}
