#!/usr/bin/env bash
# Builds the page's WebAssembly module into web/pkg/: the spincube library for
# wasm32-unknown-unknown (Cargo's `web` profile), then wasm-bindgen's JavaScript glue.
# Needs `rustup target add wasm32-unknown-unknown` and the wasm-bindgen command of the same
# version as the crate: `cargo install wasm-bindgen-cli --version 0.2.130`.
# Then serve web/ as static files, e.g. `python3 -m http.server -d web 8000`, and open
# http://localhost:8000/.
set -euo pipefail
cd "$(dirname "$0")/.."
want=$(sed -n 's/^wasm-bindgen = "=\(.*\)"$/\1/p' crates/spincube/Cargo.toml)
have=$(wasm-bindgen --version 2>/dev/null | awk '{print $2}' || true)
if [ "$have" != "$want" ]; then
    echo "web/build.sh: needs wasm-bindgen $want (found: ${have:-none}): cargo install wasm-bindgen-cli --version $want" >&2
    exit 1
fi
target_dir=${CARGO_TARGET_DIR:-target}
"${CARGO:-cargo}" build --quiet --profile web --target wasm32-unknown-unknown -p spincube --lib
wasm-bindgen --target web --no-typescript --out-dir web/pkg "$target_dir/wasm32-unknown-unknown/web/spincube.wasm"
size=$(wc -c < web/pkg/spincube_bg.wasm)
gz=$(gzip -9 -c web/pkg/spincube_bg.wasm | wc -c)
echo "web/pkg/spincube_bg.wasm: $size bytes, $gz gzipped"
