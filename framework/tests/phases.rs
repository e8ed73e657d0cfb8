//! `Phases`: transitions on node status and time, guards, life-cycle order, outcomes,
//! and the events and phase it notes for the trace.

mod common;

use common::{MS, MoveTo, NoisyIntegrator, Probe, entries, finger0_force, new_log};
use deft_framework::{
    After, Axis, EventKind, FailReason, ForceAbove, ForceSource, Harness, Node, NodeDone,
    NodeFailed, Outcome, Percepts, Phase, Phases, PhasesError, RunConfig, Runner, Status, Step,
    Target, Transition,
};

const PERIOD: u64 = 10 * MS;

fn phase(name: &str, node: impl Node + 'static, on: Vec<Transition>) -> Phase {
    Phase {
        name: name.to_owned(),
        node: Box::new(node),
        on,
    }
}

fn on(detector: impl deft_framework::Detector + 'static, target: Target) -> Transition {
    Transition {
        detector: Box::new(detector),
        target,
    }
}

/// Which phase's probe produced this step's effort: phase probes push one row each on
/// their own axis (A: vx, B: vy, C: vz).
fn active_probe(step: &Step) -> Option<&'static str> {
    let axes = step.effort.axes();
    assert!(step.effort.len() <= 1, "one phase's rows at a time");
    [(Axis::Vx, "A"), (Axis::Vy, "B"), (Axis::Vz, "C")]
        .into_iter()
        .find(|(a, _)| axes.contains(*a))
        .map(|(_, n)| n)
}

fn run(phases: Phases, ticks: usize) -> Vec<Step> {
    Harness::new(phases, PERIOD).run(ticks, |_, _| {})
}

fn labels(steps: &[Step]) -> Vec<Option<&'static str>> {
    steps.iter().map(active_probe).collect()
}

#[test]
fn done_moves_on_the_tick_after_the_node_reports_it_halting_before_starting() {
    let log = new_log();
    let a = Probe::new("A")
        .axis(Axis::Vx, 1.0)
        .done_after(2)
        .logged(&log);
    let b = Probe::new("B").axis(Axis::Vy, 1.0).logged(&log);
    let phases = Phases::new(
        vec![
            phase("a", a, vec![on(NodeDone, Target::Phase(1))]),
            phase("b", b, vec![]),
        ],
        0,
        vec![],
    )
    .unwrap();
    let steps = run(phases, 5);
    // A reports Done on its third tick (20 ms); the Done event is seen at 30 ms and B
    // runs in that same tick.
    assert_eq!(
        labels(&steps),
        [Some("A"), Some("A"), Some("A"), Some("B"), Some("B")]
    );
    assert!(steps.iter().all(|s| s.status == Status::Running));
    assert_eq!(
        entries(&log),
        [
            "start A @0",
            "tick A @0",
            "tick A @10",
            "tick A @20",
            "halt A @30",
            "start B @30",
            "tick B @30",
            "tick B @40",
        ]
    );
}

#[test]
fn handled_failure_moves_on_unhandled_failure_fails_the_machine() {
    let log = new_log();
    let a = Probe::new("A")
        .axis(Axis::Vx, 1.0)
        .fail_after(2)
        .logged(&log);
    let b = Probe::new("B")
        .axis(Axis::Vy, 1.0)
        .fail_after(1)
        .logged(&log);
    let phases = Phases::new(
        vec![
            phase("a", a, vec![on(NodeFailed, Target::Phase(1))]),
            // B's phase only handles Done: its failure is the machine's.
            phase("b", b, vec![on(NodeDone, Target::Succeed)]),
        ],
        0,
        vec![],
    )
    .unwrap();
    let mut h = Harness::new(phases, PERIOD);
    let steps = h.run(6, |_, _| {});
    let status: Vec<Status> = steps.iter().map(|s| s.status).collect();
    use Status::*;
    // A fails at 20 ms (handled: the machine keeps running), B takes over at 30 ms and
    // fails at 40 ms (unhandled: the machine fails in that tick and stays failed).
    assert_eq!(status, [Running, Running, Running, Running, Failed, Failed]);
    assert_eq!(
        labels(&steps[..5]),
        [Some("A"), Some("A"), Some("A"), Some("B"), Some("B")]
    );
    assert!(
        steps[5].effort.is_empty(),
        "a finished machine commands nothing"
    );
    h.halt();
    assert_eq!(
        entries(&log),
        [
            "start A @0",
            "tick A @0",
            "tick A @10",
            "tick A @20",
            "halt A @30",
            "start B @30",
            "tick B @30",
            "tick B @40",
            "halt B @40",
        ],
        "B halted once, when it failed; not ticked after; not halted again"
    );
}

