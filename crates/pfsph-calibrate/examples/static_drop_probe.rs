//! Investigation probe for the static-drop harness (issue 3, docs/calibration.md §11): a
//! periodic box of drops with every numerical knob exposed through environment variables;
//! prints the spurious-current history, where the fastest particle is, and the per-drop
//! pressure jumps of three estimators.
use pfsph_calibrate::analytical_map::{CalibrationInput, analytical};
use pfsph_calibrate::mechanical_pressure::particle_pressures;
use pfsph_calibrate::scene::HarnessParams;
use pfsph_core::domain::Domain;
use pfsph_core::kernel::{Kernel, KernelKind, Quintic};
use pfsph_core::particles::{Kind, Particles, Vector};
use pfsph_core::physics::number_density::lattice_number_density_of;
use pfsph_core::solver::{Solver, SolverConfig};

fn env(name: &str, d: f64) -> f64 {
    std::env::var(name)
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(d)
}

fn main() {
    let sigma = 0.03;
    let dx = 1e-5;
    let hc = env("HC", 4.0);
    let side = env("BOX", 88.0) as usize;
    let drops_s = std::env::var("DROPS").unwrap_or("22,22,14;66,22,12;22,66,10;66,66,8".into());
    let drops: Vec<(f64, f64, f64)> = drops_s
        .split(';')
        .map(|d| {
            let v: Vec<f64> = d.split(',').map(|x| x.parse().unwrap()).collect();
            (v[0], v[1], v[2])
        })
        .collect();
    let steps = env("STEPS", 11000.0) as u64;
    let every = env("EVERY", 500.0) as u64;
    let mut prm = HarnessParams::new(sigma, dx);
    prm.h_over_dx = hc;
    prm.background = env("BG", 12.0);
    prm.sound_factor = env("SOUND", 3.0);
    prm.gamma = env("GAMMA", 7.0);
    prm.ohnesorge = env("OH", 1.0);
    prm.viscosity_ratio = env("RATIO", 1.0);
    prm.time_step.acoustic = env("AC", 0.1);
    prm.time_step.viscous = env("VI", 0.015);
    prm.time_step.force = env("FO", 0.15);
    let jitter = env("JITTER", 0.0);
    let inp = CalibrationInput {
        h_over_dx: hc,
        convention: pfsph_calibrate::Convention {
            kappa: env("KAPPA", 0.5),
            ..Default::default()
        },
        ..CalibrationInput::new(sigma, 90.0, dx)
    };
    let cal = analytical(&inp).unwrap();
    let s = cal.strengths().scaled(env("SF", 1.0 / 1.1095));
    let h = prm.h();
    let l = side as f64 * dx;
    // LATTICE=hex: a triangular lattice of the same number density 1/dx² (spacing
    // a = dx √(2/√3)), in a box of whole rows (an even number) close to side × side.
    let hex = std::env::var("LATTICE").is_ok_and(|v| v == "hex");
    let a = dx * (2.0 / 3f64.sqrt()).sqrt();
    let (nx, ny, lx, ly) = if hex {
        let nx = (l / a).round() as usize;
        let ny = 2 * ((l / (a * 3f64.sqrt() / 2.0)) / 2.0).round() as usize;
        (nx, ny, nx as f64 * a, ny as f64 * a * 3f64.sqrt() / 2.0)
    } else {
        (side, side, l, l)
    };
    let domain =
        Domain::<2>::new(Vector::<2>::zeros(), Vector::<2>::new(lx, ly), [true; 2]).unwrap();
    let phases = prm.phase_table(&s, false).unwrap();
    let kernel = Quintic::<2>::new(h).unwrap();
    // KERNEL=wendland|cubic (default quintic; LATTICE=hex uses the quintic sum).
    let kind = match std::env::var("KERNEL").as_deref() {
        Ok("wendland") => KernelKind::WendlandC2,
        Ok("cubic") => KernelKind::CubicSpline,
        _ => KernelKind::Quintic,
    };
    prm.kernel = kind;
    let n0 = if hex {
        let m = (h / a).ceil() as i64 + 2;
        let mut sum = 0.0;
        for j in -m..=m {
            for i in -m..=m {
                let x = (i as f64 + 0.5 * (j.rem_euclid(2)) as f64) * a;
                let y = j as f64 * a * 3f64.sqrt() / 2.0;
                sum += kernel.w((x * x + y * y).sqrt());
            }
        }
        sum
    } else {
        lattice_number_density_of::<2>(kind, h, dx).unwrap()
    };
    let mass = prm.rho / n0;
    let mut p = Particles::<2>::with_capacity(nx * ny);
    let mut rng: u64 = 12345;
    for j in 0..ny {
        for i in 0..nx {
            let mut x = if hex {
                Vector::<2>::new(
                    (i as f64 + 0.25 + 0.5 * (j % 2) as f64) * a,
                    (j as f64 + 0.5) * a * 3f64.sqrt() / 2.0,
                )
            } else {
                Vector::<2>::new((i as f64 + 0.5) * dx, (j as f64 + 0.5) * dx)
            };
            let inside = drops
                .iter()
                .any(|&(cx, cy, r)| (x - Vector::<2>::new(cx * dx, cy * dx)).norm() < r * dx);
            if jitter > 0.0 {
                for a in 0..2 {
                    rng = rng
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    let u = (rng >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
                    x[a] += jitter * dx * u;
                }
            }
            p.push(
                x,
                Vector::<2>::zeros(),
                mass,
                u8::from(inside),
                Kind::Fluid,
                (j * nx + i) as u64,
            );
        }
    }
    let mut cfg = SolverConfig::new(kind, h, dx, domain, phases);
    cfg.time_step = prm.time_step;
    cfg.guards.max_density_deviation = 0.3;
    cfg.rest_number_density = Some(n0);
    cfg.relaxation_steps = env("RELAX", 0.0) as u64;
    // QUENCH=N: N steps of quenched dynamics first (viscosity of Ohnesorge QOH; every
    // velocity zeroed whenever the conservative power sum m a.v turns negative), then the
    // run proper from that state at rest.
    let quench = env("QUENCH", 0.0) as u64;
    let mu = [prm.mu_w(), prm.mu_n()];
    let mut solver = if quench > 0 {
        let mut qprm = prm;
        qprm.ohnesorge = env("QOH", 0.01);
        let mut qcfg = cfg.clone();
        qcfg.phases = qprm.phase_table(&s, false).unwrap();
        qcfg.time_step = qprm.time_step;
        let mut q = Solver::new(qcfg, p).unwrap();
        let mut zeroed = 0;
        // FIRE (Bitzek et al. 2006) at fixed Δt.
        let (mut alpha, mut npos) = (0.1, 0u64);
        for k in 1..=quench {
            q.step().unwrap();
            let pm = q.particles_mut();
            let (mut pw, mut vv, mut ff) = (0.0, 0.0, 0.0);
            for i in 0..pm.len() {
                let f = pm.acc[i] * pm.mass[i];
                pw += f.dot(&pm.vel[i]);
                vv += pm.vel[i].norm_squared();
                ff += f.norm_squared();
            }
            if pw <= 0.0 {
                pm.vel.iter_mut().for_each(|v| *v = Vector::<2>::zeros());
                zeroed += 1;
                alpha = 0.1;
                npos = 0;
            } else {
                let scale = alpha * (vv / ff.max(1e-300)).sqrt();
                for i in 0..pm.len() {
                    let f = pm.acc[i] * pm.mass[i];
                    pm.vel[i] = pm.vel[i] * (1.0 - alpha) + f * scale;
                }
                npos += 1;
                if npos > 5 {
                    alpha *= 0.99;
                }
            }
            if k % every == 0 {
                let pm = q.particles();
                let ca = (0..pm.len())
                    .map(|i| mu[pm.phase[i] as usize] * pm.vel[i].norm() / sigma)
                    .fold(0.0, f64::max);
                println!("# quench {k} Ca {ca:.3e} zeroed {zeroed}");
            }
        }
        let mut st = q.state();
        st.particles
            .vel
            .iter_mut()
            .for_each(|v| *v = Vector::<2>::zeros());
        st.time = 0.0;
        st.step = 0;
        Solver::from_state(cfg, st).unwrap()
    } else {
        Solver::new(cfg, p).unwrap()
    };
    println!(
        "# box {side} drops {drops_s} bg {} sound {} gamma {} oh {} ratio {} dt {:.3e} ({})",
        prm.background,
        prm.sound_factor,
        prm.gamma,
        prm.ohnesorge,
        prm.viscosity_ratio,
        solver.dt().dt,
        solver.dt().limit.name()
    );
    let t0 = std::time::Instant::now();
    let mut acc: Vec<[f64; 4]> = vec![[0.0; 4]; drops.len()];
    let mut nacc = 0usize;
    let mut hist: Vec<(u64, f64)> = Vec::new();
    for k in 1..=steps {
        solver.step().unwrap();
        if k % every != 0 {
            continue;
        }
        let p = solver.particles();
        let dom = solver.config().domain;
        // Drops: centre and radius from members near the nominal centre.
        let mut info = Vec::new();
        for &(cx, cy, r) in &drops {
            let c0 = Vector::<2>::new(cx * dx, cy * dx);
            let mut c = Vector::<2>::zeros();
            let mut cnt = 0usize;
            for i in 0..p.len() {
                let d = dom.min_image(p.pos[i] - c0);
                if p.phase[i] == 1 && d.norm() < 1.5 * r * dx {
                    c += d;
                    cnt += 1;
                }
            }
            let c = c0 + c / cnt as f64;
            let rl = (cnt as f64 / (std::f64::consts::PI * n0)).sqrt();
            info.push((c, rl, cnt));
        }
        let dist_iface = |x: &Vector<2>| {
            info.iter()
                .map(|(c, r, _)| dom.min_image(x - c).norm() - r)
                .fold(
                    f64::INFINITY,
                    |a: f64, b| if b.abs() < a.abs() { b } else { a },
                )
        };
        let (mut vmax, mut imax) = (0.0, 0);
        let mut ke = 0.0;
        for i in 0..p.len() {
            let v = mu[p.phase[i] as usize] * p.vel[i].norm() / sigma;
            ke += 0.5 * p.mass[i] * p.vel[i].norm_squared();
            if v > vmax {
                vmax = v;
                imax = i;
            }
        }
        // 95th percentile of Ca.
        let mut cas: Vec<f64> = (0..p.len())
            .map(|i| mu[p.phase[i] as usize] * p.vel[i].norm() / sigma)
            .collect();
        cas.sort_by(f64::total_cmp);
        let p95 = cas[cas.len() * 95 / 100];
        let pr = particle_pressures(&solver).unwrap();
        // Outer bulk.
        let mut out = [0.0f64; 3];
        let mut on = 0usize;
        for i in 0..p.len() {
            if info
                .iter()
                .all(|(c, r, _)| dom.min_image(p.pos[i] - c).norm() > r + h)
            {
                out[0] += pr.eos[i];
                out[1] += pr.eos[i] + pr.pairwise_virial[i];
                out[2] += pr.sph_virial[i] + pr.pairwise_virial[i];
                on += 1;
            }
        }
        let mut line = format!(
            "{k:6} {:8.2e} Ca {:.3e} p95 {:.2e} at {:+.2}h ph{} KE {:.3e} |",
            solver.time(),
            vmax,
            p95,
            dist_iface(&p.pos[imax]) / h,
            p.phase[imax],
            ke
        );
        for (di, (c, rl, _)) in info.iter().enumerate() {
            let mut inn = [0.0f64; 3];
            let mut nn = 0usize;
            let mut nsum = 0.0;
            for i in 0..p.len() {
                if dom.min_image(p.pos[i] - c).norm() < rl - h {
                    inn[0] += pr.eos[i];
                    inn[1] += pr.eos[i] + pr.pairwise_virial[i];
                    inn[2] += pr.sph_virial[i] + pr.pairwise_virial[i];
                    nsum += p.n[i];
                    nn += 1;
                }
            }
            let r = rl * (n0 / (nsum / nn as f64)).sqrt();
            let j: Vec<f64> = (0..3)
                .map(|q| (inn[q] / nn as f64 - out[q] / on as f64) * r / sigma)
                .collect();
            if k > steps / 2 {
                for q in 0..3 {
                    acc[di][q] += j[q];
                }
                acc[di][3] += r / dx;
            }
            line += &format!(" R{:.2} {:.3}/{:.3}/{:.3}", r / dx, j[0], j[1], j[2]);
        }
        if k > steps / 2 {
            nacc += 1;
        }
        hist.push((k, vmax));
        println!("{line}");
        if std::env::var("TRACK").is_ok() {
            let mut idx: Vec<usize> = (0..p.len()).collect();
            idx.sort_by(|&a, &b| p.vel[b].norm().total_cmp(&p.vel[a].norm()));
            for &i in idx.iter().take(4) {
                let (di, dd) = info
                    .iter()
                    .enumerate()
                    .map(|(q, (c, r, _))| (q, dom.min_image(p.pos[i] - c).norm() - r))
                    .min_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
                    .unwrap();
                let rel = dom.min_image(p.pos[i] - info[di].0);
                let ang = rel[1].atan2(rel[0]).to_degrees();
                let vr = p.vel[i].dot(&rel) / rel.norm();
                println!(
                    "    id {:5} ph{} drop {di} d {:+.2}h ang {:6.1} Ca {:.2e} vr/|v| {:+.2} n/n0 {:.3}",
                    p.id[i],
                    p.phase[i],
                    dd / h,
                    ang,
                    mu[p.phase[i] as usize] * p.vel[i].norm() / sigma,
                    vr / p.vel[i].norm(),
                    p.n[i] / n0
                );
            }
        }
    }
    let n = nacc as f64;
    let mut x = Vec::new();
    let mut ys = [Vec::new(), Vec::new(), Vec::new()];
    for a in &acc {
        let r = a[3] / n;
        println!(
            "# mean R {:.3}: dP R/sigma eos {:.4} mech {:.4} virial {:.4}",
            r,
            a[0] / n,
            a[1] / n,
            a[2] / n
        );
        x.push(1.0 / (r * dx));
        for q in 0..3 {
            ys[q].push(a[q] / n * sigma / (r * dx));
        }
    }
    if x.len() >= 2 {
        for (q, name) in ["eos", "mech", "virial"].iter().enumerate() {
            let f = pfsph_calibrate::line_fit::fit_line(&x, &ys[q]).unwrap();
            println!(
                "# fit {name}: sigma/target {:.4} intercept {:+.4} sigma/h R2 {:.5}",
                f.slope / sigma,
                f.intercept * h / sigma,
                f.r_squared
            );
        }
    }
    let mx = |a: f64, b: f64| {
        hist.iter()
            .filter(|(k, _)| *k as f64 > a * steps as f64 && *k as f64 <= b * steps as f64)
            .map(|(_, c)| *c)
            .fold(0.0, f64::max)
    };
    println!(
        "# Ca max 2nd half {:.3e}, growth {:.3}, last {:.3e}",
        mx(0.5, 1.0),
        mx(0.75, 1.0) / mx(0.5, 0.75),
        hist.last().map_or(0.0, |h| h.1)
    );
    println!("# wall {:.1} s", t0.elapsed().as_secs_f64());
}
