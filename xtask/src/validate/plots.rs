//! Figures and report of the phase-diagram sweep.
//!
//! Reference regions: an approximate schematic of the Lenormand, Touboul & Zarcone (1988)
//! diagram for their 100-pore networks — capillary fingering below log Ca = −4.5, viscous
//! fingering above it for log M ≤ −1, stable displacement above it for log M ≥ 1, crossover
//! between. The boundaries involving capillarity scale with the number of pores N along the
//! flow (the viscous pressure drop across the domain grows like Ca·N against a capillary
//! threshold that does not: Lenormand et al. 1988, §5), so the Ca boundary is drawn shifted
//! by log10(100/N) for the simulated domain; the report says so.

use super::baselines::{Ensemble, spread};
use super::{PointResult, Tier};
use anyhow::{Context, Result};
use pfsph_analysis::observables::{BREAKUP_PARTICLE_CAPILLARY, BREAKUP_PARTICLE_WEBER};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// Capillary-fingering boundary of the reference (log10 Ca) for 100-pore networks.
const REF_CF_LOG_CA: f64 = -4.5;
/// Viscous-fingering boundary of the reference (log10 M).
const REF_VF_LOG_M: f64 = -1.0;
/// Stable-displacement boundary of the reference (log10 M).
const REF_SD_LOG_M: f64 = 1.0;
/// Pores along the flow of the reference networks.
const REF_PORES: f64 = 100.0;

/// The shift log10(N_ref/N) of the Ca boundary for the template's domain (N = columns).
pub fn reference_shift(template: &toml::Table) -> Result<f64> {
    let cols = template
        .get("geometry")
        .and_then(|g| g.get("medium"))
        .and_then(|m| m.get("cols"))
        .and_then(|c| c.as_integer())
        .context("template lacks geometry.medium.cols")? as f64;
    Ok((REF_PORES / cols).log10())
}

/// The reference regime at (log M, log Ca) for a domain with the given shift.
pub fn reference_regime(log_m: f64, log_ca: f64, shift: f64) -> &'static str {
    if log_ca < REF_CF_LOG_CA + shift {
        "capillary_fingering"
    } else if log_m <= REF_VF_LOG_M {
        "viscous_fingering"
    } else if log_m >= REF_SD_LOG_M {
        "stable"
    } else {
        "crossover"
    }
}

fn colour(regime: &str) -> RGBColor {
    match regime {
        "viscous_fingering" => RGBColor(214, 39, 40),
        "capillary_fingering" => RGBColor(31, 119, 180),
        "stable" => RGBColor(44, 160, 44),
        "crossover" => RGBColor(148, 103, 189),
        _ => RGBColor(60, 60, 60),
    }
}

fn light(c: RGBColor) -> RGBColor {
    RGBColor(
        ((c.0 as u16 + 3 * 255) / 4) as u8,
        ((c.1 as u16 + 3 * 255) / 4) as u8,
        ((c.2 as u16 + 3 * 255) / 4) as u8,
    )
}

fn fonts() {
    // Embedded DejaVu: no fontconfig or freetype needed. Registering twice is harmless.
    let _ =
        plotters::style::register_font("sans-serif", FontStyle::Normal, dejavu::sans::regular());
    let _ = plotters::style::register_font("sans-serif", FontStyle::Bold, dejavu::sans::bold());
}

