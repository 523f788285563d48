//! The default micromodel, after Zhang, Oostrom, Wietsma, Grate & Warner (2011),
//! "Influence of viscous and capillary forces on immiscible fluid displacement: pore-scale
//! experimental study in a water-wet micromodel demonstrating viscous and capillary
//! fingering", Energy & Fuels 25, 3493–3505: a homogeneous square array of circular posts,
//! 300 µm in diameter with 40 µm throats (340 µm centre spacing), porosity
//! `1 − π·150²/340² ≈ 0.3886`.
//!
//! The preset builds a subdomain of `rows` whole posts across × `cols` columns along the
//! flow as a [`Lattice`] of kind square with [`SideWalls::HalfPosts`]: half posts on both
//! side walls, so the walls are mirror lines of the array, the pore space is the periodic
//! cell repeated, every throat (also between the outer whole posts and the half posts on the
//! wall) is 40 µm, and the porous region's porosity is exactly the array's. Inlet and outlet
//! manifolds are grain-free strips, one centre spacing long by default.
//!
//! **Scaling.** `scale` multiplies every length (diameter, throat, spacing, manifolds);
//! `throat`, when given, replaces the scaled throat (m) and so changes the spacing and the
//! porosity; `manifold` (m) replaces the default manifold length. The default resolution is
//! `dx = throat / 8` (5 µm unscaled: 68 lattice spacings per post spacing).
//!
//! **Disorder** (`post_jitter`, default 0): each post's diameter is multiplied by
//! `1 + post_jitter · u`, `u` uniform in [−1, 1) from one `Pcg64` stream seeded with `seed`,
//! post by post in the order of [`Lattice::centres`]; the centres stay on the lattice, so
//! the throats vary between `t − post_jitter·d` and `t + post_jitter·d`. The published
//! micromodel is homogeneous; a perfectly regular lattice fed uniformly from a manifold is
//! a degenerate case for drainage (every throat across the flow has the same entry
//! pressure, nothing selects one channel over another), whereas the etched micromodels of
//! Lenormand, Touboul & Zarcone (1988) had throats of random widths and real etching leaves
//! small variations. `post_jitter · d` must stay below `t / 2`, so that no throat closes to
//! less than half its regular width.
//!
//! What differs from the published micromodel is returned as notes on the medium (and so
//! in reports): the subdomain size, the half posts, the manifolds' shape, any scaling, any
//! disorder, and that the model is 2D (the etch depth and the 3D flow in the gaps are not
//! represented).

use rand::SeedableRng;
use rand_pcg::Pcg64;

use super::size_distribution::uniform;
use super::{Lattice, LatticeKind, SideWalls};
use crate::error::{invalid, positive};

use crate::{Medium, Result};

/// Post diameter of the published micromodel (m).
pub const POST_DIAMETER: f64 = 300e-6;
/// Throat (gap between neighbouring posts) of the published micromodel (m).
pub const THROAT: f64 = 40e-6;

/// The Zhang et al. (2011) micromodel preset (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Zhang2011 {
    /// Whole posts across the channel (≥ 1); half posts line both walls in addition.
    pub rows: usize,
    /// Columns of posts along the flow (≥ 1).
    pub cols: usize,
    /// Factor on every length (> 0).
    pub scale: f64,
    /// Throat override (m), applied after scaling.
    pub throat: Option<f64>,
    /// Manifold length override (m), both ends; default one centre spacing.
    pub manifold: Option<f64>,
    /// Relative spread of the post diameters, uniform in `[−post_jitter, post_jitter)`
    /// (0: the published, homogeneous array).
    pub post_jitter: f64,
    /// Seed of the post-diameter disorder.
    pub seed: u64,
}

impl Default for Zhang2011 {
    /// 5 rows × 10 columns, unscaled.
    fn default() -> Self {
        Self {
            rows: 5,
            cols: 10,
            scale: 1.0,
            throat: None,
            manifold: None,
            post_jitter: 0.0,
            seed: 0,
        }
    }
}

impl Zhang2011 {
    /// Porosity of the published micromodel's post array, `1 − π·150²/340²`.
    pub fn published_porosity() -> f64 {
        1.0 - std::f64::consts::PI * 150.0 * 150.0 / (340.0 * 340.0)
    }

    /// Post diameter after scaling (m).
    pub fn diameter(&self) -> f64 {
        POST_DIAMETER * self.scale
    }

