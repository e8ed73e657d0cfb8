//! A tolerant tokenizer for RON text, shared by [`super::span_tree`] and
//! [`super::ron_error`].
//!
//! It never fails and never panics: anything it does not understand becomes
//! an [`TokenKind::Other`] token of one character, and unterminated strings or
//! comments simply run to the end of the text.

use super::location::Location;

/// The three kinds of brackets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Bracket {
    /// `(` `)`
    Paren,
    /// `[` `]`
    Square,
    /// `{` `}`
    Curly,
}

/// What a token is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum TokenKind {
    /// An identifier, including raw identifiers `r#name`, `true`, `inf`, ...
    Ident,
    /// A string `"..."` or raw string `r#"..."#`.
    Str,
    /// A number or a character literal.
    Literal,
    /// An opening bracket.
    Open(Bracket),
    /// A closing bracket.
    Close(Bracket),
    /// `,`
    Comma,
    /// `:`
    Colon,
    /// Any other character (`#`, `!`, stray punctuation, ...).
    Other,
}

/// One token: its kind, its byte range and where it starts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct Token {
    pub kind: TokenKind,
    pub start: usize,
    pub end: usize,
    pub loc: Location,
}

impl Token {
    /// The text of the token.
    pub fn text<'t>(&self, text: &'t str) -> &'t str {
        text.get(self.start..self.end).unwrap_or("")
    }
}

/// Splits `text` into tokens, skipping whitespace and comments.
pub(super) fn tokenize(text: &str) -> Vec<Token> {
    let mut lexer = Lexer {
        text,
        pos: 0,
        loc: Location::START,
    };
    let mut tokens = Vec::new();
    while let Some(token) = lexer.next_token() {
        tokens.push(token);
    }
    tokens
}

/// The start of the value closed by the closing bracket at byte
/// `close_offset`: the identifier just before the matching opening bracket
/// (`MakeContact` in `MakeContact(...)`) or else the opening bracket itself.
/// `None` if there is no closing bracket at that offset.
pub(super) fn start_of_closed_value(tokens: &[Token], close_offset: usize) -> Option<Location> {
    let mut open: Vec<usize> = Vec::new();
    for (i, token) in tokens.iter().enumerate() {
        if token.start > close_offset {
            return None;
        }
        match token.kind {
            TokenKind::Open(_) => open.push(i),
            TokenKind::Close(_) if token.start == close_offset => {
                let opener = open.pop()?;
                let named = opener
                    .checked_sub(1)
                    .map(|p| &tokens[p])
                    .filter(|t| t.kind == TokenKind::Ident);
                return Some(named.unwrap_or(&tokens[opener]).loc);
            }
            TokenKind::Close(_) => {
                open.pop();
            }
            _ => {}
        }
    }
    None
}

struct Lexer<'t> {
    text: &'t str,
    pos: usize,
    loc: Location,
}

