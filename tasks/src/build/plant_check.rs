//! Whether the plant can give what a node or detector needs (axes, sensors, modes).

use deft_framework::form::FormError;
use deft_framework::{Needs, PlantSpec};

/// What of `needs` plant `plant` lacks, as an error about `what`; `None` if nothing.
pub fn lacks(what: &str, needs: Needs, plant: &PlantSpec) -> Option<FormError> {
    let missing = plant.missing(needs);
    let mut lacks = Vec::new();
    if !missing.axes.is_empty() {
        lacks.push(format!("the axes {}", missing.axes.names()));
    }
    for s in missing.sensors.iter() {
        lacks.push(format!("a {} sensor", s.name()));
    }
    for m in missing.modes.iter() {
        lacks.push(format!("the {} mode", m.name()));
    }
    (!lacks.is_empty()).then(|| {
        FormError::new(format!(
            "`{what}` needs {}, which plant `{}` does not have",
            lacks.join(", "),
            plant.name
        ))
    })
}