    /// Throat after scaling and override (m).
    pub fn throat(&self) -> f64 {
        self.throat.unwrap_or(THROAT * self.scale)
    }

    /// Default lattice spacing for sampling: `throat / 8` (m).
    pub fn default_dx(&self) -> f64 {
        self.throat() / 8.0
    }

    /// The lattice this preset builds.
    pub fn lattice(&self) -> Result<Lattice> {
        if !(self.scale.is_finite() && self.scale > 0.0) {
            return Err(invalid(
                "scale",
                self.scale,
                "must be a positive, finite factor",
            ));
        }
        if let Some(t) = self.throat {
            positive("throat", t)?;
        }
        if let Some(m) = self.manifold
            && !(m.is_finite() && m >= 0.0)
        {
            return Err(invalid(
                "manifold",
                m,
                "must be a non-negative, finite length in metres",
            ));
        }
        let d = self.diameter();
        let t = self.throat();
        let manifold = self.manifold.unwrap_or(d + t);
        Ok(Lattice {
            kind: LatticeKind::Square,
            diameter: d,
            throat: t,
            rows: self.rows,
            cols: self.cols,
            inlet_manifold: manifold,
            outlet_manifold: manifold,
            side_walls: SideWalls::HalfPosts,
        })
    }

    /// Post diameters (m), in the order of [`Lattice::centres`] (see the module
    /// documentation for the disorder).
    pub fn post_diameters(&self) -> Result<Vec<f64>> {
        let lat = self.lattice()?;
        let j = self.post_jitter;
        if !(j.is_finite() && j >= 0.0 && j * lat.diameter < 0.5 * lat.throat) {
            return Err(invalid(
                "post_jitter",
                j,
                format!(
                    "must be ≥ 0 with post_jitter × diameter below half the throat ({} m / {} m = {:.4})",
                    crate::units::m(0.5 * lat.throat),
                    crate::units::m(lat.diameter),
                    0.5 * lat.throat / lat.diameter
                ),
            ));
        }
        let n = lat.centres()?.len();
        let mut rng = Pcg64::seed_from_u64(self.seed);
        Ok((0..n)
            .map(|_| lat.diameter * (1.0 + j * (2.0 * uniform(&mut rng) - 1.0)))
            .collect())
    }

    /// Builds the medium, with notes on what differs from the published micromodel.
    pub fn build(&self) -> Result<Medium> {
        let lat = self.lattice()?;
        let diameters = self.post_diameters()?;
        let mut m = lat
            .build_with_radii(|k| 0.5 * diameters[k])?
            .with_name(format!(
                "zhang2011 {}×{} posts, scale {}",
                self.rows, self.cols, self.scale
            ))
            .with_note(format!(
                "Zhang et al. (2011) micromodel: square array of 300 µm posts, 40 µm throats, 340 µm spacing, porosity {:.5}",
                Self::published_porosity()
            ))
            .with_note(format!(
                "subdomain of {} whole posts across (plus half posts on both side walls) × {} columns, instead of the full micromodel",
                self.rows, self.cols
            ))
            .with_note(format!(
                "inlet and outlet manifolds are grain-free rectangular strips of {} m (the published manifolds are not reproduced)",
                crate::units::m(lat.inlet_manifold)
            ))
            .with_note("2D model: the micromodel's etch depth and the flow across it are not represented");
        if self.scale != 1.0 {
            m = m.with_note(format!(
                "all lengths scaled by {}: post diameter {} m, throat {} m",
                self.scale,
                crate::units::m(lat.diameter),
                crate::units::m(THROAT * self.scale)
            ));
        }
        if self.post_jitter > 0.0 {
            let (lo, hi) = diameters
                .iter()
                .fold((f64::INFINITY, 0.0f64), |(lo, hi), &d| {
                    (lo.min(d), hi.max(d))
                });
            m = m.with_note(format!(
                "disordered: post diameters × (1 ± {}) uniform, seed {} ({} to {} m); the published array is homogeneous",
                self.post_jitter,
                self.seed,
                crate::units::m(lo),
                crate::units::m(hi)
            ));
        }
        if let Some(t) = self.throat {
            m = m.with_note(format!(
                "throat overridden to {} m (published 40 µm × scale = {} m); spacing {} m, array porosity {:.5}",
                crate::units::m(t),
                crate::units::m(THROAT * self.scale),
                crate::units::m(lat.spacing()),
                lat.lattice_porosity()
            ));
        }
        Ok(m)
    }
}
