//! The model description of a large packaging (64 or 256 cilia), predicted from the checked-in
//! one of the row of 8 (`modelDescription/<Id>Row8.xml`, reviewed and blessed): every
//! per-cilium line of cilium 1 repeated for each cilium with its value references, indices,
//! names, descriptions and `ModelStructure` dependencies shifted by whole cilium blocks, the
//! start values the lattice gives, and the variables after the cilia shifted behind the last
//! one. Shared by `fmu/filament/tests` and `fmu/rft/tests` (`#[path]`); the large packagings'
//! descriptions are too large to check in (27 and 41 MB for 256 cilia), so their tests compare
//! the generated text with this prediction, line by line.

/// The value of attribute `key` in `line`, and where it starts and ends.
fn attribute(line: &str, key: &str) -> Option<(usize, usize)> {
    let pattern = format!(" {key}=\"");
    let start = line.find(&pattern)? + pattern.len();
    let end = start + line[start..].find('"')?;
    Some((start, end))
}

fn replace_attribute(line: &str, key: &str, value: &str) -> String {
    let (s, e) = attribute(line, key).unwrap_or_else(|| panic!("no {key} in {line}"));
    format!("{}{value}{}", &line[..s], &line[e..])
}

fn number(line: &str, key: &str) -> usize {
    let (s, e) = attribute(line, key).unwrap_or_else(|| panic!("no {key} in {line}"));
    line[s..e].parse().unwrap()
}

/// `i` of a name `cilium[i].rest` and `rest`.
fn cilium_of(name: &str) -> Option<(usize, &str)> {
    let (i, rest) = name.strip_prefix("cilium[")?.split_once("].")?;
    Some((i.parse().ok()?, rest))
}

/// What the prediction needs to know of the large packaging.
pub struct Target<'a> {
    /// Number of cilia.
    pub count: usize,
    /// Text replacements of the header (model identifier, the count in the description).
    pub header: &'a [(&'a str, &'a str)],
    /// The start value of variable `cilium[i + 1].rest` for `(i, rest)` where it differs
    /// from cilium 1's of the row of 8 (the lattice), or `None`.
    pub start: &'a dyn Fn(usize, &str) -> Option<f64>,
}

