//! Turning ron's parse errors into [`Diagnostic`]s.
//!
//! # Where ron 0.12's spans point (measured)
//!
//! A [`SpannedError`]'s span runs from where the parser's cursor was before
//! its last step to where it is now. Measured with ron 0.12.3 (see the tests
//! below, which pin these down):
//!
//! | error | `span.start` | `span.end` |
//! |---|---|---|
//! | `NoSuchEnumVariant` | first char of the variant name | just after the name |
//! | `NoSuchStructField` | first char of the field name | just after the name |
//! | `DuplicateStructField` | first char of the *second* occurrence | just after it |
//! | `ExpectedDifferentStructName` | first char of the wrong name | just after it |
//! | `MissingStructField` | the closing `)`, or right after the `(`/last item when blanks or a newline follow | always the closing `)` |
//! | `ExpectedDifferentLength` (too few items) | the closing `)` | the same |
//! | `ExpectedStructLikeEnd` (too many items) | the first extra item | the same |
//! | `Message` from `try_from`/custom `Deserialize` | first char of a number, but just *after the opening quote* of a string | just after the value |
//! | `ExpectedComma` | the next token, even on the next line | the same, or end of the next token |
//! | `ExpectedString` & co. (wrong kind of value) | the blanks before the value | the value's start |
//! | `IntegerOutOfBounds` | the digits, *after* a leading `-` | just after them |
//! | `SuggestRawIdentifier`, `ExpectedIdentifier` | where the name should start | the same |
//! | `TrailingCharacters` | the blank (or char) right after the top-level value | one char later |
//!
//! So for names (unknown variant/field, duplicate field, wrong struct name)
//! the span start already points at the identifier; [`from_ron_error`] still
//! checks that the name is there and otherwise searches backwards from
//! `span.end` on that line, in case a later ron moves the cursor. For a
//! missing field or a too-short tuple the closing bracket is found and the
//! error points at the start of the value it closes (`MakeContact` in
//! `MakeContact(\n)`), which is where rustc would point. A missing comma is
//! reported right after the previous token, where the comma belongs.
//! Everything else uses `span.start`, moved forward over blanks on the same
//! line and back to the start of the token it falls inside (the opening
//! quote of a string, the `-` of a number).

use serde::de::DeserializeOwned;

use deft_framework::form::FormError;
use ron::error::{Error, Position, SpannedError};

use super::diagnostic::Diagnostic;
use super::file::SourceFile;
use super::lexer::{Token, start_of_closed_value, tokenize};
use super::location::Location;
use super::suggest::{did_you_mean, nearest};

/// Deserialises `file` with `options` (`ron::Options::default()` unless
/// the files need extensions such as `implicit_some`).
///
/// # Errors
///
/// ron's parse or deserialisation error, turned into a [`Diagnostic`] by
/// [`from_ron_error`].
pub fn from_source<T: DeserializeOwned>(
    file: &SourceFile,
    options: &ron::Options,
) -> Result<T, Diagnostic> {
    options
        .from_str(&file.text)
        .map_err(|err| from_ron_error(file, &err))
}

