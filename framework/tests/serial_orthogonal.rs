//! `Serial` and `Orthogonal` (and the shared status rule of the parallel combinators),
//! through the public API and the `Harness`.

mod common;

use common::{MS, Probe, entries, new_log};
use deft_framework::{
    Axis, AxisSet, AxisVector, ControlMode, Effort, Harness, Node, Orthogonal, OverlapError,
    Percepts, Prioritized, Serial, Status,
};

const PERIOD: u64 = 10 * MS;

fn boxed(p: Probe) -> Box<dyn Node> {
    Box::new(p)
}

/// The (axis, velocity) of every row, for rows that are selection rows.
fn selection_rows(e: &Effort) -> Vec<(Axis, f64)> {
    e.jacobian()
        .iter()
        .zip(e.task_velocity())
        .map(|(j, &v)| {
            let axis = Axis::ALL
                .into_iter()
                .find(|a| *j == unit(*a))
                .expect("a selection row");
            (axis, v)
        })
        .collect()
}

/// An `Orthogonal` of children known to own disjoint axes (it is not `Debug`, so no
/// `expect`).
fn orthogonal(children: Vec<Box<dyn Node>>) -> Orthogonal {
    match Orthogonal::new(children) {
        Ok(o) => o,
        Err(e) => panic!("{e}"),
    }
}

fn unit(a: Axis) -> AxisVector {
    let mut j = AxisVector::zeros();
    j[a.index()] = 1.0;
    j
}

fn tick(h: &mut Harness<impl Node>) -> deft_framework::Step {
    h.tick(&Percepts::default())
}

#[test]
fn serial_hands_over_within_the_tick_and_drops_the_finished_childs_rows() {
    let log = new_log();
    let serial = Serial::new(vec![
        boxed(
            Probe::new("A")
                .axis(Axis::Vx, 1.0)
                .done_after(1)
                .logged(&log),
        ),
        boxed(
            Probe::new("B")
                .axis(Axis::Vy, 2.0)
                .done_after(2)
                .logged(&log),
        ),
    ]);
    let mut h = Harness::new(serial, PERIOD);

    let s0 = tick(&mut h);
    assert_eq!(s0.status, Status::Running);
    assert_eq!(selection_rows(&s0.effort), vec![(Axis::Vx, 1.0)]);
    assert_eq!(h.node().active(), 0);

    // A is done on its second tick: B's effort (and only B's) comes out this tick.
    let s1 = tick(&mut h);
    assert_eq!(s1.status, Status::Running);
    assert_eq!(selection_rows(&s1.effort), vec![(Axis::Vy, 2.0)]);
    assert_eq!(h.node().active(), 1);
    assert_eq!(s1.effort.solve()[Axis::Vx.index()], 0.0);

    let s2 = tick(&mut h);
    assert_eq!(s2.status, Status::Running);
    // B is done on its second tick: the last child done makes the Serial done, and the
    // last child keeps holding its goal (its rows stay).
    let s3 = tick(&mut h);
    assert_eq!(s3.status, Status::Done);
    assert_eq!(selection_rows(&s3.effort), vec![(Axis::Vy, 2.0)]);
    let s4 = tick(&mut h);
    assert_eq!(s4.status, Status::Done);
    assert_eq!(h.node().active(), 1);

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
            "tick B @20",
            "tick B @30",
            "tick B @40",
            "halt B @50",
        ]
    );
}

#[test]
fn serial_children_done_at_once_cost_no_tick_and_halt_before_the_next_starts() {
    let log = new_log();
    let serial = Serial::new(vec![
        boxed(
            Probe::new("A")
                .axis(Axis::Vx, 1.0)
                .done_after(0)
                .logged(&log),
        ),
        boxed(
            Probe::new("B")
                .axis(Axis::Vy, 2.0)
                .mode(ControlMode::ForceFloat {
                    axes: AxisSet::of(&[Axis::Vz]),
                })
                .done_after(0)
                .logged(&log),
        ),
        boxed(Probe::new("C").axis(Axis::Wz, 3.0).logged(&log)),
    ]);
    let mut h = Harness::new(serial, PERIOD);
    let s = tick(&mut h);
    assert_eq!(s.status, Status::Running);
    assert_eq!(selection_rows(&s.effort), vec![(Axis::Wz, 3.0)]);
    // B's mode request went with its rows.
    assert_eq!(s.effort.mode(), None);
    assert!(!s.effort.overflowed());
    assert_eq!(h.node().active(), 2);
    assert_eq!(
        entries(&log),
        [
            "start A @0",
            "tick A @0",
            "halt A @0",
            "start B @0",
            "tick B @0",
            "halt B @0",
            "start C @0",
            "tick C @0",
        ]
    );
}

