//! `Prioritized`: a strict hierarchy of tasks, first child highest (§4.2.4, eq 4.7), by
//! either of two laws ([`PriorityLaw`]).

mod exact;
mod form;
mod projected;

pub use form::PrioritizedForm;

use crate::command::AxisVector;
use crate::effort::Effort;
use crate::linalg::NullSpace;
use crate::needs::Needs;
use crate::node::{Node, Status, TickContext};

/// How a [`Prioritized`] combines its levels. Both are strict (no level can disturb
/// anything a level above it constrains), bounded near singularities (every inverse is
/// damped), allocation-free, and agree whenever each level's rows are orthogonal to,
/// or contained in, the rows above it (axis rows: every shipped scenario), except
/// inside the damping band of a near-singular level of several rows (`Projected` damps
/// relative to its `σ_max`, `Exact` relative to its `‖Jₖ‖_F`).
///
/// They differ when a lower level's rows lean on a higher level's. Take
/// `J₁ = vx, ẋ₁ = 1` over `J₂ = vx + vy, ẋ₂ = 0`, both met by `s = vx − vy`:
///
/// * `Projected` solves level 2 on its own, `J₂⁺ẋ₂ = 0`, and projects that off `vx`:
///   `s = vx`, so `J₂ s = 1` where 0 was asked. With `ẋ₁ = 0, ẋ₂ = 1` it gives
///   `s = 0.5 vy`, half of the requested `J₂ s = 1`.
/// * `Exact` solves level 2 for what is left of it in level 1's null space:
///   `s = vx + (J₂P₁)⁺(ẋ₂ − J₂ vx) = vx − vy`, meeting both.
///
/// The default is `Projected`: it is the thesis's law (eq 4.7), which every scenario
/// reproduces, and it keeps the command small near singular configurations (a lower
/// level never asks more than its own `J⁺ẋ`, whereas `Exact` amplifies what is left of
/// a level by `1/σ` of its projected rows, up to the damping threshold). Choose `Exact`
/// when the lower levels' rows couple with the higher ones' and must actually be met.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Deserialize)]
#[serde(rename = "form")]
pub enum PriorityLaw {
    /// Eq 4.7 generalised: `s = Σₖ N_{k−1} Jₖ⁺ ẋₖ`. Each level is solved alone and
    /// projected into the null space of the levels above; it is met exactly only where
    /// its rows are orthogonal to theirs.
    #[default]
    Projected,
    /// The task-priority solution (Siciliano–Slotine, Baerlocher–Boulic):
    /// `sₖ = sₖ₋₁ + (Jₖ Pₖ₋₁)⁺ (ẋₖ − Jₖ sₖ₋₁)`, each level by damped least squares in
    /// the null space of the levels above it. Meets every level that is feasible
    /// together with the levels above it, and the least-squares best of the rest.
    Exact,
}

crate::form_value!(PriorityLaw => "Projected | Exact");

/// Combines children by strict priority: each child acts only in the null space of all
/// the children above it, by the law [`PriorityLaw`] chooses (`Projected`, eq 4.7, by
/// default; see there for when each is right, with a two-row example).
///
/// `Projected`: `s = Σₖ N_{k−1} Jₖ⁺ ẋₖ`, with `N_{k−1} = I − Q Qᵀ` and `Q` an orthonormal
/// basis of the rows of `J₁ … J_{k−1}`. For two levels this is exactly eq 4.7,
/// `s = −J⁺e + (I − J⁺J) s_t`, with `s_t` the lower task's own solution.
///
/// `Exact`: `sₖ = sₖ₋₁ + (Jₖ Pₖ₋₁)⁺ (ẋₖ − Jₖ sₖ₋₁)`, the pseudo-inverse damped below
/// `DAMPING_THRESHOLD · ‖Jₖ‖_F` (so a level whose rows nearly lie in the rows above it,
/// an algorithmic singularity, gets a bounded command instead of `1/σ`).
///
/// For more levels the projector is the *augmented* one (onto the common null space of
/// every higher task), built recursively one level at a time; that is what makes the
/// hierarchy strict: no lower level can disturb anything a higher level constrains,
/// whatever the levels' Jacobians. (Projecting each level only by its parent's null
/// space, `N₁(s₂ + N₂ s₃)`, would let level 3 leak into level 2.) Pseudo-inverses are
/// singular-value damped ([`TaskSolve`](crate::linalg::TaskSolve)), so a singular
/// Jacobian gives a finite command, while a well-conditioned one is met exactly. The
/// null-space projector is built from the undamped row space, so damping never lets a
/// lower level leak into a higher one. Rank and null-space thresholds are relative to
/// each task's own scale, so scaling a task's rows and velocities leaves what it does
/// unchanged.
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
    law: PriorityLaw,
}

impl Prioritized {
    /// A prioritised combination by the default law (`Projected`, eq 4.7),
    /// `children[0]` highest.
    pub fn new(children: Vec<Box<dyn Node>>) -> Self {
        Self::with_law(PriorityLaw::default(), children)
    }

    /// A prioritised combination by `law`, `children[0]` highest.
    pub fn with_law(law: PriorityLaw, children: Vec<Box<dyn Node>>) -> Self {
        let levels = vec![Effort::new(); children.len()];
        Prioritized {
            children,
            levels,
            law,
        }
    }

    /// The law combining the levels.
    pub fn law(&self) -> PriorityLaw {
        self.law
    }
}

/// The command velocity of a strict hierarchy of efforts, highest first, by `law`, and
/// the orthonormal basis of every direction the hierarchy constrains (`s` lies in its
/// span).
pub fn combine_prioritized(levels: &[Effort], law: PriorityLaw) -> (AxisVector, NullSpace) {
    match law {
        PriorityLaw::Projected => projected::combine(levels),
        PriorityLaw::Exact => exact::combine(levels),
    }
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
        let (s, constrained) = combine_prioritized(levels, self.law);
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
