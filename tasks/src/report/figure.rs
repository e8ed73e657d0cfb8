//! A scenario's declared plot, read off its run's trace into a [`Chart`].

use deft_framework::Trace;

use super::chart::{Chart, Curve, Mark};
use super::series::{label, transformed, values};
use crate::measure::time_s;
use crate::spec::{MarkerSpec, PlotSpec, PlotStyle, Source};

/// The chart `plot` draws from `trace`.
pub fn chart(plot: &PlotSpec, trace: &Trace) -> Chart {
    let rows = trace.rows();
    let times: Vec<f64> = rows.iter().map(time_s).collect();
    let until = plot.until.unwrap_or(f64::INFINITY);
    let window: Vec<usize> = (0..rows.len())
        .filter(|&i| times[i] >= plot.from && times[i] <= until)
        .collect();
    let x_raw = values(trace, &plot.x);
    let x = transformed(&x_raw, plot.x_scale, plot.x_relative, &window);
    let left = plot.y.iter().map(|s| (s, false));
    let right = plot.y_right.iter().map(|s| (s, true));
    let curves = (left.chain(right))
        .map(|(series, right)| {
            let y_raw = values(trace, &series.of);
            let y = transformed(&y_raw, series.scale, series.relative, &window);
            Curve {
                label: series.label.clone(),
                points: window.iter().map(|&i| (x[i], y[i])).collect(),
                right,
            }
        })
        .collect();
    // Marks are instants: they go on a time axis only.
    let marks = if plot.x == Source::Time {
        plot.markers
            .iter()
            .flat_map(|m| marks(m, trace, &times))
            .collect()
    } else {
        Vec::new()
    };
    Chart {
        title: if plot.title.is_empty() {
            plot.figure.clone()
        } else {
            plot.title.clone()
        },
        x_label: if plot.x_label.is_empty() {
            label(&plot.x)
        } else {
            plot.x_label.clone()
        },
        y_label: plot.y_label.clone(),
        y_right_label: plot.y_right_label.clone(),
        curves,
        marks,
        points: plot.style == PlotStyle::Points,
    }
}

/// The instants a marker names in this run (none if it never happened).
fn marks(marker: &MarkerSpec, trace: &Trace, times: &[f64]) -> Vec<Mark> {
    let rows = trace.rows();
    match marker {
        MarkerSpec::At(t, text) => vec![Mark {
            x: *t,
            label: text.clone(),
        }],
        MarkerSpec::Phase(name) => (rows.iter().zip(times))
            .find(|(row, _)| trace.phase_name(row) == name)
            .map(|(_, &t)| Mark {
                x: t,
                label: name.clone(),
            })
            .into_iter()
            .collect(),
        MarkerSpec::Event(kind) => {
            let fired = |i: usize| rows[i].events.iter().any(|e| e.name() == kind);
            (0..rows.len())
                .filter(|&i| fired(i) && (i == 0 || !fired(i - 1)))
                .map(|i| Mark {
                    x: times[i],
                    label: kind.clone(),
                })
                .collect()
        }
    }
}
