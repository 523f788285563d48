//! `cargo xtask validate --merge a.csv,b.csv,…`: one phase diagram from the tables of
//! several sweeps.
//!
//! A full-tier diagram costs tens of hours (`--plan`), so it is run in pieces: a row on one
//! day, a point on another machine, a point rerun with other settings. Each piece writes its
//! own `phase_diagram.csv`; this reads them back ([`read_csv`]), point by point, and draws
//! the diagram, the tables and the report of all of them together ([`merge`]), without
//! running anything. A point is identified by its name (log M and log Ca to 0.1 decade, as
//! its folder is named): one in more than one table is taken from the last table listed,
//! and the report names the table each point came from. The tables must come from the tier
//! named (`--quick` or `--full`) and the same medium; nothing in a table records which.
//!
//! The tables are read by their header, so those written before a column existed read it
//! as follows: `ca`, `m` and `log_ca_measured` derived from the other columns; the particle
//! capillary number derived from the particle Weber number, Re and M as the sweep derives
//! it for old summaries (NaN without them); `shifting` 0 (no shifting during the run
//! before the column existed), `viscosity_factor` 1 and `attempts` 1 (before the retries),
//! `steps` and `particles` 0, `status` "missing", any other number NaN (not measured).
//! `log_m`, `log_ca`, `regime` and `saturation_breakthrough` are required. The saturation
//! profiles and pattern thumbnails are not in the tables: a merged diagram has no
//! `saturation_profiles.png` or `patterns.png` (they stay in each sweep's folder), and its
//! `phase_diagram.json` no `fractal_estimator`. Tables written before 2026-12-23 hold the
//! saturations, D and the film fill and reach to 4 digits (6 since), so a merged report's 3
//! can differ by one in the last digit from the report written beside such a table.

use super::{PointResult, capillary_particle_or_derived, point_name};
use anyhow::{Context, Result, anyhow, bail};
use pfsph_analysis::Regime;
use std::path::{Path, PathBuf};
use std::str::FromStr;

/// Columns a table must have: where the point sits and what it did.
const REQUIRED: [&str; 4] = ["log_m", "log_ca", "regime", "saturation_breakthrough"];

/// Whether a table can hold `regime`: one of the classifier's ([`Regime::as_str`]), or
/// `none` for a point that did not reach an analysis (a failed run).
fn known_regime(regime: &str) -> bool {
    regime == "none" || Regime::ALL.iter().any(|r| r.as_str() == regime)
}

/// Split one CSV line on the commas outside double quotes (the `status` column is quoted
/// and can hold an error message with commas); the quotes are removed.
fn fields(line: &str) -> Vec<String> {
    let mut out = vec![String::new()];
    let mut quoted = false;
    for c in line.chars() {
        match c {
            '"' => quoted = !quoted,
            ',' if !quoted => out.push(String::new()),
            _ => out.last_mut().expect("one field at least").push(c),
        }
    }
    out
}

/// One data line of a table, with what its errors name.
struct Row<'a> {
    path: &'a Path,
    line: usize,
    header: &'a [String],
    values: Vec<String>,
}

impl Row<'_> {
    fn text(&self, name: &str) -> Option<&str> {
        self.header
            .iter()
            .position(|h| h.trim() == name)
            .map(|c| self.values[c].trim())
    }

    /// A number; NaN where the column is absent (an older table).
    fn number(&self, name: &str) -> Result<f64> {
        self.parse(name, f64::NAN, "a number")
    }

    /// A value of type `T`, `absent` where the column is absent; one that does not parse is
    /// an error naming the file, line, column and value.
    fn parse<T: FromStr>(&self, name: &str, absent: T, expected: &str) -> Result<T> {
        match self.text(name) {
            None => Ok(absent),
            Some(v) => v.parse::<T>().map_err(|_| {
                anyhow!(
                    "--merge: {} line {}: column `{name}` holds `{v}`, not {expected}",
                    self.path.display(),
                    self.line
                )
            }),
        }
    }
}

