//! Semantic validation of a deserialised scene: ranges, units and consistency between
//! sections. Checks that need the built geometry (Δx against the narrowest throat, a blocked
//! inlet) are done by the setup code, which reports them the same way.

use super::error::SceneError;
use super::spec::*;
use std::path::Path;

/// Spatial dimension of a scene.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dimension {
    /// Two dimensions (a slice of unit depth).
    Two,
    /// Three dimensions.
    Three,
}

impl Dimension {
    /// As a number.
    pub fn get(self) -> usize {
        match self {
            Dimension::Two => 2,
            Dimension::Three => 3,
        }
    }
}

/// Axis index and side (false = min, true = max) of a face name such as `"y+"`.
pub fn face_axis(face: &str) -> Option<(usize, bool)> {
    let mut c = face.chars();
    let axis = match c.next()? {
        'x' => 0,
        'y' => 1,
        'z' => 2,
        _ => return None,
    };
    let side = match c.next()? {
        '-' => false,
        '+' => true,
        _ => return None,
    };
    if c.next().is_some() {
        return None;
    }
    Some((axis, side))
}

struct V<'a> {
    file: &'a Path,
}

impl V<'_> {
    fn err(&self, key: impl Into<String>, message: impl Into<String>) -> SceneError {
        SceneError::Invalid {
            file: self.file.to_path_buf(),
            key: key.into(),
            message: message.into(),
        }
    }

    fn positive(&self, key: &str, v: f64, unit: &str) -> Result<(), SceneError> {
        if v.is_finite() && v > 0.0 {
            Ok(())
        } else {
            Err(self.err(
                key,
                format!("expected a positive number ({unit}), found {v}"),
            ))
        }
    }

    fn non_negative(&self, key: &str, v: f64, unit: &str) -> Result<(), SceneError> {
        if v.is_finite() && v >= 0.0 {
            Ok(())
        } else {
            Err(self.err(
                key,
                format!("expected a non-negative number ({unit}), found {v}"),
            ))
        }
    }

    fn finite_vec(&self, key: &str, v: &[f64], dim: usize, unit: &str) -> Result<(), SceneError> {
        if v.len() != dim {
            return Err(self.err(
                key,
                format!(
                    "expected {dim} components ({unit}) for a {dim}D scene, found {}",
                    v.len()
                ),
            ));
        }
        if let Some(bad) = v.iter().find(|x| !x.is_finite()) {
            return Err(self.err(
                key,
                format!("expected finite components ({unit}), found {bad}"),
            ));
        }
        Ok(())
    }

    fn one_of(&self, key: &str, v: &str, allowed: &[&str]) -> Result<(), SceneError> {
        if allowed.contains(&v) {
            Ok(())
        } else {
            let list: Vec<String> = allowed.iter().map(|a| format!("\"{a}\"")).collect();
            Err(self.err(
                key,
                format!("expected one of {}, found \"{v}\"", list.join(", ")),
            ))
        }
    }
}

