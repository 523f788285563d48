//! `cargo xtask converge [--quick] [--out <dir>] [--only <cases>] [--peer <csv>] [--replot]`:
//! error against run time, so that a user can pick the cheapest setting for a target error.
//! Cases (`--only`, comma-separated; default all): `poiseuille` (here), `laplace` and
//! `contact_angle` (`converge_capillary.rs`).
//!
//! Poiseuille is `configs/poiseuille.toml` driven through pfsph-core directly (Morris, Fox &
//! Zhu 1997, §5.1): plates at y = 0 and y = L = 1 mm, ν = 1e-6 m²/s, ρ₀ = 1000 kg/m³,
//! g = 1e-4 m/s² along x (v_max = gL²/8ν = 1.25e-5 m/s, Re = v_max L/ν = 0.0125), linear EOS
//! with c = √(gL/0.01), extrapolated no-slip walls (Adami et al. 2012) h deep, periodic along
//! x over ⌈2h/Δx⌉ + 2 particles, from rest to t = 1 s (the slowest start-up mode has
//! decayed to e^-9.9). The error is the relative L2 norm over all fluid particles of
//! v_x − v_exact(y, t) at the end, v_exact the start-up series solution (which is the
//! parabola to 5e-5 of v_max by then). Run time is the wall-clock time of the whole run
//! (scene set-up included) on a rayon pool of one thread; runs under 1 s are repeated three
//! times and the median is kept.
//!
//! Sweeps L/Δx over at least four resolutions (`--quick`: 10, 15, 20, 30; otherwise also 40
//! and 60), h/Δx = 3, 4, 5 and each kernel (quintic, wendland_c2, cubic_spline). Writes
//! `converge.csv`, `converge.png` and `converge.svg` (error against run time, log–log, with
//! the PySPH numbers quoted in issue 9, and with `--peer <csv>` PySPH's example as measured
//! by `scripts/peer/measure_pysph.sh`) and `converge.md` (the tables of every case run) into
//! `--out` (default `target/converge`). `--replot` redraws the figures from the CSV files.

use anyhow::{Context, Result, anyhow, bail};
use pfsph_core::physics::number_density::lattice_number_density_of;
use pfsph_core::prelude::*;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Channel width L (m).
const L: f64 = 1e-3;
/// Kinematic viscosity (m²/s).
const NU: f64 = 1e-6;
/// Rest density (kg/m³).
const RHO: f64 = 1000.0;
/// Body force (m/s²).
const G: f64 = 1e-4;
/// End time (s).
const T_END: f64 = 1.0;

/// The peer, as quoted in issue 9 (PySPH's own Poiseuille example, transport-velocity
/// scheme, one thread): wall time to reach 1 % L2 error (s) and the error floor. Not measured
/// here.
const PYSPH_TIME_TO_1PCT: f64 = 8.6;
const PYSPH_FLOOR: f64 = 0.0063;

/// One run of the sweep.
#[derive(Debug, Clone)]
struct Point {
    kernel: KernelKind,
    h_over_dx: f64,
    ny: usize,
    particles: usize,
    steps: u64,
    wall_s: f64,
    l2: f64,
}

pub(crate) fn kernel_name(k: KernelKind) -> &'static str {
    match k {
        KernelKind::Quintic => "quintic",
        KernelKind::WendlandC2 => "wendland_c2",
        KernelKind::CubicSpline => "cubic_spline",
    }
}

