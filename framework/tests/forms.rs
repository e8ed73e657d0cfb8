//! The combinators' and detectors' file forms: read through ron (with the extensions
//! deft's files use), and built through a small test vocabulary and `Builder` that
//! records every error with its absolute path.

mod common;

use common::Probe;
use deft_framework::form::{
    Builder, Documented, EventForm, FormError, FormValue, NodeForm, Seg, Vocabulary,
};
use deft_framework::{
    AfterForm, Axis, AxisSet, Detector, DoneForm, EventKind, FailedForm, FallbackForm,
    ForceAboveForm, ForceSourceForm, ModeSet, Node, OrthogonalForm, PhasesForm, PlantSpec,
    PrioritizedForm, PriorityLaw, RetryForm, SensorKind, SensorSpec, SerialForm, TimeoutForm,
};
use serde::Deserialize;

/// The test vocabulary's nodes: every combinator, a leaf on some axes, and a leaf that
/// always fails to build.
#[derive(Debug, Deserialize)]
enum TestNode {
    Serial(SerialForm<TestNode>),
    Prioritized(PrioritizedForm<TestNode>),
    Orthogonal(OrthogonalForm<TestNode>),
    Fallback(FallbackForm<TestNode>),
    Retry(RetryForm<TestNode>),
    Timeout(TimeoutForm<TestNode>),
    Phases(PhasesForm<TestNode, TestEvent>),
    /// A probe declaring the axes with these indices.
    On(Vec<usize>),
    Bad,
}
deft_framework::form_value!(TestNode => "node", TestEvent => "event");

/// The test vocabulary's events. `Done` and `Failed` are unit variants: ron reads a
/// bare `Done` only as a unit variant, not as a newtype variant holding a unit struct.
#[derive(Debug, PartialEq, Deserialize)]
enum TestEvent {
    Done,
    Failed,
    After(AfterForm),
    ForceAbove(ForceAboveForm),
}

struct Test;
impl Vocabulary for Test {
    type Node = TestNode;
    type Event = TestEvent;
}

/// Builds forms, keeping every error with its path from the root.
#[derive(Default)]
struct TestBuilder {
    path: Vec<Seg>,
    errors: Vec<FormError>,
    plant: Option<PlantSpec>,
    flow: deft_framework::store::FlowRecorder,
}

impl TestBuilder {
    fn within<R>(&mut self, at: &[Seg], f: impl FnOnce(&mut Self) -> R) -> R {
        let len = self.path.len();
        self.path.extend_from_slice(at);
        let r = f(self);
        self.path.truncate(len);
        r
    }
}

impl Builder<Test> for TestBuilder {
    fn node(&mut self, at: &[Seg], spec: &TestNode) -> Option<Box<dyn Node>> {
        self.within(at, |b| match spec {
            TestNode::Serial(f) => NodeForm::<Test>::build(f, b),
            TestNode::Prioritized(f) => NodeForm::<Test>::build(f, b),
            TestNode::Orthogonal(f) => NodeForm::<Test>::build(f, b),
            TestNode::Fallback(f) => NodeForm::<Test>::build(f, b),
            TestNode::Retry(f) => NodeForm::<Test>::build(f, b),
            TestNode::Timeout(f) => NodeForm::<Test>::build(f, b),
            TestNode::Phases(f) => NodeForm::<Test>::build(f, b),
            TestNode::On(axes) => {
                let axes = axes
                    .iter()
                    .fold(AxisSet::EMPTY, |s, &i| s.with(Axis::ALL[i]));
                let probe: Box<dyn Node> = Box::new(Probe::new("on").declares(axes));
                Some(probe)
            }
            TestNode::Bad => {
                b.error(FormError::new("bad leaf"));
                None
            }
        })
    }

    fn detector(&mut self, at: &[Seg], spec: &TestEvent) -> Option<Box<dyn Detector>> {
        self.within(at, |b: &mut Self| match spec {
            TestEvent::Done => EventForm::<Test>::build(&DoneForm, b),
            TestEvent::Failed => EventForm::<Test>::build(&FailedForm, b),
            TestEvent::After(f) => EventForm::<Test>::build(f, b),
            TestEvent::ForceAbove(f) => EventForm::<Test>::build(f, b),
        })
    }

    fn store_write(
        &mut self,
        at: &[Seg],
        name: &str,
        ty: deft_framework::store::ValueType,
    ) -> Option<deft_framework::store::StoreWriter> {
        self.flow.write(at, name, ty).ok()
    }

