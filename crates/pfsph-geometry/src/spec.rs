//! Serde specifications of media, to embed in scene files (TOML or JSON).
//!
//! A [`MediumSpec`] is a table with `kind` and the generator's parameters; unknown keys are
//! rejected. All lengths are in metres. Example (TOML):
//!
//! ```toml
//! [medium]
//! kind = "zhang2011"   # square array of 300 µm posts, 40 µm throats
//! rows = 5             # whole posts across (half posts line both walls)
//! cols = 10            # columns along the flow
//! scale = 1.0          # factor on every length
//! # throat = 40e-6     # optional override (m), after scaling
//! # manifold = 340e-6  # optional manifold length (m), default one spacing
//! ```
//!
//! | kind | keys (defaults) |
//! |---|---|
//! | `zhang2011` | `rows` (5), `cols` (10), `scale` (1), `throat` (none), `manifold` (one spacing), `post_jitter` (0: homogeneous; relative spread of the post diameters), `seed` (0) |
//! | `square`, `staggered`, `hexagonal` | `diameter`, `throat`, `rows`, `cols`, `inlet_manifold` / `outlet_manifold` (one spacing `diameter + throat`), `side_walls` (`"half_posts"` or `"gap"`, default `"half_posts"`) |
//! | `random` | `length`, `width`, `diameter` (a table with `distribution = "fixed"` and `diameter`, `"uniform"` with `min`, `max`, or `"lognormal"` with `median`, `sigma`, `min`, `max`), `min_throat`, `porosity`, `seed`, `inlet_manifold` (0), `outlet_manifold` (0), `attempts_per_grain` (10000) |
//! | `image` | `path` (relative to the scene's folder), `pixel_size`, `solid` (`"black"` or `"white"`, default `"black"`), `inlet_manifold` (0), `outlet_manifold` (0) |
//! | `shapes` | `length`, `width` (domain `[0, length] × [0, width]`), `inlet_manifold` (0), `outlet_manifold` (0), `solids`: a list of tables with `shape = "circle"` (`center`, `radius`), `"rectangle"` (`min`, `max`), `"polygon"` (`vertices`), `"union"` / `"intersection"` (`of`: a list), `"difference"` (`base`, `minus`) |

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::error::{GeometryError, positive};
use crate::generators::{
    Lattice, LatticeKind, RandomPacking, SideWalls, SizeDistribution, Zhang2011, medium_from_mask,
};
use crate::image_import::{SolidColour, mask_from_png_file};
use crate::{Aabb, Circle, Medium, Polygon, Rectangle, Result, Solid};

/// A medium, tagged by `kind` (see the module documentation).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase", deny_unknown_fields)]
pub enum MediumSpec {
    /// The Zhang et al. (2011) micromodel preset.
    Zhang2011(Zhang2011Spec),
    /// Square lattice of posts.
    Square(LatticeSpec),
    /// Staggered lattice of posts.
    Staggered(LatticeSpec),
    /// Hexagonal lattice of posts.
    Hexagonal(LatticeSpec),
    /// Seeded random packing.
    Random(RandomSpec),
    /// Binary image.
    Image(ImageSpec),
    /// Explicit shapes.
    Shapes(ShapesSpec),
}

/// `kind = "zhang2011"`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Zhang2011Spec {
    /// Whole posts across (default 5).
    #[serde(default = "default_rows")]
    pub rows: usize,
    /// Columns along the flow (default 10).
    #[serde(default = "default_cols")]
    pub cols: usize,
    /// Factor on every length (default 1).
    #[serde(default = "one")]
    pub scale: f64,
    /// Throat override (m).
    #[serde(default)]
    pub throat: Option<f64>,
    /// Manifold length (m), default one centre spacing.
    #[serde(default)]
    pub manifold: Option<f64>,
    /// Relative spread of the post diameters (default 0: homogeneous).
    #[serde(default)]
    pub post_jitter: f64,
    /// Seed of the disorder (default 0).
    #[serde(default)]
    pub seed: u64,
}

fn default_rows() -> usize {
    5
}
fn default_cols() -> usize {
    10
}
fn one() -> f64 {
    1.0
}
fn default_attempts() -> u32 {
    10_000
}