/// Entry point.
pub fn run(args: &[String]) -> Result<()> {
    let mut quick = false;
    let mut out = PathBuf::from("target/converge");
    let mut only: Vec<String> = Vec::new();
    let mut replot = false;
    let mut peer: Option<PathBuf> = None;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--quick" => quick = true,
            "--replot" => replot = true,
            "--peer" => peer = Some(it.next().context("--peer needs a CSV file")?.into()),
            "--out" => out = it.next().context("--out needs a directory")?.into(),
            "--only" => {
                let v = it
                    .next()
                    .context("--only needs a list such as poiseuille,laplace,contact_angle")?;
                for c in v.split(',') {
                    if !CASES.contains(&c) {
                        bail!("--only: unknown case `{c}` (use {})", CASES.join(", "));
                    }
                    only.push(c.to_string());
                }
            }
            other => bail!(
                "unknown option `{other}` (use --quick, --out <dir>, --only <cases>, --replot, --peer <csv>)"
            ),
        }
    }
    if only.is_empty() {
        only = CASES.iter().map(|c| c.to_string()).collect();
    }
    if replot {
        return crate::converge_capillary::replot(&out, &only, peer.as_deref());
    }
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    let cmd = format!(
        "cargo xtask converge{}{}{} --out {}",
        if quick { " --quick" } else { "" },
        match &peer {
            Some(p) => format!(" --peer {}", p.display()),
            None => String::new(),
        },
        if only.len() < CASES.len() {
            format!(" --only {}", only.join(","))
        } else {
            String::new()
        },
        out.display()
    );
    let mut report = String::new();
    if only.iter().any(|c| c == "poiseuille") {
        report.push_str("## Plane Poiseuille\n\n");
        report.push_str(&run_poiseuille(quick, &out, &cmd, peer.as_deref())?);
    }
    let kernels: &[KernelKind] = if quick {
        &[KernelKind::Quintic]
    } else {
        &KernelKind::ALL
    };
    for case in crate::converge_capillary::Case::ALL {
        if only.iter().any(|c| c == case.name()) {
            report.push_str(&format!("\n## {}\n\n", case.heading()));
            report.push_str(&crate::converge_capillary::sweep(
                case, kernels, quick, &out, &cmd,
            )?);
        }
    }
    let md = out.join("converge.md");
    std::fs::write(&md, &report).with_context(|| format!("writing {}", md.display()))?;
    println!("{report}");
    eprintln!("wrote {} and the CSV and plots beside it", md.display());
    Ok(())
}

/// The cases `--only` accepts.
const CASES: [&str; 3] = ["poiseuille", "laplace", "contact_angle"];

/// The Poiseuille sweep: writes `converge.csv`, `.png`, `.svg`; returns its summary.
fn run_poiseuille(quick: bool, out: &Path, cmd: &str, peer_csv: Option<&Path>) -> Result<String> {
    let resolutions: &[usize] = if quick {
        &[10, 15, 20, 30]
    } else {
        &[10, 15, 20, 30, 40, 60]
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .context("building the thread pool")?;
    let mut points = Vec::new();
    for kernel in [
        KernelKind::Quintic,
        KernelKind::WendlandC2,
        KernelKind::CubicSpline,
    ] {
        for h_over_dx in [3.0, 4.0, 5.0] {
            for &ny in resolutions {
                // Short runs are repeated (median run time) to keep timer noise down.
                let mut p = pool.install(|| poiseuille(kernel, h_over_dx, ny))?;
                if p.wall_s < 1.0 {
                    let mut t = vec![p.wall_s];
                    for _ in 0..2 {
                        let q = pool.install(|| poiseuille(kernel, h_over_dx, ny))?;
                        if q.l2.to_bits() != p.l2.to_bits() {
                            bail!("repeated Poiseuille run gave another error");
                        }
                        t.push(q.wall_s);
                    }
                    t.sort_by(f64::total_cmp);
                    p.wall_s = t[1];
                }
                eprintln!(
                    "{:<12} h/dx {} L/dx {:>3}: {:>5} particles, {:>6} steps, {:>8.3} s, L2 {:.3e}",
                    kernel_name(kernel),
                    h_over_dx,
                    ny,
                    p.particles,
                    p.steps,
                    p.wall_s,
                    p.l2
                );
                points.push(p);
            }
        }
    }
    let csv = out.join("converge.csv");
    let mut text = String::from("kernel,h_over_dx,l_over_dx,particles,steps,wall_s,l2_error\n");
    for p in &points {
        let _ = writeln!(
            text,
            "{},{},{},{},{},{:.6},{:.6e}",
            kernel_name(p.kernel),
            p.h_over_dx,
            p.ny,
            p.particles,
            p.steps,
            p.wall_s,
            p.l2
        );
    }
    std::fs::write(&csv, text).with_context(|| format!("writing {}", csv.display()))?;
    let curve: Vec<CurvePoint> = points
        .iter()
        .map(|p| CurvePoint {
            kernel: p.kernel,
            h_over_dx: p.h_over_dx,
            wall_s: p.wall_s,
            error: 100.0 * p.l2,
        })
        .collect();
    let peer = match peer_csv {
        Some(p) => read_peer(p)?,
        None => Vec::new(),
    };
    plot(
        out,
        "converge",
        &curve,
        &poiseuille_plot(peer_points(&peer)),
    )?;
    Ok(summary(&points, &peer, cmd))
}

/// One resolution of PySPH's Poiseuille example as `scripts/peer/pysph_poiseuille.py`
/// writes it.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PeerRun {
    n: usize,
    wall_s: f64,
    l2: f64,
}

