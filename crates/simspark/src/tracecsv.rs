//! The file form both golden-trace formats share: SimSpark's Nao traces ([`crate::trace`]) and
//! RCSSServerMJ's T1 traces (`skillopt_rcssservermj::trace`). A file is `# key: value` lines,
//! a header row, then one comma-separated row per cycle that starts `cycle,time_s,phase`;
//! numbers are written at fixed decimals with trailing zeros dropped. Which columns follow,
//! and how a header is checked, is each format's own.

use std::fmt::Write;

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{file}:{line}: {what}")]
pub struct TraceError {
    pub file: String,
    pub line: usize,
    pub what: String,
}

/// Fixed decimals, trailing zeros dropped (`0.5000` -> `0.5`, `-0.00` -> `0`), `nan`.
pub fn write_num(out: &mut String, v: f64, decimals: usize) {
    if v.is_nan() {
        out.push_str("nan");
        return;
    }
    let start = out.len();
    let _ = write!(out, "{v:.decimals$}");
    if out[start..].contains('.') {
        while out.ends_with('0') {
            out.pop();
        }
        if out.ends_with('.') {
            out.pop();
        }
    }
    if &out[start..] == "-0" {
        out.truncate(start);
        out.push('0');
    }
}

/// The `# key: value` lines (a line break in a value becomes a space), then the header row.
pub fn write_head(out: &mut String, meta: &[(String, String)], header: &[String]) {
    for (k, v) in meta {
        let _ = writeln!(out, "# {k}: {}", v.replace('\n', " "));
    }
    out.push_str(&header.join(","));
    out.push('\n');
}

/// A row's first three columns: `cycle,time_s,phase` (time at 2 decimals, a cycle is 20 ms).
pub fn write_row_start(out: &mut String, cycle: u32, time_s: f64, phase: &str) {
    let _ = write!(out, "{cycle},");
    write_num(out, time_s, 2);
    let _ = write!(out, ",{phase}");
}

/// The value of the first `# key: value` line with this key.
pub fn meta_value<'a>(meta: &'a [(String, String)], key: &str) -> Option<&'a str> {
    meta.iter().find(|(k, _)| k == key).map(|(_, v)| v.as_str())
}

/// A trace file being read: its `# key: value` lines and header row are in, the rows follow
/// ([`Reader::rows`]).
pub struct Reader<'a> {
    file: &'a str,
    /// `# key: value` lines, in order.
    pub meta: Vec<(String, String)>,
    /// The header row and its line number (1-based).
    pub header: &'a str,
    pub header_line: usize,
    lines: std::iter::Enumerate<std::str::Lines<'a>>,
}

impl<'a> Reader<'a> {
    /// Reads up to the header row; `file` names the file in errors.
    pub fn new(text: &'a str, file: &'a str) -> Result<Reader<'a>, TraceError> {
        let mut r = Reader {
            file,
            meta: Vec::new(),
            header: "",
            header_line: 0,
            lines: text.lines().enumerate(),
        };
        loop {
            match r.lines.next().map(|(i, l)| (i + 1, l)) {
                Some((n, l)) if l.starts_with('#') => {
                    let (k, v) = l[1..]
                        .trim()
                        .split_once(':')
                        .ok_or_else(|| r.err(n, format!("expected `# key: value`, got `{l}`")))?;
                    r.meta.push((k.trim().to_string(), v.trim().to_string()));
                }
                Some((n, l)) => {
                    (r.header_line, r.header) = (n, l);
                    return Ok(r);
                }
                None => return Err(r.err(0, "no header row".into())),
            }
        }
    }

    /// An error at `line` of this file.
    pub fn err(&self, line: usize, what: String) -> TraceError {
        TraceError {
            file: self.file.to_string(),
            line,
            what,
        }
    }

    /// The rows after the header (blank lines skipped), each with as many fields as `want`
    /// has columns (`want`: the header, for the column names in errors).
    pub fn rows<'w>(self, want: &'w [String]) -> impl Iterator<Item = Result<Row<'w>, TraceError>>
    where
        'a: 'w,
    {
        let file = self.file;
        self.lines
            .map(|(i, l)| (i + 1, l))
            .filter(|(_, l)| !l.trim().is_empty())
            .map(move |(n, l)| {
                let fields: Vec<&str> = l.split(',').collect();
                let row = Row {
                    file,
                    line: n,
                    fields,
                    want,
                    next: 3,
                };
                if row.fields.len() != want.len() {
                    return Err(row.err(format!(
                        "expected {} fields, got {}",
                        want.len(),
                        row.fields.len()
                    )));
                }
                Ok(row)
            })
    }
}

