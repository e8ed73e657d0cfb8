//! `Fallback`, `Retry` and `Timeout` through the public API and the `Harness`: the order
//! of their children's start/tick/halt calls, what effort comes out, and the status
//! they report.

mod common;

use common::{MS, Probe, entries, new_log};
use deft_framework::{
    Axis, AxisSet, AxisVector, ControlMode, Effort, Fallback, Harness, Node, Percepts, Retry,
    Status, Timeout,
};

const PERIOD: u64 = 10 * MS;

fn boxed(p: Probe) -> Box<dyn Node> {
    Box::new(p)
}

fn tick(h: &mut Harness<impl Node>) -> deft_framework::Step {
    h.tick(&Percepts::default())
}

/// The axis of every row (all selection rows here) with its velocity.
fn selection_rows(e: &Effort) -> Vec<(Axis, f64)> {
    e.jacobian()
        .iter()
        .zip(e.task_velocity())
        .map(|(j, &v)| {
            let axis = Axis::ALL
                .into_iter()
                .find(|a| {
                    let mut u = AxisVector::zeros();
                    u[a.index()] = 1.0;
                    *j == u
                })
                .expect("a selection row");
            (axis, v)
        })
        .collect()
}

#[test]
fn fallback_moves_on_in_the_same_tick_and_takes_back_the_failed_childs_effort() {
    let log = new_log();
    let float = ControlMode::ForceFloat {
        axes: AxisSet::of(&[Axis::Vz]),
    };
    let fallback = Fallback::new(vec![
        boxed(
            Probe::new("A")
                .axis(Axis::Vx, 1.0)
                .mode(float)
                .fail_after(1)
                .logged(&log),
        ),
        boxed(
            Probe::new("B")
                .axis(Axis::Vy, 2.0)
                .fail_after(0)
                .logged(&log),
        ),
        boxed(
            Probe::new("C")
                .axis(Axis::Wz, 3.0)
                .done_after(1)
                .logged(&log),
        ),
        boxed(Probe::new("D").axis(Axis::Grip, 4.0).logged(&log)),
    ]);
    let mut h = Harness::new(fallback, PERIOD);

    let s0 = tick(&mut h);
    assert_eq!(s0.status, Status::Running);
    assert_eq!(selection_rows(&s0.effort), [(Axis::Vx, 1.0)]);
    assert_eq!(s0.effort.mode(), Some(float));

    // A fails on its second tick and B at once: only C's effort comes out, and A's mode
    // request went with A's rows.
    let s1 = tick(&mut h);
    assert_eq!(s1.status, Status::Running);
    assert_eq!(selection_rows(&s1.effort), [(Axis::Wz, 3.0)]);
    assert_eq!(s1.effort.mode(), None);
    assert_eq!(h.node().active(), 2);

    // C is done: so is the Fallback, and C keeps holding (D is never started).
    let s2 = tick(&mut h);
    assert_eq!(s2.status, Status::Done);
    assert_eq!(selection_rows(&s2.effort), [(Axis::Wz, 3.0)]);
    assert_eq!(tick(&mut h).status, Status::Done);
    h.halt();
    assert_eq!(
        entries(&log),
        [
            "start A @0",
            "tick A @0",
            "tick A @10",
            "halt A @10",
            "start B @10",
            "tick B @10",
            "halt B @10",
            "start C @10",
            "tick C @10",
            "tick C @20",
            "tick C @30",
            "halt C @40",
        ]
    );
}

#[test]
fn fallback_fails_when_its_last_child_fails_and_restarts_from_the_first() {
    let log = new_log();
    let fallback = Fallback::new(vec![
        boxed(Probe::new("A").fail_after(0).logged(&log)),
        boxed(
            Probe::new("B")
                .axis(Axis::Vy, 2.0)
                .fail_after(1)
                .logged(&log),
        ),
    ]);
    let mut h = Harness::new(fallback, PERIOD);
    assert_eq!(tick(&mut h).status, Status::Running);
    let failed = tick(&mut h);
    assert_eq!(failed.status, Status::Failed);
    // The last child's rows stay, as a failing child's do in any combinator.
    assert_eq!(selection_rows(&failed.effort), [(Axis::Vy, 2.0)]);
    h.halt();
    assert_eq!(tick(&mut h).status, Status::Running);
    assert_eq!(h.node().active(), 1);
    assert_eq!(
        entries(&log),
        [
            "start A @0",
            "tick A @0",
            "halt A @0",
            "start B @0",
            "tick B @0",
            "tick B @10",
            "halt B @20",
            "start A @20",
            "tick A @20",
            "halt A @20",
            "start B @20",
            "tick B @20",
        ]
    );
}

