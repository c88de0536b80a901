//! Terminal tables: fixed-width columns of preformatted cells, one space apart, with an optional indent.

/// How a column pads its cells.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Align {
    Left,
    Right,
}

#[derive(Debug, Clone)]
struct Column {
    header: String,
    width: usize,
    align: Align,
}

#[derive(Debug, Clone)]
enum Row {
    Cells(Vec<String>),
    /// A free line inside the table (a note, a failed point).
    Line(String),
}

/// A table of fixed-width columns. Cells are formatted by the caller (the precision is the report's choice);
/// the table pads them to the column width (a wider cell is not cut) and joins them with one space. A
/// width of 0 leaves the cell as it is (for a last, free-text column).
///
/// ```
/// use enskog::report::{Align, Table};
/// let mut t = Table::new().indent(2).column("name", 6, Align::Left).column("value", 8, Align::Right);
/// t.row(["zeta1", &format!("{:.3}", 0.5)]);
/// assert_eq!(t.render(), "  name      value\n  zeta1     0.500\n");
/// ```
#[derive(Debug, Clone, Default)]
pub struct Table {
    indent: usize,
    columns: Vec<Column>,
    rows: Vec<Row>,
    header: bool,
}

impl Table {
    /// An empty table that prints its header line.
    pub fn new() -> Table {
        Table { header: true, ..Table::default() }
    }

    /// Spaces before every line.
    pub fn indent(mut self, spaces: usize) -> Table {
        self.indent = spaces;
        self
    }

    /// Add a column.
    pub fn column(mut self, header: impl Into<String>, width: usize, align: Align) -> Table {
        self.columns.push(Column { header: header.into(), width, align });
        self
    }

    /// Do not print the header line.
    pub fn without_header(mut self) -> Table {
        self.header = false;
        self
    }

    /// Add a row of cells (missing trailing cells print empty).
    pub fn row<S: AsRef<str>>(&mut self, cells: impl IntoIterator<Item = S>) -> &mut Table {
        self.rows.push(Row::Cells(cells.into_iter().map(|c| c.as_ref().to_string()).collect()));
        self
    }

    /// Add a free line (indented like the rows).
    pub fn line(&mut self, text: impl Into<String>) -> &mut Table {
        self.rows.push(Row::Line(text.into()));
        self
    }

    fn render_cells<S: AsRef<str>>(&self, cells: &[S], out: &mut String) {
        out.push_str(&" ".repeat(self.indent));
        let n = cells.len().min(self.columns.len());
        for (k, (cell, col)) in cells.iter().zip(&self.columns).enumerate() {
            let cell = cell.as_ref();
            // The last cell of a row is not padded on the right (no trailing spaces).
            let last = k + 1 == n;
            let padded = match col.align {
                Align::Right => format!("{cell:>w$}", w = col.width),
                Align::Left if last => cell.to_string(),
                Align::Left => format!("{cell:<w$}", w = col.width),
            };
            out.push_str(&padded);
            if !last {
                out.push(' ');
            }
        }
        out.push('\n');
    }

    /// The table as text, every line ending in a newline.
    pub fn render(&self) -> String {
        let mut out = String::new();
        if self.header {
            let headers: Vec<&str> = self.columns.iter().map(|c| c.header.as_str()).collect();
            self.render_cells(&headers, &mut out);
        }
        for row in &self.rows {
            match row {
                Row::Cells(cells) => self.render_cells(cells, &mut out),
                Row::Line(text) => {
                    out.push_str(&" ".repeat(self.indent));
                    out.push_str(text);
                    out.push('\n');
                }
            }
        }
        out
    }
}

impl std::fmt::Display for Table {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.render())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pads_aligns_and_keeps_wide_cells() {
        let mut t = Table::new().column("a", 3, Align::Right).column("b", 4, Align::Left).column("c", 0, Align::Left);
        t.row(["1", "x", "free text"]).row(["12345", "y"]).line("note");
        assert_eq!(t.render(), "  a b    c\n  1 x    free text\n12345 y\nnote\n");
    }
}
