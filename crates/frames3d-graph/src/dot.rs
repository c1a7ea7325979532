//! The graph in Graphviz's DOT language.

use core::fmt::Write;

use crate::error::Seconds;
use crate::{EdgeKind, FrameGraph};

/// A DOT identifier: the name in double quotes, with `"` and `\` escaped.
fn quoted(name: &str) -> String {
    let mut s = String::with_capacity(name.len() + 2);
    s.push('"');
    for c in name.chars() {
        if c == '"' || c == '\\' {
            s.push('\\');
        }
        s.push(c);
    }
    s.push('"');
    s
}

impl FrameGraph {
    /// The graph as a Graphviz digraph: a node per frame, an edge per parent → child labelled
    /// `static` or with the stamps' count and time range; `dot -Tpng` draws it.
    ///
    /// ```
    /// use frames3d::DTransform;
    /// let g = frames3d_graph::FrameGraph::new();
    /// g.set_transform("world", "base \"1\"", DTransform::IDENTITY).unwrap();
    /// assert_eq!(g.to_dot(), "digraph frames {\n  \"world\";\n  \"base \\\"1\\\"\";\n  \"world\" -> \"base \\\"1\\\"\" [label=\"static\"];\n}\n");
    /// ```
    #[must_use]
    pub fn to_dot(&self) -> String {
        let mut s = String::from("digraph frames {\n");
        for f in self.frames() {
            // Writing to a String cannot fail.
            let _ = writeln!(s, "  {};", quoted(&f));
        }
        for e in self.edges() {
            let label = match e.kind {
                EdgeKind::Static(_) => "static".to_owned(),
                EdgeKind::Stamped(stamps) => match (stamps.first(), stamps.last()) {
                    (Some((t, _)), _) if stamps.len() == 1 => format!("1 stamp at {}", Seconds(*t)),
                    (Some((t0, _)), Some((t1, _))) => {
                        format!("{} stamps, {} to {}", stamps.len(), Seconds(*t0), Seconds(*t1))
                    }
                    _ => "no stamps".to_owned(),
                },
            };
            let _ =
                writeln!(s, "  {} -> {} [label={}];", quoted(&e.parent), quoted(&e.child), quoted(&label));
        }
        s.push_str("}\n");
        s
    }
}