/// Tick index at which a phase with `After(delay)` hands over to B (10 ms period).
fn after_fires_at(delay_ns: u64) -> usize {
    let a = Probe::new("A").axis(Axis::Vx, 1.0);
    let b = Probe::new("B").axis(Axis::Vy, 1.0);
    let phases = Phases::new(
        vec![
            phase("a", a, vec![on(After::new(delay_ns), Target::Phase(1))]),
            phase("b", b, vec![]),
        ],
        0,
        vec![],
    )
    .unwrap();
    let steps = run(phases, 10);
    let first = steps
        .iter()
        .position(|s| active_probe(s) == Some("B"))
        .expect("After fired");
    assert!(steps[first..].iter().all(|s| active_probe(s) == Some("B")));
    assert_eq!(steps[first].time_ns, first as u64 * PERIOD);
    first
}

#[test]
fn after_fires_on_the_first_tick_at_or_past_its_delay() {
    assert_eq!(after_fires_at(0), 0);
    assert_eq!(after_fires_at(1), 1);
    assert_eq!(after_fires_at(25 * MS), 3);
    assert_eq!(after_fires_at(30 * MS - 1), 3);
    assert_eq!(after_fires_at(30 * MS), 3);
    assert_eq!(after_fires_at(30 * MS + 1), 4);
}

#[test]
fn after_counts_from_the_entry_of_its_own_phase() {
    let a = Probe::new("A").axis(Axis::Vx, 1.0);
    let b = Probe::new("B").axis(Axis::Vy, 1.0);
    let c = Probe::new("C").axis(Axis::Vz, 1.0);
    let phases = Phases::new(
        vec![
            phase("a", a, vec![on(After::new(20 * MS), Target::Phase(1))]),
            phase("b", b, vec![on(After::new(25 * MS), Target::Phase(2))]),
            phase("c", c, vec![]),
        ],
        0,
        vec![],
    )
    .unwrap();
    // b is entered at 20 ms, so its After(25 ms) fires at the first tick ≥ 45 ms: 50 ms.
    use Some as S;
    assert_eq!(
        labels(&run(phases, 7)),
        [S("A"), S("A"), S("B"), S("B"), S("B"), S("C"), S("C")]
    );
}

fn force_script(from_ns: u64, force: f64) -> impl FnMut(u64, &mut Percepts) {
    move |now, p| finger0_force(p, if now >= from_ns { force } else { 0.5 }, now)
}

fn guarded(guard_target: Target, phase_delay_ns: u64) -> Phases {
    let a = Probe::new("A").axis(Axis::Vx, 1.0);
    let b = Probe::new("B").axis(Axis::Vy, 1.0);
    let c = Probe::new("C").axis(Axis::Vz, 1.0);
    let limit = ForceAbove {
        limit_n: 1.0,
        source: ForceSource::Finger(0),
        into: None,
    };
    Phases::new(
        vec![
            phase(
                "a",
                a,
                vec![on(After::new(phase_delay_ns), Target::Phase(1))],
            ),
            phase("b", b, vec![]),
            phase("c", c, vec![]),
        ],
        0,
        vec![on(limit, guard_target)],
    )
    .unwrap()
}

#[test]
fn a_guard_wins_over_the_phases_own_transition() {
    use Some as S;
    // Force rises above the limit at 50 ms, exactly when the phase's After fires.
    let mut h = Harness::new(guarded(Target::Phase(2), 50 * MS), PERIOD);
    let steps = h.run(8, force_script(50 * MS, 2.0));
    assert_eq!(
        labels(&steps),
        [
            S("A"),
            S("A"),
            S("A"),
            S("A"),
            S("A"),
            S("C"),
            S("C"),
            S("C")
        ]
    );
    // Without the force the phase's own transition is taken.
    let mut h = Harness::new(guarded(Target::Phase(2), 50 * MS), PERIOD);
    let steps = h.run(7, force_script(u64::MAX, 2.0));
    assert_eq!(labels(&steps)[4..], [S("A"), S("B"), S("B")]);
    // The guard watches every phase: from b too.
    let mut h = Harness::new(guarded(Target::Phase(2), 20 * MS), PERIOD);
    let steps = h.run(7, force_script(40 * MS, 2.0));
    assert_eq!(
        labels(&steps),
        [S("A"), S("A"), S("B"), S("B"), S("C"), S("C"), S("C")]
    );
    // ForceAbove is strict: a force equal to the limit does not fire.
    let mut h = Harness::new(guarded(Target::Phase(2), 50 * MS), PERIOD);
    let steps = h.run(7, force_script(0, 1.0));
    assert_eq!(labels(&steps)[4..], [S("A"), S("B"), S("B")]);
}

