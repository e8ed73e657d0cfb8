//! A form's written parameters, from its [`Value`]: every field except the ones that hold
//! nodes, less those at their declared default (what the file need not write), each
//! printed compactly with numbers rounded.

use deft_framework::form::ItemDoc;

use super::value::{self, Body, Bracket, Value};

/// The longest parameter line a box shows; longer values end in `…`.
const MAX_LINE: usize = 48;

/// The `name: value` lines of a form's fields (or its positional items when it has no
/// named fields), leaving out fields equal to their default in `doc`, fields `doc` does
/// not list, and every value `is_child` says is a child node.
pub fn lines(
    form: &Value,
    doc: Option<&ItemDoc>,
    is_child: &dyn Fn(&Value) -> bool,
) -> Vec<String> {
    let mut out = Vec::new();
    match form {
        Value::Named(_, Body::Fields(fields)) => {
            for (name, v) in fields {
                if holds_child(v, is_child) || !in_file(name, doc) || at_default(name, v, doc) {
                    continue;
                }
                field_lines(name, v, &mut out);
            }
        }
        Value::Named(_, Body::Items(items)) => {
            for v in items.iter().filter(|v| !holds_child(v, is_child)) {
                out.push(clip(show(v)));
            }
        }
        _ => {}
    }
    out
}

/// One line per field; a field that is itself a form with named fields gets one line
/// per inner field (`stiffness.damping: …`), so no line grows without bound.
fn field_lines(name: &str, v: &Value, out: &mut Vec<String>) {
    match unwrapped(v) {
        Value::Named(_, Body::Fields(inner)) if inner.len() > 1 => {
            for (inner_name, inner_v) in inner {
                field_lines(&format!("{name}.{inner_name}"), inner_v, out);
            }
        }
        v => out.push(clip(format!("{name}: {}", show(v)))),
    }
}

/// Whether a file writes the field `name`: a form that documents named fields may keep
/// others that are not (how it was written, for placing errors).
fn in_file(name: &str, doc: Option<&ItemDoc>) -> bool {
    doc.is_none_or(|d| d.fields.is_empty() || d.fields.iter().any(|f| f.name == name))
}

/// Whether `v` is or contains a child node.
pub fn holds_child(v: &Value, is_child: &dyn Fn(&Value) -> bool) -> bool {
    if is_child(v) {
        return true;
    }
    match v {
        Value::Seq(items, _) | Value::Named(_, Body::Items(items)) => {
            items.iter().any(|i| holds_child(i, is_child))
        }
        Value::Named(_, Body::Fields(fields)) => {
            fields.iter().any(|(_, f)| holds_child(f, is_child))
        }
        _ => false,
    }
}

/// Whether field `name` holds the default its form declares (compared as values, so
/// `0.0` and `0` agree). A default the declaration computes (`Vec::new()`,
/// `StiffnessForm::default()`) cannot be compared and the field is shown, except that
/// an empty list never is.
fn at_default(name: &str, v: &Value, doc: Option<&ItemDoc>) -> bool {
    if matches!(v, Value::Seq(items, Bracket::Square) if items.is_empty()) {
        return true;
    }
    let Some(default) = doc
        .and_then(|d| d.fields.iter().find(|f| f.name == name))
        .and_then(|f| f.default)
        .and_then(value::parse)
    else {
        return false;
    };
    same(v, &default)
}

fn same(a: &Value, b: &Value) -> bool {
    match (unwrapped(a), unwrapped(b)) {
        (Value::Number(x), Value::Number(y)) => (x - y).abs() <= 1e-12 * x.abs().max(y.abs()),
        (Value::Seq(xs, _), Value::Seq(ys, _)) => {
            xs.len() == ys.len() && xs.iter().zip(ys).all(|(x, y)| same(x, y))
        }
        (a, b) => a == b,
    }
}

/// The value a wrapper that the file does not write holds: `Some(x)` (files write an
/// option's value bare) and `Literal(x)` (a number given in the file rather than
/// read from the store).
fn unwrapped(v: &Value) -> &Value {
    match v {
        Value::Named(name, Body::Items(items))
            if items.len() == 1 && matches!(name.as_str(), "Some" | "Literal") =>
        {
            unwrapped(&items[0])
        }
        v => v,
    }
}

/// A value as a file would write it, numbers rounded.
pub fn show(v: &Value) -> String {
    match unwrapped(v) {
        Value::Number(x) => number(*x),
        Value::Text(s) => format!("{s:?}"),
        Value::Word(w) => w.clone(),
        Value::Seq(items, bracket) => {
            let inner: Vec<String> = items.iter().map(show).collect();
            match bracket {
                Bracket::Square => format!("[{}]", inner.join(", ")),
                Bracket::Round => format!("({})", inner.join(", ")),
            }
        }
        Value::Named(name, Body::Unit) => name.clone(),
        Value::Named(name, Body::Items(items)) => {
            let inner: Vec<String> = items.iter().map(show).collect();
            format!("{name}({})", inner.join(", "))
        }
        Value::Named(name, Body::Fields(fields)) => {
            let inner: Vec<String> = fields
                .iter()
                .map(|(f, v)| format!("{f}: {}", show(v)))
                .collect();
            format!("{name}({})", inner.join(", "))
        }
    }
}

/// A number with at most four significant digits and no trailing zeros, in plain
/// notation from 0.0001 to 100000 (`0.0005`, `3`, `1000`) and scientific outside
/// (`1e-5`): task files are in SI units, where sub-millimetre tolerances are common.
pub fn number(x: f64) -> String {
    let magnitude = x.abs();
    let text = if (1e-4..1e5).contains(&magnitude) {
        let decimals = (3 - magnitude.log10().floor() as i32).clamp(0, 7) as usize;
        format!("{x:.decimals$}")
    } else {
        crate::format::number(x)
    };
    let (mantissa, exponent) = match text.split_once('e') {
        Some((m, e)) => (m, format!("e{e}")),
        None => (text.as_str(), String::new()),
    };
    let mantissa = if mantissa.contains('.') {
        mantissa.trim_end_matches('0').trim_end_matches('.')
    } else {
        mantissa
    };
    format!("{mantissa}{exponent}")
}

fn clip(line: String) -> String {
    if line.chars().count() <= MAX_LINE {
        line
    } else {
        let mut s: String = line.chars().take(MAX_LINE - 1).collect();
        s.push('…');
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short() {
        assert_eq!(number(0.0005), "0.0005");
        assert_eq!(number(3.0), "3");
        assert_eq!(number(-0.008), "-0.008");
        assert_eq!(number(1e-5), "1e-5");
        assert_eq!(number(1000.0), "1000");
        assert_eq!(number(2.20137), "2.201");
    }
}
