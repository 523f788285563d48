//! Static-drop check (Laplace 1806; Tartakovsky & Meakin 2005). The scene holds one or more
//! drops of the non-wetting fluid in the wetting one (periodic box). At each sample each drop
//! is found (clusters of non-wetting particles), its equivalent radius R_k = √(N_k/(π n_in))
//! (2D) or ∛(3N_k/(4π n_in)) (3D) and the jump of two pressure estimators between its bulk
//! (r < R_k − h) and the common outer bulk (farther than R + h from every drop) measured:
//!
//! * the **mechanical pressure** (EOS pressure + pair-wise virial, pfsph-calibrate's
//!   `particle_pressures`), the pressure whose jump Laplace's law is about (DESIGN § 2). It
//!   is the estimator σ is checked with;
//! * the **EOS pressure** alone, which shows the same jump when s_nn = s_ww and both fluids
//!   have the same number density (the bulk virial is then equal on both sides), checked as
//!   a cross-estimate within twice the tolerance: the drop's bulk is compressed by the jump,
//!   so its pair-wise virial differs from the outer fluid's and the EOS jump omits that
//!   difference (measured: the EOS slope 3 % above the mechanical one with the quintic
//!   kernel, 5–7 % with the Wendland C2 kernel at a background of 96 σ/h; docs/calibration.md
//!   § 11).
//!
//! The first half of the run is the relaxation; the jumps, radii and interface widths are
//! averaged over the samples of the second half (the spurious currents make single
//! snapshots noisy). With at least two radii, σ is the slope of ΔP against 1/R (2D; 2σ in 3D)
//! and R² is reported; with one drop, σ = ΔP·R. Spurious currents Ca = max μ|v|/σ are sampled
//! 40 times over the run: over the second half the largest must stay below the bound, and the
//! growth factor of a log-linear fit of Ca against time over the second half must not exceed
//! 1 (not growing after relaxation). Immiscibility: at every sample, no particle may be more
//! than h on the wrong side of an interface (largest count over the run reported); the
//! interface thickness is the 10–90 % width of each drop's radial phase-fraction profile, in
//! units of h. (After `--resume` the pressure and immiscibility samples restart: only the
//! Ca history is checkpointed.)

use super::{Check, ValidationEntry};
use pfsph_calibrate::line_fit::fit_line;
use pfsph_calibrate::mechanical_pressure::particle_pressures;
use pfsph_calibrate::static_drop::{capillary_number, interface_width};
use pfsph_core::particles::{Kind, Vector};
use pfsph_core::solver::Solver;
use std::f64::consts::PI;

/// See the module documentation.
pub struct LaplaceCheck {
    sigma: f64,
    tolerance: f64,
    max_ca: f64,
    end: f64,
    drop_phase: u8,
    times: Vec<f64>,
    samples: Vec<(f64, f64)>,
    jumps: Vec<DropSet>,
    /// Largest misplaced count over all samples.
    misplaced_max: usize,
}

/// Number of spurious-current samples over the run.
const SAMPLES: usize = 40;

/// One measured drop.
#[derive(Debug, Clone, Copy)]
pub struct Drop {
    /// Equivalent radius (m).
    pub radius: f64,
    /// Mechanical pressure jump (Pa).
    pub dp: f64,
    /// EOS pressure jump (Pa).
    pub dp_eos: f64,
    /// 10–90 % interface width (m).
    pub width: f64,
}

/// Drops and immiscibility of a static-drop state.
#[derive(Debug, Clone)]
pub struct DropSet {
    /// The drops, by decreasing size.
    pub drops: Vec<Drop>,
    /// Particles more than h on the wrong side of an interface.
    pub misplaced: usize,
}

impl LaplaceCheck {
    /// Target σ (N/m), relative tolerance, Ca bound, end time (s) and the drop phase.
    pub fn new(sigma: f64, tolerance: f64, max_ca: f64, end: f64, drop_phase: u8) -> Self {
        let times = (1..=SAMPLES)
            .map(|k| end * k as f64 / SAMPLES as f64)
            .collect();
        Self {
            sigma,
            tolerance,
            max_ca,
            end,
            drop_phase,
            times,
            samples: Vec::new(),
            jumps: Vec::new(),
            misplaced_max: 0,
        }
    }

