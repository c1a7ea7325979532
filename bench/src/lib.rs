//! Benchmarks live in `benches/`; run them with `cargo bench --manifest-path bench/Cargo.toml`.
