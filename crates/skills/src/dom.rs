//! A small element tree over quick-xml events that keeps byte offsets into the source, so
//! every later error can name the line and column of the attribute or text it is about.

use crate::entities::{RawEntityDecl, parse_doctype};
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

/// (byte offset, message) of a well-formedness problem.
pub(crate) type DomError = (usize, String);

fn offset_in(src: &str, s: &str, fallback: usize) -> usize {
    let sp = s.as_ptr() as usize;
    let bp = src.as_ptr() as usize;
    if sp >= bp && sp + s.len() <= bp + src.len() {
        sp - bp
    } else {
        fallback
    }
}

fn element(src: &str, e: &BytesStart<'_>, offset: usize) -> Result<Elem, DomError> {
    let name = {
        let q = e.name();
        let n: &str = q.as_ref();
        n.to_string()
    };
    let mut attrs = Vec::new();
    for a in e.attributes() {
        let a = a.map_err(|err| {
            (
                offset,
                format!("in <{name}>: {err}; expected attributes of the form key=\"value\""),
            )
        })?;
        let key = {
            let k: &str = a.key.as_ref();
            k.to_string()
        };
        let value_offset = offset_in(src, &a.value, offset);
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

pub(crate) fn parse(src: &str) -> Result<Document, DomError> {
    let mut reader = quick_xml::Reader::from_str(src);
    reader.config_mut().check_end_names = true;
    let mut stack: Vec<Elem> = Vec::new();
    let mut root: Option<Elem> = None;
    let mut entities = Vec::new();
    loop {
        let before = reader.buffer_position() as usize;
        let ev = reader.read_event().map_err(|e| {
            (
                reader.error_position() as usize,
                format!("not well-formed XML: {e}"),
            )
        })?;
        let after = reader.buffer_position() as usize;
        match ev {
            Event::Start(e) => {
                if root.is_some() {
                    return Err((before, "expected nothing after the root element".into()));
                }
                let mut el = element(src, &e, before)?;
                el.content.0 = after;
                stack.push(el);
            }
            Event::Empty(e) => {
                if root.is_some() && stack.is_empty() {
                    return Err((before, "expected nothing after the root element".into()));
                }
                let mut el = element(src, &e, before)?;
                el.content = (after, after);
                match stack.last_mut() {
                    Some(parent) => parent.children.push(el),
                    None => root = Some(el),
                }
            }
            Event::End(_) => {
                let mut el = stack
                    .pop()
                    .ok_or((before, "unexpected end tag".to_string()))?;
                el.content.1 = before;
                match stack.last_mut() {
                    Some(parent) => parent.children.push(el),
                    None => root = Some(el),
                }
            }
            Event::DocType(t) => {
                let base = offset_in(src, &t, before);
                entities = parse_doctype(&t, base)?;
            }
            Event::Text(t) => {
                if stack.is_empty() && !t.trim().is_empty() {
                    return Err((
                        before,
                        "expected an element, found text outside the root element".into(),
                    ));
                }
            }
            Event::GeneralRef(_) | Event::CData(_) => {
                if stack.is_empty() {
                    return Err((
                        before,
                        "expected an element, found text outside the root element".into(),
                    ));
                }
            }
            Event::Eof => break,
            Event::Comment(_) | Event::Decl(_) | Event::PI(_) => {}
        }
    }
    if let Some(open) = stack.last() {
        return Err((
            src.len(),
            format!(
                "not well-formed XML: expected `</{}>` before the end of the file",
                open.name
            ),
        ));
    }
    let root = root.ok_or((
        0,
        "expected a root element <behavior>, found none".to_string(),
    ))?;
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
