//! Test helpers for the file forms: reading one from text as a task file is read, and
//! building it through a builder that knows no other forms.

use deft_framework::form::{Builder, EventForm, FormError, NodeForm, Seg, Vocabulary};
use deft_framework::store::{FlowRecorder, StoreReader, StoreWriter, ValueType};
use deft_framework::{
    Detector, Effort, Harness, Needs, Node, Percepts, PlantSpec, Status, TickContext,
};
use ron::extensions::Extensions;
use serde::de::DeserializeOwned;

/// A vocabulary with no other forms: the forms of this crate build no children.
pub struct NoVocabulary;

impl Vocabulary for NoVocabulary {
    type Node = ();
    type Event = ();
}

/// Collects the errors a form reports while it is built, and its stored values.
#[derive(Default)]
pub struct TestBuilder {
    pub errors: Vec<FormError>,
    /// What `word_at` answers (a test of `Stored(...)` sets it to `Stored`).
    pub word: String,
    pub flow: FlowRecorder,
}

impl Builder<NoVocabulary> for TestBuilder {
    fn node(&mut self, _: &[Seg], _: &()) -> Option<Box<dyn Node>> {
        None
    }
    fn detector(&mut self, _: &[Seg], _: &()) -> Option<Box<dyn Detector>> {
        None
    }
    fn error(&mut self, error: FormError) {
        self.errors.push(error);
    }
    fn plant(&self) -> Option<&PlantSpec> {
        None
    }
    fn word_at(&self, _: &[Seg]) -> String {
        self.word.clone()
    }
    fn did_you_mean(&self, _: &str, _: &[&str]) -> Option<String> {
        None
    }
    fn store_write(&mut self, at: &[Seg], name: &str, ty: ValueType) -> Option<StoreWriter> {
        self.flow
            .write(at, name, ty)
            .map_err(|e| self.errors.push(e))
            .ok()
    }
    fn store_read(&mut self, at: &[Seg], name: &str, ty: ValueType) -> Option<StoreReader> {
        self.flow
            .read(at, name, ty)
            .map_err(|e| self.errors.push(e))
            .ok()
    }
    fn flow(&mut self) -> &mut FlowRecorder {
        &mut self.flow
    }
}

/// `text` read with the extensions task files are read with.
pub fn read<T: DeserializeOwned>(text: &str) -> Result<T, ron::error::SpannedError> {
    ron::Options::default()
        .with_default_extension(Extensions::UNWRAP_VARIANT_NEWTYPES | Extensions::IMPLICIT_SOME)
        .from_str(text)
}

/// The message (with its help after [`FormError::HELP_SEPARATOR`], as the loader gets
/// it) of reading `text` as a `T`, and the 1-based column its span starts at (the text
/// is one line); panics if it reads.
pub fn read_error<T: DeserializeOwned + std::fmt::Debug>(text: &str) -> (String, usize) {
    let e = read::<T>(text).unwrap_err();
    assert_eq!(e.span.start.line, 1, "{e}");
    (e.code.to_string(), e.span.start.col)
}

/// The column (1-based) at which the value of `field` starts in `text` (written
/// `field: value`, once).
pub fn col(text: &str, field: &str) -> usize {
    let key = format!("{field}: ");
    text.find(&key).expect("the field in the text") + key.len() + 1
}

/// The node `form` builds, which must build without errors.
pub fn build_node<F: NodeForm<NoVocabulary>>(form: &F) -> Box<dyn Node> {
    let mut b = TestBuilder::default();
    let node = form.build(&mut b);
    assert_eq!(b.errors, []);
    node.expect("a node")
}

/// The detector `form` builds, which must build without errors.
pub fn build_detector<F: EventForm<NoVocabulary>>(form: &F) -> Box<dyn Detector> {
    let mut b = TestBuilder::default();
    let detector = form.build(&mut b);
    assert_eq!(b.errors, []);
    detector.expect("a detector")
}

/// The errors `form` reports while it is built, which must build nothing.
pub fn build_errors<F: EventForm<NoVocabulary>>(form: &F) -> Vec<FormError> {
    let mut b = TestBuilder::default();
    assert!(form.build(&mut b).is_none(), "built");
    b.errors
}

/// A built node, for the harness.
struct Boxed(Box<dyn Node>);

impl Node for Boxed {
    fn name(&self) -> &'static str {
        self.0.name()
    }
    fn needs(&self) -> Needs {
        self.0.needs()
    }
    fn start(&mut self, ctx: &TickContext) {
        self.0.start(ctx);
    }
    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        self.0.tick(ctx, effort)
    }
    fn halt(&mut self, ctx: &TickContext) {
        self.0.halt(ctx);
    }
}

/// Asserts that the node `form` builds is `expected`: the same name and needs, and the
/// same status and effort on every tick of `script`.
pub fn assert_builds<F: NodeForm<NoVocabulary>, N: Node>(
    form: &F,
    expected: N,
    script: &[Percepts],
) {
    let built = build_node(form);
    assert_eq!(built.name(), expected.name());
    assert_eq!(built.needs(), expected.needs());
    let mut a = Harness::new(Boxed(built), 10_000_000);
    let mut b = Harness::new(expected, 10_000_000);
    for p in script {
        let (x, y) = (a.tick(p), b.tick(p));
        assert_eq!((x.status, x.effort), (y.status, y.effort));
    }
}
