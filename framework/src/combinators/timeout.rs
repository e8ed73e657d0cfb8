//! `Timeout`: one child, failed if it takes too long.

use crate::effort::Effort;
use crate::form::check::{at_most, positive};
use crate::form::{Builder, FormError, NodeForm, Seg, Vocabulary};
use crate::needs::Needs;
use crate::node::{Node, Status, TickContext};
use crate::time::{Nanos, seconds_to_nanos};

/// Reports its child's status until `limit_ns` has passed since the `Timeout` was
/// started; from the first tick at or after that instant it fails, halting the child
/// then (the child is not ticked again, and the `Timeout`'s own halt does not halt it a
/// second time). A child that is done before the limit keeps being ticked and reported,
/// holding its goal, until the limit or the `Timeout`'s halt. Starting the `Timeout`
/// again starts the child and the clock afresh.
pub struct Timeout {
    child: Box<dyn Node>,
    limit_ns: Nanos,
    deadline_ns: Nanos,
    child_active: bool,
}

impl Timeout {
    /// Fails `child` once `limit_ns` has passed since the start.
    pub fn new(child: Box<dyn Node>, limit_ns: Nanos) -> Self {
        Timeout {
            child,
            limit_ns,
            deadline_ns: 0,
            child_active: false,
        }
    }
}

impl Node for Timeout {
    fn name(&self) -> &'static str {
        "Timeout"
    }

    fn needs(&self) -> Needs {
        self.child.needs()
    }

    fn start(&mut self, ctx: &TickContext) {
        self.deadline_ns = ctx.now_ns.saturating_add(self.limit_ns);
        self.child.start(ctx);
        self.child_active = true;
    }

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        if ctx.now_ns >= self.deadline_ns {
            if self.child_active {
                self.child.halt(ctx);
                self.child_active = false;
            }
            return Status::Failed;
        }
        self.child.tick(ctx, effort)
    }

    fn halt(&mut self, ctx: &TickContext) {
        if self.child_active {
            self.child.halt(ctx);
            self.child_active = false;
        }
    }
}

/// `#[check(time_limit)]`: positive and at most an hour, s.
fn time_limit(name: &'static str, s: &f64) -> Result<(), FormError> {
    positive(name, s)?;
    at_most(3600.0)(name, s)
}

crate::form! {
    /// Runs `node`, and fails (halting it) once `seconds` have passed since the
    /// `Timeout` started; until then it reports the node's status.
    TimeoutForm<N> as "Timeout" {
        /// Time limit, s (at most an hour).
        #[check(time_limit)]
        seconds: f64,
        /// The node to run.
        node: Box<N>,
    }
}

impl<V: Vocabulary> NodeForm<V> for TimeoutForm<V::Node> {
    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        // At most an hour (checked as read), so the limit always fits the clock.
        let limit_ns = seconds_to_nanos(self.seconds).unwrap_or(Nanos::MAX);
        let child = b.node(&[Seg::Field("node")], &self.node)?;
        Some(Box::new(Timeout::new(child, limit_ns)))
    }
}
