//! The project speaks of itself by dates, commits and versions: no numbered work
//! periods (the word for such a period followed by a number, singular or plural, in any
//! case) anywhere in README.md, docs/, src/ or tests/.

use std::path::{Path, PathBuf};

/// The word the pattern is about, assembled so that this file does not match itself.
fn word() -> String {
    ["ses", "sion"].concat()
}

/// Whether `line` holds the word (or its plural) as a whole word followed by one space
/// and a digit: the pattern `(?i)\bWORDs? [0-9]+`.
fn names_a_work_period(line: &str, word: &str) -> bool {
    let lower = line.to_lowercase();
    let bytes = lower.as_bytes();
    let mut from = 0;
    while let Some(at) = lower[from..].find(word) {
        let start = from + at;
        let before_ok = start == 0 || !is_word_byte(bytes[start - 1]);
        let mut end = start + word.len();
        if end < bytes.len() && bytes[end] == b's' {
            end += 1;
        }
        let after_ok =
            end + 1 < bytes.len() && bytes[end] == b' ' && bytes[end + 1].is_ascii_digit();
        if before_ok && after_ok {
            return true;
        }
        from = start + word.len();
    }
    false
}

fn is_word_byte(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_'
}

/// Every file under `dir` (recursively) that reads as UTF-8 text.
fn text_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let entries = std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    for entry in entries {
        let path = entry.expect("directory entry").path();
        if path.is_dir() {
            text_files(&path, out);
        } else {
            out.push(path);
        }
    }
}

#[test]
fn the_pattern_matches_what_it_should_and_nothing_else() {
    let w = word();
    let cap = format!("{}{}", w[..1].to_uppercase(), &w[1..]);
    assert!(names_a_work_period(&format!("measured in {w} 12"), &w));
    assert!(names_a_work_period(&format!("**{cap} 19 (LAMMPS)**"), &w));
    assert!(names_a_work_period(&format!("the engine of {w}s 9–11"), &w));
    assert!(!names_a_work_period(
        &format!("a live {w} with the panel"),
        &w
    ));
    assert!(!names_a_work_period(&format!("live_{w} 3"), &w));
    assert!(!names_a_work_period(&format!("{w}_driver 2"), &w));
    assert!(!names_a_work_period(&format!("the {w}'s 2 threads"), &w));
}

#[test]
fn no_numbered_work_periods_in_readme_docs_src_or_tests() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = vec![root.join("README.md"), root.join("CHANGELOG.md")];
    for dir in ["docs", "src", "tests"] {
        text_files(&root.join(dir), &mut files);
    }
    let w = word();
    let mut hits = Vec::new();
    let mut read = 0;
    for file in &files {
        let Ok(text) = std::fs::read_to_string(file) else {
            continue; // binary files: pictures, fonts
        };
        read += 1;
        for (n, line) in text.lines().enumerate() {
            if names_a_work_period(line, &w) {
                hits.push(format!("{}:{}: {}", file.display(), n + 1, line.trim()));
            }
        }
    }
    assert!(read > 100, "only {read} text files read: wrong root?");
    assert!(
        hits.is_empty(),
        "numbered work periods (name the date and commit instead):\n{}",
        hits.join("\n")
    );
}