    /// Average of the drop sets sampled in the second half (all with the same number of
    /// drops as the last one).
    fn averaged(&self) -> Option<DropSet> {
        let last = self.jumps.last()?;
        let same: Vec<&DropSet> = self
            .jumps
            .iter()
            .filter(|d| d.drops.len() == last.drops.len())
            .collect();
        let k = same.len() as f64;
        let drops = (0..last.drops.len())
            .map(|i| Drop {
                radius: same.iter().map(|d| d.drops[i].radius).sum::<f64>() / k,
                dp: same.iter().map(|d| d.drops[i].dp).sum::<f64>() / k,
                dp_eos: same.iter().map(|d| d.drops[i].dp_eos).sum::<f64>() / k,
                width: same.iter().map(|d| d.drops[i].width).sum::<f64>() / k,
            })
            .collect();
        Some(DropSet {
            drops,
            misplaced: same.iter().map(|d| d.misplaced).max().unwrap_or(0),
        })
    }

    fn max_ca_between(&self, a: f64, b: f64) -> f64 {
        self.samples
            .iter()
            .filter(|(t, _)| {
                *t > a * self.end * (1.0 + 1e-12) && *t <= b * self.end * (1.0 + 1e-12)
            })
            .map(|(_, c)| *c)
            .fold(0.0, f64::max)
    }

    /// exp(b·T) of the least-squares line ln Ca = a + b t through the samples of the second
    /// half (T its duration): the factor by which the fitted spurious currents grow (> 1) or
    /// decay (< 1) over the window.
    fn ca_growth(&self) -> f64 {
        let late: Vec<(f64, f64)> = self
            .samples
            .iter()
            .filter(|(t, c)| *t > 0.5 * self.end * (1.0 + 1e-12) && *c > 0.0)
            .map(|(t, c)| (*t, c.ln()))
            .collect();
        let (t, l): (Vec<f64>, Vec<f64>) = late.into_iter().unzip();
        match fit_line(&t, &l) {
            Ok(f) => (f.slope * (t[t.len() - 1] - t[0])).exp(),
            Err(_) => f64::NAN,
        }
    }

