//! The run driver: steps a scene to its end, lands exactly on output and check times, writes
//! snapshots (HDF5 + XDMF, VTK, PNG), the CSV time series, checkpoints (every N steps and on
//! SIGINT/SIGTERM), `final.csv` and `summary.json`, and shows progress. A failure keeps what
//! was written and the last good state.

use crate::checks::{Check, ValidationEntry};
use crate::drainage::{DrainageMonitor, DrainageSummary};
use crate::setup::{Counts, SceneSetup, SetupInfo, setup};
use anyhow::{Context, Result, bail};
use pfsph_core::diagnostics::totals;
use pfsph_core::prelude::*;
use pfsph_io::output::checkpoint::CheckpointHeader;
use pfsph_io::output::{
    ArrayRef, Column, CsvSeries, FrameGeometry, Hdf5Options, Hdf5Series, PhaseFrames, RunAttribute,
    SnapshotView, VtkSeries, ensure_output_dir, read_checkpoint, write_atomically,
    write_checkpoint,
};
use pfsph_io::scene::{Dimension, LoadedScene};
use serde::Serialize;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// Options of `pfsph run`.
#[derive(Debug, Clone, Default)]
pub struct RunOptions {
    /// Output directory.
    pub out: PathBuf,
    /// No progress output.
    pub quiet: bool,
    /// Continue from `<out>/checkpoint.bin`.
    pub resume: bool,
    /// Behave as if interrupted (SIGINT) after this many steps of this invocation (tests).
    pub interrupt_after_steps: Option<u64>,
}

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RunStatus {
    /// Reached the end time (or `max_steps`).
    Completed,
    /// Interrupted by a signal; a checkpoint was written.
    Interrupted,
    /// A guard or a boundary condition stopped the run.
    Failed,
}

/// Time split of the step (s).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct TimerSummary {
    /// Wrapping, reordering, halo and cell list.
    pub neighbour_search: f64,
    /// Number density, neighbour list and EOS.
    pub density: f64,
    /// Wall extrapolation and accelerations.
    pub forces: f64,
    /// Kicks, drift, guards and Δt.
    pub integration: f64,
    /// Boundary hooks.
    pub boundaries: f64,
    /// Particle shifting during the run.
    pub shifting: f64,
    /// Output and checks.
    pub output: f64,
}

/// `summary.json`.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    /// Scene name.
    pub scene: String,
    /// Scene file.
    pub scene_file: String,
    /// How the run ended.
    pub status: RunStatus,
    /// The error that stopped it, if any.
    pub error: Option<String>,
    /// Particle counts at the end, by kind.
    pub particles: Counts,
    /// Steps taken.
    pub steps: u64,
    /// Physical time reached (s).
    pub time: f64,
    /// Wall-clock time of the stepping (s), this invocation.
    pub wall_seconds: f64,
    /// Particle-steps (all particles, solid included) per second of wall time.
    pub particle_steps_per_second: f64,
    /// Directed neighbour-pair visits per second (two pair passes per step).
    pub pair_visits_per_second: f64,
    /// Rayon threads.
    pub threads: usize,
    /// Where the wall time went.
    pub timers: TimerSummary,
    /// Analytical checks.
    pub validation: Vec<ValidationEntry>,
    /// Whether every check passed (true when there are none).
    pub all_passed: bool,
    /// Derived setup quantities.
    pub setup: SetupInfo,
    /// Drainage observables, for scenes with a `[drainage]` section.
    pub drainage: Option<DrainageSummary>,
}

const CHECKPOINT: &str = "checkpoint.bin";
const SCENE_COPY: &str = "scene.toml";

/// A stable fingerprint of a scene's text (FNV-1a 64, hex) and of the format version.
pub fn fingerprint(text: &str) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.as_bytes() {
        h ^= *b as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    format!("pfsph-scene-v1-{h:016x}")
}

/// Run a scene (dispatching on its dimension).
pub fn run_scene(loaded: &LoadedScene, opts: &RunOptions) -> Result<Summary> {
    match loaded.dimension {
        Dimension::Two => run_dim::<2>(loaded, opts),
        Dimension::Three => run_dim::<3>(loaded, opts),
    }
}

