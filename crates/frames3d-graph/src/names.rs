//! The known names closest to a misspelt one, for the "did you mean" of an error.

/// Up to three of `known` within a small edit distance of `name` (a third of its length, at
/// least two; a name that contains it or is contained in it, ignoring case, also counts), the
/// closest first, ties by name.
pub(crate) fn closest<'a>(name: &str, known: impl Iterator<Item = &'a str>) -> Vec<String> {
    let limit = (name.chars().count() / 3).max(2);
    let lower = name.to_lowercase();
    let mut found: Vec<(usize, &str)> = known
        .filter_map(|k| {
            let d = edit_distance(name, k);
            let k_lower = k.to_lowercase();
            let contains = !lower.is_empty() && (k_lower.contains(&lower) || lower.contains(&k_lower));
            (d <= limit || contains).then_some((d, k))
        })
        .collect();
    found.sort_unstable();
    found.into_iter().take(3).map(|(_, k)| k.to_owned()).collect()
}

/// The edit distance between two strings in characters, a swap of neighbours counting as one
/// edit (the optimal string alignment distance: "wrold" is one edit from "world").
fn edit_distance(a: &str, b: &str) -> usize {
    let (a, b): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
    // Three rows of the table: i − 2, i − 1, i.
    let mut before: Vec<usize> = vec![0; b.len() + 1];
    let mut previous: Vec<usize> = (0..=b.len()).collect();
    let mut row = vec![0; b.len() + 1];
    for i in 1..=a.len() {
        row[0] = i;
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut d = (previous[j - 1] + cost).min(previous[j] + 1).min(row[j - 1] + 1);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                d = d.min(before[j - 2] + 1);
            }
            row[j] = d;
        }
        core::mem::swap(&mut before, &mut previous);
        core::mem::swap(&mut previous, &mut row);
    }
    previous[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distances() {
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(edit_distance("", "abc"), 3);
        assert_eq!(edit_distance("wrold", "world"), 1);
        assert_eq!(edit_distance("ab", "ba"), 1);
        assert_eq!(edit_distance("same", "same"), 0);
    }

    #[test]
    fn closest_first_and_at_most_three() {
        let known = ["world", "word", "base_link", "camera", "camera_optical", "wor1d"];
        assert_eq!(closest("wrold", known.into_iter()), ["world", "wor1d", "word"]);
        assert_eq!(closest("wrld", known.into_iter()), ["world", "wor1d", "word"]);
        assert_eq!(closest("Camera", known.into_iter()), ["camera", "camera_optical"]);
        assert!(closest("zzzzzzzz", known.into_iter()).is_empty());
    }
}
