//! `deft list`.

use super::Exit;
use crate::docs::sections;
use deft_framework::form::ItemDoc;

/// How a default value (Rust source text) is written in a file: `Vec::new()` as `[]`,
/// an enum value without its type (`Statistic::Rms` as `Rms`).
fn ron_default(default: &str) -> String {
    match default {
        "Vec::new()" => "[]".into(),
        "String::new()" => "\"\"".into(),
        d if d.starts_with("Some(ObjectForm::Box(") => "Box() (all defaults)".into(),
        // An enum variant or an option holding a nested form at its defaults
        // (`HandObjectForm::Block(BlockForm::default())`, `Some(TableForm::default())`):
        // the variant, or the form's name, with no fields.
        d if d.ends_with("::default())") || d.ends_with("::default()))") => {
            let head = d.trim_start_matches("Some(");
            let head = head.split("::default()").next().unwrap_or(head);
            let name = match head.split_once('(') {
                Some((variant, _)) => variant.rsplit("::").next().unwrap_or(variant),
                None => head.trim_end_matches("Form"),
            };
            format!("{name}() (all defaults)")
        }
        // A list of enum values (`vec![Axis::Vy, Axis::Wx]`) as a file writes it:
        // `[vy, wx]` for the axes, which files write in lower case.
        d if d.starts_with("vec![") && d.ends_with(']') => {
            let items = d["vec![".len()..d.len() - 1]
                .split(',')
                .map(|item| {
                    let item = item.trim();
                    let name = item.rsplit("::").next().unwrap_or(item);
                    if item.starts_with("Axis::") {
                        name.to_lowercase()
                    } else {
                        name.to_owned()
                    }
                })
                .collect::<Vec<_>>();
            format!("[{}]", items.join(", "))
        }
        // A nested form at its own defaults (`ForceSensorForm::default()`).
        d if d.ends_with("::default()") => "(every field at its default)".into(),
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
            (f.syntax)()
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
    /// Every field's type says how a file writes it (declared with the type), rather
    /// than its Rust name.
    fn every_field_type_has_a_file_syntax() {
        for section in sections() {
            for item in section.items {
                for f in item.fields {
                    let shown = (f.syntax)();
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
