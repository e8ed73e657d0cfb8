//! Specs of the primitives (leaf nodes).

use crate::check::{non_negative, nonzero_vector, positive, positive_if_set};
use crate::ron_struct;

ron_struct! {
    /// Servo the tool origin to a point in the base frame (ṗ = gain·(target − p), at most
    /// `speed` if given), on vx vy vz. Done while within `tolerance`; keeps holding the
    /// point after.
    MoveToSpec as "MoveTo" {
        /// Goal for the tool origin, base frame, m.
        target: (f64, f64, f64),
        /// Proportional gain, 1/s.
        #[check(non_negative)]
        gain: f64 = 1.0,
        /// Distance under which the goal counts as met, m.
        #[check(positive)]
        tolerance: f64 = 0.001,
        /// Speed cap, m/s, or `None` for none.
        #[check(positive_if_set)]
        speed: Option<f64> = None,
        /// Servo only base x and y (a planar stage: needs only vx vy).
        planar: bool = false,
    }
}

ron_struct! {
    /// Keep the tool origin on a line (two rows perpendicular to it, on vx vy vz),
    /// leaving motion along the line free. Above a MoveTo in a Prioritized, the tool
    /// reaches its goal only along the line. Done while within `tolerance` of the line.
    StayOnLineSpec as "StayOnLine" {
        /// A point of the line, base frame, m.
        point: (f64, f64, f64),
        /// Direction of the line, base frame (any length but zero).
        #[check(nonzero_vector)]
        direction: (f64, f64, f64),
        /// Proportional gain, 1/s.
        #[check(non_negative)]
        gain: f64 = 1.0,
        /// Distance from the line under which the constraint counts as met, m.
        #[check(positive)]
        tolerance: f64 = 0.001,
    }
}

ron_struct! {
    /// Turn the tool about the base vertical to a yaw (ω = gain·error, the short way
    /// round), on wx wy wz. Done while within `tolerance_deg`.
    TurnToSpec as "TurnTo" {
        /// Goal yaw about base z, degrees.
        yaw_deg: f64,
        /// Proportional gain, 1/s.
        #[check(non_negative)]
        gain: f64 = 1.0,
        /// Yaw error under which the goal counts as met, degrees.
        #[check(positive)]
        tolerance_deg: f64 = 0.5,
    }
}

ron_struct! {
    /// The make-contact primitive (§4.2.2): close the jaws until either finger's force
    /// exceeds `threshold`, then stop. On the grip axis.
    MakeContactSpec as "MakeContact" {
        /// Closing speed of the jaws, m/s.
        #[check(positive)]
        speed: f64 = 0.004,
        /// Finger force that counts as contact, N.
        #[check(positive)]
        threshold: f64 = 0.05,
    }
}

ron_struct! {
    /// The make-two-finger-contact primitive (eq 4.3–4.4): each finger closes at
    /// gain·(force − Fᵢ), realised by the tool's vy and the grip, so the object is not
    /// pushed. Done while both finger forces are within `tolerance` of `force`.
    MakeTwoFingerContactSpec as "MakeTwoFingerContact" {
        /// Desired force on each finger, N.
        #[check(positive)]
        force: f64 = 0.2,
        /// Closing speed per newton of force error, m/(s·N).
        #[check(non_negative)]
        gain: f64 = 0.01,
        /// Force error under which contact counts as made, N.
        #[check(positive)]
        tolerance: f64 = 0.05,
    }
}

ron_struct! {
    /// The increase-grasp-force primitive (eq 4.5): the gripper alone servoes the
    /// average finger force to `force`. Done while within `tolerance`; keeps servoing.
    IncreaseGraspForceSpec as "IncreaseGraspForce" {
        /// Desired average grasp force, N.
        #[check(positive)]
        force: f64,
        /// Closing speed per newton of force error, m/(s·N).
        #[check(non_negative)]
        gain: f64 = 0.004,
        /// Force error under which the target counts as reached, N.
        #[check(positive)]
        tolerance: f64 = 0.1,
    }
}
