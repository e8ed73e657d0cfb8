//! The three ways of combining nodes (§4.2.4): in turn, by strict priority, and on
//! disjoint axes.

mod orthogonal;
mod prioritized;
mod serial;

pub use orthogonal::{Orthogonal, OverlapError};
pub use prioritized::{Prioritized, combine_prioritized};
pub use serial::Serial;

use crate::needs::Needs;
use crate::node::{Node, Status, TickContext};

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
