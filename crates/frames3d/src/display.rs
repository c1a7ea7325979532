//! Printing matrices the way the lecture writes them: row by row, columns aligned.

use core::fmt::{self, Write};

/// Counts the characters written to it: the width of a cell, without allocating.
struct Width(usize);

impl Write for Width {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        self.0 += s.chars().count();
        Ok(())
    }
}

/// Writes `rows` as aligned rows in parentheses, honouring the formatter's precision.
pub(crate) fn write_rows<T: fmt::Display, const N: usize>(
    f: &mut fmt::Formatter<'_>,
    rows: [[T; N]; N],
) -> fmt::Result {
    let precision = f.precision();
    let cell = |out: &mut dyn Write, v: &T, width: usize| match precision {
        Some(p) => write!(out, "{v:>width$.p$}"),
        None => write!(out, "{v:>width$}"),
    };
    // The widest cell, measured by formatting each once into a counter.
    let mut width = 0;
    for v in rows.iter().flatten() {
        let mut w = Width(0);
        cell(&mut w, v, 0)?;
        width = width.max(w.0);
    }
    for (i, row) in rows.iter().enumerate() {
        if i > 0 {
            f.write_str("\n")?;
        }
        f.write_str("(")?;
        for (c, v) in row.iter().enumerate() {
            if c > 0 {
                f.write_str("  ")?;
            }
            cell(f, v, width)?;
        }
        f.write_str(")")?;
    }
    Ok(())
}
