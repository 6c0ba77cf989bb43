//! "Did you mean": the closest known name to a mistyped one, by edit distance, for the
//! errors of scenario files and command-line flags.

/// Levenshtein distance between `a` and `b` (insertions, deletions and substitutions of
/// characters), computed in one row; names are short.
pub fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let substitute = diagonal + usize::from(ca != *cb);
            diagonal = row[j + 1];
            row[j + 1] = substitute.min(row[j] + 1).min(row[j + 1] + 1);
        }
    }
    row[b.len()]
}

/// The candidate closest to `name`, if it is close enough to be a typo: at most a third
/// of the name's length in edits (at least 1, at most 4). A tie goes to the first.
pub fn closest<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let budget = (name.chars().count() / 3).clamp(1, 4);
    candidates
        .into_iter()
        .map(|c| (edit_distance(name, c), c))
        .filter(|(d, _)| *d <= budget)
        .min_by_key(|(d, _)| *d)
        .map(|(_, c)| c)
}

/// `" (did you mean `x`?)"` when a candidate is close to `name`, else empty: to append to
/// an "unknown name" message.
pub fn did_you_mean<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> String {
    closest(name, candidates).map_or(String::new(), |c| format!(" (did you mean `{c}`?)"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distances_are_levenshteins() {
        assert_eq!(edit_distance("", ""), 0);
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(edit_distance("string.M_a", "string.M_b"), 1);
        assert_eq!(edit_distance("hookload", "hookloda"), 2);
        assert_eq!(edit_distance("abc", ""), 3);
    }

    #[test]
    fn a_typo_finds_its_name_and_nonsense_finds_none() {
        let names = ["hookload", "topdrive.speed", "string.M_a", "string.M_b"];
        assert_eq!(closest("hookloda", names), Some("hookload"));
        assert_eq!(closest("topdrive_speed", names), Some("topdrive.speed"));
        assert_eq!(closest("string.M_x", names), Some("string.M_a"));
        assert_eq!(closest("velocity", names), None);
    }
}
