//! A picture of a frame graph (feature `draw`): every frame of one tree as a red, green and
//! blue axis triad (x, y, z) with its name, grey lines from each frame to its parent, seen
//! along a chosen direction (orthographic, z up, as robots are described), written as PNG.

use frames3d::{DPoint3, DTransform, DVec3};
use tiny_skia::{Color, LineCap, Paint, PathBuilder, Pixmap, Rect, Stroke, Transform};

use crate::{FrameGraph, GraphError};

/// What to draw and how.
///
/// ```
/// let o = frames3d_graph::draw::DrawOptions::default();
/// assert_eq!((o.width, o.height, o.azimuth_degrees, o.elevation_degrees), (800, 600, 45.0, 30.0));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct DrawOptions {
    /// The picture's width in pixels (16 to 8192).
    pub width: u32,
    /// The picture's height in pixels (16 to 8192).
    pub height: u32,
    /// The direction the viewer looks from, about the root's z axis from its x axis.
    pub azimuth_degrees: f64,
    /// The viewer's height above the root's xy plane, in degrees.
    pub elevation_degrees: f64,
    /// The tree to draw, by its root or any frame in it; `None`: the largest tree.
    pub frame: Option<String>,
    /// The length of each triad's axes, in the root's units; `None`: an eighth of the spread of
    /// the frames' origins (1 for a single frame).
    pub axis_length: Option<f64>,
    /// Evaluate stamped edges at this time; `None`: the latest common time.
    pub time: Option<f64>,
}

impl Default for DrawOptions {
    fn default() -> Self {
        Self {
            width: 800,
            height: 600,
            azimuth_degrees: 45.0,
            elevation_degrees: 30.0,
            frame: None,
            axis_length: None,
            time: None,
        }
    }
}

/// A frame's name, origin and axis tips, in the root's coordinates.
struct Placed {
    name: String,
    parent: Option<usize>,
    origin: DPoint3,
    tips: [DPoint3; 3],
}

/// An orthographic view: `right`, `up` and `forward` (away from the viewer) in the root's
/// coordinates.
struct View {
    right: DVec3,
    up: DVec3,
    forward: DVec3,
}

impl View {
    fn new(azimuth: f64, elevation: f64) -> Self {
        let (sa, ca) = azimuth.to_radians().sin_cos();
        let (se, ce) = elevation.to_radians().sin_cos();
        let forward = -DVec3::new(ce * ca, ce * sa, se);
        // Looking straight down or up, the y axis stands in for z.
        let world_up = if ce.abs() < 1e-9 { DVec3::new(-ca, -sa, 0.0) * se.signum() } else { DVec3::Z };
        let right = forward.cross(world_up).normalize_or_zero();
        Self { right, up: right.cross(forward), forward }
    }

    fn project(&self, p: DPoint3) -> (f64, f64, f64) {
        let v = p.to_vector();
        (v.dot(self.right), v.dot(self.up), v.dot(self.forward))
    }
}

/// The frames of the tree containing `frame` (or of the largest tree), placed in its root.
fn place(graph: &FrameGraph, frame: Option<&str>, time: Option<f64>) -> Result<Vec<Placed>, GraphError> {
    let frames = graph.frames();
    let roots: Vec<String> = frames.iter().map(|f| graph.root(f)).collect::<Result<_, _>>()?;
    let root = match frame {
        Some(f) => graph.root(f)?,
        None => {
            // The largest tree, the first of equals (frames() lists each tree from its root).
            let mut best: Option<(usize, &String)> = None;
            for r in &roots {
                let size = roots.iter().filter(|x| *x == r).count();
                if best.is_none_or(|(n, _)| size > n) {
                    best = Some((size, r));
                }
            }
            match best {
                Some((_, r)) => r.clone(),
                None => return Ok(Vec::new()),
            }
        }
    };
    let names: Vec<&String> =
        frames.iter().zip(&roots).filter(|(_, r)| **r == root).map(|(f, _)| f).collect();
    let mut placed = Vec::with_capacity(names.len());
    for name in &names {
        let t: DTransform = match time {
            Some(time) => graph.lookup_at(&root, name, time)?,
            None => graph.lookup(&root, name)?,
        };
        let parent = graph.parent(name)?.and_then(|p| names.iter().position(|n| **n == p));
        let tips = [DPoint3::new(1.0, 0.0, 0.0), DPoint3::new(0.0, 1.0, 0.0), DPoint3::new(0.0, 0.0, 1.0)]
            .map(|q| t * q);
        placed.push(Placed { name: (*name).clone(), parent, origin: t * DPoint3::ORIGIN, tips });
    }
    Ok(placed)
}