/// Read the peer CSV (columns `n`, `wall_s`, `l2` found by name).
pub(crate) fn read_peer(path: &Path) -> Result<Vec<PeerRun>> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let mut lines = text.lines();
    let head: Vec<&str> = lines
        .next()
        .with_context(|| format!("{}: empty file", path.display()))?
        .split(',')
        .collect();
    let col = |name: &str| {
        head.iter()
            .position(|h| *h == name)
            .with_context(|| format!("{}: no column `{name}`", path.display()))
    };
    let (cn, cw, cl) = (col("n")?, col("wall_s")?, col("l2")?);
    let mut v = Vec::new();
    for (k, line) in lines.enumerate() {
        let f: Vec<&str> = line.split(',').collect();
        let get = |i: usize| {
            f.get(i)
                .and_then(|x| x.parse::<f64>().ok())
                .with_context(|| format!("{}: line {}: `{line}`", path.display(), k + 2))
        };
        v.push(PeerRun {
            n: get(cn)? as usize,
            wall_s: get(cw)?,
            l2: get(cl)?,
        });
    }
    Ok(v)
}

pub(crate) fn peer_points(peer: &[PeerRun]) -> Vec<(f64, f64)> {
    peer.iter().map(|p| (p.wall_s, 100.0 * p.l2)).collect()
}

/// Run time at which a sweep first reaches `target` error, interpolated log–log between the
/// two runs that bracket it (runs sorted by time).
fn time_to(runs: &[(f64, f64)], target: f64) -> Option<f64> {
    let mut v = runs.to_vec();
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    if v.first()?.1 <= target {
        return Some(v[0].0);
    }
    v.windows(2).find_map(|w| {
        let ((t0, e0), (t1, e1)) = (w[0], w[1]);
        (e0 > target && e1 <= target).then(|| {
            let f = (target.ln() - e0.ln()) / (e1.ln() - e0.ln());
            (t0.ln() + f * (t1.ln() - t0.ln())).exp()
        })
    })
}

/// The Poiseuille figure.
pub(crate) fn poiseuille_plot(peer_measured: Vec<(f64, f64)>) -> PlotSpec {
    PlotSpec {
        title: "Plane Poiseuille (Re = 0.0125): L2 error against run time, 1 thread",
        y_desc: "relative L2 error of v_x (%)",
        peer: true,
        peer_measured,
        floor: 0.1,
        legend: SeriesLabelPosition::UpperRight,
    }
}

