//! Close-match suggestions for misspelt names in scenario files.

/// Levenshtein distance between two strings, by characters.
fn distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let above = row[j + 1];
            row[j + 1] = (diagonal + usize::from(ca != *cb))
                .min(row[j] + 1)
                .min(above + 1);
            diagonal = above;
        }
    }
    row[b.len()]
}

/// The candidates close to `name` (case-insensitive equality, a prefix, or an edit distance of
/// at most a third of the name's length, at least one), best first.
pub fn close_matches<'a>(name: &str, candidates: &[&'a str]) -> Vec<&'a str> {
    let lower = name.to_lowercase();
    let limit = (name.chars().count() / 3).max(1);
    let mut scored: Vec<(usize, &str)> = candidates
        .iter()
        .filter_map(|&c| {
            let cl = c.to_lowercase();
            let d = distance(&lower, &cl);
            (cl == lower || d <= limit || (lower.len() >= 2 && cl.starts_with(&lower)))
                .then_some((d, c))
        })
        .collect();
    scored.sort();
    scored.into_iter().map(|(_, c)| c).collect()
}

/// "; did you mean `k`? (known: m, k, x0)", for error messages.
pub fn suggestion(name: &str, candidates: &[String], what: &str) -> String {
    let refs: Vec<&str> = candidates.iter().map(String::as_str).collect();
    let close = close_matches(name, &refs);
    let mut text = String::new();
    if !close.is_empty() {
        let quoted: Vec<String> = close.iter().map(|c| format!("`{c}`")).collect();
        text.push_str(&format!("; did you mean {}?", quoted.join(" or ")));
    }
    if candidates.is_empty() {
        text.push_str(&format!(" (there are no {what})"));
    } else if candidates.len() <= 24 {
        text.push_str(&format!(" ({what}: {})", candidates.join(", ")));
    } else {
        text.push_str(&format!(" ({} {what})", candidates.len()));
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_typos() {
        assert_eq!(distance("kitten", "sitting"), 3);
        assert_eq!(close_matches("kk", &["m", "k", "x0", "v0"]), vec!["k"]);
        assert_eq!(close_matches("X", &["x", "v"]), vec!["x", "v"]);
        assert!(close_matches("zzz", &["m", "k"]).is_empty());
    }
}
