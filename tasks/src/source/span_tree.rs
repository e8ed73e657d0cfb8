//! Where each value of a RON text starts, for errors found after parsing.
//!
//! Once ron has deserialised a file, semantic checks (a phase transition to an
//! unknown phase, overlapping orthogonal regions, a negative gain) know the
//! *path* of the offending value, not its position. A [`SpanTree`] scans the
//! text once and maps such paths to [`Location`]s.
//!
//! # Paths
//!
//! A path is a slice of [`PathSeg`]s applied from the top-level value:
//!
//! * `Field(name)` on a named struct `Name(a: 1, b: 2)` or `(a: 1)` selects
//!   the value of field `name` (the first one, if it is repeated).
//! * `Index(i)` on a list `[a, b]` selects element `i`. On a parenthesised
//!   value with positional items (a tuple `(Done, "x")`, a tuple struct, a
//!   newtype enum variant `Serial([...])`, `Some(x)`) it selects item `i`.
//!
//! Maps `{k: v}` are not looked into: deft's file formats have none.
//!
//! Three "see-through" rules let paths skip single-item wrappers such as
//! `Some(...)` or newtype variants:
//!
//! * **Index through a wrapper around a list.** If `Index(i)` is applied to
//!   a parenthesised value with exactly one positional item (and no named
//!   fields) and item `i` does not exist (that is, `i >= 1`), and that only
//!   item is a list, or is itself such a wrapper around a list (repeatedly),
//!   then `Index(i)` selects element `i` of that list. So in
//!   `Serial([A(), B()])` both `[Index(0), Index(1)]` (explicit: the list,
//!   then its element) and `[Index(1)]` select `B()`, but `[Index(0)]`
//!   selects the list `[A(), B()]` itself, not `A()`: an index that exists
//!   is always taken literally.
//! * **Index 0 of unwrapped fields.** `Index(0)` on a parenthesised value
//!   with named fields and no positional items selects that value itself:
//!   the content of a newtype variant written `Pin(mass: 0.1)`.
//! * **Field through a wrapper.** `Field(name)` on a parenthesised value with
//!   exactly one positional item and no named fields applies to that item
//!   (repeatedly), so `[Field("gain")]` works on `Some(Pid(gain: 1.0))` and on
//!   a newtype variant `Wrap(Inner(gain: 1.0))`.
//!
//! # Locations
//!
//! The location of a value is the start of its first token: for
//! `MakeContact(speed: 1.0)` the `M`, for `(Done, "x")` the `(`, for a field
//! the value's first token rather than the field name.
//!
//! # Tolerance
//!
//! [`SpanTree::parse`] accepts any text and never panics. On text ron
//! rejected it does its best: unexpected tokens are skipped, a closing
//! bracket of the wrong kind ends the innermost container if an enclosing
//! container has that kind (and is skipped otherwise), unterminated
//! strings and comments run to the end of the text, and values nested more
//! than 128 deep are not looked into.

use std::fmt;

use super::lexer::{Bracket, Token, TokenKind, tokenize};
use super::location::Location;

/// Containers nested deeper than this are skipped rather than recursed into.
const MAX_DEPTH: usize = 128;

/// One step of a path into a RON value: see the [module docs](self).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PathSeg<'a> {
    /// A named field of a struct.
    Field(&'a str),
    /// A list element or a positional item of a tuple-like value.
    Index(usize),
}

impl fmt::Display for PathSeg<'_> {
    /// `name` for a field, `[i]` for an index.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PathSeg::Field(name) => f.write_str(name),
            PathSeg::Index(i) => write!(f, "[{i}]"),
        }
    }
}

/// A path written the way a user reads it: `root.phases[0].on[0][1]`.
pub fn path_to_string(path: &[PathSeg]) -> String {
    let mut out = String::new();
    for seg in path {
        if matches!(seg, PathSeg::Field(_)) && !out.is_empty() {
            out.push('.');
        }
        out.push_str(&seg.to_string());
    }
    out
}

/// The start locations of all values in a RON text, by path. Build it once
/// per file with [`SpanTree::parse`]; see the [module docs](self) for the
/// path rules.
#[derive(Clone, Debug, Default)]
pub struct SpanTree {
    nodes: Vec<Node>,
    root: Option<usize>,
}

#[derive(Clone, Debug)]
struct Node {
    loc: Location,
    kind: Kind,
}