/// A diagnostic for a ron parse error in `file`.
///
/// Messages:
///
/// * unknown enum variant: "unknown node `X`" when the enum's serde name is
///   a user word (deft's enums are renamed to what a file calls them:
///   `#[serde(rename = "contact signal")]`), else "unknown variant `X` of
///   `Enum`", else "unknown variant `X`"; help:
///   the nearest variants or the list of variants (see
///   [`did_you_mean`]).
/// * unknown field: "unknown field `x` in `Struct`", help likewise.
/// * "missing field `x` in `Struct`", "duplicate field `x` in `Struct`".
/// * custom errors (`Error::Message`, e.g. from `#[serde(try_from)]` or a
///   form's check): the message verbatim; a help after
///   [`FormError::HELP_SEPARATOR`] becomes the help line.
/// * everything else: ron's own message, with its first letter lowercased
///   as in rustc ("expected comma", "expected closing \`)\`"), plus a few
///   friendlier wordings and hints for common mistakes (a quoted variant
///   name, a number where a name belongs, text after the end).
///
/// See the [module docs](self) for where each points.
pub fn from_ron_error(file: &SourceFile, err: &SpannedError) -> Diagnostic {
    let text = &file.text;
    // Tokenised once: the text may be large (a fuzzed file of a megabyte), and several
    // of the locators below need its tokens.
    let tokens = tokenize(text);
    let tokens = tokens.as_slice();
    let span_start = location(err.span.start);
    let end = location(err.span.end);
    let start = token_start(text, tokens, skip_blanks(text, span_start));
    let at = |loc: Location, message: String| Diagnostic::at(file, loc, message);
    match &err.code {
        Error::NoSuchEnumVariant {
            expected,
            found,
            outer,
        } => {
            let message = match outer.as_deref() {
                Some(word) if word.starts_with(char::is_lowercase) => {
                    format!("unknown {word} `{found}`")
                }
                Some(name) => format!("unknown variant `{found}` of `{name}`"),
                None => format!("unknown variant `{found}`"),
            };
            let mut d = at(identifier_location(text, span_start, end, found), message);
            d.help = did_you_mean(found, expected);
            d
        }
        Error::NoSuchStructField {
            expected,
            found,
            outer,
        } => {
            let mut d = at(
                identifier_location(text, span_start, end, found),
                format!("unknown field `{found}`{}", in_outer(outer)),
            );
            d.help = match (did_you_mean(found, expected), outer) {
                (Some(help), _) => Some(help),
                (None, Some(outer)) if expected.is_empty() => {
                    Some(format!("`{outer}` has no fields"))
                }
                (None, _) => None,
            };
            d
        }
        Error::MissingStructField { field, outer } => at(
            start_of_closed(text, tokens, span_start, end),
            format!("missing field `{field}`{}", in_outer(outer)),
        ),
        Error::DuplicateStructField { field, outer } => at(
            identifier_location(text, span_start, end, field),
            format!("duplicate field `{field}`{}", in_outer(outer)),
        ),
        Error::ExpectedDifferentLength { .. } => at(
            start_of_closed(text, tokens, span_start, end),
            ron_message(&err.code),
        ),
        Error::ExpectedDifferentStructName { expected, found } => {
            let mut d = at(
                identifier_location(text, span_start, end, found),
                format!("expected `{expected}`, found `{found}`"),
            );
            d.help = nearest(found, &[expected])
                .first()
                .map(|name| format!("did you mean `{name}`?"));
            d
        }
        Error::SuggestRawIdentifier(found) => {
            let mut d = at(start, format!("expected a name, found `{found}`"));
            if found.starts_with(|c: char| c.is_alphabetic() || c == '_') {
                d.help = Some(format!("if `{found}` is a name, write it as `r#{found}`"));
            } else {
                d.help = Some("a field name or an enum variant name is expected here".into());
            }
            d
        }
        Error::ExpectedIdentifier => {
            let mut d = at(start, ron_message(&err.code));
            let offset = start.to_offset(text);
            if text[offset..].trim_start().starts_with('"') {
                d.help = Some("enum variants and field names are written without quotes".into());
            }
            d
        }
        Error::ExpectedComma => at(
            after_previous_token(text, tokens, span_start),
            ron_message(&err.code),
        )
        .with_help("separate fields and items with `,`"),
        Error::ExceededRecursionLimit => at(start, "values are nested too deeply".into())
            .with_help("flatten the file: combinators take any number of children"),
        Error::Eof => at(start, "unexpected end of file".into())
            .with_help("a bracket or parenthesis is not closed"),
        Error::TrailingCharacters => at(
            start,
            "unexpected text after the end of the top-level value".into(),
        ),
        Error::Message(message) => {
            // A check of a list or tuple runs once its closing bracket is read: point at
            // the value it closes instead.
            let closes = text[start.to_offset(text)..].starts_with([')', ']']);
            let start = if closes {
                start_of_closed(text, tokens, start, start)
            } else {
                start
            };
            match message.split_once(FormError::HELP_SEPARATOR) {
                Some((message, help)) => at(start, message.to_owned()).with_help(help),
                None => at(start, message.clone()),
            }
        }
        other => at(start, ron_message(other)),
    }
}

/// ron's 1-based position as a [`Location`] (guarding against zeros).
fn location(position: Position) -> Location {
    Location::new(position.line.max(1), position.col.max(1))
}

/// `loc` moved forward over spaces and tabs, unless only blanks follow it on
/// its line (then the caret stays right after the last token of the line).
fn skip_blanks(text: &str, loc: Location) -> Location {
    let offset = loc.to_offset(text);
    let rest = &text[offset..];
    let after = rest.trim_start_matches([' ', '\t']);
    if after.is_empty() || after.starts_with(['\n', '\r']) {
        loc
    } else {
        Location::from_offset(text, offset + rest.len() - after.len())
    }
}

