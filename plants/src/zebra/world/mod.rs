//! The world of chapter 4 (§4.3): the object the Zebra-Zero grasps, what holds it, and
//! its contact with the two cylindrical fingertips. The plant calls
//! [`ZebraWorld::step`] once per physics step with the fingertips' true poses
//! ([`FingertipPose`](super::interface::FingertipPose)) and applies the
//! [`TipLoad`](super::interface::TipLoad)s it returns to the arm; the cameras read
//! [`ZebraWorld::features`] and [`ZebraWorld::occluders`]; the trace reads
//! [`ZebraWorld::truth`].
//!
//! # Objects ([`ObjectConfig`])
//!
//! - **Rod** (§4.3.1): a 10 mm aluminium tube cantilevered 150 mm from a force/torque
//!   sensor, horizontal at a yaw; a rigid tube on an elastic mount (the sensor's
//!   flexure and root springs giving the tube's cantilever stiffness, 17.8 kN/m at the
//!   free end), so it barely moves and the sensor's reading is the elastic wrench
//!   ([`RodConfig`]). The sensor is tared with the tube mounted.
//! - **Plate** (§4.3.2): the machinist's right-angle plate, fixed; its handle a block
//!   with flat parallel faces at `angle` about the vertical ([`PlateConfig`]). The
//!   surroundings take the load.
//! - **Pen** and **floppy disk** (Figs 4.9, 4.10): free rigid bodies held by a human
//!   hand ([`human`]): a 6-DOF spring-damper grip that carries the weight and follows a
//!   still, scripted or seeded random path (turning out of any plane as well as in
//!   it), and lets go once both fingertips have pressed the object for a while; the
//!   object then hangs in the gripper on the skin's friction, under gravity.
//!
//! # Contact ([`shape`], [`contact`], [`FingertipConfig`])
//!
//! Each fingertip is a cylinder of radius 25.4 mm and length 25 mm with a silicone
//! skin: compliant normal force (3000 N/m, 5 N·s/m), Coulomb friction with true stick
//! (a 3000 N/m shear spring capped at μ·N, μ the object's: 1.0 on aluminium and steel,
//! 0.8 on plastic). The geometry is parry's (closest points between the fingertip's
//! axis and the object's core, [`shape`]): round bars crossing the fingertip give point
//! contacts, flat faces line contacts (`ContactShape::flat`) at θ = φ for a face at φ.
//!
//! # Integration ([`body`])
//!
//! Each physics step is split into sub-steps of at most
//! [`WorldConfig::max_substep_s`] (0.125 ms: four per 0.5 ms step). In each, the
//! contacts are evaluated where the fingertips are (extrapolated along their
//! velocities) and the object moves by semi-implicit Euler with its holder's springs
//! implicit. The loads returned and the truth's forces are the averages over the
//! sub-steps. Nothing allocates in a step.
//!
//! - [`config`], [`check`]: the parameters and their checks; [`form`]: the object as a
//!   scenario file writes it.
//! - [`objects`]: each object's body, surface, features and holder.
//! - [`ZebraWorld`]: the world and its step.

pub mod body;
pub mod check;
pub mod config;
pub mod contact;
pub mod form;
pub mod human;
pub mod objects;
pub mod shape;
mod simulation;

#[cfg(test)]
mod tests;

pub use check::WorldError;
pub use config::{
    FINGERTIP_RADIUS_M, FingertipConfig, FloppyConfig, HumanConfig, HumanPath, MAX_WAYPOINTS,
    ObjectConfig, PenConfig, PlateConfig, RandomPath, RodConfig, Waypoint, WorldConfig,
};
pub use form::ZebraObjectForm;
pub use simulation::ZebraWorld;
