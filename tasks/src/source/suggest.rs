//! "Did you mean ...?" suggestions for misspelt names.

/// How many suggestions [`nearest`] returns at most.
const MAX_SUGGESTIONS: usize = 3;

/// Up to this many candidates, [`did_you_mean`] lists them all when none is
/// near the name that was found.
const MAX_LISTED: usize = 12;

/// The candidates closest to `found`, best first.
///
/// A candidate is close when its edit distance to `found` (Damerau–Levenshtein,
/// optimal-string-alignment variant: insertions, deletions, substitutions and
/// swaps of two adjacent characters each cost 1), compared case-insensitively,
/// is at most `max(2, len / 3)` where `len` is the number of characters of
/// `found`. Results are sorted by distance, then by name, without duplicates,
/// and there are at most 3 of them.
pub fn nearest<'a>(found: &str, candidates: &[&'a str]) -> Vec<&'a str> {
    let found: Vec<char> = found.chars().flat_map(char::to_lowercase).collect();
    let threshold = (found.len() / 3).max(2);
    let mut near: Vec<(usize, &'a str)> = candidates
        .iter()
        .filter_map(|&candidate| {
            let lower: Vec<char> = candidate.chars().flat_map(char::to_lowercase).collect();
            // The distance is at least the difference in length.
            if lower.len().abs_diff(found.len()) > threshold {
                return None;
            }
            let distance = edit_distance(&found, &lower);
            (distance <= threshold).then_some((distance, candidate))
        })
        .collect();
    near.sort_unstable();
    near.dedup_by_key(|&mut (_, name)| name);
    near.into_iter()
        .take(MAX_SUGGESTIONS)
        .map(|(_, name)| name)
        .collect()
}

/// A help text for a name that was not one of `candidates`.
///
/// * `did you mean `A`?`, `did you mean `A` or `B`?` or
///   `did you mean `A`, `B` or `C`?` for the [`nearest`] candidates;
/// * otherwise, when there are at most 12 candidates, `expected `A`` or
///   `expected one of `A`, `B`, `C`` listing them all in the given order;
/// * otherwise `None`.
pub fn did_you_mean(found: &str, candidates: &[&str]) -> Option<String> {
    let near = nearest(found, candidates);
    if !near.is_empty() {
        return Some(format!("did you mean {}?", join_or(&near)));
    }
    match candidates {
        [] => None,
        [only] => Some(format!("expected `{only}`")),
        _ if candidates.len() <= MAX_LISTED => {
            let list: Vec<String> = candidates.iter().map(|c| format!("`{c}`")).collect();
            Some(format!("expected one of {}", list.join(", ")))
        }
        _ => None,
    }
}

/// `` `A` ``, `` `A` or `B` ``, `` `A`, `B` or `C` ``.
fn join_or(names: &[&str]) -> String {
    let quoted: Vec<String> = names.iter().map(|n| format!("`{n}`")).collect();
    match quoted.split_last() {
        None => String::new(),
        Some((last, [])) => last.clone(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
    }
}

/// Optimal-string-alignment distance between `a` and `b`.
fn edit_distance(a: &[char], b: &[char]) -> usize {
    // Three rolling rows: two rows back (for swaps), previous, current.
    let mut before: Vec<usize> = vec![0; b.len() + 1];
    let mut previous: Vec<usize> = (0..=b.len()).collect();
    let mut current: Vec<usize> = vec![0; b.len() + 1];
    for i in 1..=a.len() {
        current[0] = i;
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut best = (previous[j] + 1)
                .min(current[j - 1] + 1)
                .min(previous[j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                best = best.min(before[j - 2] + 1);
            }
            current[j] = best;
        }
        std::mem::swap(&mut before, &mut previous);
        std::mem::swap(&mut previous, &mut current);
    }
    previous[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dist(a: &str, b: &str) -> usize {
        let a: Vec<char> = a.chars().collect();
        let b: Vec<char> = b.chars().collect();
        edit_distance(&a, &b)
    }

    #[test]
    fn distance_counts_swaps_as_one_edit() {
        assert_eq!(dist("", ""), 0);
        assert_eq!(dist("abc", ""), 3);
        assert_eq!(dist("", "abc"), 3);
        assert_eq!(dist("kitten", "sitting"), 3);
        assert_eq!(dist("MakeContcat", "MakeContact"), 1);
        assert_eq!(dist("ab", "ba"), 1);
        assert_eq!(dist("sped", "speed"), 1);
    }

    #[test]
    fn nearest_is_case_insensitive_and_sorted() {
        let nodes = ["MakeContact", "MoveTo", "CloseGrip", "OpenGrip", "Serial"];
        assert_eq!(nearest("MakeContcat", &nodes), ["MakeContact"]);
        assert_eq!(nearest("makecontact", &nodes), ["MakeContact"]);
        assert_eq!(nearest("moveto", &nodes), ["MoveTo"]);
        assert_eq!(nearest("CpenGrip", &nodes), ["OpenGrip"]);
        // Ties are broken by name.
        assert_eq!(nearest("MoveT", &["MoveX", "MoveTo"]), ["MoveTo", "MoveX"]);
        assert!(nearest("Frobnicate", &nodes).is_empty());
    }

    #[test]
    fn threshold_grows_with_length() {
        // 3 letters: threshold 2.
        assert_eq!(nearest("abc", &["xyc", "xyz"]), ["xyc"]);
        // 12 letters: threshold 4.
        assert_eq!(nearest("abcdefghijkl", &["abcdefghWXYZ"]), ["abcdefghWXYZ"]);
        assert!(nearest("abcdefghijkl", &["abcdefgVWXYZ"]).is_empty());
    }

    #[test]
    fn at_most_three_without_duplicates() {
        let c = ["ab", "ac", "ad", "ae", "ab"];
        assert_eq!(nearest("a", &c), ["ab", "ac", "ad"]);
    }

    #[test]
    fn did_you_mean_wording() {
        let fields = ["speed", "limit", "target"];
        assert_eq!(
            did_you_mean("sped", &fields).as_deref(),
            Some("did you mean `speed`?")
        );
        assert_eq!(
            did_you_mean("Grip", &["OpenGrip", "CloseGrip", "Gripper"]).as_deref(),
            Some("expected one of `OpenGrip`, `CloseGrip`, `Gripper`")
        );
        assert_eq!(
            did_you_mean("MoveT", &["MoveX", "MoveTo"]).as_deref(),
            Some("did you mean `MoveTo` or `MoveX`?")
        );
        assert_eq!(
            did_you_mean("a", &["ab", "ac", "ad"]).as_deref(),
            Some("did you mean `ab`, `ac` or `ad`?")
        );
        assert_eq!(
            did_you_mean("zzzzzz", &fields).as_deref(),
            Some("expected one of `speed`, `limit`, `target`")
        );
        assert_eq!(
            did_you_mean("zzzzzz", &["speed"]).as_deref(),
            Some("expected `speed`")
        );
        assert_eq!(did_you_mean("zzzzzz", &[]), None);
        let many: Vec<String> = (0..13).map(|i| format!("name{i}")).collect();
        let many: Vec<&str> = many.iter().map(String::as_str).collect();
        assert_eq!(did_you_mean("zzzzzzzzz", &many), None);
        assert_eq!(
            did_you_mean("name12", &many).as_deref(),
            Some("did you mean `name12`, `name1` or `name10`?")
        );
    }
}