/// Validate a scene; returns its dimension.
pub fn validate(s: &Scene, file: &Path) -> Result<Dimension, SceneError> {
    let v = V { file };
    if s.version != SCENE_VERSION {
        return Err(v.err(
            "version",
            format!("expected {SCENE_VERSION}, found {}", s.version),
        ));
    }

    // Dimension and box.
    let medium = s.geometry.medium.is_some();
    let dim = match (&s.domain.min, &s.domain.max) {
        (Some(_), Some(_)) if medium => {
            return Err(v.err(
                "domain.min",
                "must be omitted when [geometry.medium] is given: the medium defines the box",
            ));
        }
        (Some(min), Some(max)) => {
            if min.len() != 2 && min.len() != 3 {
                return Err(v.err(
                    "domain.min",
                    format!("expected 2 or 3 components (m), found {}", min.len()),
                ));
            }
            v.finite_vec("domain.min", min, min.len(), "m")?;
            v.finite_vec("domain.max", max, min.len(), "m")?;
            for a in 0..min.len() {
                if max[a] <= min[a] {
                    return Err(v.err(
                        format!("domain.max[{a}]"),
                        format!(
                            "expected a value above domain.min[{a}] = {}, found {}",
                            min[a], max[a]
                        ),
                    ));
                }
            }
            min.len()
        }
        (None, None) if medium => 2,
        (None, None) => {
            return Err(v.err(
                "domain",
                "missing `min` and `max` (m): give the box, or a [geometry.medium] that defines it",
            ));
        }
        (Some(_), None) => {
            return Err(v.err("domain.max", "missing: give both `min` and `max` (m)"));
        }
        (None, Some(_)) => {
            return Err(v.err("domain.min", "missing: give both `min` and `max` (m)"));
        }
    };
    let periodic = match &s.domain.periodic {
        Some(p) if p.len() != dim => {
            return Err(v.err(
                "domain.periodic",
                format!("expected {dim} booleans, one per axis, found {}", p.len()),
            ));
        }
        Some(p) => p.clone(),
        None => vec![false; dim],
    };

    // Resolution.
    v.positive("resolution.dx", s.resolution.dx, "m")?;
    let r = s.resolution.h_over_dx;
    if !(r.is_finite() && (2.0..=8.0).contains(&r)) {
        return Err(v.err(
            "resolution.h_over_dx",
            format!("expected a support radius between 2 and 8 particle spacings (3–5 is useful), found {r}"),
        ));
    }
    v.one_of(
        "resolution.kernel",
        &s.resolution.kernel,
        &["quintic", "wendland_c2", "cubic_spline"],
    )?;
    v.one_of(
        "resolution.viscosity_mean",
        &s.resolution.viscosity_mean,
        &["arithmetic", "harmonic"],
    )?;
    if let (Some(min), Some(max)) = (&s.domain.min, &s.domain.max) {
        for a in 0..dim {
            if periodic[a] && max[a] - min[a] < 2.0 * r * s.resolution.dx {
                return Err(v.err(
                    format!("domain.periodic[{a}]"),
                    format!(
                        "a periodic axis must be at least 2h = {:e} m long, the box is {:e} m",
                        2.0 * r * s.resolution.dx,
                        max[a] - min[a]
                    ),
                ));
            }
        }
    }

    // Fluids.
    if s.fluids.is_empty() {
        return Err(v.err("fluid", "at least one [[fluid]] is required"));
    }
    if s.fluids.len() > 3 {
        return Err(v.err(
            "fluid",
            format!("at most 3 fluids are supported, found {}", s.fluids.len()),
        ));
    }
    for (k, f) in s.fluids.iter().enumerate() {
        let key = |name: &str| format!("fluid[{k}].{name}");
        if f.name.trim().is_empty() {
            return Err(v.err(key("name"), "expected a non-empty name"));
        }
        if s.fluids[..k].iter().any(|g| g.name == f.name) {
            return Err(v.err(key("name"), format!("duplicate fluid name \"{}\"", f.name)));
        }
        v.positive(&key("density"), f.density, "kg/m³")?;
        match (f.viscosity, f.viscosity_ratio) {
            (Some(mu), None) => v.non_negative(&key("viscosity"), mu, "Pa·s")?,
            (None, Some(m)) => {
                if k == 0 {
                    return Err(v.err(
                        key("viscosity_ratio"),
                        "the first fluid is the reference of viscosity ratios: give its `viscosity` (Pa·s)",
                    ));
                }
                v.positive(&key("viscosity_ratio"), m, "dimensionless")?;
            }
            (Some(_), Some(_)) => {
                return Err(v.err(
                    key("viscosity"),
                    "give either `viscosity` (Pa·s) or `viscosity_ratio`, not both",
                ));
            }
            (None, None) => {
                return Err(v.err(
                    key("viscosity"),
                    "missing: give `viscosity` (Pa·s) or `viscosity_ratio`",
                ));
            }
        }
        v.one_of(&key("eos"), &f.eos, &["tait", "linear"])?;
        if !(f.gamma.is_finite() && f.gamma >= 1.0) {
            return Err(v.err(
                key("gamma"),
                format!("expected a Tait exponent ≥ 1, found {}", f.gamma),
            ));
        }
        if let Some(c) = f.sound_speed {
            v.positive(&key("sound_speed"), c, "m/s")?;
        }
        if let Some(pb) = f.background_pressure
            && !pb.is_finite()
        {
            return Err(v.err(
                key("background_pressure"),
                "expected a finite pressure (Pa)",
            ));
        }
    }
    let fluid_index = |name: &str| s.fluids.iter().position(|f| f.name == name);
    let names = || {
        s.fluids
            .iter()
            .map(|f| format!("\"{}\"", f.name))
            .collect::<Vec<_>>()
            .join(", ")
    };

    // Walls.
    let mut faces: Vec<(usize, bool)> = Vec::new();
    for (k, face) in s.geometry.walls.iter().enumerate() {
        let key = format!("geometry.walls[{k}]");
        let Some((axis, side)) = face_axis(face).filter(|(a, _)| *a < dim) else {
            let allowed: Vec<&str> = ["x-", "x+", "y-", "y+", "z-", "z+"][..2 * dim].to_vec();
            return Err(v.err(
                key,
                format!("expected a face among {allowed:?}, found \"{face}\""),
            ));
        };
        if periodic[axis] {
            return Err(v.err(
                key,
                format!("face \"{face}\" is on a periodic axis: a wall there would cut the period"),
            ));
        }
        if faces.contains(&(axis, side)) {
            return Err(v.err(key, format!("face \"{face}\" listed twice")));
        }
        faces.push((axis, side));
    }
    v.one_of(
        "walls.velocity",
        &s.walls.velocity,
        &["zero", "extrapolated"],
    )?;
    for (k, m) in s.walls.moving.iter().enumerate() {
        let key = format!("walls.moving[{k}]");
        let f = face_axis(&m.face);
        if f.is_none() || !faces.contains(&f.unwrap_or((9, false))) {
            return Err(v.err(
                format!("{key}.face"),
                format!("\"{}\" is not one of the walls in geometry.walls", m.face),
            ));
        }
        v.finite_vec(&format!("{key}.velocity"), &m.velocity, dim, "m/s")?;
        if let Some((axis, _)) = f
            && m.velocity[axis] != 0.0
        {
            return Err(v.err(
                format!("{key}.velocity"),
                "a wall may only move tangentially: its normal component must be 0",
            ));
        }
    }

    // Regions.
    for (k, reg) in s.regions.iter().enumerate() {
        let key = |name: &str| format!("region[{k}].{name}");
        if fluid_index(reg.fluid()).is_none() {
            return Err(v.err(
                key("fluid"),
                format!(
                    "unknown fluid \"{}\"; the fluids are {}",
                    reg.fluid(),
                    names()
                ),
            ));
        }
        match reg {
            RegionSpec::Rectangle { min, max, .. } => {
                v.finite_vec(&key("min"), min, dim, "m")?;
                v.finite_vec(&key("max"), max, dim, "m")?;
                if min.iter().zip(max).any(|(a, b)| b <= a) {
                    return Err(v.err(
                        key("max"),
                        "expected every component above the corresponding `min`",
                    ));
                }
            }
            RegionSpec::Circle { center, radius, .. } => {
                v.finite_vec(&key("center"), center, dim, "m")?;
                v.positive(&key("radius"), *radius, "m")?;
            }
            RegionSpec::HalfPlane { point, normal, .. } => {
                v.finite_vec(&key("point"), point, dim, "m")?;
                v.finite_vec(&key("normal"), normal, dim, "dimensionless")?;
                if normal.iter().all(|x| *x == 0.0) {
                    return Err(v.err(key("normal"), "expected a non-zero normal vector"));
                }
            }
        }
    }

    // Interface.
    if s.fluids.len() >= 2 && s.interface.is_none() {
        return Err(v.err(
            "interface",
            "missing: a scene with two fluids needs [interface] with `sigma` (N/m) and `theta_deg`",
        ));
    }
    if let Some(i) = &s.interface {
        if s.fluids.len() < 2 {
            return Err(v.err("interface", "needs at least two fluids"));
        }
        v.positive("interface.sigma", i.sigma, "N/m")?;
        if let Some(k) = i.kappa
            && !(k.is_finite() && k < 1.0)
        {
            return Err(v.err(
                "interface.kappa",
                format!("expected κ = s_nw/s below 1 (κ ≥ 1 makes the fluids miscible), found {k}"),
            ));
        }
        if let Some(c) = i.repulsive_core
            && !(c.is_finite() && c >= 0.0)
        {
            return Err(v.err(
                "interface.repulsive_core",
                format!(
                    "expected a finite, non-negative core strength in units of σ/Λ (0: none), found {c}"
                ),
            ));
        }
        if !(i.theta_deg.is_finite() && (0.0..=180.0).contains(&i.theta_deg)) {
            return Err(v.err(
                "interface.theta_deg",
                format!(
                    "expected a contact angle between 0 and 180 degrees, found {}",
                    i.theta_deg
                ),
            ));
        }
        for (key, name) in [
            ("interface.wetting", &i.wetting),
            ("interface.nonwetting", &i.nonwetting),
        ] {
            if let Some(n) = name
                && fluid_index(n).is_none()
            {
                return Err(v.err(
                    key,
                    format!("unknown fluid \"{n}\"; the fluids are {}", names()),
                ));
            }
        }
        let w = i.wetting.as_deref().unwrap_or(&s.fluids[0].name);
        let nw = i.nonwetting.as_deref().unwrap_or(&s.fluids[1].name);
        if w == nw {
            return Err(v.err(
                "interface.nonwetting",
                format!("the wetting and non-wetting fluids are both \"{w}\""),
            ));
        }
        v.one_of(
            "interface.calibration",
            &i.calibration,
            &["auto", "analytical", "lattice", "measured"],
        )?;
        if s.fluids.len() > 2 {
            return Err(v.err(
                "fluid",
                "an interface between more than two fluids is not supported: give two fluids",
            ));
        }
    }

    // Body force.
    if let Some(g) = &s.body_force {
        v.finite_vec("body_force", g, dim, "m/s²")?;
    }

    // Inflow.
    if let Some(f) = &s.inflow {
        if fluid_index(&f.fluid).is_none() {
            return Err(v.err(
                "inflow.fluid",
                format!("unknown fluid \"{}\"; the fluids are {}", f.fluid, names()),
            ));
        }
        let given: Vec<(&str, f64)> = [
            ("velocity", f.velocity),
            ("rate", f.rate),
            ("pore_velocity", f.pore_velocity),
            ("capillary_number", f.capillary_number),
        ]
        .into_iter()
        .filter_map(|(k, x)| x.map(|x| (k, x)))
        .collect();
        if given.len() != 1 {
            return Err(v.err(
                "inflow",
                format!(
                    "give exactly one of `velocity` (m/s), `rate` (m²/s), `pore_velocity` (m/s), `capillary_number`; found {}",
                    if given.is_empty() { "none".to_string() } else { given.iter().map(|g| g.0).collect::<Vec<_>>().join(", ") }
                ),
            ));
        }
        let (k, x) = given[0];
        v.positive(
            &format!("inflow.{k}"),
            x,
            if k == "capillary_number" {
                "dimensionless"
            } else {
                "SI"
            },
        )?;
        if k == "capillary_number" && s.interface.is_none() {
            return Err(v.err(
                "inflow.capillary_number",
                "needs [interface] with `sigma` to turn Ca into a velocity",
            ));
        }
        if periodic[0] {
            return Err(v.err(
                "inflow",
                "the inlet is on the x- face, which must not be periodic (domain.periodic[0])",
            ));
        }
        v.one_of(
            "inflow.outlet",
            &f.outlet,
            &["auto", "mass_balance", "pressure"],
        )?;
        v.one_of(
            "inflow.profile",
            &f.profile,
            &["uniform", "parabolic", "extrapolated"],
        )?;
        if let Some(p) = f.outlet_pressure
            && !p.is_finite()
        {
            return Err(v.err("inflow.outlet_pressure", "expected a finite pressure (Pa)"));
        }
        if f.outlet_pressure.is_some() && f.outlet == "mass_balance" {
            return Err(v.err(
                "inflow.outlet_pressure",
                "only meaningful with outlet = \"pressure\"",
            ));
        }
    }

    // Sound, time, guards, output.
    let d = s.sound.delta;
    if !(d.is_finite() && d > 0.0 && d < 0.2) {
        return Err(v.err(
            "sound.delta",
            format!("expected a relative density variation in (0, 0.2), found {d}"),
        ));
    }
    if let Some(u) = s.sound.velocity {
        v.positive("sound.velocity", u, "m/s")?;
    }
    if let Some(l) = s.sound.length {
        v.positive("sound.length", l, "m")?;
    }
    v.positive("time.end", s.time.end, "s")?;
    if s.time.max_steps == Some(0) {
        return Err(v.err("time.max_steps", "expected at least 1 step"));
    }
    v.positive("time_step.acoustic", s.time_step.acoustic, "dimensionless")?;
    v.positive("time_step.viscous", s.time_step.viscous, "dimensionless")?;
    v.positive("time_step.force", s.time_step.force, "dimensionless")?;
    if let Some(m) = s.time_step.max {
        v.positive("time_step.max", m, "s")?;
    }
    if let Some(m) = s.time_step.fixed {
        v.positive("time_step.fixed", m, "s")?;
    }
    let a = s.shifting.coefficient;
    if !(a.is_finite() && (0.0..=10.0).contains(&a)) {
        return Err(v.err(
            "shifting.coefficient",
            format!("expected a shifting coefficient A in [0, 10] (dimensionless), found {a}"),
        ));
    }
    v.positive(
        "guards.max_density_deviation",
        s.guards.max_density_deviation,
        "dimensionless",
    )?;
    v.positive("guards.max_mach", s.guards.max_mach, "dimensionless")?;
    v.positive(
        "guards.max_energy_ratio",
        s.guards.max_energy_ratio,
        "dimensionless",
    )?;
    v.positive(
        "guards.max_penetration_over_dx",
        s.guards.max_penetration_over_dx,
        "dimensionless",
    )?;
    if let Some(e) = s.output.every
        && !(e.is_finite() && e > 0.0)
    {
        return Err(v.err(
            "output.every",
            format!("expected a positive time between snapshots (s), found {e}"),
        ));
    }
    for (k, f) in s.output.formats.iter().enumerate() {
        v.one_of(&format!("output.formats[{k}]"), f, &["hdf5", "vtk", "png"])?;
    }
    if s.output.series_every_steps == 0 {
        return Err(v.err(
            "output.series_every_steps",
            "expected at least 1 step between time-series rows",
        ));
    }
    v.positive(
        "output.png_pixel_over_dx",
        s.output.png_pixel_over_dx,
        "dimensionless",
    )?;

    // Drainage.
    if let Some(d) = &s.drainage {
        if s.inflow.is_none() || s.geometry.medium.is_none() || s.interface.is_none() {
            return Err(v.err(
                "drainage",
                "a drainage run needs an [inflow] of the non-wetting fluid, a [geometry.medium] and an [interface]",
            ));
        }
        v.non_negative(
            "drainage.margin",
            d.margin,
            "fraction of the breakthrough time",
        )?;
        v.positive(
            "drainage.max_pore_volumes",
            d.max_pore_volumes,
            "pore volumes",
        )?;
        if let Some(e) = d.analysis_every {
            v.positive("drainage.analysis_every", e, "s")?;
        }
    }

    // Validation checks.
    for (k, c) in s.validation.iter().enumerate() {
        let key = format!("validation[{k}]");
        let times: &[f64] = match c {
            ValidationSpec::Poiseuille {
                times,
                tolerance_transient,
                tolerance_steady,
            } => {
                if !(faces.contains(&(1, false)) && faces.contains(&(1, true))) {
                    return Err(v.err(
                        &key,
                        "poiseuille needs walls at the \"y-\" and \"y+\" faces",
                    ));
                }
                if !periodic[0] || s.body_force.as_ref().is_none_or(|g| g[0] == 0.0) {
                    return Err(v.err(
                        &key,
                        "poiseuille needs a periodic x axis and a body force along x",
                    ));
                }
                v.positive(
                    &format!("{key}.tolerance_transient"),
                    *tolerance_transient,
                    "dimensionless",
                )?;
                v.positive(
                    &format!("{key}.tolerance_steady"),
                    *tolerance_steady,
                    "dimensionless",
                )?;
                times
            }
            ValidationSpec::Couette {
                times,
                tolerance_transient,
                tolerance_steady,
            } => {
                if !(faces.contains(&(1, false)) && faces.contains(&(1, true))) {
                    return Err(v.err(&key, "couette needs walls at the \"y-\" and \"y+\" faces"));
                }
                if !s.walls.moving.iter().any(|m| m.face == "y+") {
                    return Err(v.err(&key, "couette needs the \"y+\" wall in walls.moving"));
                }
                if !periodic[0] {
                    return Err(v.err(&key, "couette needs a periodic x axis"));
                }
                v.positive(
                    &format!("{key}.tolerance_transient"),
                    *tolerance_transient,
                    "dimensionless",
                )?;
                v.positive(
                    &format!("{key}.tolerance_steady"),
                    *tolerance_steady,
                    "dimensionless",
                )?;
                times
            }
            ValidationSpec::Laplace {
                tolerance,
                max_capillary_number,
            } => {
                if s.interface.is_none() {
                    return Err(v.err(&key, "laplace needs an [interface] with the target sigma"));
                }
                if !periodic.iter().all(|p| *p) {
                    return Err(v.err(&key, "laplace needs a box periodic along every axis"));
                }
                v.positive(&format!("{key}.tolerance"), *tolerance, "dimensionless")?;
                v.positive(
                    &format!("{key}.max_capillary_number"),
                    *max_capillary_number,
                    "dimensionless",
                )?;
                &[]
            }
            ValidationSpec::ChannelFlux {
                start,
                sections,
                tolerance_flux,
                tolerance_profile,
                tolerance_count,
            } => {
                if s.inflow.is_none() {
                    return Err(v.err(&key, "channel_flux needs an [inflow]"));
                }
                if !(start.is_finite() && *start >= 0.0 && *start < s.time.end) {
                    return Err(v.err(
                        format!("{key}.start"),
                        format!("expected a time in [0, time.end) s, found {start}"),
                    ));
                }
                if *sections == 0 {
                    return Err(v.err(format!("{key}.sections"), "expected at least one section"));
                }
                v.positive(
                    &format!("{key}.tolerance_flux"),
                    *tolerance_flux,
                    "dimensionless",
                )?;
                v.positive(
                    &format!("{key}.tolerance_profile"),
                    *tolerance_profile,
                    "dimensionless",
                )?;
                v.positive(
                    &format!("{key}.tolerance_count"),
                    *tolerance_count,
                    "dimensionless",
                )?;
                &[]
            }
            ValidationSpec::InjectionFront { times, tolerance } => {
                if s.inflow.is_none() {
                    return Err(v.err(&key, "injection_front needs an [inflow]"));
                }
                v.positive(&format!("{key}.tolerance"), *tolerance, "dimensionless")?;
                times
            }
            ValidationSpec::Permeability {
                start,
                reference,
                tolerance,
            } => {
                if s.inflow.is_none() || s.geometry.medium.is_none() {
                    return Err(v.err(
                        &key,
                        "permeability needs an [inflow] and a [geometry.medium]",
                    ));
                }
                if !(start.is_finite() && *start >= 0.0 && *start < s.time.end) {
                    return Err(v.err(
                        format!("{key}.start"),
                        format!("expected a time in [0, time.end) s, found {start}"),
                    ));
                }
                v.positive(&format!("{key}.reference"), *reference, "m²")?;
                v.positive(&format!("{key}.tolerance"), *tolerance, "dimensionless")?;
                &[]
            }
            ValidationSpec::ContactAngle {
                drop,
                wall,
                tolerance_deg,
            } => {
                if s.interface.is_none() {
                    return Err(v.err(
                        &key,
                        "contact_angle needs an [interface] with the target theta_deg",
                    ));
                }
                if dim != 2 {
                    return Err(v.err(&key, "contact_angle is measured in 2D scenes"));
                }
                if fluid_index(drop).is_none() {
                    return Err(v.err(
                        format!("{key}.drop"),
                        format!("unknown fluid \"{drop}\"; the fluids are {}", names()),
                    ));
                }
                if face_axis(wall) != Some((1, false)) || !faces.contains(&(1, false)) {
                    return Err(v.err(
                        format!("{key}.wall"),
                        "the drops must sit on a wall at the \"y-\" face",
                    ));
                }
                v.positive(&format!("{key}.tolerance_deg"), *tolerance_deg, "degrees")?;
                &[]
            }
        };
        for (j, t) in times.iter().enumerate() {
            if !(t.is_finite() && *t > 0.0 && *t <= s.time.end) {
                return Err(v.err(
                    format!("{key}.times[{j}]"),
                    format!(
                        "expected a time in (0, time.end = {}] s, found {t}",
                        s.time.end
                    ),
                ));
            }
        }
    }

    Ok(if dim == 3 {
        Dimension::Three
    } else {
        Dimension::Two
    })
}
