//! The diagram as an indented text tree, for a terminal.

use super::model::{Diagram, Machine, Node, Target, Transition};

/// One line per node, phase and transition, two spaces deeper per level:
///
/// ```text
/// touch-yaw-and-grasp
///   Phases  start: "to_a"
///     phase "to_a" (start)
///       MoveTo  target: (-0.008, 0, 0.025), gain: 3
///       on Done -> "touch_a"
/// ```
pub fn text(diagram: &Diagram) -> String {
    let mut out = format!("{}\n", diagram.name);
    node(&diagram.root, 1, &mut out);
    out
}

fn indent(depth: usize, out: &mut String) {
    out.push_str(&"  ".repeat(depth));
}

fn node(n: &Node, depth: usize, out: &mut String) {
    indent(depth, out);
    out.push_str(&n.kind);
    if !n.params.is_empty() {
        out.push_str("  ");
        out.push_str(&n.params.join(", "));
    }
    out.push('\n');
    for child in &n.children {
        node(child, depth + 1, out);
    }
    if let Some(m) = &n.machine {
        machine(m, depth + 1, out);
    }
}

fn machine(m: &Machine, depth: usize, out: &mut String) {
    for p in &m.phases {
        indent(depth, out);
        out.push_str(&format!(
            "phase {:?}{}\n",
            p.name,
            if p.start { " (start)" } else { "" }
        ));
        node(&p.run, depth + 1, out);
        for t in &p.on {
            transition("on", t, depth + 1, out);
        }
    }
    for t in &m.guards {
        transition("guard", t, depth, out);
    }
}

fn transition(what: &str, t: &Transition, depth: usize, out: &mut String) {
    indent(depth, out);
    let target = match &t.target {
        Target::Phase(p) => format!("{p:?}"),
        Target::Outcome(o) => o.clone(),
    };
    out.push_str(&format!("{what} {} -> {target}\n", t.event));
}
