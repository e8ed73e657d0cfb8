//! How forms become running things: [`NodeForm`] (a node), [`EventForm`] (a detector),
//! [`PlantForm`] (a plant), each built through a [`Builder`] that knows the task's whole
//! vocabulary, places errors at their line and column, and checks what is built against
//! the plant.

use crate::detector::Detector;
use crate::event_kind::EventKind;
use crate::node::Node;
use crate::plant::{Plant, PlantSpec};
use crate::store::{FlowRecorder, StoreReader, StoreWriter, ValueType};

use super::doc::{Documented, ItemDoc};
use super::error::{FormError, Seg};
use super::value::FormValue;

/// The vocabularies a task file is written in: the node forms and the event forms it
/// may name. The one list of names lives in `tasks`, which makes an enum of each; a
/// combinator's form is generic over them so that its children can be any node.
pub trait Vocabulary: 'static {
    /// Any node a task may name.
    type Node: FormValue;
    /// Any event a transition or guard may wait for (equal events are the same event:
    /// a later transition on an equal event can never fire).
    type Event: PartialEq + FormValue;
}

/// What a form can ask while it is built: its children built, errors placed, the plant.
/// Paths are relative to the form being built.
pub trait Builder<V: Vocabulary> {
    /// Builds the child node at `at` (errors are placed there); `None` if it had any.
    fn node(&mut self, at: &[Seg], spec: &V::Node) -> Option<Box<dyn Node>>;
    /// Builds the detector at `at`; `None` if it had errors.
    fn detector(&mut self, at: &[Seg], spec: &V::Event) -> Option<Box<dyn Detector>>;
    /// Reports a problem (its `at` relative to the form being built).
    fn error(&mut self, error: FormError);
    /// The plant the task will run on, when it is known (a scenario, or `--plant`).
    fn plant(&self) -> Option<&PlantSpec>;
    /// The bare identifier written at `at` (serde hands a bare word such as `Succeed`
    /// over as a unit value, without its text).
    fn word_at(&self, at: &[Seg]) -> String;
    /// A "did you mean …?" help for a name that is not one of `candidates`.
    fn did_you_mean(&self, found: &str, candidates: &[&str]) -> Option<String>;
    /// Declares that the node being built stores a `ty` under `name` (written at `at`)
    /// once it is done, or once it fires if it is a detector; `None` after reporting a
    /// problem. See [`crate::store`].
    fn store_write(&mut self, at: &[Seg], name: &str, ty: ValueType) -> Option<StoreWriter>;
    /// Declares that the node being built reads the `ty` stored under `name` (written at
    /// `at`) when it starts; `None` after reporting a problem.
    fn store_read(&mut self, at: &[Seg], name: &str, ty: ValueType) -> Option<StoreReader>;
    /// The data flow being recorded, where a combinator says how it runs its children
    /// ([`FlowRecorder::sequence`]) and a detector that it means "done".
    fn flow(&mut self) -> &mut FlowRecorder;
}

/// A node's file form.
pub trait NodeForm<V: Vocabulary>: Documented {
    /// The node, or `None` after reporting what is wrong through `b`. The builder
    /// checks the node's needs against the plant afterwards.
    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Node>>;
}

/// An event's file form: a detector configuration.
pub trait EventForm<V: Vocabulary>: Documented {
    /// The kind of event its detector raises (the name metrics use for it).
    const KIND: EventKind;
    /// The detector, or `None` after reporting what is wrong through `b`.
    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Detector>>;
}

/// A plant's scenario-file form: the plant, its world and its sensors.
pub trait PlantForm: Documented {
    /// The items the form names below it (its objects, fixtures, motion programs), for
    /// `deft list`.
    const PARTS: &'static [ItemDoc] = &[];
    /// The plant, or what is wrong (at the field, relative to the plant's form).
    fn build(&self) -> Result<Box<dyn Plant>, FormError>;
    /// The plant with every field at its default (for checking a task file against a
    /// plant by name).
    fn default_plant() -> Result<Box<dyn Plant>, FormError>
    where
        Self: Sized;
}
