//! A bounded S-expression reader for SimSpark's messages: atoms are runs of characters other
//! than whitespace and parentheses (SimSpark quotes nothing the client needs), lists nest.
//! Depth and node count are capped, so a hostile message costs bounded stack and memory,
//! and every error names the byte offset and what was expected.

/// One expression; atoms borrow from the message.
#[derive(Debug, Clone, PartialEq)]
pub enum Sexp<'a> {
    Atom(&'a str),
    List(Vec<Sexp<'a>>),
}

/// Limits of one parse.
#[derive(Debug, Clone, Copy)]
pub struct Limits {
    pub max_depth: usize,
    pub max_nodes: usize,
}

impl Limits {
    /// Agent percepts: a few hundred nodes, depth 4-5.
    pub const AGENT: Limits = Limits {
        max_depth: 32,
        max_nodes: 200_000,
    };
    /// Monitor scene graphs: one Nao on the field is ~4,000 nodes, depth ~20.
    pub const MONITOR: Limits = Limits {
        max_depth: 256,
        max_nodes: 4_000_000,
    };
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("S-expression at byte {at}: {what}")]
pub struct SexpError {
    pub at: usize,
    pub what: String,
}

impl<'a> Sexp<'a> {
    pub fn atom(&self) -> Option<&'a str> {
        match self {
            Sexp::Atom(a) => Some(a),
            Sexp::List(_) => None,
        }
    }

    pub fn list(&self) -> Option<&[Sexp<'a>]> {
        match self {
            Sexp::List(l) => Some(l),
            Sexp::Atom(_) => None,
        }
    }

    /// The first atom of a list (its "name": `GYR` in `(GYR (n torso) ...)`).
    pub fn head(&self) -> Option<&'a str> {
        self.list()?.first()?.atom()
    }

    /// The first sub-list whose head is `name`.
    pub fn find(&self, name: &str) -> Option<&Sexp<'a>> {
        self.list()?.iter().find(|s| s.head() == Some(name))
    }

    /// The atoms after the head of a list, as numbers: `(rt 1 2 3)` -> [1, 2, 3].
    pub fn numbers<const N: usize>(&self) -> Option<[f64; N]> {
        let l = self.list()?;
        if l.len() != N + 1 {
            return None;
        }
        let mut out = [0.0; N];
        for (o, s) in out.iter_mut().zip(&l[1..]) {
            *o = parse_f64(s.atom()?)?;
        }
        Some(out)
    }

    /// The numbers of the sub-list `name`: `(GYR (n torso) (rt 1 2 3))` -> [1, 2, 3] for
    /// `rt`. A missing sub-list or one with other than `N` numbers is a [`FieldMiss`].
    pub fn numbers_of<const N: usize>(&self, name: &str) -> Result<[f64; N], FieldMiss> {
        let miss = |got: &Sexp| FieldMiss {
            name: format!("{} {name}", self.head().unwrap_or("?")),
            got: got.brief(),
        };
        let f = self.find(name).ok_or_else(|| miss(self))?;
        f.numbers::<N>().ok_or_else(|| miss(f))
    }

    /// A short rendering for error messages: at most 120 bytes (cut with `...`); a long
    /// expression is not walked to its end.
    pub fn brief(&self) -> String {
        fn go(s: &Sexp, out: &mut String) {
            match s {
                Sexp::Atom(a) => out.push_str(a),
                Sexp::List(l) => {
                    out.push('(');
                    for (i, x) in l.iter().enumerate() {
                        if i > 0 {
                            out.push(' ');
                        }
                        go(x, out);
                        if out.len() > 200 {
                            break;
                        }
                    }
                    out.push(')');
                }
            }
        }
        let mut out = String::new();
        go(self, &mut out);
        if out.len() > 120 {
            let mut k = 117;
            while !out.is_char_boundary(k) {
                k -= 1;
            }
            out.truncate(k);
            out.push_str("...");
        }
        out
    }
}

/// A numeric field that is missing or malformed: `name` is `<parent head> <field>` (`GYR rt`),
/// `got` what was there instead ([`Sexp::brief`]: the field, or the parent when it is missing).
#[derive(Debug, Clone, PartialEq)]
pub struct FieldMiss {
    pub name: String,
    pub got: String,
}

/// SimSpark prints floats with C++ streams: `1e-05`, `-0`, `nan`, `inf`.
pub fn parse_f64(s: &str) -> Option<f64> {
    s.parse::<f64>().ok()
}

