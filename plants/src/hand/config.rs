//! [`PlanarHandConfig`]: everything the planar hand plant is built from.

use nalgebra::Vector2;

use deft_framework::{Nanos, SampleRate};

use super::finger::HandConfig;
use super::sensors::TipForceSensorConfig;
use super::tip::TipSurface;
use super::world::WorldConfig;
use crate::sensors::tactile::TactileArrayConfig;

/// Which fingertips the hand wears.
#[derive(Clone, Debug, PartialEq)]
pub enum Fingertips {
    /// §5.3's "point contact" tips: the edge of a 1.5 mm aluminium L bracket under
    /// 0.4 mm of silicone rubber, 2 mm in radius. A force sensor each, no array.
    Point(TipSurface),
    /// §5.4.4's cylindrical tips with an 8×8 tactile array under 2.4 mm of rubber
    /// (15.7 mm outer radius) and a force sensor each.
    Tactile {
        /// The contact surface (its radius is the array's outer radius).
        surface: TipSurface,
        /// The arrays (one unit per finger, each calibrated on its own).
        array: Box<TactileArrayConfig>,
    },
}

impl Fingertips {
    /// The contact surface.
    pub fn surface(&self) -> TipSurface {
        match *self {
            Fingertips::Point(s) | Fingertips::Tactile { surface: s, .. } => s,
        }
    }

    /// The §5.3 point tips. Rubber 0.4 mm thick on a 2 mm radius (E = 7·10⁵ Pa, ν ≈
    /// 0.5): pressed by a flat over the bracket's 25.4 mm edge with about 1 N, a thin
    /// Winkler layer gives a normal stiffness of about 4·10⁴ N/m (`dF/dδ = 1.5 F/δ`,
    /// δ ≈ 35 µm); the same layer sheared over the ≈ 0.7 mm wide patch gives about
    /// 1·10⁴ N/m (G = E/3). High-friction rubber: μ = 1.
    pub fn point() -> Fingertips {
        Fingertips::Point(TipSurface {
            radius_m: 0.002,
            normal_stiffness_n_m: 40_000.0,
            normal_damping_n_s_m: 20.0,
            tangential_stiffness_n_m: 10_000.0,
            friction_coefficient: 1.0,
        })
    }

    /// The §5.4.4 tactile tips: the §3 array on its 25.4 mm core under 2.4 mm of rubber
    /// (15.7 mm outer radius), scanned at 25 Hz (§5.4.4). The thick layer is softer:
    /// a flat pressed over a 10 mm long line with about 1 N gives a normal stiffness of
    /// about 8·10³ N/m and a shear stiffness of about 2.5·10³ N/m; μ = 1.
    pub fn tactile() -> Fingertips {
        let array = TactileArrayConfig {
            scan_rate_hz: 25.0,
            latency_s: 1.0 / 25.0,
            ..TactileArrayConfig::default()
        };
        Fingertips::Tactile {
            surface: TipSurface {
                radius_m: array.outer_radius_m(),
                normal_stiffness_n_m: 8_000.0,
                normal_damping_n_s_m: 8.0,
                tangential_stiffness_n_m: 2_500.0,
                friction_coefficient: 1.0,
            },
            array: Box::new(array),
        }
    }
}

/// The planar hand and its world.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanarHandConfig {
    /// The fingers: linkages, drives, joint sensors and servo.
    pub hand: HandConfig,
    /// The object and its surroundings.
    pub world: WorldConfig,
    /// The fingertips.
    pub fingertips: Fingertips,
    /// Where the tip centres start, base frame, m (finger 0 first).
    pub tip_start_m: [Vector2<f64>; 2],
    /// Physics step, ns.
    pub physics_step_ns: Nanos,
    /// Control period (how often the task is ticked), ns.
    pub control_period_ns: Nanos,
    /// When the tool frame (from the joint sensors) is sampled.
    pub tool_rate: SampleRate,
    /// The fingertip force sensors.
    pub force_sensor: TipForceSensorConfig,
    /// Length of the object's face along the fingertip axis, m (the line contact the
    /// arrays see).
    pub contact_length_m: f64,
}
