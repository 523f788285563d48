//! Progress of a running sweep point, for a user watching a sweep whose points take hours.
//!
//! The points run `pfsph run --quiet` (the sweep's own lines would otherwise interleave with
//! `--jobs` progress bars), so the sweep reports for them: every [`EVERY`] of wall time it
//! prints one line per running point, read from the tails of the files the run is writing:
//! the simulated time, step and stepping rate from `series.csv`, and the pore-space
//! saturation, injected pore volumes and leading front of the latest analysis row of
//! `drainage.csv` (one row every 1/40 of the scene's `time.end`, so it lags the step).
//! With the point's `--plan` bound on its simulated time it also says how much wall time
//! is left at most at the rate since the last line (the run stops at 1.1 times its
//! breakthrough, which the bound takes at a compact front, so breakthrough comes before
//! it; the rate may change). It only reads: a line that cannot be read yet (a file not
//! written, a row half written) is skipped, never an error, and one that cannot be
//! printed is dropped.

use std::io::{BufRead, Read, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Wall time between two progress lines of a point.
pub const EVERY: Duration = Duration::from_secs(300);

/// The most of a file's end read for its last row (series rows are about 200 bytes).
const TAIL_BYTES: u64 = 16 * 1024;

/// A CSV file's header and its last complete row (one that ends in a newline); `None` if
/// the file is missing or holds no complete row below its header.
pub fn header_and_last_row(path: &Path) -> Option<(String, String)> {
    let mut f = std::fs::File::open(path).ok()?;
    let mut header = String::new();
    std::io::BufReader::new(&mut f)
        .read_line(&mut header)
        .ok()?;
    if !header.ends_with('\n') {
        return None;
    }
    let len = f.metadata().ok()?.len();
    let start = len.saturating_sub(TAIL_BYTES).max(header.len() as u64);
    f.seek(SeekFrom::Start(start)).ok()?;
    let mut bytes = Vec::new();
    f.read_to_end(&mut bytes).ok()?;
    let tail = String::from_utf8_lossy(&bytes);
    let complete = &tail[..tail.rfind('\n')?];
    let last = complete.rsplit('\n').next()?;
    // A tail that starts mid-row: its first fragment is never taken as the last row,
    // because `complete` ends at a newline and the last row starts after one (or at the
    // header's end, which `start` is at least).
    let row_starts_cleanly = complete.contains('\n') || start == header.len() as u64;
    (row_starts_cleanly && !last.trim().is_empty())
        .then(|| (header.trim_end().to_string(), last.trim_end().to_string()))
}

/// The value of the column named `name` (the header's label up to its unit, as in
/// `time [s]`) in `row`; `None` if there is no such column or it is not a number.
fn column(header: &str, row: &str, name: &str) -> Option<f64> {
    let i = header
        .split(',')
        .position(|h| h.split(" [").next().map(str::trim) == Some(name))?;
    row.split(',').nth(i)?.trim().parse().ok()
}

/// What one progress line reports; the step rate is over the wall time since the last line.
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot {
    /// Simulated time (s) and step of the latest `series.csv` row.
    pub time: f64,
    /// Step of that row.
    pub step: f64,
    /// The latest `drainage.csv` row: its time (s), pore-space saturation, injected pore
    /// volumes and leading front from the inlet edge (m).
    pub analysis: Option<(f64, f64, f64, f64)>,
}

/// The snapshot of the run writing into `run_dir` (`None` before its first series row).
pub fn snapshot(run_dir: &Path) -> Option<Snapshot> {
    let (h, r) = header_and_last_row(&run_dir.join("series.csv"))?;
    let time = column(&h, &r, "time")?;
    let step = column(&h, &r, "step")?;
    let analysis = header_and_last_row(&run_dir.join("drainage.csv")).and_then(|(h, r)| {
        Some((
            column(&h, &r, "time")?,
            column(&h, &r, "saturation")?,
            column(&h, &r, "injected_pore_volumes")?,
            column(&h, &r, "front_leading")?,
        ))
    });
    Some(Snapshot {
        time,
        step,
        analysis,
    })
}

/// The rates since the last line: steps and simulated seconds per second of wall time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rate {
    /// Steps per second of wall time.
    pub steps: f64,
    /// Simulated seconds per second of wall time.
    pub time: f64,
}

