//! Every `§n` cited in the crate's sources names a heading `## §n` of
//! `docs/math.md`, the specification the code is written against (and no
//! source cites a specification kept outside the repository).

use std::collections::BTreeSet;
use std::fs;
use std::path::Path;

fn sources(dir: &Path, out: &mut Vec<(String, String)>) {
    for entry in fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            sources(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push((
                path.display().to_string(),
                fs::read_to_string(&path).unwrap(),
            ));
        }
    }
}

/// The numbers n of every "§n" (also "§n, §m" and "§§n–m" are not used).
fn cited(text: &str) -> BTreeSet<u32> {
    let mut set = BTreeSet::new();
    for (i, _) in text.match_indices('§') {
        let digits: String = text[i + '§'.len_utf8()..]
            .chars()
            .take_while(|c| c.is_ascii_digit())
            .collect();
        if let Ok(n) = digits.parse() {
            set.insert(n);
        }
    }
    set
}

#[test]
fn every_cited_section_is_a_heading_of_docs_math() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let spec = fs::read_to_string(root.join("docs/math.md")).unwrap();
    let headings: BTreeSet<u32> = spec
        .lines()
        .filter_map(|l| l.strip_prefix("## §"))
        .filter_map(|l| l.split_whitespace().next()?.parse().ok())
        .collect();
    assert!(headings.len() >= 18, "{headings:?}");
    let mut files = Vec::new();
    sources(&root.join("src"), &mut files);
    assert!(files.len() > 20);
    let mut missing = Vec::new();
    for (path, text) in &files {
        assert!(
            !text.contains("MATH.md"),
            "{path} cites MATH.md, which is not in the repository"
        );
        for n in cited(text) {
            if !headings.contains(&n) {
                missing.push(format!("{path}: §{n}"));
            }
        }
    }
    assert!(missing.is_empty(), "unresolved: {missing:?}");
}

/// Every path a section's "*Code:*" line names exists, so that the step
/// from a § to its code cannot go stale.
#[test]
fn every_code_path_of_docs_math_exists() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let spec = fs::read_to_string(root.join("docs/math.md")).unwrap();
    let mut checked = 0;
    for line in spec.lines().filter(|l| l.starts_with("*Code:*")) {
        for (i, part) in line.split('`').enumerate() {
            // Odd pieces are inside backticks; paths have a slash.
            if i % 2 == 1 && part.contains('/') {
                assert!(root.join(part).exists(), "{part} (in: {line})");
                checked += 1;
            }
        }
    }
    assert!(checked >= 25, "{checked} paths checked");
}