#[derive(Clone, Debug)]
enum Kind {
    /// A single token (number, string, identifier) or a skipped value (a
    /// map, or nested too deeply).
    Scalar,
    /// `(...)` or `Name(...)`: named fields and/or positional items.
    Paren {
        fields: Vec<Field>,
        items: Vec<usize>,
    },
    /// `[...]`
    List(Vec<usize>),
}

/// A struct field.
#[derive(Clone, Debug)]
struct Field {
    /// The field name, without a raw `r#` prefix.
    name: String,
    value: usize,
}

impl SpanTree {
    /// Scans `text`. Never panics; on invalid RON the result is best effort.
    pub fn parse(text: &str) -> SpanTree {
        let tokens = tokenize(text);
        let mut parser = Parser {
            text,
            tokens: &tokens,
            pos: 0,
            nodes: Vec::new(),
            open: Vec::new(),
        };
        parser.skip_attributes();
        let root = parser.value(0);
        SpanTree {
            nodes: parser.nodes,
            root,
        }
    }

    /// The start of the value at `path`, or `None` if there is no such value.
    /// The empty path is the top-level value.
    pub fn locate(&self, path: &[PathSeg]) -> Option<Location> {
        let (node, matched) = self.walk(path)?;
        (matched == path.len()).then(|| self.nodes[node].loc)
    }

    /// The start of the value at the longest prefix of `path` that exists:
    /// the top-level value if not even the first step exists, and line 1
    /// column 1 if the text has no value at all. Good for pointing
    /// somewhere sensible when a path might be off.
    pub fn locate_prefix(&self, path: &[PathSeg]) -> Location {
        self.walk(path)
            .map_or(Location::START, |(node, _)| self.nodes[node].loc)
    }

    /// Follows `path` as far as it goes: the last node reached and how many
    /// segments were matched. `None` if there is no top-level value.
    fn walk(&self, path: &[PathSeg]) -> Option<(usize, usize)> {
        let mut node = self.root?;
        for (matched, seg) in path.iter().enumerate() {
            let next = match *seg {
                PathSeg::Field(name) => self.field(node, name),
                PathSeg::Index(i) => self.index(node, i),
            };
            match next {
                Some(next) => node = next,
                None => return Some((node, matched)),
            }
        }
        Some((node, path.len()))
    }

    fn field(&self, node: usize, name: &str) -> Option<usize> {
        let Kind::Paren { fields, items } = &self.nodes[node].kind else {
            return None;
        };
        if let Some(field) = fields.iter().find(|f| f.name == name) {
            return Some(field.value);
        }
        match (fields.is_empty(), items.as_slice()) {
            (true, &[only]) => self.field(only, name),
            _ => None,
        }
    }

    fn index(&self, node: usize, i: usize) -> Option<usize> {
        match &self.nodes[node].kind {
            Kind::Paren { fields, items } => match items.get(i) {
                Some(&item) => Some(item),
                None if fields.is_empty() && items.len() == 1 => {
                    self.index_through_wrappers(items[0], i)
                }
                // The content of a newtype variant written with its fields
                // unwrapped (`Pin(mass: 0.1)`) is the variant's own parentheses.
                None if i == 0 && items.is_empty() && !fields.is_empty() => Some(node),
                None => None,
            },
            Kind::List(items) => items.get(i).copied(),
            Kind::Scalar => None,
        }
    }

    /// Element `i` of the list `node`, or of the list inside the chain of
    /// single-item wrappers `node`.
    fn index_through_wrappers(&self, node: usize, i: usize) -> Option<usize> {
        match &self.nodes[node].kind {
            Kind::List(items) => items.get(i).copied(),
            Kind::Paren { fields, items } if fields.is_empty() && items.len() == 1 => {
                self.index_through_wrappers(items[0], i)
            }
            _ => None,
        }
    }
}

struct Parser<'t> {
    text: &'t str,
    tokens: &'t [Token],
    pos: usize,
    nodes: Vec<Node>,
    /// The brackets of the containers being parsed, outermost first.
    open: Vec<Bracket>,
}

