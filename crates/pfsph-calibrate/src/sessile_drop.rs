//! Sessile drop: the static contact angle of Young's law.
//!
//! A 2D drop sits on a flat solid wall (fixed solid particles, `Kind::Solid`, a slab of
//! ⌈h/Δx⌉ lattice rows, wall pressure extrapolated from the fluid as in Adami, Hu & Adams
//! 2012, J. Comput. Phys. 231, 7057), surrounded by the other fluid, in a box periodic in
//! both directions (the slab separates the top of the box from its bottom). Young's law
//! (Young 1805) gives the angle through the wetting phase, cos θ = (σ_ns − σ_ws)/σ_nw.
//!
//! The drop is made of the phase that the target angle makes it bead up: the non-wetting
//! phase for θ ≤ 90° (angle through the drop 180° − θ), the wetting phase for θ > 90°
//! (angle through the drop θ), so the cap is always at least a half disc and well resolved.
//! It starts as a circular cap of the expected angle and a given area. After relaxation the
//! interface is the 0.5 iso-line of the kernel-smoothed drop-phase fraction; points more than
//! h above the wall (outside the range of the wall forces) are fitted by a circle
//! ([`crate::circle_fit`]), and the angle is read where the circle meets the wall surface
//! (half a lattice spacing above the top row of solid particles).

use crate::analytical_map::Strengths;
use crate::circle_fit::{Circle, fit_circle, wall_angle_deg};
use crate::error::CalibrateError;
use crate::scene::{HarnessParams, NONWETTING, SOLID, WETTING};
use crate::static_drop::{RelaxOptions, Sample, capillary_number};
use pfsph_core::domain::Domain;
use pfsph_core::kernel::{Kernel, Quintic};
use pfsph_core::particles::{Kind, Particles, Vector};
use pfsph_core::physics::number_density::lattice_number_density_of;
use pfsph_core::solver::{Solver, SolverConfig};
use serde::Serialize;
use std::f64::consts::PI;
use std::time::Instant;

/// A sessile-drop scene.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SessileDropSpec {
    /// Fluids and numerics.
    pub params: HarnessParams,
    /// Pair-wise strengths (with the solid ones).
    pub strengths: Strengths,
    /// Contact angle the initial cap is drawn with (degrees, through the wetting phase);
    /// also decides which phase forms the drop.
    pub theta_initial_deg: f64,
    /// Drop size: radius of the disc of equal area, in Δx.
    pub equivalent_radius_cells: f64,
}

/// Geometry of the scene, derived from the spec.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SessileGeometry {
    /// Phase of the drop.
    pub drop_phase: u8,
    /// Initial angle through the drop (degrees).
    pub alpha_initial_deg: f64,
    /// Initial cap radius (m).
    pub cap_radius: f64,
    /// Height of the wall surface (m).
    pub wall_y: f64,
    /// Box width (m).
    pub width: f64,
    /// Box height (m), slab included.
    pub height: f64,
    /// Solid rows.
    pub solid_rows: usize,
}

