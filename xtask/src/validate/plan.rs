//! What a sweep point will cost before it runs: `cargo xtask validate --plan`, and the order
//! in which the workers take the points (most expensive first).
//!
//! The bound is taken from the point's own set-up (`pfsph_cli::setup`, what `pfsph check`
//! prints), not from a copy of its formulas: the particle count N (fluid, solid and buffer
//! particles: each costs a neighbour pass) and the initial time step Δt₀.
//!
//! A drainage run stops at (1 + margin) t_bt, t_bt the breakthrough time, or when
//! `max_pore_volumes` pore volumes have been injected, or at `time.end`, whichever comes
//! first (`[drainage]`, docs/scene_format.md). Before breakthrough the invader holds at most
//! the fluid space between the inlet plane x_in and the end x₁ of the porous region,
//!
//! V_max = (x₀ − x_in) A + φ (x₁ − x₀) A
//!
//! (the inlet manifold, then a compact front that leaves no resident fluid behind it,
//! S_bt = 1; A the inlet's cross-section, φ the medium's porosity), and it enters at the
//! prescribed rate Q, so t_bt ≤ V_max/Q and
//!
//! steps ≤ [`SAFETY`] · min((1 + margin) V_max/Q, max_pore_volumes V_p/Q, time.end) / Δt₀,
//!
//! V_p = φ (x₁ − x₀) A. The factor [`SAFETY`] = 1.1 covers what the run measures differently
//! from these nominal values, measured over the 26 completed points of both tiers
//! (docs/validation.md, "What `--plan` bounds"): the mean step 0.4–4.4 % below Δt₀, the
//! invaded volume counted in particles 0.98–1.01 of Q t, the pore space counted in particles
//! 0.5–0.7 % above φ (x₁ − x₀) A. A fingering front, which breaks through at S_bt ≈ 0.4–0.65,
//! costs about half of the bound. A scene without a porous region (nothing the sweep makes)
//! is bounded by `time.end`: its breakthrough plane is the outlet, where fluid turns into
//! buffer.
use anyhow::{Context, Result};
use pfsph_io::scene::Dimension;
use std::path::Path;

/// The factor on the nominal bound that covers the measured departures from it (module doc).
pub const SAFETY: f64 = 1.1;

/// The planned cost of one point.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// All particles (fluid, solid, buffer).
    pub particles: usize,
    /// Initial time step Δt₀ (s).
    pub dt: f64,
    /// Bound on the simulated time (s).
    pub time: f64,
    /// Bound on the particle-steps N · time/Δt₀.
    pub particle_steps: f64,
    /// The set-up's warnings (an unresolved interface, ...), as `pfsph check` prints them.
    pub warnings: Vec<String>,
}

/// The plan of the scene `text` (written to `file`; the path only names it in messages).
pub fn plan(text: &str, file: &Path) -> Result<Plan> {
    let loaded = pfsph_io::scene::parse(text, file)
        .with_context(|| format!("parsing the point scene {}", file.display()))?;
    match loaded.dimension {
        Dimension::Two => plan_d::<2>(&loaded),
        Dimension::Three => plan_d::<3>(&loaded),
    }
    .with_context(|| format!("setting up {}", file.display()))
}

