//! Analysis formulas of the thesis, as functions.
//!
//! - [`transient`]: the lumped fingertip model of §2.3.1 (Fig 2.6).
//! - [`fingertip_gain`]: the "finger tip gain" and moment balances of §5.3.3
//!   (eq 5.8–5.10, Fig 5.6).
//! - [`grasp_friction`]: orientation uncertainty from friction, §5.4.1 (eq 5.11–5.12,
//!   Fig 5.10).
//! - [`stiffness_error`]: the stiffness error matrix of §5.4.3 (eq 5.15–5.16).
//! - [`insertion`]: minimum stiffness for insertion and Whitney's two-point insertion
//!   force, §5.5.1–5.5.2 (eq 5.17–5.21, Fig 5.15).

mod error;
pub mod fingertip_gain;
pub mod grasp_friction;
pub mod insertion;
pub mod stiffness_error;
pub mod transient;

pub use error::AnalysisInputError;