fn as_arrays<const D: usize>(v: &[Vector<D>]) -> Vec<[f64; D]> {
    v.iter().map(|x| std::array::from_fn(|a| x[a])).collect()
}

fn flat<const D: usize>(v: &[Vector<D>]) -> Vec<f64> {
    v.iter()
        .flat_map(|x| x.iter().copied().collect::<Vec<_>>())
        .collect()
}

fn unflat<const D: usize>(v: &[f64]) -> Vec<Vector<D>> {
    v.chunks_exact(D)
        .map(|c| Vector::<D>::from_fn(|a, _| c[a]))
        .collect()
}

/// Snapshot writers of one run.
struct Snapshots<const D: usize> {
    hdf5: Option<Hdf5Series<D>>,
    vtk: Option<VtkSeries<D>>,
    png: Option<PhaseFrames>,
    last_step: Option<u64>,
}

impl<const D: usize> Snapshots<D> {
    fn write(&mut self, solver: &Solver<D>) -> Result<()> {
        self.last_step = Some(solver.step_count());
        let p = solver.particles();
        let pos = as_arrays(&p.pos);
        // Kinematic particles report their own velocity (the wall's, not the ghost velocity).
        let vel: Vec<[f64; D]> = (0..p.len())
            .map(|i| {
                let v = if p.kind[i] == Kind::Solid {
                    p.vel_prescribed[i]
                } else {
                    p.vel[i]
                };
                std::array::from_fn(|a| v[a])
            })
            .collect();
        let rho: Vec<f64> = (0..p.len()).map(|i| p.density(i)).collect();
        let kind: Vec<u8> = p.kind.iter().map(|k| *k as u8).collect();
        let view = SnapshotView {
            time: solver.time(),
            step: solver.step_count(),
            position: &pos,
            velocity: &vel,
            density: &rho,
            pressure: &p.p,
            phase: &p.phase,
            kind: &kind,
            id: &p.id,
            extra: &[],
        };
        if let Some(h) = &mut self.hdf5 {
            h.append(&view).context("writing the HDF5 snapshot")?;
        }
        if let Some(v) = &mut self.vtk {
            v.append(&view).context("writing the VTK snapshot")?;
        }
        if let Some(f) = &self.png {
            f.write(&view).context("writing the PNG frame")?;
        }
        Ok(())
    }
}

fn series_columns() -> Vec<Column> {
    vec![
        Column::new("time", "s"),
        Column::new("step", "1"),
        Column::new("dt", "s"),
        Column::new("kinetic_energy", "J/m^(3-D)"),
        Column::new("mass", "kg/m^(3-D)"),
        Column::new("momentum_x", "kg m/s /m^(3-D)"),
        Column::new("max_speed", "m/s"),
        Column::new("max_density_deviation", "1"),
        Column::new("fluid_particles", "1"),
        Column::new("injected_volume", "m^D"),
        Column::new("saturation_phase1", "1"),
    ]
}

fn series_row<const D: usize>(solver: &Solver<D>, injected0: usize) -> Vec<f64> {
    let p = solver.particles();
    let t = totals(p);
    let info = solver.last_step();
    let dxd = solver.config().dx.powi(D as i32);
    let (mut n_fluid, mut n_phase1) = (0usize, 0usize);
    for i in 0..p.len() {
        if p.kind[i] == Kind::Fluid {
            n_fluid += 1;
            if p.phase[i] == 1 {
                n_phase1 += 1;
            }
        }
    }
    let saturation = if n_fluid > 0 {
        n_phase1 as f64 / n_fluid as f64
    } else {
        0.0
    };
    let injected = (n_phase1 as f64 - injected0 as f64).max(0.0) * dxd;
    vec![
        solver.time(),
        solver.step_count() as f64,
        info.dt,
        t.kinetic_energy,
        t.mass,
        t.momentum[0],
        info.max_speed,
        info.max_density_deviation,
        n_fluid as f64,
        injected,
        saturation,
    ]
}

