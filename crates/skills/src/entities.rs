//! XML internal entities: the shipped joint-name table, DTD `<!ENTITY>` parsing and the
//! expansion of references in attribute values and pattern text.
//!
//! quick-xml reports references but does not expand internal DTD entities, so this module
//! does it. Only internal general entities (`<!ENTITY name "text">`) are expanded; parameter
//! entities and external (`SYSTEM`/`PUBLIC`) declarations are skipped, which is how the
//! agent's shared joint-name DTD is replaced by [`joint_entity`].

/// The agent's joint-name entities, name -> skill id (skill-formats.md's id table).
///
/// Head: `head1`/`head2` = 0/1 (hj1/hj2). Legs: `lleg{n}` = 2 + 2(n-1), `rleg{n}` = 3 + 2(n-1) for n = 1..6 (llj1..llj6 / rlj1..rlj6);
/// `lleg7`/`rleg7` = 22/23 (the toes of robot type 4). Arms: `larm{n}` = 14 + 2(n-1),
/// `rarm{n}` = 15 + 2(n-1) for n = 1..4 (laj1..laj4 / raj1..raj4). The same ids are also
/// reachable under the simulator's perceptor names (`hj1`, `llj3`, `raj1`, ...). Listing 3.1
/// of the thesis fixes the family: `&lleg2;`/`&rleg2;` carry +35/-35 (hip roll, mirrored
/// signs), `&lleg3;` 100 (hip pitch), `&larm1;` -90 (shoulder pitch, arm down).
pub fn joint_entity(name: &str) -> Option<usize> {
    let (prefix, n) = split_trailing_number(name)?;
    let id = match (prefix, n) {
        ("head" | "hj", 1..=2) => n - 1,
        ("lleg" | "llj", 1..=6) => 2 + 2 * (n - 1),
        ("rleg" | "rlj", 1..=6) => 3 + 2 * (n - 1),
        ("lleg" | "llj", 7) => 22,
        ("rleg" | "rlj", 7) => 23,
        ("larm" | "laj", 1..=4) => 14 + 2 * (n - 1),
        ("rarm" | "raj", 1..=4) => 15 + 2 * (n - 1),
        _ => return None,
    };
    Some(id)
}

/// The preferred (thesis-style) joint-name entity for a skill id, the inverse of
/// [`joint_entity`] on the `head`/`lleg`/`rleg`/`larm`/`rarm` family.
pub fn joint_entity_name(id: usize) -> Option<String> {
    Some(match id {
        0 | 1 => format!("head{}", id + 1),
        2..=13 => format!(
            "{}leg{}",
            if id.is_multiple_of(2) { 'l' } else { 'r' },
            (id - 2) / 2 + 1
        ),
        14..=21 => format!(
            "{}arm{}",
            if id.is_multiple_of(2) { 'l' } else { 'r' },
            (id - 14) / 2 + 1
        ),
        22 => "lleg7".to_string(),
        23 => "rleg7".to_string(),
        _ => return None,
    })
}

fn split_trailing_number(name: &str) -> Option<(&str, usize)> {
    let digits = name.len() - name.trim_end_matches(|c: char| c.is_ascii_digit()).len();
    if digits == 0 || digits == name.len() {
        return None;
    }
    let (p, d) = name.split_at(name.len() - digits);
    Some((p, d.parse().ok()?))
}

/// One `<!ENTITY>` found in a DOCTYPE, with the byte offset of its name in the source.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct RawEntityDecl {
    pub name: String,
    pub text: String,
    pub offset: usize,
}

