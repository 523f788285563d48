//! `cargo xtask validate --merge a.csv,b.csv,…`: one phase diagram from the tables of
//! several sweeps.
//!
//! A full-tier diagram costs tens of hours (`--plan`), so it is run in pieces: a row on one
//! day, a point on another machine, a point rerun with other settings. Each piece writes its
//! own `phase_diagram.csv`; this reads them back ([`read_csv`]), point by point, and draws
//! the diagram, the tables and the report of all of them together ([`merge`]), without
//! running anything. A point in more than one table is taken from the last table listed,
//! and the report names the table each point came from.
//!
//! The tables are read by their header, so those written before a column existed (the
//! particle Weber and capillary numbers, the shifting coefficient, …) read it as not
//! measured (NaN); the point's name, coordinates, regime and breakthrough saturation are
//! required. The saturation profiles and pattern thumbnails are not in the tables: a merged
//! diagram has no `saturation_profiles.png` or `patterns.png` (they stay in each sweep's
//! folder).

use super::PointResult;
use anyhow::{Context, Result, bail};
use std::path::{Path, PathBuf};

/// Columns a table must have: where the point sits and what it did.
const REQUIRED: [&str; 4] = ["log_m", "log_ca", "regime", "saturation_breakthrough"];

/// The point's name, as the sweep names its folder.
pub fn point_name(log_m: f64, log_ca: f64) -> String {
    format!("logM{log_m:+.1}_logCa{log_ca:+.1}")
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
    let column = |name: &str| header.iter().position(|h| h.trim() == name);
    for name in REQUIRED {
        if column(name).is_none() {
            bail!(
                "--merge: {} has no column `{name}`: expected a phase_diagram.csv written by `cargo xtask validate` (header {})",
                path.display(),
                header.join(",")
            );
        }
    }
    let mut points = Vec::new();
    for (i, line) in lines {
        let row = fields(line);
        if row.len() != header.len() {
            bail!(
                "--merge: {} line {}: {} fields where the header has {}",
                path.display(),
                i + 1,
                row.len(),
                header.len()
            );
        }
        let text = |name: &str| column(name).map(|c| row[c].trim());
        // A number, NaN where the column is absent (an older table); a value that does not
        // parse is an error naming the file, line, column and value.
        let number = |name: &str| -> Result<f64> {
            match text(name) {
                None => Ok(f64::NAN),
                Some(v) => v.parse::<f64>().map_err(|_| {
                    anyhow::anyhow!(
                        "--merge: {} line {}: column `{name}` holds `{v}`, not a number",
                        path.display(),
                        i + 1
                    )
                }),
            }
        };
        let whole = |name: &str, absent: u64| -> Result<u64> {
            match text(name) {
                None => Ok(absent),
                Some(v) => v.parse::<u64>().map_err(|_| {
                    anyhow::anyhow!(
                        "--merge: {} line {}: column `{name}` holds `{v}`, not a whole number",
                        path.display(),
                        i + 1
                    )
                }),
            }
        };
        let (log_m, log_ca) = (number("log_m")?, number("log_ca")?);
        if !log_m.is_finite() || !log_ca.is_finite() {
            bail!(
                "--merge: {} line {}: log_m and log_ca must be finite, got {log_m} and {log_ca}",
                path.display(),
                i + 1
            );
        }
        let or = |v: f64, fallback: f64| if v.is_nan() { fallback } else { v };
        let ca_measured = number("ca_measured")?;
        points.push(PointResult {
            name: point_name(log_m, log_ca),
            log_ca,
            log_m,
            ca: or(number("ca")?, 10f64.powf(log_ca)),
            m: or(number("m")?, 10f64.powf(log_m)),
            log_ca_measured: or(number("log_ca_measured")?, ca_measured.log10()),
            ca_measured,
            regime: text("regime").unwrap_or("none").to_string(),
            saturation_breakthrough: number("saturation_breakthrough")?,
            fractal_dimension: number("fractal_dimension")?,
            fractal_estimator: String::new(),
            trapped_fraction: number("trapped_fraction")?,
            front_width: number("front_width_m")?,
            fingers: number("fingers")?,
            film_fill: number("film_fill")?,
            film_reach: number("film_reach")?,
            breakthrough_time: number("breakthrough_time_s")?,
            reynolds: number("reynolds")?,
            weber_particle: number("weber_particle")?,
            capillary_particle: number("capillary_particle")?,
            unresolved_fraction: number("unresolved_fraction")?,
            viscosity_factor: number("viscosity_factor")?,
            // A table without the column ran before shifting during the run existed.
            shifting: or(number("shifting")?, 0.0),
            attempts: u32::try_from(whole("attempts", 1)?).unwrap_or(u32::MAX),
            steps: whole("steps", 0)?,
            particles: whole("particles", 0)?,
            wall_seconds: number("wall_seconds")?,
            status: text("status").unwrap_or("missing").to_string(),
            profile: Vec::new(),
            pattern: None,
        });
    }
    Ok(points)
}

/// The points of all the tables, one per (log M, log Ca), sorted by log M then log Ca, each
/// with the table it was taken from: where tables share a point, the last listed wins.
pub fn merge(tables: &[PathBuf]) -> Result<Vec<(PointResult, PathBuf)>> {
    if tables.is_empty() {
        bail!("--merge: no table given: expected --merge a.csv,b.csv,…");
    }
    let mut merged: Vec<(PointResult, PathBuf)> = Vec::new();
    for table in tables {
        for point in read_csv(table)? {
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
        let d = std::env::temp_dir().join(format!("pfsph-merge-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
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
            weber_particle: 0.0004,
            capillary_particle: f64::NAN,
            unresolved_fraction: 0.0013,
            viscosity_factor: 1.0,
            shifting: 1.0,
            attempts: 1,
            steps: 123_456,
            particles: 13_560,
            wall_seconds: 1234.5,
            status: "failed: a, b".into(),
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
            read[0].status, "failed: a, b",
            "the quoted status keeps its commas"
        );
        assert_eq!(read[0].steps, 123_456);
        assert!(read[0].capillary_particle.is_nan());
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
        let d = dir("wins");
        let (a, b) = (d.join("a.csv"), d.join("b.csv"));
        super::super::write_csv(&a, &[point(1.0, -2.0, 0.70), point(-1.0, -1.0, 0.43)]).unwrap();
        super::super::write_csv(&b, &[point(1.0, -2.0, 0.71), point(0.0, -3.0, 0.48)]).unwrap();
        let merged = merge(&[a.clone(), b.clone()]).unwrap();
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
            "inf.csv",
            Some("log_m,log_ca,regime,saturation_breakthrough\ninf,-2,stable,0.7\n"),
        );
        assert!(e.contains("log_m and log_ca must be finite"), "{e}");
        let e = format!("{:#}", merge(&[]).unwrap_err());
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
                assert!(
                    [
                        "viscous_fingering",
                        "capillary_fingering",
                        "stable",
                        "crossover",
                        "none"
                    ]
                    .contains(&p.regime.as_str()),
                    "{}: {}",
                    table.display(),
                    p.regime
                );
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
}
