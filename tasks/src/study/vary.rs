//! A number of the base scenario found by its path, and the scenario text with that
//! number replaced: how a sweep varies any numeric field of the plant, world or task
//! that the scenario file writes, without a per-field list to keep up to date.

use crate::source::{Location, PathSeg, SourceFile, SpanTree};

/// Where a number is written in the scenario text.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct NumberSpot {
    /// Byte offset of its first character.
    pub start: usize,
    /// Byte offset just past its last character.
    pub end: usize,
}

/// Why a path names no number of the scenario.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PathError {
    /// The path is not `name.name[index]...`.
    Syntax(String),
    /// The scenario file does not write a value there.
    Missing,
    /// The value there is not a number.
    NotANumber(String),
}

impl std::fmt::Display for PathError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PathError::Syntax(why) => f.write_str(why),
            PathError::Missing => f.write_str(
                "the scenario file does not write a value at this path (a sweep varies only \
                 numbers the scenario writes: write the field there first)",
            ),
            PathError::NotANumber(found) => {
                write!(f, "the scenario writes `{found}` here, not a number")
            }
        }
    }
}

/// Splits `plant.object.friction` or `plant.tool_position[2]` into its steps.
pub fn parse_path(path: &str) -> Result<Vec<PathSeg<'_>>, PathError> {
    let mut segs = Vec::new();
    for part in path.split('.') {
        let (name, mut rest) = part.split_once('[').map_or((part, ""), |(n, r)| (n, r));
        let is_name = |s: &str| {
            !s.is_empty()
                && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
                && !s.starts_with(|c: char| c.is_ascii_digit())
        };
        if !is_name(name) {
            return Err(PathError::Syntax(format!(
                "`{path}` is not a path: write field names separated by `.`, list items as `[index]`"
            )));
        }
        segs.push(PathSeg::Field(name));
        while !rest.is_empty() {
            let (index, after) = rest
                .split_once(']')
                .ok_or_else(|| PathError::Syntax(format!("`{path}`: a `[` without its `]`")))?;
            let index: usize = index
                .parse()
                .map_err(|_| PathError::Syntax(format!("`{path}`: `[{index}]` is not an index")))?;
            segs.push(PathSeg::Index(index));
            rest = after.strip_prefix('[').unwrap_or(after);
            if !after.is_empty() && !after.starts_with('[') {
                return Err(PathError::Syntax(format!(
                    "`{path}`: expected `.` or `[` after `]`"
                )));
            }
        }
    }
    Ok(segs)
}

/// Finds the number written at `path` in `file`.
pub fn find_number(
    file: &SourceFile,
    spans: &SpanTree,
    path: &str,
) -> Result<NumberSpot, PathError> {
    let segs = parse_path(path)?;
    let loc = spans.locate(&segs).ok_or(PathError::Missing)?;
    let start = offset_of(&file.text, loc);
    let rest = &file.text[start..];
    let len = rest
        .find(|c: char| !(c.is_ascii_alphanumeric() || matches!(c, '.' | '-' | '+' | '_')))
        .unwrap_or(rest.len());
    let token = &rest[..len];
    let numeric = token.starts_with(|c: char| c.is_ascii_digit() || matches!(c, '-' | '+' | '.'))
        && token.replace('_', "").parse::<f64>().is_ok();
    if !numeric || rest[len..].trim_start().starts_with('(') {
        let shown: String = rest.chars().take(24).take_while(|c| *c != '\n').collect();
        return Err(PathError::NotANumber(shown.trim_end().to_owned()));
    }
    Ok(NumberSpot {
        start,
        end: start + len,
    })
}

/// The byte offset of a 1-based line and column (columns counted in chars).
fn offset_of(text: &str, loc: Location) -> usize {
    let mut offset = 0;
    for (i, line) in text.split_inclusive('\n').enumerate() {
        if i + 1 == loc.line {
            return offset
                + line
                    .char_indices()
                    .nth(loc.col.saturating_sub(1))
                    .map_or(line.len(), |(b, _)| b);
        }
        offset += line.len();
    }
    text.len()
}

/// `text` with each spot's number replaced by its value (spots must not overlap).
/// Written as Rust prints an `f64` (the shortest text that reads back the same), which
/// RON reads as the same number; a whole value is written without a fraction, so an
/// integer field takes it.
pub fn substitute(text: &str, values: &[(NumberSpot, f64)]) -> String {
    let mut sorted: Vec<&(NumberSpot, f64)> = values.iter().collect();
    sorted.sort_by_key(|(spot, _)| spot.start);
    let mut out = String::with_capacity(text.len() + 16 * values.len());
    let mut at = 0;
    for (spot, value) in sorted {
        out.push_str(&text[at..spot.start]);
        out.push_str(&format_number(*value));
        at = spot.end;
    }
    out.push_str(&text[at..]);
    out
}

/// A number as a RON file writes it (see [`substitute`]).
pub fn format_number(value: f64) -> String {
    let text = format!("{value}");
    // `1e300` prints in full; RON reads it as an integer too large for any field, so
    // keep a fraction on very large whole values.
    if value.abs() >= 1e15 && !text.contains(['.', 'e']) {
        format!("{value:e}")
    } else {
        text
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "Scenario(\n    plant: Integrator(object: Box(friction: 0.5, size: (0.04, 0.04, 0.05))),\n    seed: 1,\n)";

    fn spot(path: &str) -> Result<NumberSpot, PathError> {
        let file = SourceFile::from_text("s.ron", TEXT);
        let spans = SpanTree::parse(TEXT);
        find_number(&file, &spans, path)
    }

    #[test]
    fn a_number_is_found_by_its_path_and_replaced() {
        let friction = spot("plant.object.friction").unwrap();
        assert_eq!(&TEXT[friction.start..friction.end], "0.5");
        let z = spot("plant.object.size[2]").unwrap();
        assert_eq!(&TEXT[z.start..z.end], "0.05");
        let text = substitute(TEXT, &[(z, 0.07), (friction, 0.25)]);
        assert!(
            text.contains("Box(friction: 0.25, size: (0.04, 0.04, 0.07))"),
            "{text}"
        );
        let seed = spot("seed").unwrap();
        assert!(substitute(TEXT, &[(seed, 7.0)]).contains("seed: 7,"));
    }

    #[test]
    fn a_path_to_nothing_or_to_no_number_says_so() {
        assert_eq!(spot("plant.object.mass"), Err(PathError::Missing));
        assert!(matches!(
            spot("plant.object"),
            Err(PathError::NotANumber(_))
        ));
        assert!(matches!(spot("plant..x"), Err(PathError::Syntax(_))));
        assert!(matches!(
            spot("plant.object.size[x]"),
            Err(PathError::Syntax(_))
        ));
    }
}
