//! Line/column positions inside a source text.

use std::fmt;

/// A position in a source text: 1-based line and 1-based column.
///
/// The column counts `char`s (Unicode scalar values), not bytes, so that a
/// caret printed under the line lines up for non-ASCII text too. This is the
/// same convention ron uses in its [`ron::error::Position`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Location {
    /// 1-based line number.
    pub line: usize,
    /// 1-based column, counted in `char`s from the start of the line.
    pub col: usize,
}

impl Location {
    /// The very start of a text: line 1, column 1.
    pub const START: Location = Location { line: 1, col: 1 };

    /// Creates a location from a 1-based line and a 1-based column.
    pub const fn new(line: usize, col: usize) -> Location {
        Location { line, col }
    }

    /// The location of the byte at `byte_offset` in `text`.
    ///
    /// Offsets past the end are clamped to the end of the text, and offsets
    /// inside a multi-byte character are moved back to the start of that
    /// character, so this never panics.
    pub fn from_offset(text: &str, byte_offset: usize) -> Location {
        let mut offset = byte_offset.min(text.len());
        while !text.is_char_boundary(offset) {
            offset -= 1;
        }
        let before = &text[..offset];
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        Location {
            line: 1 + before.bytes().filter(|&b| b == b'\n').count(),
            col: 1 + before[line_start..].chars().count(),
        }
    }

    /// The byte offset of this location in `text`: the inverse of
    /// [`Location::from_offset`].
    ///
    /// A line past the end gives `text.len()`; a column past the end of its
    /// line gives the offset of that line's end (its `\n`, or the end of the
    /// text). Line or column 0 are treated as 1.
    pub fn to_offset(self, text: &str) -> usize {
        let mut line_start = 0;
        for _ in 1..self.line.max(1) {
            match text[line_start..].find('\n') {
                Some(i) => line_start += i + 1,
                None => return text.len(),
            }
        }
        let line_end = text[line_start..]
            .find('\n')
            .map_or(text.len(), |i| line_start + i);
        text[line_start..line_end]
            .char_indices()
            .nth(self.col.max(1) - 1)
            .map_or(line_end, |(i, _)| line_start + i)
    }
}

impl Default for Location {
    fn default() -> Self {
        Location::START
    }
}

impl fmt::Display for Location {
    /// Formats as `line:col`, as in `12:17`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}", self.line, self.col)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn offsets_map_to_one_based_lines_and_char_columns() {
        let text = "ab\ncdé f\n\nx";
        assert_eq!(Location::from_offset(text, 0), Location::new(1, 1));
        assert_eq!(Location::from_offset(text, 2), Location::new(1, 3));
        assert_eq!(Location::from_offset(text, 3), Location::new(2, 1));
        // `é` is two bytes: the space after it is column 4, byte offset 7.
        assert_eq!(Location::from_offset(text, 7), Location::new(2, 4));
        assert_eq!(Location::from_offset(text, 10), Location::new(3, 1));
        assert_eq!(Location::from_offset(text, 11), Location::new(4, 1));
    }

    #[test]
    fn out_of_range_and_mid_char_offsets_are_clamped() {
        let text = "aé";
        // Offset 2 is inside `é`: moved back to its start.
        assert_eq!(Location::from_offset(text, 2), Location::new(1, 2));
        assert_eq!(Location::from_offset(text, 999), Location::new(1, 3));
        assert_eq!(Location::from_offset("", 5), Location::START);
    }

    #[test]
    fn to_offset_inverts_from_offset() {
        let text = "ab\ncdé f\n\nx";
        for offset in [0, 1, 2, 3, 4, 5, 7, 8, 9, 10, 11] {
            let loc = Location::from_offset(text, offset);
            assert_eq!(loc.to_offset(text), offset, "{loc}");
        }
        assert_eq!(Location::new(9, 1).to_offset(text), text.len());
        assert_eq!(Location::new(1, 99).to_offset(text), 2);
    }

    #[test]
    fn displays_as_line_colon_col() {
        assert_eq!(Location::new(12, 17).to_string(), "12:17");
    }
}
