//! Small ready-made scenes for benchmarks, examples and tests of the core alone (the full
//! scene machinery lives in pfsph-io and pfsph-cli).

use crate::prelude::*;

/// A body-force-driven 2D channel: `nx × ny` fluid particles of water between two walls
/// (depth h), periodic along x, spacing `dx` (m), h = 4 dx, quintic kernel, extrapolated
/// no-slip walls, g = 1e-4 m/s² along x. With `two_phase` the lower half of the channel is a
/// second fluid and pair-wise forces are on (s_nn = s_ww = s, s_nw = s/2, s_ws = s,
/// s_ns = 3s/4), with s set for σ = 2λ₂n²(s − s_nw) = c²ρhδ/10 so that capillarity stays
/// within the speed of sound chosen for the channel flow.
pub fn channel_2d(nx: usize, ny: usize, dx: f64, two_phase: bool) -> Result<Solver<2>, CoreError> {
    let h = 4.0 * dx;
    let l = ny as f64 * dx;
    let layers = 4usize;
    let nu = 1e-6;
    let rho = 1000.0;
    let g = 1e-4;
    let u = g * l * l / (8.0 * nu);
    let c = (u * u / 0.01).max(g * l / 0.01).sqrt().max(1e-3);
    let domain = Domain::<2>::new(
        Vector::<2>::zeros(),
        Vector::<2>::new(nx as f64 * dx, l),
        [true, false],
    )?;
    let eos = Eos::Tait(Tait::new(rho, c, 7.0, 0.0)?);
    let mut phases = vec![Phase::fluid("water", nu * rho, eos)?];
    let s_table = if two_phase {
        phases.push(Phase::fluid("oil", 2.0 * nu * rho, eos)?);
        phases.push(Phase::solid("wall"));
        let n = 1.0 / (dx * dx);
        let sigma = 0.1 * c * c * rho * h * 0.01;
        let s = sigma / (2.0 * crate::dim::pairwise_lambda(2, h)? * n * n * 0.5);
        Some(vec![
            vec![s, 0.5 * s, s],
            vec![0.5 * s, s, 0.75 * s],
            vec![s, 0.75 * s, 0.0],
        ])
    } else {
        phases.push(Phase::solid("wall"));
        None
    };
    let solid = (phases.len() - 1) as u8;
    let table = PhaseTable::new(phases, ViscosityMean::Arithmetic, s_table.as_deref())?;
    let mut p = Particles::<2>::with_capacity(nx * (ny + 2 * layers));
    let mut id = 0;
    for j in 0..ny + 2 * layers {
        for i in 0..nx {
            let y = (j as f64 - layers as f64 + 0.5) * dx;
            let x = Vector::<2>::new((i as f64 + 0.5) * dx, y);
            let (phase, kind) = if y < 0.0 || y > l {
                (solid, Kind::Solid)
            } else if two_phase && y < 0.5 * l {
                (1, Kind::Fluid)
            } else {
                (0, Kind::Fluid)
            };
            p.push(x, Vector::<2>::zeros(), rho * dx * dx, phase, kind, id);
            id += 1;
        }
    }
    let mut cfg = SolverConfig::new(KernelKind::Quintic, h, dx, domain, table);
    cfg.body_force = Vector::<2>::new(g, 0.0);
    cfg.wall_velocity = WallVelocity::Extrapolated;
    let n0 = crate::physics::number_density::lattice_number_density(&Quintic::<2>::new(h)?, dx);
    for m in p.mass.iter_mut() {
        *m = rho / n0;
    }
    Solver::new(cfg, p)
}

/// Fluids of the two-phase benchmark scenes: wetting "water" (μ = 1 mPa·s) and non-wetting
/// "oil" (μ = 2 mPa·s), both ρ₀ = 1000 kg/m³ with Tait γ = 7 and sound speed `c`, and a
/// solid phase when `solid`; pair-wise strengths s_ww = s_nn = s, s_nw = s/2 (so
/// σ = 2λ₂n²(s − s_nw) = λ₂ n² s by the mean-field map of DESIGN §2), s_ws = s,
/// s_ns = 3s/4 (cos θ = (s_ws − s_ns)/(s − s_nw) = 1/2, θ = 60° through the wetting phase).
fn two_fluid_table(
    c: f64,
    sigma: f64,
    h: f64,
    dx: f64,
    solid: bool,
) -> Result<PhaseTable, CoreError> {
    let rho = 1000.0;
    let eos = Eos::Tait(Tait::new(rho, c, 7.0, 0.0)?);
    let n = 1.0 / (dx * dx);
    let s = sigma / (crate::dim::pairwise_lambda(2, h)? * n * n);
    let mut phases = vec![
        Phase::fluid("water", 1e-3, eos)?,
        Phase::fluid("oil", 2e-3, eos)?,
    ];
    let table = if solid {
        phases.push(Phase::solid("solid"));
        vec![
            vec![s, 0.5 * s, s],
            vec![0.5 * s, s, 0.75 * s],
            vec![s, 0.75 * s, 0.0],
        ]
    } else {
        vec![vec![s, 0.5 * s], vec![0.5 * s, s]]
    };
    PhaseTable::new(phases, ViscosityMean::Arithmetic, Some(&table))
}

