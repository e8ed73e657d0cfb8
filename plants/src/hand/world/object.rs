//! The object's geometry and mass: its convex parts in the object frame and the mass
//! properties parry2d computes from them (each part of uniform density, masses as
//! configured), unless the config gives a moment of inertia.

use nalgebra::Vector2;
use parry2d_f64::mass_properties::MassProperties;

use super::config::{ObjectConfig, PegConfig};
use super::outline::Outline;
use crate::geometry::{vec2_from_parry, vec2_to_parry, vecs2_to_parry};

/// The object as the world simulates it.
#[derive(Clone, Debug, PartialEq)]
pub struct ObjectModel {
    /// Convex parts, object frame.
    pub parts: Vec<Outline>,
    /// Mass, kg.
    pub mass_kg: f64,
    /// Moment of inertia about the centre of mass, kg·m².
    pub inertia_kg_m2: f64,
    /// Centre of mass, object frame, m.
    pub com_in_object_m: Vector2<f64>,
}

fn polygon_mass(part: &Outline, mass_kg: f64) -> MassProperties {
    let pts = vecs2_to_parry(part.vertices_m());
    let area = MassProperties::from_convex_polygon(1.0, &pts).mass();
    MassProperties::from_convex_polygon(mass_kg / area, &pts)
}

/// The smallest side a shape is built with: an unchecked config's zero, negative or
/// NaN size becomes this, so that building never panics (check the config first).
const MIN_SIDE_M: f64 = 1e-9;

fn side(value_m: f64) -> f64 {
    if value_m.is_finite() {
        value_m.abs().max(MIN_SIDE_M)
    } else {
        MIN_SIDE_M
    }
}

fn rectangle(length_m: f64, width_m: f64) -> Outline {
    let half = Vector2::new(0.5 * side(length_m), 0.5 * side(width_m));
    Outline::rectangle(half)
        .unwrap_or_else(|| Outline::capsule(Vector2::zeros(), Vector2::zeros(), MIN_SIDE_M))
}

fn peg_parts(p: &PegConfig) -> [Outline; 2] {
    let handle = rectangle(p.handle_length_m, p.handle_width_m);
    let r = 0.5 * side(p.diameter_m);
    let c = if p.chamfer_m.is_finite() {
        p.chamfer_m.clamp(0.0, 0.98 * r)
    } else {
        0.0
    };
    let top = -0.5 * side(p.handle_length_m);
    let bottom = (-side(p.tip_depth_m)).min(top - c - MIN_SIDE_M);
    let shaft = if c > 0.0 {
        Outline::polygon(&[
            Vector2::new(bottom + c, -r),
            Vector2::new(top, -r),
            Vector2::new(top, r),
            Vector2::new(bottom + c, r),
            Vector2::new(bottom, r - c),
            Vector2::new(bottom, -r + c),
        ])
    } else {
        Outline::polygon(&[
            Vector2::new(bottom, -r),
            Vector2::new(top, -r),
            Vector2::new(top, r),
            Vector2::new(bottom, r),
        ])
    }
    .unwrap_or_else(|| rectangle(bottom - top, 2.0 * r));
    [handle, shaft]
}

impl ObjectModel {
    /// The model of an object config (which should have passed
    /// [`WorldConfig::check`](super::WorldConfig::check); an unchecked one's bad sizes
    /// are made tiny and positive rather than panicking).
    pub fn new(config: &ObjectConfig) -> ObjectModel {
        let (parts, mass, inertia_override) = match config {
            ObjectConfig::Block(b) => {
                let part = rectangle(b.length_m, b.width_m);
                let mass = polygon_mass(&part, b.mass_kg);
                (vec![part], mass, b.moment_of_inertia_kg_m2)
            }
            ObjectConfig::Box(b) => {
                let part = rectangle(b.length_m, b.width_m);
                let mass = polygon_mass(&part, b.mass_kg);
                let hollow = b.mass_kg * (b.length_m + b.width_m).powi(2) / 12.0;
                (
                    vec![part],
                    mass,
                    Some(b.moment_of_inertia_kg_m2.unwrap_or(hollow)),
                )
            }
            ObjectConfig::Pin(p) => {
                let half = 0.5 * p.length_m - p.tip_radius_m;
                let (a, b) = (Vector2::new(-half, 0.0), Vector2::new(half, 0.0));
                let part = Outline::capsule(a, b, p.tip_radius_m);
                let (pa, pb) = (vec2_to_parry(&a), vec2_to_parry(&b));
                let area = MassProperties::from_capsule(1.0, pa, pb, p.tip_radius_m).mass();
                let mass = MassProperties::from_capsule(p.mass_kg / area, pa, pb, p.tip_radius_m);
                (vec![part], mass, p.moment_of_inertia_kg_m2)
            }
            ObjectConfig::Peg(p) => {
                let [handle, shaft] = peg_parts(p);
                let mass =
                    polygon_mass(&handle, p.handle_mass_kg) + polygon_mass(&shaft, p.shaft_mass_kg);
                (vec![handle, shaft], mass, None)
            }
        };
        ObjectModel {
            parts,
            mass_kg: mass.mass(),
            inertia_kg_m2: inertia_override.unwrap_or(mass.principal_inertia()),
            com_in_object_m: vec2_from_parry(mass.local_com),
        }
    }

