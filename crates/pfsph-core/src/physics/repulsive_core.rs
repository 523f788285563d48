//! A phase-blind repulsive core, added to the Tartakovsky–Meakin pair-wise force
//! (Tartakovsky & Meakin 2005, Phys. Rev. E 72, 026301):
//!
//! F_ij^core = s_c max(cos(3π r_ij / (2h)), 0) e_ij,   e_ij = (r_i − r_j)/r_ij,
//!
//! on every fluid particle i from every neighbour j, whatever its phase or kind (fluid of
//! either phase, or solid). It is the repulsive lobe (r < h/3) of the pair-wise profile
//! with one strength s_c for every pair, on top of the calibrated s_ij.
//!
//! **Why it leaves σ and θ alone.** Write the calibrated strengths with S = s(1 − κ) fixed
//! by σ: s_nw = s − S, s_ws = s − S(1 − cos θ)/2, s_ns = s − S(1 + cos θ)/2 (DESIGN §2).
//! The force on a particle is then s Σ_j cos(3πr_ij/2h) e_ij over all its neighbours,
//! which vanishes in the mean field where the total number density is uniform, plus terms
//! in S and θ only: the like-phase strength s is the strength of a phase-blind term, and
//! σ and θ come from S alone. The core is another phase-blind term, with the profile's
//! repulsive lobe only, so it too cancels from σ and θ in the mean field. What it changes
//! is how the particles arrange at short range: it gives back the nearest-neighbour
//! repulsion that s carries and that a negative κ = s_nw/s makes weak (s = S/(1 − κ)).
//! It does add a positive pressure of its own to the bulk, the virial (n/2D) Σ_j r_ij·F_ij
//! of [`core_virial`], which the mechanical-pressure readings (pfsph-calibrate) add to the
//! pair-wise force's.
//!
//! The solver runs it only where a scene sets a core (every scene without one runs the
//! force loop it ran before). With the blocked force loop and the pair-wise term it is
//! fused into the force pass ([`super::momentum::accelerations_packed`] with a core),
//! which already has r_ij² and cos(3πr_ij/2h) for every pair; otherwise
//! [`add_core_accelerations`] runs as a separate pass after the forces. Both gather over
//! the same neighbour list in the same row order with the same arithmetic, so the two are
//! bitwise the same (the fused one's test oracle) and deterministic whatever the thread
//! count. [`core_accelerations_reference`] is the O(N²) oracle of both.

use super::CHUNK;
use super::momentum::ForceStats;
use super::pairwise_force::cos_0_to_3pi_2;
use crate::neighbours::NeighbourList;
use crate::particles::{Kind, Vector};
use rayon::prelude::*;

/// s_c max(cos(3πr/2h), 0) / r for a pair at distance `r` (the factor of r_i − r_j), with
/// `k = 3π/(2h)`; zero at r = 0 and from r = h/3 on.
#[inline(always)]
fn core_factor(s_core: f64, k: f64, r: f64) -> f64 {
    let u = k * r;
    core_factor_of_cos(s_core, u, r, cos_0_to_3pi_2(u))
}

/// [`core_factor`] from u = kr and its cosine `cos` = `cos_0_to_3pi_2(u)` already at hand
/// (the fused force pass has them): s_c cos/r for r > 0 and u < π/2, else 0.
#[inline(always)]
pub(crate) fn core_factor_of_cos(s_core: f64, u: f64, r: f64, cos: f64) -> f64 {
    if r > 0.0 && u < std::f64::consts::FRAC_PI_2 {
        s_core * cos / r
    } else {
        0.0
    }
}

/// The r² pre-cut of the core's pairs for support radius `h`: a hair wider than (h/3)², so
/// that it skips no pair that [`core_factor`] gives a force.
#[inline(always)]
pub(crate) fn core_r2_cut(h: f64) -> f64 {
    (h / 3.0) * (h / 3.0) * (1.0 + 1e-9)
}