/// The points of one `phase_diagram.csv` written by `validate` (any version of its columns).
pub fn read_csv(path: &Path) -> Result<Vec<PointResult>> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("--merge: reading {}", path.display()))?;
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let Some((_, header)) = lines.next() else {
        bail!(
            "--merge: {} is empty: expected the header of a phase_diagram.csv",
            path.display()
        );
    };
    let header = fields(header);
    for name in REQUIRED {
        if !header.iter().any(|h| h.trim() == name) {
            bail!(
                "--merge: {} has no column `{name}`: expected a phase_diagram.csv written by `cargo xtask validate` (header {})",
                path.display(),
                header.join(",")
            );
        }
    }
    let mut points: Vec<PointResult> = Vec::new();
    for (i, line) in lines {
        let row = Row {
            path,
            line: i + 1,
            header: &header,
            values: fields(line),
        };
        if row.values.len() != header.len() {
            bail!(
                "--merge: {} line {}: {} fields where the header has {}",
                path.display(),
                row.line,
                row.values.len(),
                header.len()
            );
        }
        let (log_m, log_ca) = (row.number("log_m")?, row.number("log_ca")?);
        if !log_m.is_finite() || !log_ca.is_finite() {
            bail!(
                "--merge: {} line {}: log_m and log_ca must be finite, got {log_m} and {log_ca}",
                path.display(),
                row.line
            );
        }
        let name = point_name(log_m, log_ca);
        if points.iter().any(|p| p.name == name) {
            bail!(
                "--merge: {} line {}: a second row for {name} in one table",
                path.display(),
                row.line
            );
        }
        let regime = row.text("regime").unwrap_or_default().to_string();
        if !known_regime(&regime) {
            bail!(
                "--merge: {} line {}: column `regime` holds `{regime}`, not one of {}, none",
                path.display(),
                row.line,
                Regime::ALL.map(Regime::as_str).join(", ")
            );
        }
        let or = |v: f64, fallback: f64| if v.is_nan() { fallback } else { v };
        let m = or(row.number("m")?, 10f64.powf(log_m));
        let ca_measured = row.number("ca_measured")?;
        let weber_particle = row.number("weber_particle")?;
        let reynolds = row.number("reynolds")?;
        points.push(PointResult {
            name,
            log_ca,
            log_m,
            ca: or(row.number("ca")?, 10f64.powf(log_ca)),
            m,
            log_ca_measured: or(row.number("log_ca_measured")?, ca_measured.log10()),
            ca_measured,
            regime,
            saturation_breakthrough: row.number("saturation_breakthrough")?,
            fractal_dimension: row.number("fractal_dimension")?,
            fractal_estimator: String::new(),
            trapped_fraction: row.number("trapped_fraction")?,
            front_width: row.number("front_width_m")?,
            fingers: row.number("fingers")?,
            film_fill: row.number("film_fill")?,
            film_reach: row.number("film_reach")?,
            breakthrough_time: row.number("breakthrough_time_s")?,
            reynolds,
            weber_particle,
            capillary_particle: capillary_particle_or_derived(
                row.number("capillary_particle")?,
                weber_particle,
                reynolds,
                m,
            ),
            unresolved_fraction: row.number("unresolved_fraction")?,
            viscosity_factor: or(row.number("viscosity_factor")?, 1.0),
            shifting: or(row.number("shifting")?, 0.0),
            attempts: row.parse("attempts", 1u32, "a whole number")?,
            steps: row.parse("steps", 0u64, "a whole number")?,
            particles: row.parse("particles", 0u64, "a whole number")?,
            wall_seconds: row.number("wall_seconds")?,
            status: row.text("status").unwrap_or("missing").to_string(),
            profile: Vec::new(),
            pattern: None,
        });
    }
    Ok(points)
}

