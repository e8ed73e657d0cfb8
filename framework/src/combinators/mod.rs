//! The ways of combining nodes, each with its file form: the three of §4.2.4 (in turn,
//! by strict priority, on disjoint axes) and the recovery combinators behaviour-tree
//! users expect (`Fallback`, `Retry`, `Timeout`).

mod fallback;
mod in_turn;
mod orthogonal;
mod prioritized;
mod retry;
mod serial;
mod timeout;

pub use fallback::{Fallback, FallbackForm};
pub use orthogonal::{Orthogonal, OrthogonalForm, OverlapError};
pub use prioritized::{Prioritized, PrioritizedForm, PriorityLaw, combine_prioritized};
pub use retry::{Retry, RetryForm};
pub use serial::{Serial, SerialForm};
pub use timeout::{Timeout, TimeoutForm};

use crate::form::{Builder, FormError, Seg, Vocabulary};
use crate::needs::Needs;
use crate::node::{Node, Status, TickContext};

/// Builds the children of a list combinator written `name([child, ...])` (child `i` is
/// at `[0, i]` of the form's value), reporting every child's errors, and an empty list
/// as an error at the combinator: a combination of nothing has nothing to do, and is
/// more likely an unfinished edit than a wish. `None` if anything failed.
fn build_children<V: Vocabulary>(
    name: &str,
    children: &[V::Node],
    b: &mut dyn Builder<V>,
) -> Option<Vec<Box<dyn Node>>> {
    build_children_at(name, Seg::Index(0), children, b)
}

/// [`build_children`] for a list written at `list` of the form's value (`levels` of
/// `Prioritized(form: Exact, levels: [...])`): child `i` is at `[list, i]`.
fn build_children_at<V: Vocabulary>(
    name: &str,
    list: Seg,
    children: &[V::Node],
    b: &mut dyn Builder<V>,
) -> Option<Vec<Box<dyn Node>>> {
    if children.is_empty() {
        b.error(
            FormError::new(format!("`{name}` needs at least one child")).with_help(format!(
                "write the nodes it combines inside the brackets: `{name}([MoveTo(...), ...])`"
            )),
        );
        return None;
    }
    // Every child is built (no short cut), so that all their errors are reported.
    let built: Vec<Option<Box<dyn Node>>> = children
        .iter()
        .enumerate()
        .map(|(i, child)| b.node(&[list, Seg::Index(i)], child))
        .collect();
    built.into_iter().collect()
}

/// Status of a parallel combination: failed if any child failed, done when every child
/// is done, running otherwise. Consumes the whole iterator, so every child is ticked
/// even after one has failed.
fn all_done(statuses: impl Iterator<Item = Status>) -> Status {
    statuses.fold(Status::Done, |acc, s| match (acc, s) {
        (Status::Failed, _) | (_, Status::Failed) => Status::Failed,
        (Status::Running, _) | (_, Status::Running) => Status::Running,
        _ => Status::Done,
    })
}

fn union_needs(children: &[Box<dyn Node>]) -> Needs {
    children.iter().fold(Needs::NONE, |n, c| n.union(c.needs()))
}

fn start_all(children: &mut [Box<dyn Node>], ctx: &TickContext) {
    children.iter_mut().for_each(|c| c.start(ctx));
}

fn halt_all(children: &mut [Box<dyn Node>], ctx: &TickContext) {
    children.iter_mut().for_each(|c| c.halt(ctx));
}