/// Pair virial r·F^core(r) = s_c r max(cos(3πr/2h), 0) (J per unit depth in 2D) of a pair at
/// distance `r` for support radius `h`.
#[inline(always)]
pub fn core_virial(s_core: f64, h: f64, r: f64) -> f64 {
    r * r * core_factor(s_core, 1.5 * std::f64::consts::PI / h, r)
}

/// Add the core's acceleration F^core_i / m_i to `acc` for every owned fluid particle
/// (`acc` and `mass` over the owned particles, `pos` and `kind_all` over all particles,
/// ghosts included), and return the force statistics of the updated
/// accelerations (largest |a|² over fluid particles, any non-finite value). `h` is the
/// support radius (m), `s_core` the strength (N/m per unit depth in 2D, N in 3D).
pub fn add_core_accelerations<const D: usize>(
    pos: &[Vector<D>],
    kind_all: &[Kind],
    mass: &[f64],
    list: &NeighbourList,
    h: f64,
    s_core: f64,
    acc: &mut [Vector<D>],
) -> ForceStats {
    let k = 1.5 * std::f64::consts::PI / h;
    // Only pairs inside h/3 (a few of a row's neighbours) reach the square root: the cut on
    // r² is a hair wider than `core_factor`'s own, so it skips no pair that contributes.
    let r2_cut = core_r2_cut(h);
    acc.par_chunks_mut(CHUNK)
        .enumerate()
        .map(|(c, a_c)| {
            let mut stats = ForceStats::default();
            for (o, a_i) in a_c.iter_mut().enumerate() {
                let i = c * CHUNK + o;
                if kind_all[i] != Kind::Fluid {
                    continue;
                }
                let mut f = Vector::<D>::zeros();
                for &j in list.row(i) {
                    let j = j as usize;
                    let d = pos[i] - pos[j];
                    let r2 = d.norm_squared();
                    if r2 < r2_cut {
                        f += d * core_factor(s_core, k, r2.sqrt());
                    }
                }
                *a_i += f / mass[i];
                stats.record(a_i.norm_squared());
            }
            stats
        })
        .reduce(ForceStats::default, ForceStats::merge)
}

