//! Wetting films: how much of the pore space next to the solid the invader leaves to the
//! defending fluid.
//!
//! Over the pore cells **near the invader** (within half the characteristic pore size 2A/P
//! of an invading cell, centre to centre: for a slit of width w, 2A/P = w, so a film up to
//! half the slit thick counts, and the bypassed fluid of the pores beside the finger does
//! not), the invading fraction in **layers** one cell thick by
//! the distance from the solid surface: layer k holds the pore cells whose centre lies
//! between k and k + 1 cells from the surface, the surface distance being the Euclidean
//! distance to the nearest solid cell centre less half a cell (exact distance transform,
//! [`crate::morphology::distance_transform`]). The **film thickness** is the inner edge of
//! the first layer at least half invading; the **fill** is the invading fraction of all the
//! pore cells near the invader, and the **reach** the share of all pore cells that are near
//! the invader, so that the saturation is reach × fill: a pattern can reach more of the
//! pore space and still hold less of it, when its films thicken.
//!
//! For a long finger in a plane channel of half-width r that leaves films of thickness t on
//! both walls, fill = 1 − t/r. The film law for a finger pushed through a channel full of
//! the wetting fluid gives t in the defending fluid's capillary number Ca_w = μ_w U/σ:
//! t/r = 1.34 Ca_w^(2/3)/(1 + 3.35 Ca_w^(2/3)) (Aussillous & Quéré 2000, Phys. Fluids 12,
//! 2367, their fit of Taylor's 1961 data; Bretherton's 1961 law 1.34 Ca^(2/3) at small Ca,
//! a plateau t/r → 0.4 at large Ca), [`film_law_fill`].

use serde::{Deserialize, Serialize};

use crate::grid::{Cell, LabelledGrid};
use crate::morphology::{characteristic_pore_size, distance_transform};

/// One layer of pore cells at a given distance from the solid.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FilmLayer {
    /// Inner edge: distance from the solid surface, m.
    pub distance: f64,
    /// Pore cells near the invader in the layer.
    pub cells: usize,
    /// Their invading fraction.
    pub invading_fraction: f64,
}

/// Film statistics (see the module documentation).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct FilmStats {
    /// "Near the invader": within this distance of an invading cell (half the pore size
    /// 2A/P), m (`None` without solid, where there is no pore size and no film).
    pub near_distance: Option<f64>,
    /// The layers, from the solid outwards (empty without invader or solid).
    pub layers: Vec<FilmLayer>,
    /// Film thickness: inner edge of the first layer at least half invading, m.
    pub thickness: Option<f64>,
    /// Invading fraction of the pore cells near the invader.
    pub fill: Option<f64>,
    /// Reach: the pore cells near the invader / all pore cells, how much of the pore space
    /// the invader has come within half a pore size of (saturation = reach × fill).
    #[serde(default)]
    pub reach: Option<f64>,
}

/// Film statistics of a grid (see the module documentation).
pub fn films(grid: &LabelledGrid) -> FilmStats {
    let (nx, ny) = (grid.nx(), grid.ny());
    let cells = grid.cells();
    let cs = grid.cell_size();
    let solid: Vec<bool> = cells.iter().map(|&c| c == Cell::Solid).collect();
    let invading: Vec<bool> = cells.iter().map(|&c| c == Cell::Invading).collect();
    let Some(pore_size) = characteristic_pore_size(&solid, nx, ny) else {
        return FilmStats::default();
    };
    let near = 0.5 * pore_size;
    let mut stats = FilmStats {
        near_distance: Some(near * cs),
        ..FilmStats::default()
    };
    if !invading.iter().any(|&i| i) {
        return stats;
    }
    let to_invader = distance_transform(&invading, nx, ny);
    let to_solid = distance_transform(&solid, nx, ny);
    // (cells, invading cells) per layer.
    let mut counts: Vec<(usize, usize)> = Vec::new();
    for k in 0..cells.len() {
        if solid[k] || to_invader[k] > near {
            continue;
        }
        let layer = (to_solid[k] - 0.5).max(0.0).floor() as usize;
        if counts.len() <= layer {
            counts.resize(layer + 1, (0, 0));
        }
        counts[layer].0 += 1;
        counts[layer].1 += usize::from(invading[k]);
    }
    let (n_near, n_near_inv) = counts.iter().fold((0, 0), |(n, i), &(a, b)| (n + a, i + b));
    stats.fill = (n_near > 0).then(|| n_near_inv as f64 / n_near as f64);
    let n_pore = solid.iter().filter(|&&x| !x).count();
    stats.reach = (n_pore > 0).then(|| n_near as f64 / n_pore as f64);
    for (k, &(n, inv)) in counts.iter().enumerate() {
        if n == 0 {
            continue;
        }
        let fraction = inv as f64 / n as f64;
        if stats.thickness.is_none() && fraction >= 0.5 {
            stats.thickness = Some(k as f64 * cs);
        }
        stats.layers.push(FilmLayer {
            distance: k as f64 * cs,
            cells: n,
            invading_fraction: fraction,
        });
    }
    stats
}

