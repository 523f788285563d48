//! `cargo xtask bench [--quick] [--ablation <text>] [--json <file>] [--out <dir>]`:
//! throughput of the step loop.
//!
//! Named scenes (pfsph-core `scenes`): a single-phase body-force channel, a static
//! two-phase drop (periodic box) and drainage in a Zhang et al. (2011) micromodel (the
//! `pfsph-geometry` preset, periodic along the flow), at about 10k, 100k and 1M particles
//! (`--quick`: 10k and 100k, fewer steps), each on rayon pools of 1 and 2 threads. Every case
//! runs in a child process of its own (`bench --case <json>`), so that its peak memory
//! (VmHWM) is its own and one case's caches do not warm the next.
//!
//! Reported per case: the median step time over the timed steps, particle-steps per second,
//! pair visits per second (directed neighbour-list entries × 2 pair passes, density and
//! forces), the time split from `Solver::timers`, peak and resident memory per particle,
//! and the two yardsticks measured side by side in the same process, step by step
//! interleaved: the whole step over the minimal pair loop, and the plain reference loop over
//! the whole step. Ablations (1 thread, interleaved step by step on identical scenes): the
//! one-fluid channel against the same channel forced through the two-phase path, the drop
//! with and without walls, each `PassOptions` choice against the default on drainage,
//! particle shifting fused and separate, and the repulsive core fused and separate.
//! `--ablation <text>` runs only the ablations whose name contains `<text>` (and no
//! throughput case).
//!
//! Writes `bench.json` (or `--json <file>`), `bench.md` (the tables) into `--out`
//! (default `target/bench`) and prints the tables.

use anyhow::{Context, Result, bail};
use pfsph_core::physics::yardsticks::{MinimalOutput, ReferenceLoop, minimal_pair_loop};
use pfsph_core::physics::{ForceLoop, PassOptions, Scan};
use pfsph_core::prelude::*;
use pfsph_core::scenes;
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Instant;

/// Lattice spacing of every bench scene but drainage (m).
const DX: f64 = 1e-5;

/// What one child process measures.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
enum Case {
    /// One scene at one size on one pool.
    Throughput {
        scene: String,
        target: usize,
        threads: usize,
        warm: usize,
        steps: usize,
        /// Timed rounds of step + minimal loop + reference loop.
        yardstick_rounds: usize,
    },
    /// Variants run interleaved step by step; ratios to the first.
    Ablation {
        name: String,
        target: usize,
        threads: usize,
        warm: usize,
        steps: usize,
        variants: Vec<Variant>,
    },
}

#[derive(Debug, Clone, Serialize, Deserialize)]
struct Variant {
    label: String,
    scene: String,
    /// Comma list for [`options`].
    options: String,
    force_all_terms: bool,
}

/// Time split of the timed steps (fractions of the solver's own total).
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
struct Split {
    neighbour_search: f64,
    density: f64,
    forces: f64,
    integration: f64,
    boundaries: f64,
}

/// One result row of `bench.json`.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
struct Row {
    /// "throughput" or "ablation".
    kind: String,
    scene: String,
    /// Ablation name and variant label (empty for throughput rows).
    ablation: String,
    variant: String,
    particles: usize,
    fluid: usize,
    solid: usize,
    threads: usize,
    steps: usize,
    median_step_s: f64,
    particle_steps_per_second: f64,
    pair_visits_per_second: f64,
    /// Directed neighbour-list entries per particle.
    pairs_per_particle: f64,
    ns_per_particle_step: f64,
    split: Split,
    /// VmHWM and VmRSS of the child process after the timed steps (bytes per particle).
    peak_bytes_per_particle: f64,
    resident_bytes_per_particle: f64,
    /// Yardsticks (throughput rows): medians of the interleaved rounds.
    yardstick_step_s: f64,
    minimal_loop_s: f64,
    step_over_minimal: f64,
    reference_loop_s: f64,
    reference_over_step: f64,
    /// Ablation rows: median step time over the first variant's, and per particle-step.
    ratio_to_first: f64,
    per_particle_ratio_to_first: f64,
}