/// Write particles as CSV: x, y, (z,) vx, vy, (vz,) rho, p, phase, kind, id.
pub fn write_particles_csv<const D: usize>(path: &Path, p: &Particles<D>) -> Result<()> {
    write_atomically(path, |w| {
        let axes = ["x", "y", "z"];
        let mut header: Vec<String> = axes[..D].iter().map(|s| s.to_string()).collect();
        header.extend(axes[..D].iter().map(|s| format!("v{s}")));
        header.extend(["rho", "p", "phase", "kind", "id"].map(String::from));
        writeln!(w, "{}", header.join(","))?;
        for i in 0..p.len() {
            let v = if p.kind[i] == Kind::Solid {
                p.vel_prescribed[i]
            } else {
                p.vel[i]
            };
            let mut line = String::with_capacity(160);
            for a in 0..D {
                line.push_str(&format!("{:e},", p.pos[i][a]));
            }
            for a in 0..D {
                line.push_str(&format!("{:e},", v[a]));
            }
            line.push_str(&format!(
                "{:e},{:e},{},{},{}",
                p.density(i),
                p.p[i],
                p.phase[i],
                p.kind[i] as u8,
                p.id[i]
            ));
            writeln!(w, "{line}")?;
        }
        Ok(())
    })
    .with_context(|| format!("writing {}", path.display()))
}

fn write_json<T: Serialize>(path: &Path, value: &T) -> Result<()> {
    let text = serde_json::to_string_pretty(value)?;
    write_atomically(path, |w| w.write_all(text.as_bytes()).map(|_| ()))
        .with_context(|| format!("writing {}", path.display()))
}

fn drainage_of<const D: usize>(m: &Option<DrainageMonitor<D>>) -> Vec<f64> {
    m.as_ref().map(|m| m.state()).unwrap_or_default()
}

fn save_checkpoint<const D: usize>(
    out: &Path,
    fp: &str,
    solver: &Solver<D>,
    checks: &[Box<dyn Check<D>>],
    series_rows: u64,
    drainage: &[f64],
) -> Result<()> {
    let st = solver.state();
    let p = &st.particles;
    let pos = flat(&p.pos);
    let vel = flat(&p.vel);
    let vp = flat(&p.vel_prescribed);
    let acc = flat(&p.acc);
    let kind: Vec<u8> = p.kind.iter().map(|k| *k as u8).collect();
    let scalars = [st.time, st.dt];
    let counters = [st.step, st.next_id, series_rows];
    let g: Vec<f64> = st.body_force.iter().copied().collect();
    let recorded: Vec<Vec<ValidationEntry>> = checks.iter().map(|c| c.recorded()).collect();
    let checks_json = serde_json::to_vec(&recorded)?;
    let header = CheckpointHeader {
        fingerprint: fp.to_string(),
        step: st.step,
        time: st.time,
    };
    let arrays = [
        ("pos", ArrayRef::F64(&pos)),
        ("vel", ArrayRef::F64(&vel)),
        ("vel_prescribed", ArrayRef::F64(&vp)),
        ("acc", ArrayRef::F64(&acc)),
        ("mass", ArrayRef::F64(&p.mass)),
        ("n", ArrayRef::F64(&p.n)),
        ("p", ArrayRef::F64(&p.p)),
        ("phase", ArrayRef::U8(&p.phase)),
        ("kind", ArrayRef::U8(&kind)),
        ("id", ArrayRef::U64(&p.id)),
        ("scalars", ArrayRef::F64(&scalars)),
        ("counters", ArrayRef::U64(&counters)),
        ("body_force", ArrayRef::F64(&g)),
        ("checks_json", ArrayRef::U8(&checks_json)),
        ("drainage", ArrayRef::F64(drainage)),
    ];
    write_checkpoint(&out.join(CHECKPOINT), &header, &arrays).context("writing the checkpoint")?;
    Ok(())
}

struct Restored<const D: usize> {
    state: SolverState<D>,
    checks: Vec<Vec<ValidationEntry>>,
    series_rows: u64,
    drainage: Vec<f64>,
}

