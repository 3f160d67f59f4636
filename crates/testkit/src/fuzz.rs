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
