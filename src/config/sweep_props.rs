//! Property tests of the sweep file: random axes (any count, values and labels),
//! members and damaged text give a sweep or an error naming the file, never a panic
//! nor a grid too large to list.

use super::SweepFile;
use proptest::prelude::*;

const FILE: &str = "<proptest sweep>";

fn axis() -> impl Strategy<Value = String> {
    (
        "[a-z]{0,3}",
        prop_oneof![
            Just("key = \"sliding.pressure\"".to_string()),
            Just("keys = [\"a\", \"b\"]".to_string()),
            Just("keys = []".to_string()),
            Just(String::new()),
        ],
        prop::collection::vec(
            prop_oneof![
                Just("0.01".to_string()),
                Just("[1, 2]".to_string()),
                Just("\"x/y\"".to_string()),
                Just("1e300".to_string()),
                any::<i32>().prop_map(|i| i.to_string()),
            ],
            0..12,
        ),
        prop::option::of(prop::collection::vec("[a-z.+/ ]{0,3}", 0..4)),
    )
        .prop_map(|(name, key, values, labels)| {
            let mut s = format!(
                "[[axis]]\nname = \"{name}\"\n{key}\nvalues = [{}]\n",
                values.join(", ")
            );
            if let Some(l) = labels {
                let l: Vec<String> = l.iter().map(|x| format!("\"{x}\"")).collect();
                s.push_str(&format!("labels = [{}]\n", l.join(", ")));
            }
            s
        })
}

fn sweep_text() -> impl Strategy<Value = String> {
    (
        prop::collection::vec(axis(), 0..40),
        prop::collection::vec("[a-z]{0,2}", 0..4),
    )
        .prop_map(|(axes, members)| {
            let mut s = String::from("version = 1\nname = \"p\"\n");
            for a in axes {
                s.push_str(&a);
            }
            for m in members {
                s.push_str(&format!("[[member]]\nname = \"{m}\"\n"));
            }
            s
        })
}

fn check(text: &str) -> Result<(), TestCaseError> {
    match SweepFile::parse(text, FILE) {
        Ok(s) => {
            let members = s.members(FILE);
            prop_assert!(members.is_ok(), "parsed but lists no members: {members:?}");
        }
        Err(e) => prop_assert!(e.to_string().contains(FILE), "{e}"),
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, ..ProptestConfig::default() })]

    #[test]
    fn random_sweeps(text in sweep_text()) {
        check(&text)?;
    }

    #[test]
    fn damaged_sweeps(text in sweep_text(), at in any::<prop::sample::Index>(), cut in 0usize..40) {
        let i = at.index(text.len() + 1);
        let end = (i + cut).min(text.len());
        // Sweep texts here are ASCII: any byte index is a char boundary.
        let damaged = format!("{}{}", &text[..i], &text[end..]);
        check(&damaged)?;
    }
}

#[test]
fn a_grid_too_large_to_list_is_refused() {
    let mut text = String::from("version = 1\nname = \"big\"\n");
    for a in 0..70 {
        text.push_str(&format!(
            "[[axis]]\nname = \"a{a}\"\nkey = \"seed\"\nvalues = [1, 2]\n"
        ));
    }
    let e = SweepFile::parse(&text, FILE).unwrap_err().to_string();
    assert!(e.contains(FILE) && e.contains("members"), "{e}");
}
