//! Regime classifier: viscous fingering, capillary fingering, stable displacement or a
//! crossover, from the observables of one pattern (Lenormand, Touboul & Zarcone 1988,
//! "Numerical models and experiments on immiscible displacements in porous media",
//! J. Fluid Mech. 189, 165).
//!
//! A micromodel of a few pores spans barely one decade of scales, so the rule does not
//! rest on the fractal dimension. It uses dimensionless features, all measured within the
//! swept zone so that they mean the same before and at breakthrough:
//!
//! | feature | viscous fingering (DLA) | capillary fingering (IPT) | stable (compact) |
//! |---|---|---|---|
//! | swept saturation `S` | 0.19–0.42 | 0.18–0.63 | 0.96–0.99 |
//! | invaded-zone saturation `Z` | 0.23–0.67 | 0.22–0.97 | 0.97–0.99 |
//! | front width / leading position `w` | 0.25–0.43 | 0.01–0.41 | 0.00–0.05 |
//! | defending-contact fraction `f` | 0.55–0.72 | 0.34–0.58 | 0.04–0.11 |
//! | wall-contact ratio `c` | 0.49–0.77 | 0.74–0.95 | 0.95–1.02 |
//! | trapped fraction `T` | 0.01–0.30 | 0.02–0.55 | 0.00–0.01 |
//! | box-counting `D` (pore-normalised) | 1.42–2.05 | 1.54–2.09 | 1.98–2.00 |
//!
//! (min–max over 30 seeded baselines on each of 15 square lattices of circular grains,
//! 4–8 rows × 8–16 columns, spacing 20–40 cells, throats 3–10 cells: the `confusion`
//! example, recorded in `docs/analysis.md`).
//!
//! `Z` counts the defending fluid the invader has trapped as part of the invaded zone, and
//! `w` is measured on that zone (see [`crate::observables::front`]).
//!
//! **Rule.**
//! 1. *Stable* if `w ≤ stable_width` (0.15) and either `S ≥ stable_saturation` (0.80), or
//!    `S ≥ crossover_saturation` (0.65) and `Z ≥ stable_zone_saturation` (0.82): a flat
//!    front that leaves behind it no defending fluid that could still move. Compact growth
//!    gives `S ≥ 0.96`, `Z ≥ 0.97`, `w ≤ 0.05`; no fingering baseline exceeds `S = 0.63`
//!    or, for DLA, `Z = 0.67`, nor falls below `w = 0.25`; 0.15 and 0.82 sit midway
//!    between DLA and compact growth (IPT spans both gaps and is kept out by `S`).
//!    The second branch is the stable front of a 2D model: on a lattice of grains a flat
//!    front fills the pore bodies of a row together and encloses the wetting fluid of the
//!    throats between them, which has no film or corner to drain through (measured in the
//!    quick phase-diagram sweep on the regular lattice at M = 10: `S` 0.72–0.78 with every
//!    channel invaded, `Z` 0.93–0.96; docs/validation.md).
//! 2. Otherwise *crossover* if `S ≥ crossover_saturation` (0.65): too compact for fingering,
//!    too rough or incomplete for a stable front.
//! 3. Otherwise a fingering score `F = Σ_k weight_k · vote_k`, each vote the feature mapped
//!    linearly from −1 (fully capillary) to +1 (fully viscous) between two thresholds and
//!    clipped ([`FeatureRamp`]). *Viscous fingering* if `F ≥ margin` (1), *capillary
//!    fingering* if `F ≤ −margin`, *crossover* in between. A feature that cannot be
//!    computed (no solid for `c`, too small a pattern for `D`) votes 0.
//!
//! The contact fractions `f` and `c` carry weight 3: they are the only features whose
//! class ranges barely overlap across all the geometries, because they are scale-free by
//! construction (a viscous finger runs along the middle of the pores it crosses, so its
//! boundary is mostly fluid–fluid and it touches the grains less than the pore space does;
//! capillary fingering fills whole pores to the walls once their throat is passed). The
//! other four carry weight 1: each separates the classes on most geometries but not all
//! (IPT in a square 8 × 8 model often breaks through early with low saturation and little
//! trapping; wide-throat media make IPT's front flat). Thresholds sit midway between the
//! classes' 5 % and 95 % quantiles. Measured: every baseline class is recognised in at
//! least 29 of 30 patterns on every geometry (99.8 % DLA, 99.6 % IPT, 100 % compact over
//! 450 each), and no pattern is given the wrong fingering class (the misses are
//! "crossover").

