//! A small element tree over quick-xml events that keeps byte offsets into the source, so
//! every later error can name the line and column of the attribute or text it is about.

use crate::entities::{RawEntityDecl, parse_doctype};
use crate::error::SkillErrorKind;
use crate::limits::{Limits, bytes};
use quick_xml::events::{BytesStart, Event};

#[derive(Debug, Clone)]
pub(crate) struct Attr {
    pub key: String,
    /// The raw value (entities not expanded).
    pub raw: String,
    /// Byte offset of the raw value's first character.
    pub offset: usize,
}

#[derive(Debug, Clone)]
pub(crate) struct Elem {
    pub name: String,
    /// Byte offset of the `<`.
    pub offset: usize,
    pub attrs: Vec<Attr>,
    pub children: Vec<Elem>,
    /// Byte range of the element's content (between its start and end tags).
    pub content: (usize, usize),
}

impl Elem {
    pub fn attr(&self, key: &str) -> Option<&Attr> {
        self.attrs.iter().find(|a| a.key == key)
    }
}

pub(crate) struct Document {
    pub root: Elem,
    pub entities: Vec<RawEntityDecl>,
}

/// A well-formedness problem or a limit exceeded, at a byte offset.
#[derive(Debug)]
pub(crate) struct DomError {
    pub offset: usize,
    pub message: String,
    pub kind: SkillErrorKind,
}

fn malformed(offset: usize, message: impl Into<String>) -> DomError {
    DomError {
        offset,
        message: message.into(),
        kind: SkillErrorKind::Malformed,
    }
}

fn limit(offset: usize, message: impl Into<String>) -> DomError {
    DomError {
        offset,
        message: message.into(),
        kind: SkillErrorKind::Limit,
    }
}

impl From<(usize, String)> for DomError {
    fn from((offset, message): (usize, String)) -> Self {
        malformed(offset, message)
    }
}

fn offset_in(src: &str, s: &str, fallback: usize) -> usize {
    let sp = s.as_ptr() as usize;
    let bp = src.as_ptr() as usize;
    if sp >= bp && sp + s.len() <= bp + src.len() {
        sp - bp
    } else {
        fallback
    }
}

fn element(
    src: &str,
    e: &BytesStart<'_>,
    offset: usize,
    limits: &Limits,
) -> Result<Elem, DomError> {
    let name = {
        let q = e.name();
        let n: &str = q.as_ref();
        n.to_string()
    };
    let mut attrs = Vec::new();
    for a in e.attributes() {
        let a = a.map_err(|err| {
            malformed(
                offset,
                format!("in <{name}>: {err}; expected attributes of the form key=\"value\""),
            )
        })?;
        if attrs.len() == limits.max_attributes {
            return Err(limit(
                offset,
                format!(
                    "<{name}> has more than {} attributes; expected at most {} (the attribute limit)",
                    limits.max_attributes, limits.max_attributes
                ),
            ));
        }
        let key = {
            let k: &str = a.key.as_ref();
            k.to_string()
        };
        let value_offset = offset_in(src, &a.value, offset);
        if a.value.len() > limits.max_attribute_bytes {
            return Err(limit(
                value_offset,
                format!(
                    "<{name}> attribute `{key}` is {} long; expected at most {} (the attribute length limit)",
                    bytes(a.value.len()),
                    bytes(limits.max_attribute_bytes)
                ),
            ));
        }
        attrs.push(Attr {
            key,
            raw: a.value.into_owned(),
            offset: value_offset,
        });
    }
    Ok(Elem {
        name,
        offset,
        attrs,
        children: Vec::new(),
        content: (0, 0),
    })
}

/// Refuses documents over the size limit and characters XML 1.0 forbids (NUL and the other
/// C0 controls but tab, line feed and carriage return), before any parsing.
fn check_text(src: &str, limits: &Limits) -> Result<(), DomError> {
    if src.len() > limits.max_file_bytes {
        return Err(limit(
            limits.max_file_bytes,
            format!(
                "the document is {} bytes; expected at most {} (the file size limit), exceeded here",
                src.len(),
                bytes(limits.max_file_bytes)
            ),
        ));
    }
    if let Some(i) = src
        .bytes()
        .position(|b| b < 0x20 && !matches!(b, b'\t' | b'\n' | b'\r'))
    {
        return Err(malformed(
            i,
            format!(
                "control character U+{:04X}: expected text without NUL or other control characters (XML 1.0 allows only tab, line feed and carriage return below U+0020)",
                src.as_bytes()[i]
            ),
        ));
    }
    Ok(())
}

