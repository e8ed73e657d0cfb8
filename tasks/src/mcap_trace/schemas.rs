//! JSON Schemas (encoding `jsonschema`) of deft's own messages ([`super::messages`]):
//! every field typed, with its unit and frame in its description, so that Foxglove lists
//! the fields and a reader can check a message against its schema.

use serde_json::{Map, Value, json};

use deft_framework::percepts::{N_FINGERS, N_STRESS_STRIPS, TACTILE_COLS, TACTILE_ROWS};

use super::foxglove::{pose_schema, quaternion_schema, time_schema, vector3_schema};

fn typed(kind: &str, description: &str) -> Value {
    json!({"type": kind, "description": description})
}

fn number(description: &str) -> Value {
    typed("number", description)
}

fn string(description: &str) -> Value {
    typed("string", description)
}

/// `schema`, also allowing `null` (a channel the plant lacks, or no sample yet).
fn nullable(mut schema: Value) -> Value {
    if let Some(kind) = schema.get("type").cloned() {
        schema["type"] = json!([kind, "null"]);
    }
    schema
}

fn array(items: Value, len: usize, description: &str) -> Value {
    json!({
        "type": "array",
        "description": description,
        "items": items,
        "minItems": len,
        "maxItems": len
    })
}

fn list(items: Value, description: &str) -> Value {
    json!({"type": "array", "description": description, "items": items})
}

/// An object whose every property is required and no other is allowed.
fn object(title: &str, description: &str, properties: Vec<(&str, Value)>) -> Value {
    let required: Vec<&str> = properties.iter().map(|(k, _)| *k).collect();
    let properties: Map<String, Value> = (properties.into_iter())
        .map(|(k, v)| (k.to_owned(), v))
        .collect();
    json!({
        "title": title,
        "description": description,
        "type": "object",
        "properties": properties,
        "required": required,
        "additionalProperties": false
    })
}

/// A message: an object whose first field is its tick time.
fn message(title: &str, description: &str, mut fields: Vec<(&str, Value)>) -> Value {
    fields.insert(0, ("timestamp", time_schema("Tick time (simulated)")));
    let mut schema = object(title, description, fields);
    schema["$schema"] = json!("https://json-schema.org/draft/2020-12/schema");
    schema
}

fn per_finger(item: Value, what: &str) -> Value {
    array(
        item,
        N_FINGERS,
        &format!(
            "{what} per finger: index 0 is the finger on the tool's +y side, 1 on the −y side"
        ),
    )
}

/// `deft.ToolState`.
pub fn tool_state() -> Value {
    message(
        "deft.ToolState",
        "The tool frame's yaw and the jaw opening (the tool pose is on /deft/tool_pose)",
        vec![
            ("yaw_rad", number("Yaw of the tool frame about base z, rad")),
            (
                "opening_m",
                number("Distance between the fingertips' contact surfaces, m"),
            ),
        ],
    )
}

/// `deft.Command`.
pub fn command() -> Value {
    message(
        "deft.Command",
        "The command sent to the plant (tool-frame velocities and grip rate), its control mode and the root node's status",
        vec![
            ("vx_m_s", number("Velocity along tool x, m/s")),
            (
                "vy_m_s",
                number("Velocity along tool y (the jaw axis), m/s"),
            ),
            (
                "vz_m_s",
                number("Velocity along tool z (the approach axis), m/s"),
            ),
            ("wx_rad_s", number("Angular velocity about tool x, rad/s")),
            ("wy_rad_s", number("Angular velocity about tool y, rad/s")),
            ("wz_rad_s", number("Angular velocity about tool z, rad/s")),
            (
                "grip_m_s",
                number("Opening rate of the gripper, m/s (positive opens)"),
            ),
            (
                "mode",
                string("Control mode: Velocity, ForceFloat or ObjectStiffness"),
            ),
            (
                "status",
                string("What the root node reported: running, done or failed"),
            ),
        ],
    )
}

/// `deft.FingerForces`.
pub fn finger_forces() -> Value {
    let tip = object(
        "deft.TipWrench",
        "The fingertip force/torque sensor, fingertip frame: x along the outward normal at θ = 0, y along increasing θ",
        vec![
            ("fx_n", number("Force along x, N")),
            ("fy_n", number("Force along y, N")),
            ("m_nm", number("Moment about the cylinder axis, N·m")),
        ],
    );
    let finger = object(
        "deft.FingerForce",
        "One finger's force channels (null: the finger has no such sensor, or no sample yet)",
        vec![
            (
                "contact_force_n",
                nullable(number("Normal contact force, N")),
            ),
            (
                "tactile_force_n",
                nullable(number("Sum of the tactile array's taxel forces, N")),
            ),
            ("tip_wrench", nullable(tip)),
        ],
    );
    message(
        "deft.FingerForces",
        "What every finger's force channels read",
        vec![("fingers", per_finger(finger, "Force channels"))],
    )
}

/// `deft.TactileFrames`.
pub fn tactile() -> Value {
    let row = array(
        number("Calibrated pressure, Pa"),
        TACTILE_COLS,
        "One row of taxels, along the fingertip's axis",
    );
    let finger = object(
        "deft.TactileFrame",
        "One finger's latest calibrated 8×8 tactile frame",
        vec![
            (
                "fresh",
                typed(
                    "boolean",
                    "Whether the frame arrived on this tick (false: held)",
                ),
            ),
            (
                "sampled",
                time_schema("When the array took the frame (simulated)"),
            ),
            (
                "pressure_pa",
                array(
                    row,
                    TACTILE_ROWS,
                    "Pressure per taxel, Pa: row i runs around the circumference, column j along the axis",
                ),
            ),
            ("pitch_m", number("Centre-to-centre taxel spacing, m")),
            (
                "radius_m",
                number("Radius of the surface the taxels lie on, m"),
            ),
            ("taxel_area_m2", number("Sensing area of one taxel, m²")),
        ],
    );
    message(
        "deft.TactileFrames",
        "Every finger's tactile frame, written on the ticks on which a frame arrived",
        vec![(
            "fingers",
            per_finger(nullable(finger), "Tactile frame (null: no array)"),
        )],
    )
}

