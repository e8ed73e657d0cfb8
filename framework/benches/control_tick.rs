//! One control tick of deft's behaviour framework, measured with criterion.
//!
//! * `tree20/deft`: a 20-leaf reactive tree, `Orthogonal` over 4 `Orthogonal` groups of 5
//!   leaves (25 nodes), every leaf ticked every tick.
//! * `tree20/bonsai`: the same shape in bonsai-bt (`WhenAll` of 4 `WhenAll` of 5
//!   `Action`s that stay `Running`), with the same per-leaf work.
//! * `prioritized3/deft`: a 3-level `Prioritized` stack over the 7-axis command space
//!   (3-row dense, 2-row dense, 7-row dense "posture"), children ticks plus the combine,
//!   by the default law (`Projected`, eq 4.7); `prioritized3/exact`: the same tick by
//!   `PriorityLaw::Exact` (target ≤ 3 µs, against ≤ 2 µs for `Projected`).
//! * `effort/solve`: `Effort::solve` on a 4-row dense effort.
//! * `prioritized3/combine` and `prioritized3/combine_exact`: the same stack's combine
//!   alone (`combine_prioritized` on the three levels' efforts, without the children's
//!   ticks), by each law.
//! * `linalg/*`: not a tick; each level of `prioritized3` solved on its own, by the QR
//!   fast path (`TaskSolve`) and by the SVD fallback (`RowSvd`).
//!
//! `tree20/*` report a throughput of 25 elements (nodes) per tick, so criterion's
//! `thrpt` line gives nodes per second; ns per node is `time / 25`, ns per leaf
//! `time / 20`.

use std::hint::black_box;

use bonsai_bt::{Action, BT, Behavior, Event, Float, RUNNING, UpdateArgs, WhenAll};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use deft_framework::combinators::combine_prioritized;
use deft_framework::linalg::{RowSvd, TaskSolve};
use deft_framework::{
    Axis, AxisSet, AxisVector, Effort, N_AXES, Needs, Node, Orthogonal, Percepts, Prioritized,
    PriorityLaw, SensorKind, Status, TickContext, TickLog,
};

/// Leaves per group and groups in the 20-leaf tree.
const GROUP_SIZE: usize = 5;
const N_GROUPS: usize = 4;
/// Nodes in the 20-leaf tree: root, 4 groups, 20 leaves.
const TREE20_NODES: u64 = 1 + N_GROUPS as u64 + (N_GROUPS * GROUP_SIZE) as u64;

/// Control period of the benchmark ticks (1 kHz).
const PERIOD_NS: u64 = 1_000_000;

/// What one leaf of the 20-leaf tree does, shared by the deft and the bonsai trees so
/// that both do exactly the same per-leaf work.
#[derive(Clone, Copy, Debug)]
enum Leaf {
    /// Owns one axis: reads the percept time and pushes a selection row on its axis.
    Axis { axis: Axis, gain: f64 },
    /// Owns no axis: reads one finger's contact force and keeps running below a limit.
    Watch { finger: usize, limit: f64 },
}

impl Leaf {
    /// The per-leaf work: the same body for both frameworks.
    #[inline(always)]
    fn work(self, percepts: &Percepts, effort: &mut Effort) -> bool {
        match self {
            Leaf::Axis { axis, gain } => {
                effort.push_axis(axis, gain * percepts.time_ns as f64);
                true
            }
            Leaf::Watch { finger, limit } => percepts.fingers[finger]
                .contact_force_n
                .is_none_or(|f| f.value <= limit),
        }
    }
}

/// The 20 leaves: 7 own one distinct axis each, 13 own none. Group `g` is
/// `leaves[g * 5..(g + 1) * 5]`; the axis owners are spread 2, 2, 2, 1 over the groups.
fn leaves() -> [Leaf; N_GROUPS * GROUP_SIZE] {
    let watch = |i: usize| Leaf::Watch {
        finger: i % 2,
        limit: 5.0 + i as f64,
    };
    let mut leaves: [Leaf; N_GROUPS * GROUP_SIZE] = std::array::from_fn(watch);
    let owners = [0, 1, 5, 6, 10, 11, 15];
    for (axis, &slot) in Axis::ALL.into_iter().zip(&owners) {
        leaves[slot] = Leaf::Axis {
            axis,
            gain: -1e-9 * (1 + axis.index()) as f64,
        };
    }
    leaves
}

