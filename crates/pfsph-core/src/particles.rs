//! Structure-of-arrays particle storage.
//!
//! Every per-particle quantity is its own `Vec`, all of the same length. Particles carry
//! position r (m), velocity v (m/s), the prescribed velocity of kinematic particles (m/s),
//! acceleration (m/s²), mass m (kg in 3D, kg/m per unit depth in 2D), number density n
//! (m^-D), pressure P (Pa), phase index and kind, and a unique id that survives reordering.
//! The density is derived, ρ = m n, and is not stored.

use crate::error::CoreError;
use nalgebra::SVector;

/// A D-dimensional vector of f64.
pub type Vector<const D: usize> = SVector<f64, D>;

/// How a particle moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum Kind {
    /// Free fluid particle: integrated from the forces.
    Fluid = 0,
    /// Solid (wall or grain) particle: moves with its prescribed velocity (usually zero),
    /// enters the neighbours' number density, carries the wall pressure, and never feels forces.
    Solid = 1,
    /// Fluid particle of a boundary buffer (inlet or outlet): its number density and pressure
    /// are computed like a fluid's, but it moves with its prescribed velocity.
    Buffer = 2,
}

impl Kind {
    /// From the stored byte.
    pub fn from_u8(v: u8) -> Option<Kind> {
        match v {
            0 => Some(Kind::Fluid),
            1 => Some(Kind::Solid),
            2 => Some(Kind::Buffer),
            _ => None,
        }
    }

    /// Lower-case name used in output files.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Fluid => "fluid",
            Kind::Solid => "solid",
            Kind::Buffer => "buffer",
        }
    }

    /// Whether the particle moves with a prescribed velocity instead of the forces.
    #[inline(always)]
    pub fn is_kinematic(self) -> bool {
        !matches!(self, Kind::Fluid)
    }
}

/// Structure-of-arrays storage of all particles.
#[derive(Debug, Default, PartialEq)]
pub struct Particles<const D: usize> {
    /// Positions (m).
    pub pos: Vec<Vector<D>>,
    /// Velocities (m/s). For solid particles: the velocity their neighbours see in the
    /// viscous term (the wall velocity, or the extrapolated no-slip ghost velocity).
    pub vel: Vec<Vector<D>>,
    /// Prescribed velocity of kinematic particles (solid, buffer) (m/s); unused for fluid.
    pub vel_prescribed: Vec<Vector<D>>,
    /// Accelerations (m/s²) from the last force evaluation.
    pub acc: Vec<Vector<D>>,
    /// Particle mass (kg, or kg/m per unit depth in 2D).
    pub mass: Vec<f64>,
    /// Number density n = Σ_j W_ij (m^-D), self term included.
    pub n: Vec<f64>,
    /// Pressure (Pa).
    pub p: Vec<f64>,
    /// Phase index into the phase table.
    pub phase: Vec<u8>,
    /// Kind of particle.
    pub kind: Vec<Kind>,
    /// Unique id, stable across reordering, creation and removal.
    pub id: Vec<u64>,
}

/// Written out so that `clone_from` reuses the target's buffers (the derived `Clone` would
/// allocate new ones): the solver's in-memory backup is refreshed inside the step loop,
/// which must not allocate.
impl<const D: usize> Clone for Particles<D> {
    fn clone(&self) -> Self {
        Self {
            pos: self.pos.clone(),
            vel: self.vel.clone(),
            vel_prescribed: self.vel_prescribed.clone(),
            acc: self.acc.clone(),
            mass: self.mass.clone(),
            n: self.n.clone(),
            p: self.p.clone(),
            phase: self.phase.clone(),
            kind: self.kind.clone(),
            id: self.id.clone(),
        }
    }

    fn clone_from(&mut self, source: &Self) {
        self.pos.clone_from(&source.pos);
        self.vel.clone_from(&source.vel);
        self.vel_prescribed.clone_from(&source.vel_prescribed);
        self.acc.clone_from(&source.acc);
        self.mass.clone_from(&source.mass);
        self.n.clone_from(&source.n);
        self.p.clone_from(&source.p);
        self.phase.clone_from(&source.phase);
        self.kind.clone_from(&source.kind);
        self.id.clone_from(&source.id);
    }
}