#[test]
fn fallback_is_done_with_its_first_child_and_an_empty_one_fails() {
    let log = new_log();
    let fallback = Fallback::new(vec![
        boxed(Probe::new("A").done_after(0).logged(&log)),
        boxed(Probe::new("B").logged(&log)),
    ]);
    let mut h = Harness::new(fallback, PERIOD);
    assert_eq!(tick(&mut h).status, Status::Done);
    assert_eq!(entries(&log), ["start A @0", "tick A @0"]);

    let s = tick(&mut Harness::new(Fallback::new(Vec::new()), PERIOD));
    assert_eq!(s.status, Status::Failed);
    assert!(s.effort.is_empty());
}

#[test]
fn retry_restarts_its_child_in_the_same_tick_up_to_its_attempts() {
    let log = new_log();
    // Fails on the second tick of every attempt.
    let child = Probe::new("A")
        .axis(Axis::Vx, 1.0)
        .fail_after(1)
        .logged(&log);
    let mut h = Harness::new(Retry::new(boxed(child), 3), PERIOD);
    let statuses: Vec<Status> = (0..4).map(|_| tick(&mut h).status).collect();
    assert_eq!(
        statuses,
        [
            Status::Running,
            Status::Running,
            Status::Running,
            Status::Failed
        ]
    );
    assert_eq!(h.node().attempt(), 3);
    // Every tick's effort is the child's rows once: a failed attempt's rows are taken
    // back before the next attempt's first tick adds its own.
    let mut h2 = Harness::new(
        Retry::new(boxed(Probe::new("B").axis(Axis::Vx, 1.0).fail_after(1)), 3),
        PERIOD,
    );
    for _ in 0..4 {
        assert_eq!(selection_rows(&tick(&mut h2).effort), [(Axis::Vx, 1.0)]);
    }
    h.halt();
    assert_eq!(
        entries(&log),
        [
            "start A @0",
            "tick A @0",
            "tick A @10",
            "halt A @10",
            "start A @10",
            "tick A @10",
            "tick A @20",
            "halt A @20",
            "start A @20",
            "tick A @20",
            "tick A @30",
            "halt A @40",
        ]
    );
}

#[test]
fn retry_of_a_child_failing_at_once_spends_its_attempts_within_one_tick() {
    let log = new_log();
    let mut h = Harness::new(
        Retry::new(boxed(Probe::new("A").fail_after(0).logged(&log)), 2),
        PERIOD,
    );
    assert_eq!(tick(&mut h).status, Status::Failed);
    assert_eq!(
        entries(&log),
        [
            "start A @0",
            "tick A @0",
            "halt A @0",
            "start A @0",
            "tick A @0"
        ]
    );
}

#[test]
fn retry_is_done_when_its_child_is_and_starts_counting_afresh() {
    let log = new_log();
    let attempts = std::sync::Arc::new(std::sync::atomic::AtomicUsize::new(0));
    let seen = attempts.clone();
    // Fails on the first attempt's first tick, done on the second attempt's second.
    let child = Probe::new("A")
        .script(move |i, _| {
            if i == 0 {
                let n = seen.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                if n.is_multiple_of(2) {
                    return Status::Failed;
                }
            }
            Status::done_if(i >= 1)
        })
        .logged(&log);
    let mut h = Harness::new(Retry::new(boxed(child), 2), PERIOD);
    assert_eq!(tick(&mut h).status, Status::Running);
    assert_eq!(h.node().attempt(), 2);
    assert_eq!(tick(&mut h).status, Status::Done);
    assert_eq!(tick(&mut h).status, Status::Done);
    h.halt();
    // Started again, the count begins at 1: its first failure is retried again.
    assert_eq!(tick(&mut h).status, Status::Running);
    assert_eq!(h.node().attempt(), 2);
    assert_eq!(Retry::new(boxed(Probe::new("x")), 0).attempt(), 1);
}