#[test]
fn serial_fails_with_its_child_and_restarts_from_the_first() {
    let log = new_log();
    let serial = Serial::new(vec![
        boxed(Probe::new("A").done_after(0).logged(&log)),
        boxed(Probe::new("B").fail_after(1).logged(&log)),
    ]);
    let mut h = Harness::new(serial, PERIOD);
    assert_eq!(tick(&mut h).status, Status::Running);
    assert_eq!(tick(&mut h).status, Status::Failed);
    h.halt();
    // A restart begins again with A.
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
fn empty_serial_is_done_at_once() {
    let mut h = Harness::new(Serial::new(Vec::new()), PERIOD);
    let s = tick(&mut h);
    assert_eq!(s.status, Status::Done);
    assert!(s.effort.is_empty());
}

#[test]
fn serial_inside_orthogonal_keeps_the_siblings_rows_on_hand_over() {
    let log = new_log();
    let serial = Serial::new(vec![
        boxed(
            Probe::new("A")
                .axis(Axis::Vx, 1.0)
                .done_after(1)
                .logged(&log),
        ),
        boxed(Probe::new("B").axis(Axis::Vy, 2.0).logged(&log)),
    ]);
    let before = Probe::new("before")
        .axis(Axis::Vz, -0.01)
        .mode(ControlMode::ForceFloat {
            axes: AxisSet::of(&[Axis::Wx]),
        });
    let after = Probe::new("after").axis(Axis::Wz, 0.5);
    let orth = orthogonal(vec![boxed(before), Box::new(serial), boxed(after)]);
    let mut h = Harness::new(orth, PERIOD);

    let s0 = tick(&mut h);
    assert_eq!(
        selection_rows(&s0.effort),
        vec![(Axis::Vz, -0.01), (Axis::Vx, 1.0), (Axis::Wz, 0.5)]
    );
    let s1 = tick(&mut h);
    assert_eq!(
        selection_rows(&s1.effort),
        vec![(Axis::Vz, -0.01), (Axis::Vy, 2.0), (Axis::Wz, 0.5)]
    );
    // The earlier sibling's mode request survives the hand-over's rewind.
    assert_eq!(
        s1.effort.mode(),
        Some(ControlMode::ForceFloat {
            axes: AxisSet::of(&[Axis::Wx])
        })
    );
    let s = s1.effort.solve();
    let mut expected = AxisVector::zeros();
    expected[Axis::Vz.index()] = -0.01;
    expected[Axis::Vy.index()] = 2.0;
    expected[Axis::Wz.index()] = 0.5;
    assert_eq!(s, expected);
}

fn probe_on(axes: &[Axis]) -> Box<dyn Node> {
    boxed(Probe::new("p").declares(AxisSet::of(axes)))
}

#[test]
fn orthogonal_rejects_overlapping_axes_naming_children_and_axes() {
    let err: OverlapError = Orthogonal::new(vec![
        probe_on(&[Axis::Vx]),
        probe_on(&[Axis::Vy]),
        probe_on(&[Axis::Vy, Axis::Vz]),
    ])
    .err()
    .expect("overlap");
    assert_eq!(
        err,
        OverlapError {
            first: 1,
            second: 2,
            axes: AxisSet::of(&[Axis::Vy]),
        }
    );
    assert_eq!(
        err.to_string(),
        "children 1 and 2 of Orthogonal both command vy"
    );

    let err = Orthogonal::new(vec![
        probe_on(&[Axis::Vx, Axis::Vz]),
        probe_on(&[Axis::Vy]),
        probe_on(&[Axis::Wz, Axis::Vz, Axis::Vx]),
    ])
    .err()
    .expect("overlap");
    assert_eq!((err.first, err.second), (0, 2));
    assert_eq!(err.axes, AxisSet::of(&[Axis::Vx, Axis::Vz]));
    assert_eq!(
        err.to_string(),
        "children 0 and 2 of Orthogonal both command vx vz"
    );

    // A nested combinator claims the union of its children's axes.
    let nested = Serial::new(vec![probe_on(&[Axis::Vx]), probe_on(&[Axis::Grip])]);
    let err = Orthogonal::new(vec![probe_on(&[Axis::Grip]), Box::new(nested)])
        .err()
        .expect("overlap");
    assert_eq!(
        (err.first, err.second, err.axes),
        (0, 1, AxisSet::of(&[Axis::Grip]))
    );

    assert!(
        Orthogonal::new(vec![
            probe_on(&[Axis::Vx, Axis::Vy]),
            probe_on(&[Axis::Vz]),
            probe_on(&[]),
            probe_on(&[Axis::Wz, Axis::Grip]),
        ])
        .is_ok()
    );
}

/// Children reporting `children` on every tick, each on its own axis, logged.
fn children_of(statuses: &[Status], log: &common::Log) -> Vec<Box<dyn Node>> {
    statuses
        .iter()
        .enumerate()
        .map(|(i, &s)| {
            boxed(
                Probe::new(&format!("c{i}"))
                    .axis(Axis::ALL[i], i as f64)
                    .always(s)
                    .logged(log),
            )
        })
        .collect()
}

/// The status of one tick of `node`, checking that every child was ticked (even after
/// one has failed).
fn one_tick(node: impl Node, log: &common::Log, n: usize) -> Status {
    let status = tick(&mut Harness::new(node, PERIOD)).status;
    let ticks = entries(log)
        .iter()
        .filter(|e| e.starts_with("tick"))
        .count();
    assert_eq!(ticks, n, "children ticked");
    status
}

#[test]
fn orthogonal_and_prioritized_fail_if_any_and_are_done_if_all() {
    use Status::*;
    let table: &[(&[Status], Status)] = &[
        (&[Running], Running),
        (&[Done], Done),
        (&[Failed], Failed),
        (&[Done, Done, Done], Done),
        (&[Done, Running, Done], Running),
        (&[Running, Done], Running),
        (&[Failed, Running], Failed),
        (&[Running, Failed], Failed),
        (&[Done, Failed], Failed),
        (&[Failed, Done], Failed),
        (&[Done, Done, Failed], Failed),
        (&[], Done),
    ];
    for (children, expected) in table {
        let (lo, lp) = (new_log(), new_log());
        let orth = orthogonal(children_of(children, &lo));
        let prio = Prioritized::new(children_of(children, &lp));
        let n = children.len();
        assert_eq!(
            one_tick(orth, &lo, n),
            *expected,
            "Orthogonal over {children:?}"
        );
        assert_eq!(
            one_tick(prio, &lp, n),
            *expected,
            "Prioritized over {children:?}"
        );
    }
}

#[test]
fn prioritized_passes_up_the_first_mode_request() {
    let float = ControlMode::ForceFloat {
        axes: AxisSet::of(&[Axis::Vz]),
    };
    let prio = Prioritized::new(vec![
        boxed(Probe::new("top").axis(Axis::Vx, 0.1)),
        boxed(Probe::new("low").axis(Axis::Vy, 0.2).mode(float)),
    ]);
    let mut h = Harness::new(prio, PERIOD);
    let s = tick(&mut h);
    assert_eq!(s.effort.mode(), Some(float));
    assert_eq!(
        selection_rows(&s.effort),
        vec![(Axis::Vx, 0.1), (Axis::Vy, 0.2)]
    );
}

#[test]
fn serial_hand_over_takes_back_the_finished_childs_overflow() {
    // A asks for more rows than an effort holds and is done at once; B's single row is
    // all that comes out, yet the effort still reports the overflow of rows that were
    // taken back, so the Runner would fail the run with EffortOverflow.
    let mut a = Probe::new("A").done_after(0);
    for _ in 0..=deft_framework::MAX_TASK_ROWS {
        a = a.axis(Axis::Vx, 1.0);
    }
    let serial = Serial::new(vec![boxed(a), boxed(Probe::new("B").axis(Axis::Vy, 2.0))]);
    let s = tick(&mut Harness::new(serial, PERIOD));
    assert_eq!(selection_rows(&s.effort), vec![(Axis::Vy, 2.0)]);
    assert!(
        !s.effort.overflowed(),
        "overflow of taken-back rows reported"
    );
}
