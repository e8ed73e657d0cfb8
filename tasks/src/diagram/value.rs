//! A node's form read back as data: the text its derived `Debug` prints, parsed into a
//! [`Value`] tree. Every form declared with `form!` derives `Debug` (and nothing else
//! that shows its fields), so this is the one view of a node's kind and fields that
//! needs no code per node: a node added later is drawn as its form prints.

/// One value as `#[derive(Debug)]` prints it.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// A number (`0.05`, `3`, `1e-5`).
    Number(f64),
    /// A quoted text, unescaped.
    Text(String),
    /// Any other bare token (`true`, `'c'`, `NaN`).
    Word(String),
    /// A list `[a, b]` or tuple `(a, b)`.
    Seq(Vec<Value>, Bracket),
    /// `Name`, `Name(a, b)` or `Name { field: a }`: a unit, tuple or named-field
    /// struct or enum variant.
    Named(String, Body),
}

/// Which brackets a [`Value::Seq`] was printed with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Bracket {
    /// `[...]`: a list.
    Square,
    /// `(...)`: a tuple.
    Round,
}

/// What follows a name.
#[derive(Clone, Debug, PartialEq)]
pub enum Body {
    /// Nothing: a unit struct or variant.
    Unit,
    /// Positional items.
    Items(Vec<Value>),
    /// Named fields in declaration order.
    Fields(Vec<(String, Value)>),
}

/// The value `value`'s `Debug` prints, or `None` if that text is not in the shape
/// derived `Debug` prints.
pub fn of_debug<T: std::fmt::Debug>(value: &T) -> Option<Value> {
    parse(&format!("{value:?}"))
}

/// Parses text in the shape derived `Debug` prints (also what a form's declared
/// default looks like: `0.05`, `None`, `(0.0, 0.0, 1.0)`); `None` if it is not.
pub fn parse(text: &str) -> Option<Value> {
    let mut p = Parser {
        chars: text.chars().collect(),
        pos: 0,
    };
    let v = p.value()?;
    p.skip_space();
    (p.pos == p.chars.len()).then_some(v)
}

struct Parser {
    chars: Vec<char>,
    pos: usize,
}

impl Parser {
    fn peek(&self) -> Option<char> {
        self.chars.get(self.pos).copied()
    }

    fn skip_space(&mut self) {
        while self.peek().is_some_and(char::is_whitespace) {
            self.pos += 1;
        }
    }

    fn eat(&mut self, c: char) -> bool {
        self.skip_space();
        if self.peek() == Some(c) {
            self.pos += 1;
            true
        } else {
            false
        }
    }

    fn value(&mut self) -> Option<Value> {
        self.skip_space();
        match self.peek()? {
            '"' => self.text().map(Value::Text),
            '[' => {
                self.pos += 1;
                self.items(']').map(|v| Value::Seq(v, Bracket::Square))
            }
            '(' => {
                self.pos += 1;
                self.items(')').map(|v| Value::Seq(v, Bracket::Round))
            }
            c if c.is_ascii_digit() || c == '-' || c == '+' => self.number(),
            c if c.is_alphabetic() || c == '_' => self.named(),
            _ => self.word().map(Value::Word),
        }
    }

    /// Items up to `close`, separated by commas (a trailing comma allowed).
    fn items(&mut self, close: char) -> Option<Vec<Value>> {
        let mut items = Vec::new();
        loop {
            if self.eat(close) {
                return Some(items);
            }
            items.push(self.value()?);
            if !self.eat(',') {
                return self.eat(close).then_some(items);
            }
        }
    }

    fn text(&mut self) -> Option<String> {
        self.pos += 1;
        let mut out = String::new();
        loop {
            let c = self.peek()?;
            self.pos += 1;
            match c {
                '"' => return Some(out),
                '\\' => {
                    let e = self.peek()?;
                    self.pos += 1;
                    match e {
                        'n' => out.push('\n'),
                        't' => out.push('\t'),
                        'r' => out.push('\r'),
                        '0' => out.push('\0'),
                        'u' => {
                            // `\u{1f600}`
                            self.eat('{').then_some(())?;
                            let start = self.pos;
                            while self.peek()? != '}' {
                                self.pos += 1;
                            }
                            let hex: String = self.chars[start..self.pos].iter().collect();
                            self.pos += 1;
                            out.push(char::from_u32(u32::from_str_radix(&hex, 16).ok()?)?);
                        }
                        other => out.push(other),
                    }
                }
                c => out.push(c),
            }
        }
    }

    fn word(&mut self) -> Option<String> {
        let start = self.pos;
        while self
            .peek()
            .is_some_and(|c| !c.is_whitespace() && !",()[]{}:".contains(c))
        {
            self.pos += 1;
        }
        (self.pos > start).then(|| self.chars[start..self.pos].iter().collect())
    }

    fn number(&mut self) -> Option<Value> {
        let w = self.word()?;
        Some(match w.parse::<f64>() {
            Ok(x) => Value::Number(x),
            Err(_) => Value::Word(w),
        })
    }

    fn named(&mut self) -> Option<Value> {
        let start = self.pos;
        // Paths such as `Vec::new` (a declared default) are one name.
        while self
            .peek()
            .is_some_and(|c| c.is_alphanumeric() || c == '_' || c == ':')
        {
            self.pos += 1;
        }
        let name: String = self.chars[start..self.pos].iter().collect();
        if matches!(name.as_str(), "inf" | "NaN" | "true" | "false") {
            return Some(Value::Word(name));
        }
        if self.eat('(') {
            return self.items(')').map(|v| Value::Named(name, Body::Items(v)));
        }
        if self.eat('{') {
            let mut fields = Vec::new();
            loop {
                if self.eat('}') {
                    break;
                }
                self.skip_space();
                let field = self.word()?;
                self.eat(':').then_some(())?;
                fields.push((field, self.value()?));
                if !self.eat(',') {
                    self.eat('}').then_some(())?;
                    break;
                }
            }
            return Some(Value::Named(name, Body::Fields(fields)));
        }
        Some(Value::Named(name, Body::Unit))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_what_derived_debug_prints() {
        #[derive(Debug)]
        #[allow(dead_code)]
        enum Kind {
            A,
            B(f64, String),
        }
        #[derive(Debug)]
        #[allow(dead_code)]
        struct Form {
            target: (f64, f64),
            kinds: Vec<Kind>,
            name: Option<String>,
        }
        let form = Form {
            target: (-0.008, 1e-7),
            kinds: vec![Kind::A, Kind::B(2.0, "say \"hi\"\n".into())],
            name: None,
        };
        let v = of_debug(&form).unwrap();
        let Value::Named(name, Body::Fields(fields)) = v else {
            panic!("not a struct: {v:?}")
        };
        assert_eq!(name, "Form");
        assert_eq!(
            fields[0].1,
            Value::Seq(
                vec![Value::Number(-0.008), Value::Number(1e-7)],
                Bracket::Round
            )
        );
        assert_eq!(
            fields[1].1,
            Value::Seq(
                vec![
                    Value::Named("A".into(), Body::Unit),
                    Value::Named(
                        "B".into(),
                        Body::Items(vec![Value::Number(2.0), Value::Text("say \"hi\"\n".into())])
                    ),
                ],
                Bracket::Square
            )
        );
        assert_eq!(fields[2].1, Value::Named("None".into(), Body::Unit));
        assert_eq!(
            parse("Vec::new()"),
            Some(Value::Named("Vec::new".into(), Body::Items(vec![])))
        );
        assert_eq!(parse("(a"), None);
    }
}