/// Markdown summary: per setting, the cheapest run at or below 1 % and the floor; overall
/// time to 1 % and floor against the quoted peer.
fn summary(points: &[Point], peer: &[PeerRun], cmd: &str) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "Produced by `{cmd}` (1 thread).\n");
    let _ = writeln!(
        s,
        "| kernel | h/Δx | L/Δx: L2 error (run time s) | fastest run ≤ 1 % (s) | lowest error |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|");
    for (k, hdx) in settings(points.iter().map(|p| (p.kernel, p.h_over_dx))) {
        let v: Vec<&Point> = points
            .iter()
            .filter(|p| p.kernel == k && p.h_over_dx == hdx)
            .collect();
        let runs: Vec<String> = v
            .iter()
            .map(|p| format!("{}: {:.2} % ({:.2})", p.ny, 100.0 * p.l2, p.wall_s))
            .collect();
        let t1 = v
            .iter()
            .filter(|p| p.l2 <= 0.01)
            .map(|p| p.wall_s)
            .fold(f64::INFINITY, f64::min);
        let floor = v.iter().map(|p| p.l2).fold(f64::INFINITY, f64::min);
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {:.3} % |",
            kernel_name(k),
            hdx,
            runs.join(", "),
            if t1.is_finite() {
                format!("{t1:.3}")
            } else {
                "not reached".into()
            },
            100.0 * floor
        );
    }
    let best = points
        .iter()
        .filter(|p| p.l2 <= 0.01)
        .min_by(|a, b| a.wall_s.total_cmp(&b.wall_s));
    let floor = points.iter().min_by(|a, b| a.l2.total_cmp(&b.l2));
    if let Some(b) = best {
        let _ = writeln!(
            s,
            "\nFastest run at or below 1 %: {} h/Δx {} L/Δx {}: {:.2} % in {:.3} s, {:.1}× faster than PySPH's {} s (quoted from issue 9, not measured here; target ≥ 5×).",
            kernel_name(b.kernel),
            b.h_over_dx,
            b.ny,
            100.0 * b.l2,
            b.wall_s,
            PYSPH_TIME_TO_1PCT / b.wall_s,
            PYSPH_TIME_TO_1PCT
        );
    } else {
        let _ = writeln!(s, "\nNo run reached 1 %.");
    }
    if let Some(f) = floor {
        let _ = writeln!(
            s,
            "Lowest error: {} h/Δx {} L/Δx {}: {:.3} % in {:.2} s (PySPH floor {:.2} %, quoted; target below 0.1 %).",
            kernel_name(f.kernel),
            f.h_over_dx,
            f.ny,
            100.0 * f.l2,
            f.wall_s,
            100.0 * PYSPH_FLOOR
        );
    }
    if !peer.is_empty() {
        let runs: Vec<String> = peer
            .iter()
            .map(|p| format!("{}: {:.2} % ({:.2} s)", p.n, 100.0 * p.l2, p.wall_s))
            .collect();
        let _ = writeln!(
            s,
            "\nPySPH's Poiseuille example **measured here** (1 thread, `--peer`), L/Δx: L2 error (run time): {}.",
            runs.join(", ")
        );
        let ours: Vec<(f64, f64)> = points.iter().map(|p| (p.wall_s, p.l2)).collect();
        let theirs: Vec<(f64, f64)> = peer.iter().map(|p| (p.wall_s, p.l2)).collect();
        match (time_to(&theirs, 0.01), best) {
            (Some(t), Some(b)) => {
                let _ = writeln!(
                    s,
                    "PySPH reaches 1 % after {t:.2} s (log–log interpolation between its runs); pfsph's fastest run at or below 1 % took {:.3} s: {:.1}× faster.",
                    b.wall_s,
                    t / b.wall_s
                );
            }
            _ => {
                let _ = writeln!(s, "PySPH does not reach 1 % in the runs given.");
            }
        }
        let pf = peer.iter().map(|p| p.l2).fold(f64::INFINITY, f64::min);
        let _ = writeln!(
            s,
            "PySPH's lowest error in the runs given: {:.3} %; pfsph's: {:.3} %.",
            100.0 * pf,
            100.0 * ours.iter().map(|p| p.1).fold(f64::INFINITY, f64::min)
        );
    }
    s
}

