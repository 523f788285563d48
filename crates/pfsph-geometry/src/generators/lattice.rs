//! Regular lattices of circular posts of diameter `d` and throat `t` (gap between
//! neighbouring posts), centre spacing `a = d + t`.
//!
//! - **Square**: columns at x pitch `a`, posts at y pitch `a`. Porosity of the lattice
//!   `1 − π d² / (4 a²)`.
//! - **Staggered**: as square, with every odd column shifted by `a/2` in y (tube-bank
//!   staggering across the flow). The nearest neighbours are in the same column (gap `t`);
//!   the diagonal gap is `a √5 / 2 − d`.
//! - **Hexagonal**: odd columns shifted by `a/2` and the column pitch `a √3 / 2`, so that all
//!   six neighbours are at distance `a` (gap `t`). Porosity `1 − π d² / (2√3 a²)`.
//!
//! Column `i` (0-based) is centred at `x = inlet_manifold + (i + ½)·pitch`, so the porous
//! region `cols · pitch` long holds whole unit cells and the manifold boundaries are mirror
//! lines of the lattice. Exception: when half a pitch is less than the post radius (a
//! hexagonal lattice with `t < 0.155 d`, e.g. the Zhang proportions) the first and last
//! columns are moved to touch the region's ends (`x = inlet_manifold + r + i·pitch`, region
//! `(cols − 1)·pitch + d` long), so that no post enters a manifold; the region's porosity
//! then differs slightly from the lattice porosity.
//!
//! **Side walls** ([`SideWalls`]):
//! - `HalfPosts` (default): the walls lie on the lattice lines through the centres of the
//!   unshifted columns' posts, which become half posts merged with the wall. The domain is
//!   `(rows + 1)·a` wide, `rows` counting the whole posts of an unshifted column. The walls
//!   are mirror lines of the infinite lattice, so the pore space is exactly a periodic cell
//!   repeated (the porous region's porosity equals the lattice porosity), and in a square
//!   lattice every throat, including those between the first whole post and the half posts
//!   on the wall, equals `t`. In staggered and hexagonal lattices the end posts of the
//!   shifted columns stand `t/2` from the wall (half of the mirrored throat).
//! - `Gap`: whole posts only, the outermost posts of the unshifted columns at a gap `t` from
//!   the wall; domain width `rows·a + t`. Shifted columns hold `rows − 1` posts. The pore
//!   space next to the walls then differs from the periodic cell.

use serde::{Deserialize, Serialize};

use crate::error::{invalid, non_negative, positive};
use crate::{Aabb, Circle, Medium, Result, Solid};

/// Arrangement of the posts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LatticeKind {
    /// Square array.
    Square,
    /// Square pitch, odd columns shifted by half a pitch.
    Staggered,
    /// Triangular (hexagonal) array, all neighbours at one pitch.
    Hexagonal,
}

impl LatticeKind {
    fn name(self) -> &'static str {
        match self {
            LatticeKind::Square => "square",
            LatticeKind::Staggered => "staggered",
            LatticeKind::Hexagonal => "hexagonal",
        }
    }
}

/// How the lattice meets the side walls (see the module documentation).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SideWalls {
    /// Walls through post centres; half posts on the walls.
    #[default]
    HalfPosts,
    /// Whole posts, a gap of one throat to the walls.
    Gap,
}

/// A lattice of circular posts (lengths in m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lattice {
    /// Arrangement.
    pub kind: LatticeKind,
    /// Post diameter (m).
    pub diameter: f64,
    /// Gap between neighbouring posts (m).
    pub throat: f64,
    /// Whole posts across an unshifted column (≥ 1).
    pub rows: usize,
    /// Columns of posts along the flow (≥ 1).
    pub cols: usize,
    /// Grain-free length at the inlet (m).
    pub inlet_manifold: f64,
    /// Grain-free length at the outlet (m).
    pub outlet_manifold: f64,
    /// How the posts meet the side walls.
    pub side_walls: SideWalls,
}

impl Lattice {
    /// Centre spacing `a = d + t` (m).
    pub fn spacing(&self) -> f64 {
        self.diameter + self.throat
    }

    /// Column pitch along x (m).
    pub fn column_pitch(&self) -> f64 {
        match self.kind {
            LatticeKind::Hexagonal => self.spacing() * 3f64.sqrt() / 2.0,
            _ => self.spacing(),
        }
    }

    /// Porosity of the infinite lattice.
    pub fn lattice_porosity(&self) -> f64 {
        let r = 0.5 * self.diameter;
        1.0 - std::f64::consts::PI * r * r / (self.column_pitch() * self.spacing())
    }

