//! A structure-aware generator of deft files, driven by the documentation data that
//! `deft list` prints: each item's name, its fields and the syntax of each field's
//! value (`number or None`, `[node, ...]`, `Finger(i)`, `Stiffness(...)`). The syntax
//! strings are read as a small grammar (alternatives `a | b`, options `x or None`,
//! lists, tuples, quoted text, named items and the category words `node`, `event`,
//! `plant`, `metric`, ...), so every kind the registry lists is generated, and a kind
//! added to it is generated too without an edit here.

use std::collections::HashMap;
use std::sync::OnceLock;

use deft_framework::form::ItemDoc;
use rand::RngExt;
use rand_chacha::ChaCha8Rng;

use super::values::{number, pick, string, whole};
use super::{Case, Kind};
use crate::docs;
use crate::registry::{EventKindName, EventSpec, NodeSpec, PlantChoice};

/// Below this depth lists are generated empty and nodes are leaves, so that a generated
/// tree stays small (deep nesting is generated on purpose, by [`deep_task`]).
pub const MAX_DEPTH: usize = 6;

/// What the generator knows: every documented item by name, and the items each
/// category word of a syntax string stands for.
pub struct Catalogue {
    /// Items by the name files write (several where names are shared: `Thesis`, `Box`).
    pub by_name: HashMap<&'static str, Vec<ItemDoc>>,
    /// Items by category word (`node`, `event`, `plant`, `contact signal`, ...).
    pub categories: HashMap<&'static str, Vec<ItemDoc>>,
    /// Items that name no node anywhere in their syntax: the leaves of a tree.
    pub leaf_nodes: Vec<ItemDoc>,
}

fn mentions_node(item: &ItemDoc) -> bool {
    let node = |s: &str| s.contains("node") || s.contains("highest") || s.contains("resort");
    item.syntax.is_some_and(node) || item.fields.iter().any(|f| node(&(f.syntax)()))
}

/// Positional items whose syntax is a single word (`Centroid`, `Rms`).
fn words(items: &[ItemDoc]) -> Vec<ItemDoc> {
    items
        .iter()
        .filter(|i| i.syntax == Some(i.name))
        .copied()
        .collect()
}

impl Catalogue {
    fn build() -> Catalogue {
        let mut by_name: HashMap<&'static str, Vec<ItemDoc>> = HashMap::new();
        let all = docs::sections()
            .into_iter()
            .flat_map(|s| s.items)
            .chain(PlantChoice::parts());
        for item in all {
            by_name.entry(item.name).or_default().push(item);
        }
        let kinds: Vec<ItemDoc> = EventKindName::NAMES
            .iter()
            .map(|n| ItemDoc::positional(n, n, ""))
            .collect();
        let nodes = NodeSpec::docs();
        let metric_words = words(&docs::metric_words());
        let mut categories: HashMap<&'static str, Vec<ItemDoc>> = HashMap::new();
        for word in ["node", "highest", "lowest", "first choice", "last resort"] {
            categories.insert(word, nodes.clone());
        }
        categories.insert("event", EventSpec::docs());
        categories.insert("plant", PlantChoice::docs());
        categories.insert("contact signal", docs::contact_signals());
        categories.insert("expectation", docs::expectations());
        categories.insert("metric", docs::metrics());
        categories.insert("band", docs::bands());
        categories.insert("signal", docs::channels());
        categories.insert("event kind", kinds);
        categories.insert("method", metric_words.clone());
        categories.insert("statistic", metric_words.clone());
        categories.insert("loop quantity", metric_words);
        categories.insert("fixture", PlantChoice::parts());
        categories.insert("object", PlantChoice::parts());
        categories.insert("channel", crate::spec::ChannelSpec::docs());
        categories.insert("node expectation", crate::spec::NodeExpectation::docs());
        categories.insert("fault", deft_framework::fault::FaultSpec::docs());
        let leaf_nodes = nodes
            .iter()
            .filter(|i| !mentions_node(i))
            .copied()
            .collect();
        Catalogue {
            by_name,
            categories,
            leaf_nodes,
        }
    }

