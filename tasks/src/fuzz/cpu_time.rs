//! The processor time the calling thread has used: what the fuzz harness's time limits
//! are measured in.
//!
//! Wall-clock time judges the scheduler as much as the code: on a machine whose cores are
//! shared (a long fuzz run beside a build, or a CI runner with neighbours) a case that
//! takes 30 ms of work can wait a second for a core, and a wall-clock limit reports it as
//! slow. A thread's processor time counts only the work the case did, so the limits mean
//! the same on a busy machine as on an idle one, where the two are equal.

use std::time::Duration;

/// Processor time used by the calling thread since it started.
#[cfg(unix)]
pub fn thread_cpu_time() -> Duration {
    let mut now = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `now` is a valid, writable timespec, and CLOCK_THREAD_CPUTIME_ID is a
    // clock every supported unix provides; the call only writes `now`.
    let status = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut now) };
    if status != 0 {
        return fallback();
    }
    Duration::new(now.tv_sec as u64, now.tv_nsec as u32)
}

/// Processor time used by the calling thread, where the platform cannot tell it apart
/// from wall-clock time: time since the first call on this thread.
#[cfg(not(unix))]
pub fn thread_cpu_time() -> Duration {
    fallback()
}

/// Wall-clock time since this thread first asked.
fn fallback() -> Duration {
    thread_local! {
        static STARTED: std::time::Instant = std::time::Instant::now();
    }
    STARTED.with(std::time::Instant::elapsed)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn work_advances_the_clock_and_sleeping_does_not() {
        // Spin until the thread has used 20 ms of processor time. On a loaded machine
        // that takes longer than 20 ms of wall time, so the bound is on the wall time
        // (a processor clock that never advanced would hit it), not on the share the
        // scheduler happened to give.
        let before = thread_cpu_time();
        let mut x = 1u64;
        let started = std::time::Instant::now();
        let mut busy = Duration::ZERO;
        while busy < Duration::from_millis(20) && started.elapsed() < Duration::from_secs(20) {
            for _ in 0..10_000 {
                x = std::hint::black_box(x.wrapping_mul(6364136223846793005).wrapping_add(1));
            }
            busy = thread_cpu_time() - before;
        }
        assert!(busy >= Duration::from_millis(20), "{busy:?}");
        let before = thread_cpu_time();
        std::thread::sleep(Duration::from_millis(100));
        let idle = thread_cpu_time() - before;
        assert!(idle < Duration::from_millis(50), "{idle:?}");
    }
}
