//! HDF5 snapshot series (`<out>/snapshots.h5`) with its XDMF description (`<out>/snapshots.xmf`).
//!
//! # Layout of `snapshots.h5`
//!
//! - root attributes: `format` = `"pfsph-snapshots"`, `format_version` = 1, `dimension` = D,
//!   `time.unit` = `"s"`, then each run attribute `name` (f64, i64, u64, f64 array or string)
//!   with its unit in the string attribute `name.unit` when it has one;
//! - one group per snapshot, `step_00000123`, with the attributes `time` (f64, s) and `step`
//!   (u64) and the datasets `position` (N × D f64, m), `velocity` (N × D f64, m/s), `density`
//!   (N f64, kg/m³), `pressure` (N f64, Pa), `phase` (N u8), `kind` (N u8), `id` (N u64) and one
//!   N f64 dataset per extra field; every dataset has a string attribute `unit`;
//! - `/connectivity/n_<N>`: the Int32 integers `0..N`, once per distinct particle count, for
//!   the XDMF topology (see the `xdmf` module).
//!
//! Strings are fixed-length UTF-8 (h5py reads them as `bytes`; `.decode()` gives `str`). With
//! [`Compression::Deflate`] every non-empty dataset is chunked (up to 65 536 rows a chunk) and
//! stored shuffled and deflated. A step with no particles has empty datasets.
//!
//! # Appending safely
//!
//! Each [`Hdf5Series::append`] opens the file, adds the step's group and closes the file, and
//! between appends the file is complete and can be read by any HDF5 reader. An append is
//! journaled (see the `undo_journal` module): the bytes it may rewrite are saved to
//! `snapshots.h5.undo` first, and if the append fails (disk full, I/O error), it is rolled back
//! so the file is again, byte for byte, the file of the earlier steps. If the process dies during
//! an append, the journal stays behind; [`Hdf5Series::resume`] or [`recover_snapshot_file`]
//! applies it. While the new step's data is being written (nearly all of an append's time) the
//! file on disk still reads as the earlier steps even before recovery; only a death during the
//! closing metadata rewrite (milliseconds) leaves a file that needs the journal.
//!
//! The layout file `snapshots.h5.layout` records where earlier steps' raw data lies so the
//! journal can skip it (its size is then a few kilobytes a step, not the data); see the
//! `hdf5_layout` module. It is replaced inside the append's transaction, so the journal puts it
//! back too. The XDMF is rewritten after the commit, atomically but without `fsync` (`resume`
//! regenerates it). The file is opened without HDF5 file locking, so a reader holding the
//! file open (h5py, ParaView) never makes the run fail; a reader opening it during the few
//! milliseconds of an append's close may see a file it cannot parse and should retry.

use super::error::OutputError;
use super::hdf5_layout::Layout;
use super::snapshot::{
    AttrValue, DENSITY_UNIT, DIMENSIONLESS, POSITION_UNIT, PRESSURE_UNIT, RunAttribute,
    STANDARD_FIELDS, SnapshotView, TIME_UNIT, VELOCITY_UNIT, check_run_attributes, parse_step_name,
    step_name,
};
use super::undo_journal;
use super::xdmf::{XdmfStep, write_xdmf};
use rust_hdf5::{DatatypeMessage, FileLocking, H5File, H5Group, H5Type};
use std::collections::{BTreeMap, BTreeSet};
use std::ops::Range;
use std::path::{Path, PathBuf};

/// File name of the HDF5 snapshot file in the output directory.
pub const SNAPSHOT_FILE: &str = "snapshots.h5";
/// File name of the XDMF description beside it.
pub const XDMF_FILE: &str = "snapshots.xmf";
/// Value of the root attribute `format`.
pub const FORMAT_NAME: &str = "pfsph-snapshots";
/// Value of the root attribute `format_version`.
pub const FORMAT_VERSION: u64 = 1;
/// Largest chunk, in rows, of a compressed dataset.
const CHUNK_ROWS: usize = 65_536;

/// How datasets are stored.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Compression {
    /// Contiguous, uncompressed (fastest to write).
    #[default]
    None,
    /// Chunked, byte-shuffled and deflated at `level` (1 fastest … 9 smallest).
    Deflate {
        /// zlib level, 1 to 9.
        level: u32,
    },
}

/// Options of an HDF5 snapshot series.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Hdf5Options {
    /// Dataset storage.
    pub compression: Compression,
    /// Flush every file to disk (`fsync`) when an append commits (default true). Without it an
    /// operating-system crash or power loss may lose recent appends; a killed process does not.
    pub durable: bool,
}

impl Default for Hdf5Options {
    fn default() -> Self {
        Hdf5Options {
            compression: Compression::None,
            durable: true,
        }
    }
}

