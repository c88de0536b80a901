//! CSV output (RFC 4180 quoting): a header and rows of preformatted fields.

/// A CSV document. Fields that contain a comma, a quote or a line break are quoted.
///
/// ```
/// use enskog::report::Csv;
/// let mut c = Csv::new(["method", "seconds"]);
/// c.row(["mc, plain", &0.5.to_string()]);
/// assert_eq!(c.render(), "method,seconds\n\"mc, plain\",0.5\n");
/// ```
#[derive(Debug, Clone)]
pub struct Csv {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl Csv {
    /// A CSV document with these column names.
    pub fn new<S: AsRef<str>>(header: impl IntoIterator<Item = S>) -> Csv {
        Csv { header: header.into_iter().map(|s| s.as_ref().to_string()).collect(), rows: Vec::new() }
    }

    /// Column names.
    pub fn header(&self) -> &[String] {
        &self.header
    }

    /// Add a row; debug builds check that it has one field per column.
    pub fn row<S: AsRef<str>>(&mut self, fields: impl IntoIterator<Item = S>) -> &mut Csv {
        let row: Vec<String> = fields.into_iter().map(|s| s.as_ref().to_string()).collect();
        debug_assert_eq!(row.len(), self.header.len(), "CSV row {row:?} against header {:?}", self.header);
        self.rows.push(row);
        self
    }

    /// The document, every line ending in a newline.
    pub fn render(&self) -> String {
        let line = |fields: &[String]| fields.iter().map(|f| quote(f)).collect::<Vec<_>>().join(",") + "\n";
        std::iter::once(&self.header).chain(&self.rows).map(|r| line(r)).collect()
    }
}

fn quote(field: &str) -> String {
    if field.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", field.replace('"', "\"\""))
    } else {
        field.to_string()
    }
}
