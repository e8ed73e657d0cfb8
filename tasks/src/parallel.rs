//! Independent jobs on every core: a smol executor hands each job to its blocking pool,
//! at most one job per core, and the results come back in the order the jobs were given.
//!
//! The number of jobs run at once is [`workers`]: the environment variable
//! `DEFT_WORKERS` (a whole number, at least 1) when it is set, else the machine's
//! available parallelism. Results never depend on it (each job is independent and
//! seeded), which `tests/determinism.rs` checks by running with 1 and 2 workers.

use std::sync::Arc;

/// The environment variable that sets how many jobs run at once.
pub const WORKERS_VAR: &str = "DEFT_WORKERS";

/// How many jobs [`map_in_order`] runs at once: `DEFT_WORKERS` if it holds a whole
/// number of at least 1, else the available parallelism (1 if that is unknown).
pub fn workers() -> usize {
    workers_from(std::env::var(WORKERS_VAR).ok().as_deref())
}

/// [`workers`] for a given value of `DEFT_WORKERS` (`None`: unset). A value that is not
/// a whole number of at least 1 is ignored.
pub fn workers_from(var: Option<&str>) -> usize {
    var.and_then(|v| v.trim().parse::<usize>().ok())
        .filter(|&n| n >= 1)
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
}

/// Runs `work` on every job, at most one job per core at a time, and returns the
/// results in the order of `jobs`. `done` is called once per finished job, in that
/// order (a progress bar).
pub fn map_in_order<T, R, F>(jobs: Vec<T>, work: F, mut done: impl FnMut()) -> Vec<R>
where
    T: Send + 'static,
    R: Send + 'static,
    F: Fn(T) -> R + Send + Sync + 'static,
{
    let permits = Arc::new(smol::lock::Semaphore::new(workers()));
    let work = Arc::new(work);
    smol::block_on(async {
        let tasks: Vec<_> = jobs
            .into_iter()
            .map(|job| {
                let permits = permits.clone();
                let work = work.clone();
                smol::spawn(async move {
                    let _permit = permits.acquire_arc().await;
                    smol::unblock(move || work(job)).await
                })
            })
            .collect();
        let mut results = Vec::with_capacity(tasks.len());
        for task in tasks {
            results.push(task.await);
            done();
        }
        results
    })
}

#[cfg(test)]
mod tests {
    use super::{map_in_order, workers_from};

    #[test]
    fn the_worker_count_comes_from_deft_workers_when_it_is_a_whole_number() {
        let default = std::thread::available_parallelism().map_or(1, |n| n.get());
        assert_eq!(workers_from(Some("1")), 1);
        assert_eq!(workers_from(Some(" 7 ")), 7);
        assert_eq!(workers_from(Some("0")), default);
        assert_eq!(workers_from(Some("many")), default);
        assert_eq!(workers_from(None), default);
    }

    #[test]
    fn results_keep_the_order_of_the_jobs_and_each_job_is_counted() {
        let mut finished = 0;
        let squares = map_in_order((0..50u64).collect(), |x| x * x, || finished += 1);
        assert_eq!(squares, (0..50u64).map(|x| x * x).collect::<Vec<_>>());
        assert_eq!(finished, 50);
    }
}