fn draw_diagram<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    results: &[PointResult],
    tier: &Tier,
    shift: f64,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(|e| anyhow::anyhow!("{e:?}"))?;
    let (m0, m1) = (
        tier.log_m.iter().copied().fold(f64::INFINITY, f64::min) - 0.75,
        tier.log_m.iter().copied().fold(f64::NEG_INFINITY, f64::max) + 0.75,
    );
    let (c0, c1) = (
        tier.log_ca
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min)
            .min(REF_CF_LOG_CA + shift)
            - 0.75,
        tier.log_ca
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max)
            + 0.75,
    );
    let mut chart = ChartBuilder::on(&root)
        .caption(
            format!("pfsph drainage phase diagram ({} tier)", tier.name),
            ("sans-serif", 24),
        )
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(60)
        .build_cartesian_2d(m0..m1, c0..c1)
        .map_err(|e| anyhow::anyhow!("{e:?}"))?;
    // Reference regions as a shaded raster.
    let n = 120;
    for i in 0..n {
        for j in 0..n {
            let (a, b) = (
                m0 + (m1 - m0) * i as f64 / n as f64,
                m0 + (m1 - m0) * (i + 1) as f64 / n as f64,
            );
            let (c, d) = (
                c0 + (c1 - c0) * j as f64 / n as f64,
                c0 + (c1 - c0) * (j + 1) as f64 / n as f64,
            );
            let r = reference_regime(0.5 * (a + b), 0.5 * (c + d), shift);
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(a, c), (b, d)],
                    light(colour(r)).filled(),
                )))
                .map_err(|e| anyhow::anyhow!("{e:?}"))?;
        }
    }
    chart
        .configure_mesh()
        .x_desc("log10 M  (μ invading / μ resident)")
        .y_desc("log10 Ca  (μ_n v / σ)")
        .label_style(("sans-serif", 16))
        .draw()
        .map_err(|e| anyhow::anyhow!("{e:?}"))?;
    for regime in [
        "viscous_fingering",
        "capillary_fingering",
        "stable",
        "crossover",
        "none",
    ] {
        let pts: Vec<(f64, f64)> = results
            .iter()
            .filter(|r| r.regime == regime)
            .map(diagram_position)
            .collect();
        if pts.is_empty() {
            continue;
        }
        let c = colour(regime);
        chart
            .draw_series(pts.iter().map(|&(x, y)| Circle::new((x, y), 9, c.filled())))
            .map_err(|e| anyhow::anyhow!("{e:?}"))?
            .label(regime.replace('_', " "))
            .legend(move |(x, y)| Circle::new((x, y), 6, c.filled()));
    }
    // A ring around every point whose particle Weber or capillary number is above its breakup
    // threshold: its regime is partly that of droplets below Δx (the report's "Resolution of
    // the interface").
    let torn = unresolved_points(results);
    if !torn.is_empty() {
        chart
            .draw_series(
                torn.iter()
                    .map(|&(x, y)| Circle::new((x, y), 13, BLACK.stroke_width(3))),
            )
            .map_err(|e| anyhow::anyhow!("{e:?}"))?
            .label(format!(
                "not resolved (We_Δx > {BREAKUP_PARTICLE_WEBER} or Ca_Δx > {BREAKUP_PARTICLE_CAPILLARY})"
            ))
            .legend(|(x, y)| Circle::new((x, y), 7, BLACK.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 15))
        .position(SeriesLabelPosition::LowerRight)
        .draw()
        .map_err(|e| anyhow::anyhow!("{e:?}"))?;
    root.present().map_err(|e| anyhow::anyhow!("{e:?}"))?;
    Ok(())
}

/// Where a point sits on the diagram: log M and the measured log Ca (the requested one when
/// the run measured none).
fn diagram_position(r: &PointResult) -> (f64, f64) {
    (
        r.log_m,
        if r.log_ca_measured.is_finite() {
            r.log_ca_measured
        } else {
            r.log_ca
        },
    )
}

/// Whether a point is above a breakup threshold, inertial (`weber_particle >
/// BREAKUP_PARTICLE_WEBER`) or viscous (`capillary_particle > BREAKUP_PARTICLE_CAPILLARY`;
/// a summary without the number, NaN, is not): the one test behind the diagram's rings and
/// the report's "Resolution of the interface".
fn torn_below_dx(r: &PointResult) -> bool {
    r.weber_particle > BREAKUP_PARTICLE_WEBER || r.capillary_particle > BREAKUP_PARTICLE_CAPILLARY
}

/// The diagram positions of the points [`torn_below_dx`].
fn unresolved_points(results: &[PointResult]) -> Vec<(f64, f64)> {
    results
        .iter()
        .filter(|r| torn_below_dx(r))
        .map(diagram_position)
        .collect()
}

/// Render into an RGB buffer and save it as PNG (plotters' own PNG encoder would pull in its
/// `image` feature; the workspace's png-only `image` does the encoding).
fn save_png(
    path: &Path,
    (w, h): (u32, u32),
    draw: impl FnOnce(DrawingArea<BitMapBackend<'_>, Shift>) -> Result<()>,
) -> Result<()> {
    let mut buf = vec![255u8; (w * h * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
        draw(root)?;
    }
    let img = image::RgbImage::from_raw(w, h, buf).context("image buffer")?;
    img.save(path)
        .with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}

/// `phase_diagram.png`.
pub fn phase_diagram(path: &Path, results: &[PointResult], tier: &Tier, shift: f64) -> Result<()> {
    fonts();
    save_png(path, (900, 720), |root| {
        draw_diagram(root, results, tier, shift)
    })
}

/// `phase_diagram.svg`.
pub fn phase_diagram_svg(
    path: &Path,
    results: &[PointResult],
    tier: &Tier,
    shift: f64,
) -> Result<()> {
    fonts();
    let root = SVGBackend::new(path, (900, 720)).into_drawing_area();
    draw_diagram(root, results, tier, shift)
}

/// `saturation_profiles.png`: the invading saturation along the flow at breakthrough.
pub fn saturation_profiles(path: &Path, results: &[PointResult]) -> Result<()> {
    fonts();
    save_png(path, (900, 600), |root| draw_profiles(root, results))
}

fn draw_profiles(
    root: DrawingArea<BitMapBackend<'_>, Shift>,
    results: &[PointResult],
) -> Result<()> {
    root.fill(&WHITE).map_err(|e| anyhow::anyhow!("{e:?}"))?;
    let xmax = results
        .iter()
        .flat_map(|r| r.profile.iter().map(|p| p.0))
        .fold(1e-12, f64::max);
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Invading saturation along the flow at breakthrough",
            ("sans-serif", 22),
        )
        .margin(16)
        .x_label_area_size(44)
        .y_label_area_size(56)
        .build_cartesian_2d(0.0..xmax * 1e3, 0.0..1.0)
        .map_err(|e| anyhow::anyhow!("{e:?}"))?;
    chart
        .configure_mesh()
        .x_desc("distance from the inlet edge of the medium (mm)")
        .y_desc("saturation")
        .label_style(("sans-serif", 15))
        .draw()
        .map_err(|e| anyhow::anyhow!("{e:?}"))?;
    for r in results.iter().filter(|r| !r.profile.is_empty()) {
        let c = colour(&r.regime);
        chart
            .draw_series(LineSeries::new(
                r.profile.iter().map(|&(x, y)| (x * 1e3, y)),
                c.stroke_width(2),
            ))
            .map_err(|e| anyhow::anyhow!("{e:?}"))?
            .label(format!("log M {:+.1}, log Ca {:+.1}", r.log_m, r.log_ca))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 12))
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(|e| anyhow::anyhow!("{e:?}"))?;
    root.present().map_err(|e| anyhow::anyhow!("{e:?}"))?;
    Ok(())
}