impl SessileDropSpec {
    /// Derived geometry.
    pub fn geometry(&self) -> Result<SessileGeometry, CalibrateError> {
        self.params.validate()?;
        let t = self.theta_initial_deg;
        if !(t.is_finite() && (0.0..=180.0).contains(&t)) {
            return Err(CalibrateError::ContactAngle(t));
        }
        let r_eq = self.equivalent_radius_cells;
        if !(r_eq.is_finite() && r_eq >= 2.0 * self.params.h_over_dx) {
            return Err(CalibrateError::Option {
                name: "equivalent_radius_cells",
                value: format!("{r_eq}"),
                expected: "a drop of equivalent radius at least 2h/dx cells",
            });
        }
        let (drop_phase, alpha_deg) = if t <= 90.0 {
            (NONWETTING, 180.0 - t)
        } else {
            (WETTING, t)
        };
        let alpha = alpha_deg.to_radians();
        let dx = self.params.dx;
        let hc = self.params.h_over_dx;
        // Cap of angle α through the drop: area R²(α − sin α cos α) = π R_eq².
        let r_cells = r_eq * (PI / (alpha - alpha.sin() * alpha.cos())).sqrt();
        let base = 2.0 * r_cells * if alpha > PI / 2.0 { 1.0 } else { alpha.sin() };
        let cap_height = r_cells * (1.0 - alpha.cos());
        let solid_rows = hc.ceil() as usize;
        let nx = (base + 4.0 * hc + 4.0).ceil() as usize;
        let ny_fluid = (cap_height + 3.0 * hc + 2.0).ceil() as usize;
        Ok(SessileGeometry {
            drop_phase,
            alpha_initial_deg: alpha_deg,
            cap_radius: r_cells * dx,
            wall_y: solid_rows as f64 * dx,
            width: nx as f64 * dx,
            height: (ny_fluid + solid_rows) as f64 * dx,
            solid_rows,
        })
    }
}

/// Build the sessile-drop solver (the params' kernel, masses ρ/n₀, solid rows at the bottom of a
/// doubly periodic box, cap centred at x = width/2).
pub fn build_sessile_drop(spec: &SessileDropSpec) -> Result<Solver<2>, CalibrateError> {
    let g = spec.geometry()?;
    let prm = &spec.params;
    let dx = prm.dx;
    let h = prm.h();
    let nx = (g.width / dx).round() as usize;
    let ny = (g.height / dx).round() as usize;
    let domain = Domain::<2>::new(
        Vector::<2>::zeros(),
        Vector::<2>::new(g.width, g.height),
        [true, true],
    )?;
    let phases = prm.phase_table(&spec.strengths, true)?;
    let n0 = lattice_number_density_of::<2>(prm.kernel, h, dx)?;
    let mass = prm.rho / n0;
    let alpha = g.alpha_initial_deg.to_radians();
    let centre = Vector::<2>::new(0.5 * g.width, g.wall_y - g.cap_radius * alpha.cos());
    let other = if g.drop_phase == NONWETTING {
        WETTING
    } else {
        NONWETTING
    };
    let mut p = Particles::<2>::with_capacity(nx * ny);
    for j in 0..ny {
        for i in 0..nx {
            let x = Vector::<2>::new((i as f64 + 0.5) * dx, (j as f64 + 0.5) * dx);
            let id = (j * nx + i) as u64;
            if j < g.solid_rows {
                p.push(x, Vector::<2>::zeros(), mass, SOLID, Kind::Solid, id);
            } else {
                let ph = if (x - centre).norm() < g.cap_radius {
                    g.drop_phase
                } else {
                    other
                };
                p.push(x, Vector::<2>::zeros(), mass, ph, Kind::Fluid, id);
            }
        }
    }
    let mut cfg = SolverConfig::new(prm.kernel, h, dx, domain, phases);
    cfg.time_step = prm.time_step;
    cfg.guards.max_density_deviation = 0.3;
    cfg.rest_number_density = Some(n0);
    Ok(Solver::new(cfg, p)?)
}

/// The contact angle read from the particles.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ContactAngle {
    /// θ through the wetting phase (degrees).
    pub theta_deg: f64,
    /// Angle through the drop (degrees).
    pub alpha_deg: f64,
    /// The fitted circle.
    pub circle: Circle,
    /// Wall surface height (m).
    pub wall_y: f64,
    /// Drop phase.
    pub drop_phase: u8,
}

