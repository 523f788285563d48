//! The initial relaxation (`Solver::relax`, particle shifting with the step of
//! `physics::particle_shifting::stiffest_mode`) must converge: a lattice perturbed by small
//! random displacements returns to a uniform number density, for every kernel. With the
//! earlier fixed step δr = −0.25 h² ∇C the stiffest lattice mode was amplified 2.3× per
//! iteration (quintic, h = 4 Δx) and the largest |n/n₀ − 1| grew instead.

mod common;

use pfsph_core::prelude::*;

fn perturbed_lattice(kernel: KernelKind, hdx: f64, jitter: f64, seed: u64) -> Solver<2> {
    let (cfg, p) = perturbed_lattice_config(kernel, hdx, jitter, seed);
    Solver::new(cfg, p).unwrap()
}

/// The configuration and particles of [`perturbed_lattice`]: two fluids on a 32 × 32
/// periodic lattice jittered by `jitter`·Δx.
fn perturbed_lattice_config(
    kernel: KernelKind,
    hdx: f64,
    jitter: f64,
    seed: u64,
) -> (SolverConfig<2>, Particles<2>) {
    let dx = 1e-5;
    let (domain, p) = common::periodic_box(32, 32, dx, jitter, seed);
    let eos = Eos::Tait(Tait::new(1000.0, 1.0, 7.0, 0.0).unwrap());
    let phases = PhaseTable::new(
        vec![
            Phase::fluid("w", 1e-3, eos).unwrap(),
            Phase::fluid("n", 1e-3, eos).unwrap(),
        ],
        ViscosityMean::Arithmetic,
        None,
    )
    .unwrap();
    let mut cfg = SolverConfig::new(kernel, hdx * dx, dx, domain, phases);
    cfg.guards.max_density_deviation = 0.5;
    (cfg, p)
}

