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

use anyhow::{Context, Result};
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

#[cfg(all(test, unix))]
mod tests {
    use super::*;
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
}