/// What the series knows of one written step.
#[derive(Debug, Clone, PartialEq)]
pub struct StepInfo {
    /// Time-step index.
    pub step: u64,
    /// Time (s).
    pub time: f64,
    /// Number of particles.
    pub count: usize,
    /// Names of the extra fields, in file order.
    pub extra: Vec<String>,
}

/// Costs of the last successful append, for monitoring and benchmarks.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct AppendStats {
    /// Bytes of raw dataset data written (as stored, i.e. after compression).
    pub data_bytes: u64,
    /// Bytes of pre-image copied into the undo journal.
    pub journal_bytes: u64,
    /// Length of the HDF5 file after the append (bytes).
    pub file_len: u64,
}

/// What [`Hdf5Series::resume`] found and did.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct ResumeReport {
    /// Whether an interrupted append was rolled back from its undo journal.
    pub recovered: bool,
    /// Steps removed because they came after the step the run restarts from.
    pub dropped_steps: Vec<u64>,
    /// Whether the layout file matched (if not, the next append journals more than needed
    /// once: correct, only slower).
    pub layout_known: bool,
}

/// An HDF5 snapshot series of `D`-dimensional particles in an output directory.
#[derive(Debug)]
pub struct Hdf5Series<const D: usize> {
    h5: PathBuf,
    xmf: PathBuf,
    journal: PathBuf,
    layout_path: PathBuf,
    options: Hdf5Options,
    layout: Layout,
    steps: Vec<StepInfo>,
    /// Particle counts that have a `/connectivity/n_<N>` dataset.
    connectivity: BTreeSet<usize>,
    last_append: AppendStats,
    resume_report: ResumeReport,
}

/// Applies the undo journal left by an interrupted append to `h5` (a `snapshots.h5`), if any,
/// restoring the file to its last committed state. Returns whether there was one.
pub fn recover_snapshot_file(h5: &Path) -> Result<bool, OutputError> {
    undo_journal::recover(
        h5,
        &undo_journal::journal_path(h5),
        &layout_path_of(h5),
        true,
    )
}

fn layout_path_of(h5: &Path) -> PathBuf {
    let mut name = h5.as_os_str().to_owned();
    name.push(".layout");
    PathBuf::from(name)
}

fn file_len(path: &Path) -> Result<u64, OutputError> {
    std::fs::metadata(path)
        .map(|m| m.len())
        .map_err(|e| OutputError::io(path, "read the size of", e))
}

/// A fixed-length UTF-8 string attribute value (h5py: `bytes`).
fn fixed_string(text: &str) -> (DatatypeMessage, Vec<u8>) {
    let bytes = if text.is_empty() {
        vec![0]
    } else {
        text.as_bytes().to_vec()
    };
    let size = u32::try_from(bytes.len()).unwrap_or(u32::MAX);
    (
        DatatypeMessage::FixedString {
            size,
            padding: 1,
            charset: 1,
        },
        bytes,
    )
}

fn open_for_append(path: &Path) -> Result<H5File, OutputError> {
    H5File::options()
        .locking(FileLocking::Disabled)
        .open_rw(path)
        .map_err(|e| OutputError::hdf5(path, "open for appending", e))
}

fn open_for_reading(path: &Path) -> Result<H5File, OutputError> {
    H5File::options()
        .locking(FileLocking::Disabled)
        .open(path)
        .map_err(|e| OutputError::hdf5(path, "open", e))
}

fn close(file: H5File, path: &Path, durable: bool) -> Result<(), OutputError> {
    let closed = if durable {
        file.close()
    } else {
        file.close_no_sync()
    };
    closed.map_err(|e| OutputError::hdf5(path, "close (commit)", e))
}

/// One append session: the file being written and the raw-data ranges recorded so far.
struct Session<'a> {
    file: H5File,
    path: &'a Path,
    compression: Compression,
    ranges: Vec<Range<u64>>,
    data_bytes: u64,
}