/// Sound speed for capillarity-dominated scenes: c² = σ/(ρ h δ) with δ = 0.01 (DESIGN §1),
/// times 3 for margin.
fn capillary_sound_speed(sigma: f64, h: f64) -> f64 {
    (3.0 * sigma / (1000.0 * h * 0.01)).sqrt()
}

/// A static 2D drop: an `n × n` lattice of spacing `dx` (h = 4 dx, quintic kernel), the
/// non-wetting phase inside a circle of radius `n·dx/4` in the middle, σ = 0.03 N/m, no
/// gravity. Without `solids` the box is periodic in both directions; with `solids` it is
/// periodic along x only and closed by two walls one h deep below and above (the drop does
/// not touch them), so the same drop runs through the wall machinery (wall extrapolation,
/// fluid–solid pairs). Masses are set so that the lattice is at the rest number density.
pub fn drop_2d(n: usize, dx: f64, solids: bool) -> Result<Solver<2>, CoreError> {
    let h = 4.0 * dx;
    let sigma = 0.03;
    let c = capillary_sound_speed(sigma, h);
    let table = two_fluid_table(c, sigma, h, dx, solids)?;
    let l = n as f64 * dx;
    let layers = if solids { 4usize } else { 0 };
    let domain = Domain::<2>::new(
        Vector::<2>::zeros(),
        Vector::<2>::new(l, l),
        [true, !solids],
    )?;
    let centre = Vector::<2>::new(0.5 * l, 0.5 * l);
    let radius = 0.25 * l;
    let n0 = crate::physics::number_density::lattice_number_density(&Quintic::<2>::new(h)?, dx);
    let mass = 1000.0 / n0;
    let mut p = Particles::<2>::with_capacity(n * (n + 2 * layers));
    let mut id = 0;
    for j in 0..n + 2 * layers {
        for i in 0..n {
            let x = Vector::<2>::new((i as f64 + 0.5) * dx, (j as f64 - layers as f64 + 0.5) * dx);
            let (phase, kind) = if x[1] < 0.0 || x[1] > l {
                (2, Kind::Solid)
            } else if (x - centre).norm() < radius {
                (1, Kind::Fluid)
            } else {
                (0, Kind::Fluid)
            };
            p.push(x, Vector::<2>::zeros(), mass, phase, kind, id);
            id += 1;
        }
    }
    let mut cfg = SolverConfig::new(KernelKind::Quintic, h, dx, domain, table);
    cfg.guards.max_density_deviation = 0.3;
    Solver::new(cfg, p)
}

/// A two-phase scene from sampled positions (m) of a 2D porous medium, e.g. a
/// `pfsph_geometry` micromodel (the core knows no geometry): `fluid` and `solid` particles on
/// a lattice of spacing `dx` (h = 4 dx, quintic kernel) in the box `[lo, hi]`, periodic along
/// x (so the box length along x must be a multiple of `dx` for the lattice to close), closed
/// by the solid along y. Fluid particles with x below `front` (m) are the non-wetting phase,
/// the rest wetting; fluids and wettability as in [`drop_2d`] (σ = 0.03 N/m, θ = 60°), and a
/// body force `g` (m/s²) along x drives the flow. `relaxation_steps` of particle shifting
/// settle the particles that the sampler moved off the lattice near curved walls.
#[allow(clippy::too_many_arguments)]
pub fn porous_two_phase_2d(
    fluid: &[[f64; 2]],
    solid: &[[f64; 2]],
    lo: [f64; 2],
    hi: [f64; 2],
    dx: f64,
    front: f64,
    g: f64,
    relaxation_steps: u64,
) -> Result<Solver<2>, CoreError> {
    let h = 4.0 * dx;
    let sigma = 0.03;
    let c = capillary_sound_speed(sigma, h).max((g * (hi[0] - lo[0]) / 0.01).sqrt());
    let table = two_fluid_table(c, sigma, h, dx, true)?;
    let domain = Domain::<2>::new(
        Vector::<2>::new(lo[0], lo[1]),
        Vector::<2>::new(hi[0], hi[1]),
        [true, false],
    )?;
    let n0 = crate::physics::number_density::lattice_number_density(&Quintic::<2>::new(h)?, dx);
    let mass = 1000.0 / n0;
    let mut p = Particles::<2>::with_capacity(fluid.len() + solid.len());
    let mut id = 0;
    for x in fluid {
        let phase = if x[0] < front { 1 } else { 0 };
        p.push(
            Vector::<2>::new(x[0], x[1]),
            Vector::<2>::zeros(),
            mass,
            phase,
            Kind::Fluid,
            id,
        );
        id += 1;
    }
    for x in solid {
        p.push(
            Vector::<2>::new(x[0], x[1]),
            Vector::<2>::zeros(),
            mass,
            2,
            Kind::Solid,
            id,
        );
        id += 1;
    }
    let mut cfg = SolverConfig::new(KernelKind::Quintic, h, dx, domain, table);
    cfg.body_force = Vector::<2>::new(g, 0.0);
    cfg.guards.max_density_deviation = 0.3;
    cfg.relaxation_steps = relaxation_steps;
    Solver::new(cfg, p)
}