    fn store_read(
        &mut self,
        at: &[Seg],
        name: &str,
        ty: deft_framework::store::ValueType,
    ) -> Option<deft_framework::store::StoreReader> {
        self.flow.read(at, name, ty).ok()
    }

    fn flow(&mut self) -> &mut deft_framework::store::FlowRecorder {
        &mut self.flow
    }

    fn word_at(&self, _: &[Seg]) -> String {
        // The tests write only `Succeed` as a bare target.
        "Succeed".into()
    }

    fn did_you_mean(&self, found: &str, candidates: &[&str]) -> Option<String> {
        candidates
            .iter()
            .find(|c| c.eq_ignore_ascii_case(found))
            .map(|c| format!("did you mean `{c}`?"))
    }

    fn error(&mut self, mut error: FormError) {
        let abs = |rel: &[Seg]| [self.path.as_slice(), rel].concat();
        error.at = abs(&error.at);
        error.also = error
            .also
            .iter()
            .map(|(p, l)| (abs(p), l.clone()))
            .collect();
        self.errors.push(error);
    }

    fn plant(&self) -> Option<&PlantSpec> {
        self.plant.as_ref()
    }
}

fn options() -> ron::Options {
    use ron::extensions::Extensions;
    ron::Options::default()
        .with_default_extension(Extensions::UNWRAP_VARIANT_NEWTYPES | Extensions::IMPLICIT_SOME)
}

fn parse<T: for<'de> Deserialize<'de>>(text: &str) -> T {
    match options().from_str(text) {
        Ok(v) => v,
        Err(e) => panic!("{text}: {e}"),
    }
}

/// The error message and its place (line, column) reading `text`.
fn parse_error<T: for<'de> Deserialize<'de> + std::fmt::Debug>(
    text: &str,
) -> (String, (usize, usize)) {
    let e = options().from_str::<T>(text).unwrap_err();
    (e.code.to_string(), (e.span.start.line, e.span.start.col))
}

fn build(text: &str) -> (Option<Box<dyn Node>>, Vec<FormError>) {
    let spec: TestNode = parse(text);
    let mut b = TestBuilder::default();
    let node = b.node(&[], &spec);
    (node, b.errors)
}

use Seg::{Field, Index};

#[test]
fn combinators_read_as_lists_of_nodes() {
    let TestNode::Serial(SerialForm(children)) = parse("Serial([On([0]), Fallback([Bad])])") else {
        panic!("a Serial");
    };
    assert_eq!(children.len(), 2);
    assert!(matches!(&children[1], TestNode::Fallback(FallbackForm(c)) if c.len() == 1));
    let TestNode::Retry(r) = parse("Retry(times: 3, node: Timeout(seconds: 2.5, node: On([])))")
    else {
        panic!("a Retry");
    };
    assert_eq!(r.times, 3);
    assert!(matches!(*r.node, TestNode::Timeout(ref t) if t.seconds == 2.5));
    assert_eq!(
        SerialForm::<TestNode>::DOC.syntax,
        Some("Serial([node, ...])")
    );
    assert_eq!(RetryForm::<TestNode>::DOC.name, "Retry");
    assert_eq!(TimeoutForm::<TestNode>::DOC.fields[0].name, "seconds");
}

#[test]
fn combinator_fields_are_checked_where_they_are_written() {
    let (msg, at) = parse_error::<TestNode>("Retry(times: 0, node: On([]))");
    assert!(msg.starts_with("`times` must be at least 1"), "{msg}");
    assert_eq!(at, (1, 14));
    let (msg, _) = parse_error::<TestNode>("Retry(times: 1001, node: On([]))");
    assert!(
        msg.starts_with("`times` must be at most 1000, got 1001"),
        "{msg}"
    );
    let (msg, at) = parse_error::<TestNode>("Timeout(seconds: 0.0, node: On([]))");
    assert_eq!(msg, "`seconds` must be greater than 0, got 0");
    assert_eq!(at, (1, 18));
    let (msg, _) = parse_error::<TestNode>("Timeout(seconds: 3600.5, node: On([]))");
    assert_eq!(msg, "`seconds` must be at most 3600, got 3600.5");
    let (msg, _) = parse_error::<TestNode>("Retry(node: On([]))");
    assert!(msg.contains("times"), "{msg}");
}

