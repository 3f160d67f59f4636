//! The fuzz targets' two sizes, written once: every crate's `tests/fuzz.rs` declares its
//! proptest targets through [`fuzz_targets!`](crate::fuzz_targets), which makes each one a
//! short test (run by `cargo test`) and a long one in `mod long` (ignored; run with
//! `cargo test --test fuzz -- --ignored`). The caller needs `proptest` as a dev-dependency
//! and `use proptest::prelude::*;`.

/// Declares proptest targets twice: `short` cases each at the top level and `long` cases
/// each, ignored, in `mod long`.
///
/// ```ignore
/// skillopt_testkit::fuzz_targets! {
///     short = 512, long = 20_000;
///     fn parses_anything(text in ".*") { check(&text)?; }
/// }
/// ```
#[macro_export]
macro_rules! fuzz_targets {
    (short = $short:expr, long = $long:expr; $($body:tt)*) => {
        $crate::fuzz_targets!(@short $short, $($body)*);

        mod long {
            use super::*;
            $crate::fuzz_targets!(@long $long, $($body)*);
        }
    };
    (@short $cases:expr, $(fn $name:ident($($args:tt)*) $block:block)*) => {
        ::proptest::proptest! {
            #![proptest_config(::proptest::prelude::ProptestConfig {
                cases: $cases,
                ..::proptest::prelude::ProptestConfig::default()
            })]
            $(
                #[test]
                fn $name($($args)*) $block
            )*
        }
    };
    (@long $cases:expr, $(fn $name:ident($($args:tt)*) $block:block)*) => {
        ::proptest::proptest! {
            #![proptest_config(::proptest::prelude::ProptestConfig {
                cases: $cases,
                ..::proptest::prelude::ProptestConfig::default()
            })]
            $(
                #[test]
                #[ignore = "long fuzz run: cargo test --test fuzz -- --ignored"]
                fn $name($($args)*) $block
            )*
        }
    };
}

use proptest::prelude::*;

/// One edit of a seed text, as the mutation fuzz targets apply it: insert token `k` at byte
/// `p`, delete `n` bytes at `p`, or duplicate the `n` bytes at `p` in place. Positions are
/// taken modulo the text's length and moved down to a character boundary, so every edit
/// applies to any text.
#[derive(Debug, Clone)]
pub enum Edit {
    /// Insert the token with this index at the position.
    Insert(usize, usize),
    /// Delete this many bytes from the position.
    Delete(usize, usize),
    /// Repeat this many bytes from the position right after themselves.
    Duplicate(usize, usize),
}

/// One to five random edits over a token list of `tokens` entries: deletions of 1 to
/// `max_delete - 1` bytes, duplications of 1 to 39.
pub fn edits(tokens: usize, max_delete: usize) -> impl Strategy<Value = Vec<Edit>> {
    prop::collection::vec(
        prop_oneof![
            (any::<usize>(), 0..tokens).prop_map(|(p, k)| Edit::Insert(p, k)),
            (any::<usize>(), 1..max_delete).prop_map(|(p, n)| Edit::Delete(p, n)),
            (any::<usize>(), 1usize..40).prop_map(|(p, n)| Edit::Duplicate(p, n)),
        ],
        1..6,
    )
}

/// The largest character boundary of `s` at or below `i`.
fn floor_boundary(s: &str, mut i: usize) -> usize {
    i = i.min(s.len());
    while !s.is_char_boundary(i) {
        i -= 1;
    }
    i
}

/// `seed` with `edits` applied in order; `Insert` takes its text from `tokens`.
pub fn mutate(seed: &str, tokens: &[&str], edits: &[Edit]) -> String {
    let mut s = seed.to_string();
    for e in edits {
        match *e {
            Edit::Insert(p, k) => {
                let at = floor_boundary(&s, p % (s.len() + 1));
                s.insert_str(at, tokens[k % tokens.len()]);
            }
            Edit::Delete(p, n) => {
                let a = floor_boundary(&s, p % (s.len() + 1));
                let b = floor_boundary(&s, a + n);
                s.replace_range(a..b, "");
            }
            Edit::Duplicate(p, n) => {
                let a = floor_boundary(&s, p % (s.len() + 1));
                let b = floor_boundary(&s, a + n);
                let piece = s[a..b].to_string();
                s.insert_str(b, &piece);
            }
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn edits_respect_character_boundaries_and_apply_in_order() {
        let tokens = ["<", "é"];
        // 'a' is byte 0, 'é' bytes 1..3: byte 2 moves down to 1.
        assert_eq!(mutate("aé", &tokens, &[Edit::Insert(2, 0)]), "a<é");
        assert_eq!(mutate("abcdef", &tokens, &[Edit::Delete(1, 2)]), "adef");
        // A duplication running past the end stops at the end.
        assert_eq!(
            mutate("abcdef", &tokens, &[Edit::Duplicate(4, 9)]),
            "abcdefef"
        );
        // In order: the inserted 'é' is 2 bytes, so a 1-byte deletion at 0 ends inside it
        // and removes nothing.
        assert_eq!(
            mutate("ab", &tokens, &[Edit::Insert(0, 1), Edit::Delete(0, 1)]),
            "éab"
        );
        // Positions wrap modulo the length + 1.
        assert_eq!(mutate("ab", &tokens, &[Edit::Insert(4, 0)]), "a<b");
    }
}