/// `deft.StressRate`.
pub fn stress_rate() -> Value {
    let finger = object(
        "deft.StressRateFinger",
        "One finger's dynamic sensors (null: the finger has no such sensor, or no sample yet)",
        vec![
            (
                "strips_v",
                nullable(array(
                    number("Filtered strip output, V"),
                    N_STRESS_STRIPS,
                    "PVDF stress-rate strips' filtered outputs, V (strip 0 at the most negative arc)",
                )),
            ),
            (
                "skin_acceleration_m_s2",
                nullable(number(
                    "Skin accelerometer output along the surface normal, m/s²",
                )),
            ),
        ],
    );
    message(
        "deft.StressRate",
        "Every finger's stress-rate strips and skin accelerometer",
        vec![("fingers", per_finger(finger, "Dynamic sensors"))],
    )
}

/// `deft.WristWrench`.
pub fn wrist() -> Value {
    message(
        "deft.WristWrench",
        "The wrist force/torque sensor: the wrench on the hand from the world, tool frame (null: no sample yet)",
        vec![
            (
                "force_n",
                nullable(vector3_schema("Force, tool frame", "N")),
            ),
            (
                "torque_nm",
                nullable(vector3_schema("Torque, tool frame", "N·m")),
            ),
            (
                "force_magnitude_n",
                nullable(number("Magnitude of the force, N")),
            ),
        ],
    )
}

/// `deft.Events`.
pub fn events() -> Value {
    message(
        "deft.Events",
        "The events that fired on one tick",
        vec![(
            "events",
            list(
                string("An event kind's name"),
                "Their names, in the order they fired",
            ),
        )],
    )
}

/// `deft.Phase`.
pub fn phase() -> Value {
    message(
        "deft.Phase",
        "The root phase machine's phase from this tick on (written on the first tick and on every change)",
        vec![
            (
                "index",
                nullable(typed(
                    "integer",
                    "The phase's index in the channel's phase_names metadata",
                )),
            ),
            (
                "name",
                string("The phase's name (empty when no phase is active)"),
            ),
        ],
    )
}

/// `deft.StoredValues`.
pub fn stored() -> Value {
    let entry = object(
        "deft.StoredValue",
        "One value a node stored",
        vec![
            ("name", string("The value's name in the task")),
            ("kind", string("What it is: scalar, angle, point or pose")),
            (
                "number",
                nullable(number(
                    "A scalar (SI unit of its quantity) or an angle (rad)",
                )),
            ),
            (
                "position",
                nullable(vector3_schema(
                    "A point's or a pose's position, base frame",
                    "m",
                )),
            ),
            (
                "orientation",
                nullable(quaternion_schema("A pose's orientation, base frame")),
            ),
        ],
    );
    message(
        "deft.StoredValues",
        "The values the task stored on one tick",
        vec![(
            "values",
            list(entry, "The values, in the order they were written"),
        )],
    )
}

/// `deft.GroundTruth`.
pub fn ground_truth() -> Value {
    let contact = object(
        "deft.TrueContact",
        "Where the object truly touches the fingertip",
        vec![
            (
                "angle_rad",
                number("Angle θ of the contact centre from the fingertip's θ = 0 line, rad"),
            ),
            (
                "arc_m",
                number("Distance of the contact centre along the surface from θ = 0, m"),
            ),
            (
                "surface_radius_m",
                number("Radius of the fingertip's contact surface, m"),
            ),
            ("axial_m", number("Position along the fingertip axis, m")),
            (
                "tangential_force_n",
                number("Shear force on the fingertip along increasing θ, N"),
            ),
        ],
    );
    let finger = object(
        "deft.TrueFinger",
        "One finger's true contact",
        vec![
            ("force_n", number("True normal contact force, N")),
            ("contact", nullable(contact)),
        ],
    );
    message(
        "deft.GroundTruth",
        "The simulation's truth (never seen by the task); null where the world has no such thing",
        vec![
            (
                "object_pose",
                nullable(pose_schema("The object's true pose, base frame")),
            ),
            (
                "object_yaw_rad",
                nullable(number("The object's yaw about base z, rad")),
            ),
            (
                "force_on_object_n",
                vector3_schema("Net force the hand applies to the object, base frame", "N"),
            ),
            (
                "torque_on_object_nm",
                vector3_schema(
                    "Net torque the hand applies to the object about its origin, base frame",
                    "N·m",
                ),
            ),
            ("fingers", per_finger(finger, "True contact")),
            (
                "environment_force_n",
                vector3_schema(
                    "Net force the surroundings (table, slot, frame) apply to the object, base frame",
                    "N",
                ),
            ),
            (
                "probe_force_n",
                nullable(vector3_schema(
                    "What a probe's force sensor reads, base frame",
                    "N",
                )),
            ),
            (
                "tracked_object_pose",
                nullable(pose_schema(
                    "The object's pose as the external tracker measures it, base frame",
                )),
            ),
            (
                "tracked_object_yaw_rad",
                nullable(number("The tracked pose's yaw about base z, rad")),
            ),
        ],
    )
}
