//! `Retry`: one child, started again after it fails, a bounded number of times.

use crate::effort::Effort;
use crate::form::{Builder, FormError, NodeForm, Seg, Vocabulary};
use crate::needs::Needs;
use crate::node::{Node, Status, TickContext};

/// Runs its child up to `attempts` times in all. When the child reports `Failed` and
/// attempts are left, the rows and mode request it made this tick are taken back, it
/// is halted, started again and ticked in the same tick (as a `Serial` hands over). The
/// `Retry` reports the child's status otherwise: done when the child is done (the child
/// stays active, holding its goal), failed when the last attempt fails. Starting the
/// `Retry` starts the count afresh.
pub struct Retry {
    child: Box<dyn Node>,
    attempts: u32,
    attempt: u32,
}

impl Retry {
    /// Most attempts a task file may give a `Retry`. A child that fails at once is
    /// restarted within the same tick, so the attempts bound the work of one control
    /// tick; past a thousand, a task is looping rather than retrying.
    pub const MAX_ATTEMPTS: u32 = 1000;

    /// Runs `child` up to `attempts` times (0 is taken as 1: the child always gets its
    /// first attempt).
    pub fn new(child: Box<dyn Node>, attempts: u32) -> Self {
        Retry {
            child,
            attempts: attempts.max(1),
            attempt: 1,
        }
    }

    /// The current attempt, from 1.
    pub fn attempt(&self) -> u32 {
        self.attempt
    }
}

impl Node for Retry {
    fn name(&self) -> &'static str {
        "Retry"
    }

    fn needs(&self) -> Needs {
        self.child.needs()
    }

    fn start(&mut self, ctx: &TickContext) {
        self.attempt = 1;
        self.child.start(ctx);
    }

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        let mark = effort.mark();
        loop {
            let status = self.child.tick(ctx, effort);
            if status != Status::Failed || self.attempt >= self.attempts {
                return status;
            }
            effort.rewind(mark);
            self.child.halt(ctx);
            self.attempt += 1;
            self.child.start(ctx);
        }
    }

    fn halt(&mut self, ctx: &TickContext) {
        self.child.halt(ctx);
    }
}

/// `#[check(attempts)]`: at least one attempt, and at most [`Retry::MAX_ATTEMPTS`].
fn attempts(name: &'static str, n: &u32) -> Result<(), FormError> {
    if *n == 0 {
        Err(FormError::new(format!("`{name}` must be at least 1"))
            .with_help("`times` counts every attempt, the first included: 1 runs the node once"))
    } else if *n > Retry::MAX_ATTEMPTS {
        Err(FormError::new(format!(
            "`{name}` must be at most {}, got {n}",
            Retry::MAX_ATTEMPTS
        )))
    } else {
        Ok(())
    }
}

crate::form! {
    /// Runs `node` up to `times` times in all: after it fails it is halted and started
    /// again in the same tick. Done when the node is done; failed when its last attempt
    /// fails.
    RetryForm<N> as "Retry" {
        /// Attempts in all, the first included (1 to 1000).
        #[check(attempts)]
        times: u32,
        /// The node to run.
        node: Box<N>,
    }
}

impl<V: Vocabulary> NodeForm<V> for RetryForm<V::Node> {
    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        let child = b.node(&[Seg::Field("node")], &self.node)?;
        Some(Box::new(Retry::new(child, self.times)))
    }
}