impl Session<'_> {
    fn hdf5(&self, action: String) -> impl FnOnce(rust_hdf5::Hdf5Error) -> OutputError + '_ {
        move |e| OutputError::hdf5(self.path, action, e)
    }

    /// Writes dataset `name` of `rows` × `cols` (`cols` = 0 for a 1-D dataset) in `group`, with a
    /// `unit` attribute, and records the byte range its data went to.
    ///
    /// The file is flushed before and after the write; the growth of the file in between is
    /// the dataset's data, because `rust-hdf5` writes raw data at the end of the file, from the
    /// next 8-byte boundary, as soon as it is given, and writes headers only at close. The range
    /// is recorded only when it is exactly the data's size (uncompressed) or non-empty
    /// (compressed); otherwise it is left out, and the journal will simply copy those bytes.
    fn dataset<T: H5Type>(
        &mut self,
        group: &H5Group,
        name: &str,
        rows: usize,
        cols: usize,
        data: &[T],
        unit: &str,
    ) -> Result<(), OutputError> {
        let what = || {
            format!(
                "write dataset {}/{name}",
                group.name().trim_start_matches('/')
            )
        };
        let shape: Vec<usize> = if cols == 0 {
            vec![rows]
        } else {
            vec![rows, cols]
        };
        let compressed = rows > 0 && matches!(self.compression, Compression::Deflate { .. });
        self.file.flush().map_err(self.hdf5(what()))?;
        let before = file_len(self.path)?;
        let mut builder = group.new_dataset::<T>().shape(&shape);
        if let (true, Compression::Deflate { level }) = (compressed, self.compression) {
            let chunk: Vec<usize> = if cols == 0 {
                vec![rows.min(CHUNK_ROWS)]
            } else {
                vec![rows.min(CHUNK_ROWS), cols]
            };
            builder = builder.chunk(&chunk).shuffle_deflate(level);
        }
        let ds = builder.create(name).map_err(self.hdf5(what()))?;
        // rust-hdf5 refuses to write a 0-length dataset; an unwritten empty one is valid.
        if !data.is_empty() {
            ds.write_raw(data).map_err(self.hdf5(what()))?;
        }
        let (unit_type, unit_value) = fixed_string(unit);
        ds.set_attr_typed("unit", unit_type, unit_value)
            .map_err(self.hdf5(what()))?;
        self.file.flush().map_err(self.hdf5(what()))?;
        let after = file_len(self.path)?;
        let expected = (data.len() * T::element_size()) as u64;
        let grew = after.saturating_sub(before);
        // rust-hdf5 starts each raw-data block on an 8-byte boundary.
        let start = before.next_multiple_of(8);
        let tracked = if compressed {
            after > start
        } else {
            expected > 0 && after.checked_sub(expected) == Some(start)
        };
        if tracked {
            self.ranges.push(start..after);
        }
        self.data_bytes += grew;
        Ok(())
    }
}

impl<const D: usize> Hdf5Series<D> {
    fn paths(dir: &Path, options: Hdf5Options) -> Self {
        let h5 = dir.join(SNAPSHOT_FILE);
        Hdf5Series {
            xmf: dir.join(XDMF_FILE),
            journal: undo_journal::journal_path(&h5),
            layout_path: layout_path_of(&h5),
            h5,
            options,
            layout: Layout::default(),
            steps: Vec::new(),
            connectivity: BTreeSet::new(),
            last_append: AppendStats::default(),
            resume_report: ResumeReport::default(),
        }
    }

    fn check_dimension() -> Result<(), OutputError> {
        if D == 2 || D == 3 {
            Ok(())
        } else {
            Err(OutputError::UnsupportedDimension {
                what: "the HDF5/XDMF writer",
                dimension: D,
            })
        }
    }

    /// Starts a new series in `dir` (created if needed): writes `snapshots.h5` with the run's
    /// attributes as root attributes, replacing any existing file, and an empty
    /// `snapshots.xmf`.
    pub fn create(
        dir: &Path,
        run: &[RunAttribute],
        options: Hdf5Options,
    ) -> Result<Self, OutputError> {
        Self::check_dimension()?;
        check_run_attributes(run)?;
        if let Compression::Deflate { level } = options.compression
            && !(1..=9).contains(&level)
        {
            return Err(OutputError::InvalidName {
                name: format!("deflate level {level}"),
                reason: "the deflate level must be 1 to 9".to_string(),
            });
        }
        std::fs::create_dir_all(dir)
            .map_err(|e| OutputError::io(dir, "create the directory", e))?;
        let mut series = Self::paths(dir, options);
        for stale in [&series.journal, &series.layout_path] {
            match std::fs::remove_file(stale) {
                Ok(()) => {}
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
                Err(e) => return Err(OutputError::io(stale, "delete the stale file", e)),
            }
        }
        let h5 = series.h5.clone();
        let file = H5File::options()
            .locking(FileLocking::Disabled)
            .create(&h5)
            .map_err(|e| OutputError::hdf5(&h5, "create", e))?;
        write_root_attributes(&file, &h5, D, run)?;
        file.create_group("connectivity")
            .map_err(|e| OutputError::hdf5(&h5, "create group connectivity", e))?;
        close(file, &h5, options.durable)?;
        series.layout.committed_len = file_len(&h5)?;
        series.save_layout(&series.layout)?;
        series.write_xdmf()?;
        Ok(series)
    }