/// The points of all the tables that `keep` keeps (by name), one per name, sorted by log M
/// then log Ca, each with the table it was taken from: where tables share a point, the last
/// listed wins (said on stderr).
pub fn merge(
    tables: &[PathBuf],
    keep: impl Fn(&str) -> bool,
) -> Result<Vec<(PointResult, PathBuf)>> {
    if tables.is_empty() {
        bail!("--merge: no table given: expected --merge a.csv,b.csv,…");
    }
    let mut merged: Vec<(PointResult, PathBuf)> = Vec::new();
    for table in tables {
        for point in read_csv(table)?.into_iter().filter(|p| keep(&p.name)) {
            match merged.iter_mut().find(|(p, _)| p.name == point.name) {
                Some(slot) => {
                    eprintln!(
                        "xtask validate --merge: {} from {} replaces the one from {}",
                        point.name,
                        table.display(),
                        slot.1.display()
                    );
                    *slot = (point, table.clone());
                }
                None => merged.push((point, table.clone())),
            }
        }
    }
    merged.sort_by(|(a, _), (b, _)| {
        a.log_m
            .total_cmp(&b.log_m)
            .then(a.log_ca.total_cmp(&b.log_ca))
    });
    Ok(merged)
}

/// The report's list of where each point came from.
pub fn sources_section(merged: &[(PointResult, PathBuf)]) -> String {
    let mut s = String::from(
        "\n## Sources\n\nMerged by `cargo xtask validate --merge` from the sweeps' tables, nothing rerun (the saturation profiles and pattern thumbnails are in each sweep's own folder):\n\n",
    );
    for (p, table) in merged {
        s.push_str(&format!(
            "- log M {:+.1}, log Ca {:+.1}: `{}`\n",
            p.log_m,
            p.log_ca,
            table.display()
        ));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dir(tag: &str) -> PathBuf {
        crate::validate::test_dir(&format!("merge_{tag}"))
    }

    /// Two tables `a.csv` and `b.csv` written by the sweep, in a folder of their own.
    fn two_tables(tag: &str, a: &[PointResult], b: &[PointResult]) -> (PathBuf, PathBuf) {
        let d = dir(tag);
        let (ta, tb) = (d.join("a.csv"), d.join("b.csv"));
        super::super::write_csv(&ta, a).unwrap();
        super::super::write_csv(&tb, b).unwrap();
        (ta, tb)
    }

    fn point(log_m: f64, log_ca: f64, s_bt: f64) -> PointResult {
        PointResult {
            name: point_name(log_m, log_ca),
            log_m,
            log_ca,
            m: 10f64.powf(log_m),
            ca: 10f64.powf(log_ca),
            log_ca_measured: log_ca + 0.0013,
            ca_measured: 10f64.powf(log_ca + 0.0013),
            regime: "capillary_fingering".into(),
            saturation_breakthrough: s_bt,
            fractal_dimension: 1.8234,
            trapped_fraction: 0.1234,
            front_width: 1.2e-4,
            fingers: 3.0,
            film_fill: 0.8123,
            film_reach: 0.6012,
            breakthrough_time: 2.5e-3,
            reynolds: 1.373,
            weber_particle: 4.0e-6,
            capillary_particle: 0.0364,
            unresolved_fraction: 0.0013,
            viscosity_factor: 1.0,
            shifting: 1.0,
            attempts: 1,
            steps: 123_456,
            particles: 13_560,
            wall_seconds: 1234.5,
            status: "failed: a, b\nsecond line".into(),
            ..Default::default()
        }
    }

    #[test]
    fn a_table_written_by_the_sweep_reads_back_to_the_same_table() {
        let d = dir("roundtrip");
        let first = d.join("a.csv");
        let points = vec![point(-1.0, -3.0, 0.4982), point(1.0, -2.5, 0.5499)];
        super::super::write_csv(&first, &points).unwrap();
        let read = read_csv(&first).unwrap();
        assert_eq!(read.len(), 2);
        assert_eq!(read[1].name, "logM+1.0_logCa-2.5");
        assert_eq!(
            read[0].status, "failed: a, b second line",
            "the quoted status keeps its commas, on one line"
        );
        assert_eq!(
            read[0].weber_particle, 4.0e-6,
            "written in full, not to 4 decimals"
        );
        assert_eq!(read[0].steps, 123_456);
        assert!((read[0].capillary_particle - 0.0364).abs() < 1e-12);
        assert!((read[1].saturation_breakthrough - 0.5499).abs() < 1e-12);
        let second = d.join("b.csv");
        super::super::write_csv(&second, &read).unwrap();
        assert_eq!(
            std::fs::read_to_string(&first).unwrap(),
            std::fs::read_to_string(&second).unwrap()
        );
    }

    #[test]
    fn an_older_table_reads_its_missing_columns_as_not_measured() {
        let d = dir("older");
        let f = d.join("old.csv");
        std::fs::write(
            &f,
            "log_m,log_ca,m,ca,log_ca_measured,ca_measured,regime,saturation_breakthrough,fractal_dimension,trapped_fraction,front_width_m,fingers,film_fill,film_reach,breakthrough_time_s,reynolds,viscosity_factor,attempts,steps,particles,wall_seconds,status\n\
             1,-1.5,1e1,3.1622776601683794e-2,-1.4952,3.197e-2,stable,0.7600,2.0045,0.1470,4.5e-5,5,NaN,NaN,9.8e-3,1.373,1,1,203417,13529,4988.4,\"completed\"\n",
        )
        .unwrap();
        let p = &read_csv(&f).unwrap()[0];
        assert_eq!(p.regime, "stable");
        assert!((p.saturation_breakthrough - 0.76).abs() < 1e-12);
        assert!(p.weber_particle.is_nan() && p.capillary_particle.is_nan());
        assert_eq!(
            p.shifting, 0.0,
            "no shifting column: run before shifting existed"
        );
        assert_eq!((p.steps, p.particles), (203_417, 13_529));
    }

    #[test]
    fn the_last_table_listed_wins_a_shared_point_and_the_points_are_sorted() {
        let (a, b) = two_tables(
            "wins",
            &[point(1.0, -2.0, 0.70), point(-1.0, -1.0, 0.43)],
            &[point(1.0, -2.0, 0.71), point(0.0, -3.0, 0.48)],
        );
        let merged = merge(&[a.clone(), b.clone()], |_| true).unwrap();
        let got: Vec<(&str, f64, &Path)> = merged
            .iter()
            .map(|(p, t)| (p.name.as_str(), p.saturation_breakthrough, t.as_path()))
            .collect();
        assert_eq!(
            got,
            vec![
                ("logM-1.0_logCa-1.0", 0.43, a.as_path()),
                ("logM+0.0_logCa-3.0", 0.48, b.as_path()),
                ("logM+1.0_logCa-2.0", 0.71, b.as_path()),
            ]
        );
        let s = sources_section(&merged);
        assert!(s.contains(&format!("log M +1.0, log Ca -2.0: `{}`", b.display())));
    }

    #[test]
    fn bad_tables_are_named_with_the_line_column_and_value() {
        let d = dir("bad");
        let err = |name: &str, text: Option<&str>| {
            let f = d.join(name);
            if let Some(t) = text {
                std::fs::write(&f, t).unwrap();
            }
            format!("{:#}", read_csv(&f).unwrap_err())
        };
        let e = err("absent.csv", None);
        assert!(e.contains("reading") && e.contains("absent.csv"), "{e}");
        let e = err("empty.csv", Some("\n"));
        assert!(e.contains("empty.csv is empty"), "{e}");
        let e = err(
            "noregime.csv",
            Some("log_m,log_ca,saturation_breakthrough\n1,-2,0.7\n"),
        );
        assert!(e.contains("noregime.csv has no column `regime`"), "{e}");
        let e = err(
            "number.csv",
            Some(
                "log_m,log_ca,regime,saturation_breakthrough\n1,-2,stable,0.7\n1,-1,stable,high\n",
            ),
        );
        assert!(
            e.contains(
                "number.csv line 3: column `saturation_breakthrough` holds `high`, not a number"
            ),
            "{e}"
        );
        let e = err(
            "short.csv",
            Some("log_m,log_ca,regime,saturation_breakthrough\n1,-2,stable\n"),
        );
        assert!(
            e.contains("short.csv line 2: 3 fields where the header has 4"),
            "{e}"
        );
        let e = err(
            "steps.csv",
            Some("log_m,log_ca,regime,saturation_breakthrough,steps\n1,-2,stable,0.7,12.5\n"),
        );
        assert!(
            e.contains("column `steps` holds `12.5`, not a whole number"),
            "{e}"
        );
        let e = err(
            "regime.csv",
            Some("log_m,log_ca,regime,saturation_breakthrough\n1,-2,stabel,0.7\n"),
        );
        assert!(
            e.contains("regime.csv line 2: column `regime` holds `stabel`, not one of"),
            "{e}"
        );
        let e = err(
            "twice.csv",
            Some(
                "log_m,log_ca,regime,saturation_breakthrough\n1,-2,stable,0.7\n1,-2,stable,0.71\n",
            ),
        );
        assert!(
            e.contains("twice.csv line 3: a second row for logM+1.0_logCa-2.0"),
            "{e}"
        );
        let e = err(
            "inf.csv",
            Some("log_m,log_ca,regime,saturation_breakthrough\ninf,-2,stable,0.7\n"),
        );
        assert!(
            e.contains("inf.csv line 2: log_m and log_ca must be finite"),
            "{e}"
        );
        let e = format!("{:#}", merge(&[], |_| true).unwrap_err());
        assert!(e.contains("no table given"), "{e}");
    }

    #[test]
    fn the_sweep_refuses_merge_with_plan_and_names_a_missing_table() {
        let args = |a: &[&str]| a.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        let e = super::super::run(&args(&["--full", "--merge", "a.csv", "--plan"]))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("--merge draws the diagram of points already run"),
            "{e}"
        );
        let missing = dir("missing").join("nowhere.csv");
        let e = super::super::run(&args(&[
            "--full",
            "--merge",
            &missing.display().to_string(),
        ]))
        .unwrap_err();
        let e = format!("{e:#}");
        assert!(
            e.contains("--merge: reading") && e.contains("nowhere.csv"),
            "{e}"
        );
    }

    #[test]
    fn an_intermediate_table_derives_the_particle_capillary_number_and_the_rates() {
        let d = dir("intermediate");
        let f = d.join("mid.csv");
        // The columns of the records between the particle Weber and capillary numbers,
        // less `ca`, `m` and `log_ca_measured`.
        std::fs::write(
            &f,
            "log_m,log_ca,ca_measured,regime,saturation_breakthrough,reynolds,weber_particle,viscosity_factor,steps,status\n\
             -1,0,1.0e0,viscous_fingering,0.4614,1.373,0.5,1,124482,\"completed\"\n",
        )
        .unwrap();
        let p = &read_csv(&f).unwrap()[0];
        // We_Δx/Re · max(M, 1/M) = 0.5/1.373 · 10.
        assert!((p.capillary_particle - 0.5 / 1.373 * 10.0).abs() < 1e-12);
        assert!((p.m - 0.1).abs() < 1e-15 && (p.ca - 1.0).abs() < 1e-15);
        assert_eq!(p.log_ca_measured, 0.0);
        assert!(p.fractal_dimension.is_nan(), "an absent measurement is NaN");
        assert_eq!((p.attempts, p.particles), (1, 0));
    }

    #[test]
    fn only_the_kept_points_are_merged() {
        let (a, b) = two_tables(
            "keep",
            &[point(1.0, -2.0, 0.70), point(-1.0, -1.0, 0.43)],
            &[point(1.0, -2.0, 0.71)],
        );
        let merged = merge(&[a.clone(), b], |name| name.starts_with("logM-")).unwrap();
        assert_eq!(merged.len(), 1);
        assert_eq!(
            (merged[0].0.name.as_str(), merged[0].1.as_path()),
            ("logM-1.0_logCa-1.0", a.as_path())
        );
    }

    #[test]
    fn the_sweep_checks_its_merge_options_before_reading_or_writing() {
        let args = |a: &[&str]| a.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        let run = |a: &[&str]| format!("{:#}", super::super::run(&args(a)).unwrap_err());
        let e = run(&["--full", "--merge"]);
        assert!(e.contains("--merge needs a comma-separated list"), "{e}");
        let e = run(&["--full", "--merge", "--out", "x"]);
        assert!(e.contains("--merge needs a comma-separated list"), "{e}");
        let e = run(&["--merge", "a.csv"]);
        assert!(e.contains("--merge needs --quick or --full"), "{e}");
        let d = dir("options");
        let t = d.join("phase_diagram.csv");
        super::super::write_csv(&t, &[point(1.0, -2.0, 0.70)]).unwrap();
        let table = t.display().to_string();
        let e = run(&["--full", "--merge", &table, "--only", "logM-3"]);
        assert!(e.contains("no point left to draw"), "{e}");
        let folder = d.display().to_string();
        let e = run(&["--full", "--merge", &table, "--out", &folder]);
        assert!(
            e.contains("is one of the tables read and would be overwritten"),
            "{e}"
        );
    }

    /// Every table recorded under docs/figures reads, whatever version of the columns it was
    /// written with, and keeps its points' regimes and saturations.
    #[test]
    fn every_recorded_table_reads() {
        let figures = crate::root().join("docs").join("figures");
        let mut tables = 0;
        for entry in std::fs::read_dir(&figures).unwrap() {
            let table = entry.unwrap().path().join("phase_diagram.csv");
            if !table.is_file() {
                continue;
            }
            let points = read_csv(&table).unwrap();
            assert!(!points.is_empty(), "{}", table.display());
            for p in &points {
                assert!(known_regime(&p.regime), "{}: {}", table.display(), p.regime);
                assert!(
                    p.regime == "none" || (0.0..=1.0).contains(&p.saturation_breakthrough),
                    "{}: {}",
                    table.display(),
                    p.saturation_breakthrough
                );
            }
            tables += 1;
        }
        assert!(tables >= 20, "{tables} tables under {}", figures.display());
    }

    /// Each grid the README and docs/validation.md summarise a recorded sweep with, the lines
    /// between `<!-- grid <table> <template> -->` and `<!-- /grid -->`, is the report's grid
    /// of that table (`plots::grid_section` on the template's tier): a number in the docs
    /// that drifts from its record, or a record rerun without its docs, fails here.
    #[test]
    fn doc_grids_are_the_recorded_tables() {
        let root = crate::root();
        for (doc, least) in [("README.md", 3), ("docs/validation.md", 2)] {
            let grids = check_grids(&root, doc);
            assert!(grids >= least, "{grids} grids in {doc}");
        }
    }

    /// Check every grid of `doc` (a path under the workspace root) against its table, and
    /// count them.
    fn check_grids(root: &Path, doc: &str) -> usize {
        let text = std::fs::read_to_string(root.join(doc)).unwrap();
        let mut grids = 0;
        let mut rest = text.as_str();
        while let Some(start) = rest.find("<!-- grid ") {
            let after = &rest[start + "<!-- grid ".len()..];
            let close = after.find("-->").expect("unclosed grid marker");
            let words: Vec<&str> = after[..close].split_whitespace().collect();
            assert_eq!(words.len(), 2, "grid marker {:?}", &after[..close]);
            let body_start = close + 3;
            let end = after[body_start..]
                .find("<!-- /grid -->")
                .expect("grid without <!-- /grid -->");
            let body = after[body_start..body_start + end].trim();
            let points = read_csv(&root.join(words[0])).unwrap();
            let template: toml::Table =
                toml::from_str(&std::fs::read_to_string(root.join(words[1])).unwrap()).unwrap();
            let tier = [super::super::full(), super::super::quick()]
                .into_iter()
                .find(|t| t.template == words[1])
                .unwrap_or_else(|| panic!("no tier has template {}", words[1]));
            let shift = super::super::plots::reference_shift(&template).unwrap();
            let expected =
                super::super::plots::grid_section(&points, &tier.log_m, &tier.log_ca, shift);
            // The README may indent a grid inside a list item.
            let lines =
                |t: &str| -> Vec<String> { t.lines().map(|l| l.trim().to_string()).collect() };
            assert_eq!(
                lines(body),
                lines(&expected),
                "{doc}'s grid of {} is not its report's grid",
                words[0]
            );
            grids += 1;
            rest = &after[body_start + end..];
        }
        grids
    }
}
