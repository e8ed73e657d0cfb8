//! Tests of the flow checks, on flows recorded by hand.

use super::*;
use crate::store::Quantity;

const FORCE: ValueType = ValueType::Scalar(Quantity::Force);

fn no_help(_: &str, _: &[&str]) -> Option<String> {
    None
}

/// A leaf that writes `w` and reads `r` (either may be empty).
fn leaf(f: &mut FlowRecorder, w: &str, r: &str) {
    let parent = f.enter();
    if !w.is_empty() {
        f.write(&[Seg::Field("into")], w, FORCE).unwrap();
    }
    if !r.is_empty() {
        f.read(&[Seg::Field("from")], r, FORCE).unwrap();
    }
    f.leave(parent);
}

fn errors(f: FlowRecorder) -> Vec<String> {
    f.finish(&no_help)
        .errors
        .into_iter()
        .map(|e| e.message)
        .collect()
}

#[test]
fn a_detector_with_into_stores_on_the_edge_it_fires() {
    // Phases: wait --(ForceAbove into "f")--> hold (reads "f"); wait --(After)--> hold.
    let build = |second_edge_writes: bool| {
        let mut f = FlowRecorder::new();
        let phases = f.enter();
        leaf(&mut f, "", ""); // 0: wait's node
        leaf(&mut f, "f", ""); // 1: ForceAbove(into: "f")
        leaf(&mut f, if second_edge_writes { "f" } else { "" }, ""); // 2: After
        leaf(&mut f, "", "f"); // 3: hold's node
        let edge = |detector, target| Edge { detector, target };
        f.sequence(Sequencing::Phases(PhaseFlow {
            names: vec!["wait".into(), "hold".into()],
            start: 0,
            phases: vec![
                PhaseEdges {
                    run: 0,
                    on: vec![edge(1, Target::Phase(1)), edge(2, Target::Phase(1))],
                },
                PhaseEdges { run: 3, on: vec![] },
            ],
            guards: vec![],
        }));
        f.leave(phases);
        errors(f)
    };
    assert_eq!(build(true), Vec::<String>::new());
    assert_eq!(
        build(false),
        [
            "`f` may be read before it is stored: the phases `wait` → `hold` reach it without storing it"
        ]
    );
}

#[test]
fn serial_children_see_earlier_writes_and_fallbacks_only_common_ones() {
    let mut f = FlowRecorder::new();
    let serial = f.enter();
    f.sequence(Sequencing::InOrder);
    let fallback = f.enter();
    f.sequence(Sequencing::Alternatives);
    leaf(&mut f, "both", "");
    let b = f.enter();
    f.sequence(Sequencing::InOrder);
    leaf(&mut f, "both", "");
    leaf(&mut f, "one", "");
    f.leave(b);
    f.leave(fallback);
    leaf(&mut f, "", "both");
    leaf(&mut f, "", "one");
    f.leave(serial);
    let found = errors(f);
    assert_eq!(found.len(), 1, "{found:?}");
    assert!(
        found[0].starts_with("`one` may be read before it is stored"),
        "{found:?}"
    );
}

#[test]
fn two_types_for_one_name_are_an_error_at_the_second_writer() {
    let mut f = FlowRecorder::new();
    let parent = f.enter();
    f.write(&[Seg::Index(0)], "x", FORCE).unwrap();
    f.write(&[Seg::Index(1)], "x", ValueType::Angle).unwrap();
    f.read(&[Seg::Index(2)], "x", FORCE).unwrap();
    f.leave(parent);
    let report = f.finish(&no_help);
    assert_eq!(report.errors.len(), 1, "{:?}", report.errors);
    assert_eq!(report.errors[0].at, [Seg::Index(1)]);
}
