//! The Zebra-Zero's vision system (§4.3.1): two Sony XC-77 CCD cameras with 12.5 mm
//! lenses seeing the workspace from about 1 m, and the XVision SSD tracker that follows
//! each [`Feature`](deft_framework::Feature) in both images at 30 Hz.
//!
//! - [`config`]: the rig's parameters, [`CameraConfig`] (default: the thesis rig), and
//!   their validation.
//! - [`rig`]: the true cameras the geometry places, and the calibrated models the vision
//!   system believes, which differ by a seeded calibration error: what makes
//!   vision-only positioning imperfect.
//! - [`occlusion`]: whether a body ([`Occluder`](crate::zebra::interface::Occluder))
//!   stands on the line of sight from a true optical centre to a feature.
//! - [`tracker`]: [`StereoTracker`], sampling a [`VisionFrame`](deft_framework::VisionFrame)
//!   per frame through a [`SampledChannel`](deft_framework::SampledChannel): pixel noise,
//!   loss while hidden or out of view, reacquisition delay, latency.
//! - [`form`]: `Cameras(...)` as a scenario file writes it.
//!
//! The plant calls [`StereoTracker::step`] after each physics step with a closure that
//! gives where the features truly are and what can hide them (called only when a frame
//! is due), and [`StereoTracker::read`] when it
//! senses. Nothing here allocates after [`StereoTracker::new`].

pub mod config;
pub mod form;
pub mod occlusion;
pub mod rig;
pub mod tracker;

#[cfg(test)]
mod tests;

pub use config::{CameraConfig, CameraError};
pub use form::CamerasForm;
pub use tracker::{Scene, StereoTracker};