/// Entry point.
pub fn run(args: &[String]) -> Result<()> {
    let mut quick = false;
    let mut only: Option<String> = None;
    let mut json: Option<PathBuf> = None;
    let mut out = PathBuf::from("target/bench");
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--quick" => quick = true,
            "--ablation" => {
                only = Some(
                    it.next()
                        .context("--ablation needs a text (part of an ablation's name)")?
                        .clone(),
                )
            }
            "--json" => json = Some(it.next().context("--json needs a file")?.into()),
            "--out" => out = it.next().context("--out needs a directory")?.into(),
            "--case" => {
                let spec = it.next().context("--case needs a JSON case")?;
                return child(serde_json::from_str(spec).context("parsing --case")?);
            }
            other => bail!(
                "unknown option `{other}` (use --quick, --ablation <text>, --json <file>, --out <dir>)"
            ),
        }
    }
    let mut cases = plan(quick);
    if let Some(text) = &only {
        cases.retain(|c| matches!(c, Case::Ablation { name, .. } if name.contains(text.as_str())));
        if cases.is_empty() {
            bail!(
                "--ablation `{text}`: no ablation's name contains it (they are: {})",
                ablation_names(quick).join("; ")
            );
        }
    }
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    let json = json.unwrap_or_else(|| out.join("bench.json"));
    let mut rows = Vec::new();
    let total = cases.len();
    for (k, case) in cases.into_iter().enumerate() {
        eprintln!("[{}/{total}] {}", k + 1, serde_json::to_string(&case)?);
        let got = spawn(&case)?;
        for r in &got {
            eprintln!(
                "    {} {} {} {} particles, {} thread(s): {:.3e} particle-steps/s, {:.3e} pair visits/s",
                r.kind,
                r.scene,
                r.variant,
                r.particles,
                r.threads,
                r.particle_steps_per_second,
                r.pair_visits_per_second
            );
        }
        rows.extend(got);
    }
    let cmd = format!(
        "cargo xtask bench{}{}{}",
        if quick { " --quick" } else { "" },
        only.as_ref()
            .map(|t| format!(" --ablation '{t}'"))
            .unwrap_or_default(),
        if args.iter().any(|a| a == "--json") {
            format!(" --json {}", json.display())
        } else {
            String::new()
        }
    );
    let md = tables(&rows, &cmd);
    std::fs::write(&json, serde_json::to_string_pretty(&rows)? + "\n")
        .with_context(|| format!("writing {}", json.display()))?;
    let md_path = out.join("bench.md");
    std::fs::write(&md_path, &md).with_context(|| format!("writing {}", md_path.display()))?;
    println!("{md}");
    eprintln!("wrote {} and {}", json.display(), md_path.display());
    Ok(())
}

/// The names of the ablations of a run.
fn ablation_names(quick: bool) -> Vec<String> {
    plan(quick)
        .into_iter()
        .filter_map(|c| match c {
            Case::Ablation { name, .. } => Some(name),
            Case::Throughput { .. } => None,
        })
        .collect()
}