impl Parser<'_> {
    fn peek(&self) -> Option<Token> {
        self.tokens.get(self.pos).copied()
    }

    fn peek_kind(&self, ahead: usize) -> Option<TokenKind> {
        self.tokens.get(self.pos + ahead).map(|t| t.kind)
    }

    fn push(&mut self, loc: Location, kind: Kind) -> usize {
        self.nodes.push(Node { loc, kind });
        self.nodes.len() - 1
    }

    /// Skips `#![enable(...)]` attributes (and any other `#`/`!` noise).
    fn skip_attributes(&mut self) {
        while self.peek_kind(0) == Some(TokenKind::Other) {
            self.pos += 1;
            if self.peek_kind(0) == Some(TokenKind::Open(Bracket::Square)) {
                self.skip_balanced();
            }
        }
    }

    /// Skips an opening bracket and everything up to its closing bracket.
    fn skip_balanced(&mut self) {
        let mut depth = 0usize;
        while let Some(token) = self.peek() {
            self.pos += 1;
            match token.kind {
                TokenKind::Open(_) => depth += 1,
                TokenKind::Close(_) => depth = depth.saturating_sub(1),
                _ => {}
            }
            if depth == 0 {
                return;
            }
        }
    }

    /// Parses one value, or returns `None` without consuming anything if the
    /// next token cannot start one.
    fn value(&mut self, depth: usize) -> Option<usize> {
        let token = self.peek()?;
        let kind = match token.kind {
            TokenKind::Ident => {
                self.pos += 1;
                if self.peek_kind(0) == Some(TokenKind::Open(Bracket::Paren)) {
                    self.container(Bracket::Paren, depth)
                } else {
                    Kind::Scalar
                }
            }
            TokenKind::Str | TokenKind::Literal => {
                self.pos += 1;
                Kind::Scalar
            }
            TokenKind::Open(Bracket::Curly) => {
                self.skip_balanced();
                Kind::Scalar
            }
            TokenKind::Open(bracket) => self.container(bracket, depth),
            TokenKind::Close(_) | TokenKind::Comma | TokenKind::Colon | TokenKind::Other => {
                return None;
            }
        };
        Some(self.push(token.loc, kind))
    }

    /// Parses a bracketed container; the next token is its opening bracket.
    fn container(&mut self, bracket: Bracket, depth: usize) -> Kind {
        if depth >= MAX_DEPTH {
            self.skip_balanced();
            return Kind::Scalar;
        }
        self.pos += 1;
        self.open.push(bracket);
        let kind = self.container_items(bracket, depth);
        self.open.pop();
        kind
    }

    /// The items of a container whose opening bracket was just consumed.
    fn container_items(&mut self, bracket: Bracket, depth: usize) -> Kind {
        let mut fields = Vec::new();
        let mut items = Vec::new();
        while let Some(token) = self.peek() {
            match token.kind {
                TokenKind::Close(close) if close == bracket => {
                    self.pos += 1;
                    break;
                }
                // A closing bracket of the wrong kind ends this container if
                // an enclosing one is of that kind, and is skipped otherwise.
                TokenKind::Close(close) if self.open.contains(&close) => break,
                TokenKind::Close(_) => self.pos += 1,
                TokenKind::Comma => self.pos += 1,
                TokenKind::Ident
                    if bracket == Bracket::Paren && self.peek_kind(1) == Some(TokenKind::Colon) =>
                {
                    self.pos += 2;
                    if let Some(value) = self.value(depth + 1) {
                        let name = token.text(self.text);
                        fields.push(Field {
                            name: name.strip_prefix("r#").unwrap_or(name).to_owned(),
                            value,
                        });
                    }
                }
                _ => match self.value(depth + 1) {
                    Some(item) => items.push(item),
                    // Not a value (a stray `:` or `#`): skip it.
                    None => self.pos += 1,
                },
            }
        }
        match bracket {
            Bracket::Paren => Kind::Paren { fields, items },
            // Maps never get here: `value` skips them.
            Bracket::Square | Bracket::Curly => Kind::List(items),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::PathSeg::{Field, Index};
    use super::*;

    const TASK: &str = r#"Task(
    name: "grasp",
    root: Phases(
        start: "approach",
        phases: [
            Phase(name: "approach", run: Serial([MoveTo(target: (0.0, 0.0, 0.1)), CloseGrip(speed: 0.01)]), on: [(Done, "grasp2")]),
        ],
        guards: [(ForceAbove(limit: 8.0), Fail)],
    ),
)
"#;

    /// The location of the `n`-th (0-based) occurrence of `needle` in `text`.
    fn find(text: &str, needle: &str, n: usize) -> Location {
        let offset = text
            .match_indices(needle)
            .nth(n)
            .unwrap_or_else(|| panic!("no {n}th {needle:?}"))
            .0;
        Location::from_offset(text, offset)
    }

    fn phase0<'a>(rest: &[PathSeg<'a>]) -> Vec<PathSeg<'a>> {
        let mut path = vec![Field("root"), Field("phases"), Index(0)];
        path.extend_from_slice(rest);
        path
    }

    #[test]
    fn locates_values_in_a_task() {
        let tree = SpanTree::parse(TASK);
        assert_eq!(tree.locate(&[]), Some(Location::new(1, 1)));
        assert_eq!(
            tree.locate(&[Field("name")]),
            Some(find(TASK, "\"grasp\"", 0))
        );
        assert_eq!(tree.locate(&[Field("root")]), Some(find(TASK, "Phases", 0)));
        assert_eq!(
            tree.locate(&phase0(&[Field("on"), Index(0), Index(1)])),
            Some(find(TASK, "\"grasp2\"", 0))
        );
        assert_eq!(find(TASK, "\"grasp2\"", 0), Location::new(6, 121));
        assert_eq!(
            tree.locate(&phase0(&[Field("on"), Index(0)])),
            Some(find(TASK, "(Done", 0))
        );
        assert_eq!(
            tree.locate(&phase0(&[Field("run"), Index(1)])),
            Some(find(TASK, "CloseGrip", 0))
        );
        assert_eq!(
            tree.locate(&phase0(&[Field("run"), Index(0), Index(1)])),
            Some(find(TASK, "CloseGrip", 0))
        );
        assert_eq!(
            tree.locate(&phase0(&[Field("run"), Index(0)])),
            Some(find(TASK, "[MoveTo", 0))
        );
        assert_eq!(
            tree.locate(&phase0(&[Field("run"), Index(1), Field("speed")])),
            Some(find(TASK, "0.01", 0))
        );
        assert_eq!(
            tree.locate(&phase0(&[
                Field("run"),
                Index(0),
                Index(0),
                Field("target"),
                Index(2)
            ])),
            Some(find(TASK, "0.1)", 0))
        );
        assert_eq!(
            tree.locate(&[
                Field("root"),
                Field("guards"),
                Index(0),
                Index(0),
                Field("limit")
            ]),
            Some(find(TASK, "8.0", 0))
        );
        assert_eq!(
            tree.locate(&[Field("root"), Field("guards"), Index(0), Index(1)]),
            Some(find(TASK, "Fail", 0))
        );
    }

    #[test]
    fn missing_paths() {
        let tree = SpanTree::parse(TASK);
        assert_eq!(tree.locate(&[Field("nope")]), None);
        assert_eq!(tree.locate(&phase0(&[Field("on"), Index(3)])), None);
        assert_eq!(tree.locate(&[Field("name"), Index(0)]), None);
        // Index on a named struct is not a field index: only 0, the struct
        // itself as a newtype variant's unwrapped content.
        assert_eq!(tree.locate(&[Index(1)]), None);
        assert_eq!(
            tree.locate(&[Index(0), Field("name")]),
            tree.locate(&[Field("name")])
        );
        // The list's only item exists, so `Index(0)` is literal there, but
        // `Index(5)` sees through to the list, which is too short.
        assert_eq!(tree.locate(&phase0(&[Field("run"), Index(5)])), None);
    }

    #[test]
    fn prefix_falls_back_to_the_deepest_existing_value() {
        let tree = SpanTree::parse(TASK);
        assert_eq!(
            tree.locate_prefix(&phase0(&[Field("on"), Index(7), Index(1)])),
            find(TASK, "[(Done", 0)
        );
        assert_eq!(tree.locate_prefix(&[Field("nope")]), Location::new(1, 1));
        assert_eq!(
            tree.locate_prefix(&[Field("root"), Field("start")]),
            find(TASK, "\"approach\"", 0)
        );
        let empty = SpanTree::parse("  // nothing\n");
        assert_eq!(empty.locate(&[]), None);
        assert_eq!(empty.locate_prefix(&[Field("x")]), Location::START);
    }

    #[test]
    fn comments_and_strings_with_brackets_do_not_confuse_it() {
        let text = r##"#![enable(implicit_some, unwrap_newtypes)]
// a comment with ( and [
Scenario( /* nested /* ( ] */ still a comment ) */
    title: r#"a raw ")( string"#,
    note: "escaped \" quote ) and ( parens",
    c: ')',
    gains: { "kp": 1.0, ki: -0.5e-3, 3: inf, (1, 2): NaN },
    list: [1_000, 0x1F, +2, ],
    opt: Some([A(), B()]),
    last: true,
)"##;
        let tree = SpanTree::parse(text);
        assert_eq!(tree.locate(&[]), Some(find(text, "Scenario", 0)));
        assert_eq!(tree.locate(&[Field("title")]), Some(find(text, "r#\"", 0)));
        assert_eq!(
            tree.locate(&[Field("note")]),
            Some(find(text, "\"escaped", 0))
        );
        assert_eq!(tree.locate(&[Field("c")]), Some(find(text, "')'", 0)));
        // Maps are skipped whole.
        assert_eq!(tree.locate(&[Field("gains")]), Some(find(text, "{", 0)));
        assert_eq!(tree.locate(&[Field("gains"), Field("kp")]), None);
        assert_eq!(
            tree.locate(&[Field("list"), Index(1)]),
            Some(find(text, "0x1F", 0))
        );
        assert_eq!(
            tree.locate(&[Field("list"), Index(2)]),
            Some(find(text, "+2", 0))
        );
        assert_eq!(tree.locate(&[Field("list"), Index(3)]), None);
        assert_eq!(
            tree.locate(&[Field("opt"), Index(1)]),
            Some(find(text, "B()", 0))
        );
        assert_eq!(
            tree.locate(&[Field("opt"), Index(0)]),
            Some(find(text, "[A()", 0))
        );
        assert_eq!(tree.locate(&[Field("last")]), Some(find(text, "true", 0)));
    }

    #[test]
    fn see_through_rules() {
        let text = "Outer(Some(Serial([A, B, C])), Wrap(Inner(gain: 2.0)))";
        let tree = SpanTree::parse(text);
        // `Outer` has two items: no see-through at the top.
        assert_eq!(tree.locate(&[Index(2)]), None);
        // Through two wrappers (`Some`, `Serial`) to the list.
        assert_eq!(tree.locate(&[Index(0), Index(2)]), Some(find(text, "C", 0)));
        assert_eq!(
            tree.locate(&[Index(0), Index(0)]),
            Some(find(text, "Serial", 0))
        );
        assert_eq!(
            tree.locate(&[Index(1), Field("gain")]),
            Some(find(text, "2.0", 0))
        );
        // A wrapper around a non-list does not see through for indices.
        assert_eq!(tree.locate(&[Index(1), Index(1)]), None);
    }

    #[test]
    fn path_display() {
        let path = phase0(&[Field("on"), Index(0), Index(1)]);
        assert_eq!(path_to_string(&path), "root.phases[0].on[0][1]");
        assert_eq!(path_to_string(&[Index(2), Field("x")]), "[2].x");
        assert_eq!(path_to_string(&[]), "");
    }

    #[test]
    fn garbage_does_not_panic() {
        let deep_open = "(".repeat(100_000);
        let deep_mixed = "[{(".repeat(30_000);
        let closers = ")]}".repeat(1000);
        let inputs: [&str; 16] = [
            "",
            ")",
            "]]]",
            "Foo(a: , : b, ::, ,,)",
            "Foo(a: [1, 2)",
            "{ : 1, 2 :, }",
            "\"unterminated",
            "/* unterminated",
            "r###\"x",
            "#![",
            "#",
            "Foo(a: 1) trailing ) garbage (",
            "é ü 日本 ( ) \u{0} \\",
            &deep_open,
            &deep_mixed,
            &closers,
        ];
        for text in inputs {
            let tree = SpanTree::parse(text);
            let _ = tree.locate(&[Field("a"), Index(0), Index(1)]);
            let _ = tree.locate_prefix(&[Index(0), Index(0), Index(0)]);
        }
        // Mismatched brackets: a closer matching an enclosing container
        // ends the inner one; one matching nothing is skipped.
        let tree = SpanTree::parse("Foo(a: [1, 2), b: 3)");
        assert_eq!(
            tree.locate(&[Field("a"), Index(1)]),
            Some(Location::new(1, 12))
        );
        assert_eq!(tree.locate(&[Field("b")]), None);
        let tree = SpanTree::parse("Foo(a: (1, 2]), b: 3)");
        assert_eq!(tree.locate(&[Field("b")]), Some(Location::new(1, 20)));
    }

    #[test]
    fn deep_nesting_is_cut_off() {
        let depth = MAX_DEPTH + 10;
        let text = format!("{}1{}", "[".repeat(depth), "]".repeat(depth));
        let tree = SpanTree::parse(&text);
        let path = vec![Index(0); depth];
        assert_eq!(
            tree.locate(&path[..MAX_DEPTH - 1]),
            Some(Location::new(1, MAX_DEPTH))
        );
        assert_eq!(tree.locate(&path), None);
        assert_eq!(tree.locate_prefix(&path), Location::new(1, MAX_DEPTH + 1));
    }
}