#[test]
fn combinators_build_their_children_and_report_every_error() {
    let (node, errors) = build(
        "Serial([Prioritized([On([0]), On([1])]), Fallback([On([2])]), \
         Retry(times: 2, node: Timeout(seconds: 1.0, node: Orthogonal([On([3]), On([4])])))])",
    );
    assert!(errors.is_empty(), "{errors:?}");
    let node = node.expect("built");
    assert_eq!(node.name(), "Serial");
    assert_eq!(node.needs().axes, AxisSet::of(&Axis::ALL[..5]));

    let (node, errors) = build("Serial([Bad, On([]), Retry(times: 1, node: Bad)])");
    assert!(node.is_none());
    let places: Vec<&[Seg]> = errors.iter().map(|e| e.at.as_slice()).collect();
    assert_eq!(
        places,
        [
            &[Index(0), Index(0)][..],
            &[Index(0), Index(2), Field("node")][..]
        ]
    );
}

#[test]
fn prioritized_is_written_as_a_list_or_with_its_law() {
    let TestNode::Prioritized(f) = parse("Prioritized([On([0]), On([1])])") else {
        panic!()
    };
    assert_eq!(
        (f.form, f.levels.len(), f.named),
        (PriorityLaw::Projected, 2, false)
    );
    let TestNode::Prioritized(f) = parse("Prioritized(form: Exact, levels: [On([0]), On([1])])")
    else {
        panic!()
    };
    assert_eq!(
        (f.form, f.levels.len(), f.named),
        (PriorityLaw::Exact, 2, true)
    );
    let TestNode::Prioritized(f) = parse("Prioritized(levels: [On([0])], form: Projected)") else {
        panic!()
    };
    assert_eq!((f.form, f.levels.len()), (PriorityLaw::Projected, 1));
    let TestNode::Prioritized(f) = parse("Prioritized(levels: [On([0])])") else {
        panic!()
    };
    assert_eq!(f.form, PriorityLaw::Projected);

    // Errors are where they are written.
    let (msg, at) = parse_error::<TestNode>("Prioritized(form: Exakt, levels: [On([0])])");
    assert!(msg.contains("Exakt") && msg.contains("Exact"), "{msg}");
    assert_eq!(at, (1, 19));
    let (msg, at) = parse_error::<TestNode>("Prioritized(form: Exact,\n  level: [On([0])])");
    assert!(msg.contains("level") && msg.contains("levels"), "{msg}");
    assert_eq!(at.0, 2);
    let (msg, _) = parse_error::<TestNode>("Prioritized(form: Exact)");
    assert!(msg.contains("levels"), "{msg}");
    let (msg, _) = parse_error::<TestNode>("Prioritized(form: Exact, form: Exact, levels: [])");
    assert!(msg.contains("form"), "{msg}");

    // A level's build error is placed inside `levels` in the named shape.
    let (node, errors) = build("Serial([Prioritized(form: Exact, levels: [On([0]), Bad])])");
    assert!(node.is_none());
    let places: Vec<&[Seg]> = errors.iter().map(|e| e.at.as_slice()).collect();
    assert_eq!(
        places,
        [&[Index(0), Index(0), Field("levels"), Index(1)][..]]
    );
    let (node, errors) = build("Serial([Prioritized([On([0]), Bad])])");
    assert!(node.is_none());
    let places: Vec<&[Seg]> = errors.iter().map(|e| e.at.as_slice()).collect();
    assert_eq!(places, [&[Index(0), Index(0), Index(0), Index(1)][..]]);
    let (node, errors) = build("Prioritized(form: Exact, levels: [On([0]), On([1])])");
    assert!(errors.is_empty(), "{errors:?}");
    assert_eq!(node.expect("built").name(), "Prioritized");

    // Both fields are documented.
    let doc = <PrioritizedForm<TestNode> as Documented>::DOC;
    let fields: Vec<_> = doc.fields.iter().map(|f| f.name).collect();
    assert_eq!(fields, ["form", "levels"]);
    assert_eq!((doc.fields[0].syntax)(), "Projected | Exact");
}

#[test]
fn an_empty_combinator_is_an_error_at_the_combinator() {
    for name in ["Serial", "Prioritized", "Orthogonal", "Fallback"] {
        let (node, errors) = build(&format!("Retry(times: 1, node: {name}([]))"));
        assert!(node.is_none());
        assert_eq!(errors.len(), 1, "{name}");
        assert_eq!(
            errors[0].message,
            format!("`{name}` needs at least one child")
        );
        assert!(errors[0].help.is_some());
        assert_eq!(errors[0].at, [Field("node")]);
    }
}