/// The cases of a run.
fn plan(quick: bool) -> Vec<Case> {
    let sizes: Vec<(usize, usize, usize, usize)> = if quick {
        // (target, warm, steps, yardstick rounds)
        vec![(10_000, 3, 15, 5), (100_000, 2, 7, 3)]
    } else {
        // 10k: 201 timed steps (≈ 0.5–1 s): with 41 the 2-thread median moved by 30 % from
        // run to run on the shared machine (2.2–2.9 ms), with 201 by 0.5 %.
        vec![
            (10_000, 20, 201, 11),
            (100_000, 5, 41, 7),
            (1_000_000, 2, 7, 3),
        ]
    };
    let mut v = Vec::new();
    for scene in ["channel", "drop", "drainage"] {
        for &(target, warm, steps, rounds) in &sizes {
            for threads in [1, 2] {
                v.push(Case::Throughput {
                    scene: scene.into(),
                    target,
                    threads,
                    warm,
                    steps,
                    yardstick_rounds: rounds,
                });
            }
        }
    }
    let (target, warm, steps) = if quick {
        (30_000, 2, 9)
    } else {
        (100_000, 3, 21)
    };
    let var = |label: &str, scene: &str, options: &str, force: bool| Variant {
        label: label.into(),
        scene: scene.into(),
        options: options.into(),
        force_all_terms: force,
    };
    v.push(Case::Ablation {
        name: "one-fluid channel vs two-phase path".into(),
        target,
        threads: 1,
        warm,
        steps,
        variants: vec![
            var("one-fluid (default)", "channel", "default", false),
            var("forced two-phase path", "channel", "default", true),
        ],
    });
    v.push(Case::Ablation {
        name: "drop without and with walls".into(),
        target,
        threads: 1,
        warm,
        steps,
        variants: vec![
            var("periodic box, no solids", "drop", "default", false),
            var("walls (h deep) along y", "drop_solid", "default", false),
        ],
    });
    let mut opts = vec![var("default", "drainage", "default", false)];
    for (label, o) in [
        ("1 cell per h", "cells1"),
        ("3 cells per h", "cells3"),
        ("branchy density scan", "branchy"),
        ("scalar force loop", "scalar"),
        ("generic force loop (per-pair term tests)", "generic"),
        ("no AVX2 twins", "nosimd"),
    ] {
        opts.push(var(label, "drainage", o, false));
    }
    v.push(Case::Ablation {
        name: "pass options on drainage".into(),
        target,
        threads: 1,
        warm,
        steps,
        variants: opts,
    });
    v.push(Case::Ablation {
        name: "particle shifting on drainage".into(),
        target,
        threads: 1,
        warm,
        steps,
        variants: vec![
            var("no shifting (default)", "drainage", "default", false),
            var(
                "A = 1, fused into the force pass",
                "drainage",
                "shift",
                false,
            ),
            var("A = 1, separate pass", "drainage", "sepshift", false),
        ],
    });
    v.push(Case::Ablation {
        name: "repulsive core on drainage".into(),
        target,
        threads: 1,
        warm,
        steps,
        variants: vec![
            var("no core (default)", "drainage", "default", false),
            var("core, fused into the force pass", "drainage", "core", false),
            var("core, separate pass", "drainage", "sepcore", false),
        ],
    });
    v
}

/// Run one case in a child process of this executable and read its rows.
fn spawn(case: &Case) -> Result<Vec<Row>> {
    let exe = std::env::current_exe().context("locating the xtask executable")?;
    let out = std::process::Command::new(exe)
        .arg("bench")
        .arg("--case")
        .arg(serde_json::to_string(case)?)
        .stderr(std::process::Stdio::inherit())
        .output()
        .context("running a bench case")?;
    if !out.status.success() {
        bail!(
            "bench case failed ({}): {}",
            out.status,
            serde_json::to_string(case)?
        );
    }
    let text = String::from_utf8(out.stdout).context("child output")?;
    let line = text
        .lines()
        .find_map(|l| l.strip_prefix("ROWS "))
        .context("child printed no rows")?;
    Ok(serde_json::from_str(line)?)
}

/// What a variant's option list sets: pass options, the in-run shifting coefficient, and
/// whether the scene gets a repulsive core.
struct VariantOptions {
    pass: PassOptions,
    shifting: f64,
    core: bool,
}

