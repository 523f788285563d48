//! Uniform-grid cell list (Hockney & Eastwood 1988), built by a stable counting sort so that
//! the order of particles inside a cell — and hence every neighbour sum — is deterministic.

use crate::error::CoreError;
use crate::particles::Vector;

/// A uniform grid of cubic cells of edge `size` covering a bounding box.
#[derive(Debug, Clone, PartialEq)]
pub struct CellGrid<const D: usize> {
    /// Lower corner of cell (0, …, 0) (m).
    pub origin: Vector<D>,
    /// Cell edge (m), slightly larger than h so that pairs at exactly h are always in
    /// adjacent cells despite rounding.
    pub size: f64,
    inv_size: f64,
    /// Number of cells along each axis.
    pub dims: [usize; D],
    strides: [usize; D],
}

impl<const D: usize> Default for CellGrid<D> {
    fn default() -> Self {
        Self {
            origin: Vector::<D>::zeros(),
            size: 1.0,
            inv_size: 1.0,
            dims: [1; D],
            strides: [1; D],
        }
    }
}

/// Largest number of cells a grid may have per particle before we conclude that a particle
/// escaped to infinity (a grid that large would exhaust memory).
const MAX_CELLS_PER_PARTICLE: usize = 64;

impl<const D: usize> CellGrid<D> {
    /// Grid over the bounding box `[lo, hi]` with cells of at least `h`.
    pub fn covering(
        lo: Vector<D>,
        hi: Vector<D>,
        h: f64,
        n_particles: usize,
    ) -> Result<Self, CoreError> {
        let size = h * (1.0 + 1e-9);
        let inv_size = 1.0 / size;
        let mut dims = [1usize; D];
        let mut total: usize = 1;
        let limit = MAX_CELLS_PER_PARTICLE * n_particles.max(1) + (1 << 16);
        for a in 0..D {
            let extent = (hi[a] - lo[a]).max(0.0);
            let cells = (extent * inv_size).floor() + 1.0;
            if !cells.is_finite() || cells > limit as f64 {
                return Err(CoreError::InvalidParameter {
                    name: "particle extent".into(),
                    value: format!("{extent:e} m along axis {a}"),
                    expected: format!(
                        "a bounded cloud: {cells:e} cells of {size:e} m would be needed (a particle escaped?)"
                    ),
                });
            }
            dims[a] = cells as usize;
            total = total.saturating_mul(dims[a]);
        }
        if total > limit {
            return Err(CoreError::InvalidParameter {
                name: "particle extent".into(),
                value: format!("{total} cells"),
                expected: format!(
                    "at most {limit} cells for {n_particles} particles (a particle escaped?)"
                ),
            });
        }
        let mut strides = [1usize; D];
        for a in 1..D {
            strides[a] = strides[a - 1] * dims[a - 1];
        }
        Ok(Self {
            origin: lo,
            size,
            inv_size,
            dims,
            strides,
        })
    }

    /// Total number of cells.
    pub fn n_cells(&self) -> usize {
        self.dims.iter().product()
    }

    /// Integer cell coordinates of a position (clamped into the grid).
    #[inline(always)]
    pub fn coords(&self, x: &Vector<D>) -> [usize; D] {
        let mut c = [0usize; D];
        for a in 0..D {
            // Truncation of the clamped value: the same cell as `floor` for every input
            // (negative, NaN → 0; beyond the grid → the last cell), without the libm call
            // that `floor` is on baseline x86-64 (no SSE4.1 `roundsd`).
            let f = ((x[a] - self.origin[a]) * self.inv_size).max(0.0);
            c[a] = (f as usize).min(self.dims[a] - 1);
        }
        c
    }

    /// Linear cell index of a position.
    #[inline(always)]
    pub fn index(&self, x: &Vector<D>) -> usize {
        let c = self.coords(x);
        self.linear(&c)
    }

    /// Linear index of integer coordinates.
    #[inline(always)]
    pub fn linear(&self, c: &[usize; D]) -> usize {
        let mut k = 0;
        for a in 0..D {
            k += c[a] * self.strides[a];
        }
        k
    }

    /// Calls `f(cell)` for the 3^D cells around (and including) cell coordinates `c`, in a
    /// fixed order, skipping cells outside the grid.
    #[inline(always)]
    pub fn for_each_adjacent(&self, c: &[usize; D], mut f: impl FnMut(usize)) {
        let mut off = [0usize; D]; // each in 0..3, meaning −1, 0, +1
        'outer: loop {
            let mut k = 0;
            let mut inside = true;
            for a in 0..D {
                let v = c[a] + off[a];
                if v == 0 || v > self.dims[a] {
                    inside = false;
                    break;
                }
                k += (v - 1) * self.strides[a];
            }
            if inside {
                f(k);
            }
            // Odometer increment.
            for a in 0..D {
                off[a] += 1;
                if off[a] < 3 {
                    continue 'outer;
                }
                off[a] = 0;
            }
            break;
        }
    }
}