/// The start of the token `loc` is inside of (ron points after the opening
/// quote of a string, or after the `-` of a number), else `loc`.
fn token_start(text: &str, tokens: &[Token], loc: Location) -> Location {
    let offset = loc.to_offset(text);
    tokens
        .iter()
        .find(|t| t.start < offset && offset < t.end)
        .map_or(loc, |t| t.loc)
}

/// Right after the last token before `loc`, unless `loc` is inside a
/// token: where a missing `,` belongs even when the next item is on the
/// next line.
fn after_previous_token(text: &str, tokens: &[Token], loc: Location) -> Location {
    let offset = loc.to_offset(text);
    if tokens.iter().any(|t| t.start < offset && offset < t.end) {
        return loc;
    }
    tokens
        .iter()
        .take_while(|t| t.end <= offset)
        .last()
        .map_or(loc, |t| Location::from_offset(text, t.end))
}

/// `` in `Outer` `` or nothing.
fn in_outer(outer: &Option<String>) -> String {
    outer
        .as_deref()
        .map(|outer| format!(" in `{outer}`"))
        .unwrap_or_default()
}

/// ron's message with its first letter lowercased, unless the first word is
/// an acronym (`RON`).
fn ron_message(code: &Error) -> String {
    let message = code.to_string();
    let mut chars = message.chars();
    match (chars.next(), chars.next()) {
        (Some(first), second)
            if first.is_uppercase() && !second.is_some_and(char::is_uppercase) =>
        {
            first
                .to_lowercase()
                .chain(message.chars().skip(1))
                .collect()
        }
        _ => message,
    }
}

/// Where the identifier `name` named by a span starts: `start` if the name
/// (or `r#name`) is there, else its last occurrence before `end` on `end`'s
/// line, else `start`.
fn identifier_location(text: &str, start: Location, end: Location, name: &str) -> Location {
    let start_offset = start.to_offset(text);
    let at_start = &text[start_offset..];
    if name.is_empty() || at_start.starts_with(name) || at_start.starts_with(&format!("r#{name}")) {
        return start;
    }
    let end_offset = end.to_offset(text).max(start_offset);
    let line_start = text[..end_offset].rfind('\n').map_or(0, |i| i + 1);
    match text[line_start..end_offset].rfind(name) {
        Some(i) => Location::from_offset(text, line_start + i),
        None => start,
    }
}

/// For an error reported at a closing bracket (`end`, else `start`), the
/// start of the value that bracket closes; else `start`.
fn start_of_closed(text: &str, tokens: &[Token], start: Location, end: Location) -> Location {
    start_of_closed_value(tokens, end.to_offset(text))
        .or_else(|| start_of_closed_value(tokens, start.to_offset(text)))
        .unwrap_or(start)
}

#[cfg(test)]
mod tests {
    use serde::Deserialize;

    use super::*;