/// Start-up series solution of body-force Poiseuille flow from rest (Morris et al. 1997,
/// eq. 21).
fn exact(y: f64, t: f64) -> f64 {
    let pi = std::f64::consts::PI;
    let mut v = G / (2.0 * NU) * y * (L - y);
    for n in 0..200 {
        let k = (2 * n + 1) as f64;
        v -= 4.0 * G * L * L / (NU * pi.powi(3) * k.powi(3))
            * (pi * y * k / L).sin()
            * (-k * k * pi * pi * NU * t / (L * L)).exp();
    }
    v
}

fn poiseuille(kernel: KernelKind, h_over_dx: f64, ny: usize) -> Result<Point> {
    let start = Instant::now();
    let dx = L / ny as f64;
    let h = h_over_dx * dx;
    let nx = ((2.0 * h / dx).ceil() as usize + 2).max(8);
    let layers = (h / dx).ceil() as usize;
    let c = (G * L / 0.01f64).sqrt();
    let domain = Domain::<2>::new(
        Vector::<2>::new(0.0, -(layers as f64) * dx),
        Vector::<2>::new(nx as f64 * dx, L + layers as f64 * dx),
        [true, false],
    )?;
    let eos = Eos::Linear(Linear::new(RHO, c, 0.0)?);
    let phases = PhaseTable::new(
        vec![Phase::fluid("water", NU * RHO, eos)?, Phase::solid("wall")],
        ViscosityMean::Arithmetic,
        None,
    )?;
    let n0 = lattice_number_density_of::<2>(kernel, h, dx)?;
    let mut p = Particles::<2>::with_capacity(nx * (ny + 2 * layers));
    let mut id = 0;
    for j in 0..(ny + 2 * layers) {
        for i in 0..nx {
            let y = (j as f64 - layers as f64 + 0.5) * dx;
            let x = (i as f64 + 0.5) * dx;
            let solid = !(0.0..=L).contains(&y);
            p.push(
                Vector::<2>::new(x, y),
                Vector::<2>::zeros(),
                RHO / n0,
                if solid { 1 } else { 0 },
                if solid { Kind::Solid } else { Kind::Fluid },
                id,
            );
            id += 1;
        }
    }
    let mut cfg = SolverConfig::new(kernel, h, dx, domain, phases);
    cfg.body_force = Vector::<2>::new(G, 0.0);
    cfg.wall_velocity = WallVelocity::Extrapolated;
    cfg.rest_number_density = Some(n0);
    let mut s = Solver::new(cfg, p)?;
    while s.time() < T_END - 1e-12 {
        s.limit_next_step_to(T_END);
        s.step()?;
    }
    let wall_s = start.elapsed().as_secs_f64();
    let pp = s.particles();
    let (mut num, mut den) = (0.0, 0.0);
    for i in 0..pp.len() {
        if pp.kind[i] == Kind::Fluid {
            let e = exact(pp.pos[i][1], s.time());
            num += (pp.vel[i][0] - e).powi(2);
            den += e * e;
        }
    }
    Ok(Point {
        kernel,
        h_over_dx,
        ny,
        particles: pp.len(),
        steps: s.step_count(),
        wall_s,
        l2: (num / den).sqrt(),
    })
}

fn fonts() {
    // Embedded DejaVu, as in the validate plots: no fontconfig or freetype needed.
    let _ =
        plotters::style::register_font("sans-serif", FontStyle::Normal, dejavu::sans::regular());
    let _ = plotters::style::register_font("sans-serif", FontStyle::Bold, dejavu::sans::bold());
}

fn kernel_colour(k: KernelKind) -> RGBColor {
    match k {
        KernelKind::Quintic => RGBColor(31, 119, 180),
        KernelKind::WendlandC2 => RGBColor(214, 39, 40),
        KernelKind::CubicSpline => RGBColor(44, 160, 44),
    }
}

