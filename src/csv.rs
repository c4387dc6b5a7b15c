//! Minimal CSV: writing tables of `f64` at full precision (the shortest
//! text that parses back to the same number, [`crate::number::exact`]) and
//! reading numeric tables with errors that name the file, line and column.
use std::path::{Path, PathBuf};

/// Why reading a CSV file failed; every variant names the file, and all but
/// the I/O error name the line (1-based, the header is line 1).
#[derive(Debug, thiserror::Error)]
pub enum CsvError {
    /// The file could not be read.
    #[error("{path}: cannot read: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// The file has no header line.
    #[error("{path}:1: the file is empty (expected a header line such as `t,q1,q2,q3,q4,q5,q6`)")]
    Empty {
        /// The file.
        path: PathBuf,
    },
    /// The header names no data rows follow it.
    #[error("{path}:{line}: no data rows after the header")]
    NoRows {
        /// The file.
        path: PathBuf,
        /// The header's line.
        line: usize,
    },
    /// A required column is missing from the header.
    #[error("{path}:{line}: missing column `{column}` in the header")]
    MissingColumn {
        /// The file.
        path: PathBuf,
        /// The header's line.
        line: usize,
        /// The column.
        column: String,
    },
    /// The header is one field holding another separator (`;`, a tab).
    #[error(
        "{path}:{line}: the header `{header}` has no commas but is separated by {separator}: fields must be \
         separated by commas (e.g. `t,q1,q2`), with `.` as the decimal point"
    )]
    Delimiter {
        /// The file.
        path: PathBuf,
        /// The header's line.
        line: usize,
        /// The header's text.
        header: String,
        /// `` `;` `` or `a tab`.
        separator: &'static str,
    },
    /// No column of the header is one the reader wants: the file is not a
    /// table of this kind (a README, a robot file).
    #[error(
        "{path}:{line}: not a CSV: no header with t, q1… (the first line that is neither blank nor a `#` comment \
         reads `{header}`)"
    )]
    NoHeader {
        /// The file.
        path: PathBuf,
        /// The line taken for the header.
        line: usize,
        /// Its text, cut to 60 characters.
        header: String,
    },
    /// A column name appears twice.
    #[error("{path}:{line}: column `{column}` appears twice in the header")]
    DuplicateColumn {
        /// The file.
        path: PathBuf,
        /// The header's line.
        line: usize,
        /// The column.
        column: String,
    },
    /// Only some of a group of optional columns (e.g. `qd1..qd6`) are present.
    #[error("{path}:{line}: incomplete column group: `{present}` is present but `{missing}` is missing")]
    IncompleteGroup {
        /// The file.
        path: PathBuf,
        /// The header's line.
        line: usize,
        /// A column that is there.
        present: String,
        /// A column of the same group that is not.
        missing: String,
    },
    /// A row has the wrong number of fields.
    #[error("{path}:{line}: expected {expected} fields (as in the header), found {found}")]
    FieldCount {
        /// The file.
        path: PathBuf,
        /// The line.
        line: usize,
        /// The header's field count.
        expected: usize,
        /// This row's.
        found: usize,
    },
    /// A field is not a number.
    #[error("{path}:{line}: column `{column}`: `{text}` is not a number")]
    NotANumber {
        /// The file.
        path: PathBuf,
        /// The line.
        line: usize,
        /// The column.
        column: String,
        /// The field's text.
        text: String,
    },
    /// A field is NaN or infinite.
    #[error("{path}:{line}: column `{column}`: `{text}` is not a finite number")]
    NotFinite {
        /// The file.
        path: PathBuf,
        /// The line.
        line: usize,
        /// The column.
        column: String,
        /// The field's text.
        text: String,
    },
    /// Time does not increase strictly from one row to the next.
    #[error("{path}:{line}: time must increase strictly: t = {t} follows t = {previous} (line {previous_line})")]
    TimeNotIncreasing {
        /// The file.
        path: PathBuf,
        /// The line.
        line: usize,
        /// This row's time.
        t: f64,
        /// The previous row's time.
        previous: f64,
        /// The previous row's line.
        previous_line: usize,
    },
    /// Too few rows for what was asked.
    #[error("{path}:{line}: {message}")]
    Invalid {
        /// The file.
        path: PathBuf,
        /// The line.
        line: usize,
        /// What is wrong.
        message: String,
    },
}