fn load_checkpoint<const D: usize>(out: &Path, fp: &str) -> Result<Restored<D>> {
    let path = out.join(CHECKPOINT);
    let ck = read_checkpoint(&path)?;
    if ck.header.fingerprint != fp {
        bail!(
            "{}: the scene was edited after this checkpoint was written (checkpoint fingerprint {}, scene {}); \
             resume with the original scene or start a new run",
            path.display(),
            ck.header.fingerprint,
            fp
        );
    }
    let kinds: Result<Vec<Kind>> = ck
        .u8("kind")?
        .iter()
        .map(|&k| {
            Kind::from_u8(k)
                .with_context(|| format!("{}: invalid particle kind {k}", path.display()))
        })
        .collect();
    let scalars = ck.f64("scalars")?;
    let counters = ck.u64("counters")?;
    if scalars.len() != 2 || counters.len() != 3 {
        bail!(
            "{}: malformed checkpoint (scalars/counters)",
            path.display()
        );
    }
    let particles = Particles::<D> {
        pos: unflat(ck.f64("pos")?),
        vel: unflat(ck.f64("vel")?),
        vel_prescribed: unflat(ck.f64("vel_prescribed")?),
        acc: unflat(ck.f64("acc")?),
        mass: ck.f64("mass")?.to_vec(),
        n: ck.f64("n")?.to_vec(),
        p: ck.f64("p")?.to_vec(),
        phase: ck.u8("phase")?.to_vec(),
        kind: kinds?,
        id: ck.u64("id")?.to_vec(),
    };
    particles
        .validate()
        .with_context(|| format!("{}: inconsistent particle arrays", path.display()))?;
    let g = unflat::<D>(ck.f64("body_force")?);
    let checks: Vec<Vec<ValidationEntry>> = serde_json::from_slice(ck.u8("checks_json")?)
        .with_context(|| format!("{}: malformed check records", path.display()))?;
    Ok(Restored {
        state: SolverState {
            particles,
            time: scalars[0],
            step: counters[0],
            dt: scalars[1],
            next_id: counters[1],
            body_force: g.first().copied().unwrap_or_else(Vector::<D>::zeros),
        },
        checks,
        series_rows: counters[2],
        drainage: ck.f64("drainage").map(|d| d.to_vec()).unwrap_or_default(),
    })
}

/// Progress display: a bar on a terminal, periodic log lines otherwise, nothing with --quiet.
struct Progress {
    bar: Option<indicatif::ProgressBar>,
    log: bool,
    last_log: Instant,
    start: Instant,
    end: f64,
}

impl Progress {
    fn new(quiet: bool, end: f64, start_time: f64) -> Self {
        let terminal = std::io::stderr().is_terminal();
        let bar = (!quiet && terminal).then(|| {
            let b = indicatif::ProgressBar::new(1_000_000);
            b.set_style(
                indicatif::ProgressStyle::with_template(
                    "{bar:30} {percent:>3}% {msg} [{elapsed_precise} < {eta_precise}]",
                )
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
            );
            b.set_position((start_time / end * 1e6) as u64);
            b
        });
        Self {
            bar,
            log: !quiet && !terminal,
            last_log: Instant::now(),
            start: Instant::now(),
            end,
        }
    }

    fn update(&mut self, t: f64, step: u64, dt: f64, t0: f64) {
        if let Some(b) = &self.bar {
            if step.is_multiple_of(16) {
                b.set_position(((t / self.end).min(1.0) * 1e6) as u64);
                b.set_message(format!("t = {t:.4e} s  step {step}  Δt = {dt:.2e} s"));
            }
        } else if self.log && self.last_log.elapsed() >= Duration::from_secs(10) {
            self.last_log = Instant::now();
            let elapsed = self.start.elapsed().as_secs_f64();
            let frac = ((t - t0) / (self.end - t0)).max(1e-12);
            let eta = elapsed * (1.0 - frac) / frac;
            eprintln!(
                "pfsph: t = {t:.4e} s of {:.4e} s ({:.1} %), step {step}, Δt = {dt:.2e} s, elapsed {elapsed:.0} s, ETA {eta:.0} s",
                self.end,
                100.0 * t / self.end
            );
        }
    }

    fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}

fn install_signal_flag() -> Arc<AtomicBool> {
    let flag = Arc::new(AtomicBool::new(false));
    for sig in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
        // Registration only fails for forbidden signals; SIGINT/SIGTERM are allowed.
        let _ = signal_hook::flag::register(sig, Arc::clone(&flag));
    }
    flag
}

