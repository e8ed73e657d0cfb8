//! The planar two-fingered hand of the thesis's §2.3.2, §3.4.1 and chapter 5.
//!
//! **Frames.** The hand works in the base x–y plane. Base x points up (against gravity
//! when the hand works in the vertical plane), base y runs along the jaw from finger 1
//! to finger 0, base z points out of the plane; angles are positive counter-clockwise
//! about z. Each fingertip keeps its orientation (the five-bar linkage's parallelogram),
//! so its frame is fixed: finger 0's θ = 0 line points along −y (at finger 1), with θ
//! increasing towards +x; finger 1's points along +y, with θ increasing towards −x. A
//! parallel-sided object at yaw ξ is then touched at θ = ξ by both fingers.
//!
//! The thesis writes the hand's stiffness with x along the jaw and y vertical: its `kx`
//! is deft's y component and its `ky` deft's x component.
//!
//! - [`tip`]: what the fingers and the world exchange each physics step (the shared
//!   vocabulary of the two halves below).
//! - [`finger`]: the fingers: five-bar kinematics, joint dynamics with friction,
//!   saturation and command quantisation, joint sensing, and the 500 Hz servo with its
//!   controllers (fingertip velocity, fingertip stiffness, Cartesian object stiffness).
//! - [`world`]: the object as a planar rigid body and everything it touches: fingertip
//!   contact with compliance, Coulomb stick and slip and rolling; table, slot, probe on a
//!   force sensor, a human hand, an optical tracker.

mod config;
pub mod finger;
mod form;
mod plant;
mod sensors;
pub mod tip;
pub mod world;

pub use config::{Fingertips, PlanarHandConfig};
pub use form::PlanarHandForm;
pub use form::parts;
pub use plant::{PlanarHand, PlanarHandError};
pub use sensors::{HandSensors, TipForceSensorConfig, tool_state};