/// `patterns.png`: each point's final pattern on the diagram's grid (columns: log M
/// increasing; rows: log Ca decreasing downwards), with a frame in the regime's colour.
pub fn patterns(path: &Path, results: &[PointResult], tier: &Tier) -> Result<()> {
    let (cw, ch) = (240u32, 160u32);
    let pad = 8u32;
    let nc = tier.log_m.len() as u32;
    let nr = tier.log_ca.len() as u32;
    let mut img = image::RgbImage::from_pixel(
        nc * (cw + pad) + pad,
        nr * (ch + pad) + pad,
        image::Rgb([255, 255, 255]),
    );
    for r in results {
        let (Some(i), Some(j)) = (
            tier.log_m.iter().position(|&m| (m - r.log_m).abs() < 1e-9),
            tier.log_ca
                .iter()
                .position(|&c| (c - r.log_ca).abs() < 1e-9),
        ) else {
            continue;
        };
        let (x0, y0) = (
            pad + i as u32 * (cw + pad),
            pad + (nr - 1 - j as u32) * (ch + pad),
        );
        let frame = colour(&r.regime);
        for x in x0.saturating_sub(3)..(x0 + cw + 3).min(img.width()) {
            for y in y0.saturating_sub(3)..(y0 + ch + 3).min(img.height()) {
                img.put_pixel(x, y, image::Rgb([frame.0, frame.1, frame.2]));
            }
        }
        if let Some(p) = &r.pattern
            && let Ok(pat) = image::open(p)
        {
            let thumb = image::imageops::resize(
                &pat.to_rgb8(),
                cw,
                ch,
                image::imageops::FilterType::Nearest,
            );
            image::imageops::replace(&mut img, &thumb, x0 as i64, y0 as i64);
        }
    }
    img.save(path)
        .with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}

/// The report's "Trends": each side of M = 1 point by point, then S_bt against Ca for each
/// row of M that has points (a row `--only` left empty is not listed).
fn trends_section(results: &[PointResult], tier: &Tier) -> String {
    let mut s = String::new();
    s.push_str("## Trends\n\n");
    for (label, sel) in [
        ("low-viscosity invader (log M < 0)", -1.0f64),
        ("high-viscosity invader (log M > 0)", 1.0f64),
    ] {
        let mut pts: Vec<&PointResult> = results
            .iter()
            .filter(|r| r.log_m.signum() == sel.signum() && r.log_m != 0.0)
            .collect();
        pts.sort_by(|a, b| {
            a.log_m
                .total_cmp(&b.log_m)
                .then(a.log_ca.total_cmp(&b.log_ca))
        });
        s.push_str(&format!("- {label}: "));
        if pts.is_empty() {
            s.push_str("no point of this sweep\n");
            continue;
        }
        let line: Vec<String> = pts
            .iter()
            .map(|r| {
                format!(
                    "(log M {:+.1}, log Ca {:+.1}) {}, S_bt {:.2}",
                    r.log_m, r.log_ca, r.regime, r.saturation_breakthrough
                )
            })
            .collect();
        s.push_str(&line.join("; "));
        s.push('\n');
    }
    s.push_str("\nBreakthrough saturation against Ca at fixed M (micromodel experiments, Zhang et al. 2011: it rises with Ca for M ≥ 1 and falls into viscous fingering for M ≪ 1):\n\n");
    for &m in &tier.log_m {
        let mut pts: Vec<&PointResult> = results
            .iter()
            .filter(|r| (r.log_m - m).abs() < 1e-9)
            .collect();
        pts.sort_by(|a, b| a.log_ca.total_cmp(&b.log_ca));
        if pts.is_empty() {
            // A row of the tier that `--only` or `--log-m` left out.
            continue;
        }
        let line: Vec<String> = pts
            .iter()
            .map(|r| format!("{:.3}", r.saturation_breakthrough))
            .collect();
        s.push_str(&format!(
            "- log M {m:+.1}: S_bt = {} for log Ca = {}\n",
            line.join(", "),
            pts.iter()
                .map(|r| format!("{:+.1}", r.log_ca))
                .collect::<Vec<_>>()
                .join(", ")
        ));
    }
    s
}