/// `kind = "square" | "staggered" | "hexagonal"`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LatticeSpec {
    /// Post diameter (m).
    pub diameter: f64,
    /// Gap between neighbouring posts (m).
    pub throat: f64,
    /// Whole posts across an unshifted column.
    pub rows: usize,
    /// Columns along the flow.
    pub cols: usize,
    /// Inlet manifold (m), default one spacing.
    #[serde(default)]
    pub inlet_manifold: Option<f64>,
    /// Outlet manifold (m), default one spacing.
    #[serde(default)]
    pub outlet_manifold: Option<f64>,
    /// How posts meet the side walls.
    #[serde(default)]
    pub side_walls: SideWalls,
}

/// `kind = "random"`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RandomSpec {
    /// Porous region length (m).
    pub length: f64,
    /// Domain width (m).
    pub width: f64,
    /// Grain diameters.
    pub diameter: SizeDistribution,
    /// Minimum gap (m).
    pub min_throat: f64,
    /// Target porosity.
    pub porosity: f64,
    /// Seed.
    pub seed: u64,
    /// Inlet manifold (m), default 0.
    #[serde(default)]
    pub inlet_manifold: f64,
    /// Outlet manifold (m), default 0.
    #[serde(default)]
    pub outlet_manifold: f64,
    /// Attempts per grain, default 10 000.
    #[serde(default = "default_attempts")]
    pub attempts_per_grain: u32,
}

/// `kind = "image"`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ImageSpec {
    /// PNG file, relative to the scene's folder unless absolute.
    pub path: PathBuf,
    /// Side of one pixel (m).
    pub pixel_size: f64,
    /// Which colour is solid (default black).
    #[serde(default)]
    pub solid: SolidColour,
    /// Inlet manifold (m), default 0.
    #[serde(default)]
    pub inlet_manifold: f64,
    /// Outlet manifold (m), default 0.
    #[serde(default)]
    pub outlet_manifold: f64,
}

/// `kind = "shapes"`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShapesSpec {
    /// Domain length in x, manifolds included (m).
    pub length: f64,
    /// Domain width in y (m).
    pub width: f64,
    /// Inlet manifold (m), default 0.
    #[serde(default)]
    pub inlet_manifold: f64,
    /// Outlet manifold (m), default 0.
    #[serde(default)]
    pub outlet_manifold: f64,
    /// The solids.
    #[serde(default)]
    pub solids: Vec<ShapeSpec>,
}

/// A shape, tagged by `shape`. Coordinates in m.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "shape", rename_all = "lowercase", deny_unknown_fields)]
pub enum ShapeSpec {
    /// Disc.
    Circle {
        /// Centre (m).
        center: [f64; 2],
        /// Radius (m).
        radius: f64,
    },
    /// Axis-aligned rectangle.
    Rectangle {
        /// Lower-left corner (m).
        min: [f64; 2],
        /// Upper-right corner (m).
        max: [f64; 2],
    },
    /// Simple polygon.
    Polygon {
        /// Vertices (m).
        vertices: Vec<[f64; 2]>,
    },
    /// Union.
    Union {
        /// Members.
        of: Vec<ShapeSpec>,
    },
    /// Intersection.
    Intersection {
        /// Members.
        of: Vec<ShapeSpec>,
    },
    /// `base` minus `minus`.
    Difference {
        /// Solid to cut from.
        base: Box<ShapeSpec>,
        /// Solid to remove.
        minus: Box<ShapeSpec>,
    },
}

/// Prefixes the key of an [`GeometryError::InvalidParameter`] with `prefix.`.
fn prefixed(prefix: &str) -> impl Fn(GeometryError) -> GeometryError + '_ {
    move |e| match e {
        GeometryError::InvalidParameter { key, value, reason } => GeometryError::InvalidParameter {
            key: format!("{prefix}.{key}"),
            value,
            reason,
        },
        other => other,
    }
}

