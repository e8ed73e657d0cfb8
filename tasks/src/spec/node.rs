//! `NodeSpec`: every node a task file can name.

use serde::Deserialize;

use super::phases::PhasesSpec;
use super::primitives::*;
use crate::check::{Check, Checker};

/// A node of a task tree, as written in a task file.
#[derive(Clone, Debug, PartialEq, Deserialize)]
pub enum NodeSpec {
    /// Children in turn, each until it is done.
    Serial(Vec<NodeSpec>),
    /// Strict priority, first child highest.
    Prioritized(Vec<NodeSpec>),
    /// Children on disjoint axes, all at once.
    Orthogonal(Vec<NodeSpec>),
    /// An event-driven phase machine.
    Phases(PhasesSpec),
    /// See [`MoveToSpec`].
    MoveTo(MoveToSpec),
    /// See [`StayOnLineSpec`].
    StayOnLine(StayOnLineSpec),
    /// See [`TurnToSpec`].
    TurnTo(TurnToSpec),
    /// See [`MakeContactSpec`].
    MakeContact(MakeContactSpec),
    /// See [`MakeTwoFingerContactSpec`].
    MakeTwoFingerContact(MakeTwoFingerContactSpec),
    /// See [`IncreaseGraspForceSpec`].
    IncreaseGraspForce(IncreaseGraspForceSpec),
}

impl NodeSpec {
    /// The children of a combinator (none for leaves and `Phases`).
    pub fn children(&self) -> Option<&[NodeSpec]> {
        match self {
            NodeSpec::Serial(c) | NodeSpec::Prioritized(c) | NodeSpec::Orthogonal(c) => Some(c),
            _ => None,
        }
    }
}

impl Check for NodeSpec {
    fn check(&self, c: &mut Checker) {
        match self {
            NodeSpec::Serial(children)
            | NodeSpec::Prioritized(children)
            | NodeSpec::Orthogonal(children) => c.index(0, |c| children.check(c)),
            NodeSpec::Phases(s) => s.check(c),
            NodeSpec::MoveTo(s) => s.check(c),
            NodeSpec::StayOnLine(s) => s.check(c),
            NodeSpec::TurnTo(s) => s.check(c),
            NodeSpec::MakeContact(s) => s.check(c),
            NodeSpec::MakeTwoFingerContact(s) => s.check(c),
            NodeSpec::IncreaseGraspForce(s) => s.check(c),
        }
    }
}