/// A grid axis: the values of `grid` and `values`, sorted, those within 1e-9 of each other
/// once.
pub fn axis_union(grid: &[f64], values: impl IntoIterator<Item = f64>) -> Vec<f64> {
    let mut v: Vec<f64> = grid.iter().copied().chain(values).collect();
    v.sort_by(f64::total_cmp);
    v.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    v
}

/// The short name of a regime in [`grid_section`]'s cells.
fn regime_abbreviation(regime: &str) -> &str {
    match regime {
        "viscous_fingering" => "VF",
        "capillary_fingering" => "CF",
        "stable" => "SD",
        "crossover" => "X",
        other => other,
    }
}

/// The report's "The diagram as a grid": one Markdown table with a row per log M (the highest
/// first, as on the diagram) and a column per log Ca, each cell the point's regime and S_bt,
/// ✓ where the regime is the reference schematic's ([`reference_regime`] with `shift`),
/// `*` where the point is not resolved ([`torn_below_dx`], ringed on the diagram) and – where
/// the table has no point. The axes are `log_m` and `log_ca` (the tier's grid, with any
/// other values the points hold). The README's summary grids are this table of the recorded
/// sweeps, checked by a test (`doc_grids_are_the_recorded_tables`).
pub fn grid_section(results: &[PointResult], log_m: &[f64], log_ca: &[f64], shift: f64) -> String {
    let rows = axis_union(log_m, results.iter().map(|r| r.log_m));
    let cols = axis_union(log_ca, results.iter().map(|r| r.log_ca));
    let mut s = String::from("| log M ↓, log Ca → |");
    for c in &cols {
        s.push_str(&format!(" {c:+.1} |"));
    }
    s.push_str("\n|---|");
    s.push_str(&"---|".repeat(cols.len()));
    s.push('\n');
    for m in rows.iter().rev() {
        s.push_str(&format!("| {m:+.1} |"));
        for c in &cols {
            let point = results
                .iter()
                .find(|r| (r.log_m - m).abs() < 1e-9 && (r.log_ca - c).abs() < 1e-9);
            match point {
                None => s.push_str(" – |"),
                Some(r) => {
                    s.push_str(&format!(
                        " {} {:.3}{}{} |",
                        regime_abbreviation(&r.regime),
                        r.saturation_breakthrough,
                        if reference_regime(r.log_m, r.log_ca, shift) == r.regime {
                            " ✓"
                        } else {
                            ""
                        },
                        if torn_below_dx(r) { " *" } else { "" }
                    ));
                }
            }
        }
        s.push('\n');
    }
    s
}