    /// The catalogue, built once from [`docs::sections`] and the registry.
    pub fn get() -> &'static Catalogue {
        static CATALOGUE: OnceLock<Catalogue> = OnceLock::new();
        CATALOGUE.get_or_init(Catalogue::build)
    }
}

/// Splits `s` at each `sep` outside brackets and quotes.
fn split_top<'a>(s: &'a str, sep: &str) -> Vec<&'a str> {
    let (mut depth, mut quoted, mut start, mut parts) = (0i32, false, 0, Vec::new());
    let bytes = s.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'"' => quoted = !quoted,
            b'(' | b'[' if !quoted => depth += 1,
            b')' | b']' if !quoted => depth -= 1,
            _ if !quoted && depth == 0 && s[i..].starts_with(sep) => {
                parts.push(&s[start..i]);
                i += sep.len();
                start = i;
                continue;
            }
            _ => {}
        }
        i += 1;
    }
    parts.push(&s[start..]);
    parts
}

/// A generator of values from syntax strings.
pub struct Generator<'r> {
    rng: &'r mut ChaCha8Rng,
    catalogue: &'static Catalogue,
}

impl<'r> Generator<'r> {
    /// A generator drawing from `rng`.
    pub fn new(rng: &'r mut ChaCha8Rng) -> Self {
        Generator {
            rng,
            catalogue: Catalogue::get(),
        }
    }

    /// A value written as `syntax` says, `depth` levels down a file.
    pub fn value(&mut self, syntax: &str, depth: usize) -> String {
        let s = syntax.trim();
        for sep in [" | ", " or "] {
            let alternatives = split_top(s, sep);
            if alternatives.len() > 1 {
                let chosen = *pick(self.rng, &alternatives);
                return self.value(chosen, depth);
            }
        }
        if let Some(inner) = s.strip_prefix('[').and_then(|r| r.strip_suffix(']')) {
            let element = split_top(inner, ", ")[0];
            let n = if depth >= MAX_DEPTH {
                0
            } else {
                self.rng.random_range(0..4usize)
            };
            let items: Vec<String> = (0..n).map(|_| self.value(element, depth + 1)).collect();
            return format!("[{}]", items.join(", "));
        }
        if let Some(inner) = s.strip_prefix('(').and_then(|r| r.strip_suffix(')')) {
            return format!("({})", self.arguments(inner, depth));
        }
        if s.starts_with('"') {
            return string(self.rng);
        }
        if s.starts_with(|c: char| c.is_ascii_digit() || c == '-') {
            return number(self.rng);
        }
        if s.starts_with(|c: char| c.is_ascii_uppercase()) {
            let name_len = s
                .find(|c: char| !(c.is_alphanumeric() || c == '_'))
                .unwrap_or(s.len());
            let (name, rest) = s.split_at(name_len);
            return match rest.trim() {
                "" => name.to_owned(),
                "(...)" => match self.catalogue.by_name.get(name) {
                    Some(items) => {
                        let item = *pick(self.rng, items);
                        self.fields(&item, depth)
                    }
                    None => format!("{name}()"),
                },
                args => match args.strip_prefix('(').and_then(|r| r.strip_suffix(')')) {
                    Some(inner) => format!("{name}({})", self.arguments(inner, depth)),
                    None => name.to_owned(),
                },
            };
        }
        self.word(s, depth)
    }

    /// Comma-separated arguments, positional (`metric, metric`) or named
    /// (`channel: signal, settle: 0.0`).
    fn arguments(&mut self, inner: &str, depth: usize) -> String {
        let parts: Vec<String> = split_top(inner, ", ")
            .into_iter()
            .filter(|p| p.trim() != "...")
            .map(|p| match split_top(p, ": ").as_slice() {
                [key, value] => format!("{key}: {}", self.value(value, depth + 1)),
                _ => self.value(p, depth + 1),
            })
            .collect();
        parts.join(", ")
    }