use serde::{Deserialize, Serialize};

use crate::error::{Result, invalid_option};

/// Displacement regime.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Regime {
    /// Viscous fingering: high Ca, low viscosity ratio (DLA-like).
    ViscousFingering,
    /// Capillary fingering: low Ca (invasion-percolation-like, with trapping).
    CapillaryFingering,
    /// Stable displacement: high Ca, high viscosity ratio (compact front).
    Stable,
    /// Between regimes, or not decidable from the features.
    Crossover,
}

impl Regime {
    /// Every regime, in the order of the enum.
    pub const ALL: [Regime; 4] = [
        Regime::ViscousFingering,
        Regime::CapillaryFingering,
        Regime::Stable,
        Regime::Crossover,
    ];

    /// snake_case name, as in the JSON report.
    pub fn as_str(self) -> &'static str {
        match self {
            Regime::ViscousFingering => "viscous_fingering",
            Regime::CapillaryFingering => "capillary_fingering",
            Regime::Stable => "stable",
            Regime::Crossover => "crossover",
        }
    }
}

/// The features the classifier reads (see the module documentation).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RegimeFeatures {
    /// Whether the invader reached the outlet (reported, not used).
    pub breakthrough: bool,
    /// Invading saturation of the swept zone.
    pub swept_saturation: f64,
    /// Invaded-zone saturation of the swept zone: invading cells plus the defending cells
    /// the invader has trapped, over the pore cells (1 − the fraction of the swept zone
    /// still holding defending fluid that can reach the outlet).
    #[serde(default)]
    pub invaded_zone_saturation: f64,
    /// Front width / leading position.
    pub relative_front_width: f64,
    /// Trapped defending area / pore area.
    pub trapped_fraction: f64,
    /// Invading–defending edges / all edges of the invader with another phase.
    pub defending_contact_fraction: Option<f64>,
    /// Invader's wall contact per cell / the pore space's.
    pub wall_contact_ratio: Option<f64>,
    /// Box-counting dimension (pore-normalised).
    pub box_dimension: Option<f64>,
    /// Mean number of fingers across the sections of the swept zone (reported, not used).
    pub mean_fingers: f64,
}

/// A linear vote between the value that means "fully capillary" (−1) and the value that
/// means "fully viscous" (+1), clipped to [−1, 1]. Either may be the larger.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FeatureRamp {
    /// Value giving the vote −1 (capillary fingering).
    pub capillary: f64,
    /// Value giving the vote +1 (viscous fingering).
    pub viscous: f64,
    /// Weight of the vote in the score.
    pub weight: f64,
}

impl FeatureRamp {
    /// The clipped vote for `x`.
    pub fn vote(&self, x: f64) -> f64 {
        (2.0 * (x - self.capillary) / (self.viscous - self.capillary) - 1.0).clamp(-1.0, 1.0)
    }
    fn validate(&self, name: &'static str) -> Result<()> {
        if !(self.capillary.is_finite()
            && self.viscous.is_finite()
            && self.capillary != self.viscous
            && self.weight.is_finite()
            && self.weight >= 0.0)
        {
            return Err(invalid_option(
                name,
                format!("needs two distinct finite thresholds and a weight ≥ 0, got {self:?}"),
            ));
        }
        Ok(())
    }
}

/// Thresholds of the classifier; the defaults are the calibrated values of the module
/// documentation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ClassifierThresholds {
    /// Smallest swept saturation of a stable displacement.
    pub stable_saturation: f64,
    /// Largest relative front width of a stable displacement.
    pub stable_width: f64,
    /// Smallest invaded-zone saturation of a stable displacement whose invader alone is
    /// below `stable_saturation` (with `S ≥ crossover_saturation`).
    pub stable_zone_saturation: f64,
    /// Swept saturation above which a non-stable pattern is a crossover.
    pub crossover_saturation: f64,
    /// Vote of the defending-contact fraction.
    pub defending_contact: FeatureRamp,
    /// Vote of the wall-contact ratio.
    pub wall_contact: FeatureRamp,
    /// Vote of the trapped fraction.
    pub trapped_fraction: FeatureRamp,
    /// Vote of the swept saturation.
    pub saturation: FeatureRamp,
    /// Vote of the box-counting dimension.
    pub box_dimension: FeatureRamp,
    /// Vote of the relative front width.
    pub front_width: FeatureRamp,
    /// |score| needed to call a fingering regime.
    pub margin: f64,
}

