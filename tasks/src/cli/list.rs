//! `deft list`.

use super::Exit;
use crate::docs::ItemDoc;
use crate::registry::sections;

fn print_item(item: &ItemDoc) {
    let syntax = item
        .syntax
        .map_or_else(|| format!("{}(...)", item.name), str::to_owned);
    println!("  {syntax}");
    for line in item.doc.lines().map(str::trim).filter(|l| !l.is_empty()) {
        println!("      {line}");
    }
    for f in item.fields {
        let default = f
            .default
            .map_or("required".to_owned(), |d| format!("default {d}"));
        println!("      {}: {}  [{default}]", f.name, f.ty);
        println!("          {}", f.doc.trim());
    }
    println!();
}

/// Prints every item of the formats with its fields and docs.
pub fn list() -> Exit {
    for section in sections() {
        println!("{}", section.title);
        println!("  {}", section.intro);
        println!();
        for item in &section.items {
            print_item(item);
        }
    }
    Exit::Ok
}
