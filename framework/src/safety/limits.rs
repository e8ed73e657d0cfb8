//! What the safety layer limits, and the record of a limit crossed.

use serde::Serialize;

/// The limits the safety layer holds a run to; `None` leaves a quantity unchecked (a
/// plant that cannot sense it, or has no hardware limit on it).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct SafetyLimits {
    /// Largest sensed normal force on any one fingertip, N.
    pub contact_force_n: Option<f64>,
    /// Largest sensed wrist force magnitude, N.
    pub wrist_force_n: Option<f64>,
    /// Largest sensed wrist torque magnitude, N·m.
    pub wrist_torque_nm: Option<f64>,
    /// Largest tool-origin speed, differenced from the sensed tool pose, m/s.
    pub tool_speed_m_s: Option<f64>,
    /// Largest tool-origin acceleration, differenced twice from the sensed tool pose,
    /// m/s².
    pub tool_acceleration_m_s2: Option<f64>,
    /// Largest sensed grip (squeeze) force: the smaller of the two fingers' normal
    /// forces, the force both fingers press the object with, N.
    pub grip_force_n: Option<f64>,
}

/// One of the quantities the safety layer limits.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Limit {
    /// A fingertip's normal force (which finger).
    ContactForce(usize),
    /// The wrist force magnitude.
    WristForce,
    /// The wrist torque magnitude.
    WristTorque,
    /// The tool origin's speed.
    ToolSpeed,
    /// The tool origin's acceleration.
    ToolAcceleration,
    /// The grip (squeeze) force.
    GripForce,
}

impl Limit {
    /// The name scenario files give the limit (the field of `Limits(...)`).
    pub const fn field(self) -> &'static str {
        match self {
            Limit::ContactForce(_) => "contact_force",
            Limit::WristForce => "wrist_force",
            Limit::WristTorque => "wrist_torque",
            Limit::ToolSpeed => "tool_speed",
            Limit::ToolAcceleration => "tool_acceleration",
            Limit::GripForce => "grip_force",
        }
    }

    /// The unit of the limited quantity.
    pub const fn unit(self) -> &'static str {
        match self {
            Limit::ContactForce(_) | Limit::WristForce | Limit::GripForce => "N",
            Limit::WristTorque => "N·m",
            Limit::ToolSpeed => "m/s",
            Limit::ToolAcceleration => "m/s²",
        }
    }
}

/// Why the safety layer stopped a run: which limit, what was sensed, and the limit.
/// JSON: `{"limit": "contact_force", "finger": 0, "value": …, "max": …, "unit": "N",
/// "time_s": …}` (`finger` only for a contact force).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SafetyStop {
    /// The limit crossed.
    pub limit: Limit,
    /// The sensed value that crossed it, in the limit's unit.
    pub value: f64,
    /// The limit, in its unit.
    pub max: f64,
    /// Control-tick time at which it was seen, ns.
    pub time_ns: crate::time::Nanos,
}

impl SafetyStop {
    /// The event the trace records on the tick the safety layer stops a run.
    pub const EVENT: crate::event_kind::EventKind = crate::event_kind::EventKind::new("SafetyStop");
}

impl std::fmt::Display for SafetyStop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let unit = self.limit.unit();
        write!(f, "{}", self.limit.field())?;
        if let Limit::ContactForce(finger) = self.limit {
            write!(f, " (finger {finger})")?;
        }
        if self.value.is_nan() {
            // The monitor stops on a value it cannot read (see `SafetyMonitor::check`).
            write!(f, " unreadable (NaN), limit {} {unit}", self.max)
        } else {
            write!(
                f,
                " {:.4} {unit} crossed the limit {} {unit}",
                self.value, self.max
            )
        }
    }
}

impl Serialize for SafetyStop {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut m = s.serialize_map(None)?;
        m.serialize_entry("limit", self.limit.field())?;
        if let Limit::ContactForce(finger) = self.limit {
            m.serialize_entry("finger", &finger)?;
        }
        m.serialize_entry("value", &self.value)?;
        m.serialize_entry("max", &self.max)?;
        m.serialize_entry("unit", self.limit.unit())?;
        m.serialize_entry("time_s", &crate::time::nanos_to_seconds(self.time_ns))?;
        m.end()
    }
}
