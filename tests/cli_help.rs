//! `thirdbody --help` and every subcommand's `--help` give a one-line purpose, examples
//! of that subcommand and its defaults; the README's table of commands lists exactly
//! the subcommands the binary has.

mod common;

use common::SUBCOMMANDS;

fn help(args: &[&str]) -> String {
    let out = common::thirdbody()
        .args(args)
        .arg("--help")
        .output()
        .expect("thirdbody starts");
    common::assert_success(&out);
    String::from_utf8(out.stdout).expect("UTF-8 help")
}

#[test]
fn every_subcommand_has_a_purpose_examples_and_defaults() {
    let top = help(&[]);
    for sub in SUBCOMMANDS {
        assert!(
            top.contains(&format!("  {sub} ")),
            "`thirdbody --help` does not list {sub}"
        );
        let text = help(&[sub]);
        let purpose = text.lines().next().unwrap_or("");
        assert!(
            purpose.len() > 20 && !purpose.starts_with("Usage"),
            "{sub}: no one-line purpose: {purpose}"
        );
        let examples = text
            .split("Examples:")
            .nth(1)
            .unwrap_or_else(|| panic!("`thirdbody {sub} --help` has no examples"));
        let lines: Vec<&str> = examples
            .lines()
            .map(str::trim)
            .filter(|l| l.starts_with("thirdbody"))
            .collect();
        assert!(!lines.is_empty(), "{sub}: no example command");
        for l in &lines {
            assert!(
                l.starts_with(&format!("thirdbody {sub}")),
                "{sub}: the example `{l}` is of another command"
            );
        }
        assert!(
            text.contains("default"),
            "`thirdbody {sub} --help` states no default"
        );
    }
    assert!(top.contains("Examples:"));
}

#[test]
fn the_readmes_command_table_lists_exactly_the_subcommands() {
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    let table = readme
        .split("## Commands")
        .nth(1)
        .expect("a Commands section")
        .split("\n## ")
        .next()
        .unwrap();
    let listed: Vec<String> = table
        .lines()
        .filter_map(|l| l.strip_prefix("| `thirdbody "))
        .map(|l| l.split([' ', '`']).next().unwrap().to_string())
        .collect();
    let mut want: Vec<String> = SUBCOMMANDS.iter().map(|s| s.to_string()).collect();
    let mut got = listed.clone();
    want.sort();
    got.sort();
    assert_eq!(
        got, want,
        "README's command table against the binary's subcommands"
    );
}