pub(crate) fn parse(src: &str, limits: &Limits) -> Result<Document, DomError> {
    check_text(src, limits)?;
    let mut elements = 0usize;
    let mut reader = quick_xml::Reader::from_str(src);
    reader.config_mut().check_end_names = true;
    let mut stack: Vec<Elem> = Vec::new();
    let mut root: Option<Elem> = None;
    let mut entities = Vec::new();
    loop {
        let before = reader.buffer_position() as usize;
        let ev = reader.read_event().map_err(|e| {
            malformed(
                reader.error_position() as usize,
                format!("not well-formed XML: {e}"),
            )
        })?;
        let after = reader.buffer_position() as usize;
        if let Event::Start(_) | Event::Empty(_) = ev {
            elements += 1;
            if elements > limits.max_elements {
                return Err(limit(
                    before,
                    format!(
                        "more than {} elements; expected at most {} (the element count limit)",
                        limits.max_elements, limits.max_elements
                    ),
                ));
            }
            if stack.len() >= limits.max_depth {
                return Err(limit(
                    before,
                    format!(
                        "elements nested more than {} deep; expected at most {} (the nesting limit)",
                        limits.max_depth, limits.max_depth
                    ),
                ));
            }
        }
        match ev {
            Event::Start(e) => {
                if root.is_some() {
                    return Err(malformed(before, "expected nothing after the root element"));
                }
                let mut el = element(src, &e, before, limits)?;
                el.content.0 = after;
                stack.push(el);
            }
            Event::Empty(e) => {
                if root.is_some() && stack.is_empty() {
                    return Err(malformed(before, "expected nothing after the root element"));
                }
                let mut el = element(src, &e, before, limits)?;
                el.content = (after, after);
                match stack.last_mut() {
                    Some(parent) => parent.children.push(el),
                    None => root = Some(el),
                }
            }
            Event::End(_) => {
                let mut el = stack
                    .pop()
                    .ok_or_else(|| malformed(before, "unexpected end tag"))?;
                el.content.1 = before;
                match stack.last_mut() {
                    Some(parent) => parent.children.push(el),
                    None => root = Some(el),
                }
            }
            Event::DocType(t) => {
                let base = offset_in(src, &t, before);
                entities = parse_doctype(&t, base)?;
                if entities.len() > limits.max_entities {
                    return Err(limit(
                        entities[limits.max_entities].offset,
                        format!(
                            "more than {} entity declarations; expected at most {} (the entity count limit)",
                            limits.max_entities, limits.max_entities
                        ),
                    ));
                }
            }
            Event::Text(t) => {
                if stack.is_empty() && !t.trim().is_empty() {
                    return Err(malformed(
                        before,
                        "expected an element, found text outside the root element",
                    ));
                }
            }
            Event::GeneralRef(_) | Event::CData(_) => {
                if stack.is_empty() {
                    return Err(malformed(
                        before,
                        "expected an element, found text outside the root element",
                    ));
                }
            }
            Event::Eof => break,
            Event::Comment(_) | Event::Decl(_) | Event::PI(_) => {}
        }
    }
    if let Some(open) = stack.last() {
        return Err(malformed(
            src.len(),
            format!(
                "not well-formed XML: expected `</{}>` before the end of the file",
                open.name
            ),
        ));
    }
    let root =
        root.ok_or_else(|| malformed(0, "expected a root element <behavior>, found none"))?;
    Ok(Document { root, entities })
}

/// 1-based (line, column) of a byte offset; the column counts characters.
pub(crate) fn line_col(src: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(src.len());
    let mut o = offset;
    while !src.is_char_boundary(o) {
        o -= 1;
    }
    let before = &src[..o];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map(|i| i + 1).unwrap_or(0);
    let column = src[line_start..o].chars().count() + 1;
    (line, column)
}