/// The options of a variant's option list.
fn options(spec: &str) -> Result<VariantOptions> {
    let mut o = PassOptions::default();
    let mut shifting = 0.0;
    let mut core = false;
    for part in spec.split(',').filter(|s| !s.is_empty()) {
        match part {
            "default" => {}
            "cells1" => o.cells_per_h = 1,
            "cells2" => o.cells_per_h = 2,
            "cells3" => o.cells_per_h = 3,
            "branchy" => o.scan = Scan::Branchy,
            "branchless" => o.scan = Scan::Branchless,
            "blocked" => o.force_loop = ForceLoop::Blocked,
            "scalar" => o.force_loop = ForceLoop::Scalar,
            "generic" => o.force_loop = ForceLoop::Generic,
            "nosimd" => o.simd = false,
            // Particle shifting during the run, A = 1: fused into the force pass (the
            // solver's default when shifting is on) or as its separate pass.
            "shift" => shifting = 1.0,
            "sepshift" => {
                shifting = 1.0;
                o.fused_shift = false;
            }
            // A repulsive core (`physics::repulsive_core`) as strong as the like-phase
            // pair-wise strength: fused into the force pass (the default) or as its separate
            // pass. Its cost is that of the pairs inside h/3, whatever the strength.
            "core" => core = true,
            "sepcore" => {
                core = true;
                o.fused_core = false;
            }
            other => bail!("unknown pass option `{other}`"),
        }
    }
    Ok(VariantOptions {
        pass: o,
        shifting,
        core,
    })
}

/// A bench scene of about `target` particles.
fn build(scene: &str, target: usize) -> Result<Solver<2>> {
    let side = |extra_rows: usize| -> usize {
        // n × (n + extra) ≈ target.
        let e = extra_rows as f64;
        ((-e + (e * e + 4.0 * target as f64).sqrt()) / 2.0)
            .round()
            .max(8.0) as usize
    };
    Ok(match scene {
        "channel" => {
            let n = side(8);
            scenes::channel_2d(n, n, DX, false)?
        }
        "channel2" => {
            let n = side(8);
            scenes::channel_2d(n, n, DX, true)?
        }
        "drop" => scenes::drop_2d(side(0), DX, false)?,
        "drop_solid" => scenes::drop_2d(side(8), DX, true)?,
        "drainage" => drainage(target)?,
        other => bail!("unknown scene `{other}`"),
    })
}

