//! The diagram in Graphviz dot: one node per tree node, phase and outcome, an edge per
//! parent and child and from each phase to its node, and a labelled edge per
//! transition; each phase machine is a cluster.

use std::fmt::Write;

use super::model::{Diagram, Machine, Node, Role, Target, Transition};

/// The diagram as a dot `digraph`.
pub fn dot(diagram: &Diagram) -> String {
    let mut w = Writer {
        out: String::new(),
        next: 0,
    };
    let _ = writeln!(w.out, "digraph {} {{", quote(&diagram.name));
    w.out.push_str(
        "  graph [rankdir=TB, fontname=\"sans-serif\", nodesep=0.3, ranksep=0.5];\n  \
         node [fontname=\"sans-serif\", fontsize=11];\n  edge [fontname=\"sans-serif\", fontsize=10];\n",
    );
    w.node(&diagram.root);
    w.out.push_str("}\n");
    w.out
}

/// A dot string: quoted, with `"` and `\` escaped and line ends as left-justified breaks.
fn quote(text: &str) -> String {
    let mut q = String::from("\"");
    for c in text.chars() {
        match c {
            '"' => q.push_str("\\\""),
            '\\' => q.push_str("\\\\"),
            '\n' => q.push_str("\\l"),
            c => q.push(c),
        }
    }
    q.push('"');
    q
}

struct Writer {
    out: String,
    next: usize,
}

impl Writer {
    fn id(&mut self, prefix: &str) -> String {
        self.next += 1;
        format!("{prefix}{}", self.next)
    }

    /// Writes `n` and everything below it; returns its id.
    fn node(&mut self, n: &Node) -> String {
        let id = self.id("node");
        let (shape, fill) = match n.role {
            Role::Combinator => ("box", "#dbe8f7"),
            Role::Primitive => ("box", "#ffffff"),
            Role::Machine => ("box3d", "#e6dcf2"),
        };
        let mut label = format!("{}\n", n.kind);
        for p in &n.params {
            label.push_str(p);
            label.push('\n');
        }
        let _ = writeln!(
            self.out,
            "  {id} [shape={shape}, style=filled, fillcolor=\"{fill}\", label={}];",
            quote(&label)
        );
        for child in &n.children {
            let c = self.node(child);
            let _ = writeln!(self.out, "  {id} -> {c};");
        }
        if let Some(m) = &n.machine {
            self.machine(&id, m);
        }
        id
    }

    fn machine(&mut self, machine_id: &str, m: &Machine) {
        let cluster = self.id("cluster_");
        let _ = writeln!(
            self.out,
            "  subgraph {cluster} {{\n    style=rounded; color=\"#8e7cc3\"; label=\"\";"
        );
        let _ = writeln!(self.out, "    {machine_id};");
        let phase_ids: Vec<String> = m.phases.iter().map(|_| self.id("phase")).collect();
        for (p, id) in m.phases.iter().zip(&phase_ids) {
            let pen = if p.start { 2.5 } else { 1.0 };
            let _ = writeln!(
                self.out,
                "    {id} [shape=box, style=\"rounded,filled\", fillcolor=\"#fff2cc\", penwidth={pen}, label={}];",
                quote(&p.name)
            );
        }
        let mut outcomes: Vec<(String, String)> = Vec::new();
        let mut outcome_id = |w: &mut Writer, name: &str| -> String {
            if let Some((_, id)) = outcomes.iter().find(|(n, _)| n == name) {
                return id.clone();
            }
            let id = w.id("outcome");
            let _ = writeln!(
                w.out,
                "    {id} [shape=ellipse, style=filled, fillcolor=\"{}\", label={}];",
                outcome_fill(name),
                quote(name)
            );
            outcomes.push((name.to_owned(), id.clone()));
            id
        };
        let mut edges = Vec::new();
        let target_id = |w: &mut Writer,
                         outcome_id: &mut dyn FnMut(&mut Writer, &str) -> String,
                         t: &Transition| match &t.target {
            Target::Phase(name) => match m.phases.iter().position(|p| &p.name == name) {
                Some(i) => phase_ids[i].clone(),
                None => outcome_id(w, name),
            },
            Target::Outcome(o) => outcome_id(w, o),
        };
        for (p, id) in m.phases.iter().zip(&phase_ids) {
            for t in &p.on {
                let to = target_id(self, &mut outcome_id, t);
                edges.push(format!("  {id} -> {to} [label={}];", quote(&t.event)));
            }
        }
        for t in &m.guards {
            let to = target_id(self, &mut outcome_id, t);
            edges.push(format!(
                "  {machine_id} -> {to} [style=dashed, label={}];",
                quote(&format!("guard: {}", t.event))
            ));
        }
        self.out.push_str("  }\n");
        for (p, id) in m.phases.iter().zip(&phase_ids) {
            let run = self.node(&p.run);
            let _ = writeln!(self.out, "  {id} -> {run} [arrowhead=none, style=dotted];");
        }
        for e in edges {
            self.out.push_str(&e);
            self.out.push('\n');
        }
    }
}

/// The fill of an outcome: green for success, red for failure, grey when unknown.
pub fn outcome_fill(name: &str) -> &'static str {
    match name {
        "Succeed" => "#d9ead3",
        "Fail" => "#f4cccc",
        _ => "#eeeeee",
    }
}
