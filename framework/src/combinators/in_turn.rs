//! One child at a time, handing over on a status: what `Serial` (on `Done`) and
//! `Fallback` (on `Failed`) share.

use crate::effort::Effort;
use crate::needs::Needs;
use crate::node::{Node, Status, TickContext};

/// Ticks its active child; when that child reports `hand_over`, the rows and mode
/// request it made this tick are taken back, it is halted, and the next child is started
/// and ticked in the same tick (so a handover costs no idle tick, and the child handing
/// over adds nothing to the command). Any other status, or the last child's, is the
/// result; the active child stays active until the next handover or the halt.
pub(super) struct InTurn {
    children: Vec<Box<dyn Node>>,
    active: usize,
    hand_over: Status,
    /// What an empty list reports.
    empty: Status,
}

impl InTurn {
    pub(super) fn new(children: Vec<Box<dyn Node>>, hand_over: Status, empty: Status) -> Self {
        InTurn {
            children,
            active: 0,
            hand_over,
            empty,
        }
    }

    pub(super) fn active(&self) -> usize {
        self.active
    }

    pub(super) fn needs(&self) -> Needs {
        super::union_needs(&self.children)
    }

    pub(super) fn start(&mut self, ctx: &TickContext) {
        self.active = 0;
        if let Some(first) = self.children.first_mut() {
            first.start(ctx);
        }
    }

    pub(super) fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        let last = match self.children.len() {
            0 => return self.empty,
            n => n - 1,
        };
        let mark = effort.mark();
        loop {
            let status = self.children[self.active].tick(ctx, effort);
            if status != self.hand_over || self.active == last {
                return status;
            }
            effort.rewind(mark);
            self.children[self.active].halt(ctx);
            self.active += 1;
            self.children[self.active].start(ctx);
        }
    }

    pub(super) fn halt(&mut self, ctx: &TickContext) {
        if let Some(active) = self.children.get_mut(self.active) {
            active.halt(ctx);
        }
    }
}