    #[allow(dead_code)]
    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields, rename = "node")]
    enum NodeSpec {
        MakeContact { speed: f64 },
        MoveTo { target: (f64, f64, f64) },
        CloseGrip { speed: f64 },
        Serial(Vec<NodeSpec>),
        Gain(Gain),
        Label(Label),
        Pair(u8, u8),
        Done,
    }

    #[allow(dead_code)]
    #[derive(Debug, Deserialize)]
    #[serde(try_from = "f64")]
    struct Gain(f64);

    impl TryFrom<f64> for Gain {
        type Error = String;
        fn try_from(v: f64) -> Result<Gain, String> {
            if v < 0.0 {
                Err(format!("gain must not be negative, got {v}"))
            } else {
                Ok(Gain(v))
            }
        }
    }

    #[allow(dead_code)]
    #[derive(Debug, Deserialize)]
    #[serde(try_from = "String")]
    struct Label(String);

    impl TryFrom<String> for Label {
        type Error = String;
        fn try_from(v: String) -> Result<Label, String> {
            Err(format!("bad label {v:?}"))
        }
    }

    #[allow(dead_code)]
    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields)]
    struct Task {
        name: String,
        root: NodeSpec,
        #[serde(default)]
        list: Vec<u8>,
    }

    fn diagnose(text: &str) -> Diagnostic {
        let file = SourceFile::from_text("tasks/library/x.task.ron", text);
        from_source::<Task>(&file, &ron::Options::default()).unwrap_err()
    }

    /// The location of the first `needle` in `text`.
    fn find(text: &str, needle: &str) -> Location {
        Location::from_offset(text, text.find(needle).expect(needle))
    }

    #[test]
    fn unknown_node_renders_like_rustc() {
        let text = "Task(\n    name: \"x\",\n    root: Serial([\n        Done,\n        MakeContcat(speed: 0.004),\n    ]),\n)\n";
        let d = diagnose(text);
        assert_eq!(
            d.to_string(),
            "\
error: unknown node `MakeContcat`
 --> tasks/library/x.task.ron:5:9
  |
5 |         MakeContcat(speed: 0.004),
  |         ^
  |
  = help: did you mean `MakeContact`?"
        );
    }

    #[test]
    fn unknown_variant_of_an_enum_without_a_user_word() {
        #[allow(dead_code)]
        #[derive(Debug, Deserialize)]
        enum Shape {
            Round,
            Square,
        }
        let text = "  Sqare";
        let file = SourceFile::from_text("x.ron", text);
        let d = from_source::<Shape>(&file, &ron::Options::default()).unwrap_err();
        assert_eq!(d.message, "unknown variant `Sqare` of `Shape`");
        assert_eq!(d.location, Some(find(text, "Sqare")));
        assert_eq!(d.help.as_deref(), Some("did you mean `Square`?"));
    }

    #[test]
    fn unknown_variant_far_from_everything_lists_them() {
        let text = "Task(name: \"x\", root: Frobnicate)";
        let d = diagnose(text);
        assert_eq!(d.message, "unknown node `Frobnicate`");
        assert_eq!(d.location, Some(find(text, "Frobnicate")));
        assert_eq!(
            d.help.as_deref(),
            Some(
                "expected one of `MakeContact`, `MoveTo`, `CloseGrip`, `Serial`, `Gain`, `Label`, `Pair`, `Done`"
            )
        );
    }

    #[test]
    fn unknown_field_in_a_variant_and_in_a_struct() {
        let text = "Task(\n  name: \"x\",\n  root: MakeContact(sped: 1.0),\n)";
        let d = diagnose(text);
        assert_eq!(d.message, "unknown field `sped` in `MakeContact`");
        assert_eq!(d.location, Some(Location::new(3, 21)));
        assert_eq!(d.location, Some(find(text, "sped")));
        assert_eq!(d.help.as_deref(), Some("did you mean `speed`?"));

        let text = "Task(name: \"x\",   nmae: \"y\", root: Done)";
        let d = diagnose(text);
        assert_eq!(d.message, "unknown field `nmae` in `Task`");
        assert_eq!(d.location, Some(find(text, "nmae")));
        assert_eq!(d.help.as_deref(), Some("did you mean `name`?"));

        let text = "Task(name: \"x\", root: Done, zzzzzzzz: 1)";
        let d = diagnose(text);
        assert_eq!(d.location, Some(find(text, "zzzzzzzz")));
        assert_eq!(
            d.help.as_deref(),
            Some("expected one of `name`, `root`, `list`")
        );
    }

    #[test]
    fn missing_field_points_at_the_struct() {
        let text = "Task(\n  name: \"x\",\n  root: MakeContact(\n  ),\n)";
        let d = diagnose(text);
        assert_eq!(d.message, "missing field `speed` in `MakeContact`");
        assert_eq!(d.location, Some(find(text, "MakeContact")));
        assert_eq!(d.help, None);

        // Span start == end == the `)` here.
        let text = "Task(name: \"x\", root: Serial([CloseGrip(spee: 1.0)]))";
        let d = diagnose(text);
        assert_eq!(d.message, "unknown field `spee` in `CloseGrip`");
        let text = "Task(name: \"x\", root: Serial([Done, CloseGrip()]))";
        let d = diagnose(text);
        assert_eq!(d.message, "missing field `speed` in `CloseGrip`");
        assert_eq!(d.location, Some(find(text, "CloseGrip")));

        let text = "Task(\n  root: Done,\n)";
        let d = diagnose(text);
        assert_eq!(d.message, "missing field `name` in `Task`");
        assert_eq!(d.location, Some(Location::new(1, 1)));
    }

    #[test]
    fn duplicate_field_points_at_the_second_one() {
        let text = "Task(name: \"x\", root: MakeContact(speed: 1.0,   speed: 2.0))";
        let d = diagnose(text);
        assert_eq!(d.message, "duplicate field `speed` in `MakeContact`");
        assert_eq!(d.location, Some(Location::new(1, 49)));
    }

    #[test]
    fn tuple_lengths() {
        let text = "Task(name: \"x\", root: MoveTo(target: (1.0, 2.0)))";
        let d = diagnose(text);
        assert_eq!(
            d.message,
            "expected a tuple of size 3 but found 2 elements instead"
        );
        assert_eq!(d.location, Some(find(text, "(1.0")));

        let text = "Task(name: \"x\", root: Pair(1))";
        let d = diagnose(text);
        assert_eq!(
            d.message,
            "expected tuple variant NodeSpec::Pair with 2 elements but found one element instead"
        );
        assert_eq!(d.location, Some(find(text, "Pair")));

        let text = "Task(name: \"x\", root: Pair(1, 2, 3))";
        let d = diagnose(text);
        assert_eq!(d.message, "expected closing `)`");
        assert_eq!(d.location, Some(find(text, "3")));
    }

    #[test]
    fn custom_messages_are_verbatim() {
        let text = "Task(name: \"x\", root: Gain(-1.5))";
        let d = diagnose(text);
        assert_eq!(d.message, "gain must not be negative, got -1.5");
        assert_eq!(d.location, Some(find(text, "-1.5")));
        // ron points after the opening quote: moved back to it.
        let text = "Task(name: \"x\", root: Label(\"abc\"))";
        let d = diagnose(text);
        assert_eq!(d.message, "bad label \"abc\"");
        assert_eq!(d.location, Some(find(text, "\"abc")));
    }

    #[test]
    fn form_errors_split_message_and_help() {
        #[derive(Debug)]
        struct Checked;
        impl<'de> Deserialize<'de> for Checked {
            fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Checked, D::Error> {
                let v = f64::deserialize(d)?;
                Err(
                    FormError::new(format!("`gain` must not be negative, got {v}"))
                        .with_help("use a gain of 0 or more")
                        .into_de(),
                )
            }
        }
        let file = SourceFile::from_text("a.ron", "(gain:  -2.0)");
        #[derive(Debug, Deserialize)]
        #[allow(dead_code)]
        struct Holder {
            gain: Checked,
        }
        let d = from_source::<Holder>(&file, &ron::Options::default()).unwrap_err();
        assert_eq!(d.message, "`gain` must not be negative, got -2");
        assert_eq!(d.help.as_deref(), Some("use a gain of 0 or more"));
        assert_eq!(d.location, Some(Location::new(1, 9)));
    }

    #[test]
    fn syntax_errors_use_ron_wording() {
        let text = "Task(name: \"x\" root: Done)";
        let d = diagnose(text);
        assert_eq!(d.message, "expected comma");
        // Right after `"x"`, where the comma belongs.
        assert_eq!(d.location, Some(Location::new(1, 15)));

        // At the end of a line the caret stays right after the last token.
        let text = "Task(\n  name: \"x\"\n  root: Done,\n)";
        let d = diagnose(text);
        assert_eq!(d.message, "expected comma");
        assert_eq!(d.location, Some(Location::new(2, 12)));

        let text = "Task(name: \"x\", root: Done, list: [1 /* c */ 2])";
        let d = diagnose(text);
        assert_eq!(d.location, Some(Location::new(1, 37)));
        let text = "Task(name: \"x\", root: Done, list: [1, 2.5])";
        let d = diagnose(text);
        assert_eq!(d.location, Some(find(text, ".5")));

        let text = "Task(name: \"x\", root: Done, list: [1, -2])";
        let d = diagnose(text);
        assert_eq!(d.message, "integer is out of bounds");
        assert_eq!(d.location, Some(find(text, "-2")));

        let text = "Task(name: \"x\", root: Done, list: [1, 300])";
        let d = diagnose(text);
        assert_eq!(d.message, "integer is out of bounds");
        assert_eq!(d.location, Some(find(text, "300")));

        let text = "Task(name:   5, root: Done)";
        let d = diagnose(text);
        assert_eq!(d.message, "expected string");
        assert_eq!(d.location, Some(find(text, "5")));

        let text = "Task(name: \"x\", root: Done) trailing";
        let d = diagnose(text);
        assert_eq!(
            d.message,
            "unexpected text after the end of the top-level value"
        );
        assert_eq!(d.location, Some(find(text, "trailing")));

        let text = "Task(name: \"x\", root: Done /* unclosed";
        assert_eq!(diagnose(text).message, "unclosed block comment");

        let text = "#![enable(frob)] Task(name: \"x\", root: Done)";
        let d = diagnose(text);
        assert_eq!(d.message, "no RON extension named `frob`");
        assert_eq!(d.location, Some(find(text, "frob")));
    }

    #[test]
    fn hints_for_common_mistakes() {
        let text = "Task(name: \"x\", root: \"Done\")";
        let d = diagnose(text);
        assert_eq!(d.message, "expected identifier");
        assert_eq!(d.location, Some(find(text, "\"Done")));
        assert_eq!(
            d.help.as_deref(),
            Some("enum variants and field names are written without quotes")
        );

        let text = "Task(name: \"x\", root: MakeContact(1.0))";
        let d = diagnose(text);
        assert_eq!(d.message, "expected a name, found `1.0`");
        assert_eq!(d.location, Some(find(text, "1.0")));

        let text = "Tsk(name: \"x\", root: Done)";
        let d = diagnose(text);
        assert_eq!(d.message, "expected `Task`, found `Tsk`");
        assert_eq!(d.location, Some(Location::new(1, 1)));
        assert_eq!(d.help.as_deref(), Some("did you mean `Task`?"));
        let d = diagnose("Scenario(name: \"x\", root: Done)");
        assert_eq!(d.message, "expected `Task`, found `Scenario`");
        assert_eq!(d.help, None);
    }

    /// A tiny deterministic pseudo-random generator (xorshift64).
    fn xorshift(state: &mut u64) -> u64 {
        *state ^= *state << 13;
        *state ^= *state >> 7;
        *state ^= *state << 17;
        *state
    }

    #[test]
    fn mangled_files_never_panic() {
        let good = "#![enable(implicit_some)]\nTask(\n  name: \"é x\", // c\n  root: Serial([MakeContact(speed: 1.0), Pair(1, 2), Gain(0.5), Label(r#\"a\"#)]),\n  list: [1, 2],\n)\n";
        let pieces = [
            "(",
            ")",
            "[",
            "]",
            ",",
            ":",
            "\"",
            "/*",
            "\n",
            "é",
            "-",
            "r#",
            "MakeContcat",
            " ",
        ];
        let mut state = 0x2545_f491_4f6c_dd1d;
        for _ in 0..2000 {
            let mut text: Vec<char> = good.chars().collect();
            for _ in 0..1 + xorshift(&mut state) % 3 {
                let at = (xorshift(&mut state) as usize) % (text.len() + 1);
                if xorshift(&mut state).is_multiple_of(2) && at < text.len() {
                    text.remove(at);
                } else {
                    let piece = pieces[(xorshift(&mut state) as usize) % pieces.len()];
                    for (i, c) in piece.chars().enumerate() {
                        text.insert(at + i, c);
                    }
                }
            }
            let text: String = text.into_iter().collect();
            let file = SourceFile::from_text("m.ron", text.as_str());
            if let Err(d) = from_source::<Task>(&file, &ron::Options::default()) {
                let rendered = d.to_string();
                assert!(rendered.starts_with("error: "), "{rendered}");
                let loc = d.location.expect("parse errors have a location");
                assert!(loc.line >= 1 && loc.col >= 1);
                assert_eq!(d.source_line(), file.line(loc.line));
            }
            let _ = crate::source::SpanTree::parse(&text).locate(&[]);
        }
    }

    #[test]
    fn identifier_search_backwards() {
        let text = "A(  foo: 1)";
        // A span that starts too early still finds the name before `end`.
        let found = identifier_location(text, Location::new(1, 3), Location::new(1, 8), "foo");
        assert_eq!(found, Location::new(1, 5));
        // A span that starts after the name (cursor moved on).
        let found = identifier_location(text, Location::new(1, 9), Location::new(1, 9), "foo");
        assert_eq!(found, Location::new(1, 5));
        // Not there at all: the start.
        let found = identifier_location(text, Location::new(1, 9), Location::new(1, 9), "bar");
        assert_eq!(found, Location::new(1, 9));
    }
}
