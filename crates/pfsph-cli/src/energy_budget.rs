//! The kinetic-energy bound of the energy guard (`guards.max_energy_ratio`).
//!
//! In a scene with no energy input (no body force, no inflow, no moving wall) the total
//! energy can only fall: the pair-wise forces and the equation of state are conservative and
//! viscosity dissipates, so
//!
//! KE(t) ≤ KE(0) + [E_s(0) − E_s,min],
//!
//! with E_s the interfacial energy. This module bounds the bracket from the initial lattice:
//!
//! - fluid–fluid: σ times the interface measure of the initial state, counted as lattice
//!   faces between particles of different fluids (Δx per face in 2D, Δx² in 3D; a staircase
//!   never undercounts an interface, and over-counts a circle by 4/π), less, when the scene
//!   has no solid, the isoperimetric minimum the fluids can reach: the circle (sphere) of the
//!   smaller fluid's volume, or, along periodic axes, the two flat interfaces of a slab,
//!   whichever is smaller (Young–Laplace: no shape of that volume has less interface);
//! - fluid–solid: wetting can release at most σ |cos θ| per unit of solid surface in contact
//!   with fluid (Young: σ_ns − σ_ws = σ cos θ), counted the same way.
//!
//! The guard fires at `max_energy_ratio` times that bound, plus a floor of 1e-6 Σ ½ m c² (a
//! uniform Mach number of 1.4e-3) so that a scene at rest with no interface does not trip on
//! acoustic round-off. The unstable time steps of docs/stability.md reach 10–30 times the
//! releasable energy; the stable runs stay below 3 %.

use pfsph_core::particles::{Kind, Particles};
use std::collections::HashMap;

/// What the bound is made of (J, or J/m in 2D).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnergyBudget {
    /// Initial kinetic energy.
    pub kinetic: f64,
    /// Releasable fluid–fluid interfacial energy.
    pub fluid_interface: f64,
    /// Releasable fluid–solid (wetting) energy.
    pub wetting: f64,
    /// Floor: 1e-6 Σ ½ m c².
    pub floor: f64,
}

impl EnergyBudget {
    /// The kinetic-energy bound for a ratio.
    pub fn bound(&self, ratio: f64) -> f64 {
        ratio * (self.kinetic + self.fluid_interface + self.wetting) + self.floor
    }
}

/// Lattice index of a position: the initial particles sit at i Δx or (i + ½) Δx from the
/// origin, and both round to i.
fn cell<const D: usize>(x: &pfsph_core::particles::Vector<D>, dx: f64) -> [i64; D] {
    let mut c = [0i64; D];
    for a in 0..D {
        c[a] = (x[a] / dx + 0.25).floor() as i64;
    }
    c
}