#[test]
fn orthogonal_overlap_is_reported_at_the_later_child_pointing_at_the_earlier() {
    let (node, errors) = build("Serial([Orthogonal([On([0, 1]), On([2]), On([1, 0, 3])])])");
    assert!(node.is_none());
    let [e] = errors.as_slice() else {
        panic!("{errors:?}")
    };
    assert_eq!(
        e.message,
        "orthogonal overlap: children 0 and 2 of Orthogonal both command vx vy"
    );
    assert_eq!(
        e.help.as_deref(),
        Some(
            "Orthogonal children must own disjoint axes; to let one act only where the other \
             does not, use Prioritized"
        )
    );
    assert_eq!(e.at, [Index(0), Index(0), Index(0), Index(2)]);
    assert_eq!(
        e.also,
        [
            (
                vec![Index(0), Index(0), Index(0), Index(0)],
                "this child commands vx vy".to_owned()
            ),
            (
                vec![Index(0), Index(0), Index(0), Index(2)],
                "and so does this one".to_owned()
            ),
        ]
    );
}

fn detector(text: &str, plant: Option<PlantSpec>) -> (Option<Box<dyn Detector>>, Vec<FormError>) {
    let spec: TestEvent = parse(text);
    let mut b = TestBuilder {
        plant,
        ..TestBuilder::default()
    };
    let d = b.detector(&[], &spec);
    (d, b.errors)
}

#[test]
fn detector_forms_read_and_build() {
    assert!(matches!(parse("Done"), TestEvent::Done));
    assert!(matches!(parse::<DoneForm>("Done"), DoneForm));
    assert!(matches!(parse::<FailedForm>("Failed"), FailedForm));
    assert_eq!(<DoneForm as EventForm<Test>>::KIND, EventKind::DONE);
    assert_eq!(FailedForm::DOC.doc, "The phase's node reported failed.");

    let TestEvent::ForceAbove(f) = parse("ForceAbove(limit: 2.0)") else {
        panic!()
    };
    assert_eq!(f.source, ForceSourceForm::Any);
    assert_eq!(ForceAboveForm::DOC.fields[1].default, Some("Any"));
    let f: ForceAboveForm = parse("ForceAbove(limit: 2.0, source: Finger(1))");
    assert_eq!(f.source, ForceSourceForm::Finger(1));

    for (text, kind) in [
        ("Done", EventKind::DONE),
        ("Failed", EventKind::FAILED),
        ("After(seconds: 0.5)", EventKind::AFTER),
        (
            "ForceAbove(limit: 1.0, source: Wrist)",
            EventKind::FORCE_ABOVE,
        ),
    ] {
        let (d, errors) = detector(text, None);
        assert!(errors.is_empty(), "{text}: {errors:?}");
        assert_eq!(d.expect(text).kind(), kind);
    }
    let (d, _) = detector("ForceAbove(limit: 1.0, source: AnyFinger)", None);
    assert!(d.unwrap().needs().sensors.contains(SensorKind::FingerForce));
}

#[test]
fn detector_fields_are_checked() {
    let (msg, at) = parse_error::<ForceAboveForm>("ForceAbove(limit: 1.0, source: Finger(2))");
    assert_eq!(msg, "there is no finger 2: fingers are 0 and 1");
    assert_eq!(at, (1, 39));
    let (msg, at) = parse_error::<AfterForm>("After(seconds: -1.0)");
    assert_eq!(msg, "`seconds` must be greater than 0, got -1");
    assert_eq!(at, (1, 16));
    let (msg, _) = parse_error::<ForceAboveForm>("ForceAbove(limit: 0.0)");
    assert_eq!(msg, "`limit` must be greater than 0, got 0");

    let (d, errors) = detector("After(seconds: 1e30)", None);
    assert!(d.is_none());
    assert_eq!(
        errors[0].message,
        "`seconds` is out of range: 1e30 s does not fit the nanosecond clock"
    );
    assert_eq!(errors[0].at, [Field("seconds")]);
}

fn plant(sensors: &[SensorKind]) -> PlantSpec {
    let rate = deft_framework::SampleRate {
        period_ns: 1_000_000,
        latency_ns: 0,
    };
    PlantSpec {
        name: "bare",
        actuated: AxisSet::of(&[Axis::Vx]),
        modes: ModeSet::VELOCITY,
        sensors: sensors
            .iter()
            .map(|&kind| SensorSpec { kind, rate })
            .collect(),
        physics_step_ns: 1_000_000,
        control_period_ns: 1_000_000,
        up_in_base: nalgebra::Vector3::z(),
        safety: deft_framework::SafetyLimits::default(),
        max_command: deft_framework::AxisVector::repeat(f64::INFINITY),
    }
}