impl Default for ClassifierThresholds {
    fn default() -> Self {
        let ramp = |capillary, viscous, weight| FeatureRamp {
            capillary,
            viscous,
            weight,
        };
        Self {
            stable_saturation: 0.80,
            stable_width: 0.15,
            stable_zone_saturation: 0.82,
            crossover_saturation: 0.65,
            defending_contact: ramp(0.50, 0.60, 3.0),
            wall_contact: ramp(0.80, 0.70, 3.0),
            trapped_fraction: ramp(0.18, 0.06, 1.0),
            saturation: ramp(0.42, 0.28, 1.0),
            box_dimension: ramp(1.76, 1.62, 1.0),
            front_width: ramp(0.20, 0.34, 1.0),
            margin: 1.0,
        }
    }
}

impl ClassifierThresholds {
    /// Errors: non-finite or degenerate thresholds, a negative margin.
    pub fn validate(&self) -> Result<()> {
        for (name, v) in [
            ("classifier.stable_saturation", self.stable_saturation),
            ("classifier.stable_width", self.stable_width),
            (
                "classifier.stable_zone_saturation",
                self.stable_zone_saturation,
            ),
            ("classifier.crossover_saturation", self.crossover_saturation),
            ("classifier.margin", self.margin),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(invalid_option(
                    name,
                    format!("must be finite and ≥ 0, got {v}"),
                ));
            }
        }
        self.defending_contact
            .validate("classifier.defending_contact")?;
        self.wall_contact.validate("classifier.wall_contact")?;
        self.trapped_fraction
            .validate("classifier.trapped_fraction")?;
        self.saturation.validate("classifier.saturation")?;
        self.box_dimension.validate("classifier.box_dimension")?;
        self.front_width.validate("classifier.front_width")
    }
}

/// One weighted vote of the fingering score.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Vote {
    /// Feature name.
    pub feature: String,
    /// Feature value (`None`: not computable, vote 0).
    pub value: Option<f64>,
    /// Vote in [−1, 1] (+1 viscous, −1 capillary).
    pub vote: f64,
    /// Weight.
    pub weight: f64,
}

/// The classifier's decision with its reasons.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Classification {
    /// The regime.
    pub regime: Regime,
    /// Which step of the rule decided.
    pub rule: String,
    /// Fingering score (only when step 3 was reached).
    pub score: Option<f64>,
    /// The votes of step 3 (empty otherwise).
    pub votes: Vec<Vote>,
    /// The features.
    pub features: RegimeFeatures,
}