/// The picture as PNG bytes. Errors: those of the lookups, and [`GraphError::Draw`] for a
/// size out of range or non-finite options.
///
/// ```
/// use frames3d::{DTransform, DVec3};
/// use frames3d_graph::{FrameGraph, draw};
/// let g = FrameGraph::new();
/// g.set_transform("world", "robot", DTransform::translation(DVec3::new(1.0, 0.0, 0.0))).unwrap();
/// let png = draw::to_png(&g, &draw::DrawOptions { width: 64, height: 48, ..Default::default() }).unwrap();
/// assert_eq!(&png[1..4], b"PNG");
/// ```
pub fn to_png(graph: &FrameGraph, options: &DrawOptions) -> Result<Vec<u8>, GraphError> {
    let pixmap = render(graph, options)?;
    pixmap.encode_png().map_err(|e| GraphError::Draw(e.to_string()))
}

/// The picture as RGBA pixels, row by row from the top (premultiplied alpha; the background is
/// opaque white). Errors as [`to_png`].
///
/// ```
/// use frames3d_graph::{FrameGraph, draw};
/// let g = FrameGraph::new();
/// g.add_frame("world").unwrap();
/// let px = draw::to_rgba(&g, &draw::DrawOptions { width: 32, height: 16, ..Default::default() }).unwrap();
/// assert_eq!(px.len(), 32 * 16 * 4);
/// ```
pub fn to_rgba(graph: &FrameGraph, options: &DrawOptions) -> Result<Vec<u8>, GraphError> {
    Ok(render(graph, options)?.take())
}

/// The margin around the drawing, in pixels.
const MARGIN: f32 = 24.0;
/// font8x8's glyphs, drawn at twice their size.
const TEXT_SCALE: f32 = 2.0;