/// The budget of an initial state. `periodic_cells[a]` is the number of lattice spacings of a
/// periodic axis (None: not periodic); `sigma` the fluid–fluid tension (N/m), `cos_theta`
/// the static contact angle's cosine, `c_max` the largest sound speed (m/s).
pub fn energy_budget<const D: usize>(
    p: &Particles<D>,
    dx: f64,
    periodic_cells: [Option<i64>; D],
    sigma: f64,
    cos_theta: f64,
    c_max: f64,
) -> EnergyBudget {
    let mut at: HashMap<[i64; D], (u8, bool)> = HashMap::with_capacity(p.len());
    let mut kinetic = 0.0;
    let mut acoustic = 0.0;
    let mut fluid_count: HashMap<u8, usize> = HashMap::new();
    for i in 0..p.len() {
        let solid = p.kind[i] == Kind::Solid;
        at.insert(cell(&p.pos[i], dx), (p.phase[i], solid));
        if !solid {
            kinetic += 0.5 * p.mass[i] * p.vel[i].norm_squared();
            acoustic += 0.5 * p.mass[i] * c_max * c_max;
            *fluid_count.entry(p.phase[i]).or_default() += 1;
        }
    }
    let face = dx.powi(D as i32 - 1);
    let (mut fluid_faces, mut solid_faces) = (0usize, 0usize);
    for (c, &(phase, solid)) in &at {
        for a in 0..D {
            let mut n = *c;
            n[a] += 1;
            if let Some(m) = periodic_cells[a] {
                n[a] = n[a].rem_euclid(m);
            }
            let Some(&(phase2, solid2)) = at.get(&n) else {
                continue;
            };
            match (solid, solid2) {
                (false, false) if phase != phase2 => fluid_faces += 1,
                (true, false) | (false, true) => solid_faces += 1,
                _ => {}
            }
        }
    }
    let has_solid = at.values().any(|&(_, s)| s);
    let mut interface = sigma * face * fluid_faces as f64;
    if !has_solid && fluid_count.len() >= 2 {
        let smaller = fluid_count.values().copied().min().unwrap_or(0) as f64 * dx.powi(D as i32);
        let round = match D {
            2 => 2.0 * (std::f64::consts::PI * smaller).sqrt(),
            _ => (36.0 * std::f64::consts::PI * smaller * smaller).cbrt(),
        };
        // Two flat interfaces spanning the periodic cross-section, where every other axis is
        // periodic.
        let mut slab = f64::INFINITY;
        for a in 0..D {
            let mut area = 2.0;
            let mut all = true;
            for b in (0..D).filter(|&b| b != a) {
                match periodic_cells[b] {
                    Some(m) => area *= m as f64 * dx,
                    None => all = false,
                }
            }
            if all {
                slab = slab.min(area);
            }
        }
        interface -= sigma * round.min(slab);
    }
    EnergyBudget {
        kinetic,
        fluid_interface: interface.max(0.0),
        wetting: sigma * cos_theta.abs() * face * solid_faces as f64,
        floor: 1e-6 * acoustic,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use pfsph_core::particles::Vector;

    fn square_drop(n: usize, side: usize, dx: f64) -> Particles<2> {
        let mut p = Particles::<2>::with_capacity(n * n);
        let lo = (n - side) / 2;
        for j in 0..n {
            for i in 0..n {
                let inside = (lo..lo + side).contains(&i) && (lo..lo + side).contains(&j);
                let x = Vector::<2>::new((i as f64 + 0.5) * dx, (j as f64 + 0.5) * dx);
                p.push(
                    x,
                    Vector::<2>::zeros(),
                    1e-7,
                    inside as u8,
                    Kind::Fluid,
                    (j * n + i) as u64,
                );
            }
        }
        p
    }

    #[test]
    fn a_square_drop_can_release_its_perimeter_less_the_circle_of_its_area() {
        // Square of side a = 16 Δx in a periodic box: σ (4a − 2√π a) = 0.4551 σ a.
        let dx = 1e-5;
        let p = square_drop(48, 16, dx);
        let b = energy_budget(&p, dx, [Some(48), Some(48)], 0.03, 0.0, 15.0);
        let a = 16.0 * dx;
        let exact = 0.03 * a * (4.0 - 2.0 * std::f64::consts::PI.sqrt());
        assert!(
            (b.fluid_interface / exact - 1.0).abs() < 1e-12,
            "{b:?} against {exact:e}"
        );
        assert_eq!(b.kinetic, 0.0);
        assert_eq!(b.wetting, 0.0);
        // Floor: 1e-6 · ½ · 2304 · 1e-7 kg/m · 225 m²/s².
        assert!((b.floor / (1e-6 * 0.5 * 2304.0 * 1e-7 * 225.0) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn a_flat_layer_across_a_periodic_box_releases_nothing() {
        let dx = 1e-5;
        let n = 20;
        let mut p = Particles::<2>::with_capacity(n * n);
        for j in 0..n {
            for i in 0..n {
                let x = Vector::<2>::new((i as f64 + 0.5) * dx, (j as f64 + 0.5) * dx);
                p.push(
                    x,
                    Vector::<2>::zeros(),
                    1e-7,
                    (j < n / 2) as u8,
                    Kind::Fluid,
                    0,
                );
            }
        }
        // Two interfaces (one across the seam), each n Δx long: the slab minimum.
        let b = energy_budget(&p, dx, [Some(20), Some(20)], 0.03, 0.0, 15.0);
        assert!(b.fluid_interface.abs() < 1e-18, "{b:?}");
    }

    #[test]
    fn wetting_counts_the_wetted_solid_faces_at_sigma_cos_theta() {
        // One row of solid under 10 fluid columns: 10 faces of Δx, σ |cos 60°| each.
        let dx = 1e-5;
        let mut p = Particles::<2>::with_capacity(40);
        for i in 0..10 {
            p.push(
                Vector::<2>::new((i as f64 + 0.5) * dx, -0.5 * dx),
                Vector::<2>::zeros(),
                1e-7,
                2,
                Kind::Solid,
                0,
            );
            p.push(
                Vector::<2>::new((i as f64 + 0.5) * dx, 0.5 * dx),
                Vector::<2>::new(1.0, 0.0),
                1e-7,
                0,
                Kind::Fluid,
                0,
            );
        }
        let b = energy_budget(&p, dx, [Some(10), None], 0.03, 0.5, 15.0);
        assert!(
            (b.wetting / (10.0 * dx * 0.03 * 0.5) - 1.0).abs() < 1e-12,
            "{b:?}"
        );
        assert!((b.kinetic / (10.0 * 0.5 * 1e-7) - 1.0).abs() < 1e-12);
        assert_eq!(b.fluid_interface, 0.0);
    }
}
