//! The README and the pages of `docs/` link to each other and to files of
//! the repository: every relative link names a file that exists, and every
//! `#anchor` names a heading of its page (GitHub's anchors: the heading in
//! lower case, punctuation dropped, spaces as hyphens). Links to the web
//! are not followed.

use std::path::{Path, PathBuf};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// The README and every Markdown page of `docs/`.
fn pages() -> Vec<PathBuf> {
    let mut pages = vec![Path::new(ROOT).join("README.md")];
    let mut docs: Vec<PathBuf> = std::fs::read_dir(Path::new(ROOT).join("docs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    docs.sort();
    pages.extend(docs);
    pages
}

/// The text outside fenced code blocks and inline code spans, line by line
/// (line numbers from 1).
fn prose(text: &str) -> Vec<(usize, String)> {
    let mut fenced = false;
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
            continue;
        }
        if fenced {
            continue;
        }
        // Drop `code spans`: every other piece between backticks.
        let plain: String = line.split('`').step_by(2).collect::<Vec<_>>().join(" ");
        out.push((i + 1, plain));
    }
    out
}

/// GitHub's anchor of a heading's text.
fn slug(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter(|c| c.is_alphanumeric() || *c == ' ' || *c == '-' || *c == '_')
        .map(|c| if c == ' ' { '-' } else { c })
        .collect()
}

/// The anchors of a page's headings (a repeated one gets `-1`, `-2`, …).
fn anchors(text: &str) -> Vec<String> {
    let (mut seen, mut bases): (Vec<String>, Vec<String>) = (Vec::new(), Vec::new());
    let mut fenced = false;
    for line in text.lines() {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
        }
        if fenced || !line.starts_with('#') {
            continue;
        }
        let base = slug(line.trim_start_matches('#'));
        let n = bases.iter().filter(|b| **b == base).count();
        seen.push(if n == 0 { base.clone() } else { format!("{base}-{n}") });
        bases.push(base);
    }
    seen
}

/// The targets of the `[text](target)` links of a line.
fn links(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = line;
    while let Some(i) = rest.find("](") {
        let after = &rest[i + 2..];
        match after.find(')') {
            Some(j) => {
                out.push(after[..j].trim().to_string());
                rest = &after[j..];
            }
            None => break,
        }
    }
    out
}

#[test]
fn every_relative_link_and_anchor_resolves() {
    let mut problems = Vec::new();
    let mut checked = 0;
    for page in pages() {
        let text = std::fs::read_to_string(&page).unwrap();
        let name = page.strip_prefix(ROOT).unwrap().display().to_string();
        for (n, line) in prose(&text) {
            for target in links(&line) {
                if target.contains("://") || target.starts_with("mailto:") {
                    continue;
                }
                checked += 1;
                let (file, anchor) = target.split_once('#').unwrap_or((&target, ""));
                let path = if file.is_empty() { page.clone() } else { page.parent().unwrap().join(file) };
                if !path.exists() {
                    problems.push(format!("{name}:{n}: `{target}`: no file {}", path.display()));
                    continue;
                }
                if !anchor.is_empty() {
                    let target_text = std::fs::read_to_string(&path).unwrap_or_default();
                    if !anchors(&target_text).iter().any(|a| a == anchor) {
                        problems.push(format!("{name}:{n}: `{target}`: no heading with the anchor #{anchor}"));
                    }
                }
            }
        }
    }
    assert!(problems.is_empty(), "broken links:\n{}", problems.join("\n"));
    // The README alone links to every page of docs/ and to its sections.
    assert!(checked > 40, "only {checked} relative links found");
}

#[test]
fn anchors_are_githubs() {
    assert_eq!(slug(" Any robot in your build.rs"), "any-robot-in-your-buildrs");
    assert_eq!(slug(" C and C++"), "c-and-c");
    assert_eq!(slug(" The paper's experiments"), "the-papers-experiments");
    assert_eq!(slug(" `kanegen summary`"), "kanegen-summary");
    assert_eq!(slug(" What moved the speed, 2026-12-16"), "what-moved-the-speed-2026-12-16");
    assert_eq!(anchors("# A\n## B\n```\n# not a heading\n```\n## B\n"), ["a", "b", "b-1"]);
    assert_eq!(links("see [a](x.md#y) and ![b](docs/p.png)."), ["x.md#y", "docs/p.png"]);
}
