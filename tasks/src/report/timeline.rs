//! A run's phase timeline as SVG: a band per phase with its name, and a tick for each
//! event where it began firing, with the event's name.

use std::fmt::Write;

use deft_framework::Trace;

use super::escape;
use crate::measure::time_s;

/// Width of the timeline, px.
const WIDTH: f64 = 720.0;
/// Left and right margins, px.
const MARGIN: f64 = 12.0;
/// Fill colours of successive phases.
const PHASE_FILLS: [&str; 6] = [
    "#cfe3f3", "#f6dcc7", "#cdeadf", "#efd5e5", "#f7e7bf", "#d9ecf7",
];
/// Most event labels drawn (an event that fires on and off is marked each time it
/// begins, which for a chattering detector would bury the picture).
const MAX_EVENT_MARKS: usize = 40;

/// One run's timeline.
pub fn svg(trace: &Trace) -> String {
    let rows = trace.rows();
    let end_s = rows.last().map_or(1.0, time_s).max(1e-9);
    let x = |t: f64| MARGIN + (WIDTH - 2.0 * MARGIN) * t / end_s;
    let mut body = String::new();
    // Phase bands.
    let mut start = 0;
    for i in 1..=rows.len() {
        if i < rows.len() && rows[i].phase == rows[start].phase {
            continue;
        }
        let (t0, t1) = (time_s(&rows[start]), rows.get(i).map_or(end_s, time_s));
        let name = trace.phase_name(&rows[start]);
        let fill = rows[start].phase.map_or("#eeeeee", |p| {
            PHASE_FILLS[usize::from(p) % PHASE_FILLS.len()]
        });
        let (x0, w) = (x(t0), (x(t1) - x(t0)).max(0.5));
        let _ = write!(
            body,
            r##"<rect x="{x0:.1}" y="4" width="{w:.1}" height="26" fill="{fill}" stroke="#888" stroke-width="0.5"><title>{} {t0:.3}–{t1:.3} s</title></rect>"##,
            escape(name)
        );
        // A name goes in its band when it fits (about 6.5 px a character).
        if w > 6.5 * name.chars().count() as f64 + 6.0 {
            let _ = write!(
                body,
                r#"<text x="{:.1}" y="21" font-size="12" text-anchor="middle">{}</text>"#,
                x0 + w / 2.0,
                escape(name)
            );
        }
        start = i;
    }
    // Event ticks where each event begins firing.
    let mut marks = 0;
    for (i, row) in rows.iter().enumerate() {
        for event in row.events.iter() {
            let before = i.checked_sub(1).map(|j| rows[j].events);
            if before.is_some_and(|b| b.iter().any(|e| e == event)) || marks >= MAX_EVENT_MARKS {
                continue;
            }
            let xe = x(time_s(row));
            let level = 44.0 + 12.0 * (marks % 3) as f64;
            // A label that would run off the right edge ends at its tick instead.
            let name = event.name();
            let (text_x, anchor) = if xe + 6.0 * name.len() as f64 > WIDTH - MARGIN {
                (xe - 2.0, "end")
            } else {
                (xe + 2.0, "start")
            };
            let _ = write!(
                body,
                r##"<line x1="{xe:.1}" y1="30" x2="{xe:.1}" y2="{:.1}" stroke="#c0392b"/><text x="{text_x:.1}" y="{level:.1}" font-size="10" fill="#c0392b" text-anchor="{anchor}">{}</text>"##,
                level - 9.0,
                escape(name)
            );
            marks += 1;
        }
    }
    let _ = write!(
        body,
        r##"<text x="{MARGIN}" y="86" font-size="10" fill="#555">0 s</text><text x="{:.1}" y="86" font-size="10" fill="#555" text-anchor="end">{end_s:.2} s</text>"##,
        WIDTH - MARGIN
    );
    format!(
        r#"<svg xmlns="http://www.w3.org/2000/svg" class="timeline" width="{WIDTH}" height="90" viewBox="0 0 {WIDTH} 90" font-family="sans-serif">{body}</svg>"#
    )
}