impl Lexer<'_> {
    fn peek(&self) -> Option<char> {
        self.text[self.pos..].chars().next()
    }

    fn peek_nth(&self, n: usize) -> Option<char> {
        self.text[self.pos..].chars().nth(n)
    }

    fn bump(&mut self) -> Option<char> {
        let c = self.peek()?;
        self.pos += c.len_utf8();
        if c == '\n' {
            self.loc.line += 1;
            self.loc.col = 1;
        } else {
            self.loc.col += 1;
        }
        Some(c)
    }

    fn bump_while(&mut self, mut keep: impl FnMut(char) -> bool) {
        while self.peek().is_some_and(&mut keep) {
            self.bump();
        }
    }

    /// Skips whitespace and comments.
    fn skip_trivia(&mut self) {
        loop {
            match (self.peek(), self.peek_nth(1)) {
                (Some(c), _) if c.is_whitespace() => {
                    self.bump();
                }
                (Some('/'), Some('/')) => self.bump_while(|c| c != '\n'),
                (Some('/'), Some('*')) => {
                    self.bump();
                    self.bump();
                    let mut depth = 1usize;
                    while depth > 0 {
                        match (self.bump(), self.peek()) {
                            (None, _) => return,
                            (Some('/'), Some('*')) => {
                                self.bump();
                                depth += 1;
                            }
                            (Some('*'), Some('/')) => {
                                self.bump();
                                depth -= 1;
                            }
                            _ => {}
                        }
                    }
                }
                _ => return,
            }
        }
    }

    fn next_token(&mut self) -> Option<Token> {
        self.skip_trivia();
        let start = self.pos;
        let loc = self.loc;
        let c = self.peek()?;
        let kind = match c {
            '(' | '[' | '{' | ')' | ']' | '}' | ',' | ':' => {
                self.bump();
                match c {
                    '(' => TokenKind::Open(Bracket::Paren),
                    '[' => TokenKind::Open(Bracket::Square),
                    '{' => TokenKind::Open(Bracket::Curly),
                    ')' => TokenKind::Close(Bracket::Paren),
                    ']' => TokenKind::Close(Bracket::Square),
                    '}' => TokenKind::Close(Bracket::Curly),
                    ',' => TokenKind::Comma,
                    _ => TokenKind::Colon,
                }
            }
            '"' => {
                self.quoted('"');
                TokenKind::Str
            }
            '\'' => {
                self.quoted('\'');
                TokenKind::Literal
            }
            'r' if self.raw_string_hashes().is_some() => {
                self.raw_string();
                TokenKind::Str
            }
            'r' if self.peek_nth(1) == Some('#')
                && self.peek_nth(2).is_some_and(is_raw_ident_char) =>
            {
                self.bump();
                self.bump();
                self.bump_while(is_raw_ident_char);
                TokenKind::Ident
            }
            c if c.is_alphabetic() || c == '_' => {
                self.bump_while(|c| c.is_alphanumeric() || c == '_');
                TokenKind::Ident
            }
            c if self.is_number_start(c) => {
                self.number();
                TokenKind::Literal
            }
            _ => {
                self.bump();
                TokenKind::Other
            }
        };
        Some(Token {
            kind,
            start,
            end: self.pos,
            loc,
        })
    }

    /// A string or char literal delimited by `quote`, with `\` escapes.
    fn quoted(&mut self, quote: char) {
        self.bump();
        while let Some(c) = self.bump() {
            if c == '\\' {
                self.bump();
            } else if c == quote {
                return;
            }
        }
    }

    /// If a raw string `r#*"` starts here, its number of `#`.
    fn raw_string_hashes(&self) -> Option<usize> {
        let mut chars = self.text[self.pos..].chars();
        if chars.next() != Some('r') {
            return None;
        }
        let mut hashes = 0;
        loop {
            match chars.next() {
                Some('#') => hashes += 1,
                Some('"') => return Some(hashes),
                _ => return None,
            }
        }
    }

    /// A raw string `r#"..."#` starting at the `r`.
    fn raw_string(&mut self) {
        let hashes = self.raw_string_hashes().unwrap_or(0);
        for _ in 0..hashes + 2 {
            self.bump();
        }
        let terminator = format!("\"{}", "#".repeat(hashes));
        match self.text[self.pos..].find(&terminator) {
            Some(i) => {
                let end = self.pos + i + terminator.len();
                while self.pos < end {
                    self.bump();
                }
            }
            None => while self.bump().is_some() {},
        }
    }

    fn is_number_start(&self, c: char) -> bool {
        let next = self.peek_nth(1);
        c.is_ascii_digit()
            || (matches!(c, '+' | '-')
                && next.is_some_and(|n| n.is_ascii_digit() || n == '.' || n.is_alphabetic()))
            || (c == '.' && next.is_some_and(|n| n.is_ascii_digit()))
    }

    /// A number: `1`, `-0.5`, `1e-3`, `1_000`, `0x1F`, `-inf`, `+NaN`, ...
    fn number(&mut self) {
        if matches!(self.peek(), Some('+' | '-')) {
            self.bump();
        }
        let rest = &self.text[self.pos..];
        let hex = rest.starts_with("0x") || rest.starts_with("0X");
        let mut previous = ' ';
        while let Some(c) = self.peek() {
            let exponent_sign = matches!(c, '+' | '-') && matches!(previous, 'e' | 'E') && !hex;
            if c.is_alphanumeric() || c == '_' || c == '.' || exponent_sign {
                previous = c;
                self.bump();
            } else {
                break;
            }
        }
    }
}

