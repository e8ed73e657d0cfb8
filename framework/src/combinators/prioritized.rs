//! `Prioritized`: a strict hierarchy of tasks, first child highest (§4.2.4, eq 4.7).

use crate::command::AxisVector;
use crate::effort::Effort;
use crate::form::{Builder, Documented, FormValue, ItemDoc, NodeForm, Vocabulary};
use crate::linalg::{NullSpace, TaskSolve};
use crate::needs::Needs;
use crate::node::{Node, Status, TickContext};

/// Combines children by strict priority: each child acts only in the null space of all
/// the children above it,
///
/// `s = Σₖ N_{k−1} Jₖ⁺ ẋₖ`, with `N_{k−1} = I − Q Qᵀ` and `Q` an orthonormal basis of
/// the rows of `J₁ … J_{k−1}`.
///
/// For two levels this is exactly eq 4.7, `s = −J⁺e + (I − J⁺J) s_t`, with `s_t` the
/// lower task's own solution. For more levels the projector is the *augmented* one
/// (onto the common null space of every higher task), built recursively one level at a
/// time; that is what makes the hierarchy strict: no lower level can disturb anything a
/// higher level constrains, whatever the levels' Jacobians. (Projecting each level only
/// by its parent's null space, `N₁(s₂ + N₂ s₃)`, would let level 3 leak into level 2.)
///
/// `Jₖ⁺` is the singular-value-damped pseudo-inverse of [`TaskSolve`], so a singular
/// Jacobian gives a finite command, while a well-conditioned one is met exactly. The
/// null-space projector is built from the undamped row space, so damping never lets a
/// lower level leak into a higher one.
///
/// The result is emitted as task rows along an orthonormal basis `qᵢ` of every direction
/// the hierarchy constrains, with desired velocities `qᵢ·s`: solving them alone gives
/// back `s` exactly, and a parent (an `Orthogonal`, or another `Prioritized` with this
/// one as a level) sees exactly the directions constrained here and no others. Done
/// when all children are done; failed as soon as one fails. The first child's mode
/// request wins.
pub struct Prioritized {
    children: Vec<Box<dyn Node>>,
    levels: Vec<Effort>,
}

impl Prioritized {
    /// A prioritised combination, `children[0]` highest.
    pub fn new(children: Vec<Box<dyn Node>>) -> Self {
        let levels = vec![Effort::new(); children.len()];
        Prioritized { children, levels }
    }
}

/// The command velocity of a strict hierarchy of efforts, highest first, and the
/// orthonormal basis of every direction the hierarchy constrains (`s` lies in its span).
pub fn combine_prioritized(levels: &[Effort]) -> (AxisVector, NullSpace) {
    let mut s = AxisVector::zeros();
    let mut null_space = NullSpace::full();
    for level in levels {
        let task = TaskSolve::of(level.jacobian(), level.task_velocity());
        let mut contribution = task.solution;
        null_space.project(&mut contribution);
        s += contribution;
        for v in task.row_space() {
            null_space.constrain(v);
        }
    }
    (s, null_space)
}

impl Node for Prioritized {
    fn name(&self) -> &'static str {
        "Prioritized"
    }

    fn needs(&self) -> Needs {
        super::union_needs(&self.children)
    }

    fn start(&mut self, ctx: &TickContext) {
        super::start_all(&mut self.children, ctx);
    }

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        let levels = &mut self.levels;
        let status = super::all_done(self.children.iter_mut().zip(levels.iter_mut()).map(
            |(child, level)| {
                level.clear();
                child.tick(ctx, level)
            },
        ));
        let (s, constrained) = combine_prioritized(levels);
        for level in levels.iter() {
            if let Some(mode) = level.mode() {
                effort.request_mode(mode);
            }
            if level.overflowed() {
                effort.flag_overflow();
            }
        }
        for q in constrained.basis() {
            effort.push_row(*q, q.dot(&s));
        }
        status
    }

    fn halt(&mut self, ctx: &TickContext) {
        super::halt_all(&mut self.children, ctx);
    }
}

/// The file form of [`Prioritized`]: `Prioritized([highest, ..., lowest])`.
#[derive(Clone, Debug, PartialEq, serde::Deserialize)]
#[serde(transparent)]
pub struct PrioritizedForm<N>(pub Vec<N>);

impl<N> Documented for PrioritizedForm<N> {
    const DOC: ItemDoc = ItemDoc::positional(
        "Prioritized",
        "Prioritized([highest, ..., lowest])",
        "Strict priority (eq 4.7): each child acts only in the null space of all children above it, \
         with a damped pseudo-inverse near singularities. Done when all children are done.",
    );
}

impl<N> FormValue for PrioritizedForm<N> {
    fn syntax() -> String {
        "Prioritized([...])".into()
    }
}

impl<V: Vocabulary> NodeForm<V> for PrioritizedForm<V::Node> {
    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        let children = super::build_children("Prioritized", &self.0, b)?;
        Some(Box::new(Prioritized::new(children)))
    }
}