/// The description `target` should have, from the row-of-8 text `row8`. The `guid` attribute
/// is replaced by `*` (it is a hash of the rest), in `row8` as in the result; compare with
/// [`masked`].
pub fn predict(row8: &str, target: &Target) -> String {
    let lines: Vec<&str> = row8.lines().collect();
    // cilia and block size (value references per cilium) of the row of 8
    let names: Vec<(usize, &str)> = lines
        .iter()
        .filter(|l| l.trim_start().starts_with("<ScalarVariable"))
        .map(|l| {
            let (s, e) = attribute(l, "name").unwrap();
            (number(l, "valueReference"), &l[s..e])
        })
        .collect();
    let from = names
        .iter()
        .filter_map(|(_, n)| cilium_of(n).map(|(i, _)| i))
        .max()
        .expect("a packaging with cilia");
    let block = names
        .iter()
        .find(|(_, n)| n.starts_with("cilium[2]."))
        .map(|(vr, _)| *vr)
        .expect("at least two cilia");
    let shift = (target.count - from) * block;
    // 1-based variable index -> (cilium 0-based or None for a global, offset in the block)
    let locate = |index: usize| {
        let vr = index - 1;
        if vr < from * block {
            (Some(vr / block), vr % block)
        } else {
            (None, vr - from * block)
        }
    };
    // the dependencies of an output, for cilium `k` (per-cilium output) or for a global one
    let dependencies = |deps: &str, k: Option<usize>| -> String {
        let mut out: Vec<usize> = Vec::new();
        let indices: Vec<usize> = deps
            .split_whitespace()
            .map(|d| d.parse().unwrap())
            .collect();
        let mut per_offset: std::collections::BTreeMap<usize, usize> = Default::default();
        for &d in &indices {
            match (locate(d), k) {
                ((Some(0), offset), Some(k)) => out.push(k * block + offset + 1),
                ((Some(c), _), Some(_)) => panic!("cilium 1 depends on cilium {}", c + 1),
                ((Some(_), offset), None) => *per_offset.entry(offset).or_default() += 1,
                ((None, _), _) => out.push(d + shift),
            }
        }
        // a global output depending on an offset of every cilium depends on it in all of them
        for (offset, n) in per_offset {
            assert_eq!(
                n, from,
                "a global output depends on offset {offset} of some cilia only"
            );
            out.extend((0..target.count).map(|k| k * block + offset + 1));
        }
        out.sort_unstable();
        out.iter()
            .map(usize::to_string)
            .collect::<Vec<_>>()
            .join(" ")
    };
    let cilium_line = |line: &str, k: usize| -> String {
        let (s, e) = attribute(line, "name").unwrap();
        let (_, rest) = cilium_of(&line[s..e]).unwrap();
        let mut l = replace_attribute(line, "name", &format!("cilium[{}].{rest}", k + 1));
        l = replace_attribute(
            &l,
            "valueReference",
            &(number(line, "valueReference") + k * block).to_string(),
        );
        let (ds, de) = attribute(&l, "description").unwrap();
        let description = l[ds..de]
            .strip_suffix(" of cilium 1")
            .unwrap_or_else(|| panic!("description of {rest} ends with the cilium"))
            .to_owned();
        l = replace_attribute(
            &l,
            "description",
            &format!("{description} of cilium {}", k + 1),
        );
        if let Some(x) = (target.start)(k, rest) {
            l = replace_attribute(&l, "start", &format!("{x:?}"));
        }
        l
    };
    let mut out: Vec<String> = Vec::with_capacity(lines.len() / from * target.count);
    let mut i = 0;
    while i < lines.len() {
        let line = lines[i];
        let trimmed = line.trim_start();
        if let Some(comment) = trimmed.strip_prefix("<!-- index ") {
            // a variable: the comment and its line
            let var = lines[i + 1];
            let (s, e) = attribute(var, "name").unwrap();
            let index: usize = comment.trim_end_matches(" -->").parse().unwrap();
            // cilium 1 stands for every cilium: its lines are emitted below, once the row of
            // 8 reaches its first global variable, for each cilium in order
            if cilium_of(&var[s..e]).is_none() {
                out.push(format!("    <!-- index {} -->", index + shift));
                let vr = number(var, "valueReference") + shift;
                out.push(replace_attribute(var, "valueReference", &vr.to_string()));
            }
            // after the last variable of the last cilium of the row of 8: all cilia
            let next_is_global = lines.get(i + 3).is_none_or(|n| {
                attribute(n, "name").is_none_or(|(s, e)| cilium_of(&n[s..e]).is_none())
            });
            if cilium_of(&var[s..e]).is_some_and(|(c, _)| c == from) && next_is_global {
                let first: Vec<usize> = (0..lines.len())
                    .filter(|&j| {
                        lines[j].trim_start().starts_with("<ScalarVariable")
                            && attribute(lines[j], "name")
                                .is_some_and(|(s, e)| lines[j][s..e].starts_with("cilium[1]."))
                    })
                    .collect();
                for k in 0..target.count {
                    for &j in &first {
                        let idx = number(lines[j], "valueReference") + 1 + k * block;
                        out.push(format!("    <!-- index {idx} -->"));
                        out.push(cilium_line(lines[j], k));
                    }
                }
            }
            i += 2;
            continue;
        }
        if trimmed.starts_with("<Unknown ") {
            let index = number(line, "index");
            let deps = attribute(line, "dependencies").map(|(s, e)| &line[s..e]);
            let emit = |k: Option<usize>, new_index: usize| {
                let mut l = replace_attribute(line, "index", &new_index.to_string());
                if let Some(d) = deps {
                    l = replace_attribute(&l, "dependencies", &dependencies(d, k));
                }
                l
            };
            // cilium 1's unknowns stand for every cilium's: emitted below when the section
            // reaches its first global unknown or ends
            if locate(index).0.is_none() {
                out.push(emit(None, index + shift));
            }
            let section_ends = lines.get(i + 1).is_none_or(|n| {
                !n.trim_start().starts_with("<Unknown ") || locate(number(n, "index")).0.is_none()
            });
            if locate(index).0.is_some() && section_ends {
                // the cilium unknowns of this section, in order
                let mut start = i;
                while start > 0 && lines[start - 1].trim_start().starts_with("<Unknown ") {
                    start -= 1;
                }
                let first: Vec<&str> = lines[start..=i]
                    .iter()
                    .copied()
                    .filter(|l| locate(number(l, "index")).0 == Some(0))
                    .collect();
                for k in 0..target.count {
                    for l in &first {
                        let offset = locate(number(l, "index")).1;
                        let deps = attribute(l, "dependencies").map(|(s, e)| &l[s..e]);
                        let mut new =
                            replace_attribute(l, "index", &(k * block + offset + 1).to_string());
                        if let Some(d) = deps {
                            new =
                                replace_attribute(&new, "dependencies", &dependencies(d, Some(k)));
                        }
                        out.push(new);
                    }
                }
            }
            i += 1;
            continue;
        }
        let mut l = line.to_owned();
        if l.contains(" guid=\"") {
            l = replace_attribute(&l, "guid", "*");
        }
        if !trimmed.starts_with("<ScalarVariable") {
            for (a, b) in target.header {
                l = l.replace(a, b);
            }
        }
        out.push(l);
        i += 1;
    }
    let mut text = out.join("\n");
    text.push('\n');
    text
}