/// Characters allowed in a raw identifier `r#...` (as in ron).
fn is_raw_ident_char(c: char) -> bool {
    c.is_alphanumeric() || matches!(c, '_' | '.' | '+' | '-')
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kinds_and_texts(text: &str) -> Vec<(TokenKind, &str)> {
        tokenize(text)
            .into_iter()
            .map(|t| (t.kind, t.text(text)))
            .collect()
    }

    #[test]
    fn tokens_of_a_small_document() {
        use TokenKind::*;
        let text = "#![enable(implicit_some)]\n// hi\nFoo(a: -1.5e-3, /* x /* y */ ) */ b: [r#\"q)\"#, 'c', \"z\"], c: {0x1F: r#type})";
        assert_eq!(
            kinds_and_texts(text),
            [
                (Other, "#"),
                (Other, "!"),
                (Open(Bracket::Square), "["),
                (Ident, "enable"),
                (Open(Bracket::Paren), "("),
                (Ident, "implicit_some"),
                (Close(Bracket::Paren), ")"),
                (Close(Bracket::Square), "]"),
                (Ident, "Foo"),
                (Open(Bracket::Paren), "("),
                (Ident, "a"),
                (Colon, ":"),
                (Literal, "-1.5e-3"),
                (Comma, ","),
                (Ident, "b"),
                (Colon, ":"),
                (Open(Bracket::Square), "["),
                (Str, "r#\"q)\"#"),
                (Comma, ","),
                (Literal, "'c'"),
                (Comma, ","),
                (Str, "\"z\""),
                (Close(Bracket::Square), "]"),
                (Comma, ","),
                (Ident, "c"),
                (Colon, ":"),
                (Open(Bracket::Curly), "{"),
                (Literal, "0x1F"),
                (Colon, ":"),
                (Ident, "r#type"),
                (Close(Bracket::Curly), "}"),
                (Close(Bracket::Paren), ")"),
            ]
        );
    }

    #[test]
    fn numbers() {
        for n in [
            "1", "-0.5", "1e-3", "1E+3", "1_000", "0x1F", "0b101", "-inf", "+NaN", ".5", "1.0f32",
        ] {
            assert_eq!(kinds_and_texts(n), [(TokenKind::Literal, n)], "{n}");
        }
        // A hex digit `E` followed by `-` is not an exponent.
        assert_eq!(
            kinds_and_texts("0x1E-3"),
            [(TokenKind::Literal, "0x1E"), (TokenKind::Literal, "-3")]
        );
        assert_eq!(kinds_and_texts("inf"), [(TokenKind::Ident, "inf")]);
    }

    #[test]
    fn locations_count_lines_and_chars() {
        let text = "é(\n  /* c */ \"s\"\n)";
        let locs: Vec<Location> = tokenize(text).iter().map(|t| t.loc).collect();
        assert_eq!(
            locs,
            [
                Location::new(1, 1),
                Location::new(1, 2),
                Location::new(2, 11),
                Location::new(3, 1)
            ]
        );
    }

    #[test]
    fn unterminated_things_do_not_panic() {
        for text in [
            "\"abc", "r#\"abc", "/* /* */", "'", "\\", "r#", "-", "é", "\"\\",
        ] {
            let _ = tokenize(text);
        }
    }

    #[test]
    fn finds_the_start_of_a_closed_value() {
        let text = "A(b: C(d: 1), e: (1, 2))";
        let tokens = tokenize(text);
        let close_c = text.find(')').unwrap();
        assert_eq!(
            start_of_closed_value(&tokens, close_c),
            Some(Location::new(1, 6))
        );
        let close_tuple = text.len() - 2;
        assert_eq!(
            start_of_closed_value(&tokens, close_tuple),
            Some(Location::new(1, 18))
        );
        assert_eq!(
            start_of_closed_value(&tokens, text.len() - 1),
            Some(Location::new(1, 1))
        );
        assert_eq!(start_of_closed_value(&tokens, 1), None);
    }
}
