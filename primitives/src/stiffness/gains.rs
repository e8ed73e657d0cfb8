//! [`StiffnessForm`]: the gains, centre of compliance and grasp force an object-stiffness
//! primitive asks the controller for, and [`GraspModelForm`], where it says the object
//! is held.

use deft_framework::form::check::{non_negative, non_negative_triple};
use deft_framework::{GraspModel, ObjectStiffness};
use nalgebra::{Vector2, Vector3};

use super::touch::TouchedAngles;

deft_framework::form_enum! {
    /// Where the controller believes the fingers touch the object.
    GraspModelForm as "Assumed | Touch" {
        /// At θ = 0 on both fingertips: what a hand without touch must assume (§5.4.3).
        Assumed;
        /// Measured by the tactile arrays (each contact's φ = α/ρ, §4.2.2), updated with
        /// every fresh frame; until both fingers have a frame, θ = 0.
        Touch;
    }
}

deft_framework::form! {
    /// Object-stiffness gains (§5.2), in the hand's base axes: x up (the thesis's y),
    /// y along the jaw (the thesis's x), θ about the plane's normal. The defaults are the
    /// thesis's peg-insertion gains (§5.5.2: kx = 4.0, ky = 10 N/cm, kθ = 100 N·cm/rad;
    /// damping 0.8, 1 N·s/cm, 2 N·cm·s/rad), converted to SI and to deft's axes.
    StiffnessForm as "Stiffness" {
        /// Stiffness along x (N/m), y (N/m) and about θ (N·m/rad) at the CC.
        #[check(non_negative_triple)]
        stiffness: (f64, f64, f64) = (1000.0, 400.0, 1.0),
        /// Damping along x (N·s/m), y (N·s/m) and about θ (N·m·s/rad).
        #[check(non_negative_triple)]
        damping: (f64, f64, f64) = (100.0, 80.0, 0.02),
        /// Centre of compliance in the object frame (origin midway between the
        /// contacts, x along the object's sides, y towards finger 0), m: `(0.0, 0.0)`
        /// between the fingers, `(-0.045, 0.0)` at a peg tip 45 mm below them.
        centre_of_compliance: (f64, f64) = (0.0, 0.0),
        /// Squeeze between the fingers, N.
        #[check(non_negative)]
        grasp_force: f64 = 1.0,
        /// The object's weight, fed forward so the stiffness does not carry it, N.
        #[check(non_negative)]
        object_weight: f64 = 0.0,
        /// Where the controller believes the contacts are.
        model: GraspModelForm = GraspModelForm::Assumed,
    }
}

impl StiffnessForm {
    /// The control mode's parameters, with the contact angles `touched` has measured
    /// when the model is [`GraspModelForm::Touch`].
    pub fn mode(&self, touched: &TouchedAngles) -> ObjectStiffness {
        let contact_angle_rad = match self.model {
            GraspModelForm::Assumed => [0.0; 2],
            GraspModelForm::Touch => touched.angles_rad(),
        };
        let (kx, ky, kt) = self.stiffness;
        let (bx, by, bt) = self.damping;
        let (cx, cy) = self.centre_of_compliance;
        ObjectStiffness {
            stiffness: Vector3::new(kx, ky, kt),
            damping: Vector3::new(bx, by, bt),
            centre_of_compliance_m: Vector2::new(cx, cy),
            grasp_force_n: self.grasp_force,
            object_weight_n: self.object_weight,
            grasp_model: GraspModel { contact_angle_rad },
        }
    }

    /// Whether the model reads the tactile arrays.
    pub fn uses_touch(&self) -> bool {
        self.model == GraspModelForm::Touch
    }
}