    /// A category word (`node`, `number`, `text`, ...).
    fn word(&mut self, word: &str, depth: usize) -> String {
        match word {
            "number" | "seconds" | "newtons" | "metres" | "newton_metres" | "min" | "max" | "x"
            | "y" | "z" | "t" | "corner_hz" => return number(self.rng),
            "whole number" | "i" => return whole(self.rng),
            "true" | "false" => return word.to_owned(),
            "text" | "target" => {
                return if self.rng.random_bool(0.3) {
                    (*pick(self.rng, &["Succeed", "Fail"])).to_owned()
                } else {
                    string(self.rng)
                };
            }
            _ => {}
        }
        let catalogue = self.catalogue;
        let node_word = matches!(
            word,
            "node" | "highest" | "lowest" | "first choice" | "last resort"
        );
        let items = match catalogue.categories.get(word) {
            Some(_) if node_word && depth >= MAX_DEPTH => &catalogue.leaf_nodes,
            Some(items) => items,
            // A word the grammar does not know: any value at all.
            None => return self.anything(depth),
        };
        let item = *pick(self.rng, items);
        self.item(&item, depth)
    }

    /// Any value of any shape.
    fn anything(&mut self, depth: usize) -> String {
        match self.rng.random_range(0..4u32) {
            0 => number(self.rng),
            1 => string(self.rng),
            2 => "()".to_owned(),
            _ => self.word("node", depth + 1),
        }
    }

    /// An item as it is written: from its syntax, or as `Name(field: value, ...)`.
    pub fn item(&mut self, item: &ItemDoc, depth: usize) -> String {
        match item.syntax {
            Some(syntax) => self.value(syntax, depth),
            None => self.fields(item, depth),
        }
    }

    /// `Name(field: value, ...)`: a field with a default is left out half the time, a
    /// required one rarely; now and then a field is unknown or given twice.
    fn fields(&mut self, item: &ItemDoc, depth: usize) -> String {
        if item.fields.is_empty() && item.syntax.is_none() && self.rng.random_bool(0.5) {
            return item.name.to_owned();
        }
        let mut parts = Vec::new();
        for field in item.fields {
            let keep = if field.default.is_some() { 0.5 } else { 0.97 };
            if self.rng.random_bool(keep) {
                let value = self.value(&(field.syntax)(), depth + 1);
                parts.push(format!("{}: {value}", field.name));
                if self.rng.random_bool(0.005) {
                    parts.push(parts.last().cloned().unwrap_or_default());
                }
            }
        }
        if self.rng.random_bool(0.01) {
            parts.push(format!("zzz_unknown: {}", number(self.rng)));
        }
        format!("{}({})", item.name, parts.join(", "))
    }
}

/// A task whose root nests `depth` combinators (`Serial([Serial([...])])`).
pub fn deep_task(depth: usize) -> String {
    format!(
        "Task(name: \"deep\", root: {}Release(){})",
        "Serial([".repeat(depth),
        "])".repeat(depth)
    )
}

/// A generated file: a scenario half the time, else a task, node test or analysis file.
pub fn file(rng: &mut ChaCha8Rng) -> Case {
    let kind = match rng.random_range(0..10u32) {
        0..5 => Kind::Scenario,
        5..8 => Kind::Task,
        8 => Kind::NodeTest,
        _ => Kind::Analysis,
    };
    let text = if kind == Kind::Task && rng.random_bool(0.02) {
        deep_task(*pick(rng, &[10, 100, 127, 128, 129, 1000, 20_000]))
    } else {
        let top = match kind {
            Kind::Task => "Task(...)",
            Kind::Scenario => "Scenario(...)",
            Kind::NodeTest => "NodeTest(...)",
            Kind::Analysis => "Analysis(...)",
        };
        Generator::new(rng).value(top, 0)
    };
    Case {
        kind,
        dir: "cross_plant".to_owned(),
        bytes: text.into_bytes(),
        origin: format!("generated {kind:?}"),
    }
}