/// Parses a whole message: a sequence of top-level expressions.
pub fn parse(text: &str, limits: Limits) -> Result<Vec<Sexp<'_>>, SexpError> {
    let bytes = text.as_bytes();
    let mut stack: Vec<Vec<Sexp<'_>>> = vec![Vec::new()];
    let mut open_at: Vec<usize> = Vec::new();
    let mut nodes = 0usize;
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'(' => {
                if stack.len() > limits.max_depth {
                    return Err(SexpError {
                        at: i,
                        what: format!("nesting deeper than {}", limits.max_depth),
                    });
                }
                stack.push(Vec::new());
                open_at.push(i);
                i += 1;
            }
            b')' => {
                if stack.len() == 1 {
                    return Err(SexpError {
                        at: i,
                        what: "`)` without a matching `(`".into(),
                    });
                }
                let l = stack.pop().expect("depth checked");
                open_at.pop();
                stack.last_mut().expect("root").push(Sexp::List(l));
                i += 1;
            }
            b' ' | b'\t' | b'\n' | b'\r' | 0 => i += 1,
            _ => {
                let s = i;
                while i < bytes.len()
                    && !matches!(bytes[i], b'(' | b')' | b' ' | b'\t' | b'\n' | b'\r' | 0)
                {
                    i += 1;
                }
                stack
                    .last_mut()
                    .expect("root")
                    .push(Sexp::Atom(&text[s..i]));
            }
        }
        nodes += 1;
        if nodes > limits.max_nodes {
            return Err(SexpError {
                at: i,
                what: format!("more than {} tokens", limits.max_nodes),
            });
        }
    }
    if let Some(&at) = open_at.last() {
        return Err(SexpError {
            at,
            what: format!(
                "`(` not closed by the end of the message ({} bytes)",
                bytes.len()
            ),
        });
    }
    Ok(stack.pop().expect("root"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_of_a_field_and_brief_renderings_for_errors() {
        let v = parse("(GYR (n torso) (rt 1 2 3)) (x y)", Limits::AGENT).unwrap();
        assert_eq!(v[0].numbers_of::<3>("rt"), Ok([1.0, 2.0, 3.0]));
        let e = v[0].numbers_of::<2>("rt").unwrap_err();
        assert_eq!((e.name.as_str(), e.got.as_str()), ("GYR rt", "(rt 1 2 3)"));
        let e = v[1].numbers_of::<1>("now").unwrap_err();
        assert_eq!((e.name.as_str(), e.got.as_str()), ("x now", "(x y)"));
        let long = format!("(a {})", "b ".repeat(10_000));
        let b = parse(&long, Limits::AGENT).unwrap()[0].brief();
        assert_eq!(b.len(), 120);
        assert!(b.starts_with("(a b b") && b.ends_with("..."), "{b}");
    }

    #[test]
    fn nested_lists_atoms_and_numbers() {
        let v = parse(
            "(time (now 12.34))(GYR (n torso) (rt 0.1 -2 1e-05))",
            Limits::AGENT,
        )
        .unwrap();
        assert_eq!(v.len(), 2);
        assert_eq!(v[0].head(), Some("time"));
        assert_eq!(v[0].find("now").unwrap().numbers::<1>(), Some([12.34]));
        assert_eq!(
            v[1].find("rt").unwrap().numbers::<3>(),
            Some([0.1, -2.0, 1e-5])
        );
        assert_eq!(
            v[1].find("n").unwrap().numbers::<1>(),
            None,
            "`torso` is no number"
        );
        assert_eq!(
            v[1].find("rt").unwrap().numbers::<2>(),
            None,
            "arity checked"
        );
    }

    #[test]
    fn unbalanced_and_too_deep_messages_are_errors_naming_the_offset() {
        assert_eq!(
            parse("(a (b)", Limits::AGENT).unwrap_err(),
            SexpError {
                at: 0,
                what: "`(` not closed by the end of the message (6 bytes)".into()
            }
        );
        assert_eq!(parse("(a))", Limits::AGENT).unwrap_err().at, 3);
        let deep = "(".repeat(100) + &")".repeat(100);
        let e = parse(&deep, Limits::AGENT).unwrap_err();
        assert!(e.what.contains("deeper than 32"), "{e}");
        let many = "x ".repeat(20);
        let e = parse(
            &many,
            Limits {
                max_depth: 4,
                max_nodes: 10,
            },
        )
        .unwrap_err();
        assert!(e.what.contains("more than 10 tokens"), "{e}");
    }

    #[test]
    fn deep_input_does_not_overflow_the_stack() {
        // The reader is iterative: a million `(` is an error, not a crash.
        let deep = "(".repeat(1_000_000);
        assert!(parse(&deep, Limits::MONITOR).is_err());
    }
}