/// A deft leaf node doing [`Leaf::work`].
struct LeafNode(Leaf);

impl Node for LeafNode {
    fn name(&self) -> &'static str {
        "BenchLeaf"
    }

    fn needs(&self) -> Needs {
        match self.0 {
            Leaf::Axis { axis, .. } => Needs::new(AxisSet::EMPTY.with(axis), &[]),
            Leaf::Watch { .. } => Needs::new(AxisSet::EMPTY, &[SensorKind::FingerForce]),
        }
    }

    fn start(&mut self, _ctx: &TickContext) {}

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        if self.0.work(ctx.percepts, effort) {
            Status::Running
        } else {
            Status::Failed
        }
    }

    fn halt(&mut self, _ctx: &TickContext) {}
}

/// `Orthogonal` root over 4 `Orthogonal` groups of 5 leaves.
fn deft_tree20() -> Box<dyn Node> {
    let leaves = leaves();
    let groups = leaves
        .chunks(GROUP_SIZE)
        .map(|group| {
            let children = group
                .iter()
                .map(|&leaf| Box::new(LeafNode(leaf)) as Box<dyn Node>)
                .collect();
            Box::new(Orthogonal::new(children).expect("disjoint axes")) as Box<dyn Node>
        })
        .collect();
    Box::new(Orthogonal::new(groups).expect("disjoint axes"))
}

/// `WhenAll` of 4 `WhenAll` of 5 `Action`s.
fn bonsai_tree20() -> Behavior<Leaf> {
    WhenAll(
        leaves()
            .chunks(GROUP_SIZE)
            .map(|group| WhenAll(group.iter().map(|&leaf| Action(leaf)).collect()))
            .collect(),
    )
}

/// The bonsai blackboard: the same percepts and effort the deft leaves see.
struct Board {
    percepts: Percepts,
    effort: Effort,
}

fn tree20(c: &mut Criterion) {
    let mut group = c.benchmark_group("tree20");
    group.throughput(Throughput::Elements(TREE20_NODES));

    let percepts = Percepts::default();
    let log = TickLog::default();
    let ctx = TickContext {
        now_ns: 0,
        period_ns: PERIOD_NS,
        percepts: &percepts,
        log: &log,
    };
    let mut root = deft_tree20();
    let mut effort = Effort::new();
    root.start(&ctx);
    assert_eq!(root.tick(&ctx, &mut effort), Status::Running);
    assert_eq!(effort.len(), N_AXES);
    assert_eq!(effort.axes(), AxisSet::ALL);
    group.bench_function("deft", |b| {
        b.iter(|| {
            effort.clear();
            let status = root.tick(black_box(&ctx), &mut effort);
            black_box(&effort);
            status
        })
    });
    root.halt(&ctx);

    let board = Board {
        percepts: Percepts::default(),
        effort: Effort::new(),
    };
    let mut bt = BT::new(bonsai_tree20(), board);
    let dt: Float = PERIOD_NS as Float * 1e-9;
    let event: Event = UpdateArgs { dt }.into();
    let mut act = |args: bonsai_bt::ActionArgs<Event, Leaf>, board: &mut Board| {
        if args.action.work(&board.percepts, &mut board.effort) {
            RUNNING
        } else {
            (bonsai_bt::Failure, args.dt)
        }
    };
    assert_eq!(
        bt.tick(&event, &mut act).map(|(s, _)| s),
        Some(bonsai_bt::Running)
    );
    assert_eq!(bt.blackboard().effort.len(), N_AXES);
    group.bench_function("bonsai", |b| {
        b.iter(|| {
            bt.blackboard_mut().effort.clear();
            let status = bt.tick(black_box(&event), &mut act);
            black_box(&bt.blackboard().effort);
            status
        })
    });
    group.finish();
}

/// A fixed pseudo-random matrix entry sequence in [-0.5, 0.5) (an LCG, as in the
/// linalg tests), so the Jacobians are generic (dense, full rank).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    }

    fn row(&mut self) -> AxisVector {
        AxisVector::from_fn(|_, _| self.next())
    }
}

/// A leaf pushing fixed dense task rows (a stand-in for a task whose Jacobian and error
/// the node has computed).
struct RowsNode {
    rows: Vec<(AxisVector, f64)>,
}