/// Drainage in a Zhang et al. (2011) micromodel, unscaled (300 µm posts, 40 µm throats),
/// dx = throat/8 = 5 µm, h = 4 dx, no manifolds and periodic along the flow, the
/// non-wetting phase in the first quarter, driven by g = 2 m/s² along x. `k × k` posts with
/// k chosen for about `target` particles.
fn drainage(target: usize) -> Result<Solver<2>> {
    use pfsph_geometry::generators::Zhang2011;
    use pfsph_geometry::sampling::{SampleOptions, sample};
    let sampled = |k: usize| -> Result<(pfsph_geometry::sampling::Sampled, [f64; 4])> {
        let z = Zhang2011 {
            rows: k,
            cols: k,
            manifold: Some(0.0),
            ..Zhang2011::default()
        };
        let medium = z.build().map_err(|e| anyhow::anyhow!("{e}"))?;
        let dx = z.default_dx();
        let s = sample(&medium, &SampleOptions::new(dx, 4.0 * dx))
            .map_err(|e| anyhow::anyhow!("{e}"))?;
        let d = medium.domain();
        Ok((s, [d.x_min, d.x_max, d.y_min, d.y_max]))
    };
    // Particles grow as k (k + 1) (k columns, k + 1 post spacings across).
    let (probe, _) = sampled(2)?;
    let per = (probe.fluid.len() + probe.solid.len()) as f64 / 6.0;
    let k = ((-1.0 + (1.0 + 4.0 * target as f64 / per).sqrt()) / 2.0)
        .round()
        .max(1.0) as usize;
    let (s, [x0, x1, y0, y1]) = sampled(k)?;
    let front = x0 + 0.25 * (x1 - x0);
    Ok(scenes::porous_two_phase_2d(
        &s.fluid,
        &s.solid,
        [x0, y0],
        [x1, y1],
        s.dx,
        front,
        2.0,
        10,
    )?)
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// VmHWM and VmRSS of this process (bytes); zeros where /proc is not there.
fn memory() -> (f64, f64) {
    let Ok(s) = std::fs::read_to_string("/proc/self/status") else {
        return (0.0, 0.0);
    };
    let field = |name: &str| -> f64 {
        s.lines()
            .find_map(|l| l.strip_prefix(name))
            .and_then(|r| r.split_whitespace().next())
            .and_then(|v| v.parse::<f64>().ok())
            .map_or(0.0, |kb| kb * 1024.0)
    };
    (field("VmHWM:"), field("VmRSS:"))
}

fn split(a: &pfsph_core::solver::Timers, b: &pfsph_core::solver::Timers) -> Split {
    let d = |x: std::time::Duration, y: std::time::Duration| (y - x).as_secs_f64();
    let total = d(a.total(), b.total()).max(1e-300);
    Split {
        neighbour_search: d(a.neighbour_search, b.neighbour_search) / total,
        density: d(a.density, b.density) / total,
        forces: d(a.forces, b.forces) / total,
        integration: d(a.integration, b.integration) / total,
        boundaries: d(a.boundaries, b.boundaries) / total,
    }
}

fn base_row(kind: &str, scene: &str, s: &Solver<2>, threads: usize, steps: usize) -> Row {
    let (fluid, solid, _) = s.particles().count_by_kind();
    let n = s.particles().len();
    Row {
        kind: kind.into(),
        scene: scene.into(),
        particles: n,
        fluid,
        solid,
        threads,
        steps,
        pairs_per_particle: s.pair_count() as f64 / n as f64,
        ..Row::default()
    }
}

fn rates(r: &mut Row, pairs: usize, med: f64) {
    r.median_step_s = med;
    r.particle_steps_per_second = r.particles as f64 / med;
    r.pair_visits_per_second = 2.0 * pairs as f64 / med;
    r.ns_per_particle_step = med * 1e9 / r.particles as f64;
}

/// The child side: measure `case` and print `ROWS <json>`.
fn child(case: Case) -> Result<()> {
    let (threads, steps) = match &case {
        Case::Throughput { threads, steps, .. } | Case::Ablation { threads, steps, .. } => {
            (*threads, *steps)
        }
    };
    if threads == 0 || steps == 0 {
        bail!("--case: `threads` and `steps` must be at least 1 (got {threads} and {steps})");
    }
    match &case {
        Case::Throughput {
            yardstick_rounds: 0,
            ..
        } => bail!("--case: `yardstick_rounds` must be at least 1"),
        Case::Ablation { variants, .. } if variants.is_empty() => {
            bail!("--case: an ablation needs at least one variant")
        }
        _ => {}
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .context("building the thread pool")?;
    let rows = pool.install(|| measure(&case))?;
    println!("ROWS {}", serde_json::to_string(&rows)?);
    Ok(())
}

fn measure(case: &Case) -> Result<Vec<Row>> {
    match case {
        Case::Throughput {
            scene,
            target,
            threads,
            warm,
            steps,
            yardstick_rounds,
        } => {
            let mut s = build(scene, *target)?;
            for _ in 0..*warm {
                s.step()?;
            }
            let t0 = s.timers();
            let mut times = Vec::with_capacity(*steps);
            for _ in 0..*steps {
                let a = Instant::now();
                s.step()?;
                times.push(a.elapsed().as_secs_f64());
            }
            let t1 = s.timers();
            let (hwm, rss) = memory();
            let mut r = base_row("throughput", scene, &s, *threads, *steps);
            rates(&mut r, s.pair_count(), median(&mut times));
            r.split = split(&t0, &t1);
            r.peak_bytes_per_particle = hwm / r.particles as f64;
            r.resident_bytes_per_particle = rss / r.particles as f64;
            // Yardsticks, interleaved with steps.
            let mut minimal = MinimalOutput::<2>::default();
            let mut reference = ReferenceLoop::<2>::default();
            minimal_pair_loop(&s, &mut minimal)?;
            reference.run(&s)?;
            let (mut ts, mut tm, mut tr) = (Vec::new(), Vec::new(), Vec::new());
            for _ in 0..*yardstick_rounds {
                let a = Instant::now();
                s.step()?;
                ts.push(a.elapsed().as_secs_f64());
                let a = Instant::now();
                minimal_pair_loop(&s, &mut minimal)?;
                tm.push(a.elapsed().as_secs_f64());
                std::hint::black_box(&minimal);
                let a = Instant::now();
                std::hint::black_box(reference.run(&s)?);
                tr.push(a.elapsed().as_secs_f64());
            }
            r.yardstick_step_s = median(&mut ts);
            r.minimal_loop_s = median(&mut tm);
            r.reference_loop_s = median(&mut tr);
            r.step_over_minimal = r.yardstick_step_s / r.minimal_loop_s;
            r.reference_over_step = r.reference_loop_s / r.yardstick_step_s;
            Ok(vec![r])
        }
        Case::Ablation {
            name,
            target,
            threads,
            warm,
            steps,
            variants,
        } => {
            let mut solvers = Vec::new();
            for v in variants {
                let mut s = build(&v.scene, *target)?;
                let o = options(&v.options)?;
                s.set_pass_options(o.pass);
                s.set_shifting(o.shifting)?;
                if o.core {
                    let like = s.config().phases.s(0, 0);
                    s.set_repulsive_core(like)?;
                }
                s.set_force_all_terms(v.force_all_terms);
                for _ in 0..*warm {
                    s.step()?;
                }
                solvers.push(s);
            }
            let t0: Vec<_> = solvers.iter().map(Solver::timers).collect();
            let mut times = vec![Vec::with_capacity(*steps); solvers.len()];
            for _ in 0..*steps {
                for (s, t) in solvers.iter_mut().zip(times.iter_mut()) {
                    let a = Instant::now();
                    s.step()?;
                    t.push(a.elapsed().as_secs_f64());
                }
            }
            let mut rows: Vec<Row> = Vec::new();
            for (k, (v, s)) in variants.iter().zip(&solvers).enumerate() {
                let mut r = base_row("ablation", &v.scene, s, *threads, *steps);
                r.ablation = name.clone();
                r.variant = v.label.clone();
                rates(&mut r, s.pair_count(), median(&mut times[k]));
                r.split = split(&t0[k], &s.timers());
                if let Some(first) = rows.first() {
                    r.ratio_to_first = r.median_step_s / first.median_step_s;
                    r.per_particle_ratio_to_first =
                        r.ns_per_particle_step / first.ns_per_particle_step;
                } else {
                    r.ratio_to_first = 1.0;
                    r.per_particle_ratio_to_first = 1.0;
                }
                rows.push(r);
            }
            Ok(rows)
        }
    }
}

/// Markdown tables of a run.
fn tables(rows: &[Row], cmd: &str) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "Produced by `{cmd}`. Medians over the timed steps.\n");
    let thr: Vec<&Row> = rows.iter().filter(|r| r.kind == "throughput").collect();
    // Only ablations were run (`--ablation`): no throughput tables.
    if !thr.is_empty() {
        let _ = writeln!(s, "### Throughput\n");
        let _ = writeln!(
            s,
            "| scene | particles (fluid/solid) | threads | pairs/particle | median step (ms) | particle-steps/s | pair visits/s | ns/particle-step | split nbr/dens/forces/integ/bc (%) | peak B/particle | RSS B/particle |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|---|");
        for r in &thr {
            let p = &r.split;
            let _ = writeln!(
                s,
                "| {} | {} ({}/{}) | {} | {:.1} | {:.2} | {:.3e} | {:.3e} | {:.0} | {:.0}/{:.0}/{:.0}/{:.0}/{:.0} | {:.0} | {:.0} |",
                r.scene,
                r.particles,
                r.fluid,
                r.solid,
                r.threads,
                r.pairs_per_particle,
                r.median_step_s * 1e3,
                r.particle_steps_per_second,
                r.pair_visits_per_second,
                r.ns_per_particle_step,
                100.0 * p.neighbour_search,
                100.0 * p.density,
                100.0 * p.forces,
                100.0 * p.integration,
                100.0 * p.boundaries,
                r.peak_bytes_per_particle,
                r.resident_bytes_per_particle
            );
        }
        let _ = writeln!(s, "\n### Yardsticks (interleaved in the same process)\n");
        let _ = writeln!(
            s,
            "| scene | particles | threads | step (ms) | minimal pair loop (ms) | step / minimal (target ≤ 2) | reference loop (ms) | reference / step |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|---|---|");
        for r in &thr {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} |",
                r.scene,
                r.particles,
                r.threads,
                r.yardstick_step_s * 1e3,
                r.minimal_loop_s * 1e3,
                r.step_over_minimal,
                r.reference_loop_s * 1e3,
                r.reference_over_step
            );
        }
        let _ = writeln!(s, "\n### Scaling\n");
        let _ = writeln!(
            s,
            "| scene | threads | ns/particle-step per size | max/min over sizes (target ≤ 1.2) |"
        );
        let _ = writeln!(s, "|---|---|---|---|");
        let mut scenes_seen: Vec<&str> = Vec::new();
        for r in &thr {
            if !scenes_seen.contains(&r.scene.as_str()) {
                scenes_seen.push(&r.scene);
            }
        }
        for sc in &scenes_seen {
            for t in [1, 2] {
                let v: Vec<&&Row> = thr
                    .iter()
                    .filter(|r| r.scene == *sc && r.threads == t)
                    .collect();
                if v.is_empty() {
                    continue;
                }
                let per: Vec<String> = v
                    .iter()
                    .map(|r| format!("{}: {:.0}", r.particles, r.ns_per_particle_step))
                    .collect();
                let max = v.iter().map(|r| r.ns_per_particle_step).fold(0.0, f64::max);
                let min = v
                    .iter()
                    .map(|r| r.ns_per_particle_step)
                    .fold(f64::INFINITY, f64::min);
                let _ = writeln!(
                    s,
                    "| {} | {} | {} | {:.2} |",
                    sc,
                    t,
                    per.join(", "),
                    max / min
                );
            }
        }
        let _ = writeln!(
            s,
            "\n| scene | particles | 2-thread speed-up (target ≥ 1.8) |"
        );
        let _ = writeln!(s, "|---|---|---|");
        for r1 in thr.iter().filter(|r| r.threads == 1) {
            if let Some(r2) = thr
                .iter()
                .find(|r| r.threads == 2 && r.scene == r1.scene && r.particles == r1.particles)
            {
                let _ = writeln!(
                    s,
                    "| {} | {} | {:.2} |",
                    r1.scene,
                    r1.particles,
                    r1.median_step_s / r2.median_step_s
                );
            }
        }
    }
    let _ = writeln!(
        s,
        "\n### Ablations (1 thread, variants interleaved step by step)\n"
    );
    let _ = writeln!(
        s,
        "| ablation | variant | particles | median step (ms) | ns/particle-step | step time / first | per particle-step / first |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|");
    for r in rows.iter().filter(|r| r.kind == "ablation") {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {:.2} | {:.0} | {:.3} | {:.3} |",
            r.ablation,
            r.variant,
            r.particles,
            r.median_step_s * 1e3,
            r.ns_per_particle_step,
            r.ratio_to_first,
            r.per_particle_ratio_to_first
        );
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_ablation_filter_that_matches_nothing_is_refused_with_the_names() {
        let args = ["--ablation".to_string(), "no such thing".to_string()];
        let e = run(&args).unwrap_err().to_string();
        assert!(e.contains("--ablation `no such thing`"), "{e}");
        assert!(e.contains("repulsive core on drainage"), "{e}");
        let e = run(&["--ablation".to_string()]).unwrap_err().to_string();
        assert!(e.contains("--ablation needs a text"), "{e}");
    }

    #[test]
    fn the_core_variants_set_the_core_and_choose_its_pass() {
        let fused = options("core").unwrap();
        assert!(fused.core && fused.pass.fused_core && fused.shifting == 0.0);
        let separate = options("sepcore").unwrap();
        assert!(separate.core && !separate.pass.fused_core);
        assert!(!options("default").unwrap().core);
        let e = options("core,bogus").err().unwrap().to_string();
        assert!(e.contains("unknown pass option `bogus`"), "{e}");
    }
}
