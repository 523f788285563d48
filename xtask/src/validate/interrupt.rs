//! Interrupting a sweep without losing a point's steps or orphaning its run.
//!
//! Each point is a `pfsph run` child, which on SIGINT or SIGTERM writes a checkpoint of the
//! state at the signal and exits with status 130; the next sweep continues it from there.
//! A Ctrl-C at a terminal reaches the children itself (they are in its process group), but
//! a signal sent to the sweep alone (`kill <pid>`, a batch system's SIGTERM) would end the
//! sweep and leave its runs going unsupervised, and a second sweep started over the same
//! folder would then resume a run that is still writing. So during the sweep the first
//! SIGINT or SIGTERM is caught ([`Interrupt::arm`]): the sweep forwards SIGTERM to each
//! running point ([`forward`]), starts no new one, and ends once they have checkpointed,
//! saying how to continue. A second signal, or one after the sweep's runs have ended
//! ([`Interrupt::disarm`]), ends the process at once, as without the handler.
//!
//! A point's folder is also locked while a sweep runs it ([`PointLock`]): a second sweep
//! over the same folder (a rerun while the first is still going) stops with an error naming
//! the process instead of resuming a run that is still writing.

use anyhow::{Context, Result, bail};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Child;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// Exit status of the sweep when a second signal ends it at once (128 + SIGINT's 2, the
/// shell's convention for an interrupted process).
const EXIT_AT_ONCE: i32 = 130;

/// Whether the sweep has been asked to stop (shared by its workers).
#[derive(Clone, Debug)]
pub struct Interrupt {
    requested: Arc<AtomicBool>,
}

impl Interrupt {
    /// Catch the first SIGINT or SIGTERM from now on; a second one exits at once.
    pub fn arm() -> Result<Self> {
        let requested = Arc::new(AtomicBool::new(false));
        for sig in signal_hook::consts::TERM_SIGNALS {
            // Registered first, so it sees the flag as it was before this signal: set
            // already means this is the second signal.
            signal_hook::flag::register_conditional_shutdown(
                *sig,
                EXIT_AT_ONCE,
                Arc::clone(&requested),
            )
            .context("installing the sweep's signal handler")?;
            signal_hook::flag::register(*sig, Arc::clone(&requested))
                .context("installing the sweep's signal handler")?;
        }
        Ok(Self { requested })
    }

    /// Whether a signal has asked the sweep to stop.
    pub fn requested(&self) -> bool {
        self.requested.load(Ordering::SeqCst)
    }

    /// From now on a signal ends the process at once (the sweep's runs have ended).
    pub fn disarm(&self) {
        self.requested.store(true, Ordering::SeqCst);
    }
}

/// Ask the running point `child` to checkpoint and stop: SIGTERM, which `pfsph run` answers
/// as it does Ctrl-C. Where there are no signals (not Unix), the child is killed; it then
/// continues from its last periodic checkpoint.
pub fn forward(child: &mut Child) {
    #[cfg(unix)]
    {
        if let Ok(pid) = libc::pid_t::try_from(child.id()) {
            // SAFETY: kill(2) with a child's pid and a valid signal number has no memory
            // effects; a child that has already exited (and not been reaped) ignores it.
            unsafe {
                libc::kill(pid, libc::SIGTERM);
            }
        }
    }
    #[cfg(not(unix))]
    {
        let _ = child.kill();
    }
}

/// Name of a point folder's lock file, which holds the running sweep's process id.
pub const LOCK: &str = "running.pid";

/// The lock on a point folder, held while a sweep runs the point; removed when dropped.
#[derive(Debug)]
pub struct PointLock {
    path: PathBuf,
}

