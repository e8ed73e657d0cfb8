//! "Did you mean ...?" suggestions for misspelt names.

/// How many suggestions [`nearest`] returns at most.
const MAX_SUGGESTIONS: usize = 3;

/// Up to this many candidates, [`did_you_mean`] lists them all when none is
/// near the name that was found.
const MAX_LISTED: usize = 12;

/// The longest name, in characters, [`nearest`] compares: the edit distance takes time
/// proportional to the product of the two lengths, and two stored-value names of 135,000
/// characters each (found by the fuzzer) took 200 s to compare. No name deft knows is
/// that long, nor is a misspelling of one.
const MAX_COMPARED_LEN: usize = 256;

/// The candidates closest to `found`, best first.
///
/// A candidate is close when its edit distance to `found` ([`strsim::osa_distance`]: Damerau–Levenshtein,
/// optimal-string-alignment variant: insertions, deletions, substitutions and
/// swaps of two adjacent characters each cost 1), compared case-insensitively,
/// is at most `max(2, len / 3)` where `len` is the number of characters of
/// `found`. Results are sorted by distance, then by name, without duplicates,
/// and there are at most 3 of them. Names longer than 256 characters are never near.
pub fn nearest<'a>(found: &str, candidates: &[&'a str]) -> Vec<&'a str> {
    if found.chars().count() > MAX_COMPARED_LEN {
        return Vec::new();
    }
    let found = found.to_lowercase();
    let found_len = found.chars().count();
    let threshold = (found_len / 3).max(2);
    let mut near: Vec<(usize, &'a str)> = candidates
        .iter()
        .filter_map(|&candidate| {
            let lower = candidate.to_lowercase();
            // The distance is at least the difference in length: skip the
            // quadratic distance for names that cannot be near.
            if lower.chars().count().abs_diff(found_len) > threshold {
                return None;
            }
            let distance = strsim::osa_distance(&found, &lower);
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

#[cfg(test)]
mod tests {
    use super::*;

    fn dist(a: &str, b: &str) -> usize {
        strsim::osa_distance(a, b)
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
    fn names_too_long_to_be_misspellings_are_not_compared() {
        let long = "x".repeat(MAX_COMPARED_LEN + 1);
        let other = format!("{long}y");
        assert!(nearest(&long, &[&other]).is_empty());
        // At the limit they still are.
        let at_limit = "x".repeat(MAX_COMPARED_LEN);
        assert_eq!(nearest(&at_limit, &[&long]), [long.as_str()]);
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