fn plan_d<const D: usize>(loaded: &pfsph_io::scene::LoadedScene) -> Result<Plan> {
    let s = pfsph_cli::setup::setup::<D>(loaded)?;
    let flow = s
        .flow
        .as_ref()
        .context("the point scene has no [inflow]: nothing bounds its run time")?;
    let drainage = loaded
        .scene
        .drainage
        .as_ref()
        .context("the point scene has no [drainage]: nothing stops it at breakthrough")?;
    let end = loaded.scene.time.end;
    let time = match flow.porous {
        Some(((x0, _), _)) => {
            let pore_volume = flow.pore_volume();
            let v_max = (x0 - flow.inlet.position).max(0.0) * flow.cross_section() + pore_volume;
            ((1.0 + drainage.margin) * v_max / flow.rate)
                .min(drainage.max_pore_volumes * pore_volume / flow.rate)
                .min(end)
        }
        None => end,
    };
    let particles = s.info.particles.total();
    let dt = s.info.dt_initial;
    Ok(Plan {
        particles,
        dt,
        time,
        particle_steps: SAFETY * particles as f64 * (time / dt).ceil(),
        warnings: s
            .info
            .notes
            .iter()
            .filter(|n| n.starts_with("warning:"))
            .cloned()
            .collect(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The quick tier's template, as text and as a table.
    fn template() -> (String, toml::Table) {
        let text = std::fs::read_to_string(crate::root().join("configs/drainage.toml")).unwrap();
        let table = toml::from_str(&text).unwrap();
        (text, table)
    }

    /// `t` with `[section] key = value`, as scene text.
    fn with(t: &mut toml::Table, section: &str, key: &str, value: f64) -> String {
        t[section]
            .as_table_mut()
            .unwrap()
            .insert(key.into(), toml::Value::Float(value));
        toml::to_string(t).unwrap()
    }

    /// The quick tier's micromodel: the bound is the time to fill its inlet manifold and its
    /// pore space at the prescribed rate, by hand from the set-up's flow, times 1 + margin;
    /// the particle-steps are N times that over Δt₀.
    #[test]
    fn the_bound_is_the_time_to_fill_the_pore_space_at_the_injection_rate() {
        let (text, t) = template();
        let p = plan(&text, Path::new("configs/drainage.toml")).unwrap();
        let loaded = pfsph_io::scene::parse(&text, Path::new("x.toml")).unwrap();
        let s = pfsph_cli::setup::setup::<2>(&loaded).unwrap();
        let flow = s.flow.unwrap();
        let ((x0, x1), _) = flow.porous.unwrap();
        let w = flow.inlet.max[1] - flow.inlet.min[1];
        // The inlet manifold is the template's `geometry.medium.manifold` (40 µm).
        let manifold = t["geometry"]["medium"]["manifold"].as_float().unwrap();
        assert!(
            ((x0 - flow.inlet.position) - manifold).abs() < 1e-12,
            "{x0} {} {manifold}",
            flow.inlet.position
        );
        // By hand: Q = φ v w, the manifold at porosity 1, then the pores.
        let q = flow.porosity * flow.pore_velocity * w;
        assert!((flow.rate - q).abs() <= 1e-12 * q, "{} {q}", flow.rate);
        let fill = ((x0 - flow.inlet.position) * w + flow.porosity * (x1 - x0) * w) / q;
        let margin = loaded.scene.drainage.as_ref().unwrap().margin;
        let expect = (1.0 + margin) * fill;
        assert!(
            expect < loaded.scene.time.end,
            "the template's end bounds it instead"
        );
        assert!(
            (p.time - expect).abs() <= 1e-12 * expect,
            "{} {expect}",
            p.time
        );
        assert_eq!(p.particles, s.info.particles.total());
        assert_eq!(p.dt, s.info.dt_initial);
        assert_eq!(
            p.particle_steps,
            SAFETY * p.particles as f64 * (expect / p.dt).ceil()
        );
        assert!(p.warnings.is_empty(), "{:?}", p.warnings);
    }

    /// `max_pore_volumes` and `time.end` cap it when they come first.
    #[test]
    fn the_stop_rules_cap_the_bound() {
        let (text, mut t) = template();
        let base = plan(&text, Path::new("a.toml")).unwrap();
        let pv = plan(
            &with(&mut t, "drainage", "max_pore_volumes", 0.5),
            Path::new("b.toml"),
        )
        .unwrap();
        // Half a pore volume of the porous region (the manifold not counted) at the rate Q.
        let loaded = pfsph_io::scene::parse(&text, Path::new("x.toml")).unwrap();
        let flow = pfsph_cli::setup::setup::<2>(&loaded).unwrap().flow.unwrap();
        let ((x0, x1), _) = flow.porous.unwrap();
        let w = flow.inlet.max[1] - flow.inlet.min[1];
        let half = 0.5 * flow.porosity * (x1 - x0) * w / flow.rate;
        assert!((pv.time - half).abs() <= 1e-12 * half, "{} {half}", pv.time);
        assert!(pv.time < base.time);
        let end = plan(
            &with(&mut t, "time", "end", 0.1 * pv.time),
            Path::new("c.toml"),
        )
        .unwrap();
        assert_eq!(end.time, 0.1 * pv.time);
    }

    /// A point beyond the resolution carries the set-up's warning into the plan.
    #[test]
    fn an_unresolved_point_carries_its_warning() {
        let (_, mut t) = template();
        let p = plan(
            &with(&mut t, "inflow", "capillary_number", 30.0),
            Path::new("d.toml"),
        )
        .unwrap();
        assert!(
            p.warnings
                .iter()
                .any(|w| w.contains("particle capillary number")),
            "{:?}",
            p.warnings
        );
    }

    /// A scene without an inlet has no breakthrough to bound: the error says so.
    #[test]
    fn a_scene_without_an_inlet_is_refused_by_name() {
        let (_, mut t) = template();
        t.remove("inflow");
        t.remove("drainage");
        let e = plan(&toml::to_string(&t).unwrap(), Path::new("e.toml")).unwrap_err();
        let chain = format!("{e:#}");
        assert!(
            chain.contains("e.toml") && chain.contains("no [inflow]"),
            "{chain}"
        );
    }
}