    /// Opens an existing series in `dir` to continue it: applies a pending undo journal, reads
    /// the steps in the file, deletes those after `last_kept_step` if given (e.g. the step of
    /// the checkpoint the run restarts from; the deletion is journaled like an append), and
    /// rewrites the XDMF. [`Hdf5Series::resume_report`] tells what was found.
    pub fn resume(
        dir: &Path,
        options: Hdf5Options,
        last_kept_step: Option<u64>,
    ) -> Result<Self, OutputError> {
        Self::check_dimension()?;
        let mut series = Self::paths(dir, options);
        let h5 = series.h5.clone();
        series.resume_report.recovered = series.recover()?;
        let (steps, connectivity) = scan::<D>(&h5)?;
        let len = file_len(&h5)?;
        // The layout file is replaced within each append's journaled transaction, so it matches
        // the HDF5 file unless something else changed one of them; then it is not trusted.
        let loaded = Layout::load(&series.layout_path).filter(|l| l.committed_len == len);
        series.resume_report.layout_known = loaded.is_some();
        let mut layout = loaded.unwrap_or_default();
        let present: BTreeSet<u64> = steps.iter().map(|s| s.step).collect();
        layout.steps.retain(|step, _| present.contains(step));
        layout.connectivity.retain(|n, _| connectivity.contains(n));
        layout.committed_len = len;
        series.layout = layout;
        series.steps = steps;
        series.connectivity = connectivity;

        let dropped: Vec<u64> = match last_kept_step {
            Some(last) => series
                .steps
                .iter()
                .map(|s| s.step)
                .filter(|&s| s > last)
                .collect(),
            None => Vec::new(),
        };
        if !dropped.is_empty() {
            series.delete_steps(&dropped)?;
        }
        series.resume_report.dropped_steps = dropped;
        series.save_layout(&series.layout)?;
        series.write_xdmf()?;
        Ok(series)
    }

    /// Deletes the groups of `dropped` in one journaled session. Their data is journaled as well
    /// (the deletion frees it for reuse).
    fn delete_steps(&mut self, dropped: &[u64]) -> Result<(), OutputError> {
        let mut kept = self.layout.clone();
        for step in dropped {
            kept.steps.remove(step);
        }
        let journal_bytes = self.begin(&kept)?;
        let h5 = self.h5.clone();
        let result = (|| {
            let file = open_for_append(&h5)?;
            let deleted = dropped.iter().try_for_each(|&step| {
                let name = step_name(step);
                file.delete_group(&name)
                    .map_err(|e| OutputError::hdf5(&h5, format!("delete group {name}"), e))
            });
            if let Err(e) = deleted {
                // Rolled back by `finish`; an implicit drop would report a corrupt file.
                let _ = file.close_no_sync();
                return Err(e);
            }
            close(file, &h5, self.options.durable)?;
            kept.committed_len = file_len(&h5)?;
            self.save_layout(&kept)
        })();
        self.finish(result, dropped.first().copied().unwrap_or(0))?;
        self.layout = kept;
        self.steps.retain(|s| !dropped.contains(&s.step));
        self.last_append = AppendStats {
            data_bytes: 0,
            journal_bytes,
            file_len: self.layout.committed_len,
        };
        Ok(())
    }

    /// Writes the undo journal for a session on the committed file, with `layout`'s raw data
    /// left out. Returns the journal's pre-image size.
    ///
    /// A journal still there from an earlier failed rollback is applied first: writing a new
    /// one over it would lose the only pre-image of the committed file.
    fn begin(&self, layout: &Layout) -> Result<u64, OutputError> {
        self.recover()?;
        let len = self.layout.committed_len;
        undo_journal::capture(
            &self.h5,
            &self.journal,
            len,
            &layout.metadata_ranges(len),
            &self.layout_path,
            self.options.durable,
        )
    }

    /// Applies a pending undo journal to the HDF5 file and the layout file.
    fn recover(&self) -> Result<bool, OutputError> {
        undo_journal::recover(
            &self.h5,
            &self.journal,
            &self.layout_path,
            self.options.durable,
        )
    }

    /// Commits a session that returned `result` (deletes the journal), or rolls it back.
    fn finish<T>(&self, result: Result<T, OutputError>, step: u64) -> Result<T, OutputError> {
        let result = result.and_then(|v| {
            undo_journal::discard(&self.journal)?;
            Ok(v)
        });
        let Err(write_error) = result else {
            return result;
        };
        match self.recover() {
            Ok(_) => Err(write_error),
            Err(rollback_error) => Err(OutputError::RollbackFailed {
                path: self.h5.clone(),
                step,
                write_error: Box::new(write_error),
                rollback_error: Box::new(rollback_error),
                journal: self.journal.clone(),
            }),
        }
    }