#[test]
fn force_above_any_needs_a_force_sensor_on_the_plant() {
    let (d, errors) = detector(
        "ForceAbove(limit: 1.0)",
        Some(plant(&[SensorKind::ToolPose])),
    );
    assert!(d.is_none());
    assert_eq!(
        errors[0].message,
        "`ForceAbove` watches force sensors, and plant `bare` has none"
    );
    assert!(errors[0].at.is_empty());
    for sensor in [SensorKind::WristForce, SensorKind::FingerForce] {
        let (d, errors) = detector("ForceAbove(limit: 1.0)", Some(plant(&[sensor])));
        assert!(d.is_some() && errors.is_empty());
    }
}

#[test]
fn forms_are_form_values() {
    fn is_form_value<T: FormValue>() {}
    is_form_value::<SerialForm<TestNode>>();
    is_form_value::<RetryForm<TestNode>>();
    is_form_value::<ForceSourceForm>();
    is_form_value::<DoneForm>();
}

/// A phase machine of two phases, `a` and `b`, whose transitions are written in `a_on`.
fn machine(a_on: &str, b_name: &str) -> String {
    format!(
        r#"Phases(start: "a", phases: [
            Phase(name: "a", run: On([0]), on: [{a_on}]),
            Phase(name: "{b_name}", run: On([1]), on: [(Done, Succeed)]),
        ], guards: [(After(seconds: 9.0), Fail)])"#
    )
}

fn paths(errors: &[FormError]) -> Vec<(Vec<Seg>, String)> {
    errors
        .iter()
        .map(|e| (e.at.clone(), e.message.clone()))
        .collect()
}

#[test]
fn a_phase_machine_builds_and_names_its_phases() {
    let (node, errors) = build(&machine(r#"(Done, "b")"#, "b"));
    assert!(errors.is_empty(), "{errors:?}");
    assert_eq!(node.unwrap().phase_names(), ["a", "b"]);
}

#[test]
fn phase_names_targets_and_reachability_are_checked_at_their_values() {
    let (node, errors) = build(&machine(r#"(Done, "B")"#, "b"));
    assert!(node.is_none());
    let at = vec![Field("phases"), Index(0), Field("on"), Index(0), Index(1)];
    assert_eq!(
        paths(&errors),
        [(at, "there is no phase `B` to go to".into())]
    );
    assert_eq!(errors[0].help.as_deref(), Some("did you mean `b`?"));

    let (_, errors) = build(&machine(r#"(After(seconds: 1.0), Fail)"#, "b"));
    let name = vec![Field("phases"), Index(1), Field("name")];
    assert_eq!(
        paths(&errors),
        [(
            name,
            "phase `b` is unreachable: no transition from `a` leads to it".into()
        )]
    );

    let (_, errors) = build(&machine(r#"(Done, "a")"#, "a"));
    assert_eq!(errors[0].message, "two phases are named `a`");
    assert_eq!(
        errors[0].also[0].0,
        [Field("phases"), Index(0), Field("name")]
    );
}

#[test]
fn a_transition_that_can_never_fire_is_an_error_at_its_event() {
    // The second `Done` waits on the event the first is taken on.
    let (node, errors) = build(&machine(r#"(Done, "b"), (Done, Fail)"#, "b"));
    assert!(node.is_none());
    assert_eq!(errors.len(), 1, "{errors:?}");
    assert_eq!(
        errors[0].at,
        [Field("phases"), Index(0), Field("on"), Index(1), Index(0)]
    );
    assert!(
        errors[0]
            .message
            .starts_with("transition 1 of phase `a` can never fire"),
        "{}",
        errors[0].message
    );
    assert_eq!(
        errors[0].also[0].0,
        [Field("phases"), Index(0), Field("on"), Index(0), Index(0)]
    );
    // A guard on the same event wins over the phase's own transition.
    let (_, errors) = build(&machine(r#"(Done, "b"), (After(seconds: 9.0), "b")"#, "b"));
    assert_eq!(errors.len(), 1, "{errors:?}");
    assert!(
        errors[0]
            .message
            .contains("guard 0 waits on the same event"),
        "{}",
        errors[0].message
    );
    // Different parameters are different events.
    let (node, errors) = build(&machine(r#"(Done, "b"), (After(seconds: 1.0), "b")"#, "b"));
    assert!(errors.is_empty() && node.is_some(), "{errors:?}");
}
