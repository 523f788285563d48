//! Fixed-stride neighbour list: row i holds the indices j ≠ i with r_ij ≤ h, in the
//! deterministic order of the cell scan. Built once per step (during the number-density pass)
//! and reused by every later pair pass of that step (Domínguez, Crespo & Gómez-Gesteira 2011
//! measure the same reuse as the main saving of a CPU SPH code).
//!
//! A row keeps at most `stride − 1` neighbours: the last slot is the landing place of the
//! branch-free compaction in the scan (every candidate is written at the current count, which
//! only advances for a neighbour), so a row that reaches `stride` entries counts as an
//! overflow and the list is rebuilt with a larger stride.

use crate::physics::CHUNK;

/// Neighbour list with a fixed row capacity (`stride`), grown when a row overflows.
#[derive(Debug, Clone, Default)]
pub struct NeighbourList {
    /// Capacity of each row.
    pub stride: usize,
    /// Number of neighbours in each row.
    pub count: Vec<u32>,
    /// Row-major neighbour indices, `stride` slots per row.
    pub index: Vec<u32>,
    /// Per-chunk scratch of the scan: squared distances of the row being built
    /// (`stride + SCRATCH_PAD` per chunk of [`CHUNK`] rows).
    pub(crate) scratch: Vec<f64>,
}

/// Extra scratch slots per chunk beyond the stride (room for lane padding).
pub(crate) const SCRATCH_PAD: usize = 8;

impl NeighbourList {
    /// Make room for `rows` rows of `stride` (keeps allocations when they suffice).
    pub fn reset(&mut self, rows: usize, stride: usize) {
        self.stride = stride;
        self.count.clear();
        self.count.resize(rows, 0);
        let need = rows * stride;
        if self.index.len() < need {
            self.index.resize(need, 0);
        }
        let scratch = rows.div_ceil(CHUNK) * (stride + SCRATCH_PAD);
        if self.scratch.len() < scratch {
            self.scratch.resize(scratch, 0.0);
        }
    }

    /// Neighbours of row `i`.
    #[inline(always)]
    pub fn row(&self, i: usize) -> &[u32] {
        let s = i * self.stride;
        &self.index[s..s + self.count[i] as usize]
    }

    /// Total number of stored pairs (directed).
    pub fn pairs(&self) -> usize {
        self.count.iter().map(|&c| c as usize).sum()
    }
}