    /// Width of the domain in y (m).
    pub fn width(&self) -> f64 {
        let a = self.spacing();
        match self.side_walls {
            SideWalls::HalfPosts => (self.rows as f64 + 1.0) * a,
            SideWalls::Gap => self.rows as f64 * a + self.throat,
        }
    }

    /// Distance from the porous region's inlet edge to the first column's centres (m):
    /// half a pitch, or the post radius when half a pitch is less (dense hexagonal
    /// lattices), so that no post enters a manifold.
    pub fn edge_offset(&self) -> f64 {
        (0.5 * self.column_pitch()).max(0.5 * self.diameter)
    }

    /// Length of the porous region in x (m): `cols · pitch`, or
    /// `(cols − 1) · pitch + d` when half a pitch is less than the post radius.
    pub fn porous_length(&self) -> f64 {
        (self.cols as f64 - 1.0) * self.column_pitch() + 2.0 * self.edge_offset()
    }

    fn validate(&self) -> Result<()> {
        positive("diameter", self.diameter)?;
        positive("throat", self.throat)?;
        non_negative("inlet_manifold", self.inlet_manifold)?;
        non_negative("outlet_manifold", self.outlet_manifold)?;
        if self.rows == 0 {
            return Err(invalid("rows", self.rows, "must be at least 1"));
        }
        if self.cols == 0 {
            return Err(invalid("cols", self.cols, "must be at least 1"));
        }
        let posts = self.rows as u128 * self.cols as u128;
        if posts > 10_000_000 {
            return Err(invalid("rows × cols", posts, "at most 1e7 posts"));
        }
        Ok(())
    }

    /// Post centres (m), column by column (x ascending), y ascending within a column.
    pub fn centres(&self) -> Result<Vec<[f64; 2]>> {
        self.validate()?;
        let a = self.spacing();
        let r = 0.5 * self.diameter;
        let t = self.throat;
        let pitch = self.column_pitch();
        let mut out = Vec::new();
        for i in 0..self.cols {
            let x = self.inlet_manifold + self.edge_offset() + i as f64 * pitch;
            let shifted = self.kind != LatticeKind::Square && i % 2 == 1;
            match (self.side_walls, shifted) {
                (SideWalls::HalfPosts, false) => {
                    for j in 0..=self.rows + 1 {
                        out.push([x, j as f64 * a]);
                    }
                }
                (SideWalls::HalfPosts, true) => {
                    for j in 0..=self.rows {
                        out.push([x, (j as f64 + 0.5) * a]);
                    }
                }
                (SideWalls::Gap, false) => {
                    for j in 0..self.rows {
                        out.push([x, t + r + j as f64 * a]);
                    }
                }
                (SideWalls::Gap, true) => {
                    for j in 0..self.rows.saturating_sub(1) {
                        out.push([x, t + r + (j as f64 + 0.5) * a]);
                    }
                }
            }
        }
        Ok(out)
    }

    /// Builds the medium.
    pub fn build(&self) -> Result<Medium> {
        let r = 0.5 * self.diameter;
        self.build_with_radii(|_| r)
    }

    /// Builds the medium with post `k` (in the order of [`Lattice::centres`]) of radius
    /// `radius(k)` instead of `diameter / 2`; the spacing, width and manifolds stay those of
    /// the regular lattice. The caller keeps the posts apart.
    pub fn build_with_radii(&self, radius: impl Fn(usize) -> f64) -> Result<Medium> {
        let centres = self.centres()?;
        let solids = centres
            .iter()
            .enumerate()
            .map(|(k, &c)| Circle::new(c, radius(k)).map(Solid::Circle))
            .collect::<Result<Vec<_>>>()?;
        let length = self.inlet_manifold + self.porous_length() + self.outlet_manifold;
        let domain = Aabb::new(0.0, length, 0.0, self.width());
        let m = Medium::new(domain, self.inlet_manifold, self.outlet_manifold, solids)?
            .with_name(format!(
                "{} lattice {}×{} (d = {} m, t = {} m)",
                self.kind.name(),
                self.rows,
                self.cols,
                crate::units::m(self.diameter),
                crate::units::m(self.throat)
            ))
            .with_note(format!(
                "side walls: {}",
                match self.side_walls {
                    SideWalls::HalfPosts =>
                        "half posts on the walls (walls on lattice mirror lines)",
                    SideWalls::Gap => "whole posts, one throat from the walls",
                }
            ));
        Ok(m)
    }
}