fn render(graph: &FrameGraph, o: &DrawOptions) -> Result<Pixmap, GraphError> {
    if !(16..=8192).contains(&o.width) || !(16..=8192).contains(&o.height) {
        return Err(GraphError::Draw(format!(
            "the size {}×{} is outside 16 to 8192 pixels",
            o.width, o.height
        )));
    }
    let finite = o.azimuth_degrees.is_finite()
        && o.elevation_degrees.is_finite()
        && o.axis_length.is_none_or(|l| l.is_finite() && l > 0.0)
        && o.time.is_none_or(f64::is_finite);
    if !finite {
        return Err(GraphError::Draw(
            "the view angles, the axis length (positive) and the time must be finite".into(),
        ));
    }
    let mut placed = place(graph, o.frame.as_deref(), o.time)?;
    let view = View::new(o.azimuth_degrees, o.elevation_degrees);
    let mut pixmap = Pixmap::new(o.width, o.height)
        .ok_or_else(|| GraphError::Draw("cannot allocate the picture".into()))?;
    pixmap.fill(Color::WHITE);
    if placed.is_empty() {
        return Ok(pixmap);
    }
    // The axes' length: given, or an eighth of the origins' spread.
    let spread = placed
        .iter()
        .flat_map(|a| placed.iter().map(move |b| (a.origin - b.origin).length()))
        .fold(0.0f64, f64::max);
    let length = o.axis_length.unwrap_or(if spread > 0.0 { spread / 8.0 } else { 1.0 });
    for p in &mut placed {
        for tip in &mut p.tips {
            *tip = p.origin + (*tip - p.origin).normalize_or_zero() * length;
        }
    }
    // Fit every origin and tip into the picture, keeping the aspect ratio.
    let pts: Vec<(f64, f64, f64)> = placed
        .iter()
        .flat_map(|p| core::iter::once(p.origin).chain(p.tips))
        .map(|q| view.project(q))
        .collect();
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &(x, y, _) in &pts {
        (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
    }
    let (w, h) =
        (f64::from(o.width) - 2.0 * f64::from(MARGIN), f64::from(o.height) - 2.0 * f64::from(MARGIN));
    let scale = (w / (x1 - x0).max(1e-300)).min(h / (y1 - y0).max(1e-300));
    let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
    let to_px = |q: DPoint3| -> (f32, f32, f64) {
        let (x, y, z) = view.project(q);
        (
            (f64::from(o.width) / 2.0 + (x - cx) * scale) as f32,
            (f64::from(o.height) / 2.0 - (y - cy) * scale) as f32,
            z,
        )
    };

    let line = |pixmap: &mut Pixmap, a: (f32, f32), b: (f32, f32), rgb: [u8; 3], width: f32| {
        let mut pb = PathBuilder::new();
        pb.move_to(a.0, a.1);
        pb.line_to(b.0, b.1);
        if let Some(path) = pb.finish() {
            let mut paint = Paint::default();
            paint.set_color_rgba8(rgb[0], rgb[1], rgb[2], 255);
            paint.anti_alias = true;
            let stroke = Stroke { width, line_cap: LineCap::Round, ..Stroke::default() };
            pixmap.stroke_path(&path, &paint, &stroke, Transform::identity(), None);
        }
    };
    // Parent links first, beneath everything.
    for p in &placed {
        if let Some(parent) = p.parent {
            let (a, b) = (to_px(placed[parent].origin), to_px(p.origin));
            line(&mut pixmap, (a.0, a.1), (b.0, b.1), [150, 150, 150], 1.5);
        }
    }
    // Triads from the farthest to the nearest, and in each the farthest axis first.
    let mut order: Vec<usize> = (0..placed.len()).collect();
    order.sort_by(|&a, &b| to_px(placed[b].origin).2.total_cmp(&to_px(placed[a].origin).2));
    const RGB: [[u8; 3]; 3] = [[220, 30, 30], [20, 160, 40], [30, 70, 230]];
    for &i in &order {
        let o = to_px(placed[i].origin);
        let mut axes: Vec<(usize, (f32, f32, f64))> =
            placed[i].tips.iter().map(|&t| to_px(t)).enumerate().collect();
        axes.sort_by(|a, b| b.1.2.total_cmp(&a.1.2));
        for (k, t) in axes {
            line(&mut pixmap, (o.0, o.1), (t.0, t.1), RGB[k], 2.5);
        }
    }
    // One label for the frames that share an origin on the picture (a fixed joint's two links).
    let mut labels: Vec<((f32, f32), String)> = Vec::new();
    for p in &placed {
        let (x, y, _) = to_px(p.origin);
        match labels.iter_mut().find(|((lx, ly), _)| (lx - x).abs() < 3.0 && (ly - y).abs() < 3.0) {
            Some((_, names)) => {
                names.push_str(", ");
                names.push_str(&p.name);
            }
            None => labels.push(((x, y), p.name.clone())),
        }
    }
    let cell = 8.0 * TEXT_SCALE;
    for ((x, y), names) in labels {
        // Inside the picture: to the left of the origin where the right edge would cut it.
        let width = names.chars().count() as f32 * cell;
        let x = if x + 4.0 + width > o.width as f32 { (x - 4.0 - width).max(0.0) } else { x + 4.0 };
        let y = if y + 4.0 + cell > o.height as f32 { y - 4.0 - cell } else { y + 4.0 };
        text(&mut pixmap, &names, x, y);
    }
    Ok(pixmap)
}

/// `s` in font8x8's glyphs at [`TEXT_SCALE`], its top left at `(x, y)`, dark on a white halo;
/// characters it lacks as `?`.
fn text(pixmap: &mut Pixmap, s: &str, x: f32, y: f32) {
    // ASCII only: font8x8's legacy table, indexed by the code.
    let glyph = |c: char| {
        let i = if c.is_ascii() && !c.is_ascii_control() { c as usize } else { usize::from(b'?') };
        font8x8::legacy::BASIC_LEGACY[i]
    };
    let cell = 8.0 * TEXT_SCALE;
    let mut paint = Paint::default();
    for (rgba, grow) in [([255u8, 255, 255, 200], TEXT_SCALE), ([20, 20, 20, 255], 0.0)] {
        paint.set_color_rgba8(rgba[0], rgba[1], rgba[2], rgba[3]);
        for (i, c) in s.chars().enumerate() {
            let x0 = x + i as f32 * cell;
            for (row, bits) in glyph(c).iter().enumerate() {
                for col in 0..8 {
                    if bits & (1 << col) != 0 {
                        let px = x0 + col as f32 * TEXT_SCALE - grow;
                        let py = y + row as f32 * TEXT_SCALE - grow;
                        if let Some(r) =
                            Rect::from_xywh(px, py, TEXT_SCALE + 2.0 * grow, TEXT_SCALE + 2.0 * grow)
                        {
                            pixmap.fill_rect(r, &paint, Transform::identity(), None);
                        }
                    }
                }
            }
        }
    }
}