    /// Appends a snapshot as the group `step_<step>` and rewrites the XDMF.
    ///
    /// Steps must increase. If writing the HDF5 file or the layout file fails, both are rolled
    /// back to the earlier steps and the error returned. An error about `snapshots.xmf` means
    /// the step is committed (it is in [`Hdf5Series::steps`]) and only the XDMF is stale; the
    /// next append rewrites it.
    pub fn append(&mut self, snapshot: &SnapshotView<'_, D>) -> Result<(), OutputError> {
        snapshot.validate()?;
        if let Some(last) = self.steps.last()
            && snapshot.step <= last.step
        {
            return Err(OutputError::StepNotIncreasing {
                path: self.h5.clone(),
                step: snapshot.step,
                last: last.step,
            });
        }
        let n = snapshot.len();
        if i32::try_from(n).is_err() {
            return Err(OutputError::InvalidSnapshot {
                step: snapshot.step,
                detail: format!("{n} particles is more than the XDMF connectivity can index"),
            });
        }
        let new_count = !self.connectivity.contains(&n);
        let journal_bytes = self.begin(&self.layout)?;
        let written = self.write_step(snapshot, new_count).and_then(
            |(step_ranges, connectivity_ranges, data_bytes)| {
                let mut layout = self.layout.clone();
                layout.committed_len = file_len(&self.h5)?;
                layout.steps.insert(snapshot.step, step_ranges);
                if let Some(ranges) = connectivity_ranges {
                    layout.connectivity.insert(n, ranges);
                }
                self.save_layout(&layout)?;
                Ok((layout, data_bytes))
            },
        );
        let (layout, data_bytes) = self.finish(written, snapshot.step)?;

        self.layout = layout;
        self.connectivity.insert(n);
        self.steps.push(StepInfo {
            step: snapshot.step,
            time: snapshot.time,
            count: n,
            extra: snapshot.extra.iter().map(|f| f.name.to_string()).collect(),
        });
        self.last_append = AppendStats {
            data_bytes,
            journal_bytes,
            file_len: self.layout.committed_len,
        };
        self.write_xdmf()
    }

    /// The HDF5 part of an append; returns the raw-data ranges of the step and of a new
    /// connectivity dataset, and the bytes of data written.
    #[allow(clippy::type_complexity)]
    fn write_step(
        &self,
        snap: &SnapshotView<'_, D>,
        new_count: bool,
    ) -> Result<(Vec<Range<u64>>, Option<Vec<Range<u64>>>, u64), OutputError> {
        let mut s = Session {
            file: open_for_append(&self.h5)?,
            path: &self.h5,
            compression: self.options.compression,
            ranges: Vec::new(),
            data_bytes: 0,
        };
        match Self::write_step_data(&mut s, snap, new_count) {
            Ok((step_ranges, connectivity_ranges)) => {
                let data_bytes = s.data_bytes;
                close(s.file, &self.h5, self.options.durable)?;
                Ok((step_ranges, connectivity_ranges, data_bytes))
            }
            Err(e) => {
                // Close explicitly and drop the close error: the append is rolled back from
                // its journal by the caller, and an implicit drop would print rust-hdf5's
                // "the file may be incomplete or corrupt" although it will not be.
                let _ = s.file.close_no_sync();
                Err(e)
            }
        }
    }

    /// The datasets of one step, written in session `s`; returns the raw-data ranges of the
    /// step and of a new connectivity dataset.
    #[allow(clippy::type_complexity)]
    fn write_step_data(
        s: &mut Session<'_>,
        snap: &SnapshotView<'_, D>,
        new_count: bool,
    ) -> Result<(Vec<Range<u64>>, Option<Vec<Range<u64>>>), OutputError> {
        let n = snap.len();
        let name = step_name(snap.step);
        let group = s
            .file
            .create_group(&name)
            .map_err(s.hdf5(format!("create group {name}")))?;
        group
            .set_attr_numeric("time", &snap.time)
            .map_err(s.hdf5(format!("write attribute {name}/time")))?;
        group
            .set_attr_numeric("step", &snap.step)
            .map_err(s.hdf5(format!("write attribute {name}/step")))?;
        s.dataset(
            &group,
            "position",
            n,
            D,
            snap.position.as_flattened(),
            POSITION_UNIT,
        )?;
        s.dataset(
            &group,
            "velocity",
            n,
            D,
            snap.velocity.as_flattened(),
            VELOCITY_UNIT,
        )?;
        s.dataset(&group, "density", n, 0, snap.density, DENSITY_UNIT)?;
        s.dataset(&group, "pressure", n, 0, snap.pressure, PRESSURE_UNIT)?;
        s.dataset(&group, "phase", n, 0, snap.phase, DIMENSIONLESS)?;
        s.dataset(&group, "kind", n, 0, snap.kind, DIMENSIONLESS)?;
        s.dataset(&group, "id", n, 0, snap.id, DIMENSIONLESS)?;
        for field in snap.extra {
            s.dataset(&group, field.name, n, 0, field.values, field.unit)?;
        }
        let step_ranges = std::mem::take(&mut s.ranges);
        let connectivity_ranges = if new_count {
            let conn = s
                .file
                .root_group()
                .group("connectivity")
                .map_err(s.hdf5("open group connectivity".to_string()))?;
            // n fits in i32 (checked by the caller).
            let indices: Vec<i32> = (0..n as i32).collect();
            s.dataset(&conn, &format!("n_{n}"), n, 0, &indices, DIMENSIONLESS)?;
            Some(std::mem::take(&mut s.ranges))
        } else {
            None
        };
        Ok((step_ranges, connectivity_ranges))
    }