#[test]
fn a_guard_to_fail_ends_the_machine_in_that_tick() {
    let mut h = Harness::new(guarded(Target::Fail, 50 * MS), PERIOD);
    let steps = h.run(6, force_script(30 * MS, 1.5));
    let status: Vec<Status> = steps.iter().map(|s| s.status).collect();
    use Status::*;
    assert_eq!(status, [Running, Running, Running, Failed, Failed, Failed]);
    assert!(steps[3..].iter().all(|s| s.effort.is_empty()));
}

#[test]
fn succeed_and_fail_targets_end_the_machine_after_halting_the_node() {
    for (target, outcome) in [
        (Target::Succeed, Status::Done),
        (Target::Fail, Status::Failed),
    ] {
        let log = new_log();
        let a = Probe::new("A")
            .axis(Axis::Vx, 1.0)
            .done_after(1)
            .logged(&log);
        let phases =
            Phases::new(vec![phase("a", a, vec![on(NodeDone, target)])], 0, vec![]).unwrap();
        let mut h = Harness::new(phases, PERIOD);
        let steps = h.run(4, |_, _| {});
        let status: Vec<Status> = steps.iter().map(|s| s.status).collect();
        use Status::Running;
        assert_eq!(status, [Running, Running, outcome, outcome], "{target:?}");
        assert!(steps[2..].iter().all(|s| s.effort.is_empty()));
        h.halt();
        assert_eq!(
            entries(&log),
            ["start A @0", "tick A @0", "tick A @10", "halt A @20"],
            "{target:?}: halted once, never ticked after the end"
        );
        // Started again, the machine begins anew in its start phase.
        let again = h.run(1, |_, _| {});
        assert_eq!(again[0].status, Status::Running);
        assert_eq!(active_probe(&again[0]), Some("A"));
    }
}

#[test]
fn halting_the_machine_halts_the_active_phase_node() {
    let log = new_log();
    let a = Probe::new("A").axis(Axis::Vx, 1.0).logged(&log);
    let b = Probe::new("B").axis(Axis::Vy, 1.0).logged(&log);
    let phases = Phases::new(
        vec![
            phase("a", a, vec![on(After::new(10 * MS), Target::Phase(1))]),
            phase("b", b, vec![]),
        ],
        0,
        vec![],
    )
    .unwrap();
    let mut h = Harness::new(phases, PERIOD);
    h.run(3, |_, _| {});
    assert_eq!(h.node().active(), 1);
    h.halt();
    assert_eq!(
        entries(&log),
        [
            "start A @0",
            "tick A @0",
            "halt A @10",
            "start B @10",
            "tick B @10",
            "tick B @20",
            "halt B @30",
        ]
    );
}

#[test]
fn phases_new_rejects_bad_machines() {
    let p = |name: &str, on: Vec<Transition>| phase(name, Probe::new(name), on);
    assert!(matches!(
        Phases::new(vec![], 0, vec![]),
        Err(PhasesError::Empty)
    ));
    let err = Phases::new(
        vec![
            p("a", vec![on(NodeDone, Target::Phase(1))]),
            p(
                "b",
                vec![
                    on(NodeFailed, Target::Fail),
                    on(After::new(0), Target::Phase(5)),
                ],
            ),
        ],
        0,
        vec![],
    )
    .err()
    .unwrap();
    assert_eq!(
        err,
        PhasesError::NoSuchTarget {
            phase: 1,
            transition: 1,
            target: 5
        }
    );
    assert_eq!(
        err.to_string(),
        "transition 1 of phase 1 targets phase 5, which does not exist"
    );
    // A guard's bad target is reported with the guard's index.
    let err = Phases::new(
        vec![p("a", vec![])],
        0,
        vec![
            on(After::new(0), Target::Fail),
            on(After::new(0), Target::Phase(1)),
        ],
    )
    .err()
    .unwrap();
    assert!(
        matches!(
            err,
            PhasesError::NoSuchTarget {
                transition: 1,
                target: 1,
                ..
            }
        ),
        "{err:?}"
    );
    // The start phase must exist too.
    let err = Phases::new(vec![p("a", vec![])], 1, vec![]).err().unwrap();
    assert!(
        matches!(err, PhasesError::NoSuchTarget { target: 1, .. }),
        "{err:?}"
    );
    // Targets at the last index are fine.
    assert!(
        Phases::new(
            vec![p("a", vec![on(NodeDone, Target::Phase(1))]), p("b", vec![])],
            1,
            vec![]
        )
        .is_ok()
    );
}