/// The rates from `before` to `now`, `wall` seconds apart (`None` if no wall time passed
/// or the step went back: the run started afresh over an older one's files).
pub fn rate_between(before: &Snapshot, now: &Snapshot, wall: f64) -> Option<Rate> {
    (wall > 0.0 && now.step >= before.step).then(|| Rate {
        steps: (now.step - before.step) / wall,
        time: (now.time - before.time) / wall,
    })
}

/// The progress line of point `name` at `now`, given the `--plan` bound on its simulated
/// time (s), if it has one, and the rates since the last line, if there was one.
pub fn line(name: &str, now: &Snapshot, bound: Option<f64>, rate: Option<Rate>) -> String {
    let mut s = format!("xtask validate: {name}: t = {:.2} ms", now.time * 1e3);
    if let Some(b) = bound {
        s += &format!(" of at most {:.1} ms", b * 1e3);
    }
    s += &format!(", step {:.0}", now.step);
    if let Some(r) = rate {
        s += &format!(" ({:.0} steps/s", r.steps);
        if let Some(b) = bound.filter(|_| r.time > 0.0) {
            let left = (b - now.time).max(0.0) / r.time;
            s += &format!(", at most {:.1} h more", left / 3600.0);
        }
        s += ")";
    }
    if let Some((t, sat, pv, lead)) = now.analysis {
        s += &format!(
            "; at t = {:.2} ms: saturation {sat:.3}, {pv:.3} pore volumes injected, leading front {:.0} µm from the inlet edge",
            t * 1e3,
            lead * 1e6
        );
    }
    s
}

/// Prints a running point's progress every [`EVERY`].
pub struct Watch {
    name: String,
    run_dir: PathBuf,
    bound: Option<f64>,
    last: Instant,
    previous: Option<(Snapshot, Instant)>,
}

impl Watch {
    /// A watch of point `name` whose run writes into `run_dir`, with the `--plan` bound on
    /// its simulated time (s), if it has one, started as the run starts: from t = 0, so
    /// that the first line has a rate too, or, `resuming`, with no rate until the second
    /// line (the files may hold rows past the checkpoint, which the resumed run drops).
    pub fn new(name: &str, run_dir: &Path, bound: Option<f64>, resuming: bool) -> Self {
        let start = (!resuming).then_some(Snapshot {
            time: 0.0,
            step: 0.0,
            analysis: None,
        });
        let now = Instant::now();
        Self {
            name: name.to_string(),
            run_dir: run_dir.to_path_buf(),
            bound,
            last: now,
            previous: start.map(|s| (s, now)),
        }
    }