impl PointLock {
    /// Lock point `name`'s folder `dir`. A lock left by a process that is no longer running
    /// (a sweep killed with SIGKILL, a machine restart) is taken over; one held by a running
    /// process is an error that names it.
    pub fn acquire(dir: &Path, name: &str) -> Result<Self> {
        let path = dir.join(LOCK);
        for _ in 0..2 {
            match std::fs::OpenOptions::new()
                .write(true)
                .create_new(true)
                .open(&path)
            {
                Ok(mut f) => {
                    writeln!(f, "{}", std::process::id())
                        .with_context(|| format!("writing {}", path.display()))?;
                    return Ok(Self { path });
                }
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                    let holder = std::fs::read_to_string(&path)
                        .ok()
                        .and_then(|t| t.trim().parse::<u32>().ok());
                    if let Some(pid) = holder.filter(|p| is_running(*p)) {
                        bail!(
                            "{name}: another sweep (process {pid}) is running this point: its lock is {}; wait for it to end or stop it (kill -TERM {pid}: its runs checkpoint), then run this command again (if process {pid} is not a sweep, remove the lock)",
                            path.display()
                        );
                    }
                    // Stale (or unreadable, from a crash mid-write): taken over.
                    std::fs::remove_file(&path)
                        .with_context(|| format!("removing the stale lock {}", path.display()))?;
                }
                Err(e) => {
                    return Err(e).with_context(|| format!("creating the lock {}", path.display()));
                }
            }
        }
        bail!(
            "{name}: could not lock the point: {} keeps reappearing (another sweep starting at the same time?)",
            path.display()
        )
    }
}

impl Drop for PointLock {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.path);
    }
}

/// Whether process `pid` is running (on Unix, kill(pid, 0); elsewhere assumed not, so a
/// lock is only advisory there).
fn is_running(pid: u32) -> bool {
    #[cfg(unix)]
    {
        let Ok(p) = libc::pid_t::try_from(pid) else {
            return false;
        };
        if p <= 0 {
            return false;
        }
        // SAFETY: kill(2) with signal 0 sends nothing; it only checks that the process exists.
        let r = unsafe { libc::kill(p, 0) };
        r == 0 || std::io::Error::last_os_error().raw_os_error() == Some(libc::EPERM)
    }
    #[cfg(not(unix))]
    {
        let _ = pid;
        false
    }
}

#[cfg(all(test, unix))]
mod tests {
    use super::*;
    use crate::validate::test_dir;
    use std::io::{BufRead, BufReader};
    use std::process::{Command, Stdio};

    #[test]
    fn a_forwarded_signal_reaches_the_child_as_sigterm() {
        // A child that says it is ready once its TERM trap is set, and exits 130 on TERM
        // (as `pfsph run` does after its checkpoint) or 0 if no signal comes in 20 s.
        let mut child = Command::new("sh")
            .args([
                "-c",
                "trap 'exit 130' TERM; echo ready; i=0; while [ $i -lt 200 ]; do sleep 0.1; i=$((i+1)); done; exit 0",
            ])
            .stdout(Stdio::piped())
            .spawn()
            .unwrap();
        let mut line = String::new();
        BufReader::new(child.stdout.take().unwrap())
            .read_line(&mut line)
            .unwrap();
        assert_eq!(line.trim(), "ready");
        forward(&mut child);
        assert_eq!(child.wait().unwrap().code(), Some(130));
    }

    #[test]
    fn a_point_held_by_a_running_sweep_is_refused_and_a_stale_lock_taken_over() {
        let d = test_dir("lock_held");
        let lock = PointLock::acquire(&d, "logM+2.0_logCa-2.5").unwrap();
        let pid = std::process::id();
        assert_eq!(
            std::fs::read_to_string(d.join(LOCK)).unwrap().trim(),
            pid.to_string()
        );
        // This process is running, so a second lock on the folder is refused.
        let e = PointLock::acquire(&d, "logM+2.0_logCa-2.5").unwrap_err();
        assert_eq!(
            e.to_string(),
            format!(
                "logM+2.0_logCa-2.5: another sweep (process {pid}) is running this point: its lock is {}; wait for it to end or stop it (kill -TERM {pid}: its runs checkpoint), then run this command again (if process {pid} is not a sweep, remove the lock)",
                d.join(LOCK).display()
            )
        );
        drop(lock);
        assert!(!d.join(LOCK).exists());
        // A lock left by a process that has ended is taken over.
        let mut ended = Command::new("true").spawn().unwrap();
        let dead = ended.id();
        ended.wait().unwrap();
        std::fs::write(d.join(LOCK), format!("{dead}\n")).unwrap();
        let lock = PointLock::acquire(&d, "p").unwrap();
        assert_eq!(
            std::fs::read_to_string(d.join(LOCK)).unwrap().trim(),
            pid.to_string()
        );
        drop(lock);
        // So is one that holds no process id (a crash while it was written).
        std::fs::write(d.join(LOCK), "").unwrap();
        drop(PointLock::acquire(&d, "p").unwrap());
        std::fs::remove_dir_all(&d).unwrap();
    }
}