/// Interface points: the 0.5 iso-line of the drop-phase fraction
/// c(x) = Σ_j W(x − x_j)[φ_j = drop] / Σ_j W(x − x_j) over the fluid particles, sampled on a
/// grid of spacing Δx/2 and located by linear interpolation along grid rows and columns.
/// Only points at least `min_height` above `wall_y` are returned; the x coordinate is
/// unwrapped around `x_centre` (the box is periodic in x).
pub fn interface_points(
    solver: &Solver<2>,
    drop_phase: u8,
    wall_y: f64,
    min_height: f64,
    x_centre: f64,
) -> Result<Vec<[f64; 2]>, CalibrateError> {
    let cfg = solver.config();
    let h = cfg.h;
    let kernel = Quintic::<2>::new(h)?;
    let dom = cfg.domain;
    let width = dom.length()[0];
    let step = 0.5 * cfg.dx;
    let nx = (width / step).round() as usize;
    let ny = (dom.length()[1] / step).round() as usize;
    let mut num = vec![0.0; nx * ny];
    let mut den = vec![0.0; nx * ny];
    let p = solver.particles();
    let reach = (h / step).ceil() as i64;
    for i in 0..p.len() {
        if p.kind[i] != Kind::Fluid {
            continue;
        }
        let x = p.pos[i];
        let gx = ((x[0] - dom.min[0]) / step).floor() as i64;
        let gy = ((x[1] - dom.min[1]) / step).floor() as i64;
        for dyi in -reach..=reach + 1 {
            let iy = gy + dyi;
            if iy < 0 || iy >= ny as i64 {
                continue;
            }
            for dxi in -reach..=reach + 1 {
                let ix = (gx + dxi).rem_euclid(nx as i64);
                let node =
                    Vector::<2>::new(dom.min[0] + ix as f64 * step, dom.min[1] + iy as f64 * step);
                let d = dom.min_image(node - x);
                let w = kernel.w(d.norm());
                if w > 0.0 {
                    let k = iy as usize * nx + ix as usize;
                    den[k] += w;
                    if p.phase[i] == drop_phase {
                        num[k] += w;
                    }
                }
            }
        }
    }
    let frac = |ix: usize, iy: usize| {
        let k = iy * nx + ix;
        (den[k] > 0.0).then(|| num[k] / den[k])
    };
    let mut pts = Vec::new();
    let unwrap = |x: f64| x - width * ((x - x_centre) / width).round();
    let mut push = |x: f64, y: f64| {
        if y >= wall_y + min_height {
            pts.push([unwrap(x), y]);
        }
    };
    for iy in 0..ny {
        for ix in 0..nx {
            let Some(c0) = frac(ix, iy) else { continue };
            let (x0, y0) = (dom.min[0] + ix as f64 * step, dom.min[1] + iy as f64 * step);
            // Along the row (periodic) and along the column.
            if let Some(c1) = frac((ix + 1) % nx, iy)
                && (c0 - 0.5) * (c1 - 0.5) < 0.0
            {
                push(x0 + step * (0.5 - c0) / (c1 - c0), y0);
            }
            if iy + 1 < ny
                && let Some(c1) = frac(ix, iy + 1)
                && (c0 - 0.5) * (c1 - 0.5) < 0.0
            {
                push(x0, y0 + step * (0.5 - c0) / (c1 - c0));
            }
        }
    }
    Ok(pts)
}

