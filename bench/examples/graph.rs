//! The frame graph's speed and size (docs/benchmarks.md, "The frame graph"): lookups between
//! random frames of random trees from 10 to 1,000,000 frames (depth at most 30), against a
//! naive path search (a breadth-first search over the frames' neighbours per lookup, as a
//! graph library would) in the same run; `set_transform_at` on existing stamped edges;
//! interpolated lookups with 1,000 stamps per edge; the memory per frame.
//!
//! `cargo run --release --example graph [-- --max 1000000 --json]` (from bench/). Each figure is
//! the median over batches of 1,000 calls on distinct random inputs (the time per call).

use std::alloc::{GlobalAlloc, Layout, System};
use std::collections::{HashMap, VecDeque};
use std::hint::black_box;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use frames3d::{DTransform, DVec3};
use frames3d_graph::FrameGraph;

/// The system allocator, counting the bytes in use.
struct Counting;

static IN_USE: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        IN_USE.fetch_add(layout.size(), Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        IN_USE.fetch_sub(layout.size(), Ordering::Relaxed);
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        IN_USE.fetch_add(new_size, Ordering::Relaxed);
        IN_USE.fetch_sub(layout.size(), Ordering::Relaxed);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// xorshift64*, seeded, so that every run measures the same trees.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn random_rigid(rng: &mut Rng) -> DTransform {
    let axis = DVec3::new(rng.unit() - 0.5, rng.unit() - 0.5, rng.unit() - 0.5);
    let d = DVec3::new(rng.unit(), rng.unit(), rng.unit());
    DTransform::translation(d) * DTransform::from_axis_angle(axis, rng.unit() * 6.0)
}

/// A random tree: frame i's parent is a uniformly chosen earlier frame of depth below 30.
fn tree(n: usize, rng: &mut Rng) -> (Vec<String>, Vec<Option<usize>>, Vec<DTransform>) {
    let names: Vec<String> = (0..n).map(|i| format!("frame_{i}")).collect();
    let mut parents = vec![None];
    let mut depth = vec![0usize];
    for i in 1..n {
        let mut p = rng.below(i);
        while depth[p] >= 30 {
            p = rng.below(i);
        }
        parents.push(Some(p));
        depth.push(depth[p] + 1);
    }
    let ts = (0..n).map(|_| random_rigid(rng)).collect();
    (names, parents, ts)
}

/// The naive graph: each frame's neighbours with the transform from the neighbour to it, and a
/// breadth-first search from the source for each lookup.
struct Naive {
    ids: HashMap<String, usize>,
    /// (neighbour, transform mapping this frame's coordinates to the neighbour's).
    adjacent: Vec<Vec<(usize, DTransform)>>,
}

impl Naive {
    fn new(names: &[String], parents: &[Option<usize>], ts: &[DTransform]) -> Self {
        let ids = names.iter().enumerate().map(|(i, n)| (n.clone(), i)).collect();
        let mut adjacent = vec![Vec::new(); names.len()];
        for (c, p) in parents.iter().enumerate() {
            if let Some(p) = *p {
                adjacent[c].push((p, ts[c]));
                adjacent[p].push((c, ts[c].inverse()));
            }
        }
        Self { ids, adjacent }
    }

    fn lookup(&self, target: &str, source: &str) -> Option<DTransform> {
        let (t, s) = (self.ids[target], self.ids[source]);
        let mut came_from: HashMap<usize, (usize, DTransform)> = HashMap::new();
        let mut queue = VecDeque::from([s]);
        came_from.insert(s, (s, DTransform::IDENTITY));
        while let Some(a) = queue.pop_front() {
            if a == t {
                break;
            }
            for &(b, tr) in &self.adjacent[a] {
                came_from.entry(b).or_insert_with(|| {
                    queue.push_back(b);
                    (a, tr)
                });
            }
        }
        // Walk back from the target: each step maps the previous frame to this one.
        let mut acc = DTransform::IDENTITY;
        let mut x = t;
        while x != s {
            let (prev, tr) = came_from.get(&x)?;
            acc = acc * *tr;
            x = *prev;
        }
        Some(acc)
    }
}