    /// The lowest extent of the object along object −x (its foot when upright), m
    /// (negative: below the reference point).
    pub fn lowest_x_m(&self) -> f64 {
        self.parts
            .iter()
            .flat_map(|p| p.vertices_m().iter().map(move |v| v.x - p.radius_m()))
            .fold(f64::INFINITY, f64::min)
    }

    /// Total number of vertices (rounding centres) over the parts.
    pub fn vertex_count(&self) -> usize {
        self.parts.iter().map(|p| p.vertices_m().len()).sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hand::world::config::{BlockConfig, BoxConfig, PinConfig};
    use approx::assert_relative_eq;

    #[test]
    fn block_mass_properties_are_a_uniform_rectangle() {
        let m = ObjectModel::new(&ObjectConfig::Block(BlockConfig::default()));
        assert_relative_eq!(m.mass_kg, 0.03, epsilon = 1e-12);
        let expected = 0.03 * (0.06f64.powi(2) + 0.02f64.powi(2)) / 12.0;
        assert_relative_eq!(m.inertia_kg_m2, expected, max_relative = 1e-9);
        assert_relative_eq!(m.com_in_object_m, Vector2::zeros(), epsilon = 1e-12);
        assert_relative_eq!(m.lowest_x_m(), -0.03, epsilon = 1e-15);
    }

    #[test]
    fn peg_is_a_handle_over_a_chamfered_shaft() {
        let p = PegConfig::default();
        let m = ObjectModel::new(&ObjectConfig::Peg(p));
        assert_eq!(m.parts.len(), 2);
        assert_eq!(m.parts[1].vertices_m().len(), 6);
        assert_relative_eq!(m.mass_kg, 0.055, epsilon = 1e-12);
        assert_relative_eq!(m.lowest_x_m(), -0.045, epsilon = 1e-15);
        // The shaft's centroid is 27.5 mm down; the com lies between it and the handle.
        let expected_com = (0.035 * -0.0275) / 0.055;
        assert_relative_eq!(m.com_in_object_m.x, expected_com, max_relative = 1e-3);
        assert_relative_eq!(m.com_in_object_m.y, 0.0, epsilon = 1e-12);
        // The chamfer: the tip face is 1 mm narrower than the shaft.
        let tip = m.parts[1].query(&Vector2::new(-0.046, 0.0));
        assert_relative_eq!(tip.distance_m, 0.001, epsilon = 1e-12);
        let corner = m.parts[1].query(&Vector2::new(-0.045, 0.00635));
        assert!(corner.distance_m > 0.0003, "{corner:?}");
    }

    #[test]
    fn pin_and_box_masses() {
        let pin = ObjectModel::new(&ObjectConfig::Pin(PinConfig::default()));
        assert_relative_eq!(pin.mass_kg, 0.0042, epsilon = 1e-12);
        assert_relative_eq!(pin.lowest_x_m(), -0.05, epsilon = 1e-15);
        // Close to a thin rod's m·l²/12.
        assert_relative_eq!(pin.inertia_kg_m2, 0.0042 * 0.01 / 12.0, max_relative = 0.05);
        let b = ObjectModel::new(&ObjectConfig::Box(BoxConfig::default()));
        assert_relative_eq!(b.inertia_kg_m2, 0.077 * 0.01 / 3.0, max_relative = 1e-12);
    }
}