/// The fraction of a plane channel a long finger fills, 1 − t/r, with the film thickness of
/// the film law t/r = 1.34 Ca_w^(2/3)/(1 + 3.35 Ca_w^(2/3)) in the defending fluid's
/// capillary number `ca_w` (Aussillous & Quéré 2000; see the module documentation).
pub fn film_law_fill(ca_w: f64) -> f64 {
    let c = ca_w.powf(2.0 / 3.0);
    1.0 - 1.34 * c / (1.0 + 3.35 * c)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::FlowDirection;

    /// A channel of `width` pore rows between two solid rows, 40 cells long, the rows
    /// `lo..=hi` invading.
    fn channel(width: usize, lo: usize, hi: usize) -> LabelledGrid {
        let (nx, ny) = (40, width + 4);
        let cells = (0..nx * ny)
            .map(|k| {
                let j = k / nx;
                if j < 2 || j >= width + 2 {
                    Cell::Solid
                } else if (lo + 2..=hi + 2).contains(&j) {
                    Cell::Invading
                } else {
                    Cell::Defending
                }
            })
            .collect();
        LabelledGrid::from_cells(nx, ny, cells, [0.0, 0.0], 2.0e-6, FlowDirection::PlusX).unwrap()
    }

    /// Films of 3 cells on both walls of a 12-cell channel: thickness 3 cells (6 µm), fill
    /// 1 − t/r = 0.5, layers 0–2 defending and 3–5 invading.
    #[test]
    fn a_finger_with_films_of_three_cells_in_a_channel_of_twelve() {
        let s = films(&channel(12, 3, 8));
        assert_eq!(s.thickness, Some(6.0e-6));
        assert_eq!(s.fill, Some(0.5));
        assert_eq!(
            s.near_distance,
            Some(12.0e-6),
            "2A/P = 12 cells, half of it"
        );
        let f: Vec<f64> = s.layers.iter().map(|l| l.invading_fraction).collect();
        assert_eq!(f, vec![0.0, 0.0, 0.0, 1.0, 1.0, 1.0]);
        assert!(s.layers.iter().all(|l| l.cells == 80));
        assert_eq!(s.reach, Some(1.0));
    }

    /// A finger that fills its channel leaves no film; no invader, no layers.
    #[test]
    fn a_full_channel_has_no_film_and_an_empty_one_no_layers() {
        let s = films(&channel(12, 0, 11));
        assert_eq!((s.thickness, s.fill), (Some(0.0), Some(1.0)));
        let s = films(&channel(12, 99, 99));
        assert!(s.layers.is_empty());
        assert_eq!((s.thickness, s.fill), (None, None));
    }

    /// Only the pore space near the invader counts: a second, empty channel far away (more
    /// than half the pore size from the finger) does not dilute the fill.
    #[test]
    fn an_empty_channel_far_from_the_finger_does_not_count() {
        let (nx, w) = (40, 12);
        let one = channel(w, 3, 8);
        let mut cells = one.cells().to_vec();
        // Stack a second, defending channel 20 solid rows above.
        cells.extend(std::iter::repeat_n(Cell::Solid, nx * 20));
        cells.extend((0..nx * (w + 4)).map(|k| match k / nx {
            j if j < 2 || j >= w + 2 => Cell::Solid,
            _ => Cell::Defending,
        }));
        let ny = cells.len() / nx;
        let g = LabelledGrid::from_cells(nx, ny, cells, [0.0, 0.0], 2.0e-6, FlowDirection::PlusX)
            .unwrap();
        let s = films(&g);
        assert_eq!(s.fill, Some(0.5));
        assert_eq!(s.thickness, Some(6.0e-6));
        assert_eq!(s.reach, Some(0.5), "one of the two equal channels");
    }

    /// Bretherton's limit at small Ca (t/r = 1.34 Ca^(2/3) = 0.0134 at Ca = 1e-3, less the
    /// 3.35 % correction), the value at Ca = 0.1 (t/r = 0.16768) and the plateau 0.4.
    #[test]
    fn the_film_law_gives_bretherton_at_small_ca_and_the_taylor_plateau() {
        assert!((film_law_fill(1e-3) - (1.0 - 0.0134 / 1.0335)).abs() < 1e-6);
        assert!((film_law_fill(0.1) - 0.832_32).abs() < 1e-5);
        assert!((film_law_fill(1e9) - 0.6).abs() < 1e-4);
    }
}