/// The median over batches of the time per call, in nanoseconds.
fn median_per_call(batches: usize, per_batch: usize, mut batch: impl FnMut(usize)) -> f64 {
    let mut times: Vec<f64> = (0..batches)
        .map(|b| {
            let start = Instant::now();
            batch(b);
            start.elapsed().as_nanos() as f64 / per_batch as f64
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}

struct Row {
    frames: usize,
    lookup_ns: f64,
    naive_ns: Option<f64>,
    bytes_per_frame: f64,
    mean_path: f64,
}

fn measure(n: usize, rng: &mut Rng) -> Row {
    let (names, parents, ts) = tree(n, rng);
    let before = IN_USE.load(Ordering::Relaxed);
    let g = FrameGraph::new();
    for (c, p) in parents.iter().enumerate() {
        match p {
            Some(p) => g.set_transform(&names[*p], &names[c], ts[c]).unwrap(),
            None => {
                g.add_frame(&names[c]).unwrap();
            }
        }
    }
    let bytes_per_frame = (IN_USE.load(Ordering::Relaxed) - before) as f64 / n as f64;
    const PER: usize = 1000;
    let pairs: Vec<(usize, usize)> = (0..PER * 21).map(|_| (rng.below(n), rng.below(n))).collect();
    // The names as a caller holds them: in its own memory, in the order it asks (not looked up
    // in a table of 100,000 on the caller's side too).
    let queries: Vec<(String, String)> =
        pairs.iter().map(|&(t, s)| (names[t].clone(), names[s].clone())).collect();
    let depth = |mut i: usize| {
        let mut d = 0;
        while let Some(p) = parents[i] {
            i = p;
            d += 1;
        }
        d
    };
    let path = |a: usize, b: usize| {
        let (mut a, mut b, mut n) = (a, b, 0);
        while depth(a) > depth(b) {
            a = parents[a].unwrap_or(a);
            n += 1;
        }
        while depth(b) > depth(a) {
            b = parents[b].unwrap_or(b);
            n += 1;
        }
        while a != b {
            a = parents[a].unwrap_or(a);
            b = parents[b].unwrap_or(b);
            n += 2;
        }
        n
    };
    let mean_path = pairs.iter().take(2000).map(|&(a, b)| path(a, b) as f64).sum::<f64>() / 2000.0;
    let lookup_ns = median_per_call(21, PER, |b| {
        for (t, s) in &queries[b * PER..(b + 1) * PER] {
            black_box(g.lookup(t, s).unwrap());
        }
    });
    // The naive search visits every frame: a few batches of a few lookups, and none beyond
    // 100,000 frames (a lookup would take seconds).
    let naive_ns = (n <= 100_000).then(|| {
        let naive = Naive::new(&names, &parents, &ts);
        let per = (1_000_000 / n).clamp(1, PER);
        median_per_call(7, per, |b| {
            for (t, s) in &queries[b * per..(b + 1) * per] {
                black_box(naive.lookup(t, s).unwrap());
            }
        })
    });
    Row { frames: n, lookup_ns, naive_ns, bytes_per_frame, mean_path }
}

/// `set_transform_at` on existing stamped edges of a 100,000-frame tree, times increasing
/// (random edges, and the same 8 edges over and over as a sensor writes them);
/// then interpolated lookups in a 100-frame tree whose every edge keeps 1,000 stamps.
fn stamped(rng: &mut Rng) -> (f64, f64, f64, f64) {
    let (names, parents, ts) = tree(100_000, rng);
    let g = FrameGraph::with_cache_duration(1e9).unwrap();
    for (c, p) in parents.iter().enumerate() {
        if let Some(p) = p {
            g.set_transform_at(&names[*p], &names[c], ts[c], 0.0).unwrap();
        }
    }
    const PER: usize = 1000;
    let edges: Vec<usize> = (0..PER * 21).map(|_| 1 + rng.below(names.len() - 1)).collect();
    let mut time = 0.0;
    let set_ns = median_per_call(21, PER, |b| {
        for &c in &edges[b * PER..(b + 1) * PER] {
            time += 1e-3;
            let p = parents[c].unwrap_or(0);
            g.set_transform_at(&names[p], &names[c], ts[c], time).unwrap();
        }
    });
    // A sensor's way: the same few edges again and again (names held by the caller).
    let sensors: Vec<(String, String, DTransform)> = edges[..8]
        .iter()
        .map(|&c| (names[parents[c].unwrap_or(0)].clone(), names[c].clone(), ts[c]))
        .collect();
    let set_hot_ns = median_per_call(21, PER, |_| {
        for k in 0..PER {
            time += 1e-3;
            let (p, c, t) = &sensors[k % sensors.len()];
            g.set_transform_at(p, c, *t, time).unwrap();
        }
    });

    let (names, parents, _) = tree(100, rng);
    let g = FrameGraph::with_cache_duration(1e9).unwrap();
    let before = IN_USE.load(Ordering::Relaxed);
    for k in 0..1000 {
        for (c, p) in parents.iter().enumerate() {
            if let Some(p) = p {
                g.set_transform_at(&names[*p], &names[c], random_rigid(rng), f64::from(k)).unwrap();
            }
        }
    }
    let bytes_per_stamp = (IN_USE.load(Ordering::Relaxed) - before) as f64 / (99.0 * 1000.0);
    let queries: Vec<(usize, usize, f64)> =
        (0..PER * 21).map(|_| (rng.below(100), rng.below(100), rng.unit() * 999.0)).collect();
    let interpolated_ns = median_per_call(21, PER, |b| {
        for &(t, s, time) in &queries[b * PER..(b + 1) * PER] {
            black_box(g.lookup_at(&names[t], &names[s], time).unwrap());
        }
    });
    (set_ns, set_hot_ns, interpolated_ns, bytes_per_stamp)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let max: usize = args
        .iter()
        .position(|a| a == "--max")
        .and_then(|i| args.get(i + 1))
        .and_then(|v| v.parse().ok())
        .unwrap_or(1_000_000);
    let json = args.iter().any(|a| a == "--json");
    let mut rng = Rng(0x5EED_F4A3_E5D0_0001);
    let sizes: Vec<usize> =
        [10, 100, 1_000, 10_000, 100_000, 1_000_000].into_iter().filter(|&n| n <= max).collect();
    let rows: Vec<Row> = sizes.iter().map(|&n| measure(n, &mut rng)).collect();
    let (set_ns, set_hot_ns, interpolated_ns, bytes_per_stamp) = stamped(&mut rng);
    if json {
        let rows: Vec<String> = rows
            .iter()
            .map(|r| {
                format!(
                    "{{\"frames\": {}, \"lookup_ns\": {:.1}, \"naive_ns\": {}, \"bytes_per_frame\": {:.0}, \"mean_path\": {:.2}}}",
                    r.frames,
                    r.lookup_ns,
                    r.naive_ns.map_or("null".to_owned(), |v| format!("{v:.1}")),
                    r.bytes_per_frame,
                    r.mean_path
                )
            })
            .collect();
        println!(
            "{{\"sizes\": [{}], \"set_transform_at_ns\": {set_ns:.1}, \"set_transform_at_hot_ns\": {set_hot_ns:.1}, \"interpolated_lookup_ns\": {interpolated_ns:.1}, \"bytes_per_stamp\": {bytes_per_stamp:.0}}}",
            rows.join(", ")
        );
        return;
    }
    println!("| frames | edges on a path (mean) | lookup | naive path search | memory per frame |");
    println!("|---:|---:|---:|---:|---:|");
    for r in &rows {
        let naive = r.naive_ns.map_or("—".to_owned(), |v| format!("{:.0} ns", v));
        println!(
            "| {} | {:.1} | {:.0} ns | {naive} | {:.0} B |",
            r.frames, r.mean_path, r.lookup_ns, r.bytes_per_frame
        );
    }
    println!(
        "\nset_transform_at (existing stamped edge, 100,000 frames): {set_ns:.0} ns random edges, {set_hot_ns:.0} ns the same 8 edges"
    );
    println!(
        "lookup_at with 1,000 stamps per edge (100 frames): {interpolated_ns:.0} ns; {bytes_per_stamp:.0} B per stamp"
    );
}
