//! `deft show`: a task's diagram, as a text tree, an SVG or a Graphviz dot file.

use std::path::Path;

use super::Exit;
use crate::diagram::Diagram;

/// Draws the task of a task or scenario file: to `svg` and `dot` when given, else as a
/// text tree on standard output.
pub fn show(path: &Path, svg: Option<&Path>, dot: Option<&Path>) -> Exit {
    let diagram = match crate::diagram::of_file(path) {
        Ok(d) => d,
        Err(e) => {
            errln!("{e}");
            return Exit::BadInput;
        }
    };
    if svg.is_none() && dot.is_none() {
        super::output::out(&diagram.text());
        return Exit::Ok;
    }
    let outputs = [
        (svg, Diagram::svg as fn(&Diagram) -> String),
        (dot, Diagram::dot),
    ];
    for (out, render) in outputs {
        let Some(out) = out else { continue };
        if let Err(e) = std::fs::write(out, render(&diagram)) {
            errln!("error: cannot write {}: {e}", out.display());
            return Exit::BadInput;
        }
        outln!("wrote {}", out.display());
    }
    Exit::Ok
}
