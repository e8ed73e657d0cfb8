//! What the point-to-line and line-to-line primitives share: point-to-line constraints
//! in both images as task rows, and their distance in space for a done condition.

use deft_framework::form::check::nanos_at;
use deft_framework::form::{Builder, FormError, Seg, Vocabulary};
use deft_framework::{Effort, Feature, N_CAMERAS, Nanos};
use nalgebra::SMatrix;

use super::image_jacobian::command_row;
use super::image_line::distance_to_line_m;
use super::sight::Sight;

/// Most point-to-line constraints one primitive holds (line-to-line: both tool-line
/// points).
pub const MAX_CONSTRAINTS: usize = 2;

/// A point to bring onto a line.
pub type Constraint = (Feature, (Feature, Feature));

/// For each constraint and camera, the row `ḋ = −gain · d` of the point's image distance
/// `d` from the line's image, pushed onto `effort`; the largest distance of a point from
/// its triangulated line, m. Pushes nothing and answers `None` if a feature is hidden in
/// either camera or a line's ends coincide. Without `rotate` the rows leave out the
/// rotation axes (the task then owns vx vy vz only).
pub fn push_rows(
    sight: &Sight,
    constraints: &[Constraint],
    gain: f64,
    rotate: bool,
    effort: &mut Effort,
) -> Option<f64> {
    let mut rows = [(SMatrix::<f64, 1, 6>::zeros(), 0.0); MAX_CONSTRAINTS * N_CAMERAS];
    let mut worst_m: f64 = 0.0;
    for (k, &(point, line)) in constraints.iter().take(MAX_CONSTRAINTS).enumerate() {
        for camera in 0..N_CAMERAS {
            rows[k * N_CAMERAS + camera] = sight.point_line(camera, point, line)?;
        }
        let p = sight.position(point)?;
        let (a, b) = (sight.position(line.0)?, sight.position(line.1)?);
        worst_m = worst_m.max(distance_to_line_m(&p, &a, &b)?);
    }
    let n = constraints.len().min(MAX_CONSTRAINTS) * N_CAMERAS;
    for (row, distance_px) in &mut rows[..n] {
        if !rotate {
            row.fixed_columns_mut::<3>(3).fill(0.0);
        }
        effort.push_row(command_row(row), -gain * *distance_px);
    }
    Some(worst_m)
}

/// A built constraint's `max_age` in ns, and that it can move: some feature of each
/// constraint must be on the robot (a constraint among the object's features alone
/// could never be reduced by moving the tool). Errors at the field `field`.
pub fn check<V: Vocabulary>(
    b: &mut dyn Builder<V>,
    constraints: &[Constraint],
    field: &'static str,
    max_age_s: f64,
) -> Option<Nanos> {
    let movable = |&(p, (a, c)): &Constraint| p.on_robot() || a.on_robot() || c.on_robot();
    if let Some(&(p, (a, c))) = constraints.iter().find(|k| !movable(k)) {
        b.error(
            FormError::new(format!(
                "`{field}`: {}, {} and {} are all on the object, so no motion of the tool \
                 changes their distance",
                p.name(),
                a.name(),
                c.name()
            ))
            .with_help("put a feature of the robot (Setpoint, ToolLineStart, ToolLineEnd) in it")
            .at(&[Seg::Field(field)]),
        );
        return None;
    }
    nanos_at("max_age", max_age_s).map_err(|e| b.error(e)).ok()
}
