//! The planar hand's world (see [`super`] for the frames): the object as a planar rigid
//! body and everything it touches. The lead's plant calls [`World::step`] once per
//! physics step with both fingertips' true states and surfaces, and gets the load on
//! each tip back.
//!
//! # Model
//!
//! - **Body** ([`body`]): the object's centre of mass `(x, y)`, angle θ and their rates;
//!   mass and moment of inertia about the centre of mass from its parts ([`object`]).
//!   Gravity `−g` along base x in the vertical plane, none in the horizontal
//!   ([`HandPlane`]).
//! - **Objects** ([`ObjectConfig`], frames at a reference point, x along the long axis,
//!   up when upright): the §5.3 block (60 × 20 mm, 30 g, origin at its centre), the
//!   §3.4 pin (a 100 mm capsule of 1.6 mm radius, 4.2 g), the §3.4 box (100 × 100 mm,
//!   77 g, hollow), and the §5.5 peg: a 12.7 mm shaft chamfered 0.5 mm × 45° below a
//!   20 mm-wide handle, origin at the handle's centre, tip 45 mm below it (55 g). Each
//!   is convex parts built by parry2d ([`outline`]).
//! - **Contact law** ([`contact`], [`ContactLaw`]): per point contact, a compliant
//!   normal force `f_n = k_n·δ + c_n·δ̇ ≥ 0` and Coulomb friction with true stick: a
//!   tangential spring stretched by the relative tangential velocity of the two
//!   material points at the contact (the tip's; the object's `v + ω × r`), capped at
//!   `μ·f_n`, slip moving the anchor. Rolling on a round tip has no relative velocity
//!   at the contact, so it stretches nothing and comes out of the kinematics.
//! - **Fingertips** ([`tips`]): each tip's circle (radius and rubber from its
//!   [`TipSurface`](crate::hand::tip::TipSurface); tangential damping `c_n·k_t/k_n`)
//!   against each part. The load is reported on the tip with the contact's point on
//!   the object's surface, its angle θ in the tip's frame, the normal and tangential
//!   forces (tip.rs's signs) and whether it slips.
//! - **Environment** ([`environment`]): the table (a half-plane) and the slot's two
//!   walls and floor (machinist's parallels: rectangles, optionally tilted about the
//!   mouth). Contacts are per vertex both ways, so a flat on a flat has two-point
//!   support and a corner on a face is found whichever body owns the corner.
//!   The fingertips touch only the object: tip–table and tip–slot contact is not
//!   modelled (the tasks keep the fingers clear of them).
//! - **Probe** ([`probe`]) on the two-axis force sensor (720 kN/m along its axis, the
//!   §2.2.1 flexure), scripted ±1 N at 0.5 mm/s; **human hand** ([`human`], 500 N/m
//!   and 0.05 N·m/rad to the presented pose; lets go after both tips press ≥ 1 N for
//!   0.3 s, opening over 0.1 s); **optical tracker** ([`tracker`], two LEDs 20 mm
//!   apart, 0.1 mm peak-to-peak each, 100 Hz): see their configs.
//!
//! # Contact stiffnesses
//!
//! | contact | `k_n`, `k_t` | `c_n`, `c_t` | μ | why |
//! |---|---|---|---|---|
//! | fingertip | from [`TipSurface`](crate::hand::tip::TipSurface) | `c_n`, `c_n·k_t/k_n` | tip's | the rubber is the fingers' |
//! | slot (steel) | 2·10⁶ N/m | 200 N·s/m | 0.1 | 0.5 µm/N ≪ the 5 µm a side |
//! | table | 10⁵ N/m | 30 N·s/m | 0.3 | a bench top, 10 µm/N |
//!
//! # The step, and what limits it
//!
//! The step is linearly implicit Euler: every contact, spring and damper is evaluated at
//! the end of the step, linearised in the end-of-step velocity, giving one 3×3 solve
//! (repeated while contacts change between off, stick and slip). It is therefore stable
//! for any contact stiffness at any step: the slot's steel contact (`k_n = 2·10⁶ N/m`,
//! 0.5 µm per newton, well inside the 5 µm a side of a 10 µm clearance) is stable at
//! 0.5 ms, where explicit or symplectic Euler would need `dt < 2√(m_eff/k) ≈ 0.2 ms`
//! for the peg's 20 g effective mass at its tip, and less with damping. What limits the
//! step is accuracy, not stability:
//! - a contact is found at the start of a step, so a body closing at speed `v` goes
//!   `v·dt` in before it pushes back (10 mm/s at 0.5 ms: 5 µm; keep `v·dt` below the
//!   clearance a fit must resolve, i.e. the lead's 0.1–0.5 ms for the hand's speeds);
//! - the geometry (lever arms, normals) is frozen over a step: fine while the object
//!   turns much less than a radian per step;
//! - implicit Euler damps a mode of frequency ω by about `ω·dt/2` per step: contact
//!   modes (kHz) are damped hard, which is what steel and rubber do anyway; the grasp's
//!   slow modes (tens of Hz) lose well under 1 % per period at 0.5 ms.
//!
//! The tips are given, not integrated here: their contact force is implicit for the
//! object only; the fingers' own integration of the returned load is theirs.
//!
//! - [`config`], [`check`]: the parameters and their checks.
//! - [`World`]: the object, its contacts and the step.

pub mod body;
pub mod check;
pub mod config;
pub mod contact;
pub mod environment;
pub mod human;
pub mod object;
pub mod outline;
pub mod probe;
mod simulation;
pub mod tips;
pub mod tracker;

#[cfg(test)]
mod tests;

pub use check::WorldConfigError;
pub use config::{
    BlockConfig, BoxConfig, ContactLaw, HandPlane, HumanConfig, HumanMotion, ObjectConfig,
    ObjectStart, PegConfig, PinConfig, ProbeConfig, SlotConfig, TableConfig, TrackerConfig,
    WorldConfig,
};
pub use probe::{ProbePhase, ProbeState};
pub use simulation::World;