    fn write_xdmf(&self) -> Result<(), OutputError> {
        let steps: Vec<XdmfStep> = self
            .steps
            .iter()
            .map(|s| XdmfStep {
                group: step_name(s.step),
                time: s.time,
                count: s.count,
                extra: s.extra.clone(),
            })
            .collect();
        // Atomic but not flushed to disk: after an operating-system crash `resume` rewrites it.
        write_xdmf(&self.xmf, SNAPSHOT_FILE, D, &steps, false)
    }

    fn save_layout(&self, layout: &Layout) -> Result<(), OutputError> {
        let text = layout.render();
        super::atomic::write_atomically_with(&self.layout_path, self.options.durable, |w| {
            w.write_all(text.as_bytes())
        })
    }

    /// The steps in the file, in order.
    pub fn steps(&self) -> &[StepInfo] {
        &self.steps
    }

    /// The HDF5 file (`<dir>/snapshots.h5`).
    pub fn h5_path(&self) -> &Path {
        &self.h5
    }

    /// The XDMF file (`<dir>/snapshots.xmf`).
    pub fn xdmf_path(&self) -> &Path {
        &self.xmf
    }

    /// Costs of the last successful append.
    pub fn last_append(&self) -> AppendStats {
        self.last_append
    }

    /// What [`Hdf5Series::resume`] found (all false and empty for a created series).
    pub fn resume_report(&self) -> &ResumeReport {
        &self.resume_report
    }
}

/// Writes the format attributes and the run attributes at the root of a new file.
fn write_root_attributes(
    file: &H5File,
    h5: &Path,
    dimension: usize,
    run: &[RunAttribute],
) -> Result<(), OutputError> {
    let failed = |name: &str| {
        let action = format!("write root attribute {name}");
        move |e: rust_hdf5::Hdf5Error| OutputError::hdf5(h5, action, e)
    };
    let text = |name: &str, value: &str| {
        let (ty, bytes) = fixed_string(value);
        file.set_attr_typed(name, ty, bytes).map_err(failed(name))
    };
    text("format", FORMAT_NAME)?;
    file.set_attr_numeric("format_version", &FORMAT_VERSION)
        .map_err(failed("format_version"))?;
    file.set_attr_numeric("dimension", &(dimension as u64))
        .map_err(failed("dimension"))?;
    text("time.unit", TIME_UNIT)?;
    for a in run {
        let name = a.name.as_str();
        match &a.value {
            AttrValue::F64(v) => file.set_attr_numeric(name, v).map_err(failed(name))?,
            AttrValue::I64(v) => file.set_attr_numeric(name, v).map_err(failed(name))?,
            AttrValue::U64(v) => file.set_attr_numeric(name, v).map_err(failed(name))?,
            AttrValue::F64Array(v) => file.set_attr_array_numeric(name, v).map_err(failed(name))?,
            AttrValue::Text(v) => text(name, v)?,
        }
        if !a.unit.is_empty() {
            text(&format!("{name}.unit"), &a.unit)?;
        }
    }
    Ok(())
}