impl<const D: usize> Particles<D> {
    /// Empty storage with room for `capacity` particles.
    pub fn with_capacity(capacity: usize) -> Self {
        Self {
            pos: Vec::with_capacity(capacity),
            vel: Vec::with_capacity(capacity),
            vel_prescribed: Vec::with_capacity(capacity),
            acc: Vec::with_capacity(capacity),
            mass: Vec::with_capacity(capacity),
            n: Vec::with_capacity(capacity),
            p: Vec::with_capacity(capacity),
            phase: Vec::with_capacity(capacity),
            kind: Vec::with_capacity(capacity),
            id: Vec::with_capacity(capacity),
        }
    }

    /// Number of particles.
    #[inline]
    pub fn len(&self) -> usize {
        self.pos.len()
    }

    /// Whether there are no particles.
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }

    /// Append one particle (velocity also used as its prescribed velocity).
    pub fn push(
        &mut self,
        pos: Vector<D>,
        vel: Vector<D>,
        mass: f64,
        phase: u8,
        kind: Kind,
        id: u64,
    ) {
        self.pos.push(pos);
        self.vel.push(vel);
        self.vel_prescribed.push(vel);
        self.acc.push(Vector::<D>::zeros());
        self.mass.push(mass);
        self.n.push(0.0);
        self.p.push(0.0);
        self.phase.push(phase);
        self.kind.push(kind);
        self.id.push(id);
    }

    /// Append a copy of particle `i` with a position shift (used for periodic ghost copies).
    #[inline]
    pub(crate) fn push_copy_shifted(&mut self, i: usize, shift: Vector<D>) {
        self.pos.push(self.pos[i] + shift);
        self.vel.push(self.vel[i]);
        self.vel_prescribed.push(self.vel_prescribed[i]);
        self.acc.push(self.acc[i]);
        self.mass.push(self.mass[i]);
        self.n.push(self.n[i]);
        self.p.push(self.p[i]);
        self.phase.push(self.phase[i]);
        self.kind.push(self.kind[i]);
        self.id.push(self.id[i]);
    }

    /// Drop every particle beyond the first `len` (keeps the allocation).
    pub fn truncate(&mut self, len: usize) {
        self.pos.truncate(len);
        self.vel.truncate(len);
        self.vel_prescribed.truncate(len);
        self.acc.truncate(len);
        self.mass.truncate(len);
        self.n.truncate(len);
        self.p.truncate(len);
        self.phase.truncate(len);
        self.kind.truncate(len);
        self.id.truncate(len);
    }

    /// Keep the particles for which `keep(i)` is true, preserving their order (deterministic,
    /// compact; no allocation).
    pub fn retain_by_index(&mut self, mut keep: impl FnMut(usize) -> bool) {
        let mut w = 0;
        for r in 0..self.len() {
            if keep(r) {
                if w != r {
                    self.pos[w] = self.pos[r];
                    self.vel[w] = self.vel[r];
                    self.vel_prescribed[w] = self.vel_prescribed[r];
                    self.acc[w] = self.acc[r];
                    self.mass[w] = self.mass[r];
                    self.n[w] = self.n[r];
                    self.p[w] = self.p[r];
                    self.phase[w] = self.phase[r];
                    self.kind[w] = self.kind[r];
                    self.id[w] = self.id[r];
                }
                w += 1;
            }
        }
        self.truncate(w);
    }

    /// Apply the permutation `order` (new index k holds old particle `order[k]`), using
    /// `scratch` as temporary storage so that no allocation happens once warm.
    pub(crate) fn permute(&mut self, order: &[u32], scratch: &mut Self) {
        debug_assert_eq!(order.len(), self.len());
        macro_rules! gather {
            ($f:ident) => {{
                scratch.$f.clear();
                scratch
                    .$f
                    .extend(order.iter().map(|&o| self.$f[o as usize]));
                std::mem::swap(&mut self.$f, &mut scratch.$f);
            }};
        }
        gather!(pos);
        gather!(vel);
        gather!(vel_prescribed);
        gather!(acc);
        gather!(mass);
        gather!(n);
        gather!(p);
        gather!(phase);
        gather!(kind);
        gather!(id);
    }

    /// Apply the permutation `order` to the tail of the arrays starting at `start`: new
    /// index `start + k` holds old particle `order[k]` (an absolute index ≥ `start`).
    pub(crate) fn permute_tail(&mut self, start: usize, order: &[u32], scratch: &mut Self) {
        debug_assert_eq!(start + order.len(), self.len());
        macro_rules! gather {
            ($f:ident) => {{
                scratch.$f.clear();
                scratch
                    .$f
                    .extend(order.iter().map(|&o| self.$f[o as usize]));
                self.$f.truncate(start);
                self.$f.extend_from_slice(&scratch.$f);
            }};
        }
        gather!(pos);
        gather!(vel);
        gather!(vel_prescribed);
        gather!(acc);
        gather!(mass);
        gather!(n);
        gather!(p);
        gather!(phase);
        gather!(kind);
        gather!(id);
    }

    /// Check that all arrays have the same length.
    pub fn validate(&self) -> Result<(), CoreError> {
        let n = self.pos.len();
        let check = |name: &'static str, len: usize| {
            if len == n {
                Ok(())
            } else {
                Err(CoreError::ArrayLength {
                    name,
                    len,
                    expected: n,
                })
            }
        };
        check("vel", self.vel.len())?;
        check("vel_prescribed", self.vel_prescribed.len())?;
        check("acc", self.acc.len())?;
        check("mass", self.mass.len())?;
        check("n", self.n.len())?;
        check("p", self.p.len())?;
        check("phase", self.phase.len())?;
        check("kind", self.kind.len())?;
        check("id", self.id.len())?;
        Ok(())
    }

    /// Counts by kind: (fluid, solid, buffer).
    pub fn count_by_kind(&self) -> (usize, usize, usize) {
        let mut c = (0, 0, 0);
        for k in &self.kind {
            match k {
                Kind::Fluid => c.0 += 1,
                Kind::Solid => c.1 += 1,
                Kind::Buffer => c.2 += 1,
            }
        }
        c
    }

    /// Density ρ_i = m_i n_i (kg/m^D).
    #[inline]
    pub fn density(&self, i: usize) -> f64 {
        self.mass[i] * self.n[i]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Particles<2> {
        let mut p = Particles::with_capacity(4);
        for i in 0..4u64 {
            p.push(
                Vector::<2>::new(i as f64, 0.0),
                Vector::<2>::zeros(),
                1.0,
                0,
                if i == 2 { Kind::Solid } else { Kind::Fluid },
                i,
            );
        }
        p
    }

    #[test]
    fn retain_keeps_order() {
        let mut p = sample();
        p.retain_by_index(|i| i != 1);
        assert_eq!(p.id, vec![0, 2, 3]);
        assert_eq!(p.pos[1][0], 2.0);
        p.validate().unwrap();
    }

    #[test]
    fn permute_and_counts() {
        let mut p = sample();
        let mut s = Particles::default();
        p.permute(&[3, 2, 1, 0], &mut s);
        assert_eq!(p.id, vec![3, 2, 1, 0]);
        assert_eq!(p.count_by_kind(), (3, 1, 0));
        assert_eq!(Kind::from_u8(2), Some(Kind::Buffer));
        assert_eq!(Kind::from_u8(9), None);
    }

    #[test]
    fn validate_catches_mismatch() {
        let mut p = sample();
        p.mass.pop();
        assert!(matches!(
            p.validate(),
            Err(CoreError::ArrayLength { name: "mass", .. })
        ));
    }
}