#[test]
fn the_trace_records_the_events_that_fired_and_the_active_phase() {
    let approach = Probe::new("A").axis(Axis::Vx, 0.01).done_after(2);
    let hold = Probe::new("B").axis(Axis::Vx, 0.0);
    let mut root = Phases::new(
        vec![
            phase("approach", approach, vec![on(NodeDone, Target::Phase(1))]),
            phase("hold", hold, vec![on(After::new(30 * MS), Target::Succeed)]),
        ],
        0,
        vec![on(
            ForceAbove {
                limit_n: 100.0,
                source: ForceSource::AnyFinger,
                into: None,
            },
            Target::Fail,
        )],
    )
    .unwrap();
    let mut plant = NoisyIntegrator::new(0.0);
    let config = RunConfig {
        duration_ns: 1_000 * MS,
        seed: 1,
    };
    let (outcome, trace) = Runner::new(&mut plant, &mut root, config).run();
    assert_eq!(outcome, Outcome::Succeeded);
    let rows = trace.rows();
    assert_eq!(rows.len(), 7);
    let events: Vec<Vec<EventKind>> = rows.iter().map(|r| r.events.iter().collect()).collect();
    assert_eq!(
        events,
        [
            vec![],
            vec![],
            vec![],
            vec![EventKind::DONE],
            vec![],
            vec![],
            vec![EventKind::AFTER],
        ]
    );
    let names: Vec<&str> = rows.iter().map(|r| trace.phase_name(r)).collect();
    assert_eq!(
        names,
        [
            "approach", "approach", "approach", "hold", "hold", "hold", "hold"
        ]
    );
    assert_eq!(rows[6].status, Status::Done);
    assert!(rows[..6].iter().all(|r| r.status == Status::Running));
    // The approach commanded 10 mm/s for three ticks of 10 ms: 0.3 mm.
    approx::assert_abs_diff_eq!(plant.x(), 3.0e-4, epsilon = 1e-15);
}

#[test]
fn a_guard_and_a_transition_firing_together_are_both_noted_and_the_guard_wins() {
    let mut root = Phases::new(
        vec![
            phase(
                "a",
                Probe::new("A").axis(Axis::Vx, 0.01),
                vec![on(After::new(40 * MS), Target::Phase(1))],
            ),
            phase("b", Probe::new("B").axis(Axis::Vx, 0.0), vec![]),
        ],
        0,
        vec![on(
            ForceAbove {
                limit_n: 2.0,
                source: ForceSource::AnyFinger,
                into: None,
            },
            Target::Fail,
        )],
    )
    .unwrap();
    let mut plant =
        NoisyIntegrator::new(0.0).with_finger_force(|t| if t >= 40 * MS { 5.0 } else { 0.0 });
    let config = RunConfig {
        duration_ns: 1_000 * MS,
        seed: 1,
    };
    let (outcome, trace) = Runner::new(&mut plant, &mut root, config).run();
    assert_eq!(outcome, Outcome::Failed(FailReason::Task));
    let last = trace.rows().last().unwrap();
    assert_eq!(last.time_ns, 40 * MS);
    assert_eq!(
        last.events.iter().collect::<Vec<_>>(),
        [EventKind::FORCE_ABOVE, EventKind::AFTER] // in firing order: guards first
    );
    assert_eq!(trace.phase_name(last), "a");
    assert_eq!(last.status, Status::Failed);
}

#[test]
fn a_nested_phase_machine_does_not_relabel_the_roots_phase() {
    // The root's phase "outer" runs a phase machine of its own, which moves to its
    // second phase at 10 ms. The trace's phase column indexes the root's phase names,
    // so it must keep saying "outer" (index 0), not the inner machine's index 1, which
    // the trace labels as the root's unrelated phase "never".
    let inner = Phases::new(
        vec![
            phase(
                "inner-x",
                Probe::new("x").axis(Axis::Vx, 0.0),
                vec![on(After::new(10 * MS), Target::Phase(1))],
            ),
            phase("inner-y", Probe::new("y").axis(Axis::Vx, 0.0), vec![]),
        ],
        0,
        vec![],
    )
    .unwrap();
    let mut root = Phases::new(
        vec![
            phase("outer", inner, vec![]),
            phase(
                "never",
                MoveTo {
                    target_m: 0.0,
                    gain: 1.0,
                    tolerance_m: 1.0,
                },
                vec![],
            ),
        ],
        0,
        vec![],
    )
    .unwrap();
    let mut plant = NoisyIntegrator::new(0.0);
    let config = RunConfig {
        duration_ns: 50 * MS,
        seed: 1,
    };
    let (outcome, trace) = Runner::new(&mut plant, &mut root, config).run();
    assert_eq!(outcome, Outcome::TimedOut);
    let names: Vec<&str> = trace.rows().iter().map(|r| trace.phase_name(r)).collect();
    assert_eq!(names, ["outer"; 5]);
}