/// A numeric table read from a file: its header and rows, with the file
/// line of each row kept for error messages.
#[derive(Clone, Debug)]
pub struct Table {
    /// The file it came from.
    pub path: PathBuf,
    /// The header's line number.
    pub header_line: usize,
    /// Column names, trimmed.
    pub columns: Vec<String>,
    /// Rows of finite numbers.
    pub rows: Vec<Vec<f64>>,
    /// The 1-based file line of each row.
    pub lines: Vec<usize>,
}

impl Table {
    /// The index of `name`, if the header has it.
    pub fn column(&self, name: &str) -> Option<usize> {
        self.columns.iter().position(|c| c == name)
    }

    /// The index of `name`, or a [`CsvError::MissingColumn`].
    pub fn require(&self, name: &str) -> Result<usize, CsvError> {
        self.column(name).ok_or_else(|| CsvError::MissingColumn {
            path: self.path.clone(),
            line: self.header_line,
            column: name.to_string(),
        })
    }

    /// All of `names` or none of them; an error names the first missing one.
    pub fn group(&self, names: &[String]) -> Result<Option<Vec<usize>>, CsvError> {
        let found: Vec<Option<usize>> = names.iter().map(|n| self.column(n)).collect();
        match (found.iter().position(Option::is_some), found.iter().position(Option::is_none)) {
            (None, _) => Ok(None),
            (Some(_), None) => Ok(Some(found.into_iter().flatten().collect())),
            (Some(p), Some(m)) => Err(CsvError::IncompleteGroup {
                path: self.path.clone(),
                line: self.header_line,
                present: names[p].clone(),
                missing: names[m].clone(),
            }),
        }
    }
}

/// Reads a numeric CSV file (see [`parse`]).
pub fn read(path: &Path) -> Result<Table, CsvError> {
    read_selected(path, |_| true)
}

/// Reads a CSV file keeping only the columns whose names pass `keep` (see
/// [`parse_selected`]).
pub fn read_selected(path: &Path, keep: impl Fn(&str) -> bool) -> Result<Table, CsvError> {
    let text = std::fs::read_to_string(path).map_err(|source| CsvError::Io { path: path.to_path_buf(), source })?;
    parse_selected(path, &text, keep)
}

/// Parses CSV text: a header line, then rows of numbers separated by
/// commas (no quoting). Blank lines and lines starting with `#` are
/// skipped; fields are trimmed; every field must be a finite number.
pub fn parse(path: &Path, text: &str) -> Result<Table, CsvError> {
    parse_selected(path, text, |_| true)
}

/// Like [`parse`], but only the columns whose names pass `keep` are parsed
/// and kept; the others may hold any text (without commas). Every row
/// must still have as many fields as the header, and a header none of
/// whose names pass `keep` is not a header ([`CsvError::NoHeader`]).
pub fn parse_selected(path: &Path, text: &str, keep: impl Fn(&str) -> bool) -> Result<Table, CsvError> {
    let path_buf = path.to_path_buf();
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim_start_matches('\u{feff}').trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
    let (header_line, header) = lines.next().ok_or_else(|| CsvError::Empty { path: path_buf.clone() })?;
    let all: Vec<String> = header.split(',').map(|c| c.trim().to_string()).collect();
    if all.len() == 1 {
        let separator = [(';', "`;`"), ('\t', "tabs"), ('|', "`|`")].into_iter().find(|(c, _)| header.contains(*c));
        if let Some((_, separator)) = separator {
            return Err(CsvError::Delimiter {
                path: path_buf,
                line: header_line,
                header: header.to_string(),
                separator,
            });
        }
    }
    for (i, c) in all.iter().enumerate() {
        if all[..i].contains(c) && keep(c) {
            return Err(CsvError::DuplicateColumn { path: path_buf, line: header_line, column: c.clone() });
        }
    }
    let kept: Vec<bool> = all.iter().map(|c| keep(c)).collect();
    if !kept.contains(&true) {
        let mut shown: String = header.chars().take(60).collect();
        if shown.len() < header.len() {
            shown.push('…');
        }
        return Err(CsvError::NoHeader { path: path_buf, line: header_line, header: shown });
    }
    let columns: Vec<String> = all.iter().zip(&kept).filter(|(_, k)| **k).map(|(c, _)| c.clone()).collect();
    let mut rows = Vec::new();
    let mut row_lines = Vec::new();
    for (line, l) in lines {
        let fields: Vec<&str> = l.split(',').map(str::trim).collect();
        if fields.len() != all.len() {
            return Err(CsvError::FieldCount { path: path_buf, line, expected: all.len(), found: fields.len() });
        }
        let mut row = Vec::with_capacity(columns.len());
        for ((f, c), _) in fields.iter().zip(&all).zip(&kept).filter(|(_, k)| **k) {
            let v: f64 = f.parse().map_err(|_| CsvError::NotANumber {
                path: path_buf.clone(),
                line,
                column: c.clone(),
                text: f.to_string(),
            })?;
            if !v.is_finite() {
                return Err(CsvError::NotFinite { path: path_buf, line, column: c.clone(), text: f.to_string() });
            }
            row.push(v);
        }
        rows.push(row);
        row_lines.push(line);
    }
    if rows.is_empty() {
        return Err(CsvError::NoRows { path: path_buf, line: header_line });
    }
    Ok(Table { path: path_buf, header_line, columns, rows, lines: row_lines })
}