/// The distinct (kernel, h/Δx) settings of a sweep, in order of first appearance.
pub(crate) fn settings(keys: impl Iterator<Item = (KernelKind, f64)>) -> Vec<(KernelKind, f64)> {
    let mut v: Vec<(KernelKind, f64)> = Vec::new();
    for k in keys {
        if !v.contains(&k) {
            v.push(k);
        }
    }
    v
}

/// One point of an error-against-run-time curve; `error` in the plot's display unit.
#[derive(Debug, Clone, Copy)]
pub(crate) struct CurvePoint {
    pub kernel: KernelKind,
    pub h_over_dx: f64,
    pub wall_s: f64,
    pub error: f64,
}

/// What a plot shows.
pub(crate) struct PlotSpec {
    pub title: &'static str,
    pub y_desc: &'static str,
    /// Draw PySPH's quoted Poiseuille numbers.
    pub peer: bool,
    /// PySPH's Poiseuille example measured here (`scripts/peer/measure_pysph.sh`): run time
    /// (s) and L2 error (%) per resolution; empty when not given.
    pub peer_measured: Vec<(f64, f64)>,
    /// Lower end of the error axis at most this (display unit); zero errors are drawn there.
    pub floor: f64,
    /// Where the legend goes (the corner the curves leave free).
    pub legend: SeriesLabelPosition,
}

/// Write `<stem>.png` and `<stem>.svg` into `out`.
pub(crate) fn plot(out: &Path, stem: &str, points: &[CurvePoint], spec: &PlotSpec) -> Result<()> {
    plot_png(&out.join(format!("{stem}.png")), points, spec)?;
    plot_svg(&out.join(format!("{stem}.svg")), points, spec)
}

/// Towards white (`t` > 0) or black (`t` < 0) by |t|.
fn shade(c: RGBColor, t: f64) -> RGBColor {
    let f = |v: u8| {
        let v = v as f64;
        (if t >= 0.0 {
            v + t * (255.0 - v)
        } else {
            v * (1.0 + t)
        })
        .round() as u8
    };
    RGBColor(f(c.0), f(c.1), f(c.2))
}

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    points: &[CurvePoint],
    spec: &PlotSpec,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow!("{e:?}");
    root.fill(&WHITE).map_err(e)?;
    let peer_t = if spec.peer {
        PYSPH_TIME_TO_1PCT
    } else {
        f64::NAN
    };
    let pm = &spec.peer_measured;
    let tmin = points
        .iter()
        .map(|p| p.wall_s)
        .chain(pm.iter().map(|p| p.0))
        .fold(f64::INFINITY, f64::min)
        .min(peer_t)
        * 0.5;
    let tmax = points
        .iter()
        .map(|p| p.wall_s)
        .chain(pm.iter().map(|p| p.0))
        .fold(0.0, f64::max)
        .max(peer_t)
        * 2.0;
    let shown = |e: f64| e.max(0.5 * spec.floor);
    let emin = points
        .iter()
        .map(|p| shown(p.error))
        .fold(f64::INFINITY, f64::min)
        .min(spec.floor)
        * 0.5;
    let emax = points
        .iter()
        .map(|p| p.error)
        .fold(0.0, f64::max)
        .max(20.0 * spec.floor)
        * 2.0;
    let mut chart = ChartBuilder::on(&root)
        .caption(spec.title, ("sans-serif", 18))
        .margin(16)
        .x_label_area_size(44)
        .y_label_area_size(64)
        .build_cartesian_2d((tmin..tmax).log_scale(), (emin..emax).log_scale())
        .map_err(e)?;
    chart
        .configure_mesh()
        .x_desc("wall-clock run time (s)")
        .y_desc(spec.y_desc)
        .label_style(("sans-serif", 14))
        .draw()
        .map_err(e)?;
    for (k, hdx) in settings(points.iter().map(|p| (p.kernel, p.h_over_dx))) {
        // h/Δx by shade and width: 3 light and thin, 4 as is, 5 dark and thick.
        let base = kernel_colour(k);
        let (c, width) = match hdx as usize {
            3 => (shade(base, 0.55), 1),
            4 => (base, 2),
            _ => (shade(base, -0.45), 3),
        };
        let mut v: Vec<(f64, f64)> = points
            .iter()
            .filter(|p| p.kernel == k && p.h_over_dx == hdx)
            .map(|p| (p.wall_s, shown(p.error)))
            .collect();
        v.sort_by(|a, b| a.0.total_cmp(&b.0));
        let style = c.stroke_width(width);
        chart
            .draw_series(LineSeries::new(v.clone(), style))
            .map_err(e)?
            .label(format!("{} h/Δx {}", kernel_name(k), hdx))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], style));
        chart
            .draw_series(v.iter().map(|&pt| Circle::new(pt, 3, c.filled())))
            .map_err(e)?;
    }
    // The peer, quoted from issue 9.
    let grey = RGBColor(90, 90, 90);
    if spec.peer {
        draw_peer(&mut chart, tmin, tmax, grey).map_err(e)?;
    }
    if !pm.is_empty() {
        let mut v = pm.clone();
        v.sort_by(|a, b| a.0.total_cmp(&b.0));
        let black = RGBColor(20, 20, 20);
        let style = black.stroke_width(2);
        chart
            .draw_series(LineSeries::new(v.clone(), style))
            .map_err(e)?
            .label("PySPH TVF example, measured here (1 thread)")
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], style));
        chart
            .draw_series(
                v.iter()
                    .map(|&pt| TriangleMarker::new(pt, 5, black.filled())),
            )
            .map_err(e)?;
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 12))
        .position(spec.legend.clone())
        .draw()
        .map_err(e)?;
    root.present().map_err(e)?;
    Ok(())
}