#[test]
fn timeout_reports_its_child_until_the_limit_then_fails_halting_it_once() {
    let log = new_log();
    let child = Probe::new("A").axis(Axis::Vx, 1.0).logged(&log);
    let mut h = Harness::new(Timeout::new(boxed(child), 25 * MS), PERIOD);
    let steps: Vec<_> = (0..5).map(|_| tick(&mut h)).collect();
    let statuses: Vec<Status> = steps.iter().map(|s| s.status).collect();
    // Started at 0 with a 25 ms limit: ticks at 0, 10, 20 run the child; 30 is past.
    assert_eq!(
        statuses,
        [
            Status::Running,
            Status::Running,
            Status::Running,
            Status::Failed,
            Status::Failed
        ]
    );
    assert_eq!(selection_rows(&steps[2].effort), [(Axis::Vx, 1.0)]);
    assert!(steps[3].effort.is_empty());
    h.halt();
    assert_eq!(
        entries(&log),
        [
            "start A @0",
            "tick A @0",
            "tick A @10",
            "tick A @20",
            "halt A @30",
        ]
    );
}

#[test]
fn timeout_fails_at_the_limit_instant_and_passes_done_and_failed_through() {
    // A limit of exactly two periods: the tick at 20 ms is at the limit, and fails.
    let mut h = Harness::new(Timeout::new(boxed(Probe::new("A")), 20 * MS), PERIOD);
    let statuses: Vec<Status> = (0..3).map(|_| tick(&mut h).status).collect();
    assert_eq!(statuses, [Status::Running, Status::Running, Status::Failed]);

    let log = new_log();
    let done = Probe::new("D").done_after(1).logged(&log);
    let mut h = Harness::new(Timeout::new(boxed(done), 1000 * MS), PERIOD);
    assert_eq!(tick(&mut h).status, Status::Running);
    assert_eq!(tick(&mut h).status, Status::Done);
    h.halt();
    assert_eq!(
        entries(&log),
        ["start D @0", "tick D @0", "tick D @10", "halt D @20"]
    );

    let mut h = Harness::new(
        Timeout::new(boxed(Probe::new("F").fail_after(0)), 1000 * MS),
        PERIOD,
    );
    assert_eq!(tick(&mut h).status, Status::Failed);
}

#[test]
fn timeout_clock_starts_with_the_timeout_not_the_run() {
    // Inside a Serial, the Timeout starts when its turn comes (at 20 ms here).
    let log = new_log();
    let serial = deft_framework::Serial::new(vec![
        boxed(Probe::new("first").done_after(2)),
        Box::new(Timeout::new(boxed(Probe::new("A").logged(&log)), 15 * MS)),
    ]);
    let mut h = Harness::new(serial, PERIOD);
    let statuses: Vec<Status> = (0..5).map(|_| tick(&mut h).status).collect();
    assert_eq!(
        statuses,
        [
            Status::Running,
            Status::Running,
            Status::Running,
            Status::Running,
            Status::Failed
        ]
    );
    assert_eq!(
        entries(&log),
        ["start A @20", "tick A @20", "tick A @30", "halt A @40"]
    );
}

#[test]
fn needs_are_the_union_of_the_children() {
    let on = |a: Axis| boxed(Probe::new("p").axis(a, 0.0));
    let f = Fallback::new(vec![on(Axis::Vx), on(Axis::Grip)]);
    assert_eq!(f.needs().axes, AxisSet::of(&[Axis::Vx, Axis::Grip]));
    assert_eq!(
        Retry::new(on(Axis::Vz), 2).needs().axes,
        AxisSet::of(&[Axis::Vz])
    );
    assert_eq!(
        Timeout::new(on(Axis::Wz), MS).needs().axes,
        AxisSet::of(&[Axis::Wz])
    );
}
