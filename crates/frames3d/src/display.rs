//! Printing matrices the way the lecture writes them: row by row, columns aligned.

use core::fmt;

/// Writes `rows` as aligned rows in parentheses, honouring the formatter's precision.
pub(crate) fn write_rows<T: fmt::Display, const N: usize>(
    f: &mut fmt::Formatter<'_>,
    rows: [[T; N]; N],
) -> fmt::Result {
    let cells: Vec<[String; N]> = rows
        .iter()
        .map(|r| {
            core::array::from_fn(|c| match f.precision() {
                Some(p) => format!("{:.p$}", r[c]),
                None => format!("{}", r[c]),
            })
        })
        .collect();
    let width = cells.iter().flatten().map(|s| s.chars().count()).max().unwrap_or(0);
    for (i, row) in cells.iter().enumerate() {
        if i > 0 {
            f.write_str("\n")?;
        }
        f.write_str("(")?;
        for (c, cell) in row.iter().enumerate() {
            if c > 0 {
                f.write_str("  ")?;
            }
            write!(f, "{cell:>width$}")?;
        }
        f.write_str(")")?;
    }
    Ok(())
}