#[test]
fn relaxation_returns_a_perturbed_lattice_to_uniform_density_for_every_kernel() {
    let mut failures = Vec::new();
    for kernel in KernelKind::ALL {
        for hdx in [3.0, 4.0] {
            // The cubic B-spline at h = 3 Δx has a transverse lattice mode of negative
            // curvature (λ_min h² = −0.80 against λ̂h² = 8.4; the pairing regime of that
            // kernel): shifting grows it at any positive step, so it is not a case to pass.
            if kernel == KernelKind::CubicSpline && hdx == 3.0 {
                continue;
            }
            for seed in [1, 2] {
                // Displacements within ±0.02 Δx: below the 0.05 Δx cap, the linear regime.
                let mut s = perturbed_lattice(kernel, hdx, 0.04, seed);
                let before = s.relax(0).unwrap();
                let after = s.relax(30).unwrap();
                assert!(
                    before > 1e-3,
                    "the perturbation must be measurable ({before})"
                );
                if after >= 0.2 * before {
                    failures.push(format!(
                        "{kernel:?} h/dx {hdx} seed {seed}: max |n/n0 - 1| {before:.3e} -> {after:.3e} after 30 iterations"
                    ));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn relaxation_leaves_an_unperturbed_lattice_where_it_is() {
    let mut s = perturbed_lattice(KernelKind::Quintic, 4.0, 0.0, 1);
    let before: Vec<_> = s.particles().pos.clone();
    let dev = s.relax(30).unwrap();
    assert!(dev < 1e-12, "{dev}");
    for (a, b) in before.iter().zip(&s.particles().pos) {
        assert!((a - b).norm() < 1e-12 * 1e-5, "{a:?} moved to {b:?}");
    }
}

/// A jittered periodic lattice of one fluid, advected at a uniform 0.3 c: the same lattice
/// seen from a moving frame, so only its acoustic noise can evolve. Particle-scale acoustic
/// Reynolds number c h/ν = 400 (the drainage micromodels run at about 1400), so the noise
/// is damped only slowly by viscosity.
fn advected_lattice(jitter: f64, shifting: f64) -> Solver<2> {
    let dx = 1e-5;
    let (domain, mut p) = common::periodic_box(32, 32, dx, jitter, 1);
    for i in 0..p.len() {
        p.phase[i] = 0;
        p.vel[i] = Vector::<2>::new(0.3, 0.0);
    }
    let eos = Eos::Tait(Tait::new(1000.0, 1.0, 7.0, 0.0).unwrap());
    let phases = PhaseTable::new(
        vec![Phase::fluid("w", 1e-4, eos).unwrap()],
        ViscosityMean::Arithmetic,
        None,
    )
    .unwrap();
    let mut cfg = SolverConfig::new(KernelKind::Quintic, 4.0 * dx, dx, domain, phases);
    cfg.guards.max_density_deviation = 0.5;
    cfg.shifting = shifting;
    Solver::new(cfg, p).unwrap()
}

fn momentum(s: &Solver<2>) -> Vector<2> {
    let p = s.particles();
    p.vel
        .iter()
        .zip(&p.mass)
        .fold(Vector::<2>::zeros(), |acc, (v, m)| acc + v * *m)
}

/// Shifting during the run (Lind et al. 2012, `SolverConfig::shifting`) removes the lattice
/// noise that the equations of motion alone leave ringing, and touches neither mass nor
/// momentum (it moves particles, not velocities).
#[test]
fn shifting_during_the_run_smooths_an_advected_jittered_lattice() {
    let mut dev = Vec::new();
    for a in [0.0, 1.0] {
        let mut s = advected_lattice(0.04, a);
        let m0 = momentum(&s);
        let start = s.last_step().max_density_deviation;
        let mut info = s.last_step();
        for _ in 0..200 {
            info = s.step().unwrap();
        }
        let m1 = momentum(&s);
        assert!(
            (m1 - m0).norm() < 1e-12 * m0.norm(),
            "A = {a}: momentum {m0:?} -> {m1:?}"
        );
        dev.push((start, info.max_density_deviation));
    }
    eprintln!("max |n/n0 - 1| (start, after 200 steps) without / with shifting: {dev:?}");
    let (without, with) = (dev[0].1, dev[1].1);
    assert!(
        with < 0.2 * without,
        "with shifting {with:.3e}, without {without:.3e}"
    );
}

/// An unperturbed advected lattice has ∇C = 0: shifting moves nothing.
#[test]
fn shifting_leaves_an_advected_perfect_lattice_uniform() {
    let mut s = advected_lattice(0.0, 1.0);
    for _ in 0..50 {
        s.step().unwrap();
    }
    assert!(
        s.last_step().max_density_deviation < 1e-10,
        "{}",
        s.last_step().max_density_deviation
    );
}

/// A shifting coefficient outside [0, 10] is refused by name, at construction and by the
/// setter.
#[test]
fn a_bad_shifting_coefficient_is_refused_by_name() {
    let mut s = advected_lattice(0.0, 0.0);
    for bad in [-1.0, 11.0, f64::NAN] {
        let e = s.set_shifting(bad).unwrap_err().to_string();
        assert!(e.contains("shifting"), "{e}");
    }
    s.set_shifting(2.0).unwrap();
    let (mut cfg, p) = perturbed_lattice_config(KernelKind::Quintic, 3.0, 0.0, 1);
    cfg.shifting = -0.5;
    let e = Solver::new(cfg, p).unwrap_err().to_string();
    assert_eq!(
        e,
        "invalid parameter `shifting` = -0.5: a shifting coefficient in [0, 10]"
    );
}

/// Shifting keeps the run bit-identical across thread counts.
#[test]
fn shifting_is_bitwise_the_same_on_one_and_two_threads() {
    let run = |threads: usize| {
        common::on_threads(threads, || {
            let mut s = advected_lattice(0.04, 1.0);
            for _ in 0..50 {
                s.step().unwrap();
            }
            s.particles().pos.clone()
        })
    };
    assert!(run(1) == run(2));
}

/// The shift fused into the blocked force pass (`PassOptions::fused_shift`, the default) is
/// bitwise the separate pass `particle_shifting::run_shifts`, its oracle: two-fluid scenes
/// with walls (the solid tag and the solids' 1/n₀ weight) and with and without the
/// pair-wise term's inlined block, on the AVX2 twins and on the baseline code.
/// A scene of the fused-pass tests: its name and how to build it.
type Build = (&'static str, fn() -> Solver<2>);

/// The two-phase channel, the one-fluid channel and the two-phase drop between walls.
const FUSED_PASS_SCENES: [Build; 3] = [
    ("two-phase channel", || {
        pfsph_core::scenes::channel_2d(40, 40, 1e-5, true).unwrap()
    }),
    ("one-fluid channel", || {
        pfsph_core::scenes::channel_2d(40, 40, 1e-5, false).unwrap()
    }),
    ("drop between walls", || {
        pfsph_core::scenes::drop_2d(48, 1e-5, true).unwrap()
    }),
];

#[test]
fn the_fused_shift_is_bitwise_the_separate_pass() {
    use pfsph_core::physics::PassOptions;
    for (name, build) in FUSED_PASS_SCENES {
        for simd in [true, false] {
            let run = |shifting: f64, fused: bool| {
                let mut s = build();
                s.set_shifting(shifting).unwrap();
                s.set_pass_options(PassOptions {
                    simd,
                    fused_shift: fused,
                    ..PassOptions::default()
                });
                for _ in 0..60 {
                    s.step().unwrap();
                }
                s.particles().pos.clone()
            };
            let fused = run(1.0, true);
            assert!(
                fused == run(1.0, false),
                "{name}, simd {simd}: fused and separate shifts differ"
            );
            assert!(
                fused != run(0.0, true),
                "{name}, simd {simd}: shifting moved nothing, so the comparison is empty"
            );
        }
    }
}

/// The repulsive core fused into the blocked force pass (`PassOptions::fused_core`, the
/// default) is bitwise the separate pass `repulsive_core::add_core_accelerations`, its
/// oracle: two-fluid scenes with and without walls, with and without the fused shift, on
/// the AVX2 twins and on the baseline code; and the core moves the particles (so the
/// comparison is not empty), in the one-fluid channel too.
#[test]
fn the_fused_core_is_bitwise_the_separate_pass() {
    use pfsph_core::physics::PassOptions;
    // The one-fluid channel has no pair-wise term: its core runs the separate pass whatever
    // the option, which checks that the core acts there too.
    for (name, build) in FUSED_PASS_SCENES {
        for (simd, shifting) in [(true, 1.0), (false, 1.0), (true, 0.0)] {
            let run = |core: bool, fused: bool| {
                let mut s = build();
                s.set_shifting(shifting).unwrap();
                // A core as strong as the like-phase pair-wise strength (1 µN/m in the
                // one-fluid channel, which has none).
                let like = s.config().phases.s(0, 0);
                let s_core = match (core, like > 0.0) {
                    (false, _) => 0.0,
                    (true, true) => like,
                    (true, false) => 1e-6,
                };
                s.set_repulsive_core(s_core).unwrap();
                s.set_pass_options(PassOptions {
                    simd,
                    fused_core: fused,
                    ..PassOptions::default()
                });
                for _ in 0..60 {
                    s.step().unwrap();
                }
                (s.particles().pos.clone(), s.particles().vel.clone())
            };
            let fused = run(true, true);
            assert!(
                fused == run(true, false),
                "{name}, simd {simd}, shifting {shifting}: fused and separate cores differ"
            );
            assert!(
                fused.0 != run(false, true).0,
                "{name}, simd {simd}, shifting {shifting}: the core moved nothing"
            );
        }
    }
}

#[test]
fn a_negative_or_non_finite_core_is_refused_by_name() {
    let mut s = pfsph_core::scenes::drop_2d(16, 1e-5, false).unwrap();
    for bad in [-1.0, f64::NAN, f64::INFINITY] {
        let e = s.set_repulsive_core(bad).unwrap_err().to_string();
        assert!(e.contains("repulsive_core"), "{e}");
        assert!(e.contains("non-negative"), "{e}");
    }
    assert_eq!(s.config().repulsive_core, 0.0, "a refused core is not kept");
}