/// `xml` with its `guid` attribute replaced by `*`.
pub fn masked(xml: &str) -> String {
    let (s, e) = attribute(xml, "guid").expect("a guid");
    format!("{}*{}", &xml[..s], &xml[e..])
}

/// Asserts that `generated` is `predicted`, naming the first line that differs.
pub fn assert_same(what: &str, generated: &str, predicted: &str) {
    let generated = masked(generated);
    if let Some((n, (g, p))) = generated
        .lines()
        .zip(predicted.lines())
        .enumerate()
        .find(|(_, (g, p))| g != p)
    {
        panic!(
            "{what}: line {} differs:\n generated: {g}\n predicted: {p}",
            n + 1
        );
    }
    assert_eq!(
        generated.lines().count(),
        predicted.lines().count(),
        "{what}: number of lines"
    );
    assert!(generated == *predicted, "{what}: line endings differ");
}

/// Asserts that the directories the crate's `Cargo.toml` (in `manifest_dir`) lists as `large`
/// are exactly `compared`, in order: every large packaging is one a test compares.
pub fn assert_large_listed(manifest_dir: &std::path::Path, compared: &[&str]) {
    let text = std::fs::read_to_string(manifest_dir.join("Cargo.toml")).unwrap();
    let manifest: toml::Value = toml::from_str(&text).unwrap();
    let large: Vec<&str> = manifest["package"]["metadata"]["fmu"]["large"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| d.as_str().unwrap().trim_start_matches("resources/"))
        .collect();
    assert_eq!(large, compared);
}

/// The coordinate `a` (1-based) of a node position `r[j,a]`, or `None` for other variables.
#[allow(dead_code)] // the fluids' tests use it, the filament's does not
pub fn position_axis(rest: &str) -> Option<usize> {
    let inner = rest.strip_prefix("r[")?.strip_suffix(']')?;
    inner.split_once(',')?.1.parse().ok()
}

/// The start value that a fluid's lattice gives variable `cilium[k + 1].rest`: the base's y
/// and z for every node position `r[j,2]` and `r[j,3]` of the straight start shape, `None`
/// for every other variable.
#[allow(dead_code)] // the fluids' tests use it, the filament's does not
pub fn fluid_start(
    k: usize,
    rest: &str,
    columns: usize,
    spacing: f64,
    column_spacing: f64,
) -> Option<f64> {
    match position_axis(rest) {
        Some(2) => Some((k / columns) as f64 * spacing),
        Some(3) => Some((k % columns) as f64 * column_spacing),
        _ => None,
    }
}
