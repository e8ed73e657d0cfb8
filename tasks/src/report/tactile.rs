//! Tactile frames as 8×8 heat maps at the instants that matter: each finger's first
//! touch and its peak load (by the true contact force, so the frames shown are the ones
//! the sensor produced when it mattered, whatever it made of them).

use std::fmt::Write;

use deft_framework::{N_FINGERS, TACTILE_COLS, TACTILE_ROWS, TactileFrame, Trace};

use crate::measure::time_s;

/// Side of one taxel's square, px.
const CELL: usize = 16;

/// One heat map: which finger, when, why, and the frame.
pub struct Snapshot {
    /// Finger index.
    pub finger: usize,
    /// Simulated time, s.
    pub time_s: f64,
    /// "first contact" or "peak load".
    pub what: &'static str,
    /// The true normal force then, N.
    pub true_force_n: f64,
    /// The frame.
    pub frame: TactileFrame,
}

/// The frames worth showing: for each finger with an array, the first fresh frame
/// while it truly touches and the one at its largest true force.
pub fn snapshots(trace: &Trace) -> Vec<Snapshot> {
    let rows = trace.rows();
    let mut out = Vec::new();
    for finger in 0..N_FINGERS {
        let touching = |i: &usize| rows[*i].truth.contact_force_n[finger] > 0.0;
        let frame = |i: usize| {
            (rows[i].percepts.fingers[finger].tactile)
                .filter(|s| s.fresh)
                .map(|s| s.value)
        };
        let with_frame: Vec<usize> = (0..rows.len())
            .filter(touching)
            .filter(|&i| frame(i).is_some())
            .collect();
        let (Some(&first), Some(&peak)) = (
            with_frame.first(),
            with_frame.iter().max_by(|a, b| {
                let f = |i: usize| rows[i].truth.contact_force_n[finger];
                f(**a).total_cmp(&f(**b))
            }),
        ) else {
            continue;
        };
        for (i, what) in [(first, "first contact"), (peak, "peak load")] {
            if let Some(frame) = frame(i) {
                out.push(Snapshot {
                    finger,
                    time_s: time_s(&rows[i]),
                    what,
                    true_force_n: rows[i].truth.contact_force_n[finger],
                    frame,
                });
            }
        }
    }
    out
}

/// A frame as an SVG heat map (white at zero to dark red at its largest pressure),
/// with each taxel's pressure as its tooltip.
pub fn heat_map_svg(snapshot: &Snapshot) -> String {
    let pressure = &snapshot.frame.pressure_pa;
    let peak = pressure.iter().flatten().fold(0.0_f64, |m, &p| m.max(p));
    let mut body = String::new();
    for (r, row) in pressure.iter().enumerate() {
        for (c, &p) in row.iter().enumerate() {
            let level = if peak > 0.0 {
                (p / peak).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let fill = heat(level);
            let _ = write!(
                body,
                r##"<rect x="{}" y="{}" width="{CELL}" height="{CELL}" fill="{fill}" stroke="#ccc" stroke-width="0.5"><title>row {r}, column {c}: {:.0} Pa</title></rect>"##,
                c * CELL,
                r * CELL,
                p
            );
        }
    }
    let (w, h) = (TACTILE_COLS * CELL, TACTILE_ROWS * CELL);
    let _ = write!(
        body,
        r#"<text x="0" y="{}" font-size="10">peak {:.1} kPa</text>"#,
        h + 12,
        peak / 1000.0
    );
    format!(
        r#"<svg xmlns="http://www.w3.org/2000/svg" class="heatmap" width="{w}" height="{}" viewBox="0 0 {w} {}" font-family="sans-serif">{body}</svg>"#,
        h + 16,
        h + 16
    )
}

/// White → yellow → red → dark red for 0 → 1.
fn heat(level: f64) -> String {
    let stops = [
        (255.0, 255.0, 255.0),
        (253.0, 219.0, 109.0),
        (227.0, 74.0, 51.0),
        (127.0, 0.0, 0.0),
    ];
    let scaled = level * (stops.len() - 1) as f64;
    let i = (scaled.floor() as usize).min(stops.len() - 2);
    let f = scaled - i as f64;
    let mix = |a: f64, b: f64| (a + (b - a) * f).round() as u8;
    let (a, b) = (stops[i], stops[i + 1]);
    format!(
        "#{:02x}{:02x}{:02x}",
        mix(a.0, b.0),
        mix(a.1, b.1),
        mix(a.2, b.2)
    )
}