/// Parses the internal subset of a DOCTYPE (the text quick-xml hands over, starting at
/// `base` in the source) for general internal entity declarations.
/// Returns Err((byte offset, message)) for a declaration it cannot read.
pub(crate) fn parse_doctype(dtd: &str, base: usize) -> Result<Vec<RawEntityDecl>, (usize, String)> {
    let mut out = Vec::new();
    let mut rest = 0usize;
    while let Some(found) = dtd[rest..].find("<!") {
        let start = rest + found;
        // Skip comments whole: they may contain "<!ENTITY" text.
        if dtd[start..].starts_with("<!--") {
            match dtd[start..].find("-->") {
                Some(e) => {
                    rest = start + e + 3;
                    continue;
                }
                None => return Err((base + start, "unterminated comment in the DTD".into())),
            }
        }
        if !dtd[start..].starts_with("<!ENTITY") {
            rest = start + 2;
            continue;
        }
        let mut i = start + "<!ENTITY".len();
        let bytes = dtd.as_bytes();
        let skip_ws = |i: &mut usize| {
            while *i < bytes.len() && (bytes[*i] as char).is_ascii_whitespace() {
                *i += 1;
            }
        };
        skip_ws(&mut i);
        // Parameter entity (`<!ENTITY % name ...>`): not expanded, skip.
        let parameter = i < bytes.len() && bytes[i] == b'%';
        if parameter {
            i += 1;
            skip_ws(&mut i);
        }
        let name_start = i;
        // By characters: a name may hold non-ASCII letters (a byte-wise scan cut one in two).
        i += dtd[i..]
            .find(|c: char| !is_name_char(c))
            .unwrap_or(dtd.len() - i);
        if i == name_start {
            return Err((
                base + name_start,
                "expected an entity name after <!ENTITY".into(),
            ));
        }
        let name = dtd[name_start..i].to_string();
        skip_ws(&mut i);
        let Some(end) = dtd[i..].find('>').map(|e| i + e) else {
            return Err((
                base + start,
                format!("entity `{name}`: expected `>` closing the declaration"),
            ));
        };
        if i < bytes.len() && (bytes[i] == b'"' || bytes[i] == b'\'') {
            let q = bytes[i] as char;
            let Some(close) = dtd[i + 1..].find(q).map(|e| i + 1 + e) else {
                return Err((
                    base + i,
                    format!("entity `{name}`: expected a closing {q} for its value"),
                ));
            };
            let text = dtd[i + 1..close].to_string();
            let after = dtd[close + 1..].trim_start();
            if !after.starts_with('>') {
                return Err((
                    base + close + 1,
                    format!("entity `{name}`: expected `>` after its value"),
                ));
            }
            if !parameter {
                out.push(RawEntityDecl {
                    name,
                    text,
                    offset: base + name_start,
                });
            }
            rest = close + 1 + (dtd[close + 1..].len() - after.len()) + 1;
        } else {
            // External entity (SYSTEM / PUBLIC): the joint-name table replaces such DTDs.
            rest = end + 1;
        }
    }
    Ok(out)
}

pub(crate) fn is_name_char(c: char) -> bool {
    c.is_alphanumeric() || matches!(c, '_' | '-' | '.' | ':')
}

/// A piece of a raw (unexpanded) value: literal text or a reference, with its byte offset.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Piece<'a> {
    Text(&'a str, usize),
    /// `&name;` (name without `&` and `;`).
    Ref(&'a str, usize),
}

/// Splits raw text into literal pieces and `&name;` references. A `&` without a `;` after a
/// name is an error (offset, message).
pub(crate) fn pieces(raw: &str, base: usize) -> Result<Vec<Piece<'_>>, (usize, String)> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < raw.len() {
        match raw[i..].find('&') {
            None => {
                out.push(Piece::Text(&raw[i..], base + i));
                break;
            }
            Some(0) => {
                let name_len = raw[i + 1..]
                    .find(|c: char| !(is_name_char(c) || c == '#'))
                    .unwrap_or(raw.len() - i - 1);
                let end = i + 1 + name_len;
                if name_len == 0 || !raw[end..].starts_with(';') {
                    return Err((
                        base + i,
                        "expected an entity reference `&name;` after `&`".into(),
                    ));
                }
                out.push(Piece::Ref(&raw[i + 1..end], base + i));
                i = end + 1;
            }
            Some(k) => {
                out.push(Piece::Text(&raw[i..i + k], base + i));
                i += k;
            }
        }
    }
    Ok(out)
}

