//! Neighbour search: a cell list with cell size ≥ h over owned particles plus periodic ghost
//! copies (the halo), a fixed-stride neighbour list reused by every pair pass of a step, and
//! the naive O(N²) search kept as the test oracle.
//!
//! Two particles are neighbours when r_ij ≤ h (pairs at exactly the cut-off included; all
//! kernels and the pair-wise force vanish there, so the choice only matters for the oracle).

mod cell_list;
mod halo;
pub mod naive;
mod neighbour_list;
mod sorted_cells;

pub use cell_list::{CellGrid, CellList};
pub use halo::Halo;
pub use neighbour_list::NeighbourList;
pub(crate) use neighbour_list::SCRATCH_PAD;
pub use sorted_cells::{DEFAULT_CELLS_PER_H, SortedCells};