type LogChart<'a, DB> = ChartContext<
    'a,
    DB,
    Cartesian2d<
        plotters::coord::combinators::LogCoord<f64>,
        plotters::coord::combinators::LogCoord<f64>,
    >,
>;

fn draw_peer<DB: DrawingBackend>(
    chart: &mut LogChart<'_, DB>,
    tmin: f64,
    tmax: f64,
    grey: RGBColor,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    chart
        .draw_series(std::iter::once(Cross::new(
            (PYSPH_TIME_TO_1PCT, 1.0),
            7,
            grey.stroke_width(2),
        )))?
        .label("PySPH: 1 % at 8.6 s (quoted in issue 9)")
        .legend(move |(x, y)| Cross::new((x + 9, y), 5, grey.stroke_width(2)));
    let dashed = grey.stroke_width(1);
    chart
        .draw_series(DashedLineSeries::new(
            vec![(tmin, 100.0 * PYSPH_FLOOR), (tmax, 100.0 * PYSPH_FLOOR)],
            6,
            4,
            dashed,
        ))?
        .label("PySPH floor 0.63 % (quoted in issue 9)")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], dashed));
    Ok(())
}

/// PNG through the workspace's png-only `image` (as the validate plots do).
fn plot_png(path: &Path, points: &[CurvePoint], spec: &PlotSpec) -> Result<()> {
    fonts();
    let (w, h) = (1000u32, 720u32);
    let mut buf = vec![255u8; (w * h * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
        draw(root, points, spec)?;
    }
    let img = image::RgbImage::from_raw(w, h, buf).context("image buffer")?;
    img.save(path)
        .with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}

fn plot_svg(path: &Path, points: &[CurvePoint], spec: &PlotSpec) -> Result<()> {
    fonts();
    let root = SVGBackend::new(path, (1000, 720)).into_drawing_area();
    draw(root, points, spec)
}