/// Classifies a pattern from its features (rule in the module documentation).
pub fn classify(features: &RegimeFeatures, t: &ClassifierThresholds) -> Classification {
    let s = features.swept_saturation;
    let w = features.relative_front_width;
    let done = |regime, rule: String| Classification {
        regime,
        rule,
        score: None,
        votes: Vec::new(),
        features: features.clone(),
    };
    if s <= 0.0 {
        return done(Regime::Crossover, "nothing is invaded".into());
    }
    let z = features.invaded_zone_saturation;
    if w <= t.stable_width {
        if s >= t.stable_saturation {
            return done(
                Regime::Stable,
                format!(
                    "swept saturation {s:.3} ≥ {} and relative front width {w:.3} ≤ {}",
                    t.stable_saturation, t.stable_width
                ),
            );
        }
        if s >= t.crossover_saturation && z >= t.stable_zone_saturation {
            return done(
                Regime::Stable,
                format!(
                    "swept saturation {s:.3} ≥ {}, invaded-zone saturation {z:.3} ≥ {} \
                     (the rest trapped) and relative front width {w:.3} ≤ {}",
                    t.crossover_saturation, t.stable_zone_saturation, t.stable_width
                ),
            );
        }
    }
    if s >= t.crossover_saturation {
        return done(
            Regime::Crossover,
            format!(
                "swept saturation {s:.3} ≥ {} without a flat front (width {w:.3})",
                t.crossover_saturation
            ),
        );
    }
    let entries = [
        (
            "defending_contact_fraction",
            features.defending_contact_fraction,
            &t.defending_contact,
        ),
        (
            "wall_contact_ratio",
            features.wall_contact_ratio,
            &t.wall_contact,
        ),
        (
            "trapped_fraction",
            Some(features.trapped_fraction),
            &t.trapped_fraction,
        ),
        ("swept_saturation", Some(s), &t.saturation),
        ("box_dimension", features.box_dimension, &t.box_dimension),
        ("relative_front_width", Some(w), &t.front_width),
    ];
    let votes: Vec<Vote> = entries
        .iter()
        .map(|(name, value, ramp)| Vote {
            feature: (*name).to_string(),
            value: *value,
            vote: value
                .filter(|v| v.is_finite())
                .map_or(0.0, |v| ramp.vote(v)),
            weight: ramp.weight,
        })
        .collect();
    let score: f64 = votes.iter().map(|v| v.vote * v.weight).sum();
    let (regime, rule) = if score >= t.margin {
        (
            Regime::ViscousFingering,
            format!("fingering score {score:.2} ≥ {}", t.margin),
        )
    } else if score <= -t.margin {
        (
            Regime::CapillaryFingering,
            format!("fingering score {score:.2} ≤ −{}", t.margin),
        )
    } else {
        (
            Regime::Crossover,
            format!("fingering score {score:.2} within ±{}", t.margin),
        )
    };
    Classification {
        regime,
        rule,
        score: Some(score),
        votes,
        features: features.clone(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn f(s: f64, w: f64, t: f64, dc: f64, wc: f64, d: f64) -> RegimeFeatures {
        RegimeFeatures {
            breakthrough: true,
            swept_saturation: s,
            invaded_zone_saturation: (s + t).min(1.0),
            relative_front_width: w,
            trapped_fraction: t,
            defending_contact_fraction: Some(dc),
            wall_contact_ratio: Some(wc),
            box_dimension: Some(d),
            mean_fingers: 1.0,
        }
    }

    #[test]
    fn each_step_of_the_rule() {
        let t = ClassifierThresholds::default();
        // (S, w, T, f, c, D) → regime. Rows 4–6: a flat 2D front with the throats between
        // the grains of each row trapped (S = 0.75, Z = S + T = 0.95) is stable by the
        // second branch; the same Z reached by an invader below the crossover saturation
        // (heavy trapping, as in IPT) is not, nor is the same pattern with a rough front.
        for (x, want) in [
            (f(0.97, 0.03, 0.0, 0.07, 1.0, 2.0), Regime::Stable),
            (f(0.9, 0.2, 0.0, 0.07, 1.0, 2.0), Regime::Crossover),
            (f(0.7, 0.05, 0.0, 0.07, 1.0, 2.0), Regime::Crossover),
            (f(0.75, 0.12, 0.2, 0.35, 0.8, 1.9), Regime::Stable),
            (
                f(0.6, 0.05, 0.35, 0.45, 0.85, 1.8),
                Regime::CapillaryFingering,
            ),
            (f(0.75, 0.2, 0.2, 0.35, 0.8, 1.9), Regime::Crossover),
        ] {
            assert_eq!(classify(&x, &t).regime, want, "{x:?}");
        }
        let pockets = classify(&f(0.75, 0.12, 0.2, 0.35, 0.8, 1.9), &t);
        assert!(
            pockets.rule.contains("invaded-zone saturation 0.950"),
            "{}",
            pockets.rule
        );
        let vf = classify(&f(0.25, 0.36, 0.05, 0.63, 0.65, 1.55), &t);
        assert_eq!(vf.regime, Regime::ViscousFingering);
        assert_eq!(vf.score, Some(10.0));
        let cf = classify(&f(0.48, 0.15, 0.3, 0.42, 0.84, 1.78), &t);
        assert_eq!(cf.regime, Regime::CapillaryFingering);
        assert_eq!(cf.score, Some(-10.0));
        // Contradicting evidence: crossover.
        let x = classify(&f(0.35, 0.27, 0.12, 0.55, 0.75, 1.69), &t);
        assert_eq!(x.regime, Regime::Crossover);
        assert!(x.score.unwrap().abs() < 1.0);
        // Missing features vote 0.
        let mut g = f(0.25, 0.36, 0.05, 0.63, 0.65, 1.55);
        g.wall_contact_ratio = None;
        g.box_dimension = None;
        let c = classify(&g, &t);
        assert_eq!(c.score, Some(6.0));
        assert_eq!(
            classify(&f(0.0, 0.0, 0.0, 0.0, 0.0, 0.0), &t).regime,
            Regime::Crossover
        );
    }

    #[test]
    fn bad_thresholds_are_rejected() {
        let mut t = ClassifierThresholds::default();
        t.saturation.viscous = t.saturation.capillary;
        assert!(t.validate().is_err());
        let t = ClassifierThresholds {
            margin: f64::NAN,
            ..Default::default()
        };
        assert!(t.validate().is_err());
        assert!(ClassifierThresholds::default().validate().is_ok());
    }
}