    /// Print a line if [`EVERY`] has passed since the last one and the run has a row.
    pub fn tick(&mut self) {
        if self.last.elapsed() < EVERY {
            return;
        }
        self.last = Instant::now();
        let Some(now) = snapshot(&self.run_dir) else {
            return;
        };
        let at = Instant::now();
        let rate = self
            .previous
            .as_ref()
            .and_then(|(p, t)| rate_between(p, &now, at.duration_since(*t).as_secs_f64()));
        // A progress line that cannot be written (stderr closed) is dropped, not a panic.
        let _ = writeln!(
            std::io::stderr().lock(),
            "{}",
            line(&self.name, &now, self.bound, rate)
        );
        self.previous = Some((now, at));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::validate::test_dir;

    const SERIES: &str = "time [s],step [1],dt [s],saturation_phase1 [1]\n\
        0.001,100,1e-7,0.01\n0.0125,181200,1.1e-7,0.04\n";
    const DRAINAGE: &str = "time [s],saturation [1],swept_saturation [1],front_mean [m],front_leading [m],front_width [m],fractal_dimension [1],trapped_fraction [1],fingers [1],injected_pore_volumes [1]\n\
        0.0154,0.0412,0.6,5e-5,1.2e-4,3e-5,1.8,0.01,3,0.0607\n";

    #[test]
    fn reads_the_last_complete_rows_of_both_files() {
        let d = test_dir("progress_both");
        // The series' last row is half written: the complete one before it is read.
        std::fs::write(d.join("series.csv"), format!("{SERIES}0.013,18")).unwrap();
        std::fs::write(d.join("drainage.csv"), DRAINAGE).unwrap();
        let s = snapshot(&d).unwrap();
        assert_eq!(s.time, 0.0125);
        assert_eq!(s.step, 181200.0);
        assert_eq!(s.analysis, Some((0.0154, 0.0412, 0.0607, 1.2e-4)));
        assert_eq!(
            line(
                "logM+2.0_logCa-2.5",
                &s,
                Some(0.61807),
                Some(Rate {
                    steps: 176.4,
                    time: 2.0e-5
                })
            ),
            "xtask validate: logM+2.0_logCa-2.5: t = 12.50 ms of at most 618.1 ms, step 181200 (176 steps/s, at most 8.4 h more); at t = 15.40 ms: saturation 0.041, 0.061 pore volumes injected, leading front 120 µm from the inlet edge"
        );
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn a_run_without_rows_gives_no_line_and_a_header_only_analysis_is_left_out() {
        let d = test_dir("progress_empty");
        assert_eq!(snapshot(&d), None);
        std::fs::write(d.join("series.csv"), "time [s],step [1]\n").unwrap();
        assert_eq!(snapshot(&d), None);
        std::fs::write(d.join("series.csv"), SERIES).unwrap();
        std::fs::write(d.join("drainage.csv"), DRAINAGE.lines().next().unwrap()).unwrap();
        let s = snapshot(&d).unwrap();
        assert_eq!(s.analysis, None);
        assert_eq!(
            line("p", &s, Some(0.1), None),
            "xtask validate: p: t = 12.50 ms of at most 100.0 ms, step 181200"
        );
        let r = Rate {
            steps: 10.0,
            time: 0.0,
        };
        assert_eq!(
            line("p", &s, None, Some(r)),
            "xtask validate: p: t = 12.50 ms, step 181200 (10 steps/s)"
        );
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn rates_are_per_second_of_wall_time_and_none_when_the_step_went_back() {
        let at = |time: f64, step: f64| Snapshot {
            time,
            step,
            analysis: None,
        };
        let r = rate_between(&at(0.010, 90_000.0), &at(0.012, 110_000.0), 100.0).unwrap();
        assert!((r.steps - 200.0).abs() < 1e-9, "{r:?}");
        assert!((r.time - 2e-5).abs() < 1e-15, "{r:?}");
        assert_eq!(rate_between(&at(0.01, 9.0), &at(0.02, 8.0), 1.0), None);
        assert_eq!(rate_between(&at(0.01, 1.0), &at(0.02, 8.0), 0.0), None);
    }

    #[test]
    fn a_long_file_is_read_from_its_tail() {
        let d = test_dir("progress_long");
        let mut text = String::from("time [s],step [1]\n");
        for k in 0..5000 {
            text += &format!("{:.6},{k}\n", k as f64 * 1e-6);
        }
        assert!(text.len() as u64 > TAIL_BYTES);
        std::fs::write(d.join("series.csv"), &text).unwrap();
        let s = snapshot(&d).unwrap();
        assert_eq!(s.step, 4999.0);
        assert_eq!(s.time, 0.004999);
        std::fs::remove_dir_all(&d).unwrap();
    }
}