    /// Find the drops and their pressure jumps.
    pub fn drops<const D: usize>(&self, solver: &Solver<D>) -> Result<DropSet, String> {
        let cfg = solver.config();
        let dom = cfg.domain;
        let (h, dx) = (cfg.h, cfg.dx);
        let p = solver.particles();
        let members: Vec<usize> = (0..p.len())
            .filter(|&i| p.kind[i] == Kind::Fluid && p.phase[i] == self.drop_phase)
            .collect();
        if members.is_empty() {
            return Err("no particle of the drop fluid".into());
        }
        // Clusters: union-find over drop particles closer than 1.5 Δx (periodic images).
        let mut parent: Vec<usize> = (0..members.len()).collect();
        fn find(parent: &mut [usize], mut a: usize) -> usize {
            while parent[a] != a {
                parent[a] = parent[parent[a]];
                a = parent[a];
            }
            a
        }
        let link = 1.5 * dx;
        let cell = link;
        let mut buckets: std::collections::HashMap<Vec<i64>, Vec<usize>> =
            std::collections::HashMap::new();
        let ncell: Vec<i64> = (0..D)
            .map(|a| ((dom.length()[a] / cell).floor() as i64).max(1))
            .collect();
        let key_of = |x: &Vector<D>| -> Vec<i64> {
            (0..D)
                .map(|a| (((x[a] - dom.min[a]) / cell).floor() as i64).rem_euclid(ncell[a]))
                .collect()
        };
        for (k, &i) in members.iter().enumerate() {
            buckets.entry(key_of(&p.pos[i])).or_default().push(k);
        }
        for (k, &i) in members.iter().enumerate() {
            let base = key_of(&p.pos[i]);
            for off in 0..3usize.pow(D as u32) {
                let mut key = base.clone();
                let mut r = off;
                for a in 0..D {
                    key[a] = (key[a] + (r % 3) as i64 - 1).rem_euclid(ncell[a]);
                    r /= 3;
                }
                if let Some(list) = buckets.get(&key) {
                    for &m in list {
                        if dom.min_image(p.pos[i] - p.pos[members[m]]).norm() < link {
                            let (ra, rb) = (find(&mut parent, k), find(&mut parent, m));
                            if ra != rb {
                                parent[ra.max(rb)] = ra.min(rb);
                            }
                        }
                    }
                }
            }
        }
        let mut groups: std::collections::BTreeMap<usize, Vec<usize>> =
            std::collections::BTreeMap::new();
        for k in 0..members.len() {
            let r = find(&mut parent, k);
            groups.entry(r).or_default().push(members[k]);
        }
        let n0 = solver.rest_number_density();
        let radius_of = |count: usize, n: f64| {
            if D == 3 {
                (3.0 * count as f64 / (4.0 * PI * n)).cbrt()
            } else {
                (count as f64 / (PI * n)).sqrt()
            }
        };
        // Centre (circular mean per periodic axis) and lattice radius of every cluster of
        // at least 20 particles.
        let mut centres: Vec<(Vector<D>, f64, usize)> = Vec::new();
        for list in groups.values().filter(|l| l.len() >= 20) {
            let mut c = Vector::<D>::zeros();
            for a in 0..D {
                let l = dom.length()[a];
                let (mut cs, mut sn) = (0.0, 0.0);
                for &i in list {
                    let t = 2.0 * PI * (p.pos[i][a] - dom.min[a]) / l;
                    cs += t.cos();
                    sn += t.sin();
                }
                c[a] = dom.min[a] + sn.atan2(cs).rem_euclid(2.0 * PI) / (2.0 * PI) * l;
            }
            centres.push((c, radius_of(list.len(), n0), list.len()));
        }
        if centres.is_empty() {
            return Err("no drop of at least 20 particles".into());
        }
        let pr = particle_pressures(solver).map_err(|e| e.to_string())?;
        let dist = |i: usize, c: &Vector<D>| dom.min_image(p.pos[i] - c).norm();
        let mut drops = Vec::new();
        let (mut out_mech, mut out_eos, mut out_n) = (0.0, 0.0, 0usize);
        for i in (0..p.len()).filter(|&i| p.kind[i] == Kind::Fluid) {
            if centres.iter().all(|(c, r, _)| dist(i, c) > r + h) {
                out_mech += pr.mechanical(i);
                out_eos += pr.eos[i];
                out_n += 1;
            }
        }
        if out_n == 0 {
            return Err("no bulk fluid farther than h from every drop".into());
        }
        let (out_mech, out_eos) = (out_mech / out_n as f64, out_eos / out_n as f64);
        let mut misplaced = 0;
        for (c, r_lat, count) in &centres {
            let inner: Vec<usize> = (0..p.len())
                .filter(|&i| p.kind[i] == Kind::Fluid && dist(i, c) < r_lat - h)
                .collect();
            if inner.is_empty() {
                return Err(format!(
                    "a drop of radius {r_lat:.3e} m has no bulk: it is smaller than h"
                ));
            }
            let n_in = inner.iter().map(|&i| p.n[i]).sum::<f64>() / inner.len() as f64;
            let radius = radius_of(*count, n_in);
            let m = inner.iter().map(|&i| pr.mechanical(i)).sum::<f64>() / inner.len() as f64;
            let e = inner.iter().map(|&i| pr.eos[i]).sum::<f64>() / inner.len() as f64;
            misplaced += inner
                .iter()
                .filter(|&&i| p.phase[i] != self.drop_phase)
                .count();
            let d_all: Vec<f64> = (0..p.len()).map(|i| dist(i, c)).collect();
            let width = interface_width(&d_all, &p.phase, &p.kind, self.drop_phase, radius, h, dx);
            drops.push(Drop {
                radius,
                dp: m - out_mech,
                dp_eos: e - out_eos,
                width,
            });
        }
        // Drop particles far outside every drop.
        misplaced += (0..p.len())
            .filter(|&i| {
                p.kind[i] == Kind::Fluid
                    && p.phase[i] == self.drop_phase
                    && centres.iter().all(|(c, r, _)| dist(i, c) > r + h)
            })
            .count();
        drops.sort_by(|a, b| b.radius.total_cmp(&a.radius));
        Ok(DropSet { drops, misplaced })
    }
}

impl<const D: usize> Check<D> for LaplaceCheck {
    fn sample_times(&self) -> Vec<f64> {
        self.times.clone()
    }

    fn sample(&mut self, solver: &Solver<D>) {
        self.samples
            .push((solver.time(), capillary_number(solver, self.sigma)));
        if let Ok(set) = self.drops(solver) {
            self.misplaced_max = self.misplaced_max.max(set.misplaced);
            if solver.time() > 0.5 * self.end * (1.0 + 1e-12) {
                self.jumps.push(set);
            }
        }
    }