impl ShapeSpec {
    /// Builds the solid; `key` names it in messages (e.g. `solids[2]`).
    pub fn build(&self, key: &str) -> Result<Solid> {
        let solid = match self {
            ShapeSpec::Circle { center, radius } => {
                Solid::Circle(Circle::new(*center, *radius).map_err(prefixed(key))?)
            }
            ShapeSpec::Rectangle { min, max } => {
                Solid::Rectangle(Rectangle::new(*min, *max).map_err(prefixed(key))?)
            }
            ShapeSpec::Polygon { vertices } => {
                Solid::Polygon(Polygon::new(vertices).map_err(prefixed(key))?)
            }
            ShapeSpec::Union { of } | ShapeSpec::Intersection { of } => {
                let parts = of
                    .iter()
                    .enumerate()
                    .map(|(i, s)| s.build(&format!("{key}.of[{i}]")))
                    .collect::<Result<Vec<_>>>()?;
                if matches!(self, ShapeSpec::Union { .. }) {
                    Solid::Union(parts)
                } else {
                    Solid::Intersection(parts)
                }
            }
            ShapeSpec::Difference { base, minus } => Solid::Difference(
                Box::new(base.build(&format!("{key}.base"))?),
                Box::new(minus.build(&format!("{key}.minus"))?),
            ),
        };
        solid.validate(key)?;
        Ok(solid)
    }
}

impl LatticeSpec {
    fn lattice(&self, kind: LatticeKind) -> Lattice {
        let a = self.diameter + self.throat;
        Lattice {
            kind,
            diameter: self.diameter,
            throat: self.throat,
            rows: self.rows,
            cols: self.cols,
            inlet_manifold: self.inlet_manifold.unwrap_or(a),
            outlet_manifold: self.outlet_manifold.unwrap_or(a),
            side_walls: self.side_walls,
        }
    }
}

impl MediumSpec {
    /// Builds and validates the medium; relative image paths are resolved against
    /// `base_dir` (the scene file's folder).
    pub fn build(&self, base_dir: &Path) -> Result<Medium> {
        match self {
            MediumSpec::Zhang2011(z) => Zhang2011 {
                rows: z.rows,
                cols: z.cols,
                scale: z.scale,
                throat: z.throat,
                manifold: z.manifold,
                post_jitter: z.post_jitter,
                seed: z.seed,
            }
            .build(),
            MediumSpec::Square(l) => l.lattice(LatticeKind::Square).build(),
            MediumSpec::Staggered(l) => l.lattice(LatticeKind::Staggered).build(),
            MediumSpec::Hexagonal(l) => l.lattice(LatticeKind::Hexagonal).build(),
            MediumSpec::Random(r) => RandomPacking {
                length: r.length,
                width: r.width,
                inlet_manifold: r.inlet_manifold,
                outlet_manifold: r.outlet_manifold,
                diameter: r.diameter,
                min_throat: r.min_throat,
                porosity: r.porosity,
                seed: r.seed,
                attempts_per_grain: r.attempts_per_grain,
            }
            .build(),
            MediumSpec::Image(i) => {
                let path = if i.path.is_absolute() {
                    i.path.clone()
                } else {
                    base_dir.join(&i.path)
                };
                let mask = mask_from_png_file(&path, i.pixel_size, i.solid)?;
                Ok(
                    medium_from_mask(mask, i.inlet_manifold, i.outlet_manifold)?.with_note(
                        format!("imported from {} ({} solid)", path.display(), i.solid),
                    ),
                )
            }
            MediumSpec::Shapes(s) => {
                positive("length", s.length)?;
                positive("width", s.width)?;
                let solids = s
                    .solids
                    .iter()
                    .enumerate()
                    .map(|(k, sh)| sh.build(&format!("solids[{k}]")))
                    .collect::<Result<Vec<_>>>()?;
                Ok(Medium::new(
                    Aabb::new(0.0, s.length, 0.0, s.width),
                    s.inlet_manifold,
                    s.outlet_manifold,
                    solids,
                )?
                .with_name(format!("shapes ({} solids)", s.solids.len())))
            }
        }
    }

    /// A suggested lattice spacing (m): throat / 8 for lattices and the Zhang preset,
    /// `min_throat / 8` for random packings, the pixel size for images, `None` for shapes.
    pub fn suggested_dx(&self) -> Option<f64> {
        match self {
            MediumSpec::Zhang2011(z) => Some(
                z.throat
                    .unwrap_or(crate::generators::ZHANG2011_THROAT * z.scale)
                    / 8.0,
            ),
            MediumSpec::Square(l) | MediumSpec::Staggered(l) | MediumSpec::Hexagonal(l) => {
                Some(l.throat / 8.0)
            }
            MediumSpec::Random(r) => Some(r.min_throat / 8.0),
            MediumSpec::Image(i) => Some(i.pixel_size),
            MediumSpec::Shapes(_) => None,
        }
    }
}