/// The predefined XML entities and character references.
pub(crate) fn predefined(name: &str) -> Option<String> {
    Some(match name {
        "amp" => "&".into(),
        "lt" => "<".into(),
        "gt" => ">".into(),
        "quot" => "\"".into(),
        "apos" => "'".into(),
        _ => {
            let code = if let Some(h) = name.strip_prefix("#x") {
                u32::from_str_radix(h, 16).ok()?
            } else if let Some(d) = name.strip_prefix('#') {
                d.parse().ok()?
            } else {
                return None;
            };
            let c = char::from_u32(code)?;
            // XML 1.0's Char production: no NUL, no C0 controls but tab, LF, CR, no U+FFFE/F.
            if (c < ' ' && !matches!(c, '\t' | '\n' | '\r')) || matches!(c, '\u{fffe}' | '\u{ffff}')
            {
                return None;
            }
            c.to_string()
        }
    })
}

/// What an entity's text means: its references expanded as the reader expands them
/// (entities declared in `decls` first, then predefined and character references, then the
/// joint-name entities), so the writer knows the number a declaration stands for. None when
/// the text refers to something undeclared, nests deeper than 16 or grows over 4 KiB.
pub(crate) fn expand_text(
    text: &str,
    decls: &std::collections::HashMap<String, String>,
) -> Option<String> {
    fn go(
        text: &str,
        decls: &std::collections::HashMap<String, String>,
        depth: usize,
        out: &mut String,
    ) -> Option<()> {
        for p in pieces(text, 0).ok()? {
            match p {
                Piece::Text(t, _) => out.push_str(t),
                Piece::Ref(name, _) => {
                    if let Some(t) = decls.get(name) {
                        if depth >= 16 {
                            return None;
                        }
                        go(t, decls, depth + 1, out)?;
                    } else if let Some(t) = predefined(name) {
                        out.push_str(&t);
                    } else {
                        out.push_str(&joint_entity(name)?.to_string());
                    }
                }
            }
            if out.len() > 4096 {
                return None;
            }
        }
        Some(())
    }
    let mut out = String::new();
    go(text, decls, 0, &mut out)?;
    Some(out)
}

/// Escapes text for an XML attribute value in double quotes (apostrophes stay literal,
/// as in the 2023 files' descriptions).
pub(crate) fn escape_attr(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '"' => o.push_str("&quot;"),
            _ => o.push(c),
        }
    }
    o
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn joint_entities_follow_the_id_table() {
        assert_eq!(joint_entity("head1"), Some(0));
        assert_eq!(joint_entity("head2"), Some(1));
        assert_eq!(joint_entity("lleg1"), Some(2));
        assert_eq!(joint_entity("rleg1"), Some(3));
        assert_eq!(joint_entity("lleg3"), Some(6));
        assert_eq!(joint_entity("rleg6"), Some(13));
        assert_eq!(joint_entity("larm1"), Some(14));
        assert_eq!(joint_entity("rarm4"), Some(21));
        assert_eq!(joint_entity("lleg7"), Some(22));
        assert_eq!(joint_entity("rlj7"), Some(23));
        assert_eq!(joint_entity("raj2"), Some(17));
        assert_eq!(joint_entity("larm5"), None);
        assert_eq!(joint_entity("lleg0"), None);
        assert_eq!(joint_entity("amp4"), None);
        for id in 0..24 {
            assert_eq!(joint_entity(&joint_entity_name(id).unwrap()), Some(id));
        }
    }

    #[test]
    fn doctype_entities_are_read_and_externals_skipped() {
        let dtd = r#" behavior SYSTEM "joints.dtd" [
  <!-- <!ENTITY fake "1"> -->
  <!ENTITY amp4 "24">
  <!ENTITY % joints SYSTEM "joints.ent">
  <!ENTITY period '0.25' >
  <!ENTITY ext SYSTEM "x.ent">
]"#;
        let d = parse_doctype(dtd, 100).unwrap();
        let names: Vec<_> = d
            .iter()
            .map(|e| (e.name.as_str(), e.text.as_str()))
            .collect();
        assert_eq!(names, vec![("amp4", "24"), ("period", "0.25")]);
        assert_eq!(&dtd[d[0].offset - 100..d[0].offset - 100 + 4], "amp4");
    }

    #[test]
    fn pieces_split_references() {
        let p = pieces("-&amp4; x", 10).unwrap();
        assert_eq!(
            p,
            vec![
                Piece::Text("-", 10),
                Piece::Ref("amp4", 11),
                Piece::Text(" x", 17)
            ]
        );
        assert!(pieces("a & b", 0).is_err());
    }
}