/// The O(N²) oracle of [`add_core_accelerations`] without periodic images: the core force
/// on every fluid particle from every other particle within h/3, one pair at a time with
/// `f64::cos` (zero on solids).
pub fn core_accelerations_reference<const D: usize>(
    pos: &[Vector<D>],
    kind: &[Kind],
    mass: &[f64],
    h: f64,
    s_core: f64,
) -> Vec<Vector<D>> {
    (0..pos.len())
        .map(|i| {
            let mut f = Vector::<D>::zeros();
            if kind[i] != Kind::Fluid {
                return f;
            }
            for j in 0..pos.len() {
                if j == i {
                    continue;
                }
                let d = pos[i] - pos[j];
                let r = d.norm();
                if r > 0.0 && r < h / 3.0 {
                    f += d * (s_core * (1.5 * std::f64::consts::PI * r / h).cos() / r);
                }
            }
            f / mass[i]
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::Domain;
    use crate::neighbours::naive;

    /// Neighbour list from the naive search (no periodic axes here).
    fn list_of(pos: &[Vector<2>], h: f64) -> NeighbourList {
        let domain = Domain::<2>::new(
            Vector::<2>::new(-1.0, -1.0),
            Vector::<2>::new(2.0, 2.0),
            [false, false],
        )
        .unwrap();
        let pairs = naive::neighbours(pos, &domain, h);
        let mut list = NeighbourList::default();
        list.reset(pos.len(), 64);
        for (i, j, _) in pairs {
            let c = list.count[i] as usize;
            list.index[i * 64 + c] = j as u32;
            list.count[i] += 1;
        }
        list
    }

    #[test]
    fn two_particles_inside_the_core_repel_by_the_profile() {
        // r = h/6: 3π r/2h = π/4, F = s_c cos(π/4) e; r = h/2 (outside the core): 0.
        let h = 3.0e-5;
        let s = 2.0e-3;
        let pos = vec![
            Vector::<2>::new(0.0, 0.0),
            Vector::<2>::new(h / 6.0, 0.0),
            Vector::<2>::new(0.0, 0.5 * h + 1e-3),
        ];
        let kind = vec![Kind::Fluid; 3];
        let mass = vec![0.5, 0.25, 1.0];
        let list = list_of(&pos, h);
        let mut acc = vec![Vector::<2>::zeros(); 3];
        let stats = add_core_accelerations(&pos, &kind, &mass, &list, h, s, &mut acc);
        let f = s * std::f64::consts::FRAC_1_SQRT_2;
        assert!((acc[0][0] + f / 0.5).abs() < 1e-12 * f, "{:?}", acc[0]);
        assert!((acc[1][0] - f / 0.25).abs() < 1e-12 * f, "{:?}", acc[1]);
        assert_eq!(acc[2], Vector::<2>::zeros());
        assert!((stats.max_acc2 - (f / 0.25).powi(2)).abs() < 1e-9 * (f / 0.25).powi(2));
        // Momentum: m_0 a_0 + m_1 a_1 = 0.
        assert!((0.5 * acc[0][0] + 0.25 * acc[1][0]).abs() < 1e-15);
        // Virial r·F: s r cos(π/4) at h/6, 0 from h/3 on.
        let v = core_virial(s, h, h / 6.0);
        assert!((v - s * h / 6.0 * std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-12 * v);
        assert_eq!(core_virial(s, h, h / 3.0 + 1e-12), 0.0);
    }

    #[test]
    fn solids_exert_the_core_but_do_not_feel_it() {
        // r = h/8: 3π r/2h = 3π/16.
        let h = 3.0e-5;
        let pos = vec![Vector::<2>::new(0.0, 0.0), Vector::<2>::new(h / 8.0, 0.0)];
        let mass = vec![1.0, 2.0];
        let list = list_of(&pos, h);
        let f = (3.0 * std::f64::consts::PI / 16.0).cos();
        let mut acc = vec![Vector::<2>::zeros(); 2];
        add_core_accelerations(
            &pos,
            &[Kind::Fluid, Kind::Solid],
            &mass,
            &list,
            h,
            1.0,
            &mut acc,
        );
        assert!((acc[0][0] + f).abs() < 1e-12, "{:?}", acc[0]);
        assert_eq!(acc[1], Vector::<2>::zeros());
        let mut acc = vec![Vector::<2>::zeros(); 2];
        add_core_accelerations(
            &pos,
            &[Kind::Solid, Kind::Fluid],
            &mass,
            &list,
            h,
            1.0,
            &mut acc,
        );
        assert_eq!(acc[0], Vector::<2>::zeros());
        assert!((acc[1][0] - f / 2.0).abs() < 1e-12, "{:?}", acc[1]);
    }

    #[test]
    fn matches_the_quadratic_oracle_on_a_disordered_cloud() {
        let h = 4.0e-5;
        let dx = 1.0e-5;
        let mut pos = Vec::new();
        let mut kind = Vec::new();
        let mut seed = 7u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for a in 0..14 {
            for b in 0..14 {
                let x = (a as f64 + 0.8 * (rnd() - 0.5)) * dx;
                let y = (b as f64 + 0.8 * (rnd() - 0.5)) * dx;
                pos.push(Vector::<2>::new(x, y));
                kind.push(if b < 2 { Kind::Solid } else { Kind::Fluid });
            }
        }
        let mass: Vec<f64> = (0..pos.len()).map(|i| 1.0 + 0.01 * i as f64).collect();
        let list = list_of(&pos, h);
        let s = 3.0e-4;
        let mut acc = vec![Vector::<2>::zeros(); pos.len()];
        add_core_accelerations(&pos, &kind, &mass, &list, h, s, &mut acc);
        let want = core_accelerations_reference(&pos, &kind, &mass, h, s);
        let scale = want.iter().map(|a| a.norm()).fold(0.0, f64::max);
        assert!(scale > 0.0, "the cloud has pairs inside the core");
        for (i, (a, b)) in acc.iter().zip(&want).enumerate() {
            assert!(
                (a - b).norm() < 1e-12 * scale,
                "particle {i}: {a:?} vs {b:?}"
            );
        }
    }
}