impl Node for RowsNode {
    fn name(&self) -> &'static str {
        "BenchRows"
    }

    fn needs(&self) -> Needs {
        Needs::new(AxisSet::ALL, &[])
    }

    fn start(&mut self, _ctx: &TickContext) {}

    fn tick(&mut self, _ctx: &TickContext, effort: &mut Effort) -> Status {
        for &(j, v) in &self.rows {
            effort.push_row(j, v);
        }
        Status::Running
    }

    fn halt(&mut self, _ctx: &TickContext) {}
}

/// Level 1: 3 generic rows; level 2: 2 generic rows; level 3: a 7-row posture task,
/// identity plus a dense 0.2-scale perturbation.
fn prioritized3_levels() -> [Vec<(AxisVector, f64)>; 3] {
    let mut rng = Lcg(7);
    let primary = (0..3).map(|_| (rng.row(), 0.2 * rng.next())).collect();
    let secondary = (0..2).map(|_| (rng.row(), 0.2 * rng.next())).collect();
    let posture = (0..N_AXES)
        .map(|i| {
            let mut j = rng.row() * 0.2;
            j[i] += 1.0;
            (j, 0.05 * rng.next())
        })
        .collect();
    [primary, secondary, posture]
}

fn prioritized3(c: &mut Criterion) {
    let mut group = c.benchmark_group("prioritized3");
    let percepts = Percepts::default();
    let log = TickLog::default();
    let ctx = TickContext {
        now_ns: 0,
        period_ns: PERIOD_NS,
        percepts: &percepts,
        log: &log,
    };
    for (name, law) in [
        ("deft", PriorityLaw::Projected),
        ("exact", PriorityLaw::Exact),
    ] {
        let children = prioritized3_levels()
            .into_iter()
            .map(|rows| Box::new(RowsNode { rows }) as Box<dyn Node>)
            .collect();
        let mut node = Prioritized::with_law(law, children);
        let mut effort = Effort::new();
        node.start(&ctx);
        assert_eq!(node.tick(&ctx, &mut effort), Status::Running);
        assert_eq!(effort.len(), N_AXES);
        assert!(effort.task_velocity().iter().all(|v| v.is_finite()));
        group.bench_function(name, |b| {
            b.iter(|| {
                effort.clear();
                let status = node.tick(black_box(&ctx), &mut effort);
                black_box(&effort);
                status
            })
        });
        node.halt(&ctx);
    }
    let levels: Vec<Effort> = prioritized3_levels()
        .iter()
        .map(|rows| {
            let mut e = Effort::new();
            rows.iter().for_each(|&(j, v)| e.push_row(j, v));
            e
        })
        .collect();
    group.bench_function("combine", |b| {
        b.iter(|| combine_prioritized(black_box(&levels), PriorityLaw::Projected))
    });
    group.bench_function("combine_exact", |b| {
        b.iter(|| combine_prioritized(black_box(&levels), PriorityLaw::Exact))
    });
    group.finish();
}

fn effort_solve(c: &mut Criterion) {
    let mut group = c.benchmark_group("effort");
    let mut rng = Lcg(11);
    let mut effort = Effort::new();
    for _ in 0..4 {
        effort.push_row(rng.row(), 0.1 * rng.next());
    }
    assert!(effort.solve().iter().all(|s| s.is_finite()));
    group.bench_function("solve", |b| b.iter(|| black_box(&effort).solve()));
    group.finish();
}

/// Not a tick: the pieces of the `Prioritized` combine, level by level, on the QR fast
/// path that well-conditioned tasks take (`tasksolve_*`) and on the Jacobi SVD that
/// singular ones fall back to (`rowsvd_*`).
fn linalg_parts(c: &mut Criterion) {
    let mut group = c.benchmark_group("linalg");
    for (name, level) in ["3x7", "2x7", "7x7"].into_iter().zip(prioritized3_levels()) {
        let rows: Vec<AxisVector> = level.iter().map(|&(j, _)| j).collect();
        let x: Vec<f64> = level.iter().map(|&(_, v)| v).collect();
        group.bench_function(format!("tasksolve_{name}"), |b| {
            b.iter(|| TaskSolve::of(black_box(&rows), black_box(&x)))
        });
        group.bench_function(format!("rowsvd_{name}"), |b| {
            b.iter(|| RowSvd::of(black_box(&rows)))
        });
    }
    group.finish();
}

criterion_group!(benches, tree20, prioritized3, effort_solve, linalg_parts);
criterion_main!(benches);
