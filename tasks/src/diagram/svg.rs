//! The diagram as a self-contained SVG: no external fonts, scripts or styles, every
//! text escaped. Combinators are blue boxes, primitives white boxes, a phase machine a
//! lilac box on a framed panel, phases yellow rounded boxes (the start phase with a
//! thick border), outcomes pills (green `Succeed`, red `Fail`); transitions are arrows
//! with their event, guards dashed.

use std::fmt::Write;

use super::dot::outcome_fill;
use super::layout::{BoxKind, Item, LINE, PAD, TEXT_FONT, TITLE, TITLE_FONT, layout};
use super::model::{Diagram, Role};

/// Margin around the drawing, px.
const MARGIN: f64 = 16.0;
/// Height of the task name above the drawing, px.
const HEADING: f64 = 26.0;

/// Escapes text for XML content and attribute values.
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            // Control characters other than tab and line ends are not allowed in XML.
            c if c.is_control() && !matches!(c, '\t' | '\n' | '\r') => out.push('\u{fffd}'),
            c => out.push(c),
        }
    }
    out
}

/// One decimal is finer than a screen pixel.
fn px(x: f64) -> String {
    format!("{x:.1}")
}

/// The diagram as an SVG document.
pub fn svg(diagram: &Diagram) -> String {
    let block = layout(&diagram.root);
    let width = block.width + 2.0 * MARGIN;
    let height = block.height + 2.0 * MARGIN + HEADING;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" \
         viewBox=\"0 0 {w} {h}\" font-family=\"sans-serif\">",
        w = px(width),
        h = px(height)
    );
    out.push_str(
        "<defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"10\" refY=\"5\" \
         markerWidth=\"7\" markerHeight=\"7\" orient=\"auto-start-reverse\">\
         <path d=\"M0,0 L10,5 L0,10 z\" fill=\"#444\"/></marker></defs>\n",
    );
    let _ = writeln!(
        out,
        "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n\
         <text x=\"{}\" y=\"{}\" font-size=\"15\" font-weight=\"bold\" fill=\"#222\">{}</text>",
        px(MARGIN),
        px(MARGIN + 12.0),
        escape(&format!("Task {}", diagram.name))
    );
    let _ = writeln!(
        out,
        "<g transform=\"translate({},{})\">",
        px(MARGIN),
        px(MARGIN + HEADING)
    );
    // Frames first, then edges, boxes and transitions, so later layers stay readable.
    let layer = |i: &Item| match i {
        Item::Frame { .. } => 0,
        Item::Edge { .. } => 1,
        Item::Box { .. } => 2,
        Item::Transition { .. } => 3,
    };
    let mut items: Vec<&Item> = block.items.iter().collect();
    items.sort_by_key(|i| layer(i));
    for item in items {
        draw(item, &mut out);
    }
    out.push_str("</g>\n</svg>\n");
    out
}

fn draw(item: &Item, out: &mut String) {
    match item {
        Item::Frame { rect } => {
            let _ = writeln!(
                out,
                "<rect class=\"machine\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" rx=\"10\" \
                 fill=\"#f7f4fb\" stroke=\"#8e7cc3\" stroke-dasharray=\"6 3\"/>",
                px(rect[0]),
                px(rect[1]),
                px(rect[2]),
                px(rect[3])
            );
        }
        Item::Edge { points, dotted } => {
            let dash = if *dotted {
                " stroke-dasharray=\"2 3\""
            } else {
                ""
            };
            let _ = writeln!(
                out,
                "<line class=\"edge\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#666\"{dash}/>",
                px(points[0].0),
                px(points[0].1),
                px(points[1].0),
                px(points[1].1)
            );
        }
        Item::Box {
            kind,
            rect,
            title,
            lines,
        } => draw_box(*kind, rect, title, lines, out),
        Item::Transition {
            points,
            label,
            at,
            guard,
        } => {
            let d: Vec<String> = points
                .iter()
                .enumerate()
                .map(|(i, p)| format!("{}{},{}", if i == 0 { 'M' } else { 'L' }, px(p.0), px(p.1)))
                .collect();
            let dash = if *guard {
                " stroke-dasharray=\"5 3\""
            } else {
                ""
            };
            let w = super::layout::text_width(label, TEXT_FONT) + 6.0;
            let _ = writeln!(
                out,
                "<g class=\"transition\"><path d=\"{}\" fill=\"none\" stroke=\"#444\" \
                 stroke-width=\"1.2\" marker-end=\"url(#arrow)\"{dash}/>\
                 <rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"14\" fill=\"#ffffff\" fill-opacity=\"0.85\"/>\
                 <text x=\"{}\" y=\"{}\" font-size=\"{TEXT_FONT}\" text-anchor=\"middle\" fill=\"#333\">{}</text></g>",
                d.join(" "),
                px(at.0 - w / 2.0),
                px(at.1 - 11.0),
                px(w),
                px(at.0),
                px(at.1),
                escape(label)
            );
        }
    }
}

fn draw_box(kind: BoxKind, rect: &[f64; 4], title: &str, lines: &[String], out: &mut String) {
    let (class, fill, stroke, rx, width) = match kind {
        BoxKind::Node(Role::Combinator) => ("node combinator", "#dbe8f7", "#3d6fa8", 2.0, 1.2),
        BoxKind::Node(Role::Primitive) => ("node primitive", "#ffffff", "#555555", 2.0, 1.0),
        BoxKind::Node(Role::Machine) => ("node machine", "#e6dcf2", "#674ea7", 2.0, 1.5),
        BoxKind::Phase(start) => (
            "phase",
            "#fff2cc",
            "#b8860b",
            8.0,
            if start { 2.5 } else { 1.0 },
        ),
        BoxKind::Outcome => (
            "outcome",
            outcome_fill(title),
            "#555555",
            rect[3] / 2.0,
            1.0,
        ),
    };
    let _ = write!(
        out,
        "<g class=\"{class}\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" rx=\"{}\" \
         fill=\"{fill}\" stroke=\"{stroke}\" stroke-width=\"{width}\"/>",
        px(rect[0]),
        px(rect[1]),
        px(rect[2]),
        px(rect[3]),
        px(rx)
    );
    let centre = rect[0] + rect[2] / 2.0;
    let _ = write!(
        out,
        "<text x=\"{}\" y=\"{}\" font-size=\"{TITLE_FONT}\" font-weight=\"bold\" \
         text-anchor=\"middle\" fill=\"#222\">{}</text>",
        px(centre),
        px(rect[1] + TITLE - 4.0),
        escape(title)
    );
    for (i, line) in lines.iter().enumerate() {
        let _ = write!(
            out,
            "<text x=\"{}\" y=\"{}\" font-size=\"{TEXT_FONT}\" fill=\"#333\">{}</text>",
            px(rect[0] + PAD),
            px(rect[1] + TITLE + LINE * (i as f64 + 1.0) - 3.0),
            escape(line)
        );
    }
    out.push_str("</g>\n");
}