/// Contact angle of the drop from the particles: interface points more than `h` above the
/// wall, circle fit, angle where the circle meets y = `wall_y`.
pub fn contact_angle(
    solver: &Solver<2>,
    drop_phase: u8,
    wall_y: f64,
) -> Result<ContactAngle, CalibrateError> {
    let cfg = solver.config();
    let h = cfg.h;
    let p = solver.particles();
    // Drop centre in x (circular mean over the periodic width).
    let width = cfg.domain.length()[0];
    let (mut c, mut s, mut n) = (0.0, 0.0, 0);
    for i in 0..p.len() {
        if p.kind[i] == Kind::Fluid && p.phase[i] == drop_phase {
            let t = 2.0 * PI * (p.pos[i][0] - cfg.domain.min[0]) / width;
            c += t.cos();
            s += t.sin();
            n += 1;
        }
    }
    if n == 0 {
        return Err(CalibrateError::Evaluation(format!(
            "no particles of the drop phase {drop_phase}"
        )));
    }
    let t = s.atan2(c).rem_euclid(2.0 * PI);
    let x_centre = cfg.domain.min[0] + t / (2.0 * PI) * width;
    let pts = interface_points(solver, drop_phase, wall_y, h, x_centre)?;
    if pts.len() < 8 {
        return Err(CalibrateError::Evaluation(format!(
            "only {} interface points more than h above the wall: the drop is too flat or too small",
            pts.len()
        )));
    }
    let circle = fit_circle(&pts)?;
    let alpha_deg = wall_angle_deg(&circle, wall_y, true)?;
    let theta_deg = if drop_phase == WETTING {
        alpha_deg
    } else {
        180.0 - alpha_deg
    };
    Ok(ContactAngle {
        theta_deg,
        alpha_deg,
        circle,
        wall_y,
        drop_phase,
    })
}

/// Result of one relaxed sessile drop.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SessileDropRun {
    /// The scene.
    pub spec: SessileDropSpec,
    /// Angle averaged over the samples from `average_from` on (degrees).
    pub theta_deg: f64,
    /// Standard deviation of the sampled angle (degrees).
    pub theta_std_deg: f64,
    /// The last evaluation.
    pub last: ContactAngle,
    /// Spurious-current history.
    pub history: Vec<Sample>,
    /// Particles (solid included).
    pub particles: usize,
    /// Steps.
    pub steps: u64,
    /// Wall-clock time (s).
    pub wall_seconds: f64,
}

/// Build, relax and evaluate one sessile drop.
pub fn run_sessile_drop(
    spec: &SessileDropSpec,
    opts: &RelaxOptions,
) -> Result<SessileDropRun, CalibrateError> {
    if opts.steps == 0 || opts.sample_every == 0 || opts.average_from >= opts.steps {
        return Err(CalibrateError::Option {
            name: "relax",
            value: format!("{opts:?}"),
            expected: "steps > 0, sample_every > 0 and average_from < steps",
        });
    }
    let t0 = Instant::now();
    let g = spec.geometry()?;
    let mut solver = build_sessile_drop(spec)?;
    let mut history = Vec::new();
    let mut angles = Vec::new();
    let mut last = None;
    for k in 1..=opts.steps {
        solver.step()?;
        if k % opts.sample_every == 0 {
            history.push(Sample {
                step: k,
                time: solver.time(),
                capillary_number: capillary_number(&solver, spec.params.sigma),
            });
            if k >= opts.average_from {
                let a = contact_angle(&solver, g.drop_phase, g.wall_y)?;
                angles.push(a.theta_deg);
                last = Some(a);
            }
        }
    }
    let last = match last {
        Some(a) => a,
        None => contact_angle(&solver, g.drop_phase, g.wall_y)?,
    };
    if angles.is_empty() {
        angles.push(last.theta_deg);
    }
    let m = angles.len() as f64;
    let mean = angles.iter().sum::<f64>() / m;
    let std = (angles.iter().map(|a| (a - mean).powi(2)).sum::<f64>() / m).sqrt();
    Ok(SessileDropRun {
        spec: *spec,
        theta_deg: mean,
        theta_std_deg: std,
        last,
        history,
        particles: solver.particles().len(),
        steps: solver.step_count(),
        wall_seconds: t0.elapsed().as_secs_f64(),
    })
}

/// How a contact angle is measured: two sessile drops started with caps at θ − Δ and θ + Δ
/// (clamped to [5°, 175°]) relax towards the angle from either side. On the particle wall
/// the contact line is pinned inside a hysteresis window, so the two runs stop at its
/// edges (receding and advancing angles); the static angle is taken as their midpoint and
/// the half-distance is reported as the hysteresis.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SessileOptions {
    /// Drop size: radius of the disc of equal area, in Δx.
    pub equivalent_radius_cells: f64,
    /// Δ: offset of the two starting angles from the expected one (degrees).
    pub start_offset_deg: f64,
    /// Relaxation of each run.
    pub relax: RelaxOptions,
}