/// One row of a trace, its fields checked for count; read `cycle`, `time_s` and `phase`, then
/// the format's columns in order with [`Row::take`].
pub struct Row<'a> {
    file: &'a str,
    line: usize,
    fields: Vec<&'a str>,
    want: &'a [String],
    /// The next column [`Row::take`] reads.
    next: usize,
}

impl Row<'_> {
    fn err(&self, what: String) -> TraceError {
        TraceError {
            file: self.file.to_string(),
            line: self.line,
            what,
        }
    }

    /// Column `i` as a number.
    pub fn num(&self, i: usize) -> Result<f64, TraceError> {
        self.fields[i].parse::<f64>().map_err(|_| {
            self.err(format!(
                "column `{}`: expected a number, got `{}`",
                self.want[i], self.fields[i]
            ))
        })
    }

    /// Column 0, `cycle`.
    pub fn cycle(&self) -> Result<u32, TraceError> {
        self.fields[0].parse().map_err(|_| {
            self.err(format!(
                "column `cycle`: expected an integer, got `{}`",
                self.fields[0]
            ))
        })
    }

    /// Column 1, `time_s`.
    pub fn time_s(&self) -> Result<f64, TraceError> {
        self.num(1)
    }

    /// Column 2, `phase`.
    pub fn phase(&self) -> &str {
        self.fields[2]
    }

    /// The next `k` columns as numbers (the first call starts after `phase`).
    pub fn take(&mut self, k: usize) -> Result<Vec<f64>, TraceError> {
        let v = (self.next..self.next + k)
            .map(|i| self.num(i))
            .collect::<Result<Vec<_>, _>>()?;
        self.next += k;
        Ok(v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_compact_and_signless_at_zero() {
        let mut s = String::new();
        for (v, d) in [
            (0.5, 4),
            (-0.00001, 2),
            (14.32394, 4),
            (3.0, 2),
            (f64::NAN, 2),
        ] {
            write_num(&mut s, v, d);
            s.push(' ');
        }
        assert_eq!(s, "0.5 0 14.3239 3 nan ");
    }

    #[test]
    fn head_and_rows_round_trip_and_errors_name_the_line_and_column() {
        let want: Vec<String> = ["cycle", "time_s", "phase", "a", "b"]
            .map(String::from)
            .to_vec();
        let mut text = String::new();
        write_head(&mut text, &[("k".into(), "v\nw".into())], &want);
        write_row_start(&mut text, 0, 0.02, "go");
        text.push_str(",1,2\n\n1,0.04,go,3,x\n2,0.06,go\n");
        let r = Reader::new(&text, "t.csv").unwrap();
        assert_eq!(r.meta, [("k".to_string(), "v w".to_string())]);
        assert_eq!(meta_value(&r.meta, "k"), Some("v w"));
        assert_eq!((r.header_line, r.header), (2, "cycle,time_s,phase,a,b"));
        let mut rows = r.rows(&want);
        let mut row = rows.next().unwrap().unwrap();
        assert_eq!(
            (row.cycle(), row.time_s(), row.phase()),
            (Ok(0), Ok(0.02), "go")
        );
        assert_eq!(row.take(2), Ok(vec![1.0, 2.0]));
        let mut row = rows.next().unwrap().unwrap();
        let e = row.take(2).unwrap_err();
        assert_eq!((e.file.as_str(), e.line), ("t.csv", 5));
        assert!(
            e.what.contains("column `b`") && e.what.contains("`x`"),
            "{e}"
        );
        let e = rows.next().unwrap().err().unwrap();
        assert_eq!(e.line, 6);
        assert!(e.what.contains("expected 5 fields, got 3"), "{e}");
        assert!(rows.next().is_none());
        let e = Reader::new("# a: b\n", "e.csv").err().unwrap();
        assert!(e.what.contains("no header"), "{e}");
        let e = Reader::new("# oops\n", "f.csv").err().unwrap();
        assert_eq!(e.line, 1);
        assert!(e.what.contains("# key: value"), "{e}");
    }
}
