//! Text for the terminal shared by its tables: rows of cells with padded
//! columns, and a verdict's value or limit in its unit.

/// Rows of cells printed with columns padded to their widest cell.
pub struct Table {
    rows: Vec<Vec<String>>,
}

impl Table {
    pub fn new(header: &[&str]) -> Self {
        Self {
            rows: vec![header.iter().map(|s| (*s).to_string()).collect()],
        }
    }

    pub fn row(&mut self, cells: Vec<String>) {
        self.rows.push(cells);
    }

    pub fn render(&self) -> String {
        let n = self.rows.iter().map(Vec::len).max().unwrap_or(0);
        let widths: Vec<usize> = (0..n)
            .map(|i| {
                self.rows
                    .iter()
                    .filter_map(|r| r.get(i))
                    .map(|c| c.chars().count())
                    .max()
                    .unwrap_or(0)
            })
            .collect();
        let mut s = String::new();
        for r in &self.rows {
            let line: Vec<String> = r
                .iter()
                .zip(&widths)
                .map(|(c, w)| format!("{c:<w$}"))
                .collect();
            s.push_str(line.join("  ").trim_end());
            s.push('\n');
        }
        s
    }
}

/// A verdict's value or limit in its unit ("23.0 ms", "0.93").
pub fn amount(v: f64, unit: &str) -> String {
    match unit {
        "s" => format!("{:.1} ms", v * 1e3),
        "m" => format!("{v:.3} m"),
        "N" => format!("{:.1} kN", v * 1e-3),
        _ => format!("{v:.3}"),
    }
}