impl Default for SessileOptions {
    fn default() -> Self {
        Self {
            equivalent_radius_cells: 10.0,
            start_offset_deg: 15.0,
            relax: RelaxOptions {
                steps: 5000,
                average_from: 4000,
                sample_every: 100,
            },
        }
    }
}

/// A contact angle measured from both sides.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ContactAngleMeasurement {
    /// The angle the strengths were made for by the map (degrees).
    pub theta_map_deg: f64,
    /// Final angle of the run started below (θ − Δ) (degrees).
    pub theta_from_below_deg: f64,
    /// Final angle of the run started above (θ + Δ) (degrees).
    pub theta_from_above_deg: f64,
    /// Midpoint: the measured static angle (degrees).
    pub theta_deg: f64,
    /// Half the distance between the two (degrees).
    pub hysteresis_deg: f64,
    /// Largest Ca over the averaging windows.
    pub ca_max_relaxed: f64,
    /// Wall-clock time of both runs (s).
    pub wall_seconds: f64,
    /// Particle-steps of both runs.
    pub particle_steps: f64,
}

/// Measure the contact angle that `strengths` give (the map made them for `theta_map_deg`),
/// starting from `theta_map_deg ∓ Δ`.
pub fn measure_contact_angle(
    params: &HarnessParams,
    strengths: &Strengths,
    theta_map_deg: f64,
    opts: &SessileOptions,
) -> Result<ContactAngleMeasurement, CalibrateError> {
    if !(opts.start_offset_deg.is_finite() && opts.start_offset_deg >= 0.0) {
        return Err(CalibrateError::Option {
            name: "start_offset_deg",
            value: format!("{}", opts.start_offset_deg),
            expected: "a finite, non-negative angle in degrees",
        });
    }
    let mut out = Vec::with_capacity(2);
    for sign in [-1.0, 1.0] {
        let start = (theta_map_deg + sign * opts.start_offset_deg).clamp(5.0, 175.0);
        let spec = SessileDropSpec {
            params: *params,
            strengths: *strengths,
            theta_initial_deg: start,
            equivalent_radius_cells: opts.equivalent_radius_cells,
        };
        out.push(run_sessile_drop(&spec, &opts.relax).map_err(|e| {
            CalibrateError::SessileDrop {
                theta_map_deg,
                start_deg: start,
                cause: Box::new(e),
            }
        })?);
    }
    let (lo, hi) = (&out[0], &out[1]);
    let window = |r: &SessileDropRun| {
        r.history
            .iter()
            .filter(|s| s.step >= opts.relax.average_from)
            .map(|s| s.capillary_number)
            .fold(0.0, f64::max)
    };
    Ok(ContactAngleMeasurement {
        theta_map_deg,
        theta_from_below_deg: lo.theta_deg,
        theta_from_above_deg: hi.theta_deg,
        theta_deg: 0.5 * (lo.theta_deg + hi.theta_deg),
        hysteresis_deg: 0.5 * (hi.theta_deg - lo.theta_deg).abs(),
        ca_max_relaxed: window(lo).max(window(hi)),
        wall_seconds: lo.wall_seconds + hi.wall_seconds,
        particle_steps: (lo.particles as f64) * lo.steps as f64
            + (hi.particles as f64) * hi.steps as f64,
    })
}