/// Reads the steps and connectivity counts of an existing snapshot file of dimension `D`.
fn scan<const D: usize>(h5: &Path) -> Result<(Vec<StepInfo>, BTreeSet<usize>), OutputError> {
    let file = open_for_reading(h5)?;
    let not_ours = |detail: String| OutputError::NotASnapshotFile {
        path: h5.to_path_buf(),
        detail,
    };
    let format = file
        .attr("format")
        .and_then(|a| a.read_string())
        .map_err(|e| not_ours(format!("no format attribute ({e})")))?;
    if format != FORMAT_NAME {
        return Err(not_ours(format!(
            "format is {format:?}, not {FORMAT_NAME:?}"
        )));
    }
    let version: u64 = file
        .attr("format_version")
        .and_then(|a| a.read_numeric())
        .map_err(|e| not_ours(format!("no format_version attribute ({e})")))?;
    if version != FORMAT_VERSION {
        return Err(not_ours(format!(
            "format version {version} is not supported (this build reads {FORMAT_VERSION})"
        )));
    }
    let dimension: u64 = file
        .attr("dimension")
        .and_then(|a| a.read_numeric())
        .map_err(|e| not_ours(format!("no dimension attribute ({e})")))?;
    if dimension != D as u64 {
        return Err(not_ours(format!(
            "it holds {dimension}-dimensional particles, not {D}-dimensional ones"
        )));
    }
    let mut datasets: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for full in file.dataset_names() {
        if let Some((group, name)) = full.trim_start_matches('/').split_once('/') {
            datasets
                .entry(group.to_string())
                .or_default()
                .push(name.to_string());
        }
    }
    let root = file.root_group();
    let groups = root
        .group_names()
        .map_err(|e| OutputError::hdf5(h5, "list groups", e))?;
    let mut steps = Vec::new();
    for g in groups {
        let Some(step) = parse_step_name(&g) else {
            continue;
        };
        let group = root
            .group(&g)
            .map_err(|e| OutputError::hdf5(h5, format!("open group {g}"), e))?;
        let time: f64 = group
            .attr("time")
            .and_then(|a| a.read_numeric())
            .map_err(|e| OutputError::hdf5(h5, format!("read attribute {g}/time"), e))?;
        let shape = file
            .dataset(&format!("{g}/position"))
            .map(|d| d.shape())
            .map_err(|e| OutputError::hdf5(h5, format!("open dataset {g}/position"), e))?;
        let count = shape.first().copied().unwrap_or(0);
        let extra = datasets
            .get(&g)
            .map(|names| {
                names
                    .iter()
                    .filter(|n| !STANDARD_FIELDS.contains(&n.as_str()))
                    .cloned()
                    .collect()
            })
            .unwrap_or_default();
        steps.push(StepInfo {
            step,
            time,
            count,
            extra,
        });
    }
    steps.sort_by_key(|s| s.step);
    let connectivity = datasets
        .get("connectivity")
        .map(|names| {
            names
                .iter()
                .filter_map(|n| n.strip_prefix("n_")?.parse().ok())
                .collect()
        })
        .unwrap_or_default();
    Ok((steps, connectivity))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::output::crc64::crc64;
    use crate::output::snapshot::ScalarField;

    /// Owned arrays of a test snapshot.
    struct Owned {
        step: u64,
        pos: Vec<[f64; 2]>,
        vel: Vec<[f64; 2]>,
        rho: Vec<f64>,
        p: Vec<f64>,
        phase: Vec<u8>,
        kind: Vec<u8>,
        id: Vec<u64>,
        sat: Vec<f64>,
    }

    impl Owned {
        fn new(n: usize, step: u64) -> Self {
            let f = |i: usize, k: f64| (i as f64 * 0.37 + step as f64 * k).sin();
            Owned {
                step,
                pos: (0..n).map(|i| [f(i, 1.0), f(i, 2.0)]).collect(),
                vel: (0..n).map(|i| [f(i, 3.0), f(i, 4.0)]).collect(),
                rho: (0..n).map(|i| 1000.0 + f(i, 5.0)).collect(),
                p: (0..n).map(|i| f(i, 6.0) * 1e5).collect(),
                phase: (0..n).map(|i| (i % 2) as u8).collect(),
                kind: (0..n).map(|i| (i % 3) as u8).collect(),
                id: (0..n).map(|i| i as u64 * 7 + step).collect(),
                sat: (0..n).map(|i| f(i, 7.0)).collect(),
            }
        }
    }

    fn with_view<R>(o: &Owned, f: impl FnOnce(&SnapshotView<'_, 2>) -> R) -> R {
        let extra = [ScalarField {
            name: "saturation",
            unit: "1",
            values: &o.sat,
        }];
        f(&SnapshotView {
            time: o.step as f64 * 1e-3,
            step: o.step,
            position: &o.pos,
            velocity: &o.vel,
            density: &o.rho,
            pressure: &o.p,
            phase: &o.phase,
            kind: &o.kind,
            id: &o.id,
            extra: &extra,
        })
    }

    fn options(compression: Compression) -> Hdf5Options {
        Hdf5Options {
            compression,
            durable: false,
        }
    }

    fn range_hashes(path: &Path, layout: &Layout) -> Vec<(Range<u64>, u64)> {
        let bytes = std::fs::read(path).unwrap();
        layout
            .raw_ranges()
            .into_iter()
            .map(|r| (r.clone(), crc64(&bytes[r.start as usize..r.end as usize])))
            .collect()
    }

    /// The raw-data ranges the series records are never rewritten by later appends, and for
    /// uncompressed data they cover all of it.
    #[test]
    fn recorded_raw_data_is_never_rewritten() {
        for compression in [Compression::None, Compression::Deflate { level: 1 }] {
            let dir = tempfile::tempdir().unwrap();
            let mut s = Hdf5Series::<2>::create(dir.path(), &[], options(compression)).unwrap();
            let mut seen: Vec<(Range<u64>, u64)> = Vec::new();
            for (k, n) in [500usize, 0, 700, 500, 3, 900].into_iter().enumerate() {
                let o = Owned::new(n, k as u64);
                with_view(&o, |v| s.append(v)).unwrap();
                let now = range_hashes(s.h5_path(), &s.layout);
                for old in &seen {
                    let bytes = std::fs::read(s.h5_path()).unwrap();
                    let r = &old.0;
                    assert_eq!(
                        crc64(&bytes[r.start as usize..r.end as usize]),
                        old.1,
                        "{compression:?}: range {r:?} changed by step {k}"
                    );
                }
                seen = now;
                let stats = s.last_append();
                assert!(
                    stats.journal_bytes < 64 * 1024,
                    "{compression:?}: {stats:?}"
                );
                if compression == Compression::None {
                    // 7 standard fields + 1 extra: 66 bytes a particle (connectivity is recorded apart).
                    let recorded: u64 = s.layout.steps[&(k as u64)]
                        .iter()
                        .map(|r| r.end - r.start)
                        .sum();
                    assert_eq!(recorded, 66 * n as u64);
                }
            }
        }
    }

    /// A crash at any point of an append — any mix of the old and new bytes, any length —
    /// followed by recovery gives back the file of the earlier steps, byte for byte.
    #[test]
    fn torn_appends_are_rolled_back_exactly() {
        for compression in [Compression::None, Compression::Deflate { level: 1 }] {
            let dir = tempfile::tempdir().unwrap();
            let mut s = Hdf5Series::<2>::create(dir.path(), &[], options(compression)).unwrap();
            for (k, n) in [300usize, 0, 400, 300, 50, 60, 70, 80, 90, 100]
                .into_iter()
                .enumerate()
            {
                let o = Owned::new(n, k as u64);
                with_view(&o, |v| s.append(v)).unwrap();
            }
            let before = std::fs::read(s.h5_path()).unwrap();
            let layout_before = std::fs::read(&s.layout_path).unwrap();
            let o = Owned::new(1000, 100);
            s.begin(&s.layout).unwrap();
            with_view(&o, |v| s.write_step(v, true)).unwrap();
            // The append had also replaced the layout file when it died.
            std::fs::write(&s.layout_path, b"pfsph-hdf5-layout 1\nlength 0\n").unwrap();
            let after = std::fs::read(s.h5_path()).unwrap();
            assert!(after.len() > before.len());
            let changed: Vec<usize> = (0..before.len())
                .filter(|&i| before[i] != after[i])
                .collect();
            assert!(!changed.is_empty());
            let mut rng = 0x2545_f491_4f6c_dd1du64;
            for trial in 0..40 {
                let mut torn = after.clone();
                for &i in &changed {
                    rng ^= rng << 13;
                    rng ^= rng >> 7;
                    rng ^= rng << 17;
                    if (rng >> (trial % 7)) & 1 == 0 {
                        torn[i] = before[i];
                    }
                }
                let cut = before.len() + (after.len() - before.len()) * trial / 39;
                torn.truncate(cut);
                std::fs::write(s.h5_path(), &torn).unwrap();
                let journal = undo_journal::journal_path(s.h5_path());
                let saved = std::fs::read(&journal).unwrap();
                assert!(recover_snapshot_file(s.h5_path()).unwrap());
                assert!(
                    std::fs::read(s.h5_path()).unwrap() == before,
                    "{compression:?}: trial {trial} not restored"
                );
                assert_eq!(std::fs::read(&s.layout_path).unwrap(), layout_before);
                std::fs::write(&journal, saved).unwrap();
            }
            std::fs::remove_file(undo_journal::journal_path(s.h5_path())).unwrap();
            // The file is still a good series: reopen it and keep appending.
            let mut s = Hdf5Series::<2>::resume(dir.path(), options(compression), None).unwrap();
            assert!(s.resume_report().layout_known);
            assert_eq!(s.steps().len(), 10);
            let o = Owned::new(10, 200);
            with_view(&o, |v| s.append(v)).unwrap();
        }
    }
}