fn run_dim<const D: usize>(loaded: &LoadedScene, opts: &RunOptions) -> Result<Summary> {
    let out = &opts.out;
    ensure_output_dir(out)?;
    let fp = fingerprint(&loaded.text);
    let SceneSetup {
        mut solver,
        mut hooks,
        mut checks,
        info,
        flow,
    } = setup::<D>(loaded)?;
    // Warnings of the set-up (also in summary.json setup.notes and `pfsph check`).
    for n in info.notes.iter().filter(|n| n.starts_with("warning:")) {
        eprintln!("pfsph: {n}");
    }
    let scene = &loaded.scene;
    let formats = &scene.output.formats;
    let mut series_rows = 0u64;
    let injected0 = solver
        .particles()
        .phase
        .iter()
        .zip(&solver.particles().kind)
        .filter(|(ph, k)| **ph == 1 && **k == Kind::Fluid)
        .count();

    // The invader already past the inlet at t = 0, which a drainage run's invaded volume
    // counts from (taken before a resume replaces the initial state).
    let invading0 = flow
        .as_ref()
        .map_or(0, |f| crate::drainage::initial_invading(&solver, f));
    // Fresh start or resume.
    let mut drainage_state: Vec<f64> = Vec::new();
    let resumed = if opts.resume {
        let r = load_checkpoint::<D>(out, &fp)?;
        let cfg = solver.config().clone();
        solver = Solver::from_state(cfg, r.state).context("restoring the checkpoint")?;
        for (c, e) in checks.iter_mut().zip(r.checks) {
            c.restore(e);
        }
        series_rows = r.series_rows;
        drainage_state = r.drainage;
        true
    } else {
        // A fresh run in a reused directory: the diagnostics of an earlier failed run would
        // otherwise sit beside this run's results as if they were its own.
        for stale in [
            "failed_state.csv",
            "last_good_state.csv",
            crate::drainage::AT_BREAKTHROUGH,
        ] {
            match std::fs::remove_file(out.join(stale)) {
                Ok(()) => {}
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
                Err(e) => {
                    return Err(e).with_context(|| {
                        format!("removing the stale {}", out.join(stale).display())
                    });
                }
            }
        }
        write_atomically(&out.join(SCENE_COPY), |w| {
            w.write_all(loaded.text.as_bytes())
        })
        .context("copying the scene into the output directory")?;
        false
    };
    let dx = solver.config().dx;
    let run_attrs = vec![
        RunAttribute::text("scene", loaded.name()),
        // The copy beside the snapshots, so the file does not depend on where the run started
        // (summary.json keeps the original path).
        RunAttribute::text("scene_file", SCENE_COPY),
        RunAttribute::text("pfsph_version", env!("CARGO_PKG_VERSION")),
        RunAttribute::f64("dx", dx, "m"),
        RunAttribute::f64("h", solver.config().h, "m"),
        RunAttribute::text("kernel", solver.config().kernel.name()),
        RunAttribute::f64("sound_speed", info.sound_speed, "m/s"),
    ];
    let mut snaps = Snapshots::<D> {
        hdf5: None,
        vtk: None,
        png: None,
        last_step: resumed.then_some(solver.step_count()),
    };
    let last_step = solver.step_count();
    if formats.iter().any(|f| f == "hdf5") {
        snaps.hdf5 = Some(if resumed {
            Hdf5Series::resume(out, Hdf5Options::default(), Some(last_step))?
        } else {
            Hdf5Series::create(out, &run_attrs, Hdf5Options::default())?
        });
    }
    if formats.iter().any(|f| f == "vtk") {
        snaps.vtk = Some(if resumed {
            VtkSeries::resume(out, "snapshots", last_step)?
        } else {
            VtkSeries::create(out, "snapshots")?
        });
    }
    if formats.iter().any(|f| f == "png") && D == 2 {
        let cfg = solver.config();
        let pad = cfg.h;
        let geom = FrameGeometry::new(
            [cfg.domain.min[0] - pad, cfg.domain.min[1] - pad],
            [cfg.domain.max[0] + pad, cfg.domain.max[1] + pad],
            dx * scene.output.png_pixel_over_dx,
            dx,
        )?;
        snaps.png = Some(PhaseFrames::create(&out.join("frames"), geom)?);
    }
    let mut drainage = match (&scene.drainage, &flow) {
        (Some(spec), Some(f)) => {
            let sigma = scene.interface.as_ref().map_or(0.0, |i| i.sigma);
            let throat = info.throat_min.unwrap_or(solver.config().h);
            let mut m = DrainageMonitor::new(
                spec.clone(),
                *f,
                &solver,
                invading0,
                sigma,
                throat,
                out,
                resumed,
                scene.time.end,
            )?;
            m.restore(&drainage_state)
                .context("restoring the drainage monitor from the checkpoint")?;
            Some(m)
        }
        _ => None,
    };
    let mut drainage_stop = None;
    let series_path = out.join("series.csv");
    let mut series = if resumed {
        CsvSeries::resume(&series_path, &series_columns(), solver.time())?
    } else {
        CsvSeries::create(&series_path, &series_columns())?
    };

    // Target times: snapshots, check samples, the end.
    let end = scene.time.end;
    let mut targets: Vec<(f64, u8)> = Vec::new(); // (time, 1 = snapshot, 2 = check)
    if let Some(every) = scene.output.every {
        let n = (end / every).floor() as u64;
        for k in 1..=n {
            targets.push((k as f64 * every, 1));
        }
    }
    for c in &checks {
        for t in c.sample_times() {
            targets.push((t, 2));
        }
    }
    targets.push((end, 0));
    targets.sort_by(|a, b| a.0.total_cmp(&b.0));
    let t_start = solver.time();
    let mut next = targets.partition_point(|(t, _)| *t <= t_start * (1.0 + 1e-12));

    if !resumed {
        snaps.write(&solver)?;
        series.append(&series_row(&solver, injected0))?;
        series_rows += 1;
    }

    let interrupted = install_signal_flag();
    let max_steps = scene.time.max_steps.unwrap_or(u64::MAX);
    let mut progress = Progress::new(opts.quiet, end, t_start);
    let threads = rayon::current_num_threads();
    let wall0 = Instant::now();
    let timers0 = solver.timers();
    let step0 = solver.step_count();
    let mut particle_steps: f64 = 0.0;
    let mut pair_visits: f64 = 0.0;
    let mut output_time = Duration::ZERO;
    let mut status = RunStatus::Completed;
    let mut error: Option<String> = None;
    let ck_every = scene.output.checkpoint_every_steps;
    let series_every = scene.output.series_every_steps;

    while next < targets.len() && solver.step_count() < max_steps {
        if interrupted.load(Ordering::Relaxed)
            || opts
                .interrupt_after_steps
                .is_some_and(|k| solver.step_count() - step0 >= k)
        {
            status = RunStatus::Interrupted;
            break;
        }
        let target = targets[next].0;
        solver.limit_next_step_to(target);
        let n_before = solver.particles().len() as f64;
        match solver.step_with(&mut hooks) {
            Ok(info) => {
                particle_steps += n_before;
                pair_visits += 2.0 * info.pairs as f64;
            }
            Err(e) => {
                status = RunStatus::Failed;
                error = Some(e.to_string());
                break;
            }
        }
        let tout = Instant::now();
        let t = solver.time();
        let dt_last = solver.last_step().dt;
        while next < targets.len() && targets[next].0 - t <= 1e-9 * dt_last {
            match targets[next].1 {
                1 => snaps.write(&solver)?,
                2 => {
                    for c in checks.iter_mut() {
                        if c.sample_times()
                            .iter()
                            .any(|&s| (s - targets[next].0).abs() <= 1e-12 * s.abs())
                        {
                            c.sample(&solver);
                        }
                    }
                }
                _ => {}
            }
            next += 1;
        }
        if let Some(m) = drainage.as_mut()
            && let Some(stop) = m.after_step(&solver)?
        {
            drainage_stop = Some(stop);
        }
        let step = solver.step_count();
        if step.is_multiple_of(series_every) {
            series.append(&series_row(&solver, injected0))?;
            series_rows += 1;
        }
        if ck_every > 0 && step.is_multiple_of(ck_every) {
            save_checkpoint(
                out,
                &fp,
                &solver,
                &checks,
                series_rows,
                &drainage_of(&drainage),
            )?;
        }
        output_time += tout.elapsed();
        progress.update(t, step, solver.dt().dt, t_start);
        if drainage_stop.is_some() {
            break;
        }
    }
    progress.finish();
    let wall = wall0.elapsed().as_secs_f64();

    // Wrap up.
    let mut validation = Vec::new();
    let mut drainage_summary = None;
    match status {
        RunStatus::Completed => {
            if snaps.last_step != Some(solver.step_count()) {
                snaps.write(&solver)?;
            }
            for c in checks.iter_mut() {
                validation.extend(c.finish(&solver));
            }
            write_particles_csv(&out.join("final.csv"), solver.particles())?;
            if let Some(m) = drainage.as_mut() {
                drainage_summary = Some(m.finish(&solver, out)?);
            }
            save_checkpoint(
                out,
                &fp,
                &solver,
                &checks,
                series_rows,
                &drainage_of(&drainage),
            )?;
        }
        RunStatus::Interrupted => {
            save_checkpoint(
                out,
                &fp,
                &solver,
                &checks,
                series_rows,
                &drainage_of(&drainage),
            )?;
            for c in &checks {
                validation.extend(c.recorded());
            }
            if !opts.quiet {
                eprintln!(
                    "pfsph: interrupted at t = {:.6e} s, step {}; resume with `pfsph run --resume {}`",
                    solver.time(),
                    solver.step_count(),
                    out.display()
                );
            }
        }
        RunStatus::Failed => {
            write_particles_csv(&out.join("failed_state.csv"), solver.particles())?;
            let mut saved = format!(
                "; the failed state (step {}) is in failed_state.csv",
                solver.step_count()
            );
            if let Some(good) = solver.last_good_state() {
                write_particles_csv(&out.join("last_good_state.csv"), &good.particles)?;
                saved = format!(
                    "{saved}, the last good state (step {}, t = {:.6e} s) in last_good_state.csv",
                    good.step, good.time
                );
            }
            if let Some(e) = error.as_mut() {
                e.push_str(&saved);
            }
            for c in &checks {
                validation.extend(c.recorded());
            }
        }
    }
    // A last row for a completed run whose final step is not on the row grid, and for a failed
    // run (the failed state). None for an interrupted run: its resumption writes the regular
    // rows, so that series.csv ends up as the uninterrupted run's, byte for byte.
    let row_written = solver.step_count().is_multiple_of(series_every);
    if status == RunStatus::Failed || (status == RunStatus::Completed && !row_written) {
        series.append(&series_row(&solver, injected0)).ok();
    }
    let tm = solver.timers();
    let secs = |a: Duration, b: Duration| (a.saturating_sub(b)).as_secs_f64();
    let all_passed = validation.iter().all(|v| v.passed);
    let summary = Summary {
        scene: loaded.name(),
        scene_file: loaded.file.display().to_string(),
        status,
        error,
        particles: Counts::of(solver.particles()),
        steps: solver.step_count(),
        time: solver.time(),
        wall_seconds: wall,
        particle_steps_per_second: if wall > 0.0 {
            particle_steps / wall
        } else {
            0.0
        },
        pair_visits_per_second: if wall > 0.0 { pair_visits / wall } else { 0.0 },
        threads,
        timers: TimerSummary {
            neighbour_search: secs(tm.neighbour_search, timers0.neighbour_search),
            density: secs(tm.density, timers0.density),
            forces: secs(tm.forces, timers0.forces),
            integration: secs(tm.integration, timers0.integration),
            boundaries: secs(tm.boundaries, timers0.boundaries),
            shifting: secs(tm.shifting, timers0.shifting),
            output: output_time.as_secs_f64(),
        },
        validation,
        all_passed,
        setup: info,
        drainage: drainage_summary,
    };
    write_json(&out.join("summary.json"), &summary)?;
    Ok(summary)
}