/// A circular cap on a flat wall: the circle (centre height relative to the wall surface,
/// radius, both in m) whose part above the wall has area `area` (m², per unit depth) and
/// meets the wall at `cap_angle_deg` measured through the drop (0 < α ≤ 180°):
/// A = R²(α − sin α cos α), centre at −R cos α from the wall.
pub fn cap_circle(cap_angle_deg: f64, area: f64) -> Result<(f64, f64), CalibrateError> {
    if !(cap_angle_deg.is_finite() && cap_angle_deg > 0.0 && cap_angle_deg <= 180.0) {
        return Err(CalibrateError::ContactAngle(cap_angle_deg));
    }
    if !(area.is_finite() && area > 0.0) {
        return Err(CalibrateError::Option {
            name: "area",
            value: format!("{area}"),
            expected: "a finite, positive drop area",
        });
    }
    let a = cap_angle_deg.to_radians();
    let r = (area / (a - a.sin() * a.cos())).sqrt();
    Ok((-r * a.cos(), r))
}

/// The two-drop sessile scene for a target angle, as TOML text derived from a template
/// scene such as `configs/contact_angle.toml` (one `[interface]` with `theta_deg`, two
/// `[[fluid]]` tables, the wetting one first, `[[region]]` tables followed by `[time]`, one
/// `[[validation]]` of kind `contact_angle`, the wall surface at y = domain.min[1] = 0).
/// `theta_deg` is set; the regions are replaced by two drops of area π R_eq² started at
/// θ − `offset_deg` (centred at x = `centres[0]`) and θ + `offset_deg` (at `centres[1]`).
/// The drop is the phase that beads up: the non-wetting fluid for θ ≤ 90° (cap angle
/// 180° − θ through it), else the wetting one (cap angle θ), and then the fluid tables are
/// swapped so that the surrounding fluid is the scene's first (the background) fluid.
pub fn sessile_scene_text(
    template: &str,
    theta_deg: f64,
    offset_deg: f64,
    equivalent_radius: f64,
    centres: [f64; 2],
) -> Result<String, CalibrateError> {
    let bad = |why: &str| CalibrateError::Option {
        name: "template",
        value: why.to_string(),
        expected: "a contact-angle scene like configs/contact_angle.toml",
    };
    if !(theta_deg.is_finite() && (0.0..=180.0).contains(&theta_deg)) {
        return Err(CalibrateError::ContactAngle(theta_deg));
    }
    let first_region = template
        .find("[[region]]")
        .ok_or_else(|| bad("no [[region]]"))?;
    let time = template[first_region..]
        .find("[time]")
        .ok_or_else(|| bad("no [time] after the regions"))?
        + first_region;
    let mut head = template[..first_region].to_string();
    let mut tail = template[time..].to_string();
    // theta_deg = … in [interface].
    let key = "theta_deg = ";
    let at = head.find(key).ok_or_else(|| bad("no theta_deg"))? + key.len();
    let end = head[at..]
        .find(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-' || c == '+' || c == 'e'))
        .map_or(head.len(), |k| k + at);
    head.replace_range(at..end, &format!("{theta_deg:?}"));
    // Fluid names, in order.
    let fluids: Vec<(usize, usize)> = {
        let starts: Vec<usize> = head.match_indices("[[fluid]]").map(|(k, _)| k).collect();
        if starts.len() != 2 {
            return Err(bad("not exactly two [[fluid]] tables"));
        }
        let iface = head
            .find("[interface]")
            .ok_or_else(|| bad("no [interface]"))?;
        vec![(starts[0], starts[1]), (starts[1], iface)]
    };
    let name_of = |block: &str| -> Result<String, CalibrateError> {
        let k = block
            .find("name = \"")
            .ok_or_else(|| bad("fluid without name"))?
            + 8;
        let e = block[k..].find('"').ok_or_else(|| bad("fluid name"))? + k;
        Ok(block[k..e].to_string())
    };
    let (wetting, nonwetting) = (
        name_of(&head[fluids[0].0..fluids[0].1])?,
        name_of(&head[fluids[1].0..fluids[1].1])?,
    );
    let area = std::f64::consts::PI * equivalent_radius * equivalent_radius;
    let drop = if theta_deg <= 90.0 {
        nonwetting.clone()
    } else {
        wetting.clone()
    };
    let mut regions = String::new();
    for (k, (start, x)) in [
        (theta_deg - offset_deg, centres[0]),
        (theta_deg + offset_deg, centres[1]),
    ]
    .into_iter()
    .enumerate()
    {
        let start = start.clamp(1.0, 179.0);
        let cap = if theta_deg <= 90.0 {
            180.0 - start
        } else {
            start
        };
        let (yc, r) = cap_circle(cap, area)?;
        regions.push_str(&format!(
            "[[region]]                  # drop {}: started at θ = {start}°\nfluid = \"{drop}\"\nshape = \"circle\"\ncenter = [{x:.6e}, {yc:.6e}]\nradius = {r:.6e}\n\n",
            k + 1
        ));
    }
    if theta_deg > 90.0 {
        // Surrounding fluid first: swap the two fluid tables.
        let a = head[fluids[0].0..fluids[0].1].to_string();
        let b = head[fluids[1].0..fluids[1].1].to_string();
        head = format!("{}{}{}{}", &head[..fluids[0].0], b, a, &head[fluids[1].1..]);
        tail = tail.replace(
            &format!("drop = \"{nonwetting}\""),
            &format!("drop = \"{wetting}\""),
        );
    }
    Ok(format!("{head}{regions}{tail}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cap_circle_has_the_area_and_the_angle() {
        for alpha in [15.0f64, 60.0, 90.0, 135.0, 165.0] {
            let area = 3.0e-8;
            let (yc, r) = cap_circle(alpha, area).unwrap();
            let a = alpha.to_radians();
            assert!((r * r * (a - a.sin() * a.cos()) - area).abs() < 1e-12 * area);
            // The circle meets y = 0 where the tangent makes α with the wall: cos α = −yc/R.
            assert!((-yc / r - a.cos()).abs() < 1e-12);
        }
        assert!(cap_circle(0.0, 1.0).is_err());
        assert!(cap_circle(60.0, -1.0).is_err());
    }

    #[test]
    fn scene_text_reproduces_the_shipped_scene_and_mirrors_above_90() {
        let template = std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../configs/contact_angle.toml"
        ))
        .unwrap();
        let t60 = sessile_scene_text(&template, 60.0, 15.0, 1.0e-4, [2.4e-4, 7.2e-4]).unwrap();
        // The shipped scene's drops (θ = 45° and 75° starts), to its 7 digits.
        assert!(t60.contains("center = [2.400000e-4, 7.415937e-5]\nradius = 1.048772e-4"));
        assert!(t60.contains("center = [7.200000e-4, 3.178840e-5]\nradius = 1.228209e-4"));
        assert!(t60.contains("theta_deg = 60.0"));
        assert!(t60.contains("drop = \"oil\""));
        // Above 90° the water beads up: water drops, oil listed first (the background).
        let t120 = sessile_scene_text(&template, 120.0, 15.0, 1.0e-4, [2.4e-4, 7.2e-4]).unwrap();
        assert!(t120.contains("theta_deg = 120.0"));
        assert!(t120.contains("drop = \"water\"") && !t120.contains("drop = \"oil\""));
        assert!(t120.find("name = \"oil\"").unwrap() < t120.find("name = \"water\"").unwrap());
        assert_eq!(t120.matches("fluid = \"water\"").count(), 2);
        // θ = 120° starts at 105° and 135° through the water: the caps of the 75° and 45°
        // oil drops of θ = 60°, in the other order.
        assert!(t120.contains("center = [2.400000e-4, 3.178840e-5]\nradius = 1.228209e-4"));
        assert!(sessile_scene_text(&template, 190.0, 15.0, 1.0e-4, [0.0, 1.0]).is_err());
        assert!(sessile_scene_text("no regions", 60.0, 15.0, 1.0e-4, [0.0, 1.0]).is_err());
    }
}
