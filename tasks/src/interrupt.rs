//! SIGINT and SIGTERM as a request to stop: once [`install`]ed, a signal sets a flag that
//! the control loop reads each tick ([`received`]); the run then ends as
//! `Outcome::Interrupted`, its trace file is finished and its summary printed, and
//! `deft` exits with 128 + the signal's number (130 for SIGINT, 143 for SIGTERM). A
//! second SIGINT or SIGTERM while the first is handled ends the process at once.

use std::sync::Arc;
use std::sync::OnceLock;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use signal_hook::consts::{SIGINT, SIGTERM};

/// The signal received (0: none yet), shared with the handlers.
fn flag() -> &'static Arc<AtomicUsize> {
    static FLAG: OnceLock<Arc<AtomicUsize>> = OnceLock::new();
    FLAG.get_or_init(|| Arc::new(AtomicUsize::new(0)))
}

/// Replaces the default action of SIGINT and SIGTERM (end the process) by setting the
/// flag, for the rest of the process. Installing twice is harmless.
pub fn install() {
    static INSTALLED: OnceLock<()> = OnceLock::new();
    INSTALLED.get_or_init(|| {
        let stopping = Arc::new(AtomicBool::new(false));
        for signal in [SIGINT, SIGTERM] {
            // Registration fails only for a forbidden signal; these two are allowed.
            // The conditional shutdown comes first: it sees `stopping` as it was before
            // this signal, so only a second signal ends the process.
            let _ = signal_hook::flag::register_conditional_shutdown(
                signal,
                128 + signal,
                stopping.clone(),
            );
            let _ = signal_hook::flag::register(signal, stopping.clone());
            let _ = signal_hook::flag::register_usize(signal, flag().clone(), signal as usize);
        }
    });
}

/// The signal that asked the process to stop, if one did.
pub fn received() -> Option<i32> {
    match flag().load(Ordering::Relaxed) {
        0 => None,
        signal => i32::try_from(signal).ok(),
    }
}

/// A signal's name as a person reads it (`SIGINT`).
pub fn name(signal: i32) -> String {
    match signal {
        SIGINT => "SIGINT".to_owned(),
        SIGTERM => "SIGTERM".to_owned(),
        n => format!("signal {n}"),
    }
}
