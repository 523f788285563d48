//! Global observables with deterministic reductions: partial sums over fixed chunks, added in
//! chunk order, so the result is bitwise the same whatever the thread count.

use crate::particles::{Kind, Particles, Vector};
use crate::physics::CHUNK;
use rayon::prelude::*;

/// Totals over the non-solid particles.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Totals<const D: usize> {
    /// Σ m (kg, or kg/m in 2D).
    pub mass: f64,
    /// Σ m v (kg·m/s).
    pub momentum: Vector<D>,
    /// Σ ½ m |v|² (J, or J/m in 2D).
    pub kinetic_energy: f64,
    /// Number of non-solid particles.
    pub count: usize,
}

/// Mass, momentum and kinetic energy of the fluid and buffer particles.
pub fn totals<const D: usize>(p: &Particles<D>) -> Totals<D> {
    let partial: Vec<(f64, Vector<D>, f64, usize)> = p
        .vel
        .par_chunks(CHUNK)
        .zip(p.mass.par_chunks(CHUNK))
        .zip(p.kind.par_chunks(CHUNK))
        .map(|((v, m), k)| {
            let mut acc = (0.0, Vector::<D>::zeros(), 0.0, 0usize);
            for ((v, m), k) in v.iter().zip(m).zip(k) {
                if *k != Kind::Solid {
                    acc.0 += m;
                    acc.1 += v * *m;
                    acc.2 += 0.5 * m * v.norm_squared();
                    acc.3 += 1;
                }
            }
            acc
        })
        .collect();
    let mut t = Totals {
        mass: 0.0,
        momentum: Vector::<D>::zeros(),
        kinetic_energy: 0.0,
        count: 0,
    };
    for (m, mom, ke, c) in partial {
        t.mass += m;
        t.momentum += mom;
        t.kinetic_energy += ke;
        t.count += c;
    }
    t
}

/// Σ ½ m |v|² over the non-solid particles (J, or J/m in 2D), summed sequentially in
/// particle order: deterministic, allocation-free and cheap enough for a guard inside the step
/// loop. It may differ from [`totals`]' chunked sum in the last bits.
pub fn kinetic_energy<const D: usize>(p: &Particles<D>) -> f64 {
    let mut kinetic = 0.0;
    for ((v, m), k) in p.vel.iter().zip(&p.mass).zip(&p.kind) {
        if *k != Kind::Solid {
            kinetic += 0.5 * m * v.norm_squared();
        }
    }
    kinetic
}

/// Σ m a over fluid particles (N, or N/m in 2D): zero to round-off in a closed periodic box.
pub fn total_force<const D: usize>(p: &Particles<D>) -> Vector<D> {
    let partial: Vec<Vector<D>> = p
        .acc
        .par_chunks(CHUNK)
        .zip(p.mass.par_chunks(CHUNK))
        .zip(p.kind.par_chunks(CHUNK))
        .map(|((a, m), k)| {
            let mut f = Vector::<D>::zeros();
            for ((a, m), k) in a.iter().zip(m).zip(k) {
                if *k == Kind::Fluid {
                    f += a * *m;
                }
            }
            f
        })
        .collect();
    partial.into_iter().fold(Vector::<D>::zeros(), |a, b| a + b)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Three particles, one of them solid: ½(2·(3² + 4²) + 0.5·1²) = 25.25, and the chunked
    /// totals agree.
    #[test]
    fn kinetic_energy_skips_solids_and_matches_totals() {
        let mut p = Particles::<2>::with_capacity(3);
        p.push(
            Vector::<2>::zeros(),
            Vector::<2>::new(3.0, 4.0),
            2.0,
            0,
            Kind::Fluid,
            0,
        );
        p.push(
            Vector::<2>::zeros(),
            Vector::<2>::new(0.0, -1.0),
            0.5,
            0,
            Kind::Fluid,
            1,
        );
        p.push(
            Vector::<2>::zeros(),
            Vector::<2>::new(9.0, 9.0),
            7.0,
            1,
            Kind::Solid,
            2,
        );
        assert_eq!(kinetic_energy(&p), 25.25);
        let t = totals(&p);
        assert_eq!(t.kinetic_energy, 25.25);
        assert_eq!(t.count, 2);
        assert_eq!(t.mass, 2.5);
        assert_eq!(t.momentum, Vector::<2>::new(6.0, 7.5));
    }
}
