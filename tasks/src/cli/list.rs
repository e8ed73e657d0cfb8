//! `deft list`.

use super::Exit;
use crate::docs::sections;
use deft_framework::form::ItemDoc;

/// How a field's Rust type is written in a file.
fn ron_type(ty: &str) -> String {
    let ty: String = ty.split_whitespace().collect::<Vec<_>>().join(" ");
    if let Some(inner) = ty.strip_prefix("Vec<").and_then(|t| t.strip_suffix('>')) {
        return format!("[{}, ...]", ron_type(inner));
    }
    if let Some(inner) = ty.strip_prefix("Option<").and_then(|t| t.strip_suffix('>')) {
        return format!("{} or None", ron_type(inner));
    }
    if let Some(inner) = ty.strip_prefix("Box<").and_then(|t| t.strip_suffix('>')) {
        return ron_type(inner);
    }
    match ty.as_str() {
        "f64" => "number".into(),
        "u64" | "u32" | "u16" | "u8" | "usize" => "whole number".into(),
        "String" => "\"text\"".into(),
        "bool" => "true | false".into(),
        "(f64, f64, f64)" => "(x, y, z)".into(),
        "(f64, f64)" => "(x, y)".into(),
        // A combinator's children and a phase's transitions, in any vocabulary.
        "N" | "NodeSpec" => "node".into(),
        "PhaseForm<N, E>" => "Phase(...)".into(),
        "(E, TargetForm)" => "(event, target)".into(),
        "PlantChoice" => "plant".into(),
        "ObjectForm" => "object".into(),
        "TaskSource" => "\"task file\" or Task(...)".into(),
        "Expectation" => "expectation".into(),
        "ThesisRowSpec" => "Thesis(...)".into(),
        "MetricSpec" => "metric".into(),
        "BandSpec" => "band".into(),
        "ForceSourceForm" => "Any | Wrist | AnyFinger | Finger(i)".into(),
        "FingerChoice" => "Any | Both | Finger(i)".into(),
        "SignalChoice" => "contact signal".into(),
        "StripChoice" => "All | Edges | Only([i, ...])".into(),
        "Channel" => "signal".into(),
        "EventKindName" => "event kind".into(),
        "Method" => "Centroid | Thresholded | Peak | Ics".into(),
        "Statistic" => "Rms | Peak".into(),
        "FingertipChoice" => "StressRateTip | TactileTip".into(),
        "DriveChoice" => "Smooth | Geared".into(),
        "FixtureForm" => "fixture".into(),
        "PinMotionForm" => "Hold | Rotate(...)".into(),
        "BoxRollForm" => "Hold | Roll(...)".into(),
        "RollProfileChoice" => "Triangle | Trapezoid".into(),
        other => other.into(),
    }
}

/// How a default value (Rust source text) is written in a file: `Vec::new()` as `[]`,
/// an enum value without its type (`Statistic::Rms` as `Rms`).
fn ron_default(default: &str) -> String {
    match default {
        "Vec::new()" => "[]".into(),
        "String::new()" => "\"\"".into(),
        d if d.starts_with("Some(ObjectForm::Box(") => "Box() (all defaults)".into(),
        d => d.rsplit("::").next().unwrap_or(d).into(),
    }
}

/// `text` as lines of at most `width` characters, each after `indent`.
fn wrap(text: &str, indent: &str, width: usize) -> String {
    let mut out = String::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        if !line.is_empty() && indent.len() + line.len() + 1 + word.len() > width {
            out.push_str(indent);
            out.push_str(&line);
            out.push('\n');
            line.clear();
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(word);
    }
    if !line.is_empty() {
        out.push_str(indent);
        out.push_str(&line);
        out.push('\n');
    }
    out
}

fn item_text(item: &ItemDoc) -> String {
    let syntax = item
        .syntax
        .map_or_else(|| format!("{}(...)", item.name), str::to_owned);
    let mut s = format!("  {syntax}\n{}", wrap(item.doc, "      ", 92));
    for f in item.fields {
        let default = f.default.map_or("required".to_owned(), |d| {
            format!("default {}", ron_default(d))
        });
        s.push_str(&format!(
            "      {}: {}  [{default}]\n",
            f.name,
            ron_type(f.ty)
        ));
        s.push_str(&wrap(f.doc, "          ", 92));
    }
    s.push('\n');
    s
}

/// Prints every item of the formats with its fields and docs.
pub fn list() -> Exit {
    let mut text = String::new();
    for section in sections() {
        text.push_str(&format!(
            "{}\n{}\n",
            section.title,
            wrap(section.intro, "  ", 92)
        ));
        for item in &section.items {
            text.push_str(&item_text(item));
        }
    }
    super::output::out(&text);
    Exit::Ok
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_field_type_has_a_file_syntax() {
        for section in sections() {
            for item in section.items {
                for f in item.fields {
                    let shown = ron_type(f.ty);
                    assert!(
                        !["Spec", "Form", "Choice", "::", "<"]
                            .iter()
                            .any(|w| shown.contains(w)),
                        "{}.{}: {shown}",
                        item.name,
                        f.name
                    );
                    if let Some(d) = f.default {
                        let d = ron_default(d);
                        assert!(!d.contains("::"), "{}.{} default {d}", item.name, f.name);
                    }
                }
            }
        }
    }

    #[test]
    fn wraps_at_the_width() {
        let w = wrap("aaa bbb ccc ddd", "  ", 10);
        assert_eq!(w, "  aaa bbb\n  ccc ddd\n");
    }
}