/// Particles sorted by cell: the particles of cell `c` are
/// `order[start[c] as usize .. start[c + 1] as usize]`, in increasing index order.
#[derive(Debug, Clone, Default)]
pub struct CellList<const D: usize> {
    /// The grid.
    pub grid: CellGrid<D>,
    /// Start offsets into `order`, one per cell plus one.
    pub start: Vec<u32>,
    /// Particle indices sorted by cell (stable).
    pub order: Vec<u32>,
    /// Cell of each particle.
    pub cell: Vec<u32>,
}

impl<const D: usize> CellList<D> {
    /// Rebuild for `pos` on a grid covering them (no allocation once capacities suffice).
    pub fn build(&mut self, pos: &[Vector<D>], h: f64) -> Result<(), CoreError> {
        let (lo, hi) = bounding_box(pos);
        self.grid = CellGrid::covering(lo, hi, h, pos.len())?;
        self.bin(pos);
        Ok(())
    }

    /// Rebuild on a given grid (positions must lie inside it; they are clamped otherwise).
    pub fn bin(&mut self, pos: &[Vector<D>]) {
        let nc = self.grid.n_cells();
        self.start.clear();
        self.start.resize(nc + 1, 0);
        self.cell.clear();
        self.cell
            .extend(pos.iter().map(|x| self.grid.index(x) as u32));
        for &c in &self.cell {
            self.start[c as usize + 1] += 1;
        }
        for c in 0..nc {
            self.start[c + 1] += self.start[c];
        }
        self.order.clear();
        self.order.resize(pos.len(), 0);
        // Stable placement: use the `start` array as a running cursor, then restore it.
        for (i, &c) in self.cell.iter().enumerate() {
            let slot = &mut self.start[c as usize];
            self.order[*slot as usize] = i as u32;
            *slot += 1;
        }
        for c in (1..=nc).rev() {
            self.start[c] = self.start[c - 1];
        }
        self.start[0] = 0;
    }

    /// Particle indices in cell `c`.
    #[inline(always)]
    pub fn cell_particles(&self, c: usize) -> &[u32] {
        &self.order[self.start[c] as usize..self.start[c + 1] as usize]
    }
}

/// Component-wise bounding box of a point set (zero box when empty).
pub fn bounding_box<const D: usize>(pos: &[Vector<D>]) -> (Vector<D>, Vector<D>) {
    if pos.is_empty() {
        return (Vector::<D>::zeros(), Vector::<D>::zeros());
    }
    let mut lo = pos[0];
    let mut hi = pos[0];
    for x in pos {
        for a in 0..D {
            lo[a] = lo[a].min(x[a]);
            hi[a] = hi[a].max(x[a]);
        }
    }
    (lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counting_sort_is_stable_and_complete() {
        let pos: Vec<Vector<2>> = (0..50)
            .map(|i| Vector::<2>::new(((i * 7) % 11) as f64 * 0.3, ((i * 3) % 5) as f64 * 0.7))
            .collect();
        let mut cl = CellList::default();
        cl.build(&pos, 1.0).unwrap();
        assert_eq!(cl.order.len(), 50);
        let mut seen = [false; 50];
        for c in 0..cl.grid.n_cells() {
            let ps = cl.cell_particles(c);
            for w in ps.windows(2) {
                assert!(w[0] < w[1], "stable order inside a cell");
            }
            for &p in ps {
                assert_eq!(cl.grid.index(&pos[p as usize]), c);
                seen[p as usize] = true;
            }
        }
        assert!(seen.iter().all(|&s| s));
    }

    #[test]
    fn adjacent_cells_3d() {
        let g = CellGrid::<3>::covering(
            Vector::<3>::zeros(),
            Vector::<3>::new(3.5, 3.5, 3.5),
            1.0,
            10,
        )
        .unwrap();
        let mut n = 0;
        g.for_each_adjacent(&[1, 1, 1], |_| n += 1);
        assert_eq!(n, 27);
        let mut corner = 0;
        g.for_each_adjacent(&[0, 0, 0], |_| corner += 1);
        assert_eq!(corner, 8);
    }

    #[test]
    fn escaped_particle_is_an_error_not_an_allocation() {
        let pos = vec![Vector::<2>::zeros(), Vector::<2>::new(1e30, 0.0)];
        let mut cl = CellList::default();
        assert!(cl.build(&pos, 1.0).is_err());
    }
}