    fn finish(&mut self, solver: &Solver<D>) -> Vec<ValidationEntry> {
        let mut out = Vec::new();
        let factor = if D == 3 { 0.5 } else { 1.0 };
        let tol = self.tolerance * self.sigma;
        let h = solver.config().h;
        let measured = match self.averaged() {
            Some(set) => Ok(set),
            None => self.drops(solver).inspect(|set| {
                self.misplaced_max = self.misplaced_max.max(set.misplaced);
            }),
        };
        match measured {
            Ok(set) => {
                for d in &set.drops {
                    out.push(ValidationEntry::new(
                        format!("laplace: ΔP·R of the drop of R = {:.3e} m (N/m, mechanical pressure, averaged over the second half)", d.radius),
                        d.dp * d.radius * factor,
                        self.sigma,
                        3.0 * tol,
                    ));
                }
                if set.drops.len() >= 2 {
                    let x: Vec<f64> = set.drops.iter().map(|d| 1.0 / d.radius).collect();
                    let y: Vec<f64> = set.drops.iter().map(|d| d.dp * factor).collect();
                    let ye: Vec<f64> = set.drops.iter().map(|d| d.dp_eos * factor).collect();
                    match (fit_line(&x, &y), fit_line(&x, &ye)) {
                        (Ok(f), Ok(fe)) => {
                            out.push(ValidationEntry::new(
                                format!("laplace: σ = slope of the mechanical-pressure jump against 1/R over {} radii (N/m)", x.len()),
                                f.slope,
                                self.sigma,
                                tol,
                            ));
                            out.push(ValidationEntry::new(
                                "laplace: R² of the mechanical ΔP–1/R fit (≥ 0.99)",
                                f.r_squared,
                                1.0,
                                0.01,
                            ));
                            out.push(ValidationEntry::new(
                                "laplace: intercept of the mechanical ΔP–1/R fit in units of σ/h (Laplace: 0)",
                                f.intercept * h / self.sigma,
                                0.0,
                                0.1,
                            ));
                            out.push(ValidationEntry::new(
                                "laplace: σ = slope of the EOS-pressure jump against 1/R (N/m, cross-estimate without the pair-wise virial, within twice the tolerance)",
                                fe.slope,
                                self.sigma,
                                2.0 * tol,
                            ));
                            out.push(ValidationEntry::new(
                                "laplace: R² of the EOS ΔP–1/R fit (≥ 0.99)",
                                fe.r_squared,
                                1.0,
                                0.01,
                            ));
                        }
                        (Err(e), _) | (_, Err(e)) => out.push(ValidationEntry::new(
                            format!("laplace: fit failed ({e})"),
                            f64::NAN,
                            self.sigma,
                            tol,
                        )),
                    }
                }
                let width = set.drops.iter().map(|d| d.width).fold(0.0, f64::max);
                out.push(ValidationEntry::new(
                    "immiscibility: interface thickness, largest 10–90 % width of the drops' phase-fraction profiles (units of h, ≤ 1)",
                    width / h,
                    0.0,
                    1.0,
                ));
            }
            Err(e) => out.push(ValidationEntry::new(
                format!("laplace: {e}"),
                f64::NAN,
                self.sigma,
                tol,
            )),
        }
        out.push(ValidationEntry::new(
            "immiscibility: particles more than h on the wrong side of an interface (largest count over the samples)",
            self.misplaced_max as f64,
            0.0,
            0.0,
        ));
        out.push(ValidationEntry::new(
            "spurious currents: max μ|v|/σ over the second half of the run",
            self.max_ca_between(0.5, 1.0),
            0.0,
            self.max_ca,
        ));
        out.push(ValidationEntry::new(
            "spurious currents: growth factor of μ|v|max/σ over the second half (log-linear fit, ≤ 1: not growing)",
            self.ca_growth(),
            0.0,
            1.0,
        ));
        out.push(ValidationEntry::new(
            "spurious currents: μ|v|max/σ at the end",
            self.samples.last().map_or(f64::NAN, |s| s.1),
            0.0,
            self.max_ca,
        ));
        out
    }

    fn recorded(&self) -> Vec<ValidationEntry> {
        self.samples
            .iter()
            .map(|(t, c)| ValidationEntry::new(format!("{t:e}"), *c, 0.0, self.max_ca))
            .collect()
    }

    fn restore(&mut self, entries: Vec<ValidationEntry>) {
        self.samples = entries
            .into_iter()
            .filter_map(|e| e.name.parse::<f64>().ok().map(|t| (t, e.value)))
            .collect();
    }
}