/// `report.md`: agreement with the references and what is not reproduced.
pub fn report(
    results: &[PointResult],
    tier: &Tier,
    shift: f64,
    seconds: Option<f64>,
    template: &str,
    ensembles: &[Ensemble],
) -> String {
    let mut s = String::new();
    s.push_str(&format!(
        "# Drainage phase diagram ({} tier)\n\n",
        tier.name
    ));
    s.push_str(&format!(
        "Template {template}; {} points; {}, raised where needed so that both fluids have an Ohnesorge number μ/√(ρσh) ≥ {} (the Re column gives what each point ran at); {}a point the density guard stopped is rerun, up to {} time(s): {} (Ca and M kept; the μ × column gives the viscosity factor and the shifting coefficient A of the run reported); {}, {:.0} s of run time summed over the points reported (failed attempts not counted).\n\n",
        results.len(),
        if tier.fixed_fluids {
            format!(
                "the same fluids at every rate of a row of M (`--fixed-fluids`, as in an experiment): viscosities chosen for Re = {} on the narrowest throat at the sweep's highest Ca (log Ca = {:+.1}), so Re falls in proportion to Ca at the lower rates",
                tier.reynolds,
                tier.log_ca.iter().copied().fold(f64::NEG_INFINITY, f64::max)
            )
        } else {
            format!(
                "viscosities chosen for Re = {} on the narrowest throat",
                tier.reynolds
            )
        },
        tier.ohnesorge_min,
        if tier.shifting > 0.0 {
            format!(
                "every point runs with particle shifting during the run (A = {}); ",
                tier.shifting
            )
        } else {
            String::new()
        },
        tier.retries,
        if tier.shifting > 0.0 {
            "with both viscosities doubled each time".to_string()
        } else {
            format!(
                "first at the same viscosities with particle shifting during the run (A = {}), then with both viscosities doubled",
                super::RETRY_SHIFTING
            )
        },
        match seconds {
            Some(t) => format!(
                "sweep wall time {t:.0} s in this invocation (a point already done is skipped, not rerun)"
            ),
            None => "merged from the sweeps' tables listed under Sources, nothing rerun (the settings above are the tier's as it runs now; each point's own Re, viscosity factor and shifting coefficient are in its row)".to_string(),
        },
        results
            .iter()
            .map(|r| r.wall_seconds)
            .filter(|w| w.is_finite())
            .sum::<f64>()
    ));
    s.push_str("| log M | log Ca | log Ca measured | regime | reference | S_bt | D (box) | trapped | fingers | Re | μ × (A) | steps | wall (s) | status |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    let mut agree = 0;
    for r in results {
        let reference = reference_regime(r.log_m, r.log_ca, shift);
        if reference == r.regime {
            agree += 1;
        }
        s.push_str(&format!(
            "| {:+.1} | {:+.1} | {:+.2} | {} | {} | {:.3} | {:.3} | {:.3} | {} | {:.2} | {}{}{} | {} | {:.0} | {} |\n",
            r.log_m,
            r.log_ca,
            r.log_ca_measured,
            r.regime,
            reference,
            r.saturation_breakthrough,
            r.fractal_dimension,
            r.trapped_fraction,
            r.fingers,
            r.reynolds,
            r.viscosity_factor,
            if r.shifting > 0.0 {
                format!(" (A {})", r.shifting)
            } else {
                String::new()
            },
            if r.attempts > 1 { " (retry)" } else { "" },
            r.steps,
            r.wall_seconds,
            r.status
        ));
    }
    s.push_str(&format!(
        "\n{agree} of {} points fall in the regime of the reference schematic (Lenormand et al. 1988, capillary boundary shifted by log10(100/N) = {shift:+.2} for N pores along the flow).\n\n",
        results.len()
    ));
    s.push_str("## The diagram as a grid\n\nRegime and S_bt at breakthrough, log M down (the highest first), log Ca across: VF viscous fingering, CF capillary fingering, SD stable displacement, X crossover; ✓ the reference schematic's regime, * not resolved (ringed on the diagram), – no point.\n\n");
    s.push_str(&grid_section(results, &tier.log_m, &tier.log_ca, shift));
    s.push('\n');
    // Trends of the paper.
    s.push_str(&trends_section(results, tier));
    // Why the low-viscosity invader's saturation falls with the rate here: the films.
    let mut vf: Vec<&PointResult> = results
        .iter()
        .filter(|r| r.regime == "viscous_fingering" && r.log_m < 0.0)
        .collect();
    if !vf.is_empty() {
        vf.sort_by(|a, b| {
            a.log_m
                .total_cmp(&b.log_m)
                .then(a.log_ca.total_cmp(&b.log_ca))
        });
        s.push_str("\nWetting films (why viscous fingering does not become compact at high rate on this domain): a finger leaves a film of the resident fluid on the posts whose thickness grows with the resident fluid's capillary number Ca_w = Ca/M, t/r = 1.34 Ca_w^(2/3)/(1 + 3.35 Ca_w^(2/3)) (Aussillous & Quéré 2000; r the throat half-width), so a finger fills 1 − t/r of its channel. Where every channel already carries a finger, the breakthrough saturation falls with the rate as the films thicken; in a micromodel of many channels a faster invader also opens more of them, which can outweigh the films (the measured fill is the invading fraction of the pore space within half a pore size of the invader at breakthrough, `films` in each point's summary; the reach is the share of the pore space within that distance of it, and S_bt = reach × fill: a faster invader can reach more of the pore space and still hold less of it; docs/validation.md):\n\n");
        for r in vf {
            let ca_w = r.ca_measured / r.m;
            s.push_str(&format!(
                "- log M {:+.1}, log Ca {:+.1}: Ca_w = {ca_w:.3}, fill measured {:.3}, film law {:.2}, reach {:.3}, S_bt {:.3}\n",
                r.log_m,
                r.log_ca,
                r.film_fill,
                pfsph_analysis::observables::film_law_fill(ca_w),
                r.film_reach,
                r.saturation_breakthrough
            ));
        }
    }
    s.push_str(&resolution_section(results));
    s.push_str(&fractal_section(results, ensembles));
    s
}

/// Which points can be torn into droplets below the particle spacing: those whose particle
/// Weber number exceeds [`BREAKUP_PARTICLE_WEBER`] or whose particle capillary number exceeds
/// [`BREAKUP_PARTICLE_CAPILLARY`], with the share of their invader measured in one- and
/// two-particle fragments, and the largest share among the others.
fn resolution_section(results: &[PointResult]) -> String {
    let mut s = format!(
        "\n## Resolution of the interface\n\nTwo numbers compare the stresses of the flow with the capillary pressure σ/Δx of a droplet one particle across. The particle Weber number We_Δx = ρ v² Δx/σ takes the dynamic pressure: a droplet resists inertial breakup up to a critical Weber number of order 1 to 10 (Hinze 1955). The particle capillary number Ca_Δx = μ_max v Δx/(σ w) takes the viscous stress of the flow through the narrowest throat w: a sheared drop breaks above a critical capillary number of order 1 (Grace 1982). Above We_Δx = {BREAKUP_PARTICLE_WEBER} or Ca_Δx = {BREAKUP_PARTICLE_CAPILLARY}, the low ends, the flow can tear droplets smaller than Δx off the invader, which the pair forces do not hold together; such a point is not resolved at this Δx, and its pattern and regime are partly those of a spray of particles. `fragments` in each point's summary measures it: the share of the invader at breakthrough in detached fragments of one or two raster cells of Δx (docs/validation.md, \"The experiment's protocol\" and the full micromodel's M = 0.1 row).\n\n"
    );
    if results.iter().all(|r| !r.weber_particle.is_finite()) {
        s.push_str("(not measured: summaries written before the Weber numbers were)\n");
        return s;
    }
    let (torn, resolved): (Vec<&PointResult>, Vec<&PointResult>) = results
        .iter()
        .filter(|r| r.weber_particle.is_finite())
        .partition(|r| torn_below_dx(r));
    for r in &torn {
        s.push_str(&format!(
            "- log M {:+.1}, log Ca {:+.1} ({}): We_Δx {:.3}, Ca_Δx {}, {:.3} of the invader in one- or two-particle fragments: not resolved at this Δx\n",
            r.log_m,
            r.log_ca,
            r.regime,
            r.weber_particle,
            capillary_cell(r.capillary_particle),
            r.unresolved_fraction
        ));
    }
    match resolved
        .iter()
        .max_by(|a, b| a.unresolved_fraction.total_cmp(&b.unresolved_fraction))
    {
        Some(w) => s.push_str(&format!(
            "{}t We_Δx ≤ {BREAKUP_PARTICLE_WEBER} and Ca_Δx ≤ {BREAKUP_PARTICLE_CAPILLARY} ({} points) the largest share in such fragments is {:.3} (log M {:+.1}, log Ca {:+.1}, We_Δx {:.3}, Ca_Δx {}).\n",
            if torn.is_empty() { "Every point is resolved: a" } else { "\nA" },
            resolved.len(),
            w.unresolved_fraction,
            w.log_m,
            w.log_ca,
            w.weber_particle,
            capillary_cell(w.capillary_particle)
        )),
        None => s.push_str(&format!(
            "\nNo point is at We_Δx ≤ {BREAKUP_PARTICLE_WEBER} and Ca_Δx ≤ {BREAKUP_PARTICLE_CAPILLARY}.\n"
        )),
    }
    s
}

/// A particle capillary number for the report: "not measured" in summaries written before
/// it was.
fn capillary_cell(ca: f64) -> String {
    if ca.is_finite() {
        format!("{ca:.3}")
    } else {
        "not measured".to_string()
    }
}

/// The points' fractal dimensions against the statistical models grown on the same pore
/// space (`baselines.rs`): per regime, the model's median and quartiles over its seeds and
/// the points' median and range, and how many points fall within the model's quartiles.
fn fractal_section(results: &[PointResult], ensembles: &[Ensemble]) -> String {
    let mut s = String::from("\n## Fractal dimensions against the statistical models\n\n");
    if ensembles.is_empty() {
        s.push_str("(no baseline patterns)\n");
        return s;
    }
    let seeds = ensembles
        .iter()
        .map(|e| e.patterns.len())
        .max()
        .unwrap_or(0);
    s.push_str(&format!("Each model grown by `pfsph baseline` on this sweep's micromodel (seeds 1–{seeds}, `baselines.csv`) and analysed as a run is at breakthrough: box counting over the porous region, normalised by the pore space, boxes from the pore size to a quarter of the longer side. On a domain of a few pores that is one or two octaves of box size, so a model's dimension scatters from seed to seed and need not be its large-domain value; each regime's points are compared with its model on the same pore space and estimator.\n\n"));
    s.push_str("| regime | model | D, large domains | D of the model here: median (quartiles) | model patterns in that regime | D of the points: median (range) | points | points within the model's quartiles |\n|---|---|---|---|---|---|---|---|\n");
    // "median (a–b)", or a dash where nothing was measured.
    let cell = |v: Option<(f64, f64, f64)>| {
        v.map_or("—".to_string(), |(m, a, b)| {
            format!("{m:.3} ({a:.3}–{b:.3})")
        })
    };
    for e in ensembles {
        let model = spread(&e.dimensions());
        let points: Vec<f64> = results
            .iter()
            .filter(|r| r.regime == e.model.regime)
            .map(|r| r.fractal_dimension)
            .collect();
        let measured = spread(&points);
        let within = model.map_or(0, |m| {
            points.iter().filter(|d| **d >= m.q1 && **d <= m.q3).count()
        });
        s.push_str(&format!(
            "| {} | {} | {:.2} | {} | {} of {} | {} | {} | {} |\n",
            e.model.regime,
            e.model.label,
            e.model.asymptotic,
            cell(model.map(|m| (m.median, m.q1, m.q3))),
            e.own_regime(),
            e.patterns.len(),
            cell(measured.map(|p| (p.median, p.min, p.max))),
            measured.map_or(0, |p| p.n),
            within
        ));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::validate::baselines::{MODELS, Pattern};

    /// The grid puts the highest M on top and every Ca of the axes in a column, marks the
    /// schematic's regime and the unresolved points, and leaves – where there is no point.
    #[test]
    fn the_grid_has_a_cell_per_point_and_marks_the_schematic() {
        let point = |lm: f64, lc: f64, regime: &str, s: f64| PointResult {
            log_m: lm,
            log_ca: lc,
            regime: regime.into(),
            saturation_breakthrough: s,
            weber_particle: 0.01,
            capillary_particle: 0.01,
            ..Default::default()
        };
        let torn = PointResult {
            capillary_particle: 3.6,
            ..point(-2.0, -1.0, "viscous_fingering", 0.461)
        };
        let results = [
            point(2.0, -2.0, "crossover", 0.688),
            point(2.0, -1.0, "stable", 0.78),
            point(-2.0, -3.0, "capillary_fingering", 0.4),
            torn,
        ];
        // The full tier's shift, log10(100/8).
        let shift = (100.0f64 / 8.0).log10();
        let g = grid_section(&results, &[-2.0, 2.0], &[-3.0, -2.0, -1.0], shift);
        let expected = "| log M ↓, log Ca → | -3.0 | -2.0 | -1.0 |\n\
                        |---|---|---|---|\n\
                        | +2.0 | – | X 0.688 | SD 0.780 ✓ |\n\
                        | -2.0 | CF 0.400 | – | VF 0.461 ✓ * |\n";
        assert_eq!(g, expected);
        // A value off the axes gets its own column.
        let g = grid_section(&results[..1], &[2.0], &[-1.0], shift);
        assert!(g.starts_with("| log M ↓, log Ca → | -2.0 | -1.0 |"), "{g}");
    }

    /// The resolution section names the points above We_Δx = 1 or Ca_Δx = 1 with their
    /// fragments, gives the largest share among the others, and says when nothing was
    /// measured.
    #[test]
    fn the_resolution_section_names_the_points_torn_below_the_particle_spacing() {
        let point = |lm: f64, lc: f64, we: f64, u: f64| PointResult {
            log_m: lm,
            log_ca: lc,
            regime: "stable".into(),
            weber_particle: we,
            capillary_particle: 0.1,
            unresolved_fraction: u,
            ..Default::default()
        };
        // The full micromodel's M = 0.1, Ca = 1 control: viscous breakup at a low We_Δx.
        let viscous = PointResult {
            capillary_particle: 3.64,
            regime: "viscous_fingering".into(),
            ..point(-1.0, 0.0, 0.085, 0.046)
        };
        let torn = resolution_section(&[
            point(-0.5, 0.0, 12.5, 0.047),
            point(-0.5, -1.0, 0.125, 0.004),
            point(-0.5, -1.5, 0.0125, 0.003),
            viscous,
        ]);
        assert!(torn.contains("- log M -0.5, log Ca +0.0 (stable): We_Δx 12.500, Ca_Δx 0.100, 0.047 of the invader in one- or two-particle fragments: not resolved at this Δx\n"), "{torn}");
        assert!(torn.contains("- log M -1.0, log Ca +0.0 (viscous_fingering): We_Δx 0.085, Ca_Δx 3.640, 0.046 of the invader in one- or two-particle fragments: not resolved at this Δx\n"), "{torn}");
        assert!(torn.contains("\nAt We_Δx ≤ 1 and Ca_Δx ≤ 1 (2 points) the largest share in such fragments is 0.004 (log M -0.5, log Ca -1.0, We_Δx 0.125, Ca_Δx 0.100).\n"), "{torn}");
        let fine = resolution_section(&[point(1.0, -2.0, 0.01, 0.02), point(1.0, -1.0, 0.1, 0.03)]);
        assert!(fine.contains("Every point is resolved: at We_Δx ≤ 1 and Ca_Δx ≤ 1 (2 points) the largest share in such fragments is 0.030 (log M +1.0, log Ca -1.0, We_Δx 0.100, Ca_Δx 0.100).\n"), "{fine}");
        // A summary written before the capillary number: judged by We_Δx alone.
        let older = resolution_section(&[PointResult {
            capillary_particle: f64::NAN,
            ..point(1.0, -1.0, 0.1, 0.03)
        }]);
        assert!(
            older.contains("(log M +1.0, log Ca -1.0, We_Δx 0.100, Ca_Δx not measured)"),
            "{older}"
        );
        let all_torn = resolution_section(&[point(0.0, 0.0, 2.0, 0.05)]);
        assert!(
            all_torn.ends_with("\nNo point is at We_Δx ≤ 1 and Ca_Δx ≤ 1.\n"),
            "{all_torn}"
        );
        let old = resolution_section(&[point(0.0, -1.0, f64::NAN, f64::NAN)]);
        assert!(old.contains("(not measured: summaries written before the Weber numbers were)"));
    }

    /// The diagram rings the points above We_Δx = 1 or Ca_Δx = 1, at their measured Ca, and
    /// says so in its legend; a sweep without such points (or without the numbers) has no
    /// ring.
    #[test]
    fn the_diagram_rings_the_points_not_resolved_at_the_particle_spacing() {
        let point = |lm: f64, lc: f64, measured: f64, we: f64| PointResult {
            log_m: lm,
            log_ca: lc,
            log_ca_measured: measured,
            regime: "stable".into(),
            weber_particle: we,
            ..Default::default()
        };
        let results = [
            point(-0.5, 0.0, 0.003, 12.5),
            point(-0.5, -1.0, f64::NAN, 0.125),
            point(0.0, -1.0, -1.01, f64::NAN),
            point(0.0, 0.0, f64::NAN, 6.25),
            PointResult {
                capillary_particle: 3.64,
                ..point(-1.0, 0.0, -0.004, 0.085)
            },
        ];
        assert_eq!(
            unresolved_points(&results),
            vec![(-0.5, 0.003), (0.0, 0.0), (-1.0, -0.004)]
        );
        let tier = Tier {
            log_m: vec![-1.0, -0.5, 0.0],
            log_ca: vec![-1.0, 0.0],
            ..crate::validate::quick()
        };
        let dir = std::env::temp_dir().join(format!("pfsph-rings-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let svg = |name: &str, results: &[PointResult]| {
            let path = dir.join(name);
            phase_diagram_svg(&path, results, &tier, 0.0).unwrap();
            std::fs::read_to_string(&path).unwrap()
        };
        let ringed = svg("ringed.svg", &results);
        let rings = |svg: &str| svg.matches("r=\"13\" opacity=\"1\" fill=\"none\"").count();
        assert!(
            ringed.contains("not resolved (We_Δx &gt; 1 or Ca_Δx &gt; 1)"),
            "no legend entry"
        );
        assert_eq!(rings(&ringed), 3, "one ring per torn point");
        let plain = svg("plain.svg", &results[1..3]);
        assert!(
            !plain.contains("not resolved"),
            "a legend entry without a torn point"
        );
        assert_eq!(rings(&plain), 0, "a ring without a torn point");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// A regime's points against its model: the model's median and quartiles over its seeds,
    /// the points' median and range, and the points inside the quartiles (1.70 is, 1.90 not).
    #[test]
    fn the_fractal_section_compares_each_regime_with_its_model() {
        let point = |d: f64, regime: &str| PointResult {
            regime: regime.into(),
            fractal_dimension: d,
            ..Default::default()
        };
        let results = [
            point(1.70, "viscous_fingering"),
            point(1.90, "viscous_fingering"),
            point(1.95, "stable"),
        ];
        let dla = Ensemble {
            model: &MODELS[0],
            patterns: [1.6, 1.7, 1.8]
                .iter()
                .enumerate()
                .map(|(k, d)| Pattern {
                    seed: k as u64 + 1,
                    dimension: *d,
                    swept_saturation: 0.4,
                    regime: "viscous_fingering".to_string(),
                })
                .collect(),
        };
        let s = fractal_section(&results, &[dla]);
        assert!(
            s.contains("| viscous_fingering | DLA | 1.71 | 1.700 (1.650–1.750) | 3 of 3 | 1.800 (1.700–1.900) | 2 | 1 |"),
            "{s}"
        );
        assert!(!s.contains("| stable |"), "{s}");
        assert!(fractal_section(&results, &[]).contains("(no baseline patterns)"));
    }

    /// The trends list each side of M = 1, say when a side has no point, and skip the rows
    /// of the tier that have none (the full tier's M = 1 row run alone).
    #[test]
    fn the_trends_say_when_a_side_of_m_has_no_point() {
        let point = |lm: f64, lc: f64, sat: f64| PointResult {
            log_m: lm,
            log_ca: lc,
            regime: "capillary_fingering".into(),
            saturation_breakthrough: sat,
            ..Default::default()
        };
        let tier = crate::validate::full();
        let row = [point(0.0, -2.0, 0.649), point(0.0, -3.0, 0.484)];
        let s = trends_section(&row, &tier);
        assert!(
            s.contains("- low-viscosity invader (log M < 0): no point of this sweep\n"),
            "{s}"
        );
        assert!(
            s.contains("- high-viscosity invader (log M > 0): no point of this sweep\n"),
            "{s}"
        );
        assert!(
            s.contains("- log M +0.0: S_bt = 0.484, 0.649 for log Ca = -3.0, -2.0\n"),
            "{s}"
        );
        assert!(!s.contains("S_bt =  for"), "an empty row: {s}");
        let both = trends_section(&[point(-1.0, -1.0, 0.428), point(1.0, -2.0, 0.704)], &tier);
        assert!(both.contains("- low-viscosity invader (log M < 0): (log M -1.0, log Ca -1.0) capillary_fingering, S_bt 0.43\n"), "{both}");
        assert!(both.contains("- high-viscosity invader (log M > 0): (log M +1.0, log Ca -2.0) capillary_fingering, S_bt 0.70\n"), "{both}");
    }
}