/// Formats a table: the header, then one line per row, every number as
/// the shortest text that round-trips ([`crate::number::exact`]).
pub fn format(columns: &[String], rows: &[Vec<f64>]) -> String {
    let mut out = String::with_capacity(rows.len() * columns.len() * 20 + 64);
    out.push_str(&columns.join(","));
    out.push('\n');
    for row in rows {
        for (i, v) in row.iter().enumerate() {
            if i > 0 {
                out.push(',');
            }
            crate::number::exact(&mut out, *v);
        }
        out.push('\n');
    }
    out
}

/// Column names `prefix1..prefixN`.
pub fn numbered(prefix: &str, n: usize) -> Vec<String> {
    (1..=n).map(|i| format!("{prefix}{i}")).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips_full_precision() {
        let v = [0.1 + 0.2, std::f64::consts::PI, -1e-300, 123456789.12345679, 1.0 / 3.0];
        let text = format(&["a".into(), "b".into(), "c".into(), "d".into(), "e".into()], &[v.to_vec()]);
        let t = parse(Path::new("x.csv"), &text).unwrap();
        assert_eq!(t.rows[0], v.to_vec());
        assert_eq!(t.lines, vec![2]);
    }

    #[test]
    fn names_the_line_of_a_bad_field() {
        let e = parse(Path::new("x.csv"), "t,q1\n0,1\n\n0.1,abc\n").unwrap_err();
        assert_eq!(e.to_string(), "x.csv:4: column `q1`: `abc` is not a number");
        let e = parse(Path::new("x.csv"), "t,q1\n0,NaN\n").unwrap_err();
        assert!(matches!(e, CsvError::NotFinite { line: 2, .. }), "{e}");
        let e = parse(Path::new("x.csv"), "").unwrap_err();
        assert!(matches!(e, CsvError::Empty { .. }), "{e}");
    }

    #[test]
    fn another_separator_is_named() {
        let e = parse(Path::new("x.csv"), "# exported\nt;q1;q2\n0;0,5;1\n").unwrap_err();
        assert_eq!(
            e.to_string(),
            "x.csv:2: the header `t;q1;q2` has no commas but is separated by `;`: fields must be separated by \
             commas (e.g. `t,q1,q2`), with `.` as the decimal point"
        );
        let e = parse(Path::new("x.csv"), "t\tq1\n0\t1\n").unwrap_err();
        assert!(matches!(e, CsvError::Delimiter { separator: "tabs", line: 1, .. }), "{e}");
        // A one-column file is still fine.
        assert_eq!(parse(Path::new("x.csv"), "t\n0\n").unwrap().rows, [vec![0.0]]);
    }

    #[test]
    fn unselected_columns_may_hold_text() {
        let text = "note,t,q1\nrest,0,1.5\nlift,0.1,2\n";
        let t = parse_selected(Path::new("x.csv"), text, |c| c != "note").unwrap();
        assert_eq!(t.columns, ["t", "q1"]);
        assert_eq!(t.rows, [vec![0.0, 1.5], vec![0.1, 2.0]]);
        assert!(parse(Path::new("x.csv"), text).is_err());
        let e = parse_selected(Path::new("x.csv"), "note,t\na,b,0\n", |c| c != "note").unwrap_err();
        assert!(matches!(e, CsvError::FieldCount { line: 2, expected: 2, found: 3, .. }), "{e}");
        // Prose, not a table: said so, with the line taken for the header.
        let e = parse_selected(Path::new("R.md"), "# Title\n\nA tool, for arms\n", |c| c == "t").unwrap_err();
        assert_eq!(
            e.to_string(),
            "R.md:3: not a CSV: no header with t, q1… (the first line that is neither blank nor a `#` comment \
             reads `A tool, for arms`)"
        );
    }
}
